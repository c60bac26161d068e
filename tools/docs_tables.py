#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""The campaign figures of the docs, made from the committed summaries.

A doc quotes a campaign table between two markers:

    <!-- BEGIN generated: VIEW -->
    ...
    <!-- END generated: VIEW -->

and this script rewrites what is between them from the committed tables the
campaigns write (docs/robustness/*/summary.md of scripts/mc.sh,
docs/robustness/fault_table/*.md of scripts/fault_table.sh,
docs/robustness/fault_mc/*/compact.md of scripts/fault_mc.sh,
docs/tuning/tables_*.md of scripts/tuning_report.sh). VIEW names one of the
views below (`docs_tables.py --list`). The numbers are the summaries'
(three significant digits), written with their trailing zeros (4.9 as
4.90), never rounded again.

usage: docs_tables.py [--check] [--root DIR] [--list] [DOC.md ...]
  default: every doc of DOCS under the checkout (or --root), rewritten in place;
  --check: rewrite nothing, print what differs and exit 1 if a block is stale
  (CTest docs_tables). Exit 2 for a bad marker, a missing summary or a
  table that is not there, naming the file and the line.

After a campaign's summaries change (scripts/mc.sh build docs/robustness,
scripts/fault_mc.sh build docs/robustness/fault_mc, scripts/tuning_report.sh
build docs/tuning), `tools/docs_tables.py` brings every doc in step.
"""

import argparse
import difflib
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOCS = ("README.md", "docs/ROBUSTNESS.md", "docs/TUNING.md")
BEGIN = re.compile(r"^<!-- BEGIN generated: ([a-z0-9_]+) -->$")
END = re.compile(r"^<!-- END generated: ([a-z0-9_]+) -->$")
# inline form, inside a paragraph (a view of one line; the text between the
# markers may be wrapped over several lines, it is written back as one line):
# <!-- generated: VIEW -->text<!-- end -->
INLINE = re.compile(r"<!-- generated: ([a-z0-9_]+) -->(.*?)<!-- end -->", re.S)


class DocError(Exception):
    """A marker, a source or a table that is not what a view needs (exit 2)."""


# ---------------------------------------------------------------- sources

def read(root, rel):
    path = os.path.join(root, rel)
    try:
        with open(path, encoding="utf-8") as f:
            return f.read()
    except OSError as e:
        raise DocError("%s: %s" % (rel, e.strerror)) from None


def md_tables(root, rel):
    """{heading: (header cells, [row cells])} of the first table under each
    heading of a Markdown file ("" for a table before any heading)."""
    out, heading, cur = {}, "", None
    for line in read(root, rel).split("\n"):
        if line.startswith("#"):
            heading, cur = line.lstrip("#").strip(), None
            continue
        if line.startswith("|"):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if cur is None:
                if heading in out:
                    continue  # only the first table under a heading
                cur = out[heading] = (cells, [])
            elif set("".join(cells)) <= set("-: "):
                continue
            else:
                cur[1].append(cells)
        else:
            cur = None
    return out


def table(root, rel, heading):
    t = md_tables(root, rel)
    if heading not in t:
        raise DocError("%s: no table under the heading '%s'" % (rel, heading))
    return t[heading]


def column(header, name, rel):
    if name not in header:
        raise DocError("%s: no column '%s' (columns: %s)" % (rel, name, ", ".join(header)))
    return header.index(name)


class Summary:
    """docs/robustness/CAMPAIGN/summary.md (tools/mc_report.py): per law the
    "Summary" table's cells and the medians of "Every metric"."""

    def __init__(self, root, campaign):
        self.rel = "docs/robustness/%s/summary.md" % campaign
        self.header, rows = table(root, self.rel, "Summary")
        self.rows = {r[0]: r for r in rows}
        self.laws = [r[0] for r in rows]
        mh, mrows = table(root, self.rel, "Every metric (median / p95 / worst over completed runs)")
        self.metrics = {r[0]: dict(zip(mh[1:], r[1:])) for r in mrows}

    def cell(self, law, name):
        if law not in self.rows:
            raise DocError("%s: no law '%s' in the Summary table" % (self.rel, law))
        text = self.rows[law][column(self.header, name, self.rel)]
        return text if name in ("runs", "diverged") else sig3(text, self.rel)

    def median(self, law, metric):
        if metric not in self.metrics or law not in self.metrics[metric]:
            raise DocError("%s: no '%s' of %s in the Every metric table" % (self.rel, metric, law))
        return sig3(self.metrics[metric][law].split(" / ")[0].split(" (")[0], self.rel)

    def diverged(self, law, sep=" / "):
        return "%s%s%s" % (self.cell(law, "diverged"), sep, self.cell(law, "runs"))


