#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Old against new: two smc_mc campaigns of the same draws (the same
scenario, seed and runs: run i of a law has the same drawn plant in both)
flown by two simulator builds whose random streams differ (the turbulence
and noise realisations of a draw are then different ones).

For each law, the statistics of the Monte Carlo summary (tools/mc_report.py:
diverged count, RMS roll error median / p95 / worst, max roll error after
1 s p95, chattering median) of OLD and NEW, and for each but the worst the
paired bootstrap 95 % interval of NEW - OLD (tools/paired_stats.py: the draw
indices resampled jointly, B = 2000, seed 1). A move whose interval contains
0 is what a new realisation of the random inputs gives; one whose interval
excludes 0 is marked "*" (about 1 in 20 is expected by chance when nothing
else changed).

usage: tools/stream_compare.py OLD.csv NEW.csv [--title TEXT]
  prints a markdown table; a bad file: exit 1 with a message naming it
  (exit 2: bad arguments).
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paired_stats  # noqa: E402
from tool_io import InputError, read_csv_rows  # noqa: E402

STATS = [  # (heading, column, statistic)
    ("diverged", "diverged", "lost"),
    ("RMS roll median", "rms_phi_deg", "median"),
    ("RMS roll p95", "rms_phi_deg", "p95"),
    ("RMS roll worst", "rms_phi_deg", "max"),
    ("max roll err p95", "max_phi_deg", "p95"),
    ("chattering median", "chattering", "median"),
]


def load(path):
    """runs.csv as {law: {run: row as a dict}} (tool_io.read_csv_rows' checks)."""
    need = ["law", "run", "diverged", "rms_phi_deg", "max_phi_deg", "chattering"]
    try:
        header, body = read_csv_rows(path, "runs", need)
    except InputError as e:
        raise SystemExit("stream_compare: %s: not a smc_mc runs.csv" % e) from None
    by = {}
    for r in body:
        row = dict(zip(header, r))
        by.setdefault(row["law"], {})[int(row["run"])] = row
    return by


def values(runs, col, idx):
    """Per-draw values, NaN for a diverged run (a lost draw)."""
    out = []
    for i in idx:
        r = runs[i]
        out.append(float("nan") if r["diverged"] == "1" else float(r[col]))
    return out


def fmt(x):
    if isinstance(x, float) and math.isnan(x):
        return "nan"
    if float(x).is_integer() and abs(x) >= 1:
        return "%d" % x
    return "%.3g" % x


def main(argv):
    args = argv[1:]
    title = None
    if "--title" in args:
        k = args.index("--title")
        if k + 1 >= len(args):
            print("stream_compare: --title needs a value", file=sys.stderr)
            return 2
        title = args[k + 1]
        del args[k:k + 2]
    if len(args) != 2:
        print("usage: tools/stream_compare.py OLD.csv NEW.csv [--title TEXT]", file=sys.stderr)
        return 2
    old, new = load(args[0]), load(args[1])
    laws = [law for law in old if law in new]
    if not laws:
        raise SystemExit("stream_compare: %s and %s share no law" % (args[0], args[1]))
    out = []
    if title:
        out.append("%s\n" % title)
    out.append("| law | " + " | ".join(h for h, _, _ in STATS) + " |")
    out.append("|---|" + "---:|" * len(STATS))
    marked = total = 0
    for law in laws:
        idx = sorted(set(old[law]) & set(new[law]))
        if len(idx) != len(old[law]) or len(idx) != len(new[law]):
            raise SystemExit("stream_compare: law %s: the two campaigns do not hold the same runs" % law)
        cells = []
        for _, col, stat in STATS:
            a = values(old[law], col, idx)
            b = values(new[law], col, idx)
            if stat == "max":
                fa = [x for x in a if not math.isnan(x)]
                fb = [x for x in b if not math.isnan(x)]
                cells.append("%s -> %s" % (fmt(max(fa)) if fa else "nan", fmt(max(fb)) if fb else "nan"))
                continue
            ea, eb = paired_stats.statistic(a, stat), paired_stats.statistic(b, stat)
            est, lo, hi = paired_stats.paired(b, a, stat)
            excl = math.isfinite(lo) and math.isfinite(hi) and (lo > 0.0 or hi < 0.0)
            total += 1
            marked += excl
            cells.append("%s -> %s (%s, %s)%s" % (fmt(ea), fmt(eb), fmt(lo), fmt(hi), " *" if excl else ""))
        out.append("| %s | %s |" % (law, " | ".join(cells)))
    out.append("")
    out.append("%d of %d intervals of NEW - OLD exclude 0 (marked *)." % (marked, total))
    print("\n".join(out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
