#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""tools/smc_tune.py with a tiny budget on the real smc_mc: from the paper's
SMC gains it must not end worse than its start, stay deterministic (same
bytes twice), write a [law.smc] section that smc_sitl loads, and refuse bad
input with exit 2 (the failure classes: test_tune_failures.py).

usage: test_smc_tune.py TOOLS_DIR SMC_MC SMC_SITL CONF_DIR WORK_DIR"""

import json
import os
import subprocess
import sys

TOOLS, MC, SITL, CONF, WORK = sys.argv[1:6]
os.makedirs(WORK, exist_ok=True)
START = os.path.join(WORK, "start.ini")
with open(START, "w") as f:  # the paper's gains, per axis
    f.write("[law.smc]\nctrl.phi_bl = 1\nctrl.mu_phi = 6\nctrl.mu_theta = 6\nctrl.mu_psi = 6\n"
            "ctrl.lambda_phi = 5\nctrl.lambda_theta = 5\nctrl.lambda_psi = 5\n")


def tune(out, *extra):
    cmd = [sys.executable, os.path.join(TOOLS, "smc_tune.py"), "--smc-mc", MC,
           "--scenario", os.path.join(CONF, "mc_paper.ini"), "--law", "smc", "--start", START,
           "--train-runs", "4", "--stress-runs", "2", "--duration", "3", "--evals", "10",
           "--scales", "0.02", "--stress-scales", "0.02", "--jobs", "1", "--out", out] + list(extra)
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)


def check(cond, msg):
    if not cond:
        print("FAIL: " + msg)
        sys.exit(1)


a, b = os.path.join(WORK, "a.ini"), os.path.join(WORK, "b.ini")
p = tune(a)
check(p.returncode == 0, "tuner failed or infeasible: %s" % p.stderr)
with open(os.path.join(WORK, "a.json")) as f:
    rec = json.load(f)
check(rec["evals"] <= 10, "budget exceeded: %d" % rec["evals"])
check(rec["best"]["J"] <= rec["start"]["J"], "worse than start: %g -> %g" % (rec["start"]["J"], rec["best"]["J"]))
check(rec["best"]["feasible"] and len(rec["history"]) == 10, "history: %r" % rec["history"][-1])
check(tune(b).returncode == p.returncode, "second run differs in status")
with open(a) as fa, open(b) as fb:
    la, lb = fa.read().splitlines(), fb.read().splitlines()
check(la[1:] == lb[1:], "not deterministic:\n%s\n%s" % (la, lb))  # line 0 holds the wall time
with open(os.path.join(CONF, "paper.ini")) as f:
    base = f.read()
combo = os.path.join(WORK, "combo.ini")
with open(combo, "w") as f:
    f.write(base + "\n" + "\n".join(la) + "\n")
q = subprocess.run([SITL, "--scenario", combo, "--print-scenario"], stdout=subprocess.PIPE,
                   stderr=subprocess.PIPE, universal_newlines=True)
check(q.returncode == 0 and "[law.smc]" in q.stdout and "ctrl.mu_phi = " in q.stdout,
      "tuned INI does not load: %s" % q.stderr)
r = tune(os.path.join(WORK, "x.ini"), "--law", "nosuch", "--start", "design")
check(r.returncode == 2 and "nosuch" in r.stderr, "bad law: rc %d, %s" % (r.returncode, r.stderr))
print("ok: J %.4g -> %.4g in %d evaluations" % (rec["start"]["J"], rec["best"]["J"], rec["evals"]))
