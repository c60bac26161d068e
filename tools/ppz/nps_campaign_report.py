#!/usr/bin/env python3
"""Report of an NPS campaign (tools/ppz/nps_campaign.py report OUT_DIR).

Merges OUT_DIR/rows*.jsonl (one row per flight; the last row of a
(run, controller) pair wins) into OUT_DIR/summary.json:

    {"flights_per_hour": F, "flights_per_hour_cpu": Fc, "controllers": {NAME: {
        "flights": n, "crashed": c, "rms_deg": {"median": ., "p95": .},
        "hold_deg": {...}, "max_after_1s_deg": {...}, "rms_deg_truth": {...}, ...}},
     "paired": {NAME: {METRIC: {"all"|"hard": {"n": ., "median_diff": ., "ci95": [lo, hi],
                                              "p95": ., "p95_ref": ., "p95_ratio": .}}}}}

flights_per_hour counts flights over the campaign's flying wall time (builds
excluded, timing*.json: the union of the invocations' intervals, so shards
flying at once count once; lines without them add up); flights_per_hour_cpu is 3600 s x cores / the mean
CPU seconds of one flight (what the machine gives when nothing else runs).
Crashed flights count in "crashed" (of which "tipped_over": true tilt over
60 deg; the others sank upright to under 0.3 m) and are left out of the
error statistics.
"paired" compares each controller with the reference (indi_simple) on the
runs both flew without a crash: median of the per-run differences with a
bootstrap 95 % interval, and the p95 of each side; "hard" is the runs near the
authority limit (the most loaded rotor over 0.8 of full command at trimmed
hover, nps_authority) or with a rotor losing effectiveness.
"paired_by_reference" holds the same against each stock reference flown
(indi_simple, indi_simple_tuned, indi_simple_eq_ismc and the full INDI indi); "authority" the spread of the draws'
hover_u_max (bounded by nps_authority.HOVER_U_MAX).
Also writes summary.md and plots of the hardest kept run: attitude (setpoint,
estimate, truth), dhat, rotor commands.
"""
import glob
import json
import math
import os

import sys

import numpy as np

from nps_authority import HOVER_U_MAX

# the paired bootstrap of the project's comparisons (tools/paired_stats.py)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import paired_stats  # noqa: E402

# Paparazzi's gains, tuned by tools/ppz/nps_tune.py, with ismc's tuned linear gains
# (the fairness check of a law's win), and full INDI
REFERENCES = ("indi_simple", "indi_simple_tuned", "indi_simple_eq_ismc", "indi")
METRICS = (("rms_deg", "rms_deg"), ("hold_deg", "rms_hold_deg"), ("max_after_1s_deg", "max_after_1s_deg"))


def load_rows(out):
    rows = {}
    for p in sorted(glob.glob(os.path.join(out, "rows*.jsonl"))):
        for line in open(p):
            try:
                r = json.loads(line)
            except ValueError:
                continue
            rows[(r["run"], r["controller"])] = r
    return list(rows.values())


def stat(v):
    v = [x for x in v if x is not None and math.isfinite(x)]
    if not v:
        return {"median": None, "p95": None}
    return {"median": round(float(np.median(v)), 4), "p95": round(float(np.percentile(v, 95)), 4)}


def controller_stats(rows):
    ok = [r for r in rows if not r.get("crashed")]
    s = {"flights": len(rows), "crashed": len(rows) - len(ok),
         "crashed_runs": sorted(r["run"] for r in rows if r.get("crashed")),
         # how it crashed: tipped over (true tilt over 60 deg) or sank upright to the ground
         "tipped_over": sum(1 for r in rows if r.get("crashed") and (r.get("max_tilt_deg") or 0) > 60.0),
         # the authority the crashed runs' draws used (nps_authority: the most loaded rotor at trimmed hover)
         "crashed_hover_u_max": [round(r["draw"].get("hover_u_max", float("nan")), 3)
                                 for r in sorted(rows, key=lambda r: r["run"]) if r.get("crashed")]}
    for name, key in METRICS:
        for sfx in ("", "_truth"):
            s[name + sfx] = stat([r.get(key + sfx) for r in ok])
    return s


def bootstrap_ci(d, n=2000):
    g = np.random.default_rng(0)
    med = [np.median(g.choice(d, len(d))) for _ in range(n)]
    return [round(float(np.percentile(med, 2.5)), 4), round(float(np.percentile(med, 97.5)), 4)]


def p95_ratio_ci(a, b):
    """Paired percentile-bootstrap 95 % interval of p95(a) / p95(b), the runs
    resampled jointly (paired_stats.paired); None when the reference's p95 is 0."""
    if float(np.percentile(b, 95)) <= 0.0:
        return None
    _, lo, hi = paired_stats.paired(a, b, "p95", ratio=True)
    return [round(float(lo), 3), round(float(hi), 3)]