def sig3(text, where):
    """A summary's number (%.3g) with its trailing zeros: the same value."""
    try:
        x = float(text)
    except ValueError:
        return text  # n/a, a count with a note
    out = "%#.3g" % x
    if out.endswith("."):
        out = out[:-1]
    if float(out) != x:
        raise DocError("%s: '%s' has more than three significant digits" % (where, text))
    return out


def md_row(cells):
    return "| " + " | ".join(cells) + " |"


def md_table(header, align, rows):
    return [md_row(header), "|" + "".join("%s|" % a for a in align)] + [md_row(r) for r in rows]


# ------------------------------------------------------------------ views

RMS_MED, RMS_P95, RMS_WORST = "RMS roll median (deg)", "RMS roll p95 (deg)", "RMS roll worst (deg)"
MAX_P95, CHAT_MED = "max roll err p95 (deg)", "chattering median (N m/s)"


def view_mc_paper(root):
    """docs/ROBUSTNESS.md 2, the 18 m/s campaign: every law of
    docs/robustness/mc_paper/summary.md."""
    s = Summary(root, "mc_paper")
    rows = [[law, s.diverged(law), s.cell(law, RMS_MED), s.cell(law, RMS_P95), s.cell(law, RMS_WORST),
             s.cell(law, MAX_P95), s.cell(law, CHAT_MED), s.median(law, "control effort (N^2 m^2 s)")]
            for law in s.laws]
    return md_table(["law", "diverged", "RMS roll error median (deg)", "p95", "worst",
                     "max roll error after 1 s, p95 (deg)", "chattering median (N m/s)",
                     "control effort median (N^2 m^2 s)"], ["---"] + ["---:"] * 7, rows)


def view_mc_wind(root):
    """docs/ROBUSTNESS.md 2, wind drawn in [0, 18] m/s: every law of
    docs/robustness/mc_wind/summary.md."""
    s = Summary(root, "mc_wind")
    rows = [[law, s.diverged(law), s.cell(law, RMS_MED), s.cell(law, RMS_P95), s.cell(law, RMS_WORST),
             s.cell(law, CHAT_MED)] for law in s.laws]
    return md_table(["law", "diverged", "RMS roll median (deg)", "p95", "worst", "chattering median (N m/s)"],
                    ["---"] + ["---:"] * 5, rows)


SENS_LAWS = ("smc", "ntsmc", "svntsmc", "svntsmc_fa", "pid", "indi")  # the laws the section discusses


def view_sensitivity(root):
    """docs/ROBUSTNESS.md 2, "Why the sliding-mode laws diverge": the three
    sensitivity campaigns docs/robustness/sens_*/summary.md, the laws of SENS_LAWS."""
    c, mu, nom = (Summary(root, x) for x in ("sens_c_known", "sens_mu30", "sens_nominal"))

    def dmp(s, law):
        return "%s, %s / %s" % (s.cell(law, "diverged"), s.cell(law, RMS_MED), s.cell(law, RMS_P95))

    rows = [["c known exactly (`mc.c_spread=0`): diverged, RMS roll median / p95 (deg)"] +
            [dmp(c, law) for law in SENS_LAWS],
            ["switching gain x5 (`ctrl.mu=30`), all spreads"] + [dmp(mu, law) for law in SENS_LAWS],
            ["chattering median at mu 30 (N m/s)"] + [mu.cell(law, CHAT_MED) for law in SENS_LAWS],
            ["nominal plant (only turbulence and noise vary)"] + [dmp(nom, law) for law in SENS_LAWS]]
    return md_table(["campaign"] + list(SENS_LAWS), ["---"] * (1 + len(SENS_LAWS)), rows)


