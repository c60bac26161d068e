#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""tools/tuning_report.py against the stand-in smc_mc (fake_smc_mc.py):
issue 19's refusals (a binary scenario file, an --out whose parent does not
exist: one clear line, exit 2, no tree created) and a small report whose
best law is chosen on the training draws and compared by paired intervals.

usage: test_tuning_report.py TOOLS_DIR WORK_DIR"""

import os
import shutil
import stat
import subprocess
import sys
import unittest

TOOLS, WORK = sys.argv[1:3]
del sys.argv[1:3]
HERE = os.path.dirname(os.path.abspath(__file__))
FAKE = os.path.join(WORK, "fake_smc_mc")
SCEN = os.path.join(WORK, "camp.ini")


def setUpModule():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    with open(FAKE, "w") as f:
        f.write("#!/bin/sh\nexec %s %s \"$@\"\n" % (sys.executable, os.path.join(HERE, "fake_smc_mc.py")))
    os.chmod(FAKE, os.stat(FAKE).st_mode | stat.S_IXUSR)
    with open(SCEN, "w") as f:  # smc far from the fake's optimum, ntsmc at it: ntsmc must be chosen
        f.write("[run]\nduration = 10\n[mc]\nlaws = smc,ntsmc,pid,indi\n"
                "[law.smc]\nctrl.mu = 9\n[law.ntsmc]\nctrl.mu = 1\n[law.indi]\nindi.kp = 2\n")


def report(*extra):
    cmd = [sys.executable, os.path.join(TOOLS, "tuning_report.py"), "--smc-mc", FAKE, "--scenario", SCEN,
           "--runs", "20", "--train-runs", "4", "--boot", "200", "--scales", "0.02,1"] + list(extra)
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)


class Refusals(unittest.TestCase):
    def test_binary_scenario(self):
        b = os.path.join(WORK, "bin.ini")
        with open(b, "wb") as f:
            f.write(b"[run]\n\x00\x01\xff garbage")
        p = report("--scenario", b, "--out", os.path.join(WORK, "o1"))
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn("not a text INI file", p.stderr)
        self.assertNotIn("Traceback", p.stderr)

    def test_out_tree_not_created(self):
        p = report("--out", os.path.join(WORK, "a", "b", "c"))
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn("does not exist", p.stderr)
        self.assertFalse(os.path.exists(os.path.join(WORK, "a")))
        self.assertNotIn("Traceback", p.stderr)

    def test_bad_scales(self):
        p = report("--scales", "0.02,nan", "--out", os.path.join(WORK, "o2"))
        self.assertEqual(p.returncode, 2)
        self.assertIn("--scales", p.stderr)


class Report(unittest.TestCase):
    def test_best_on_training_and_paired(self):
        eq = os.path.join(WORK, "eq.ini")
        with open(eq, "w") as f:
            f.write("[law.indi]\nindi.kp = 1\n")
        out = os.path.join(WORK, "rep")
        p = report("--out", out, "--equivalent-ini", eq)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(os.path.join(out, "tables.md")) as f:
            t = f.read()
        self.assertIn("TRAINING draws", t)
        self.assertIn("**ntsmc**", t)
        self.assertIn("Paired differences", t)
        # fake: ntsmc and indi_eq sit at the optimum (same rms), indi (kp 2) is worse on every draw
        self.assertIn("| indi | median RMS roll (deg) |", t)
        self.assertIn("ntsmc better", t)
        self.assertIn("| indi_eq | median RMS roll (deg) | 1.10 | 1.10 | 0.00 [0.00, 0.00] | no claim |", t)
        self.assertTrue(os.path.exists(os.path.join(out, "aero_1", "runs_indi_eq.csv")))


if __name__ == "__main__":
    unittest.main(verbosity=2)
