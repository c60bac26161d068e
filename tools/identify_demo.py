#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Monte Carlo demonstration of the identify-then-design path
(docs/TUNING.md section 1), in the SITL:

  1. draw vehicles: plant.Jxx, Jyy, Jzz each x U(0.6, 1.4) (+-40 %),
     plant.motor_tau = 20 ms x 2^U(-1, 1) (0.5x to 2x), CoM offset plant.c
     in U(0.01, 0.05) m; the controller keeps the guessed (paper's) model and
     the gains of conf/sitl/identify.ini;
  2. fly conf/sitl/identify.ini on each, identify (tools/smc_identify.py),
     and record the relative errors of Jxx, Jyy, Jzz and motor_tau;
  3. on held-out vehicles (a second, independent draw), design every law's
     gains twice with tools/smc_design.py, from the identified model and
     from the true one (the controller's model ctrl.J*, ctrl.c and INDI's
     actuator lag set from the same model), and fly the step-in-wind
     scenario conf/sitl/tuned.ini (without its tuned sections, its own
     wind seed) with each: tracking error = RMS over the three axes of the
     per-axis RMS attitude error.

    identify_demo.py --sitl build/sw/sitl/smc_sitl --out DIR [--n 40] [--n-eval 20] [--seed 1] [--check]

Writes DIR/ident.csv (per vehicle: truth, identified, errors),
DIR/tracking.csv (per held-out vehicle and law: both errors, their ratio)
and DIR/summary.json; --check exits 1 unless the medians are within 10 %
and the 95th percentiles within 20 % (J, motor_tau) and every law's median
tracking ratio is at most 1.10.
"""

import argparse
import json
import math
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sitl_facts  # noqa: E402
import smc_design  # noqa: E402
import smc_identify  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
IDENT_INI = os.path.join(ROOT, "conf", "sitl", "identify.ini")
EVAL_INI = os.path.join(ROOT, "conf", "sitl", "tuned.ini")
MOTOR_TAU = 0.02  # s: the centre of the drawn rotor lags (the simulator's default, 0, is no lag)


def nominal(exe):
    """The vehicles are drawn around the simulator's plant defaults (the
    paper's vehicle, smc_sitl --describe), the rotor lag around MOTOR_TAU; the
    identification uses the mass of the plant identify.ini flies."""
    try:
        p = sitl_facts.plant_defaults(exe)
    except sitl_facts.FactsError as e:
        raise SystemExit("identify_demo: %s" % e)
    q = subprocess.run([exe, "--scenario", IDENT_INI, "--print-scenario"], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, universal_newlines=True)
    mass = None
    section = ""
    for line in q.stdout.splitlines():
        s = line.split("#", 1)[0].strip()
        if s.startswith("["):
            section = s
        elif section == "[plant]" and "=" in s and s.split("=", 1)[0].strip() == "m":
            mass = float(s.split("=", 1)[1])
    if q.returncode != 0 or mass is None:
        raise SystemExit("identify_demo: %s --scenario %s --print-scenario: no plant.m (%s)"
                         % (exe, IDENT_INI, q.stderr.strip()[:200]))
    return mass, {"Jxx": p["Jxx"], "Jyy": p["Jyy"], "Jzz": p["Jzz"], "motor_tau": MOTOR_TAU}


def draw(rng, n, nom):
    out = []
    for _ in range(n):
        v = {k: nom[k] * rng.uniform(0.6, 1.4) for k in ("Jxx", "Jyy", "Jzz")}
        v["motor_tau"] = nom["motor_tau"] * 2.0 ** rng.uniform(-1.0, 1.0)
        v["c"] = rng.uniform(0.01, 0.05)
        out.append(v)
    return out


def sitl(exe, ini, sets, log=None, summary=None):
    cmd = [exe, "--scenario", ini, "--quiet"]
    for kv in sets:
        cmd += ["--set", kv]
    if log:
        cmd += ["--out", log]
    if summary:
        cmd += ["--summary", summary]
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)


def plant_sets(v):
    return ["plant.%s=%.9g" % (k, v[k]) for k in ("Jxx", "Jyy", "Jzz", "motor_tau", "c")]


def identify_one(exe, v, work, k, mass):
    log = os.path.join(work, "ident_%03d.csv" % k)
    p = sitl(exe, IDENT_INI, plant_sets(v), log=log)
    if p.returncode != 0:
        return None, "smc_sitl exit %d: %s" % (p.returncode, p.stderr.strip())
    try:
        model, _ = smc_identify.identify(log, mass)
    except smc_identify.IdentError as e:
        return None, str(e)
    finally:
        os.remove(log)
    return {k2: model[k2][0] for k2 in ("Jxx", "Jyy", "Jzz", "motor_tau", "c")}, None


def eval_scenario(work):
    """tuned.ini without its [law.*] sections (the designs replace them)."""
    out, skip = [], False
    with open(EVAL_INI) as f:
        for line in f:
            s = line.strip()
            if s.startswith("["):
                skip = s.startswith("[law.")
            if not skip:
                out.append(line)
    path = os.path.join(work, "eval.ini")
    with open(path, "w") as f:
        f.write("".join(out))
    return path


def design_sets(model, law, ini):
    v = smc_design.vehicle_defaults()
    smc_design.read_scenario(ini, v)
    for k in ("Jxx", "Jyy", "Jzz", "c"):
        v[k] = model[k]
    v["motor_tau"] = max(model["motor_tau"], 1e-3)
    g = smc_design.design(v)
    sets = [ln.replace(" = ", "=") for ln in smc_design.law_lines(law, g[law])]
    sets += ["ctrl.%s=%.9g" % (k, model[k]) for k in ("Jxx", "Jyy", "Jzz", "c")]
    return sets + ["indi.act_tau=%.9g" % model["motor_tau"], "run.law=" + law]


def tracking(exe, ini, truth, model, law, work, seed):
    js = os.path.join(work, "s.json")
    p = sitl(exe, ini, plant_sets(truth) + design_sets(model, law, ini) + ["run.seed=%d" % seed], summary=js)
    if p.returncode == 2:
        raise RuntimeError("smc_sitl refused: %s" % p.stderr.strip())
    with open(js) as f:
        s = json.load(f)
    if s["diverged"]:
        return math.inf
    return math.sqrt(sum(s[a]["rms_err_deg"] ** 2 for a in ("phi", "theta", "psi")) / 3.0)


def pct(x, q):
    return float(np.percentile(np.asarray(x), q))


def run(a):
    os.makedirs(a.out, exist_ok=True)
    rng = np.random.default_rng(a.seed)
    mass, nom = nominal(a.sitl)
    train, held = draw(rng, a.n, nom), draw(rng, a.n_eval, nom)
    keys = ("Jxx", "Jyy", "Jzz", "motor_tau")
    errs, refused, rows = {k: [] for k in keys}, [], []
    for k, v in enumerate(train):
        m, why = identify_one(a.sitl, v, a.out, k, mass)
        if m is None:
            refused.append("vehicle %d: %s" % (k, why))
            continue
        e = {kk: (m[kk] - v[kk]) / v[kk] for kk in keys}
        for kk in keys:
            errs[kk].append(abs(e[kk]))
        rows.append([k] + [v[kk] for kk in keys + ("c",)] + [m[kk] for kk in keys + ("c",)] + [e[kk] for kk in keys])
    with open(os.path.join(a.out, "ident.csv"), "w") as f:
        f.write("vehicle," + ",".join("true_" + k for k in keys + ("c",)) + ","
                + ",".join("id_" + k for k in keys + ("c",)) + "," + ",".join("err_" + k for k in keys) + "\n")
        for r in rows:
            f.write(",".join("%.6g" % x for x in r) + "\n")
    ident = {k: {"median": pct(errs[k], 50), "p95": pct(errs[k], 95), "max": max(errs[k])} for k in keys} \
        if rows else {}
    ini = eval_scenario(a.out)
    ratios = {law: [] for law in a.laws}
    with open(os.path.join(a.out, "tracking.csv"), "w") as f:
        f.write("vehicle,law,err_true_deg,err_ident_deg,ratio\n")
        for k, v in enumerate(held):
            m, why = identify_one(a.sitl, v, a.out, 1000 + k, mass)
            if m is None:
                refused.append("held-out vehicle %d: %s" % (k, why))
                continue
            for law in a.laws:
                et = tracking(a.sitl, ini, v, v, law, a.out, 1000 + k)
                ei = tracking(a.sitl, ini, v, m, law, a.out, 1000 + k)
                r = ei / et if math.isfinite(et) and et > 0 else math.nan
                ratios[law].append(r)
                f.write("%d,%s,%.6g,%.6g,%.6g\n" % (k, law, et, ei, r))
    track = {law: {"median_ratio": pct(r, 50), "p95_ratio": pct(r, 95), "max_ratio": max(r), "n": len(r)}
             for law, r in ratios.items() if r}
    summ = {"n_vehicles": a.n, "n_identified": len(rows), "n_held_out": a.n_eval, "seed": a.seed,
            "refused": refused, "ident_rel_error": ident, "tracking_ratio_ident_over_true": track}
    with open(os.path.join(a.out, "summary.json"), "w") as f:
        json.dump(summ, f, indent=2, sort_keys=True)
    return summ


def report(s):
    print("identification over %d of %d vehicles (relative error |id - true| / true):"
          % (s["n_identified"], s["n_vehicles"]))
    for k, e in s["ident_rel_error"].items():
        print("  %-9s median %.4f  p95 %.4f  max %.4f" % (k, e["median"], e["p95"], e["max"]))
    print("tracking error ratio, gains from the identified / from the true model (%d held-out vehicles):"
          % s["n_held_out"])
    for law, t in s["tracking_ratio_ident_over_true"].items():
        print("  %-12s median %.4f  p95 %.4f  max %.4f" % (law, t["median_ratio"], t["p95_ratio"], t["max_ratio"]))
    for r in s["refused"]:
        print("  refused: %s" % r)


def check(s):
    bad = list(s["refused"])
    for k, e in s["ident_rel_error"].items():
        if not (e["median"] <= 0.10 and e["p95"] <= 0.20):
            bad.append("%s: median %.3g, p95 %.3g (need <= 0.10, <= 0.20)" % (k, e["median"], e["p95"]))
    for law, t in s["tracking_ratio_ident_over_true"].items():
        if not t["median_ratio"] <= 1.10:
            bad.append("%s: median tracking ratio %.4g > 1.10" % (law, t["median_ratio"]))
    if not s["ident_rel_error"] or not s["tracking_ratio_ident_over_true"]:
        bad.append("nothing identified or compared")
    for b in bad:
        print("identify_demo: FAIL: %s" % b, file=sys.stderr)
    return 1 if bad else 0


def main(argv=None):
    pre = argparse.ArgumentParser(add_help=False)
    pre.add_argument("--sitl")
    known, _ = pre.parse_known_args(argv)
    if known.sitl:  # the design rule reads its defaults from this executable's --describe
        os.environ["SMC_SITL"] = known.sitl
    LAWS = smc_design.laws()  # noqa: N806 (the designed laws, from the simulator)
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sitl", required=True, help="the smc_sitl executable")
    ap.add_argument("--out", required=True, help="output directory")
    ap.add_argument("--n", type=int, default=40, help="vehicles identified")
    ap.add_argument("--n-eval", type=int, default=20, help="held-out vehicles of the tracking comparison")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--laws", default=",".join(LAWS))
    ap.add_argument("--check", action="store_true", help="exit 1 unless the thresholds hold")
    a = ap.parse_args(argv)
    a.laws = [x for x in a.laws.split(",") if x]
    for law in a.laws:
        if law not in LAWS:
            ap.error("--laws: unknown law %r (valid: %s)" % (law, ", ".join(LAWS)))
    if a.n < 1 or a.n_eval < 1:
        ap.error("--n and --n-eval must be >= 1")
    s = run(a)
    report(s)
    return check(s) if a.check else 0


if __name__ == "__main__":
    sys.exit(main())
