#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""tools/ppz_log_plot.py on a deterministic sample .data log it writes itself
(closed-form trajectory), and on the NPS flight logs when they exist.

    test_ppz_log_plot.py REPO_ROOT [NPS_LOG_DIR]

Checks: the attitude and reference come back unchanged; the Euler rates the
tool computes from the logged body rates equal the closed-form derivatives
of the trajectory (the sample's body rates are the exact inverse kinematics);
the mixer thrusts, logged at another rate and clock, are mapped onto the
control time (linear in t: interpolation is exact); a malformed field is
refused naming the line; the five figures of plot_sitl.py are written.
"""
import math
import os
import shutil
import subprocess
import sys
import tempfile

REPO = sys.argv[1]
TOOLS = os.path.join(REPO, "tools")
sys.path.insert(0, TOOLS)
import ppz_log_plot  # noqa: E402

A, B, C, W = 0.2, 0.1, 0.3, 2.0  # phi = A sin wt, theta = B cos wt, psi = C t


def traj(t):
    phi, theta, psi = A * math.sin(W * t), B * math.cos(W * t), C * t
    dphi, dtheta, dpsi = A * W * math.cos(W * t), -B * W * math.sin(W * t), C
    # inverse of the Euler-rate kinematics: body rates
    p = dphi - math.sin(theta) * dpsi
    q = math.cos(phi) * dtheta + math.sin(phi) * math.cos(theta) * dpsi
    r = -math.sin(phi) * dtheta + math.cos(phi) * math.cos(theta) * dpsi
    return (phi, theta, psi), (dphi, dtheta, dpsi), (p, q, r)


def thrust(t, i):
    return 0.9 + 0.01 * (i + 1) * t


def arr(v):
    return ",".join(repr(float(x)) for x in v)


def write_sample(path):
    with open(path, "w") as f:
        for k in range(400):
            t = k * 0.01
            att, _, rates = traj(t)
            log_t = 0.5 + t / 4.0  # a logger clock four times faster, offset
            f.write("%r 32 SMC_ATTITUDE %r 3 1 0 0 %s %s %s %s %s %s %s %s %s %s\n" % (
                log_t, t, arr(att), arr(att), arr(att), arr(rates), arr((0, 0, 0)),
                arr((0.1 * t, 0.2, 0.3)), arr((1, 1, 1)), arr((0.01, 0.02, 0.03)), "10,20,30,5000", arr((0.0, 0.0, 0.0))))
            if k % 2 == 0:
                f.write("%r 32 SMC_MIXER 0 1 %s %s 0.0 1,2,3,4 0 0\n" % (
                    log_t, arr([thrust(t, i) for i in range(4)]), arr((3.9, 0.01, 0.02, 0.03))))
            if k == 100:
                f.write("%r 32 ROTORCRAFT_STATUS 1 2 3\n" % log_t)  # other messages are skipped


def check(cond, msg):
    if not cond:
        print("FAIL: " + msg)
        sys.exit(1)


def main(tmp):
    data = os.path.join(tmp, "sample.data")
    write_sample(data)
    d = ppz_log_plot.to_sitl_columns(ppz_log_plot.parse_data(data))
    check(len(d["t"]) == 400, "400 attitude rows, got %d" % len(d["t"]))
    worst_rate = worst_att = worst_T = 0.0
    for k, t in enumerate(d["t"]):
        att, drates, _ = traj(float(t))
        for i, ax in enumerate(("phi", "theta", "psi")):
            worst_att = max(worst_att, abs(d[ax][k] - att[i]), abs(d[ax + "_d"][k] - att[i]))
            worst_rate = max(worst_rate, abs(d[ax + "dot"][k] - drates[i]))
        if t <= 3.98:  # the last mixer sample is at 3.98 s
            for i in range(4):
                worst_T = max(worst_T, abs(d["T%d" % (i + 1)][k] - thrust(float(t), i)))
    check(worst_att < 1e-12, "attitude changed by %g" % worst_att)
    check(worst_rate < 1e-9, "Euler rates differ from the closed form by %g rad/s" % worst_rate)
    check(worst_T < 1e-9, "thrusts mapped onto the control time differ by %g N" % worst_T)
    check(abs(d["sigma1"][100] - 0.1) < 1e-12 and abs(d["u4"][5] - 0.03) < 1e-12, "sigma/u columns")
    print("OK: sample: att %.1e, Euler rates %.1e rad/s, thrust %.1e N" % (worst_att, worst_rate, worst_T))

    bad = os.path.join(tmp, "bad.data")
    with open(data) as f, open(bad, "w") as g:
        lines = f.readlines()
        lines[3] = lines[3].replace(" 3 1 0 0 ", " 3 1 x 0 ", 1)
        g.writelines(lines)
    try:
        ppz_log_plot.parse_data(bad)
        check(False, "a malformed field was accepted")
    except ppz_log_plot.InputError as e:
        check(":4: SMC_ATTITUDE field" in str(e) and "'x' is not a number" in str(e), "unclear refusal: %s" % e)
    # the command line: bad input is exit 2 and one line, never a traceback
    for args, want in (([os.path.join(tmp, "missing.data")], "no such flight log"),
                       ([bad], "bad.data:4: SMC_ATTITUDE field"), ([os.path.join(tmp, "nodir", "x.data")], "no such flight log")):
        r = subprocess.run([sys.executable, os.path.join(TOOLS, "ppz_log_plot.py"), "--out", os.path.join(tmp, "e")]
                           + args, capture_output=True, text=True)
        lines = r.stderr.strip().splitlines()
        check(r.returncode == 2 and len(lines) == 1 and want in lines[0] and "Traceback" not in r.stderr,
              "ppz_log_plot %s: exit %d, stderr %r" % (args, r.returncode, r.stderr))

    # a line cut while writing, an array field of another width, a short line:
    # each an error naming file:line; --skip-bad-lines leaves them out, counted
    cut = os.path.join(tmp, "cut.data")
    with open(data) as f, open(cut, "w") as g:
        lines = f.readlines()
        lines[5] = " ".join(lines[5].split()[:8]) + "\n"
        lines[7] = lines[7].replace(arr((0.01, 0.02, 0.03)), "0.01,0.02", 1)
        lines[9] = "12.5 32\n"
        g.writelines(lines)
    with open(cut) as f:
        bad_lines = f.readlines()
    for k, want in ((6, "cut6.data:6: SMC_ATTITUDE has 5 fields"), (8, "cut8.data:8: SMC_MIXER field u has 3 values, 4 on earlier lines"),
                    (10, "cut10.data:10: not a '<time> <ac_id> <MESSAGE> <fields>' line")):
        with open(data) as f:
            lines = f.readlines()
        lines[k - 1] = bad_lines[k - 1]
        part = os.path.join(tmp, "cut%d.data" % k)
        with open(part, "w") as g:
            g.writelines(lines)
        try:
            ppz_log_plot.parse_data(part)
            check(False, "a malformed line %d was accepted" % k)
        except ppz_log_plot.InputError as e:
            check(want in str(e), "line %d: unclear refusal: %s" % (k, e))
    r = subprocess.run([sys.executable, os.path.join(TOOLS, "ppz_log_plot.py"), "--skip-bad-lines", "--out",
                        os.path.join(tmp, "skip"), cut], capture_output=True, text=True)
    check(r.returncode == 0 and "3 malformed lines left out (--skip-bad-lines)" in r.stdout,
          "--skip-bad-lines: exit %d, %r %r" % (r.returncode, r.stdout, r.stderr))
    # NaN in a logged value: drawn as a gap, flagged
    nanf = os.path.join(tmp, "nan.data")
    with open(data) as f, open(nanf, "w") as g:
        lines = f.readlines()
        p = lines[2].split()  # an SMC_ATTITUDE line: time, 4 scalars, att_cmd, att_ref, att
        check(p[2] == "SMC_ATTITUDE", "sample layout")
        p[10] = "nan," + p[10].split(",", 1)[1]  # att[0] = phi (after att_cmd, att_ref)
        lines[2] = " ".join(p) + "\n"
        g.writelines(lines)
    r = subprocess.run([sys.executable, os.path.join(TOOLS, "ppz_log_plot.py"), "--out", os.path.join(tmp, "nanfig"),
                        nanf + "=N"], capture_output=True, text=True)
    check(r.returncode == 0 and "angles.png" in r.stdout and "NON-FINITE (not drawn) N: phi 1" in r.stdout,
          "NaN not flagged: %r %r" % (r.stdout, r.stderr))

    out = os.path.join(tmp, "fig")
    ppz_log_plot.main(["--out", out, "--title", "sample", data + "=sample"])
    for png in ("angles", "rates", "sliding", "thrusts", "torques"):
        p = os.path.join(out, png + ".png")
        check(os.path.isfile(p) and os.path.getsize(p) > 1000, "%s not written" % p)

    nps = sys.argv[2] if len(sys.argv) > 2 else ""
    logs = sorted(f for f in os.listdir(nps) if f.endswith(".data")) if nps and os.path.isdir(nps) else []
    logs = [os.path.join(nps, f) for f in logs if "SMC_ATTITUDE" in open(os.path.join(nps, f)).read()]
    if logs:
        ppz_log_plot.main(["--out", os.path.join(tmp, "nps"), logs[0]])
        d = ppz_log_plot.to_sitl_columns(ppz_log_plot.parse_data(logs[0]))
        check(len(d["t"]) > 100 and all(math.isfinite(x) for x in d["phi"]), "NPS log %s" % logs[0])
        print("OK: NPS log %s: %d rows plotted" % (logs[0], len(d["t"])))
    else:
        print("no NPS flight logs with SMC_ATTITUDE in '%s' (make nps-test writes them): sample only" % nps)
    return 0


if __name__ == "__main__":
    TMP = tempfile.mkdtemp(prefix="ppz_log_plot_")
    try:
        rc = main(TMP)
    finally:
        shutil.rmtree(TMP, ignore_errors=True)
    sys.exit(rc)
