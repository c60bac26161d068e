#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Plot a Paparazzi flight log of the SMC modules like a SITL log.

Reads a Paparazzi .data flight log (lines "<time> <ac_id> <MSG> <fields>",
arrays comma-separated: what Paparazzi's server, or tools/ppz/udp_data_logger.py
for NPS, writes) with the SMC_ATTITUDE and SMC_MIXER messages, turns them into
the columns of an smc_sitl log (t, phi..psi, phi_d.., Euler rates, sigma1..3,
f1..3, T1..T4, u2..u4) and draws the same figures as tools/plot_sitl.py
(angles, rates, sliding, thrusts, torques), so a real or NPS flight and a
SITL run can be laid side by side (several logs overlay; a SITL .csv may be
mixed in).

The field order comes from the .log next to the .data (the message
definitions Paparazzi's server stores there) when it exists, else from the
project's conf/messages/smc_messages.xml.

usage: ppz_log_plot.py [--title TEXT] [--ac AC_ID] [--skip-bad-lines] --out DIR LOG.data[=LABEL] [SITL.csv[=LABEL] ...]

A malformed SMC_ATTITUDE / SMC_MIXER line (a field more or less, a value
that is not a number, a line cut while writing) is an error naming
FILE:LINE and the field (exit 2); with --skip-bad-lines such lines are left
out and counted on stdout. NaN and inf values are flagged on the figures.
"""

import argparse
import math
import os
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tool_io  # noqa: E402

tool_io.require_plotting("ppz_log_plot", __name__ == "__main__")
import numpy as np  # noqa: E402
import plot_sitl  # noqa: E402  (the figures are plot_sitl's own)
from tool_io import ArgParser, InputError, prepare_outdir, run_main  # noqa: E402

MESSAGES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "conf", "messages", "smc_messages.xml")
WANTED = ("SMC_ATTITUDE", "SMC_MIXER")


def field_specs(data_path):
    """{MSG: [(field, is_array), ...]} from the .log beside the .data, else the project's XML."""
    log = os.path.splitext(data_path)[0] + ".log"
    src = log if os.path.isfile(log) else MESSAGES
    try:
        root = ET.parse(src).getroot()
    except (OSError, ET.ParseError) as e:
        raise InputError("cannot read the message definitions in %s: %s" % (src, e))
    specs = {}
    for m in root.iter("message"):
        if m.get("name") in WANTED:
            specs[m.get("name")] = [(f.get("name"), "[" in f.get("type", "")) for f in m.findall("field")]
    missing = [w for w in WANTED if w not in specs]
    if missing:
        raise InputError("%s defines no %s" % (src, ", ".join(missing)))
    return specs


def line_values(path, n, p, spec):
    """The values of one SMC message line; InputError naming file:line and field otherwise."""
    if len(p) - 3 != len(spec):
        raise InputError("%s:%d: %s has %d fields, its definition %d (a line cut while writing? "
                         "--skip-bad-lines leaves such lines out, counted)" % (path, n, p[2], len(p) - 3, len(spec)))
    vals = []
    for k, ((name, arr), v) in enumerate([(("(time)", False), p[0])] + list(zip(spec, p[3:]))):
        try:
            vals.append([float(x) for x in v.split(",")] if arr else float(v))
        except ValueError:
            raise InputError("%s:%d: %s field %s (column %d): '%.20s' is not a number" % (
                path, n, p[2], name, k + 3 if k else 1, v)) from None
    return vals


def check_widths(path, n, msg, spec, vals, d):
    """An array field has as many values as on the message's earlier lines."""
    for (name, arr), v in zip(spec, vals[1:]):
        if arr and d.get(name) and len(d[name][0]) != len(v):
            raise InputError("%s:%d: %s field %s has %d values, %d on earlier lines" % (
                path, n, msg, name, len(v), len(d[name][0])))


def parse_data(path, ac_id=None):
    """{MSG: {"_t": [log times], field: [values]}}; the first malformed line is an InputError."""
    return read_data(path, ac_id, False)[0]


def read_data(path, ac_id=None, skip_bad=False):
    """{MSG: {"_t": [log times], field: [values]}} of the SMC messages of one
    aircraft, and the malformed lines left out (only with skip_bad: otherwise
    the first one is an InputError naming file:line)."""
    if not os.path.isfile(path):
        raise InputError("%s: no such flight log (a .data file)" % path)
    specs = field_specs(path)
    out = {m: {"_t": []} for m in WANTED}
    skipped = []
    try:
        fp = open(path, "r", encoding="ascii", errors="strict")
    except OSError as e:
        raise InputError("%s: cannot read: %s" % (path, e.strerror or e)) from None
    with fp:
        n = 0
        try:
            for n, line in enumerate(fp, 1):
                p = line.split()
                if not p:
                    continue  # a blank line carries nothing
                if len(p) < 3 and (ac_id is None or (len(p) > 1 and p[1] == str(ac_id))):
                    bad = "%s:%d: not a '<time> <ac_id> <MESSAGE> <fields>' line: '%.40s'" % (path, n, line.strip())
                    if not skip_bad:
                        raise InputError(bad)
                    skipped.append(bad)
                    continue
                if len(p) < 3 or p[2] not in specs or (ac_id is not None and p[1] != str(ac_id)):
                    continue  # another aircraft's or another module's message
                try:
                    vals = line_values(path, n, p, specs[p[2]])
                    check_widths(path, n, p[2], specs[p[2]], vals, out[p[2]])
                except InputError as e:
                    if not skip_bad:
                        raise
                    skipped.append(str(e).split(" (a line cut")[0])
                    continue
                d = out[p[2]]
                d["_t"].append(vals[0])
                for (name, _), v in zip(specs[p[2]], vals[1:]):
                    d.setdefault(name, []).append(v)
        except UnicodeDecodeError:
            raise InputError("%s:%d: not a text flight log (a byte is not ASCII)" % (path, n + 1)) from None
    if not out["SMC_ATTITUDE"]["_t"]:
        raise InputError("%s has no SMC_ATTITUDE message%s" %
                         (path, "" if ac_id is None else " of aircraft %s" % ac_id))
    return out, skipped


def euler_rates(att, rates):
    """Body rates p, q, r to Euler rates (CONTROL_SPEC 1, the core's conversion)."""
    phi, theta = att[:, 0], att[:, 1]
    p, q, r = rates[:, 0], rates[:, 1], rates[:, 2]
    ct = np.cos(theta)
    phid = p + np.tan(theta) * (np.sin(phi) * q + np.cos(phi) * r)
    thetad = np.cos(phi) * q - np.sin(phi) * r
    psid = (np.sin(phi) * q + np.cos(phi) * r) / ct
    return phid, thetad, psid


def to_sitl_columns(msgs):
    """The columns of an smc_sitl log, from the two SMC messages."""
    a = msgs["SMC_ATTITUDE"]
    att = np.array(a["att"])
    ref = np.array(a["att_ref"])
    d = {"t": np.array(a["time"])}
    for i, ax in enumerate(plot_sitl.AXES):
        d[ax] = att[:, i]
        d[ax + "_d"] = ref[:, i]
    d["phidot"], d["thetadot"], d["psidot"] = euler_rates(att, np.array(a["rates"]))
    sig, f, u = np.array(a["sigma"]), np.array(a["slope"]), np.array(a["u"])
    for i in range(3):
        d["sigma%d" % (i + 1)] = sig[:, i]
        d["f%d" % (i + 1)] = f[:, i]
        d["u%d" % (i + 2)] = u[:, i]
    if a.get("dhat"):
        dh = np.array(a["dhat"])
        for i in range(3):
            d["dhat%d" % (i + 1)] = dh[:, i]
    m = msgs["SMC_MIXER"]
    if m["_t"]:
        # the mixer message has no clock of its own: map its log time onto the
        # control time through the attitude messages' (log time, time) pairs
        tm = np.interp(np.array(m["_t"]), np.array(a["_t"]), d["t"])
        thr = np.array(m["thrust"])
        for r in range(4):
            d["T%d" % (r + 1)] = np.interp(d["t"], tm, thr[:, r])
    else:
        for r in range(4):
            d["T%d" % (r + 1)] = np.full_like(d["t"], np.nan)
    return d


def plot_dhat(runs, title, out, ctx):
    """dhat.png: the observer's disturbance estimate per axis (SMC_ATTITUDE.dhat,
    rad/s^2; 0 for the laws without observer), for the logs that carry it."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    have = [(label, d) for label, d in runs if "dhat1" in d]
    if not have:
        return
    fig, ax = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
    for label, d in have:
        for i, name in enumerate(("roll", "pitch", "yaw")):
            ax[i].plot(d["t"], d["dhat%d" % (i + 1)], lw=1, label=label)
            ax[i].set_ylabel("dhat %s (rad/s$^2$)" % name)
    for x in ax:
        x.grid(True, alpha=0.3)
    ax[0].legend(fontsize=8, loc="upper right")
    ax[0].set_title((title + " " if title else "") + "disturbance estimate")
    ax[2].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "dhat.png"), dpi=90)
    plt.close(fig)


def main(argv):
    ap = ArgParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("logs", nargs="+", help="LOG.data (Paparazzi) or LOG.csv (smc_sitl), optionally =LABEL")
    ap.add_argument("--title", default="", help="figure title prefix")
    ap.add_argument("--ac", default=None, help="aircraft id to keep (default: every line)")
    ap.add_argument("--out", required=True, help="output folder for the PNGs")
    ap.add_argument("--skip-bad-lines", action="store_true",
                    help="leave out malformed SMC lines, counted on stdout (default: the first is an error)")
    args = ap.parse_args(argv)
    runs = []
    for spec in args.logs:
        path, _, label = spec.partition("=")
        label = label or os.path.splitext(os.path.basename(path))[0]
        if path.endswith(".csv"):
            runs.append((label, plot_sitl.load(path)))
        else:
            msgs, skipped = read_data(path, args.ac, args.skip_bad_lines)
            if skipped:
                print("%s: %d malformed line%s left out (--skip-bad-lines), first: %s" % (
                    path, len(skipped), "s" if len(skipped) > 1 else "", skipped[0]))
            runs.append((label, to_sitl_columns(msgs)))
    prepare_outdir(args.out, "--out")
    # A flight log has no scenario: no gust window, no fault onsets, and runs
    # of different lengths are flights, not divergences.
    ctx = {"gust": (0.0, 0.0), "diverged": [], "faults": [], "T_limits": (math.nan, math.nan)}
    for plot in (plot_sitl.plot_angles, plot_sitl.plot_rates, plot_sitl.plot_sliding,
                 plot_sitl.plot_thrusts, plot_sitl.plot_torques, plot_dhat):
        plot(runs, args.title, args.out, ctx)
    return 0


if __name__ == "__main__":
    sys.exit(run_main("ppz_log_plot", main, sys.argv[1:]))
