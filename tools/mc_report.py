#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
#
# This file is part of paparazzi.
#
# paparazzi is free software; you can redistribute it and/or modify
# it under the terms of the GNU General Public License as published by
# the Free Software Foundation; either version 2, or (at your option)
# any later version.
#
# paparazzi is distributed in the hope that it will be useful,
# but WITHOUT ANY WARRANTY; without even the implied warranty of
# MERCHANTABILITY or FITNESS FOR A PARTICULAR PURPOSE.  See the
# GNU General Public License for more details.
#
# You should have received a copy of the GNU General Public License
# along with paparazzi; see the file COPYING.  If not, see
# <http://www.gnu.org/licenses/>.
"""Aggregate report of a Monte Carlo campaign (smc_mc --report DIR).

Reads the RUNS.csv written by build/sw/sitl/smc_mc and writes, in DIR:
  report.md        per law: runs, diverged, and median / 95th percentile /
                   worst of RMS roll error, max roll error after 1 s,
                   chattering index, saturation time, control effort
                   (statistics over the runs that completed; diverged runs
                   are counted, not averaged); paired wins (same draw);
  summary.md       the same tables without what depends on the machine
                   (threads, wall time) or is a figure, with the SHA-256 of
                   RUNS.csv: what docs/robustness/ commits, and what CTest
                   robustness_summaries regenerates and compares;
  box_<metric>.png box plots, every law side by side.
Usage: mc_report.py --runs RUNS.csv --out DIR [--scenario FILE] [--meta k=v;k=v] [--title TEXT] [--skip-bad-rows]
                    [--smc-mc EXE]
The runs CSV's columns (which are drawn parameters, which metrics, their
units) are smc_mc's own (`smc_mc --describe`, tools/sitl_facts.py): EXE, else
$SMC_MC, else smc_mc beside the smc_sitl that tools/sitl_facts.py finds;
smc_mc --report passes itself.
Every row is checked (status, diverged flag, finite metrics >= 0, drawn
parameters, the crc32 checksum when the column is there, no (law, run)
twice): the first bad one is an error naming file:line and column (exit 2),
or with --skip-bad-rows every bad row is left out, counted and listed in the
report. An undefined metric (an empty field: NaN or inf in the run) is
counted in the table ("k undefined").
Needs numpy and matplotlib (Debian python3-matplotlib: /usr/bin/python3).
"""

import argparse
import hashlib
import math
import os
import sys
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sitl_facts  # noqa: E402
import tool_io  # noqa: E402

tool_io.require_plotting("mc_report", __name__ == "__main__")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from tool_io import ArgParser, InputError, prepare_outdir, read_csv_rows, run_main, write_atomic  # noqa: E402

RATIO = 5.0  # laws whose medians differ by more than this get a log axis

# The metrics the report shows, in its order: (column, label, format); the
# unit is the column's (smc_mc --describe).
METRICS = [
    ("rms_phi_deg", "RMS roll error", "%.3g"),
    ("max_phi_deg", "max roll error after 1 s", "%.3g"),
    ("chattering", "chattering index", "%.3g"),
    ("saturation_time_s", "rotor saturation time", "%.3g"),
    ("control_effort", "control effort", "%.3g"),
    ("rms_theta_deg", "RMS pitch error", "%.3g"),
    ("rms_psi_deg", "RMS yaw error", "%.3g"),
]
BOXES = ["rms_phi_deg", "max_phi_deg", "chattering", "saturation_time_s", "control_effort"]
SMC_MC = None  # smc_mc to ask (--smc-mc); None: sitl_facts.mc_executable()


def facts():
    """(drawn, drawn_faults, units) of smc_mc's runs CSV: the drawn plant,
    wind and noise parameters, the drawn fault parameters (the columns of a
    campaign that draws faults, issue 23; absent otherwise), {column: unit}."""
    try:
        cols = sitl_facts.runs_columns(SMC_MC)
    except sitl_facts.FactsError as e:
        raise InputError(str(e)) from None
    return ([c["name"] for c in cols if c["role"] == "drawn"], [c["name"] for c in cols if c["role"] == "fault"],
            {c["name"]: c["unit"] for c in cols})


