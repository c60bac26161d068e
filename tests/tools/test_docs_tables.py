#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""The docs' campaign figures against the committed summaries (issue 18):
tools/docs_tables.py --check on the checkout must find every generated
block up to date; on a copy, a figure changed in a summary or in a doc must
be found (exit 1, the figure named in the diff), a bad marker refused
(exit 2); and the figures the views take are checked against an
independent reading of the summaries.

usage: test_docs_tables.py SOURCE_DIR WORK_DIR
"""
import os
import re
import shutil
import subprocess
import sys
import unittest

SRC, WORK = (os.path.abspath(x) for x in sys.argv[1:3])
del sys.argv[1:3]
TOOL = os.path.join(SRC, "tools", "docs_tables.py")
DOCS = ("README.md", "docs/ROBUSTNESS.md", "docs/TUNING.md")


def run(*args, root=SRC):
    return subprocess.run([sys.executable, TOOL, "--root", root] + list(args), stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, universal_newlines=True)


def copy_tree():
    root = os.path.join(WORK, "root")
    shutil.rmtree(root, ignore_errors=True)
    for rel in DOCS:
        os.makedirs(os.path.dirname(os.path.join(root, rel)) or root, exist_ok=True)
        shutil.copy(os.path.join(SRC, rel), os.path.join(root, rel))
    shutil.copytree(os.path.join(SRC, "docs", "robustness"), os.path.join(root, "docs", "robustness"))
    shutil.copytree(os.path.join(SRC, "docs", "tuning"), os.path.join(root, "docs", "tuning"))
    return root


def edit(path, old, new):
    with open(path) as f:
        text = f.read()
    assert old in text, (path, old)
    with open(path, "w") as f:
        f.write(text.replace(old, new, 1))


class DocsTables(unittest.TestCase):
    def test_checkout_up_to_date(self):
        p = run("--check")
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        blocks = sum(int(m) for m in re.findall(r": (\d+) blocks up to date", p.stdout))
        self.assertGreaterEqual(blocks, 7, p.stdout)

    def test_summary_changed(self):
        # smc's median RMS roll error of mc_paper: 5.11 -> 5.3 in the summary
        root = copy_tree()
        edit(os.path.join(root, "docs/robustness/mc_paper/summary.md"), "| smc | 200 | 34 | 5.11 |",
             "| smc | 200 | 34 | 5.3 |")
        p = run("--check", root=root)
        self.assertEqual(p.returncode, 1, p.stdout + p.stderr)
        self.assertIn("+| smc | 34 / 200 | 5.30 |", p.stdout)  # ROBUSTNESS.md's table
        self.assertIn("conventional SMC (`smc`) 5.30 / 6.95 deg", p.stdout)  # README's sentence
        self.assertEqual(run(root=root).returncode, 0)  # rewritten ...
        self.assertEqual(run("--check", root=root).returncode, 0)  # ... and then up to date

    def test_doc_edited_by_hand(self):
        root = copy_tree()
        edit(os.path.join(root, "docs/ROBUSTNESS.md"), "| pid | 0 / 200 | 1.24 |", "| pid | 0 / 200 | 1.25 |")
        p = run("--check", root=root)
        self.assertEqual(p.returncode, 1)
        self.assertIn("-| pid | 0 / 200 | 1.25 |", p.stdout)
        root = copy_tree()
        edit(os.path.join(root, "docs/tuning/tables_tuned.md"), "## Fault campaign mc_fault_lag",
             "## Fault campaign mc_fault_lag (edited)")
        self.assertEqual(run("--check", root=root).returncode, 1)

    def test_bad_markers(self):
        root = copy_tree()
        rob = os.path.join(root, "docs/ROBUSTNESS.md")
        edit(rob, "<!-- BEGIN generated: mc_wind -->", "<!-- BEGIN generated: mc_gale -->")
        p = run("--check", root=root)
        self.assertEqual(p.returncode, 2)
        self.assertRegex(p.stderr, r"docs/ROBUSTNESS.md:\d+: END of 'mc_wind' closes the block 'mc_gale'")
        edit(rob, "<!-- END generated: mc_wind -->", "<!-- END generated: mc_gale -->")
        p = run("--check", root=root)
        self.assertEqual(p.returncode, 2)
        self.assertRegex(p.stderr, r"docs/ROBUSTNESS.md:\d+: unknown view 'mc_gale'")
        root = copy_tree()
        edit(os.path.join(root, "docs/ROBUSTNESS.md"), "<!-- END generated: fault_mc_tuned -->", "")
        p = run("--check", root=root)
        self.assertEqual(p.returncode, 2)
        self.assertIn("without its END", p.stderr)
        root = copy_tree()
        os.remove(os.path.join(root, "docs/robustness/sens_mu30/summary.md"))
        p = run("--check", root=root)
        self.assertEqual(p.returncode, 2)
        self.assertIn("docs/robustness/sens_mu30/summary.md: No such file", p.stderr)

    def test_figures_against_the_summaries(self):
        # Each row of ROBUSTNESS.md's mc_paper block against the summary's
        # row read here by position (law, runs, diverged, RMS median, p95, worst).
        with open(os.path.join(SRC, "docs/robustness/mc_paper/summary.md")) as f:
            summ = {r[0].strip(): r for r in (line.strip("|\n").split(" | ") for line in f
                                      if re.match(r"^\| \w+ \| 200 \|", line))}
        with open(os.path.join(SRC, "docs/ROBUSTNESS.md")) as f:
            text = f.read()
        block = text.split("<!-- BEGIN generated: mc_paper -->")[1].split("<!-- END generated: mc_paper -->")[0]
        rows = [line.strip("|").split(" | ") for line in block.strip().split("\n")[2:]]
        self.assertEqual([r[0].strip() for r in rows], list(summ))
        for r in rows:
            s = [x.strip() for x in summ[r[0].strip()]]
            self.assertEqual(r[1].strip(), "%s / %s" % (s[2], s[1]))
            for got, want in zip(r[2:5], s[3:6]):
                self.assertEqual(float(got), float(want), r[0])


if __name__ == "__main__":
    os.makedirs(WORK, exist_ok=True)
    unittest.main(verbosity=2)
