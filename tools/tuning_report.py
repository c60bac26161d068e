#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Held-out campaign tables of docs/TUNING.md: every law of a campaign file
(default conf/sitl/mc_tuned.ini, each law with its [law.NAME] gains) at
several aero scales (aero.cd_area = 0.025 s, aero.k_flap = 0.001 s), on
draws of --seed (held out: the tuner trains on other seeds), plus the
reading against the Goal of docs/TUNING.md section 5.

usage: tuning_report.py --smc-mc build/sw/sitl/smc_mc --out DIR
         [--scenario conf/sitl/mc_tuned.ini] [--runs 200] [--seed 1]
         [--scales 0.02,0.1,0.2,0.5,1] [--label tuned] [--jobs J]
Writes DIR/scale_S/runs.csv per scale and DIR/tables.md; prints the tables."""

import argparse
import csv
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import smc_campaign as mc  # noqa: E402

SM_FAMILY = ("smc", "ntsmc", "svntsmc", "svntsmc_fa", "smc_dob", "ntsmc_dob", "svntsmc_dob")
BASELINES = ("pid", "indi")


def laws_of(path):
    """mc.laws of the campaign file ([mc] laws = ...), or None: every registered law."""
    sec = None
    with open(path) as f:
        for raw in f:
            line = raw.split("#")[0].strip()
            if line.startswith("["):
                sec = line.strip("[]").strip()
            elif sec == "mc" and line.replace(" ", "").startswith("laws="):
                return [x.strip() for x in line.split("=", 1)[1].split(",") if x.strip()]
    return None


def laws_in(rows):
    """Laws of a runs.csv in their order."""
    out = []
    for r in rows:
        if r["law"] not in out:
            out.append(r["law"])
    return out


def fmt(x, nd=2):
    return "-" if x != x else "%.*f" % (nd, x)


def table(stats):
    out = ["| law | lost | RMS roll median (deg) | RMS roll p95 (deg) | max roll err after 1 s p95 (deg) "
           "| chattering median (N m/s) | effort median (N^2 m^2 s) | saturation max (s) |",
           "|---|---|---|---|---|---|---|---|"]
    for s in stats:
        out.append("| %s | %d/%d | %s | %s | %s | %s | %.3g | %s |"
                   % (s["law"], s["lost"], s["n"], fmt(s["rms_med"]), fmt(s["rms_p95"]), fmt(s["max_p95"]),
                      fmt(s["chat_med"], 3), s["effort_med"], fmt(s["sat_max"], 3)))
    return "\n".join(out)


def pick_candidate(stats):
    """Best sliding-mode-family law: no lost draw and no saturation first, then the
    smallest median + p95 RMS + p95 max roll error after 1 s (chattering is
    reported against the PID's, not used to choose)."""
    fam = [s for s in stats if s["law"] in SM_FAMILY]
    if not fam:
        return None
    return min(fam, key=lambda s: (s["lost"] > 0, s["sat_max"] > 0, s["rms_med"] + s["rms_p95"] + s["max_p95"]))


def goal_reading(scale, stats, candidate):
    """One paragraph: the candidate law (best at the first scale) against PID and INDI."""
    by = {s["law"]: s for s in stats}
    if "pid" not in by or "indi" not in by or candidate not in by:
        return "(no pid/indi or no %s in the campaign: no Goal reading)" % candidate
    pid, indi, best = by["pid"], by["indi"], by[candidate]
    parts = ["**%s** (best sliding-mode-family law at the first scale): %d lost, saturation %s s, chattering "
             "%.3f N m/s vs PID %.3f (%s), INDI %.3f." % (candidate, best["lost"], fmt(best["sat_max"], 3),
                                                        best["chat_med"], pid["chat_med"],
                                                        ratio(best["chat_med"], pid["chat_med"]), indi["chat_med"])]
    for k, name in (("rms_med", "median RMS"), ("rms_p95", "p95 RMS"), ("max_p95", "p95 max after 1 s")):
        parts.append("%s %s vs PID %s (%s), INDI %s (%s)." % (
            name, fmt(best[k]), fmt(pid[k]), ratio(best[k], pid[k]), fmt(indi[k]), ratio(best[k], indi[k])))
    if scale >= 1.0:
        ok = best["lost"] == 0 and best["max_p95"] <= 0.5 * indi["max_p95"]
        parts.append("Scale-1.0 goal (no lost draw, p95 max error after 1 s <= half of INDI's, %s): %s."
                     % (fmt(0.5 * indi["max_p95"]), "met" if ok else "NOT met"))
    other = pick_candidate(stats)
    if other is not None and other["law"] != candidate:
        parts.append("(At this scale the best is %s: RMS %s / %s, max %s.)"
                     % (other["law"], fmt(other["rms_med"]), fmt(other["rms_p95"]), fmt(other["max_p95"])))
    return " ".join(parts)


def ratio(a, b):
    if not (b > 0) or a != a:
        return "-"
    return "%.2fx" % (a / b)


def campaign(a, laws, scale, path):
    if a.reuse and os.path.exists(path):
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    return mc.run_smc_mc(a.smc_mc, a.scenario, laws, a.runs, a.seed, mc.aero_sets(scale), a.jobs, csv_path=path)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--smc-mc", default="build/sw/sitl/smc_mc")
    ap.add_argument("--scenario", default="conf/sitl/mc_tuned.ini")
    ap.add_argument("--out", required=True)
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--scales", default="0.02,0.1,0.2,0.5,1")
    ap.add_argument("--label", default="tuned gains")
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--reuse", action="store_true", help="read DIR/scale_S/runs.csv if present instead of running")
    a = ap.parse_args(argv)
    try:
        scales = [float(x) for x in a.scales.split(",")]
    except ValueError:
        ap.error("--scales %s: expected comma-separated numbers" % a.scales)
    if not os.access(a.smc_mc, os.X_OK):
        ap.error("--smc-mc %s: not an executable (build first: make)" % a.smc_mc)
    laws = laws_of(a.scenario)
    candidate = None
    text = ["# Held-out campaign tables (%s)\n" % a.label,
            "`%s`, %d draws per law, seed %d; generated by tools/tuning_report.py.\n"
            % (a.scenario, a.runs, a.seed)]
    for s in scales:
        d = os.path.join(a.out, "scale_%g" % s)
        os.makedirs(d, exist_ok=True)
        t0 = time.monotonic()
        try:
            rows = campaign(a, laws, s, os.path.join(d, "runs.csv"))
        except mc.CampaignError as e:
            print("tuning_report: %s" % e, file=sys.stderr)
            return 2
        stats = [mc.law_stats(rows, law) for law in (laws or laws_in(rows))]
        if candidate is None:
            best = pick_candidate(stats)
            candidate = best["law"] if best else ""
        text += ["## Aero scale %g (aero.cd_area = %.6g, aero.k_flap = %.6g)\n" % (s, 0.025 * s, 0.001 * s),
                 table(stats), "", goal_reading(s, stats, candidate), "",
                 "(%d runs%s)\n" % (len(rows), "" if a.reuse else ", %.0f s" % (time.monotonic() - t0))]
    out = "\n".join(text)
    with open(os.path.join(a.out, "tables.md"), "w") as f:
        f.write(out)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