def unit(col):
    units = facts()[2]
    if col not in units:
        raise InputError("%s: not a column of %s's runs CSV" % (col, sitl_facts.mc_executable(SMC_MC)))
    return units[col]


STATUS = {"ok": "0", "diverged": "1", "config": "0"}  # status word -> its diverged flag


def fnum(text):
    if text is None or text == "":
        return math.nan
    try:
        return float(text)
    except ValueError:
        return math.nan


def strict_num(text):
    """A finite number as smc_mc writes it (no 'nan', 'inf', spaces); None otherwise."""
    t = text.strip()
    if t != text or not t or t.lower().lstrip("+-") in ("nan", "inf", "infinity"):
        return None
    try:
        v = float(t)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def row_problem(header, r):
    """(column index, why) of the first bad field of a row, or None (docs/SCALING.md section 2)."""
    col = {name: i for i, name in enumerate(header)}
    law, run, status = r[col["law"]], r[col["run"]], r[col["status"]]
    if not law or not all(ch.isalnum() or ch == "_" for ch in law):
        return col["law"], "'%.20s' is not a law name" % law
    if not run.isdigit() or (len(run) > 1 and run[0] == "0"):
        return col["run"], "'%.20s' is not a run index" % run
    if status not in STATUS:
        return col["status"], "'%.20s' is not a status (ok, diverged, config)" % status
    if r[col["diverged"]] != STATUS[status]:
        return col["diverged"], "'%.20s' disagrees with status %s" % (r[col["diverged"]], status)
    for name in [m[0] for m in METRICS]:
        v = r[col[name]]
        if status == "config" and v != "":
            return col[name], "'%.20s' in a run whose configuration was refused (no metrics)" % v
        x = strict_num(v) if v != "" else 0.0
        if x is None or x < 0.0:
            return col[name], "'%.20s' is not a finite number >= 0 (an undefined value is an empty field)" % v
    for name in [d for d in facts()[0] if d in col]:
        if strict_num(r[col[name]]) is None:
            return col[name], "'%.20s' is not a finite number" % r[col[name]]
    if "crc32" in col and col["crc32"] == len(header) - 1:
        text = ",".join(r[:-1])
        if r[-1] != "%08x" % zlib.crc32(text.encode("ascii")):
            return col["crc32"], "'%.20s' is not the checksum of the row (edited or corrupted)" % r[-1]
    return None


def load(path, skip_bad=False):
    """Rows as dicts and the laws in order; a bad or duplicated row is an
    InputError naming file:line and column, or with skip_bad is left out and
    listed in the returned skipped lines."""
    need = ["run", "law", "status", "diverged"] + [m[0] for m in METRICS]
    header, body = read_csv_rows(path, "runs", need)
    rows, laws, skipped, seen = [], [], [], {}
    for n, r in enumerate(body, start=2):
        bad = row_problem(header, r)
        if bad is None and (r[header.index("law")], r[header.index("run")]) in seen:
            bad = (header.index("run"), "%s run %s again (first at line %d)" % (
                r[header.index("law")], r[header.index("run")], seen[(r[header.index("law")], r[header.index("run")])]))
        if bad is not None:
            msg = "%s:%d: column %d (%s): %s" % (path, n, bad[0] + 1, header[bad[0]], bad[1])
            if not skip_bad:
                raise InputError("runs %s (give --skip-bad-rows to leave such rows out, counted)" % msg)
            skipped.append(msg)
            continue
        d = dict(zip(header, r))
        seen[(d["law"], d["run"])] = n
        rows.append(d)
        if d["law"] not in laws:
            laws.append(d["law"])
    if not rows:
        raise InputError("runs %s: no valid row (%d left out)" % (path, len(skipped)))
    return rows, laws, skipped


def stats(values):
    v = np.array([x for x in values if math.isfinite(x)], dtype=float)
    if v.size == 0:
        return (math.nan, math.nan, math.nan)
    return (float(np.median(v)), float(np.percentile(v, 95)), float(np.max(v)))


