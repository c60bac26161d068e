#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Check of the PID baseline's default tuning (baseline_pid.h, docs/PERFORMANCE.md section 6).

The PID's poles are placed on the nominal inertia (J' s^3 + kd s^2 + kp s + ki
= J' (s + p1)(s + p2)(s + p3)); this script checks what that means on the paper's
plant: a 10 deg roll step from rest on the roll axis of CONTROL_SPEC section 3
(J' phiddot = u - m g c sin(phi), other axes at rest, Jr irrelevant), zero-order
hold at the control period, RK4 with 4 substeps. The sliding-mode laws invert the model
(gravity torque included), the PID does not (like Paparazzi's). Prints the
10-90 % rise time, the time to 90 %, the peak and the 2 % settling time of
each law and of the PID; --markdown prints the table of docs/PERFORMANCE.md
section 6 (CTest pid_tuning_table compares the two).

Every plant value, gain and the period are the simulator's defaults as
`smc_sitl --describe` states them (tools/sitl_facts.py; --sitl or SMC_SITL
names the executable).
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sitl_facts  # noqa: E402

STEP = math.radians(10.0)
LAWS = ("smc", "ntsmc", "svntsmc")


def constants(exe=None):
    """The defaults this check flies, from the simulator."""
    d = sitl_facts.key_default
    m, c, g = d("plant.m", exe), d("plant.c", exe), d("plant.g", exe)
    k = {"J": d("plant.Jxx", exe) + m * c * c, "MGC": m * g * c, "XI": d("ctrl.xi", exe), "MU": d("ctrl.mu", exe),
         "LAM": d("ctrl.lambda", exe), "PHI": d("ctrl.phi_bl", exe),
         "R": d("ctrl.beta", exe) / d("ctrl.alpha", exe), "F0": d("ctrl.f_max", exe),  # a step from rest arms at f_max
         "TAU_F": d("ctrl.tau_f", exe), "DT": sitl_facts.period(exe),
         "P": (d("pid.p1", exe), d("pid.p2", exe), d("pid.p3", exe)), "I_MAX": d("pid.i_max", exe)}
    globals().update(k)
    globals()["K"] = 1.0 / (XI * R)  # noqa: F821 (set just above)
    return k


def sig(z, a):
    return math.copysign(abs(z) ** a, z) if z != 0.0 else 0.0


def law(name, e, ed, t):
    if name == "smc":
        s = ed + LAM * e
        return -LAM * ed - MU * math.tanh(s / PHI)
    if name == "ntsmc":
        s = e + XI * sig(ed, R)
        return -K * (sig(ed, 2.0 - R) + MU * math.tanh(s / PHI))
    th = math.tanh(t / TAU_F)
    f = F0 + (1.0 - F0) * th
    fd = (1.0 - F0) * (1.0 - th * th) / TAU_F
    s = e + f * XI * sig(ed, R)
    return -(K / f) * (sig(ed, 2.0 - R) + XI * fd * ed + MU * math.tanh(s / PHI))


def simulate(ctrl, t_end=10.0):
    x, v, out = 0.0, 0.0, []
    for i in range(int(round(t_end / DT))):
        u = ctrl(x, v, i * DT)
        h = DT / 4.0
        for _ in range(4):
            def f(xx, vv):
                return vv, (u - MGC * math.sin(xx)) / J
            k1 = f(x, v)
            k2 = f(x + h / 2 * k1[0], v + h / 2 * k1[1])
            k3 = f(x + h / 2 * k2[0], v + h / 2 * k2[1])
            k4 = f(x + h * k3[0], v + h * k3[1])
            x += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
            v += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        out.append(x / STEP)
    return out


def metrics(y):
    i10 = next(i for i, v in enumerate(y) if v >= 0.1)
    i90 = next(i for i, v in enumerate(y) if v >= 0.9)
    bad = [i for i, v in enumerate(y) if abs(v - 1.0) > 0.02]
    return (i90 - i10) * DT, i90 * DT, max(y), (bad[-1] + 1) * DT if bad else 0.0


def pid():
    (p1, p2, p3), i_max = P, I_MAX  # noqa: F821 (constants())
    kd = J * (p1 + p2 + p3)
    kp = J * (p1 * p2 + p1 * p3 + p2 * p3)
    ki = J * p1 * p2 * p3
    st = {"i": 0.0}

    def c(x, v, t):
        e = STEP - x
        st["i"] = min(i_max, max(-i_max, st["i"] + e * DT))
        return kp * e - kd * v + ki * st["i"]
    return c


def results():
    """(law, rise10-90 s, t90 s, peak, settle2% s) of each law and the PID."""
    out = []
    for name in LAWS:
        def c(x, v, t, name=name):
            return J * law(name, x - STEP, v, t) + MGC * math.sin(x)  # noqa: F821
        out.append((name,) + metrics(simulate(c)))
    return out + [("pid",) + metrics(simulate(pid()))]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sitl", help="the smc_sitl executable (default: $SMC_SITL, else build/sw/sitl/smc_sitl)")
    ap.add_argument("--markdown", action="store_true", help="the table of docs/PERFORMANCE.md section 6")
    a = ap.parse_args(argv)
    try:
        constants(a.sitl)
    except (sitl_facts.FactsError, KeyError) as e:
        print("pid_tuning_check: %s" % e, file=sys.stderr)
        return 2
    rows = results()
    if a.markdown:
        print("| law | 10-90 % rise | t(90 %) | peak | 2 % settling |")
        print("|---|---:|---:|---:|---:|")
        for r in rows:
            print("| %s | %.2f s | %.2f s | %.3f | %.2f s |" % ((r[0].upper(),) + r[1:]))
        return 0
    print("10 deg roll step from rest, nominal paper plant (roll axis)")
    for r in rows:
        print("%-8s rise10-90 %.2f s  t90 %.2f s  peak %.3f  settle2%% %.2f s" % r)
    return 0


if __name__ == "__main__":
    sys.exit(main())