def compact_table(root, label):
    rel = "docs/robustness/fault_mc/%s/compact.md" % label
    lines = read(root, rel).rstrip("\n").split("\n")
    tab = [x for x in lines if x.startswith("|")]
    if not tab or lines[0].startswith("|"):
        raise DocError("%s: not a title line and a table (scripts/fault_mc.sh)" % rel)
    return [lines[0], ""] + tab


def view_fault_mc_paper(root):
    """docs/ROBUSTNESS.md 3, docs/robustness/fault_mc/paper/compact.md."""
    return compact_table(root, "paper")


def view_fault_mc_tuned(root):
    """docs/ROBUSTNESS.md 3, docs/robustness/fault_mc/mc_tuned/compact.md."""
    return compact_table(root, "mc_tuned")


def fault_table(root, sw):
    rel = "docs/robustness/fault_table/%s.md" % sw
    lines = read(root, rel).rstrip("\n").split("\n")
    if not lines[0].startswith("| fault (%s) |" % sw) or not all(x.startswith("|") for x in lines):
        raise DocError("%s: not the table of scripts/fault_table.sh build %s" % (rel, sw))
    return lines


def view_fault_table_tanh(root):
    """docs/ROBUSTNESS.md 3, the single fault runs with tanh:
    docs/robustness/fault_table/tanh.md (scripts/fault_table.sh build tanh)."""
    return fault_table(root, "tanh")


def view_fault_table_sign(root):
    """docs/ROBUSTNESS.md 3, the same with sign: docs/robustness/fault_table/sign.md."""
    return fault_table(root, "sign")


def view_tuning_tuned(root):
    """docs/TUNING.md 5: the tables of docs/tuning/tables_tuned.md from its
    first section on, one heading level down."""
    rel = "docs/tuning/tables_tuned.md"
    lines = read(root, rel).rstrip("\n").split("\n")
    first = next((i for i, x in enumerate(lines) if x.startswith("## ")), None)
    if first is None:
        raise DocError("%s: no '## ' section (scripts/tuning_report.sh)" % rel)
    return ["#" + x if x.startswith("## ") else x for x in lines[first:]]


def view_readme_mc_paper(root):
    """README.md, the robustness item: median / p95 RMS roll error of the
    paper's laws and the baselines, and the paper's laws' divergences."""
    s = Summary(root, "mc_paper")
    names = (("smc", "conventional SMC (`smc`)"), ("ntsmc", "NTSMC"), ("svntsmc", "SVNTSMC"),
             ("pid", "PID"), ("indi", "INDI"))
    figs = ", ".join("%s %s / %s%s" % (n, s.cell(law, RMS_MED), s.cell(law, RMS_P95), " deg" if i == 0 else "")
                     for i, (law, n) in enumerate(names))
    lost = [s.cell(law, "diverged") for law in ("smc", "ntsmc", "svntsmc")]
    return ["%s; the paper's laws lose the rig in %s, %s and %s of %s draws" % (
        figs, lost[0], lost[1], lost[2], s.cell("smc", "runs"))]


VIEWS = {
    "mc_paper": view_mc_paper,
    "mc_wind": view_mc_wind,
    "sensitivity": view_sensitivity,
    "fault_table_tanh": view_fault_table_tanh,
    "fault_table_sign": view_fault_table_sign,
    "fault_mc_paper": view_fault_mc_paper,
    "fault_mc_tuned": view_fault_mc_tuned,
    "tuning_tuned": view_tuning_tuned,
    "readme_mc_paper": view_readme_mc_paper,
}