def fmt(fmtstr, x):
    return "n/a" if not math.isfinite(x) else fmtstr % x


def undefined_note(rows, law, col):
    """' (k undefined)' when k completed runs have no value (NaN/inf: an empty field) for col."""
    k = sum(1 for r in completed(rows, law) if r[col] == "")
    return " (%d undefined)" % k if k else ""


def completed(rows, law):
    return [r for r in rows if r["law"] == law and r["status"] == "ok"]


def box_scale(ax, data):
    """Log axis when the laws' medians differ by more than RATIO (symlog if a value is <= 0)."""
    meds = [float(np.median(d)) for d in data if np.isfinite(d).any()]
    pos = [m for m in meds if m > 0]
    if len(pos) < 2 or max(pos) / min(pos) <= RATIO:
        return ""
    finite = [x for d in data for x in d if math.isfinite(x)]
    if min(finite) > 0:
        ax.set_yscale("log")
    else:
        ax.set_yscale("symlog", linthresh=min(pos) / 10.0)
    return "; log axis: medians differ %.0fx" % (max(pos) / min(pos))


def write_boxes(rows, laws, outdir, title):
    """One box plot per metric; a metric zero in every completed run gets a line, not an empty plot."""
    files, zero = [], []
    for col in BOXES:
        label, u = next((m[1], unit(m[0])) for m in METRICS if m[0] == col)
        data = []
        for law in laws:
            v = [fnum(r[col]) for r in completed(rows, law)]
            data.append([x for x in v if math.isfinite(x)] or [math.nan])
        finite = [x for d in data for x in d if math.isfinite(x)]
        if finite and all(x == 0.0 for x in finite):
            zero.append(label)
            continue
        fig, ax = plt.subplots(figsize=(7.0, 4.0), dpi=100)
        ax.boxplot(data, whis=(5, 95), showfliers=True, flierprops=dict(markersize=3))
        ax.set_xticks(range(1, len(laws) + 1))
        ax.set_xticklabels(laws)
        ax.set_ylabel("%s (%s)" % (label, u))
        note = box_scale(ax, data)
        ndiv = ["%d/%d diverged" % (sum(1 for r in rows if r["law"] == law and r["diverged"] == "1"),
                                    sum(1 for r in rows if r["law"] == law)) for law in laws]
        for i, t in enumerate(ndiv):
            ax.annotate(t, (i + 1, 1.0), xycoords=("data", "axes fraction"), ha="center", va="bottom",
                        fontsize=8, xytext=(0, 2), textcoords="offset points",
                        color="r" if not t.startswith("0/") else "0.3")
        ax.set_title("%s: %s\n(completed runs; box 25-75 %%, whiskers 5-95 %%, dots beyond%s)" % (
            title, label, note), fontsize=8, pad=14)
        ax.grid(True, axis="y", alpha=0.3)
        fig.tight_layout()
        name = "box_%s.png" % col
        write_atomic(os.path.join(outdir, name),
                     lambda tmp, fig=fig: fig.savefig(tmp, format="png", metadata={"Software": None}))
        plt.close(fig)
        files.append((name, label))
    return files, zero


