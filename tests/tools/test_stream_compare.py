#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""tools/stream_compare.py on synthetic campaigns: the same rows give zero
moves and no marked interval; a new campaign whose RMS roll error is the
old one plus 1 deg on every draw is found moved by exactly 1 deg (median
and p95), its interval excluding 0; a new realisation of the same law (an
independent sample) moves within its interval; diverged runs count as
lost; a bad file is refused with its name.

usage: test_stream_compare.py TOOLS_DIR"""

import csv
import os
import subprocess
import sys
import tempfile
import unittest

TOOLS = sys.argv.pop(1)
sys.path.insert(0, TOOLS)
import numpy as np  # noqa: E402

COLS = ["law", "run", "diverged", "rms_phi_deg", "max_phi_deg", "chattering"]


def write(path, rows):
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(COLS)
        for r in rows:
            w.writerow(r)


def campaign(rng, n=200, shift=0.0, lost=()):
    rows = []
    for i in range(n):
        d = 1 if i in lost else 0
        rows.append(["a", i, d, "%.9g" % (2.0 + rng.standard_normal() * 0.3 + shift),
                     "%.9g" % (3.0 + rng.standard_normal() * 0.5), "%.9g" % (0.2 + rng.standard_normal() * 0.01)])
    return rows


def run(old, new):
    p = subprocess.run([sys.executable, os.path.join(TOOLS, "stream_compare.py"), old, new],
                       capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def cells(out):
    row = [ln for ln in out.splitlines() if ln.startswith("| a |")][0]
    return [c.strip() for c in row.strip("|").split("|")][1:]


class StreamCompare(unittest.TestCase):
    def setUp(self):
        self.d = tempfile.mkdtemp()
        self.old = os.path.join(self.d, "old.csv")
        self.new = os.path.join(self.d, "new.csv")

    def test_identical(self):
        rows = campaign(np.random.default_rng(1), lost=(3, 9))
        write(self.old, rows)
        write(self.new, rows)
        rc, out, err = run(self.old, self.new)
        self.assertEqual(rc, 0, err)
        self.assertIn("0 of 5 intervals of NEW - OLD exclude 0", out)
        c = cells(out)
        self.assertTrue(c[0].startswith("2 -> 2 (0, 0)"), c[0])

    def test_shift_is_found(self):
        rng = np.random.default_rng(2)
        rows = campaign(rng)
        shifted = [[r[0], r[1], r[2], "%.9g" % (float(r[3]) + 1.0), r[4], r[5]] for r in rows]
        write(self.old, rows)
        write(self.new, shifted)
        rc, out, err = run(self.old, self.new)
        self.assertEqual(rc, 0, err)
        c = cells(out)
        # median and p95 of x + 1 are those of x plus 1: the interval is (1, 1)
        self.assertTrue(c[1].endswith("(1, 1) *"), c[1])
        self.assertTrue(c[2].endswith("(1, 1) *"), c[2])
        self.assertIn("2 of 5 intervals", out)

    def test_new_realisation_within_interval(self):
        write(self.old, campaign(np.random.default_rng(3)))
        write(self.new, campaign(np.random.default_rng(4)))
        rc, out, err = run(self.old, self.new)
        self.assertEqual(rc, 0, err)
        self.assertNotIn(" *", cells(out)[1])

    def test_bad_file(self):
        with open(self.old, "w", encoding="utf-8") as fh:
            fh.write("a,b\n1,2\n")
        write(self.new, campaign(np.random.default_rng(5)))
        rc, out, err = run(self.old, self.new)
        self.assertNotEqual(rc, 0)
        self.assertIn(self.old, err)
        self.assertIn("not a smc_mc runs.csv", err)


if __name__ == "__main__":
    unittest.main()
