#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""tools/smc_tune.py and scripts/tune.sh against a stand-in smc_mc
(fake_smc_mc.py, closed-form metrics): one test per class of failure
(docs/TUNING.md section 3): unwritable outputs, a signal mid-search, resume,
a NaN objective, an infeasible law's exit and what tune.sh merges, bad
options; and that CMA-ES improves a known objective deterministically.

usage: test_tune_failures.py TOOLS_DIR CONF_DIR SCRIPTS_DIR WORK_DIR"""

import json
import os
import shutil
import signal
import stat
import subprocess
import sys
import time
import unittest

TOOLS, CONF, SCRIPTS, WORK = sys.argv[1:5]
del sys.argv[1:5]
HERE = os.path.dirname(os.path.abspath(__file__))
FAKE = os.path.join(WORK, "fake_smc_mc")


def setUpModule():
    os.makedirs(WORK, exist_ok=True)
    with open(FAKE, "w") as f:  # an executable the tuner can run as smc_mc
        f.write("#!/bin/sh\nexec %s %s \"$@\"\n" % (sys.executable, os.path.join(HERE, "fake_smc_mc.py")))
    os.chmod(FAKE, os.stat(FAKE).st_mode | stat.S_IXUSR)


def cmd(out, *extra):
    return [sys.executable, os.path.join(TOOLS, "smc_tune.py"), "--smc-mc", FAKE,
            "--scenario", os.path.join(CONF, "mc_paper.ini"), "--law", "smc", "--train-runs", "3",
            "--stress-runs", "2", "--scales", "0.02,1", "--stress-scales", "1", "--evals", "12",
            "--out", out] + list(extra)


def run(out, *extra, env=None):
    e = dict(os.environ, **(env or {}))
    return subprocess.run(cmd(out, *extra), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, env=e)


def fresh(name):
    d = os.path.join(WORK, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    return d


def no_traceback(test, p):
    test.assertNotIn("Traceback", p.stderr)


class Search(unittest.TestCase):
    def test_improves_and_is_deterministic(self):
        d = fresh("det")
        a, b = os.path.join(d, "a.ini"), os.path.join(d, "b.ini")
        p = run(a)
        self.assertEqual(p.returncode, 0, p.stderr)
        q = run(b)
        self.assertEqual(q.returncode, 0, q.stderr)
        with open(os.path.join(d, "a.json")) as f:
            rec = json.load(f)
        self.assertEqual(rec["evals"], 12)
        self.assertLess(rec["best"]["J"], rec["start"]["J"])
        with open(a) as fa, open(b) as fb:
            self.assertEqual(fa.read().splitlines()[1:], fb.read().splitlines()[1:])
        with open(a) as f:
            self.assertIn("[law.smc]", f.read())


class UnwritableOutputs(unittest.TestCase):
    def test_missing_directory_refused_before_any_evaluation(self):
        d = fresh("unw")
        calls = os.path.join(d, "calls")
        p = run(os.path.join(d, "no", "such", "x.ini"), env={"FAKE_CALLS": calls})
        self.assertEqual(p.returncode, 2)
        self.assertIn("--out", p.stderr)
        self.assertIn("does not exist", p.stderr)
        self.assertFalse(os.path.exists(calls), "smc_mc ran before the output check")
        self.assertFalse(os.path.exists(os.path.join(d, "no")), "created a directory tree")
        no_traceback(self, p)

    def test_directory_as_json_refused(self):
        d = fresh("unw2")
        p = run(os.path.join(d, "x.ini"), "--json", d)
        self.assertEqual(p.returncode, 2)
        self.assertIn("--json", p.stderr)
        no_traceback(self, p)


class Signal(unittest.TestCase):
    def test_sigterm_keeps_best_and_history(self):
        d = fresh("sig")
        out = os.path.join(d, "x.ini")
        pr = subprocess.Popen(cmd(out, "--evals", "200"), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              universal_newlines=True, env=dict(os.environ, FAKE_SLEEP="0.05"))
        state = os.path.join(d, "x.state.json")
        t0 = time.monotonic()
        while time.monotonic() - t0 < 60:  # wait for a few evaluations
            time.sleep(0.2)
            try:
                with open(state) as f:
                    if len(json.load(f)["history"]) >= 3:
                        break
            except (OSError, ValueError):
                pass
        pr.send_signal(signal.SIGTERM)
        _, err = pr.communicate(timeout=60)
        self.assertEqual(pr.returncode, 143, err)
        self.assertNotIn("Traceback", err)
        with open(os.path.join(d, "x.json")) as f:
            rec = json.load(f)
        self.assertTrue(rec["status"].startswith("interrupted"))
        self.assertGreaterEqual(len(rec["history"]), 3)
        self.assertLess(len(rec["history"]), 200)
        self.assertTrue(os.path.exists(out), "best feasible gains so far not written")


class Resume(unittest.TestCase):
    def test_resume_continues_to_the_same_result(self):
        d = fresh("res")
        full = os.path.join(d, "full.ini")
        self.assertEqual(run(full).returncode, 0)
        part = os.path.join(d, "part.ini")
        p = run(part, "--evals", "5")
        self.assertEqual(p.returncode, 0, p.stderr)
        calls = os.path.join(d, "calls")
        q = run(part, "--resume", env={"FAKE_CALLS": calls})  # budget 12 now: 7 more evaluations
        self.assertEqual(q.returncode, 0, q.stderr)
        with open(calls) as f:
            n = sum(1 for line in f if line.strip() == "smc")
        conds = 3  # 2 scales + 1 stress scale per evaluation
        self.assertEqual(n, 7 * conds, "resume re-ran recorded evaluations")
        with open(full) as fa, open(part) as fb:
            self.assertEqual(fa.read().splitlines()[1:], fb.read().splitlines()[1:])

    def test_resume_with_other_options_refused(self):
        d = fresh("res2")
        out = os.path.join(d, "x.ini")
        self.assertEqual(run(out, "--evals", "3").returncode, 0)
        p = run(out, "--resume", "--train-runs", "4")
        self.assertEqual(p.returncode, 2)
        self.assertIn("other options", p.stderr)
        p = run(os.path.join(d, "none.ini"), "--resume")
        self.assertEqual(p.returncode, 2)
        self.assertIn("does not exist", p.stderr)


class NanObjective(unittest.TestCase):
    def test_nan_is_a_failure_never_feasible(self):
        d = fresh("nan")
        out = os.path.join(d, "x.ini")
        p = run(out, "--evals", "4", env={"FAKE_MODE": "nan"})
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertFalse(os.path.exists(out))
        with open(os.path.join(d, "x.json")) as f:
            rec = json.load(f)
        self.assertFalse(any(h["feasible"] for h in rec["history"]))
        self.assertIn("non-finite", json.dumps(rec["best"]["why"]))
        no_traceback(self, p)


class Infeasible(unittest.TestCase):
    def test_exit_1_and_earlier_gains_untouched(self):
        d = fresh("inf")
        out = os.path.join(d, "x.ini")
        with open(out, "w") as f:
            f.write("[law.smc]\nctrl.mu = 6\n")
        p = run(out, "--evals", "4", env={"FAKE_MODE": "chatter"})
        self.assertEqual(p.returncode, 1)
        self.assertIn("INFEASIBLE", p.stderr)
        with open(out) as f:
            self.assertEqual(f.read(), "[law.smc]\nctrl.mu = 6\n")

    def test_lost_draws_infeasible(self):
        d = fresh("lost")
        p = run(os.path.join(d, "x.ini"), "--evals", "3", env={"FAKE_MODE": "lost"})
        self.assertEqual(p.returncode, 1)
        no_traceback(self, p)

    def test_tune_sh_merges_nothing_infeasible(self):
        d = fresh("tunesh")
        build = os.path.join(d, "build")
        os.makedirs(os.path.join(build, "sw", "sitl"))
        shutil.copy(FAKE, os.path.join(build, "sw", "sitl", "smc_mc"))
        env = dict(os.environ, TUNE_LAWS="smc pid", FAKE_MODE="chatter", FAKE_BAD_LAWS="pid",
                   PYTHON=sys.executable, TUNE_ARGS="--train-runs 2 --stress-runs 1 --scales 0.02 "
                   "--stress-scales 0.02 --start-tries 1")
        p = subprocess.run(["bash", os.path.join(SCRIPTS, "tune.sh"), build, os.path.join(d, "out"), "3"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, env=env)
        self.assertEqual(p.returncode, 1, p.stderr)  # a law ended infeasible
        with open(os.path.join(d, "out", "sections.ini")) as f:
            sec = f.read()
        self.assertIn("[law.smc]", sec)
        self.assertNotIn("[law.pid]", sec)
        self.assertIn("pid", p.stderr)


class SmcMcFails(unittest.TestCase):
    def test_smc_mc_failure_is_exit_3_with_the_state_kept(self):
        d = fresh("crash")
        out = os.path.join(d, "x.ini")
        calls = os.path.join(d, "calls")
        # the reference campaigns and a few evaluations pass, then smc_mc fails
        p = run(out, env={"FAKE_MODE": "crash", "FAKE_CALLS": calls, "FAKE_CRASH_AFTER": "12"})
        self.assertEqual(p.returncode, 3, "rc %d %s" % (p.returncode, p.stderr))
        self.assertIn("--resume", p.stderr)
        no_traceback(self, p)
        self.assertFalse(os.path.exists(out))
        state = os.path.splitext(out)[0] + ".state.json"
        self.assertTrue(os.path.exists(state), "no state kept")
        # a smc_mc that dies on the very first (reference) campaign: the same
        os.remove(calls)
        p = run(os.path.join(d, "y.ini"), env={"FAKE_MODE": "crash", "FAKE_CALLS": calls})
        self.assertEqual(p.returncode, 3, "rc %d %s" % (p.returncode, p.stderr))
        self.assertIn("signal 6", p.stderr)
        no_traceback(self, p)


class BadOptions(unittest.TestCase):
    def test_refused_with_a_clear_message(self):
        d = fresh("bad")
        out = os.path.join(d, "x.ini")
        for extra, word in ((("--evals", "0"), "--evals"), (("--sigma0", "nan"), "--sigma0"),
                            (("--duration", "-1"), "--duration"), (("--train-runs", "abc"), "--train-runs"),
                            (("--scales", "0.02,-1"), "--scales"), (("--law", "nosuch"), "nosuch"),
                            (("--scenario", os.path.join(d, "none.ini")), "none.ini"),
                            (("--smc-mc", os.path.join(d, "none")), "--smc-mc")):
            p = run(out, *extra)
            self.assertEqual(p.returncode, 2, "%s: rc %d %s" % (extra, p.returncode, p.stderr))
            self.assertIn(word, p.stderr, extra)
            no_traceback(self, p)
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main(verbosity=2)
