#!/usr/bin/env python3
"""Report of an NPS campaign (tools/ppz/nps_campaign.py report OUT_DIR).

Merges OUT_DIR/rows*.jsonl (one row per flight; the last row of a
(run, controller) pair wins) into OUT_DIR/summary.json:

    {"flights_per_hour": F, "flights_per_hour_cpu": Fc, "controllers": {NAME: {
        "flights": n, "crashed": c, "rms_deg": {"median": ., "p95": .},
        "hold_deg": {...}, "max_after_1s_deg": {...}, "rms_deg_truth": {...}, ...}},
     "paired": {NAME: {METRIC: {"all"|"hard": {"n": ., "median_diff": ., "ci95": [lo, hi],
                                              "p95": ., "p95_ref": ., "p95_ratio": .}}}}}

Only the controllers of --controllers are reported (default: every one in
the rows); the rows of others are counted in "left_out".
flights_per_hour counts flights over the campaign's flying wall time (builds
excluded, timing*.json: the union of the invocations' intervals, so shards
flying at once count once; lines without them add up; an invocation killed
before writing its line counts from its start to its last row, both in
its rows: "killed_invocations" in "timing"); flights_per_hour_cpu is 3600 s x cores / the mean
CPU seconds of one flight (what the machine gives when nothing else runs).
"truth_over_estimate": the truth's hold error over the estimate's (median,
p95); "estimator_part": the estimator's part of the true error (truth -
estimate, rows' *_esterr) beside the true error, all and hard runs;
"estimator_bound": whether that part alone, for every controller, exceeds
half of GOAL_REFERENCE's true p95 on the hard runs (then no controller
with this estimator reaches the goal's 0.5x).
Crashed flights count in "crashed" (of which "tipped_over": true tilt over
60 deg; the others sank upright to under 0.3 m) and are left out of the
error statistics.
"paired" compares each controller with the reference (indi_simple) on the
runs both flew without a crash: median of the per-run differences with a
bootstrap 95 % interval, and the p95 of each side; "hard" is the runs near the
authority limit (the most loaded rotor over 0.8 of full command at trimmed
hover, nps_authority) or with a rotor losing effectiveness.
"paired_by_reference" holds the same against each stock reference flown
(indi_simple, indi_simple_tuned, indi_simple_eq_ismc and the full INDI indi, indi_tuned); "authority" the spread of the draws'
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
REFERENCES = ("indi_simple", "indi_simple_tuned", "indi_simple_eq_ismc", "indi", "indi_tuned")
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


def median_ci(d):
    """Percentile-bootstrap 95 % interval of the median of the per-run differences d
    (paired_stats.bootstrap: the project's one bootstrap)."""
    _, lo, hi = paired_stats.bootstrap(d, "median")
    return [round(lo, 4), round(hi, 4)]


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
                               "ci95": median_ci(a - b), "p95": round(p95, 4), "p95_ref": round(p95r, 4),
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


def killed_invocations(lines, rows):
    """Timing lines of the invocations killed before writing theirs: every row carries its
    invocation's start ("invocation") and when it was written ("t_done"), so such an
    invocation flew its rows from its start to its last row."""
    done = {t.get("invocation", t.get("t_start")) for t in lines}
    inv = {}
    for r in rows:
        if "invocation" in r and "t_done" in r and r["invocation"] not in done:
            inv.setdefault(r["invocation"], []).append(r["t_done"])
    return [{"flights": len(v), "t_start": k, "t_end": max(v), "wall_s": round(max(v) - k, 1), "killed": True}
            for k, v in sorted(inv.items())]


def rates(out, rows, all_rows=None):
    """flights_per_hour over the timing lines and the killed invocations' rows (all_rows:
    every row of the directory, whatever the report selects)."""
    lines = [json.loads(line) for p in glob.glob(os.path.join(out, "timing*.json")) for line in open(p)]
    killed = killed_invocations(lines, rows if all_rows is None else all_rows)
    lines += killed
    n = sum(t["flights"] for t in lines)
    wall = flying_wall(lines)
    cpu = [r["cpu_s"] for r in rows if r.get("cpu_s")]
    fph = round(n / wall * 3600.0, 1) if wall > 0 else None
    fph_cpu = round(3600.0 * (os.cpu_count() or 1) / float(np.mean(cpu)), 1) if cpu else None
    return fph, fph_cpu, {"flights_timed": n, "flying_wall_s": round(wall, 1), "killed_invocations": len(killed),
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
    # a record still being written (a report while the campaign flies) may hold no line yet
    recs = {c: r for c, r in recs.items() if len(r["t"]) > 1}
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


# the goal's reference: INDI-simple tuned by the same procedure (issue 22)
GOAL_REFERENCE = "indi_simple_tuned"
# the estimator's part of a metric (nps_campaign.extra_metrics): the metric of truth - estimate
ESTERR = (("hold_deg", "rms_hold_deg"), ("max_after_1s_deg", "max_after_1s_deg"))


def truth_over_estimate(s):
    """Ratios of the truth's to the estimate's hold error (median and p95; None without both)."""
    out = {}
    for q in ("median", "p95"):
        t, e = s["hold_deg_truth"][q], s["hold_deg"][q]
        out["hold_" + q] = round(t / e, 2) if t is not None and e else None
    return out


def estimator_part(rows):
    """Median and p95 of the estimator's part (truth - estimate) of each goal metric and of
    the true error itself, all runs and hard runs, crashed flights left out; n counts the
    flights that have the estimator's part."""
    ok = [r for r in rows if not r.get("crashed")]
    out = {}
    for name, key in ESTERR:
        for sub in ("all", "hard"):
            sel = [r for r in ok if sub == "all" or r["draw"]["hard"]]
            v = [x for x in (r.get(key + "_esterr") for r in sel) if x is not None and math.isfinite(x)]
            out.setdefault(name, {})[sub] = dict(stat(v), n=len(v), truth=stat([r.get(key + "_truth") for r in sel]))
    return out


def estimator_bound(summary, ref):
    """Whether the estimator alone bounds the 0.5x goal on the hard runs: per metric, the
    reference's p95 on the truth over the hard runs, half of it, and each controller's p95
    of the estimator's part there. The true error is the estimator's part plus the control
    part (estimate - setpoint), so a controller whose control part vanished would still
    show its estimator's part."""
    out = {}
    for name, _ in ESTERR:
        rh = summary["estimator_part"][ref][name]["hard"]["truth"]["p95"]
        hard = {c: e[name]["hard"]["p95"] for c, e in summary["estimator_part"].items()
                if e[name]["hard"]["p95"] is not None}
        lo = min(hard.values()) if hard else None
        out[name] = {"reference": ref, "reference_p95_truth_hard": rh,
                     "half_reference_hard": round(rh / 2.0, 4) if rh is not None else None,
                     "estimator_p95_hard": hard, "estimator_p95_hard_min": lo,
                     "estimator_alone_exceeds_half": bool(lo is not None and rh is not None and lo > rh / 2.0)}
    return out


def fmt(v, nd=3):
    if v is None:
        return "-"
    return ("%.*g" % (nd, v)) if abs(v) < 10 else "%.1f" % v


def docs_tables(summary, goal):
    """The tables of docs/PAPARAZZI.md 12.1 (truth; deg): per controller, the p95 ratios with
    their paired intervals against each reference, and the estimator's part."""
    lines = ["\nPer controller (deg, estimate / truth; crashed flights left out):\n",
             "| controller | flights | crashed (tipped over) | hold median | hold p95 | max after 1 s, median "
             "| max after 1 s, p95 | truth / estimate, hold median |", "|---|---|---|---|---|---|---|---|"]
    for c, s in summary["controllers"].items():
        pair = lambda n, q: "%s / %s" % (fmt(s[n][q]), fmt(s[n + "_truth"][q]))  # noqa: E731
        lines.append("| %s | %d | %d (%d) | %s | %s | %s | %s | %s |" % (
            c, s["flights"], s["crashed"], s["tipped_over"], pair("hold_deg", "median"), pair("hold_deg", "p95"),
            pair("max_after_1s_deg", "median"), pair("max_after_1s_deg", "p95"),
            fmt(summary["truth_over_estimate"][c]["hold_median"])))
    for ref, by in summary["paired_by_reference"].items():
        lines += ["\nAgainst %s (truth): p95 ratio (paired bootstrap 95 %% interval); median of the per-run "
                  "differences (bootstrap 95 %% interval), deg:\n" % ref,
                  "| controller | p95 hold, all | hard | p95 max after 1 s, all | hard | median diff hold, all "
                  "| median diff max after 1 s, all | hard |", "|---|---|---|---|---|---|---|---|"]
        for c, m in by.items():
            def ratio(k, sub):
                r = m[k][sub]
                if r.get("p95_ratio") is None:
                    return "-"
                ci = r.get("p95_ratio_ci95")
                return "%.2f (%.3f, %.3f)" % (r["p95_ratio"], ci[0], ci[1]) if ci else "%.2f" % r["p95_ratio"]

            def med(k, sub):
                r = m[k][sub]
                return "%+.3f (%.3f, %.3f)" % (r["median_diff"], r["ci95"][0], r["ci95"][1]) if "median_diff" in r else "-"
            lines.append("| %s | %s | %s | %s | %s | %s | %s | %s |" % (
                c, ratio("hold_deg_truth", "all"), ratio("hold_deg_truth", "hard"),
                ratio("max_after_1s_deg_truth", "all"), ratio("max_after_1s_deg_truth", "hard"),
                med("hold_deg_truth", "all"), med("max_after_1s_deg_truth", "all"),
                med("max_after_1s_deg_truth", "hard")))
    lines += ["\nThe estimator's part of the true error (truth - estimate; deg), p95 on the hard runs "
              "(all runs), beside the true error's p95 on the hard runs:\n",
              "| controller | hold: estimator part | hold: truth | max after 1 s: estimator part | max after 1 s: truth |",
              "|---|---|---|---|---|"]
    for c, e in summary["estimator_part"].items():
        h, m = e["hold_deg"], e["max_after_1s_deg"]
        lines.append("| %s | %s (%s) | %s | %s (%s) | %s |" % (
            c, fmt(h["hard"]["p95"]), fmt(h["all"]["p95"]), fmt(h["hard"]["truth"]["p95"]),
            fmt(m["hard"]["p95"]), fmt(m["all"]["p95"]), fmt(m["hard"]["truth"]["p95"])))
    b = summary.get("estimator_bound")
    if b:
        for name, _ in ESTERR:
            x = b[name]
            lines.append("\n%s: half of %s's p95 on the hard runs is %s deg; the smallest estimator part "
                         "(p95, hard runs) of any controller is %s deg: %s" % (
                             name, x["reference"], fmt(x["half_reference_hard"]), fmt(x["estimator_p95_hard_min"]),
                             "the estimator alone exceeds it" if x["estimator_alone_exceeds_half"]
                             else "the estimator alone stays below it"))
    return "\n".join(lines) + "\n"


def report(a):
    rows = load_rows(a.out)
    if getattr(a, "runs", None):
        # the runs 0 .. N-1 only: every controller on the same draws when a campaign was cut short
        rows = [r for r in rows if r["run"] < a.runs]
    if not rows:
        raise SystemExit("nps_campaign: no rows in %s (fly first)" % a.out)
    all_rows = rows
    if a.controllers is None:   # every controller of the rows
        ctrls = sorted({r["controller"] for r in rows})
    else:                       # only those asked for, in their order
        ctrls = [c for c in a.controllers if any(r["controller"] == c for r in rows)]
    left_out = {}
    for r in rows:
        if r["controller"] not in ctrls:
            left_out[r["controller"]] = left_out.get(r["controller"], 0) + 1
    rows = [r for r in rows if r["controller"] in ctrls]
    by = {c: {r["run"]: r for r in rows if r["controller"] == c} for c in ctrls}
    fph, fph_cpu, timing = rates(a.out, rows, all_rows)
    summary = {"flights_per_hour": fph, "flights_per_hour_cpu": fph_cpu, "timing": timing,
               "runs": len({r["run"] for r in rows}), "reference": a.reference,
               "hard_runs": len({r["run"] for r in rows if r["draw"]["hard"]}),
               "controllers": {c: controller_stats(list(by[c].values())) for c in ctrls},
               "paired": {c: paired(by, c, a.reference) for c in ctrls if c != a.reference and a.reference in by},
               "left_out": left_out}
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
    summary["truth_over_estimate"] = {c: truth_over_estimate(summary["controllers"][c]) for c in ctrls}
    summary["estimator_part"] = {c: estimator_part(list(by[c].values())) for c in ctrls}
    goal = GOAL_REFERENCE if GOAL_REFERENCE in by else None
    if goal:
        summary["estimator_bound"] = estimator_bound(summary, goal)
    with open(os.path.join(a.out, "summary.json"), "w") as fh:
        json.dump(summary, fh, indent=1)
    md = table(summary) + "".join(paired_table(summary["paired_by_reference"][r], r)
                                  for r in summary["paired_by_reference"])
    md += docs_tables(summary, goal)
    if left_out:
        md += "\nrows left out (not in --controllers): %s\n" % ", ".join(
            "%s %d" % kv for kv in sorted(left_out.items()))
    md += "\nflights per hour (wall, builds excluded): %s; from CPU time: %s; %s\n" % (fph, fph_cpu, timing)
    with open(os.path.join(a.out, "summary.md"), "w") as fh:
        fh.write(md)
    print(md)
    return 0
