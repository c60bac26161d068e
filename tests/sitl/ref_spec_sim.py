#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Independent reference simulation of docs/spec/CONTROL_SPEC.md + docs/spec/SITL_INTERFACE.md.

Written from the two specs alone, in double precision, with nothing shared
with the C code (no parser, no law, no plant, no mixer): the `paper` plant
(Eq. 8) under RK4 with zero-order hold, the three laws of section 4 with the
f0 table of 4.3, the disturbance-observer laws (*_dob, docs/CONTROL.md "Disturbance-observer laws":
dhat = z + L xdot, z' = -L (dhat + a) with a the virtual acceleration the
mixer realised, low-passed with dob_tau, clamped at dob_max), the setpoint
clamping of section 6, the test-bed mixer of
section 5, and the run semantics of docs/spec/SITL_INTERFACE.md (row n = state at tick
n and the command computed from it; Omr estimate from the mixer of tick n-1;
plant Omr from the mixer of tick n), and the sensor pipeline of
docs/spec/SITL_INTERFACE.md / docs/SITL_MODEL.md section 4 without noise: a
delay of sensors.delay ticks (the truth of tick max(0, n - N)), a constant
gyro bias and the gyro vibration vib_amp sin(2 pi vib_hz n dt + vib_phase +
k 2 pi/3) of issue 23.

It runs the same case as `smc_sitl` (given as `--set`-style overrides of
the defaults below), reads smc_sitl's CSV log and compares every column of
the contract, printing the largest deviation of each and failing when one
exceeds its tolerance. The C controller runs in float, this one in double,
so the two trajectories drift apart by float rounding amplified by the
closed loop; the tolerances below are far above that and far below any
sign, factor or semantics error (a wrong sign on Jr Omr moves yaw/pitch
torques by ~1e-5 N m relative to 1e-2, a missing m c^2 shifts roll by
degrees, an off-by-one tick shifts the step response by 2 ms: all caught).

