#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Identify the vehicle from a log of the identification manoeuvre
(smc_ident.h; docs/TUNING.md section 1): per-axis inertia, rotor lag, CoM
offset and steady disturbance torque, with standard errors.

    smc_identify.py LOG --mass M --out model.json

LOG is a smc_sitl log (CSV, docs/spec/SITL_INTERFACE.md section 4) or a
Paparazzi .data log with SMC_IDENT messages (conf/messages/smc_ident.xml).

Model, per axis i (roll, pitch, yaw), about the pivot of the test bed (the
free-flight vehicle is the case c = 0), as the SITL's plant (docs/SITL_MODEL.md):

    J'_i omegadot_i = tau_i + d_i - K_i sin(angle_i),   K = m g c (roll, pitch; 0 for yaw)
    tau_i' = (u_i - tau_i) / motor_tau                  (first-order rotor lag)

u_i is the torque the mixer realised (log ua2..ua4, including the
excitation); the lag is exact for a zero-order-held u over each tick, and
the regression is written on tick intervals: (omega_{n+1} - omega_n) / dt
against the interval means of tau and sin(angle). The gyroscopic and
cross-coupling terms are second order while one axis is excited and are left
out. With noisy rates, both sides go through the same zero-phase low-pass
(Butterworth, --cutoff Hz, scipy.signal.filtfilt): a linear filter applied to
both sides of a linear relation keeps it, and removes the differentiated noise.

