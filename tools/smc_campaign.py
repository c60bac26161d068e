# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Run build/sw/sitl/smc_mc as a subprocess and summarise its runs.csv per law
(the columns of docs/ROBUSTNESS.md "Rows"), for tools/smc_tune.py and
tools/tuning_report.py. Standard library only."""

import csv
import math
import os
import subprocess
import tempfile

# Per-law statistics over one campaign (name, column, quantile or None for a count).
AXES = ("phi", "theta", "psi")
STATS = ("lost", "rms_med", "rms_p95", "max_p95", "chat_med", "effort_med", "sat_max")


class CampaignError(RuntimeError):
    """smc_mc refused the campaign or its CSV is not what it writes."""


class SmcMcCrashed(OSError):
    """smc_mc died of a signal: the environment's fault, not the candidate's
    (the tuner stops with exit 3, its state kept for --resume)."""


def quantile(xs, q):
    """Linear-interpolation quantile (numpy's default), NaN when empty."""
    xs = sorted(xs)
    if not xs:
        return float("nan")
    pos = q * (len(xs) - 1)
    lo = int(math.floor(pos))
    hi = min(lo + 1, len(xs) - 1)
    return xs[lo] + (xs[hi] - xs[lo]) * (pos - lo)


def run_smc_mc(smc_mc, scenario, laws, runs, seed, sets=(), jobs=None, csv_path=None):
    """Run one campaign; returns the CSV rows (dicts). sets: "section.key=value" strings;
    laws: a list, or None for the campaign's own mc.laws."""
    own = csv_path is None
    if own:
        fd, csv_path = tempfile.mkstemp(prefix="smc_tune_", suffix=".csv")
        os.close(fd)
    cmd = [smc_mc, "--scenario", scenario, "--runs", str(runs), "--seed", str(seed), "--out", csv_path]
    if laws:  # None: the campaign's mc.laws (default every registered law)
        cmd += ["--set", "mc.laws=" + ",".join(laws)]
    if jobs:
        cmd += ["--jobs", str(jobs)]
    for s in sets:
        cmd += ["--set", s]
    try:
        # OSError (no such binary, being relinked) propagates: no campaign's fault
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
        if p.returncode < 0:
            raise SmcMcCrashed("%s died of signal %d: %s" % (" ".join(cmd), -p.returncode, p.stderr.strip()[-200:]))
        if p.returncode != 0:
            raise CampaignError("%s exited %d: %s" % (" ".join(cmd), p.returncode, p.stderr.strip()))
        with open(csv_path, newline="") as f:
            rows = list(csv.DictReader(f))
    finally:
        if own and os.path.exists(csv_path):
            os.remove(csv_path)
    if not rows or "max_phi_deg" not in rows[0]:
        raise CampaignError("%s: no runs or unexpected columns" % csv_path)
    return rows


def _col(rows, key):
    return [float(r[key]) for r in rows if r[key] != ""]


def law_stats(rows, law):
    """Statistics of one law: lost draws; over the completed draws the median and
    p95 of the RMS roll error, p95 of the max roll error after 1 s, median
    chattering and effort, the largest rotor saturation time, and the p95
    max pitch and yaw errors after 1 s (held at 0 here)."""
    mine = [r for r in rows if r["law"] == law]
    if not mine:
        raise CampaignError("law %s: no rows" % law)
    ok = [r for r in mine if r["status"] == "ok"]
    rms = _col(ok, "rms_phi_deg")
    return {"law": law, "n": len(mine), "lost": len(mine) - len(ok),
            "rms_med": quantile(rms, 0.5), "rms_p95": quantile(rms, 0.95),
            "max_p95": quantile(_col(ok, "max_phi_deg"), 0.95),
            "max_theta_p95": quantile(_col(ok, "max_theta_deg"), 0.95),
            "max_psi_p95": quantile(_col(ok, "max_psi_deg"), 0.95),
            "chat_med": quantile(_col(ok, "chattering"), 0.5),
            "effort_med": quantile(_col(ok, "control_effort"), 0.5),
            "sat_max": max(_col(ok, "saturation_time_s") or [0.0]),
            "sat_mean": (sum(_col(ok, "saturation_time_s")) / len(ok)) if ok else float("nan"),
            "chat_axis_med": [quantile(_col(ok, "chattering_" + a), 0.5) if ok and ("chattering_" + a) in ok[0]
                              else float("nan") for a in AXES]}


def aero_sets(scale):
    """--set of aero scale s: aero.cd_area = 0.025 s, aero.k_flap = 0.001 s (physics' defaults x s)."""
    return ["aero.cd_area=%.6g" % (0.025 * scale), "aero.k_flap=%.6g" % (0.001 * scale)]


def parse_section(text, law):
    """Ordered (key, value) pairs of the [law.NAME] section in INI text
    (the last occurrence of a key wins, as in the scenario parser)."""
    out, cur = [], None
    for raw in text.splitlines():
        line = raw.split("#")[0].split(";")[0].strip()
        if line.startswith("[") and line.endswith("]"):
            cur = line[1:-1].strip()
        elif cur == "law." + law and "=" in line:
            k, v = (x.strip() for x in line.split("=", 1))
            try:
                val = float(v)
            except ValueError:
                raise ValueError("[law.%s] %s = %r: not a number" % (law, k, v))
            out = [(a, b) for a, b in out if a != k] + [(k, val)]
    if not out:
        raise ValueError("no [law.%s] section with keys" % law)
    return out