usage: ref_spec_sim.py SMC_SITL OUT_DIR CASE_NAME [section.key=value ...]
"""

import csv
import math
import os
import subprocess
import sys

DT = 0.002
D2R = math.pi / 180.0

DEFAULTS = {
    "run.law": "ntsmc", "run.switch": "tanh", "run.duration": "4", "run.substeps": "4",
    "plant.m": "0.42", "plant.L": "0.18", "plant.Jxx": "1.8e-3", "plant.Jyy": "1.8e-3",
    "plant.Jzz": "4.7e-3", "plant.Jr": "1.85e-5", "plant.kT": "5.7e-6", "plant.kM": "1.7e-7",
    "plant.c": "0.03", "plant.g": "9.81",
    "init.phi": "0", "init.theta": "0", "init.psi": "0",
    "init.phidot": "0", "init.thetadot": "0", "init.psidot": "0",
    "ref.phi": "step:10@0", "ref.theta": "const:0", "ref.psi": "const:0",
    "ctrl.xi": "0.5", "ctrl.mu": "6", "ctrl.alpha": "11", "ctrl.beta": "13", "ctrl.lambda": "5",
    "ctrl.phi_bl": "1", "ctrl.tau_f": "1", "ctrl.f_min": "0.1", "ctrl.f_max": "10",
    "ctrl.arm_threshold": "1", "ctrl.T_min": "0.096",
    "ctrl.dob_L": "30", "ctrl.dob_tau": "0.02", "ctrl.dob_max": "200",
    "sensors.delay": "0", "sensors.gyro_bias_p": "0", "sensors.gyro_bias_q": "0", "sensors.gyro_bias_r": "0",
    "sensors.vib_amp": "0", "sensors.vib_hz": "0", "sensors.vib_phase": "0",
}
AXES = ("phi", "theta", "psi")
# The scenario smc_sitl runs: the contract's ideal case, every other key
# as above (passed explicitly, so the C defaults are not trusted either).
FIXED = {"plant.model": "paper", "plant.motor_tau": "0", "plant.T_max": "inf",
         "wind.speed": "0", "ctrl.mixer": "testbed", "run.seed": "1"}


def sig(z, a):
    """Signed power sig(z)^a (spec 1)."""
    if z == 0.0:
        return 0.0
    return math.copysign(abs(z) ** a, z)


def wrap_pi(a):
    """Into (-pi, pi]."""
    w = math.fmod(a + math.pi, 2.0 * math.pi)
    if w <= 0.0:
        w += 2.0 * math.pi
    return w - math.pi


def ref_eval(spec, t):
    kind, arg = spec.split(":", 1)
    if kind == "const":
        return float(arg) * D2R, 0.0, 0.0
    if kind == "step":
        amp, t0 = arg.split("@")
        return (float(amp) * D2R if t >= float(t0) else 0.0), 0.0, 0.0
    if kind == "sine":
        amp, freq = arg.split("@")
        a, w = float(amp) * D2R, 2.0 * math.pi * float(freq)
        return a * math.sin(w * t), a * w * math.cos(w * t), -a * w * w * math.sin(w * t)
    raise ValueError(spec)


class Plant:
    """CONTROL_SPEC Eq. 8, state [phi, theta, psi, phidot, thetadot, psidot]."""

    def __init__(self, p):
        self.p = p

    def deriv(self, x, u, omr):
        p = self.p
        mc2 = p["m"] * p["c"] ** 2
        jx, jy, jz = p["Jxx"] + mc2, p["Jyy"] + mc2, p["Jzz"]
        mgc = p["m"] * p["g"] * p["c"]
        phi, th, _, dphi, dth, dpsi = x
        ddphi = (jy - jz) / jx * dth * dpsi + p["Jr"] * omr / jx * dth + u[0] / jx - mgc * math.sin(phi) / jx
        ddth = (jz - jx) / jy * dphi * dpsi - p["Jr"] * omr / jy * dphi + u[1] / jy - mgc * math.sin(th) / jy
        ddpsi = (p["Jxx"] - p["Jyy"]) / jz * dphi * dth + u[2] / jz
        return [dphi, dth, dpsi, ddphi, ddth, ddpsi]

    def rk4(self, x, u, omr, h):
        def add(a, b, s):
            return [ai + s * bi for ai, bi in zip(a, b)]
        k1 = self.deriv(x, u, omr)
        k2 = self.deriv(add(x, k1, h / 2), u, omr)
        k3 = self.deriv(add(x, k2, h / 2), u, omr)
        k4 = self.deriv(add(x, k3, h), u, omr)
        return [x[i] + h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) for i in range(6)]


def body_rates(x):
    """omega = M(x) xdot (spec 1, paper Eq. 1)."""
    phi, th, _, dphi, dth, dpsi = x
    return [dphi - dpsi * math.sin(th),
            dth * math.cos(phi) + dpsi * math.sin(phi) * math.cos(th),
            -dth * math.sin(phi) + dpsi * math.cos(phi) * math.cos(th)]


def euler_rates(att, w):
    """Inverse kinematics of spec 1."""
    phi, th = att[0], att[1]
    p, q, r = w
    a = q * math.sin(phi) + r * math.cos(phi)
    return [p + a * math.tan(th), q * math.cos(phi) - r * math.sin(phi), a / math.cos(th)]


class Controller:
    def __init__(self, cfg, model):
        self.c = cfg
        self.m = model
        self.sp_prev = None
        self.n_arm = [0, 0, 0]
        self.f0 = [1.0, 1.0, 1.0]
        self.n = 0
        # disturbance observer per axis: internal state, raw and filtered
        # estimates, and what the last tick commanded (v, torque)
        self.z, self.raw, self.est = [0.0] * 3, [0.0] * 3, [0.0] * 3
        self.v_prev, self.u_prev = [0.0] * 3, [0.0] * 3
        mc2 = model["m"] * model["c"] ** 2
        self.J = [model["Jxx"] + mc2, model["Jyy"] + mc2, model["Jzz"]]

    def observe(self, i, xdot, u_real):
        """One observer tick of axis i: the estimate to subtract from v."""
        L, tau, dmax = self.c["dob_L"][i], self.c["dob_tau"][i], self.c["dob_max"][i]
        if self.sp_prev is None:  # entry: anchored at a zero estimate
            self.raw[i] = self.est[i] = 0.0
            self.z[i] = -L * xdot
            return 0.0
        a = self.v_prev[i] + (u_real[i] - self.u_prev[i]) / self.J[i]  # realised acceleration
        self.z[i] -= L * DT * (self.raw[i] + a)
        raw = self.z[i] + L * xdot
        if abs(raw) > dmax:
            raw = math.copysign(dmax, raw)
            self.z[i] = raw - L * xdot
        self.raw[i] = raw
        self.est[i] += DT / (tau + DT) * (raw - self.est[i])
        return self.est[i]

    def f0_rule(self, e, edot, xi, r):
        """The f0 table of spec 4.3, rows top-down."""
        if e == 0.0:
            return 1.0
        den = xi * sig(edot, r)
        raw = -e / den if den != 0.0 else math.inf
        if not math.isfinite(raw):
            return self.c["f_max"]
        if raw <= 0.0:
            return 1.0
        return min(max(raw, self.c["f_min"]), self.c["f_max"])

    def step(self, att, w, sp, spd, spdd, omr, u_real):
        c, m = self.c, self.m
        law = c["law"][:-4] if c["law"].endswith("_dob") else c["law"]
        lo = [-math.pi / 3, -math.pi / 3]
        hi = [5 * math.pi / 12, math.pi / 3]
        sp, spd, spdd = list(sp), list(spd), list(spdd)
        for i in range(2):
            if sp[i] < lo[i] or sp[i] > hi[i]:
                sp[i] = min(max(sp[i], lo[i]), hi[i])
                spd[i] = spdd[i] = 0.0
        sp[2] = wrap_pi(sp[2])
        xdot = euler_rates(att, w)
        e = [att[i] - sp[i] for i in range(3)]
        e[2] = wrap_pi(att[2] - sp[2])
        edot = [xdot[i] - spd[i] for i in range(3)]
        r = c["beta"] / c["alpha"]
        k = c["alpha"] / (c["xi"] * c["beta"])
        v, sigma, fs = [0.0] * 3, [0.0] * 3, [1.0] * 3
        for i in range(3):
            stepped = self.sp_prev is not None and abs(
                wrap_pi(sp[i] - self.sp_prev[i]) if i == 2 else sp[i] - self.sp_prev[i]) > c["arm_threshold"] * D2R
            if self.sp_prev is None or stepped:
                self.n_arm[i] = self.n
                self.f0[i] = self.f0_rule(e[i], edot[i], c["xi"], r)
            if c["switch"] == "tanh":
                s_of = lambda s: math.tanh(s / c["phi_bl"])
            else:
                s_of = lambda s: (s > 0) - (s < 0)
            if law == "smc":
                s = edot[i] + c["lambda"] * e[i]
                v[i] = spdd[i] - c["lambda"] * edot[i] - c["mu"] * s_of(s)
            elif law == "ntsmc":
                s = e[i] + c["xi"] * sig(edot[i], r)
                v[i] = spdd[i] - k * (sig(edot[i], 2 - r) + c["mu"] * s_of(s))
            else:
                t = (self.n - self.n_arm[i]) * DT
                th = math.tanh(t / c["tau_f"])
                f = self.f0[i] + (1 - self.f0[i]) * th
                fdot = (1 - self.f0[i]) * (1 - th * th) / c["tau_f"]
                s = e[i] + f * c["xi"] * sig(edot[i], r)
                if law == "svntsmc":
                    v[i] = spdd[i] - (k / f) * (sig(edot[i], 2 - r) + c["xi"] * fdot * edot[i] + c["mu"] * s_of(s))
                else:  # svntsmc_fa: the switching term k mu s outside the 1/f factor (spec 4.3 variant)
                    v[i] = spdd[i] - (k / f) * (sig(edot[i], 2 - r) + c["xi"] * fdot * edot[i]) - k * c["mu"] * s_of(s)
                fs[i] = f
            sigma[i] = s
            if law != c["law"]:
                v[i] -= self.observe(i, xdot[i], u_real)
        mc2 = m["m"] * m["c"] ** 2
        mgc = m["m"] * m["g"] * m["c"]
        u = [(m["Jxx"] + mc2) * v[0] + (m["Jzz"] - m["Jyy"] - mc2) * xdot[1] * xdot[2]
             - m["Jr"] * omr * xdot[1] + mgc * math.sin(att[0]),
             (m["Jyy"] + mc2) * v[1] + (m["Jxx"] + mc2 - m["Jzz"]) * xdot[0] * xdot[2]
             + m["Jr"] * omr * xdot[0] + mgc * math.sin(att[1]),
             m["Jzz"] * v[2] + (m["Jyy"] - m["Jxx"]) * xdot[0] * xdot[1]]
        self.sp_prev = sp
        self.v_prev, self.u_prev = v, u
        self.n += 1
        return u, sigma, fs, sp


def measure(cfg, hist, n):
    """What the controller reads at tick n (no noise): the truth of tick
    max(0, n - delay), the gyro plus bias and vibration (deg/s in the keys)."""
    x = hist[max(0, n - int(cfg["sensors.delay"]))]
    amp, hz = float(cfg["sensors.vib_amp"]), float(cfg["sensors.vib_hz"])
    ph = float(cfg["sensors.vib_phase"]) * D2R + 2.0 * math.pi * hz * n * DT
    w = body_rates(x)
    for k, a in enumerate("pqr"):
        w[k] += (float(cfg["sensors.gyro_bias_" + a]) + amp * math.sin(ph + k * 2.0 * math.pi / 3.0)) * D2R
    return x[:3], w


def mixer_testbed(u, p, t_min):
    """Spec 5, Eqs. 36-38 (test-bed mode, no upper limit)."""
    a = math.sqrt(2.0) / (4.0 * p["L"])
    b = p["kT"] / (4.0 * p["kM"])
    ub = [a * u[0] - a * u[1] + b * u[2], -a * u[0] - a * u[1] - b * u[2],
          -a * u[0] + a * u[1] + b * u[2], a * u[0] + a * u[1] - b * u[2]]
    u1 = 4.0 * (t_min - min(ub))
    T = [u1 / 4.0 + x for x in ub]
    om = [math.sqrt(x / p["kT"]) for x in T]
    # the torques the rotors realise, Eq. 7 of T (the observer laws' feedback)
    h = math.sqrt(2.0) / 2.0 * p["L"]
    real = [h * (T[0] - T[1] - T[2] + T[3]), h * (-T[0] - T[1] + T[2] + T[3]),
            p["kM"] / p["kT"] * (T[0] - T[1] + T[2] - T[3])]
    return u1, T, om[0] - om[1] + om[2] - om[3], real


def simulate(cfg):
    p = {k: float(cfg["plant." + k]) for k in ("m", "L", "Jxx", "Jyy", "Jzz", "Jr", "kT", "kM", "c", "g")}
    cc = {k: float(cfg["ctrl." + k]) for k in ("xi", "mu", "alpha", "beta", "lambda", "phi_bl",
                                                 "tau_f", "f_min", "f_max", "arm_threshold")}
    cc["law"], cc["switch"] = cfg["run.law"], cfg["run.switch"]
    for k in ("dob_L", "dob_tau", "dob_max"):  # per axis: ctrl.dob_L_phi overrides ctrl.dob_L
        cc[k] = [float(cfg.get("ctrl.%s_%s" % (k, a), cfg["ctrl." + k])) for a in AXES]
    # the controller's copy of the model: ctrl.<key> where given, else the plant's
    model = {k: float(cfg.get("ctrl." + k, p[k])) for k in p}
    plant, ctrl = Plant(p), Controller(cc, model)
    x = [float(cfg["init." + k]) * D2R for k in ("phi", "theta", "psi", "phidot", "thetadot", "psidot")]
    sub = int(cfg["run.substeps"])
    n_ticks = int(round(float(cfg["run.duration"]) / DT))
    omr_est = 0.0
    u_real = [0.0] * 3
    rows = []
    hist = []
    for n in range(n_ticks):
        t = n * DT
        w = body_rates(x)
        if (not all(math.isfinite(v) for v in x + w) or abs(x[0]) > math.pi / 2 or abs(x[1]) > math.pi / 2
                or max(abs(v) for v in x[3:] + w) > 50.0):
            return rows, True  # diverged: the log stops before this tick
        refs = [ref_eval(cfg["ref." + a], t) for a in ("phi", "theta", "psi")]
        hist.append(list(x))
        att, w_meas = measure(cfg, hist, n)
        u, sigma, fs, sp = ctrl.step(att, w_meas, [r[0] for r in refs], [r[1] for r in refs],
                                     [r[2] for r in refs], omr_est, u_real)
        u1, T, omr, u_real = mixer_testbed(u, p, float(cfg["ctrl.T_min"]))
        rows.append([t] + x + [r[0] for r in refs] + [u1] + u + T + sigma + fs)
        for _ in range(sub):
            x = plant.rk4(x, u, omr, DT / sub)
        omr_est = omr
    return rows, False


COLUMNS = "t,phi,theta,psi,phidot,thetadot,psidot,phi_d,theta_d,psi_d,u1,u2,u3,u4," \
          "T1,T2,T3,T4,sigma1,sigma2,sigma3,f1,f2,f3".split(",")
# Absolute tolerances per column group (SI), see the module docstring.
TOL = {"t": 1e-12, "ang": 2e-4, "rate": 2e-3, "ref": 1e-7, "u1": 2e-4, "u": 5e-5, "T": 2e-4,
       "sigma": 2e-3, "f": 1e-4}


def group(col):
    if col in ("phi", "theta", "psi"):
        return "ang"
    if col.endswith("dot"):
        return "rate"
    if col.endswith("_d"):
        return "ref"
    if col in ("u2", "u3", "u4"):
        return "u"
    if col.startswith("T"):
        return "T"
    if col.startswith("sigma"):
        return "sigma"
    if col in ("f1", "f2", "f3"):
        return "f"
    return col


def main(argv):
    if len(argv) < 4:
        sys.stderr.write(__doc__)
        return 2
    sitl, out_dir, name = argv[1], argv[2], argv[3]
    cfg = dict(DEFAULTS)
    cfg.update(FIXED)
    for kv in argv[4:]:
        k, v = kv.split("=", 1)
        cfg[k] = v
    os.makedirs(out_dir, exist_ok=True)
    log = os.path.join(out_dir, name + ".csv")
    cmd = [sitl, "--scenario", "/dev/null"]
    for k, v in sorted(cfg.items()):
        cmd += ["--set", k + "=" + v]
    cmd += ["--out", log]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    ref, ref_diverged = simulate(cfg)
    if proc.returncode != (1 if ref_diverged else 0):
        print("FAIL %s: smc_sitl exit %d, reference %s: %s" % (
            name, proc.returncode, "diverged" if ref_diverged else "completed", proc.stderr.strip()))
        return 1
    with open(log, newline="") as fh:
        rd = csv.reader(fh)
        header = next(rd)
        if header[:len(COLUMNS)] != COLUMNS:
            print("FAIL %s: log columns %s" % (name, header[:len(COLUMNS)]))
            return 1
        got = [[float(v) for v in row[:len(COLUMNS)]] for row in rd]
    if len(got) != len(ref):
        print("FAIL %s: %d rows, reference %d" % (name, len(got), len(ref)))
        return 1
    # With sign(sigma) the law switches on the sign of a sliding variable
    # that, once on the surface, is float rounding of zero: the two
    # simulations then chatter differently (bounded, tens of microradians in
    # the angles). Every column is compared up to the first sign change of a
    # reference sigma, the angles alone (within 2e-3 rad) after it.
    n_strict = len(ref)
    if cfg["run.switch"] == "sign":
        for i in range(1, len(ref)):
            if any(ref[i][18 + a] * ref[i - 1][18 + a] < 0.0 for a in range(3)):
                n_strict = i
                break
    ok = True
    worst = {}
    for j, col in enumerate(COLUMNS):
        span = len(ref) if (group(col) == "ang" or col in ("t", "phi_d", "theta_d", "psi_d")) else n_strict
        tol = TOL[group(col)] if span == n_strict else 2e-3
        d, at = max((abs(g[j] - r[j]), i) for i, (g, r) in enumerate(zip(got[:span], ref[:span])))
        worst[col] = (d, at)
        if not d <= tol:
            ok = False
            print("FAIL %s: column %s differs by %.3g at row %d (tolerance %.1g): sitl %.9g, reference %.9g"
                  % (name, col, d, at, tol, got[at][j], ref[at][j]))
    print("%s %s: %d rows%s (all columns compared on %d); largest |sitl - reference|: %s" % (
        "ok" if ok else "FAIL", name, len(got), ", diverged in both" if ref_diverged else "", n_strict,
        " ".join("%s=%.2g" % (c, worst[c][0]) for c in COLUMNS[1:])))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