def paired(by, ctrl, ref):
    out = {}
    for name, key in METRICS:
        for sfx in ("", "_truth"):
            k = key + sfx
            res = {}
            for subset in ("all", "hard"):
                pairs = [(by[ctrl][r].get(k), by[ref][r].get(k)) for r in by[ctrl] if r in by[ref]
                         and not by[ctrl][r].get("crashed") and not by[ref][r].get("crashed")
                         and (subset == "all" or by[ctrl][r]["draw"]["hard"])]
                pairs = [(a, b) for a, b in pairs if a is not None and b is not None]
                if len(pairs) < 3:
                    res[subset] = {"n": len(pairs)}
                    continue
                a, b = np.array(pairs).T
                p95, p95r = float(np.percentile(a, 95)), float(np.percentile(b, 95))
                res[subset] = {"n": len(pairs), "median_diff": round(float(np.median(a - b)), 4),
                               "ci95": bootstrap_ci(a - b), "p95": round(p95, 4), "p95_ref": round(p95r, 4),
                               "p95_ratio": round(p95 / p95r, 3) if p95r > 0 else None,
                               "p95_ratio_ci95": p95_ratio_ci(a, b)}
            out[name + sfx] = res
    return out


def flying_wall(lines):
    """Wall time the campaign flew: the union of the invocations' [t_start, t_end] when every
    line has them (shards and invocations that overlapped count once), else the sum of wall_s."""
    if lines and all("t_start" in t and "t_end" in t for t in lines):
        wall, end = 0.0, -math.inf
        for a, b in sorted((t["t_start"], t["t_end"]) for t in lines):
            wall += max(0.0, b - max(a, end))
            end = max(end, b)
        return wall
    return sum(t["wall_s"] for t in lines)


def rates(out, rows):
    lines = [json.loads(line) for p in glob.glob(os.path.join(out, "timing*.json")) for line in open(p)]
    n = sum(t["flights"] for t in lines)
    wall = flying_wall(lines)
    cpu = [r["cpu_s"] for r in rows if r.get("cpu_s")]
    fph = round(n / wall * 3600.0, 1) if wall > 0 else None
    fph_cpu = round(3600.0 * (os.cpu_count() or 1) / float(np.mean(cpu)), 1) if cpu else None
    return fph, fph_cpu, {"flights_timed": n, "flying_wall_s": round(wall, 1),
                          "cpu_s_per_flight": round(float(np.mean(cpu)), 3) if cpu else None,
                          "wall_s_per_flight": round(float(np.mean([r["wall_s"] for r in rows])), 3) if rows else None,
                          "cores": os.cpu_count()}


def read_rec(path):
    t, sp, est, tru, cmd, dh = [], [], [], [], [], []
    for line in open(path):
        p = line.split()
        if len(p) < 13 or p[2] != "SMC_NPS_REC":
            continue
        v = p[3:]
        t.append(float(v[0]))
        sp.append([float(x) for x in v[3].split(",")])
        est.append([float(x) for x in v[4].split(",")])
        tru.append([float(x) for x in v[5].split(",")])
        cmd.append([float(x) for x in v[8].split(",")])
        dh.append([float(x) for x in v[9].split(",")])
    return {k: np.array(x) for k, x in (("t", t), ("sp", sp), ("est", est), ("true", tru), ("cmd", cmd), ("dhat", dh))}


def plot_run(out, run, ctrls):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    recs = {c: read_rec(p) for c in ctrls
            for p in [os.path.join(out, "logs", "r%04d_%s.data" % (run, c))] if os.path.isfile(p)}
    if not recs:
        return None
    fig, ax = plt.subplots(5, 1, figsize=(10, 12), sharex=True)
    for c, r in recs.items():
        for k in range(2):
            l, = ax[k].plot(r["t"], np.degrees(r["true"][:, k]), lw=1, label="%s truth" % c)
            ax[k].plot(r["t"], np.degrees(r["est"][:, k]), lw=0.7, ls=":", color=l.get_color())
        ax[2].plot(r["t"], r["dhat"][:, 0], lw=1, label="%s dhat roll" % c)
        ax[3].plot(r["t"], r["dhat"][:, 1], lw=1, label="%s dhat pitch" % c)
        ax[4].plot(r["t"], r["cmd"][:, 0], lw=0.7, label="%s rotor cmd 0" % c)
        ax[4].plot(r["t"], r["cmd"][:, 2], lw=0.7, ls="--", color=ax[4].lines[-1].get_color())
    r0 = next(iter(recs.values()))
    for k, lab in enumerate(("roll (deg)", "pitch (deg)")):
        ax[k].plot(r0["t"], np.degrees(r0["sp"][:, k]), "k--", lw=1, label="setpoint")
        ax[k].set_ylabel(lab)
    ax[2].set_ylabel("dhat roll (rad/s^2)")
    ax[3].set_ylabel("dhat pitch (rad/s^2)")
    ax[4].set_ylabel("commands 0, 2 (0..1)")
    ax[4].set_xlabel("simulated time (s)")
    for x in ax:
        x.grid(True, alpha=0.3)
        x.legend(fontsize=7, loc="upper right")
    ax[0].set_title("run %d (solid: JSBSim truth, dotted: estimate)" % run)
    fig.tight_layout()
    path = os.path.join(out, "run%04d.png" % run)
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def table(summary):
    cols = ["flights", "crashed", "tipped_over"] + ["%s%s %s" % (n, s, q) for n, _ in METRICS for s in ("", "_truth")
                                     for q in ("median", "p95")]
    lines = ["| controller | " + " | ".join(cols) + " |", "|---|" + "---|" * len(cols)]
    for c, s in summary["controllers"].items():
        vals = [s["flights"], s["crashed"], s["tipped_over"]] + [s[n + sf][q] for n, _ in METRICS for sf in ("", "_truth")
                                               for q in ("median", "p95")]
        lines.append("| %s | " % c + " | ".join("-" if v is None else str(v) for v in vals) + " |")
    return "\n".join(lines) + "\n"