def make(root, view, where):
    if view not in VIEWS:
        raise DocError("%s: unknown view '%s' (views: %s)" % (where, view, ", ".join(sorted(VIEWS))))
    return VIEWS[view](root)


# ----------------------------------------------------------------- blocks

def rewrite(root, rel):
    """(old text, new text, number of blocks) of a doc."""
    text = read(root, rel)

    def inline(m):
        where = "%s:%d" % (rel, text.count("\n", 0, m.start()) + 1)
        got = make(root, m.group(1), where)
        if len(got) != 1:
            raise DocError("%s: view '%s' is not one line (use a BEGIN/END block)" % (where, m.group(1)))
        return "<!-- generated: %s -->%s<!-- end -->" % (m.group(1), got[0])

    n = len(INLINE.findall(text))
    lines = INLINE.sub(inline, text).split("\n")
    out, i = [], 0
    while i < len(lines):
        line = lines[i]
        m = BEGIN.match(line)
        if END.match(line):
            raise DocError("%s:%d: END without BEGIN" % (rel, i + 1))
        if not m and re.match(r"^\s*<!-- (BEGIN|END) generated", line):
            raise DocError("%s:%d: not a marker '<!-- BEGIN generated: view -->' (a view is [a-z0-9_]+): %s"
                           % (rel, i + 1, line.strip()[:60]))
        if not m:
            out.append(line)
            i += 1
            continue
        view = m.group(1)
        j = i + 1
        while j < len(lines) and not END.match(lines[j]):
            if BEGIN.match(lines[j]):
                raise DocError("%s:%d: BEGIN inside the block of line %d" % (rel, j + 1, i + 1))
            j += 1
        if j == len(lines):
            raise DocError("%s:%d: BEGIN generated: %s without its END" % (rel, i + 1, view))
        if END.match(lines[j]).group(1) != view:
            raise DocError("%s:%d: END of '%s' closes the block '%s' of line %d"
                           % (rel, j + 1, END.match(lines[j]).group(1), view, i + 1))
        out += [line] + make(root, view, "%s:%d" % (rel, i + 1)) + [lines[j]]
        n += 1
        i = j + 1
    return text, "\n".join(out), n


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("docs", nargs="*", help="docs to rewrite, relative to the root (default: %s)" % ", ".join(DOCS))
    ap.add_argument("--check", action="store_true", help="rewrite nothing; exit 1 when a block is stale")
    ap.add_argument("--root", default=ROOT, help="the checkout (default: this script's)")
    ap.add_argument("--list", action="store_true", help="list the views and their sources")
    a = ap.parse_args(argv)
    if a.list:
        for name in sorted(VIEWS):
            print("%-16s %s" % (name, " ".join(VIEWS[name].__doc__.split())))
        return 0
    stale = 0
    try:
        for rel in a.docs or DOCS:
            old, new, n = rewrite(a.root, rel)
            if old == new:
                print("docs_tables: %s: %d blocks up to date" % (rel, n))
                continue
            if a.check:
                stale += 1
                print("docs_tables: %s: generated blocks differ from their sources (run tools/docs_tables.py):"
                      % rel)
                sys.stdout.writelines(difflib.unified_diff(old.splitlines(True), new.splitlines(True),
                                                           rel + " (committed)", rel + " (generated)", n=1))
            else:
                tmp = os.path.join(a.root, rel + ".tmp")
                with open(tmp, "w", encoding="utf-8") as f:
                    f.write(new)
                os.replace(tmp, os.path.join(a.root, rel))
                print("docs_tables: %s: %d blocks rewritten" % (rel, n))
    except DocError as e:
        print("docs_tables: %s" % e, file=sys.stderr)
        return 2
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
