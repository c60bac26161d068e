#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""A stand-in for build/sw/sitl/smc_mc in the tuner's failure tests: same
command line, a runs.csv with the columns the tuner reads, computed in
closed form from the candidate's [law.NAME] gains so that the optimum is
known (every searched gain at FAKE_OPT times its start is best).

Environment: FAKE_MODE = ok (default) | nan (every RMS is NaN) |
chatter (every draw chatters 1 N m/s per axis: never feasible) | lost (every
draw diverges) | crash (smc_mc dies of SIGABRT, no runs.csv, from the call after FAKE_CRASH_AFTER
calls counted in FAKE_CALLS, default 0); FAKE_BAD_LAWS: comma-separated laws that get FAKE_MODE, the
others ok (default: all get it); FAKE_SLEEP seconds per call; FAKE_CALLS a
file that gets one line per call."""

import math
import os
import sys
import time

COLS = ("law,run,seed,status,diverged,t_end,rms_phi_deg,rms_theta_deg,rms_psi_deg,max_phi_deg,max_theta_deg,"
        "max_psi_deg,control_effort,chattering,saturation_time_s,chattering_phi,chattering_theta,chattering_psi")


def section(path, law):
    out, cur = {}, None
    with open(path) as f:
        for raw in f:
            line = raw.split("#")[0].strip()
            if line.startswith("["):
                cur = line.strip("[]")
            elif cur == "law." + law and "=" in line:
                k, v = (x.strip() for x in line.split("=", 1))
                out[k] = float(v)
    return out


def main(argv):
    args, sets = {}, []
    i = 0
    while i < len(argv):
        if argv[i] == "--set":
            sets.append(argv[i + 1])
        else:
            args[argv[i]] = argv[i + 1]
        i += 2
    laws = ([s.split("=", 1)[1] for s in sets if s.startswith("mc.laws=")] or ["smc,pid,indi"])[0]
    if os.environ.get("FAKE_CALLS"):
        with open(os.environ["FAKE_CALLS"], "a") as f:
            f.write(laws + "\n")
    time.sleep(float(os.environ.get("FAKE_SLEEP", "0")))
    calls = 0
    if os.environ.get("FAKE_CALLS") and os.path.exists(os.environ["FAKE_CALLS"]):
        with open(os.environ["FAKE_CALLS"]) as f:
            calls = sum(1 for _ in f)
    if os.environ.get("FAKE_MODE") == "crash" and calls > int(os.environ.get("FAKE_CRASH_AFTER", "0")):
        print("smc_mc: stand-in crash (FAKE_MODE=crash)", file=sys.stderr)
        sys.stderr.flush()
        os.abort()
    rows = [COLS]
    for law in laws.split(","):
        rows += law_rows(law, args)
    with open(args["--out"], "w") as f:
        f.write("\n".join(rows) + "\n")
    return 0


def law_rows(law, args):
    bad = os.environ.get("FAKE_BAD_LAWS")
    mode = os.environ.get("FAKE_MODE", "ok") if (not bad or law in bad.split(",")) else "ok"
    g = section(args["--scenario"], law)
    # distance of the gains from the known optimum, in log space
    d = sum(math.log(v) ** 2 for k, v in g.items() if v > 0 and not k.endswith(("alpha", "beta")))
    rows = []
    for r in range(int(args["--runs"])):
        rms = 1.0 + d + 0.01 * r
        chat = 0.05 if mode != "chatter" else 1.0
        st, dv = ("diverged", 1) if mode == "lost" else ("ok", 0)
        rms_s = "nan" if mode == "nan" else repr(rms)
        rows.append("%s,%d,%d,%s,%d,7,%s,0.1,0.1,%r,0.1,0.1,0.01,%r,0,%r,%r,%r"
                    % (law, r, r, st, dv, rms_s, rms / 2, 3 * chat, chat, chat, chat))
    return rows


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