def paired_table(paired, ref):
    lines = ["\nPaired against %s (truth; median of per-run differences, bootstrap 95 %% CI; p95 ratio, paired bootstrap 95 %% CI):\n" % ref,
             "| controller | metric | subset | n | median diff | CI95 | p95 | p95 ref | p95 ratio | ratio CI95 |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for c, m in paired.items():
        for name in ("hold_deg_truth", "max_after_1s_deg_truth"):
            for sub, r in m[name].items():
                if "median_diff" in r:
                    lines.append("| %s | %s | %s | %d | %s | %s | %s | %s | %s | %s |" % (
                        c, name, sub, r["n"], r["median_diff"], r["ci95"], r["p95"], r["p95_ref"], r["p95_ratio"],
                        r.get("p95_ratio_ci95")))
    return "\n".join(lines) + "\n"


def report(a):
    rows = load_rows(a.out)
    if getattr(a, "runs", None):
        # the runs 0 .. N-1 only: every controller on the same draws when a campaign was cut short
        rows = [r for r in rows if r["run"] < a.runs]
    if not rows:
        raise SystemExit("nps_campaign: no rows in %s (fly first)" % a.out)
    ctrls = [c for c in a.controllers if any(r["controller"] == c for r in rows)]
    ctrls += sorted({r["controller"] for r in rows} - set(ctrls))
    by = {c: {r["run"]: r for r in rows if r["controller"] == c} for c in ctrls}
    fph, fph_cpu, timing = rates(a.out, rows)
    summary = {"flights_per_hour": fph, "flights_per_hour_cpu": fph_cpu, "timing": timing,
               "runs": len({r["run"] for r in rows}), "reference": a.reference,
               "hard_runs": len({r["run"] for r in rows if r["draw"]["hard"]}),
               "controllers": {c: controller_stats(list(by[c].values())) for c in ctrls},
               "paired": {c: paired(by, c, a.reference) for c in ctrls if c != a.reference and a.reference in by}}
    # every stock reference flown (REFERENCES)
    refs = [r for r in REFERENCES if r in by]
    summary["paired_by_reference"] = {ref: {c: paired(by, c, ref) for c in ctrls if c != ref} for ref in refs}
    u = [r["draw"]["hover_u_max"] for r in rows if "hover_u_max" in r["draw"]]
    if u:
        summary["authority"] = {"hover_u_max_bound": HOVER_U_MAX, "hover_u_max": {
            "median": round(float(np.median(u)), 3), "p95": round(float(np.percentile(u, 95)), 3),
            "max": round(float(np.max(u)), 3)}}
    hard = sorted({r["run"] for r in rows if r["draw"]["hard"]}, key=lambda run: -by[ctrls[0]].get(run, {"draw": {"cg_m": 0}})["draw"]["cg_m"])
    kept = [run for run in hard + sorted({r["run"] for r in rows}) if any(
        os.path.isfile(os.path.join(a.out, "logs", "r%04d_%s.data" % (run, c))) for c in ctrls)]
    summary["plots"] = [p for p in [plot_run(a.out, kept[0], ctrls)] if p] if kept else []
    with open(os.path.join(a.out, "summary.json"), "w") as fh:
        json.dump(summary, fh, indent=1)
    md = table(summary) + "".join(paired_table(summary["paired_by_reference"][r], r)
                                  for r in summary["paired_by_reference"])
    md += "\nflights per hour (wall, builds excluded): %s; from CPU time: %s; %s\n" % (fph, fph_cpu, timing)
    with open(os.path.join(a.out, "summary.md"), "w") as fh:
        fh.write(md)
    print(md)
    return 0