Method: for a trial motor_tau the model is linear in (J', K, d) per axis
(numpy least squares); motor_tau (shared by the four rotors) is the bounded
1-D minimiser of the summed normalised residual (scipy minimize_scalar); then
scipy.optimize.least_squares refines all parameters at once and the standard
errors come from its Jacobian, sigma^2 (J^T J)^-1. The inertias about the CoM
(plant.J* keys) are Jxx = J'_x - m c^2, Jyy = J'_y - m c^2, Jzz = J'_z, with
c = (K_x + K_y) / (2 m g) (--mass M; without it c is reported as 0 and the
inertias are the pivot's).

Refusals (exit 2, one line naming the axis and the numbers): an axis with
fewer than --min-ticks excited ticks, or whose inertia's relative standard
error exceeds --max-rel-stderr: it was not excited enough to identify.
"""

import argparse
import json
import math
import os
import sys

import numpy as np
from scipy import optimize, signal

AXES = ("roll", "pitch", "yaw")
G = 9.81


class IdentError(ValueError):
    """A log that cannot be identified (names the file, the axis, the numbers)."""


def _sitl_log(path):
    d = np.genfromtxt(path, delimiter=",", names=True)
    need = ("t", "meas_phi", "meas_theta", "meas_p", "meas_q", "meas_r", "ua2", "ua3", "ua4",
            "ident_phase", "exc_x", "exc_y", "exc_z")
    missing = [k for k in need if k not in (d.dtype.names or ())]
    if missing:
        raise IdentError("%s: no column %s (a smc_sitl log of conf/sitl/identify.ini has them)"
                         % (path, ", ".join(missing)))
    return {"t": d["t"], "att": np.stack([d["meas_phi"], d["meas_theta"]]),
            "w": np.stack([d["meas_p"], d["meas_q"], d["meas_r"]]),
            "u": np.stack([d["ua2"], d["ua3"], d["ua4"]]),
            "exc": np.stack([d["exc_x"], d["exc_y"], d["exc_z"]]), "phase": d["ident_phase"],
            "T": np.stack([d["T%d" % k] for k in range(1, 5)]) if "T4" in d.dtype.names else None}


#: Fields of SMC_IDENT (conf/messages/smc_ident.xml), in order.
PPRZ_FIELDS = ("time", "phase", "axis", "exc_x", "exc_y", "exc_z", "u_x", "u_y", "u_z", "ua_x", "ua_y", "ua_z",
               "p", "q", "r", "phi", "theta", "psi")


PHASES = {"IDLE": 0, "RUNNING": 1, "DONE": 2, "ABORTED": 3}


def _num(tok, path, ln):
    try:
        return float(PHASES.get(tok, tok))
    except ValueError:
        raise IdentError("%s:%d: SMC_IDENT field %r is not a number" % (path, ln, tok))


def _pprz_log(path):
    """SMC_IDENT messages of a Paparazzi .data log ("TIME AC_ID SMC_IDENT f1 f2 ..."),
    on the message's own clock (its time field: control ticks / PERIODIC_FREQUENCY,
    not the logger's reception time), resampled on a uniform grid at the
    median period (interpolating over lost messages)."""
    rows = []
    with open(path) as f:
        for ln, line in enumerate(f, 1):
            p = line.split()
            if len(p) >= 3 and p[2] == "SMC_IDENT":
                if len(p) != 3 + len(PPRZ_FIELDS):
                    raise IdentError("%s:%d: SMC_IDENT with %d fields, expected %d"
                                     % (path, ln, len(p) - 3, len(PPRZ_FIELDS)))
                rows.append([_num(x, path, ln) for x in p[3:]])
    if len(rows) < 10:
        raise IdentError("%s: %d SMC_IDENT messages (the manoeuvre's telemetry is missing)" % (path, len(rows)))
    a = np.array(rows)
    a = a[np.argsort(a[:, 0], kind="stable")]
    a = a[np.concatenate([[True], np.diff(a[:, 0]) > 0])]  # repeated records of one tick
    t0 = a[:, 0]
    dt = float(np.median(np.diff(t0)))
    t = t0[0] + dt * np.arange(int(round((t0[-1] - t0[0]) / dt)) + 1)
    col = lambda k: np.interp(t, t0, a[:, PPRZ_FIELDS.index(k)])
    ph = a[np.clip(np.searchsorted(t0, t + 0.5 * dt, side="right") - 1, 0, None), 1]  # held, not interpolated
    lost = 1.0 - len(t0) / float(len(t))
    if lost > 0.05:
        print("smc_identify: %s: %.1f %% of the ticks have no SMC_IDENT (interpolated)" % (path, 100 * lost),
              file=sys.stderr)
    return {"t": t, "att": np.stack([col("phi"), col("theta")]), "w": np.stack([col(k) for k in "pqr"]),
            "u": np.stack([col(k) for k in ("ua_x", "ua_y", "ua_z")]),
            "exc": np.stack([col(k) for k in ("exc_x", "exc_y", "exc_z")]), "phase": ph, "T": None}


def read_log(path):
    with open(path) as f:
        first = f.readline()
    return _sitl_log(path) if first.startswith("t,") else _pprz_log(path)


def lagged_means(u, tau, dt):
    """Interval means of the first-order lag tau' = (u - tau) / motor_tau of a
    zero-order-held u (exact), starting at the steady state of u[0]."""
    if tau <= 0:
        return u.copy()
    a = math.exp(-dt / tau)
    x = signal.lfilter([1.0 - a], [1.0, -a], u, zi=[a * u[0]])[0]   # x[n] = tau at t_{n+1}
    x0 = np.concatenate([[u[0]], x[:-1]])                             # tau at t_n
    return u + (x0 - u) * (tau / dt) * (1.0 - a)


def rotor_means(T, tau, dt):
    """Interval means of the actual thrusts of rotors whose speed Omega ~ sqrt(T)
    lags its command (docs/SITL_MODEL.md, rotor model): Omega exact at the
    interval ends and middle for a held command, mean of Omega^2 by Simpson's
    rule. kT cancels (T = kT Omega^2, the lag is linear in Omega)."""
    wc = np.sqrt(np.maximum(T, 0.0))
    if tau <= 0:
        return wc * wc
    a, am = math.exp(-dt / tau), math.exp(-0.5 * dt / tau)
    x = signal.lfilter([1.0 - a], [1.0, -a], wc, axis=1, zi=(a * wc[:, :1]))[0]
    w0 = np.concatenate([wc[:, :1], x[:, :-1]], axis=1)
    wm = wc + (w0 - wc) * am
    return (w0 * w0 + 4.0 * wm * wm + x * x) / 6.0


class Problem:
    """The regression of one log: per-axis signals on the intervals of the manoeuvre."""

    def __init__(self, log, cutoff, min_ticks, path):
        run = np.flatnonzero(log["phase"] == 1)
        if run.size < 2:
            raise IdentError("%s: the manoeuvre never ran (ident_phase is never 1)" % path)
        if np.any(log["phase"] == 3):
            n = int(np.flatnonzero(log["phase"] == 3)[0])
            print("smc_identify: %s: the manoeuvre aborted at t = %.3f s; identifying on what ran before"
                  % (path, log["t"][n]), file=sys.stderr)
        lo, hi = int(run[0]), int(run[-1]) + 1
        t = log["t"][lo:hi + 1]
        self.dt = float(np.median(np.diff(t)))
        self.u = log["u"][:, lo:hi]
        w = log["w"][:, lo:hi + 1]
        att = log["att"][:, lo:hi + 1]
        self.wdot = np.diff(w, axis=1) / self.dt
        self.s = 0.5 * (np.sin(att[:, 1:]) + np.sin(att[:, :-1]))
        self.filt = None
        if cutoff > 0 and cutoff < 0.5 / self.dt:
            self.filt = signal.butter(2, cutoff * 2.0 * self.dt)
            self.wdot = self.f(self.wdot)
            self.s = self.f(self.s)
        # The mixer's allocation, torque = B T (CONTROL_SPEC Eq. 7), recovered from
        # the log itself (ua = B T_cmd holds exactly), so the tool needs no L or kM.
        self.T, self.B = None, None
        if log.get("T") is not None:
            self.T = log["T"][:, lo:hi]
            self.B = np.linalg.lstsq(self.T.T, self.u.T, rcond=None)[0].T
        exc = log["exc"][:, lo:hi]
        for i, name in enumerate(AXES):
            n = int(np.count_nonzero(exc[i]))
            if n < min_ticks:
                raise IdentError("%s: axis %s not excited: %d ticks with an excitation (need >= %d)"
                                 % (path, name, n, min_ticks))

    def f(self, x):
        return x if self.filt is None else signal.filtfilt(self.filt[0], self.filt[1], x, axis=-1)

    def regressors(self, i, tau):
        """Columns of omegadot_i = a tau_i - b sin_i + e (a = 1 / J', b = K / J', e = d / J'):
        the noisy, differentiated rate is the dependent variable, not a regressor
        (a noisy regressor would bias 1 / J' toward zero)."""
        cols = [self.torque(i, tau)] + ([-self.s[i]] if i < 2 else []) + [np.ones_like(self.wdot[i])]
        return np.stack(cols, axis=1)

    def torque(self, i, tau):
        """The realised torque of axis i at motor_tau = tau: through the rotors'
        lag in the speed domain when the log has the rotor commands, else a
        first-order lag of the mixer's torque (the linearised rotor)."""
        if self.B is not None:
            return self.f(self.B[i] @ rotor_means(self.T, tau, self.dt))
        return self.f(lagged_means(self.u[i], tau, self.dt))

    def linear(self, tau):
        """Per-axis ((J', K, d), residual RMS / omegadot RMS) at motor_tau = tau."""
        out = []
        for i in range(3):
            A, y = self.regressors(i, tau), self.wdot[i]
            q = np.linalg.lstsq(A, y, rcond=None)[0]
            e = math.sqrt(np.mean((A @ q - y) ** 2) / max(np.mean(y * y), 1e-300))
            J = 1.0 / q[0] if q[0] != 0 else math.inf
            out.append((np.array([J] + [x * J for x in q[1:]]), e))
        return out

    def residuals(self, theta):
        """omegadot residuals, per axis over its scale, of theta = [tau, J'x, Kx, dx, J'y, Ky, dy, J'z, dz]."""
        tau, k, r = theta[0], 1, []
        for i in range(3):
            n = 3 if i < 2 else 2
            p = theta[k:k + n]
            k += n
            A = self.regressors(i, tau)
            r.append((A @ np.concatenate([[1.0], p[1:]]) / p[0] - self.wdot[i]) / self.scale[i])
        return np.concatenate(r)


def fit(pb, tau_max):
    """(theta, stderr, per-axis R^2) of the whole model (module docstring, Method)."""
    cost = lambda tau: sum(e * e for _, e in pb.linear(tau))
    tau0 = optimize.minimize_scalar(cost, bounds=(0.0, tau_max), method="bounded",
                                    options={"xatol": 1e-5}).x
    lin = pb.linear(tau0)
    pb.scale = [max(e, 1e-12) * math.sqrt(np.mean(pb.wdot[i] ** 2)) for i, (_, e) in enumerate(lin)]
    theta0 = np.concatenate([[tau0]] + [p for p, _ in lin])
    lb = np.full(theta0.size, -np.inf)
    lb[0] = 0.0
    res = optimize.least_squares(pb.residuals, theta0, bounds=(lb, np.inf), x_scale="jac")
    m = res.fun.size - theta0.size
    s2 = float(res.fun @ res.fun) / max(m, 1)
    cov = np.linalg.pinv(res.jac.T @ res.jac) * s2
    r2 = [1.0 - e * e for _, e in pb.linear(res.x[0])]
    return res.x, np.sqrt(np.diag(cov)), cov, r2


def model_from_fit(theta, se, cov, mass):
    """model.json's entries from the fitted pivot parameters (module docstring)."""
    # theta = [tau, Jx', Kx, dx, Jy', Ky, dy, Jz', dz]
    iJ, iK, iD = (1, 4, 7), (2, 5), (3, 6, 8)
    m = {"motor_tau": (theta[0], se[0])}
    for ax, k in zip("xyz", iD):
        m["d_" + ax] = (theta[k], se[k])
    c, c_se = 0.0, 0.0
    K = 0.5 * (theta[2] + theta[5])
    if mass is None and abs(K) > 3.0 * math.hypot(se[2], se[5]) * 0.5:
        print("smc_identify: gravity stiffness m g c = %.3g N m/rad is significant: without --mass, c is "
              "reported as 0 and Jxx, Jyy are the inertias about the pivot" % K, file=sys.stderr)
    if mass is not None:
        g = np.zeros(theta.size)
        g[list(iK)] = 0.5 / (mass * G)
        c, c_se = float(g @ theta), float(math.sqrt(g @ cov @ g))
    m["c"] = (c, c_se)
    for name, k, sub in (("Jxx", 1, True), ("Jyy", 4, True), ("Jzz", 7, False)):
        g = np.zeros(theta.size)
        g[k] = 1.0
        v = theta[k]
        if sub and mass is not None:  # J = J' - m c^2, c linear in K: delta method
            v -= mass * c * c
            g[list(iK)] -= 2.0 * mass * c * 0.5 / (mass * G)
        m[name] = (float(v), float(math.sqrt(g @ cov @ g)))
    return m


def identify(path, mass=None, cutoff=40.0, min_ticks=200, max_rel_stderr=0.05, tau_max=0.2):
    """{key: (value, stderr)} and per-axis R^2 from one log; IdentError when it cannot."""
    pb = Problem(read_log(path), cutoff, min_ticks, path)
    theta, se, cov, r2 = fit(pb, tau_max)
    for i, name in enumerate(AXES):
        k = (1, 4, 7)[i]
        rel = se[k] / abs(theta[k]) if theta[k] != 0 else math.inf
        if not (theta[k] > 0 and rel <= max_rel_stderr):
            raise IdentError("%s: axis %s not excited enough: inertia %.4g +- %.2g kg m^2 (relative "
                             "standard error %.3g > %g; a longer or larger excitation of that axis is needed)"
                             % (path, name, theta[k], se[k], rel, max_rel_stderr))
    return model_from_fit(theta, se, cov, mass), r2


def to_json(model, r2, path, mass):
    doc = {k: {"value": v, "stderr": e} for k, (v, e) in model.items()}
    doc["fit_r2"] = dict(zip(AXES, r2))
    doc["mass"] = mass
    doc["source"] = os.path.basename(path)
    doc["frame"] = "inertias about the CoM (plant.J*); c: CoM below the pivot, m; d_*: body-axis torque, N m"
    return json.dumps(doc, indent=2, sort_keys=True) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("log")
    ap.add_argument("--out", required=True, help="model.json to write")
    ap.add_argument("--mass", type=float, help="vehicle mass, kg (turns the gravity stiffness into c)")
    ap.add_argument("--cutoff", type=float, default=40.0, help="zero-phase low-pass of both sides, Hz (0: none)")
    ap.add_argument("--min-ticks", type=int, default=200, help="excited samples each axis needs")
    ap.add_argument("--max-rel-stderr", type=float, default=0.05, help="refuse an axis whose J is looser")
    a = ap.parse_args(argv)
    try:
        if a.mass is not None and not (math.isfinite(a.mass) and a.mass > 0):
            raise IdentError("--mass %r: must be a finite number > 0" % a.mass)
        model, r2 = identify(a.log, a.mass, a.cutoff, a.min_ticks, a.max_rel_stderr)
        text = to_json(model, r2, a.log, a.mass)
        tmp = a.out + ".tmp"
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, a.out)  # an earlier model.json is only replaced by a complete one
    except (IdentError, OSError, ValueError) as e:
        print("smc_identify: %s" % e, file=sys.stderr)
        return 2
    for k in ("Jxx", "Jyy", "Jzz", "c", "motor_tau"):
        print("smc_identify: %-9s = %.5g +- %.2g" % (k, model[k][0], model[k][1]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
