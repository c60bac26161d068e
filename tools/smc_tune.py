#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Gain tuner over build/sw/sitl/smc_mc (docs/TUNING.md section 3).

Searches one law's gains (any law, the baselines included: same search, same
budget, same per-axis keys) with a deterministic compass search in log
space from a start point (default: tools/smc_design.py's rule), on
  - a TRAINING set: --train-runs Monte Carlo draws of the scenario, seed
    --train-seed, --duration s each;
  - a STRESS set: --stress-runs draws with the CoM fixed closest to the
    pivot, plant.c = c (1 - mc.c_spread), the controller keeping the nominal c
    (the draws that lose the paper's laws, docs/ROBUSTNESS.md);
under constraints: no lost draw, no rotor saturation, median chattering of
the training set <= --chatter-max (default: the paper-gains PID's on the
same training draws). Objective (deg): training median + p95 RMS roll error
+ p95 max roll error after 1 s, plus stress p95 RMS + p95 max error, plus
the training p95 max pitch and yaw errors after 1 s.
Then reports the tuned gains on HELD-OUT draws (--holdout-seed, full
scenario duration). Writes a [law.NAME] section (sitl_law_sets.h) and a
JSON record of the search.
"""

import argparse
import json
import math
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import smc_campaign as mc  # noqa: E402
import smc_design  # noqa: E402

FIXED_KEYS = ("ctrl.alpha", "ctrl.beta")  # odd integers: not searched
INFEASIBLE = 1000.0


class TuneError(RuntimeError):
    pass


def start_point(args, law):
    if args.start == "design":
        v = smc_design.vehicle_defaults()
        smc_design.read_scenario(args.scenario, v)
        return mc.parse_section(smc_design.ini_block(smc_design.design(v), [law]), law)
    with open(args.start) as f:
        return mc.parse_section(f.read(), law)


def section_text(law, params):
    lines = ["[law.%s]" % law]
    for k, v in params:
        lines.append("%s = %d" % (k, v) if k in FIXED_KEYS else "%s = %.6g" % (k, v))
    return "\n".join(lines) + "\n"


class Evaluator:
    """Runs the training and stress sets for a candidate; caches by gains."""

    def __init__(self, args, law):
        self.args, self.law = args, law
        with open(args.scenario) as f:
            self.base = f.read()
        self.cache = {}
        self.count = 0
        c_nom, c_spread = scenario_c(self.base)
        common = list(args.set) + ["run.duration=%g" % args.duration]
        self.train_sets = common
        self.stress_sets = common + ["ctrl.c=%.9g" % c_nom, "plant.c=%.9g" % (c_nom * (1.0 - c_spread)),
                                     "mc.c_spread=0"]

    def _campaign(self, law, text, runs, seed, sets):
        fd, path = tempfile.mkstemp(prefix="smc_tune_", suffix=".ini")
        with os.fdopen(fd, "w") as f:
            f.write(self.base + "\n" + text)
        try:
            rows = mc.run_smc_mc(self.args.smc_mc, path, [law], runs, seed, sets, self.args.jobs)
        finally:
            os.remove(path)
        return mc.law_stats(rows, law)

    def stats(self, params, law=None, text=None):
        law = law or self.law
        text = section_text(law, params) if text is None else text
        a = self.args
        tr = self._campaign(law, text, a.train_runs, a.train_seed, self.train_sets)
        st = self._campaign(law, text, a.stress_runs, a.stress_seed, self.stress_sets)
        return tr, st

    def __call__(self, params, chatter_max):
        key = tuple(round(v, 9) for _, v in params)
        if key in self.cache:
            return self.cache[key]
        self.count += 1
        try:
            tr, st = self.stats(params)
        except mc.CampaignError as e:
            res = {"J": INFEASIBLE * 10, "feasible": False, "why": str(e)[-200:]}
            self.cache[key] = res
            return res
        res = score(tr, st, chatter_max)
        self.cache[key] = res
        return res


def scenario_c(text):
    """Nominal plant.c and mc.c_spread of the scenario text (defaults of the SITL)."""
    c, spread, sec = 0.03, 0.5, None
    for raw in text.splitlines():
        line = raw.split("#")[0].strip()
        if line.startswith("["):
            sec = line.strip("[]").strip()
        elif "=" in line:
            k, v = (x.strip() for x in line.split("=", 1))
            if sec == "plant" and k == "c":
                c = float(v)
            elif sec == "mc" and k == "c_spread":
                spread = float(v)
    return c, spread


def score(tr, st, chatter_max):
    perf = tr["rms_med"] + tr["rms_p95"] + tr["max_p95"] + st["rms_p95"] + st["max_p95"]
    # Pitch and yaw are held at 0 in this experiment; without these terms the
    # search buys roll gain with chattering budget taken from near-zero pitch
    # and yaw gains (it did: INDI kp_theta 3.8 1/s^2), a vehicle nobody flies.
    perf += tr["max_theta_p95"] + tr["max_psi_p95"]
    viol = (tr["lost"] + st["lost"]) + 10.0 * (tr["sat_max"] + st["sat_max"])
    viol += max(0.0, tr["chat_med"] - chatter_max) / max(chatter_max, 1e-9) * 10.0
    if not math.isfinite(perf):
        perf = INFEASIBLE
    feasible = viol == 0.0
    J = perf if feasible else INFEASIBLE + viol * 10.0 + min(perf, INFEASIBLE)
    return {"J": J, "feasible": feasible, "perf": perf, "train": tr, "stress": st}


def clamp(key, v):
    if key.endswith("f_max") or key.startswith("ctrl.f_max"):
        return max(v, 1.0)
    if "dob_L" in key:
        return min(v, 900.0)  # dob_L dt < 2 (core rule)
    return v


def compass_search(ev, params, chatter_max, evals, step0, log):
    """Deterministic compass search in log space: try each free gain x e^{+-s}
    in order, keep any improvement, halve s after a sweep without one."""
    best = ev(params, chatter_max)
    log.append({"eval": ev.count, "J": best["J"], "params": dict(params)})
    free = [i for i, (k, _) in enumerate(params) if k not in FIXED_KEYS]
    s = step0
    while ev.count < evals and s > 0.01:
        improved = False
        for i in free:
            for sign in (1.0, -1.0):
                if ev.count >= evals:
                    break
                k, v = params[i]
                cand = list(params)
                cand[i] = (k, clamp(k, v * math.exp(sign * s)))
                res = ev(cand, chatter_max)
                if res["J"] < best["J"] - 1e-9:
                    params, best, improved = cand, res, True
                    log.append({"eval": ev.count, "J": best["J"], "params": dict(params)})
                    break
        if not improved:
            s *= 0.5
    return params, best


def paper_pid_chatter(ev):
    """Median chattering of the PID with its paper-pole defaults on the training draws."""
    tr = ev._campaign("pid", "", ev.args.train_runs, ev.args.train_seed, ev.train_sets)
    return tr["chat_med"]


def holdout(ev, law, params):
    a = ev.args
    with open(a.scenario) as f:
        base = f.read()
    fd, path = tempfile.mkstemp(prefix="smc_tune_", suffix=".ini")
    with os.fdopen(fd, "w") as f:
        f.write(base + "\n" + section_text(law, params))
    try:
        rows = mc.run_smc_mc(a.smc_mc, path, [law], a.holdout_runs, a.holdout_seed, list(a.set), a.jobs)
    finally:
        os.remove(path)
    return mc.law_stats(rows, law)


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--smc-mc", default="build/sw/sitl/smc_mc")
    ap.add_argument("--scenario", default="conf/sitl/mc_paper.ini")
    ap.add_argument("--law", required=True)
    ap.add_argument("--start", default="design", help="design (tools/smc_design.py) or an INI with [law.NAME]")
    ap.add_argument("--set", action="append", default=[], help="SECTION.KEY=VALUE for every campaign")
    ap.add_argument("--train-runs", type=int, default=40)
    ap.add_argument("--train-seed", type=int, default=1001)
    ap.add_argument("--stress-runs", type=int, default=12)
    ap.add_argument("--stress-seed", type=int, default=2002)
    ap.add_argument("--duration", type=float, default=7.0, help="s per training/stress run (gust at 4-6 s)")
    ap.add_argument("--evals", type=int, default=100)
    ap.add_argument("--step", type=float, default=math.log(2.0), help="initial log step")
    ap.add_argument("--chatter-max", type=float, default=None)
    ap.add_argument("--holdout-runs", type=int, default=200)
    ap.add_argument("--holdout-seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--out", required=True, help="INI file for the tuned [law.NAME] section")
    ap.add_argument("--json", help="record of the search (default OUT with .json)")
    a = ap.parse_args(argv)
    for k in ("train_runs", "stress_runs", "evals", "holdout_runs"):
        if getattr(a, k) < (0 if k == "holdout_runs" else 1):
            ap.error("--%s %d: must be >= 1" % (k.replace("_", "-"), getattr(a, k)))
    if a.start == "design" and a.law not in smc_design.LAWS:
        ap.error("--law %s: tools/smc_design.py has no rule for it (laws: %s); give --start FILE"
                 % (a.law, ", ".join(smc_design.LAWS)))
    if a.start != "design" and not os.path.isfile(a.start):
        ap.error("--start %s: no such file" % a.start)
    if not os.path.isfile(a.scenario):
        ap.error("--scenario %s: no such file" % a.scenario)
    if not os.access(a.smc_mc, os.X_OK):
        ap.error("--smc-mc %s: not an executable (build first: make)" % a.smc_mc)
    return a


def tune(a):
    t0 = time.monotonic()
    ev = Evaluator(a, a.law)
    chatter_max = a.chatter_max if a.chatter_max is not None else paper_pid_chatter(ev)
    params = start_point(a, a.law)
    log = []
    start = ev(params, chatter_max)
    if "train" not in start:
        raise TuneError("start point refused: %s" % start.get("why", "?"))
    params, best = compass_search(ev, params, chatter_max, a.evals, a.step, log)
    rec = {"law": a.law, "scenario": a.scenario, "sets": a.set, "chatter_max": chatter_max,
           "evals": ev.count, "start": start, "best": best, "params": dict(params),
           "search_s": time.monotonic() - t0, "history": log}
    if a.holdout_runs > 0:
        rec["holdout"] = holdout(ev, a.law, params)
    rec["wall_s"] = time.monotonic() - t0
    return params, rec


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        params, rec = tune(a)
    except (TuneError, mc.CampaignError, smc_design.DesignError, ValueError) as e:
        print("smc_tune: %s" % e, file=sys.stderr)
        return 2
    with open(a.out, "w") as f:
        f.write("# tools/smc_tune.py --law %s: %d evaluations, objective %.4g -> %.4g (%s), %.0f s\n"
                % (a.law, rec["evals"], rec["start"]["J"], rec["best"]["J"],
                   "feasible" if rec["best"]["feasible"] else "INFEASIBLE", rec["wall_s"]))
        f.write(section_text(a.law, params))
    with open(a.json or os.path.splitext(a.out)[0] + ".json", "w") as f:
        json.dump(rec, f, indent=1, sort_keys=True)
    h = rec.get("holdout")
    print("smc_tune: %s: %d evals, J %.4g -> %.4g (%s), chattering bound %.3g, %.0f s"
          % (a.law, rec["evals"], rec["start"]["J"], rec["best"]["J"],
             "feasible" if rec["best"]["feasible"] else "infeasible", rec["chatter_max"], rec["wall_s"]))
    if h:
        print("smc_tune: held-out (%d draws, seed %d): lost %d, RMS median %.3f p95 %.3f, max p95 %.3f deg, "
              "chattering %.3f, saturation max %.3g s" % (h["n"], a.holdout_seed, h["lost"], h["rms_med"],
                                                          h["rms_p95"], h["max_p95"], h["chat_med"], h["sat_max"]))
    return 0 if rec["best"]["feasible"] else 1


if __name__ == "__main__":
    sys.exit(main())