def sha256_of(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def summary_lines(report, campaign_at, meta, runs):
    """The report's tables without the machine's figures (threads, wall time,
    throughput) and the plots, and with the SHA-256 of the runs file: the
    same campaign gives the same summary on any machine, byte for byte."""
    out = list(report)
    if campaign_at is not None:
        out[campaign_at] = "Campaign: %s runs per law, seed %s." % (meta.get("runs_per_law", "?"),
                                                                  meta.get("seed", "?"))
    out.append("`%s`: SHA-256 `%s` (regenerated, not committed; box plots and the campaign's "
               "throughput in `report.md` next to it)." % (os.path.basename(runs), sha256_of(runs)))
    out.append("")
    return out


def _write_lines(tmp, lines):
    with open(tmp, "w") as f:
        f.write("\n".join(lines))


def main(argv):
    ap = ArgParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", required=True, help="RUNS.csv from smc_mc")
    ap.add_argument("--out", required=True, help="output directory")
    ap.add_argument("--scenario", default="", help="scenario file (named in the report)")
    ap.add_argument("--meta", default="", help="k=v;k=v from smc_mc (seed, spreads, throughput)")
    ap.add_argument("--title", default="", help="report title (default: the scenario's name)")
    ap.add_argument("--skip-bad-rows", action="store_true",
                    help="leave out malformed or duplicated rows, counted and listed in the report "
                         "(default: the first one is an error naming file:line and column)")
    ap.add_argument("--smc-mc", default=None, help="smc_mc whose --describe gives the runs columns "
                    "(default: $SMC_MC, else beside smc_sitl)")
    a = ap.parse_args(argv)
    global SMC_MC
    SMC_MC = a.smc_mc

    rows, laws, skipped = load(a.runs, a.skip_bad_rows)
    prepare_outdir(a.out, "report directory")
    meta = dict(kv.split("=", 1) for kv in a.meta.split(";") if "=" in kv)
    title = a.title or (os.path.splitext(os.path.basename(a.scenario))[0] if a.scenario else "Monte Carlo")
    boxes, zero = write_boxes(rows, laws, a.out, title)

    runs_per_law = {law: sum(1 for r in rows if r["law"] == law) for law in laws}
    L = []
    L.append("# Monte Carlo report: %s" % title)
    L.append("")
    L.append("Generated by `tools/mc_report.py` from `%s`%s." % (
        os.path.basename(a.runs), (" (scenario `%s`)" % a.scenario) if a.scenario else ""))
    campaign_at = None
    if meta:
        L.append("")
        campaign_at = len(L)
        L.append("Campaign: %s runs per law, seed %s, %s threads, %s s wall, **%s runs/s**." % (
            meta.get("runs_per_law", "?"), meta.get("seed", "?"), meta.get("threads", "?"),
            meta.get("wall_s", "?"), meta.get("runs_per_s", "?")))
        wind = ("mean wind fixed at the scenario's" if fnum(meta.get("wind_max")) == 0 else
                "mean wind drawn uniformly in [%s, %s] m/s" % (meta.get("wind_min", "?"), meta.get("wind_max", "?")))
        noise = ("sensor noise as configured in the scenario" if fnum(meta.get("sensor_noise")) == 0 else
                 "sensor noise scaled by U[0, %s]" % meta.get("sensor_noise", "?"))
        L.append("Plant spreads (relative half-widths of uniform draws): inertias %s, c %s, kT %s, kM %s, "
                 "rotor lag %s; %s; %s; a fresh turbulence and noise seed per run." % (
                     meta.get("J_spread", "?"), meta.get("c_spread", "?"), meta.get("kT_spread", "?"),
                     meta.get("kM_spread", "?"), meta.get("tau_spread", "?"), wind, noise))
        if meta.get("sets"):
            L.append("Overrides: `%s`." % meta["sets"])
    if skipped:
        L.append("")
        L.append("**%d malformed or duplicated row%s left out** (`--skip-bad-rows`); not counted anywhere below:" % (
            len(skipped), "s" if len(skipped) > 1 else ""))
        L.append("")
        for m in skipped[:20]:
            L.append("- `%s`" % m)
        if len(skipped) > 20:
            L.append("- ... and %d more" % (len(skipped) - 20))
    L.append("")
    L.append("Every law flies the same draws (run i of each law: same plant, wind and noise "
             "seed). Statistics are over the runs that completed; diverged runs "
             "(|phi| or |theta| > 90 deg, a rate > 50 rad/s, or a non-finite state) are counted "
             "separately and excluded, so a law with many divergences looks better in the "
             "statistics than it is: read the two columns together.")
    L.append("")
    L.append("## Summary")
    L.append("")
    L.append("| law | runs | diverged | RMS roll median (deg) | RMS roll p95 (deg) | RMS roll worst (deg) "
             "| max roll err p95 (deg) | chattering median (N m/s) | saturation median (s) |")
    L.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for law in laws:
        ok = completed(rows, law)
        ndiv = sum(1 for r in rows if r["law"] == law and r["diverged"] == "1")
        rms = stats([fnum(r["rms_phi_deg"]) for r in ok])
        mx = stats([fnum(r["max_phi_deg"]) for r in ok])
        ch = stats([fnum(r["chattering"]) for r in ok])
        sat = stats([fnum(r["saturation_time_s"]) for r in ok])
        L.append("| %s | %d | %d | %s | %s | %s | %s | %s | %s |" % (
            law, runs_per_law[law], ndiv, fmt("%.3g", rms[0]), fmt("%.3g", rms[1]), fmt("%.3g", rms[2]),
            fmt("%.3g", mx[1]), fmt("%.3g", ch[0]), fmt("%.3g", sat[0])))
    L.append("")
    L.append("## Every metric (median / p95 / worst over completed runs)")
    L.append("")
    L.append("| metric | " + " | ".join(laws) + " |")
    L.append("|---|" + "---:|" * len(laws))
    for col, label, f in METRICS:
        cells = []
        for law in laws:
            s = stats([fnum(r[col]) for r in completed(rows, law)])
            cells.append("%s / %s / %s%s" % (fmt(f, s[0]), fmt(f, s[1]), fmt(f, s[2]), undefined_note(rows, law, col)))
        L.append("| %s (%s) | %s |" % (label, unit(col), " | ".join(cells)))
    L.append("")

    # Paired comparison: per draw, which law has the lower RMS roll error
    # (a diverged run loses against a completed one; two diverged: no winner).
    by = {}
    for r in rows:
        by.setdefault(r["law"], {})[r["run"]] = r
    L.append("## Paired wins on RMS roll error")
    L.append("")
    L.append("Row law against column law: share of the draws where the row law has the lower RMS roll "
             "error (a diverged run loses against a completed one; ties and double divergences count for neither).")
    L.append("")
    L.append("| | " + " | ".join(laws) + " |")
    L.append("|---|" + "---:|" * len(laws))
    for a_law in laws:
        cells = []
        for b_law in laws:
            if a_law == b_law:
                cells.append("-")
                continue
            wins = n = 0
            for run, ra in by[a_law].items():
                rb = by[b_law].get(run)
                if rb is None:
                    continue
                n += 1
                da, db = ra["status"] != "ok", rb["status"] != "ok"
                if da and db:
                    continue
                if db and not da:
                    wins += 1
                elif not da and fnum(ra["rms_phi_deg"]) < fnum(rb["rms_phi_deg"]):
                    wins += 1
            cells.append("%.0f %%" % (100.0 * wins / n) if n else "n/a")
        L.append("| %s | %s |" % (a_law, " | ".join(cells)))
    L.append("")

    L.append("## Drawn parameters (all laws share them)")
    L.append("")
    L.append("| parameter | min | median | max |")
    L.append("|---|---:|---:|---:|")
    first = [r for r in rows if r["law"] == laws[0]]
    drawn, drawn_faults, _ = facts()
    for col in drawn + [c for c in drawn_faults if first and c in first[0]]:
        v = np.array([fnum(r[col]) for r in first if math.isfinite(fnum(r[col]))])
        if v.size:
            L.append("| %s | %.4g | %.4g | %.4g |" % (col, v.min(), np.median(v), v.max()))
    L.append("")
    summary = summary_lines(L, campaign_at, meta, a.runs)
    L.append("## Box plots")
    L.append("")
    for name, label in boxes:
        L.append("![%s](%s)" % (label, name))
        L.append("")
    for label in zero:
        L.append("No box plot of the %s: it is 0 in every completed run of every law." % label)
        L.append("")
    report = os.path.join(a.out, "report.md")

    def write_report(tmp):
        with open(tmp, "w") as f:
            f.write("\n".join(L))

    write_atomic(report, write_report)
    write_atomic(os.path.join(a.out, "summary.md"), lambda tmp: _write_lines(tmp, summary))
    print("mc_report: wrote %s, summary.md and %d plots%s" % (report, len(boxes), (
        "; %d bad rows left out (listed in the report)" % len(skipped)) if skipped else ""))
    return 0


if __name__ == "__main__":
    sys.exit(run_main("mc_report", main, sys.argv[1:]))
