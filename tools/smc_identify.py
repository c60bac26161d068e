#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Identify the vehicle from a log of the identification manoeuvre
(smc_ident.h; docs/TUNING.md section 1): per-axis inertia, rotor lag, CoM
offset and steady disturbance torque, with standard errors.

    smc_identify.py LOG --mass M --out model.json

LOG is a smc_sitl log (CSV, docs/spec/SITL_INTERFACE.md section 4) or a
Paparazzi .data log with SMC_IDENT messages (conf/messages/smc_messages.xml):
the telemetry's, or the record NPS writes at every control tick
(SMC_NPS_IDENT_RECORD, smc_nps_ident_rec.c).

Model, per axis i (roll, pitch, yaw), about the pivot of the test bed (the
free-flight vehicle is the case c = 0), as the SITL's plant (docs/SITL_MODEL.md):

    J'_i omegadot_i = tau_i + d_i - K_i sin(angle_i),   K = m g c (roll, pitch; 0 for yaw)
    tau_i' = (u_i - tau_i) / motor_tau                  (first-order rotor lag)

u_i is the torque the mixer realised (log ua2..ua4, including the
excitation), on a log without rotor commands (a Paparazzi log) after a
transport delay (model.json "delay", s; fitted up to --max-delay-ticks:
NPS applies a tick's torque half a tick late); the lag is exact for a zero-order-held u over each tick, and
the regression is written on tick intervals: (omega_{n+1} - omega_n) / dt
against the interval means of tau and sin(angle). The gyroscopic and
cross-coupling terms are second order while one axis is excited and are left
out. With noisy rates, both sides go through the same zero-phase low-pass
(Butterworth, --cutoff Hz, scipy.signal.filtfilt): a linear filter applied to
both sides of a linear relation keeps it, and removes the differentiated noise.

Method: for a trial motor_tau (and delay, on a grid of quarter ticks) the
model is linear in (J', K, d) per axis (numpy least squares); motor_tau (shared by the four rotors) is the bounded
1-D minimiser of the summed normalised residual (scipy minimize_scalar); then
scipy.optimize.least_squares refines all parameters at once and the standard
errors come from its Jacobian, sigma^2 (J^T J)^-1. The inertias about the CoM
(plant.J* keys) are Jxx = J'_x - m c^2, Jyy = J'_y - m c^2, Jzz = J'_z, with
c = (K_x + K_y) / (2 m g) (--mass M; without it c is reported as 0 and the
inertias are the pivot's). --free-flight: a free-flying vehicle, about whose
CoM gravity has no moment: K is not fitted (c = 0 exactly), the inertias
are the CoM's; a lateral CoM offset shows as the steady torques d_x, d_y.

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


#: Fields of SMC_IDENT (conf/messages/smc_messages.xml), in order.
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


def lagged_means(u, tau, dt, delay=0.0):
    """Interval means of the first-order lag tau' = (u - tau) / motor_tau of a
    zero-order-held u delayed by delay s (exact), starting at the steady state
    of u[0]. With delay = (k + f) dt the mean over interval n is that of the
    undelayed response over [t_n - f dt, t_{n+1} - f dt], shifted by k ticks:
    within interval m the response is u_m + (x_m - u_m) exp(-(t - t_m) / tau)."""
    k = int(math.floor(delay / dt + 1e-12))
    f = max(delay / dt - k, 0.0)
    up = np.concatenate([[u[0]], u[:-1]])
    if tau <= 0:
        m = f * up + (1.0 - f) * u
    else:
        a = math.exp(-dt / tau)
        x = signal.lfilter([1.0 - a], [1.0, -a], u, zi=[a * u[0]])[0]   # x[n] = tau at t_{n+1}
        x0 = np.concatenate([[u[0]], x[:-1]])                             # tau at t_n
        xp = np.concatenate([[u[0]], x0[:-1]])
        part = lambda um, xm, lo, hi: um * (hi - lo) + (xm - um) * tau * (math.exp(-lo / tau) - math.exp(-hi / tau))
        m = (part(up, xp, (1.0 - f) * dt, dt) + part(u, x0, 0.0, (1.0 - f) * dt)) / dt
    return np.concatenate([np.full(k, m[0]), m[:m.size - k]]) if k > 0 else m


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

    def __init__(self, log, cutoff, min_ticks, path, free_flight=False, max_delay_ticks=0.0):
        # the gravity stiffness K_i is fitted on roll and pitch of a test bed only:
        # about the CoM of a free-flying vehicle gravity has no moment
        self.stiff = (not free_flight, not free_flight, False)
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
        # a transport delay (NPS applies a tick's commands half a tick late; a real
        # vehicle's ESC and gyro latency) is fitted on the linear path only: the
        # rotor path of a SITL log is the SITL's exact actuator model
        self.max_delay = max_delay_ticks * self.dt if self.B is None else 0.0
        self.n0 = 2 if self.max_delay > 0 else 1   # theta = [tau, (delay,) per-axis parameters]
        exc = log["exc"][:, lo:hi]
        for i, name in enumerate(AXES):
            n = int(np.count_nonzero(exc[i]))
            if n < min_ticks:
                raise IdentError("%s: axis %s not excited: %d ticks with an excitation (need >= %d)"
                                 % (path, name, n, min_ticks))

    def layout(self):
        """Indices in theta of the inertias, the stiffnesses (None: not fitted) and the torques d."""
        iJ, iK, iD, k = [], [], [], self.n0
        for i in range(3):
            iJ.append(k)
            iK.append(k + 1 if self.stiff[i] else None)
            k += 2 if self.stiff[i] else 1
            iD.append(k)
            k += 1
        return iJ, iK[:2], iD

    def f(self, x):
        return x if self.filt is None else signal.filtfilt(self.filt[0], self.filt[1], x, axis=-1)

    def regressors(self, i, lag):
        """Columns of omegadot_i = a tau_i - b sin_i + e (a = 1 / J', b = K / J', e = d / J'):
        the noisy, differentiated rate is the dependent variable, not a regressor
        (a noisy regressor would bias 1 / J' toward zero)."""
        cols = [self.torque(i, lag)] + ([-self.s[i]] if self.stiff[i] else []) + [np.ones_like(self.wdot[i])]
        return np.stack(cols, axis=1)

    def torque(self, i, lag):
        """The realised torque of axis i at lag = (motor_tau, delay): through the
        rotors' lag in the speed domain when the log has the rotor commands,
        else a delayed first-order lag of the mixer's torque (the linearised rotor)."""
        if self.B is not None:
            return self.f(self.B[i] @ rotor_means(self.T, lag[0], self.dt))
        return self.f(lagged_means(self.u[i], lag[0], self.dt, lag[1]))

    def lag(self, theta):
        """(motor_tau, delay) of theta."""
        return (theta[0], theta[1] if self.n0 == 2 else 0.0)

    def linear(self, lag):
        """Per-axis ((J', K, d) or (J', d) without stiffness, residual RMS /
        omegadot RMS) at motor_tau = tau."""
        out = []
        for i in range(3):
            A, y = self.regressors(i, lag), self.wdot[i]
            q = np.linalg.lstsq(A, y, rcond=None)[0]
            e = math.sqrt(np.mean((A @ q - y) ** 2) / max(np.mean(y * y), 1e-300))
            J = 1.0 / q[0] if q[0] != 0 else math.inf
            out.append((np.array([J] + [x * J for x in q[1:]]), e))
        return out

    def residuals(self, theta):
        """omegadot residuals, per axis over its scale, of theta = [tau, delay, J'x, Kx, dx, J'y, Ky, dy,
        J'z, dz] (delay left out when not fitted, Kx, Ky without stiffness: layout())."""
        lag, k, r = self.lag(theta), self.n0, []
        for i in range(3):
            n = 3 if self.stiff[i] else 2
            p = theta[k:k + n]
            k += n
            A = self.regressors(i, lag)
            r.append((A @ np.concatenate([[1.0], p[1:]]) / p[0] - self.wdot[i]) / self.scale[i])
        return np.concatenate(r)


def fit(pb, tau_max):
    """(theta, stderr, per-axis R^2) of the whole model (module docstring, Method)."""
    # delay and motor_tau both lag the torque: the delay on a grid of quarter
    # ticks, motor_tau the bounded 1-D minimiser at each, the best pair refined below
    best = None
    for d in np.linspace(0.0, pb.max_delay, 1 + int(round(4.0 * pb.max_delay / pb.dt))):
        cost = lambda tau, d=d: sum(e * e for _, e in pb.linear((tau, d)))
        r = optimize.minimize_scalar(cost, bounds=(0.0, tau_max), method="bounded", options={"xatol": 1e-5})
        if best is None or r.fun < best[0]:
            best = (r.fun, r.x, float(d))
    lag0 = best[1:]
    lin = pb.linear(lag0)
    pb.scale = [max(e, 1e-12) * math.sqrt(np.mean(pb.wdot[i] ** 2)) for i, (_, e) in enumerate(lin)]
    theta0 = np.concatenate([list(lag0[:pb.n0])] + [p for p, _ in lin])
    lb, ub = np.full(theta0.size, -np.inf), np.full(theta0.size, np.inf)
    lb[:pb.n0] = 0.0
    if pb.n0 == 2:
        ub[1] = pb.max_delay
    res = optimize.least_squares(pb.residuals, theta0, bounds=(lb, ub), x_scale="jac")
    m = res.fun.size - theta0.size
    s2 = float(res.fun @ res.fun) / max(m, 1)
    cov = np.linalg.pinv(res.jac.T @ res.jac) * s2
    r2 = [1.0 - e * e for _, e in pb.linear(pb.lag(res.x))]
    return res.x, np.sqrt(np.diag(cov)), cov, r2


def model_from_fit(theta, se, cov, mass, layout):
    """model.json's entries from the fitted pivot parameters (module docstring)."""
    iJ, iK, iD = layout
    m = {"motor_tau": (theta[0], se[0]), "delay": (theta[1], se[1]) if iJ[0] == 2 else (0.0, 0.0)}
    for ax, k in zip("xyz", iD):
        m["d_" + ax] = (theta[k], se[k])
    if iK[0] is None:   # free flight: c = 0 by the model, the inertias are the CoM's
        m["c"] = (0.0, 0.0)
        for name, k in zip(("Jxx", "Jyy", "Jzz"), iJ):
            m[name] = (float(theta[k]), float(se[k]))
        return m
    c, c_se = 0.0, 0.0
    K = 0.5 * (theta[iK[0]] + theta[iK[1]])
    if mass is None and abs(K) > 3.0 * math.hypot(se[iK[0]], se[iK[1]]) * 0.5:
        print("smc_identify: gravity stiffness m g c = %.3g N m/rad is significant: without --mass, c is "
              "reported as 0 and Jxx, Jyy are the inertias about the pivot" % K, file=sys.stderr)
    if mass is not None:
        g = np.zeros(theta.size)
        g[list(iK)] = 0.5 / (mass * G)
        c, c_se = float(g @ theta), float(math.sqrt(g @ cov @ g))
    m["c"] = (c, c_se)
    for name, k, sub in (("Jxx", iJ[0], True), ("Jyy", iJ[1], True), ("Jzz", iJ[2], False)):
        g = np.zeros(theta.size)
        g[k] = 1.0
        v = theta[k]
        if sub and mass is not None:  # J = J' - m c^2, c linear in K: delta method
            v -= mass * c * c
            g[list(iK)] -= 2.0 * mass * c * 0.5 / (mass * G)
        m[name] = (float(v), float(math.sqrt(g @ cov @ g)))
    return m


def identify(path, mass=None, cutoff=40.0, min_ticks=200, max_rel_stderr=0.05, tau_max=0.2,
             free_flight=False, max_delay_ticks=2.0):
    """{key: (value, stderr)} and per-axis R^2 from one log; IdentError when it cannot."""
    pb = Problem(read_log(path), cutoff, min_ticks, path, free_flight, max_delay_ticks)
    theta, se, cov, r2 = fit(pb, tau_max)
    lay = pb.layout()
    for i, name in enumerate(AXES):
        k = lay[0][i]
        rel = se[k] / abs(theta[k]) if theta[k] != 0 else math.inf
        if not (theta[k] > 0 and rel <= max_rel_stderr):
            raise IdentError("%s: axis %s not excited enough: inertia %.4g +- %.2g kg m^2 (relative "
                             "standard error %.3g > %g; a longer or larger excitation of that axis is needed)"
                             % (path, name, theta[k], se[k], rel, max_rel_stderr))
    return model_from_fit(theta, se, cov, mass, lay), r2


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
    ap.add_argument("--free-flight", action="store_true",
                    help="a free-flying vehicle: no gravity stiffness, c = 0 (a test bed's pivot is the default)")
    ap.add_argument("--max-delay-ticks", type=float, default=2.0,
                    help="largest transport delay fitted, control ticks (0: none; logs without rotor commands)")
    ap.add_argument("--min-ticks", type=int, default=200, help="excited samples each axis needs")
    ap.add_argument("--max-rel-stderr", type=float, default=0.05, help="refuse an axis whose J is looser")
    a = ap.parse_args(argv)
    try:
        if a.mass is not None and not (math.isfinite(a.mass) and a.mass > 0):
            raise IdentError("--mass %r: must be a finite number > 0" % a.mass)
        if not (math.isfinite(a.max_delay_ticks) and 0.0 <= a.max_delay_ticks <= 50.0):
            raise IdentError("--max-delay-ticks %r: must be in [0, 50]" % a.max_delay_ticks)
        model, r2 = identify(a.log, a.mass, a.cutoff, a.min_ticks, a.max_rel_stderr, free_flight=a.free_flight,
                             max_delay_ticks=a.max_delay_ticks)
        text = to_json(model, r2, a.log, a.mass)
        tmp = a.out + ".tmp"
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, a.out)  # an earlier model.json is only replaced by a complete one
    except (IdentError, OSError, ValueError) as e:
        print("smc_identify: %s" % e, file=sys.stderr)
        return 2
    for k in ("Jxx", "Jyy", "Jzz", "c", "motor_tau", "delay"):
        print("smc_identify: %-9s = %.5g +- %.2g" % (k, model[k][0], model[k][1]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
