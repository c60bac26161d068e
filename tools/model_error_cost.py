#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""What a wrong inertia in the controller's model costs each law (the
measurement behind docs/TUNING.md section 1, "Online estimate"):

    model_error_cost.py --sitl build/sw/sitl/smc_sitl [--scenario conf/sitl/tuned.ini]
                        [--scales 0.6,1.4] [--seeds 5] [--laws smc,ntsmc,...]

For each law and seed, flies the scenario (default: tuned.ini's step in
18 m/s wind with gust, every law with its tuned gains) with the controller's
ctrl.Jxx, Jyy, Jzz equal to the plant's and scaled by each factor, and
prints the ratio of the tracking errors (RMS over the axes of the per-axis
RMS error, as tools/identify_demo.py), wrong / right, median and max over
the seeds. An online effectiveness estimate can win at most what this
ratio loses. Exit 2 when smc_sitl refuses a run (its message), 1 when a
reference run diverges.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

LAWS = ("smc", "ntsmc", "svntsmc_fa", "smc_dob", "ntsmc_dob", "svntsmc_dob", "pid", "indi")


def plant_inertias(exe, ini):
    """The scenario's plant.Jxx, Jyy, Jzz (smc_sitl --print-scenario resolves the defaults)."""
    p = subprocess.run([exe, "--scenario", ini, "--print-scenario"], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, universal_newlines=True)
    if p.returncode != 0:
        raise SystemExit("model_error_cost: %s" % p.stderr.strip())
    sec, J = None, {}
    for line in p.stdout.splitlines():
        s = line.split("#")[0].strip()
        if s.startswith("["):
            sec = s.strip("[]")
        elif sec == "plant" and "=" in s:
            k, v = (x.strip() for x in s.split("=", 1))
            if k in ("Jxx", "Jyy", "Jzz"):
                J[k] = float(v)
    if len(J) != 3:
        raise SystemExit("model_error_cost: %s: no plant.Jxx, Jyy, Jzz in the resolved scenario" % ini)
    return J


def tracking(exe, ini, law, J, scale, seed, js):
    sets = ["run.law=" + law, "run.seed=%d" % seed] + ["ctrl.%s=%.9g" % (k, v * scale) for k, v in J.items()]
    cmd = [exe, "--scenario", ini, "--quiet", "--summary", js] + sum((["--set", x] for x in sets), [])
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    if p.returncode == 2:
        raise SystemExit("model_error_cost: smc_sitl refused %s: %s" % (" ".join(sets), p.stderr.strip()))
    with open(js) as f:
        s = json.load(f)
    if s["diverged"]:
        return math.inf
    return math.sqrt(sum(s[a]["rms_err_deg"] ** 2 for a in ("phi", "theta", "psi")) / 3.0)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sitl", required=True)
    ap.add_argument("--scenario", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..",
                                                       "conf", "sitl", "tuned.ini"))
    ap.add_argument("--scales", default="0.6,1.4")
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--laws", default=",".join(LAWS))
    a = ap.parse_args(argv)
    try:
        scales = [float(x) for x in a.scales.split(",") if x]
    except ValueError:
        print("model_error_cost: --scales %r: expected numbers" % a.scales, file=sys.stderr)
        return 2
    if not scales or not all(math.isfinite(s) and s > 0 for s in scales) or a.seeds < 1:
        print("model_error_cost: --scales %r / --seeds %d: need factors > 0 and seeds >= 1" % (a.scales, a.seeds),
              file=sys.stderr)
        return 2
    J = plant_inertias(a.sitl, a.scenario)
    with tempfile.TemporaryDirectory() as tmp:
        js = os.path.join(tmp, "s.json")
        print("| law | " + " | ".join("J x %g: median, max" % s for s in scales) + " |")
        print("|---|" + "---|" * len(scales))
        for law in a.laws.split(","):
            ref = [tracking(a.sitl, a.scenario, law, J, 1.0, k, js) for k in range(1, a.seeds + 1)]
            if not all(math.isfinite(r) and r > 0 for r in ref):
                print("model_error_cost: %s diverged with the right model" % law, file=sys.stderr)
                return 1
            cells = []
            for s in scales:
                r = [tracking(a.sitl, a.scenario, law, J, s, k, js) / ref[k - 1] for k in range(1, a.seeds + 1)]
                cells.append("%.3f, %.3f" % (float(np.median(r)), max(r)))
            print("| %s | %s |" % (law, " | ".join(cells)), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
