#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Plot SITL logs (smc_sitl --out) the way the paper's Figs. 3-6 show them.

From one or more logs, with several laws overlaid for comparison, writes into
the output folder:

  angles.png    Euler angles phi, theta, psi against their references (Figs. 3-4)
  rates.png     Euler rates phidot, thetadot, psidot (Figs. 5-6)
  sliding.png   sliding variables sigma1..3 and the slope functions f1..3
  thrusts.png   rotor thrusts T1..T4 (mixer output; actual thrusts dotted)
  torques.png   commanded torques u2..u4 and the aerodynamic disturbance torque

usage: plot_sitl.py [--labels A,B,...] [--title TEXT] [--scenario RESOLVED.ini] --out DIR LOG.csv [LOG.csv ...]
       a log may also be given as LOG.csv=LABEL.

With --scenario (the output of smc_sitl --print-scenario for these runs) the
gust window is shaded, ctrl.T_min / ctrl.T_max are drawn on the thrust
panels and a run that stopped before run.duration is marked as diverged
(without it: a run that stopped before the longest one). A panel where every
line is zero says so; when the runs' peaks on a panel differ by more than 5x
its y axis is symmetric-log so the smaller one stays readable.
Bad input (missing, empty, non-CSV log; a line with a field more or less,
a field that is not a number: named FILE:LINE and column; an --out that
is a file) exits 2 with one line on stderr; PNGs are replaced only once
completely written. NaN and inf values (gaps in the lines) are flagged on
the figure and in the "wrote" line ("NON-FINITE (not drawn) A: phi 12").
A log is streamed: every line is read and checked but at most --max-points
rows (default 20000: every k-th tick and the last) are kept, so an
hour-long log (1.8 million ticks) is drawn in the memory of a short one;
a decimated log says so on the figure ("decimated: A 1800000 rows ->
20000 points").
"""

import argparse
import configparser
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sitl_facts  # noqa: E402
import tool_io  # noqa: E402

tool_io.require_plotting("plot_sitl.py", __name__ == "__main__")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from tool_io import ArgParser, InputError, prepare_outdir, read_text, run_main, stream_log, write_atomic  # noqa: E402,E501

PROG = "plot_sitl.py"
R2D = 180.0 / math.pi
AXES = ("phi", "theta", "psi")
GREEK = {"phi": r"$\phi$", "theta": r"$\theta$", "psi": r"$\psi$"}
RATIO = 5.0  # runs whose peaks differ by more than this get a log axis


MAX_POINTS = 20000  # rows kept per log (every k-th tick and the last): bounded memory for any length


def facts():
    """(the columns every log has, the control period) as the simulator states
    them (smc_sitl --describe: docs/spec/SITL_INTERFACE.md sections 4 and 8)."""
    try:
        return [c["name"] for c in sitl_facts.log_columns() if c.get("fixed")], sitl_facts.period()
    except sitl_facts.FactsError as e:
        raise InputError(str(e))


def load(path, max_points=MAX_POINTS):
    """Columns of a log as a dict of numpy arrays; InputError on a bad log.

    Streamed (tool_io.stream_log): every line is checked, at most max_points
    rows are kept. "_rows" is the log's row count, "_nonfinite" the count of
    NaN/inf per column over every row (flagged on the figures)."""
    header, kept, nrows, nonfinite = stream_log(path, "log", facts()[0], max_points)
    data = np.array(kept, dtype=float).reshape(len(kept), len(header))
    d = {name: data[:, i] for i, name in enumerate(header)}
    d["_rows"], d["_nonfinite"] = nrows, nonfinite
    return d


def nonfinite_note(runs, cols):
    """'A: phi 12, psi 3' for the NaN/inf values of cols in every run (none drawn: matplotlib skips them)."""
    parts = []
    for label, d in runs:
        counts = d.get("_nonfinite")
        if counts is None:  # a run built in memory (ppz_log_plot.py): count its arrays
            counts = {c: int(np.count_nonzero(~np.isfinite(np.asarray(d[c], dtype=float)))) for c in cols if c in d}
        hits = ["%s %d" % (c, counts[c]) for c in cols if counts.get(c)]
        if hits:
            parts.append("%s: %s" % (label, ", ".join(hits)))
    return "; ".join(parts)


def decimation_note(runs):
    """'A 1800000 rows -> 20000 points' for the logs drawn decimated."""
    return "; ".join("%s %d rows -> %d points" % (label, d["_rows"], len(d["t"])) for label, d in runs
                     if d.get("_rows", 0) > len(d["t"]))


def load_scenario(path):
    """The resolved scenario's keys as {"section.key": text}; {} without one."""
    if not path:
        return {}
    cp = configparser.ConfigParser(inline_comment_prefixes=("#", ";"))
    cp.optionxform = str  # keys are case-sensitive (ctrl.T_min)
    try:
        cp.read_string(read_text(path, "--scenario"))
    except configparser.Error as e:
        raise InputError("--scenario %s: not an INI file: %s" % (path, str(e).splitlines()[0])) from None
    return {"%s.%s" % (sec, k): v for sec in cp.sections() for k, v in cp.items(sec)}


def key_float(sc, key):
    try:
        return float(sc.get(key, "nan"))
    except ValueError:
        return math.nan


def wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0


def style(k):
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    return {"color": colors[k % len(colors)], "lw": 1.2}


def decorate(ax, ctx):
    """Gust window, divergence marks, zero-panel note and log scale of one time panel."""
    peaks = []
    for line in ax.get_lines():
        y = np.asarray(line.get_ydata(), dtype=float)
        y = y[np.isfinite(y)]
        if y.size and not line.get_label().startswith(("_", "T_min", "T_max", "reference")):
            peaks.append(float(np.max(np.abs(y))))
    notes = []
    if peaks and max(peaks) == 0.0:
        ax.text(0.5, 0.5, "zero throughout for every run", transform=ax.transAxes, ha="center",
                va="center", fontsize=9, color="0.4")
        notes.append("zero panel")
    nz = [p for p in peaks if p > 0.0]
    if len(nz) > 1 and max(nz) / min(nz) > RATIO:
        # at most about four decades: a run 1e4 times smaller is zero here
        ax.set_yscale("symlog", linthresh=max(min(nz) / 10.0, max(nz) * 1e-4))
        notes.append("symlog panel")
        ax.text(0.99, 0.02, "symlog: runs differ > %gx" % RATIO, transform=ax.transAxes, ha="right",
                va="bottom", fontsize=7, color="0.4")
    g0, g1 = ctx["gust"]
    if g1 > g0:
        ax.axvspan(g0, g1, color="0.85", alpha=0.5, lw=0, label="gust window")
    for key, t in ctx["faults"]:
        ax.axvline(t, color="0.3", ls="--", lw=0.8, label="fault onset (%s)" % key)
    for label, t_end, color in ctx["diverged"]:
        ax.axvline(t_end, color=color, ls="-.", lw=1.0, label="%s diverged at %.2f s" % (label, t_end))
    return notes


def finish(fig, axes, title, path, ctx, runs=(), cols=()):
    handles, notes = {}, []
    bad = nonfinite_note(runs, cols)
    if bad:  # NaN/inf are gaps in the lines: say so on the figure and in the summary line
        fig.text(0.01, 0.995, "non-finite values (not drawn): " + bad, ha="left", va="top", fontsize=7, color="r")
    dec = decimation_note(runs)
    if dec:
        fig.text(0.99, 0.995, "decimated: " + dec, ha="right", va="top", fontsize=7, color="0.4")
    for ax in np.atleast_1d(axes).ravel():
        notes += decorate(ax, ctx)
        ax.grid(True, alpha=0.3)
        for h, lab in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(lab, h)
    # one legend for the figure: every labelled line of every panel
    fig.legend(list(handles.values()), list(handles.keys()), loc="lower center", ncol=min(len(handles), 4),
               fontsize=8, frameon=False)
    if title:
        fig.suptitle(title, fontsize=10)
    nrows = 1 + (len(handles) - 1) // 4
    fig.tight_layout(rect=(0, 0.035 * nrows, 1, 1))
    write_atomic(path, lambda tmp: fig.savefig(tmp, dpi=110, format="png"))
    plt.close(fig)
    # what was drawn, in one line (tests read it): legend entries, special panels
    extra = ["%d %ss" % (notes.count(n), n) for n in sorted(set(notes))]
    extra += (["NON-FINITE (not drawn) %s" % bad] if bad else []) + (["decimated %s" % dec] if dec else [])
    print("wrote %s: %s" % (path, "; ".join(list(handles.keys()) + extra)))


def plot_angles(runs, title, out, ctx):
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    for i, ax in enumerate(axes):
        a = AXES[i]
        for k, (label, d) in enumerate(runs):
            ax.plot(d["t"], d[a] * R2D, label=label, **style(k))
        # the reference is the same for every run of one scenario: draw the first, dashed
        d0 = runs[0][1]
        ax.plot(d0["t"], d0[a + "_d"] * R2D, "k--", lw=1.0, label="reference")
        ax.set_ylabel(GREEK[a] + " (deg)")
    axes[-1].set_xlabel("t (s)")
    finish(fig, axes, title + " - Euler angles" if title else "Euler angles", os.path.join(out, "angles.png"), ctx,
           runs, list(AXES) + [a + "_d" for a in AXES])


def plot_rates(runs, title, out, ctx):
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    for i, ax in enumerate(axes):
        a = AXES[i]
        for k, (label, d) in enumerate(runs):
            ax.plot(d["t"], d[a + "dot"] * R2D, label=label, **style(k))
        ax.set_ylabel(r"$\dot{%s}$ (deg/s)" % ("\\" + a))
    axes[-1].set_xlabel("t (s)")
    finish(fig, axes, title + " - Euler rates" if title else "Euler rates", os.path.join(out, "rates.png"), ctx,
           runs, [a + "dot" for a in AXES])


def plot_sliding(runs, title, out, ctx):
    fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
    for i in range(3):
        for k, (label, d) in enumerate(runs):
            axes[i, 0].plot(d["t"], d["sigma%d" % (i + 1)], label=label, **style(k))
            axes[i, 1].plot(d["t"], d["f%d" % (i + 1)], label=label, **style(k))
        # CONTROL_SPEC 4: sigma = e + xi sig(edot)^r is an angle; SMC's edot + lambda e a rate
        axes[i, 0].set_ylabel(r"$\sigma_%d$ (rad; SMC: rad/s)" % (i + 1))
        axes[i, 1].set_ylabel(r"$f_%d$ (slope function, 1)" % (i + 1))
    axes[-1, 0].set_xlabel("t (s)")
    axes[-1, 1].set_xlabel("t (s)")
    finish(fig, axes, title + " - sliding variables" if title else "Sliding variables",
           os.path.join(out, "sliding.png"), ctx, runs, ["sigma%d" % i for i in (1, 2, 3)] + ["f%d" % i for i in (1, 2, 3)])


def plot_thrusts(runs, title, out, ctx):
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    t_min, t_max = ctx["T_limits"]
    for r in range(4):
        ax = axes[r // 2, r % 2]
        for k, (label, d) in enumerate(runs):
            ax.plot(d["t"], d["T%d" % (r + 1)], label=label + " (command)", **style(k))
            act = "Tact%d" % (r + 1)
            if act in d and len(d[act]) > 1 and np.any(np.abs(d[act][1:] - d["T%d" % (r + 1)][:-1]) > 1e-6):
                # actual thrust differs from the command (rotor lag, limit, fault): show it
                ax.plot(d["t"], d[act], ls=":", color=style(k)["color"], lw=1.0, label=label + " (actual)")
        if math.isfinite(t_min):
            ax.axhline(t_min, color="r", ls="--", lw=0.8, label="T_min (ctrl.T_min)")
        tops = [np.asarray(d["T%d" % (r + 1)], dtype=float) for _, d in runs]
        top = max([float(np.max(v[np.isfinite(v)])) for v in tops if np.isfinite(v).any()] or [math.nan])
        if math.isfinite(t_max) and t_max <= 1.5 * top:
            ax.axhline(t_max, color="r", ls="-", lw=0.8, label="T_max (ctrl.T_max)")
        elif math.isfinite(t_max):
            # drawing it would flatten the thrusts: say where it is instead
            ax.text(0.99, 0.97, "T_max = %g N (off scale)" % t_max, transform=ax.transAxes, ha="right",
                    va="top", fontsize=8, color="r")
        ax.set_ylabel("T%d (N)" % (r + 1))
    axes[1, 0].set_xlabel("t (s)")
    axes[1, 1].set_xlabel("t (s)")
    finish(fig, axes, title + " - rotor thrusts" if title else "Rotor thrusts", os.path.join(out, "thrusts.png"), ctx,
           runs, ["T%d" % i for i in (1, 2, 3, 4)] + ["Tact%d" % i for i in (1, 2, 3, 4)])


def plot_torques(runs, title, out, ctx):
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    names = ("u2 (roll)", "u3 (pitch)", "u4 (yaw)")
    dist = ("taud_x", "taud_y", "taud_z")
    for i, ax in enumerate(axes):
        for k, (label, d) in enumerate(runs):
            ax.plot(d["t"], d["u%d" % (i + 2)], label=label, **style(k))
        d0 = runs[0][1]
        if dist[i] in d0 and np.any(d0[dist[i]] != 0.0):
            ax.plot(d0["t"], d0[dist[i]], "k:", lw=1.0, label="disturbance torque (%s run)" % runs[0][0])
        ax.set_ylabel(names[i] + " (N m)")
    axes[-1].set_xlabel("t (s)")
    finish(fig, axes, title + " - torques" if title else "Torques", os.path.join(out, "torques.png"), ctx,
           runs, ["u2", "u3", "u4", "taud_x", "taud_y", "taud_z"])


def context(runs, sc):
    """What every panel needs to know: gust window, thrust limits, divergences."""
    amp, g0, dur = key_float(sc, "wind.gust_amp"), key_float(sc, "wind.gust_start"), key_float(sc, "wind.gust_duration")
    gust = (g0, g0 + dur) if (math.isfinite(amp) and amp != 0.0 and math.isfinite(g0 + dur)) else (0.0, 0.0)
    duration = key_float(sc, "run.duration")
    dt = facts()[1]
    ends = [float(d["t"][-1]) + dt for _, d in runs]
    if not math.isfinite(duration):
        duration = max(ends)
    div = []
    for k, ((label, _), end) in enumerate(zip(runs, ends)):
        if end < duration - 1.5 * dt:
            div.append((label, end - dt, style(k)["color"]))
    # fault.* onsets of the faults the scenario switches on (docs/SITL.md section 3)
    faults = [(t_key, key_float(sc, "fault." + t_key)) for on, t_key in (
        ("rotor", "rotor_t"), ("gyro_step_p", "gyro_step_t"), ("gyro_step_q", "gyro_step_t"),
        ("gyro_step_r", "gyro_step_t"), ("stale_ticks", "stale_t"), ("spike_amp", "spike_t"),
        ("nan_ticks", "nan_t"), ("missed_ticks", "missed_t")) if key_float(sc, "fault." + on) not in (0.0,)
        and math.isfinite(key_float(sc, "fault." + on))]
    faults = sorted(set(("fault." + k, t) for k, t in faults if math.isfinite(t)))
    return {"gust": gust, "diverged": div, "faults": faults,
            "T_limits": (key_float(sc, "ctrl.T_min"), key_float(sc, "ctrl.T_max"))}


def main(argv):
    ap = ArgParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("logs", nargs="+", help="log files (LOG.csv or LOG.csv=LABEL)")
    ap.add_argument("--labels", help="comma-separated labels, one per log")
    ap.add_argument("--title", default="", help="figure title prefix")
    ap.add_argument("--scenario", default="", help="resolved scenario (smc_sitl --print-scenario) of the runs")
    ap.add_argument("--out", required=True, help="output folder for the PNGs")
    ap.add_argument("--max-points", type=int, default=MAX_POINTS,
                    help="rows kept per log (every k-th tick and the last; default %d)" % MAX_POINTS)
    args = ap.parse_args(argv)
    if args.max_points < 2:
        raise InputError("--max-points %d: expected an integer >= 2" % args.max_points)

    labels = args.labels.split(",") if args.labels else []
    runs = []
    for k, spec in enumerate(args.logs):
        path, _, label = spec.partition("=")
        if not label:
            label = labels[k] if k < len(labels) else os.path.splitext(os.path.basename(path))[0]
        runs.append((label, load(path, args.max_points)))
    ctx = context(runs, load_scenario(args.scenario))
    prepare_outdir(args.out, "--out")
    for plot in (plot_angles, plot_rates, plot_sliding, plot_thrusts, plot_torques):
        plot(runs, args.title, args.out, ctx)
    return 0


if __name__ == "__main__":
    sys.exit(run_main(PROG, main, sys.argv[1:]))
