#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""The Monte Carlo fault table (docs/ROBUSTNESS.md section 3, issue 23).

Reads one runs CSV of smc_mc per fault campaign and writes a Markdown table:
per campaign and law, the runs lost (diverged), the median and the 95th
percentile of the RMS roll error, the 95th percentile of the max roll
error after 1 s, and the median chattering, the statistics over the runs
that completed, computed as tools/mc_report.py computes them (numpy median
and percentile), so the two agree.

With --compact FILE.md also a compact table, one row per law and one column
per campaign, each cell "lost / RMS roll p95".

usage: fault_mc_table.py --title TEXT --out TABLE.md [--compact FILE.md] NAME=RUNS.csv [NAME=RUNS.csv ...]
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mc_report import completed, fmt, fnum, load, stats  # noqa: E402
from tool_io import ArgParser, InputError, run_main, write_atomic  # noqa: E402


def law_row(rows, law):
    """runs, lost, and (median, p95, worst) of RMS roll, max roll error, chattering over completed runs."""
    mine = [r for r in rows if r["law"] == law]
    ok = completed(rows, law)
    lost = sum(1 for r in mine if r["diverged"] == "1")
    return (len(mine), lost, stats([fnum(r["rms_phi_deg"]) for r in ok]),
            stats([fnum(r["max_phi_deg"]) for r in ok]), stats([fnum(r["chattering"]) for r in ok]))


def table(title, data):
    L = ["%s" % title, "",
         "| campaign | law | runs | lost | RMS roll median (deg) | RMS roll p95 (deg) "
         "| max roll err p95 (deg) | chattering median (N m/s) |",
         "|---|---|---:|---:|---:|---:|---:|---:|"]
    for name, rows, laws in data:
        for law in laws:
            n, lost, rms, mx, ch = law_row(rows, law)
            L.append("| %s | %s | %d | %d | %s | %s | %s | %s |" % (
                name, law, n, lost, fmt("%.3g", rms[0]), fmt("%.3g", rms[1]), fmt("%.3g", mx[1]),
                fmt("%.3g", ch[0])))
    return "\n".join(L) + "\n"


def compact(title, data):
    laws = []
    for _, _, ls in data:
        laws += [law for law in ls if law not in laws]
    L = ["%s, lost runs / RMS roll p95 (deg) per campaign:" % title.rstrip(":"), "",
         "| law | %s |" % " | ".join(name for name, _, _ in data),
         "|---|%s" % "".join("---:|" for _ in data)]
    for law in laws:
        cells = []
        for _, rows, ls in data:
            if law in ls:
                _, lost, rms, _, _ = law_row(rows, law)
                cells.append("%d / %s" % (lost, fmt("%.3g", rms[1])))
            else:
                cells.append("")
        L.append("| %s | %s |" % (law, " | ".join(cells)))
    return "\n".join(L) + "\n"


def main(argv):
    ap = ArgParser(prog="fault_mc_table.py", description=__doc__.splitlines()[0])
    ap.add_argument("--title", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--compact")
    ap.add_argument("runs", nargs="+", help="NAME=RUNS.csv")
    a = ap.parse_args(argv[1:])
    campaigns = []
    for item in a.runs:
        if "=" not in item or item.startswith("="):
            raise InputError("'%s': expected NAME=RUNS.csv" % item)
        name, path = item.split("=", 1)
        campaigns.append((name, path))
    data = [(name,) + tuple(load(path)[:2]) for name, path in campaigns]  # (rows, laws); a bad row is an error
    outs = [(a.out, table(a.title, data))]
    if a.compact:
        outs.append((a.compact, compact(a.title, data)))
    for path, text in outs:
        def write(tmp, text=text):
            with open(tmp, "w") as fh:
                fh.write(text)
        write_atomic(path, write)
        print("fault_mc_table: wrote %s" % path)
    return 0


if __name__ == "__main__":
    sys.exit(run_main("fault_mc_table.py", main, sys.argv))
