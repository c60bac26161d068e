#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Gain design rule (docs/TUNING.md section 2): every law's gains, per axis,
from what a user can measure.

Inputs: mass, arm, inertias, CoM offset c, kT, kM, rotor lag, rotor limits,
gyro and attitude noise, control period, and an uncertainty budget
(relative errors of J, c, kT, kM, an external torque bound, the operating
angle). Outputs: an INI block of [law.NAME] sections (sitl_law_sections.h; paste
it into a SITL scenario or a Monte Carlo campaign) and a Paparazzi airframe
<section> for one law (define names of smc_airframe_defaults.h).

The rule, per axis i (roll, pitch, yaw), J'_i = Jxx + m c^2, Jyy + m c^2, Jzz:
 1. Bandwidth w_c = min(w_lag, w_noise): w_lag = 1 / (N tau) keeps the loop N
    times slower than the rotor lag; w_noise is the largest w whose sensor
    noise alone fills the chattering budget C (N m/s, total variation of the
    torques per second, summed over the axes): for a loop whose linear part
    is u = J' (kd edot + kp e), white gyro / attitude noise sigma_w, sigma_a
    per sample gives  sum_i J'_i (2 / sqrt(pi)) / dt sqrt(kd^2 sigma_w^2 +
    kp^2 sigma_a^2)  (E|x - y| = 2 sigma / sqrt(pi) for independent normal
    samples); with kd = a w, kp = b w^2 that is a quadratic in w^2.
 2. Uncertainty bound D_i (rad/s^2), the acceleration the nominal model
    misses: m g |dc| sin(phi_b) / J'_i (CoM error, roll and pitch) plus
    (dJ / (1 - dJ) + dk / (1 - dk)) a_ref (inertia and rotor-constant errors
    times the commanded acceleration a_ref = w_c^2 phi_b) plus d_ext / J'_i.
 3. Sliding-mode laws: switching authority kappa D_i (kappa > 1 the margin),
    boundary layer Phi so that the linear gain inside it is w_c on every
    axis (Phi is one key for all axes: the largest kappa D_i / w_c), surface
    slope w_c (SMC lambda, NTSMC 1 / (r xi)). Inside the layer every law is
    then the critically damped PD with both poles at -w_c.
 4. PID and INDI by the same bandwidth rule: PID poles w_c, w_c, w_c / 2
    (integrator), INDI kp = w_c^2, kd = 2 w_c with its filter at the rotor
    lag's corner 1 / tau.
"""

import argparse
import configparser
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sitl_facts  # noqa: E402
import smc_campaign  # noqa: E402
import vehicle_model  # noqa: E402

AXES = ("phi", "theta", "psi")
# Linear part kd = a w, kp = b w^2 of each family at bandwidth w.
NOISE_FORM = {"sm": (2.0, 1.0), "pid": (2.5, 2.0), "indi": (2.0, 1.0)}
# The baselines the rule has a form for (step 4); the sliding-mode laws are
# the registry's (smc_sitl --describe) but the incremental ones (tools/smc_tune.py
# gives those their base law's rule).
BASELINE_RULES = ("pid", "indi")
# The scenario whose vehicle, noise and [mc] budget are the rule's defaults.
PAPER_SCENARIO = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "conf", "sitl",
                              "mc_paper.ini")
D2R = math.pi / 180.0


class DesignError(ValueError):
    """An input the rule cannot use (names the input and the value)."""


def _laws():
    try:
        return sitl_facts.laws()
    except sitl_facts.FactsError as e:
        raise DesignError(str(e))


def laws():
    """The laws the rule designs, in the registry's order."""
    return tuple(x["name"] for x in _laws()
                 if (x["family"] == "sliding_mode" and not x["incremental"]) or x["name"] in BASELINE_RULES)


def airframe_laws():
    """{law: the airframe's STABILIZATION_SMC_LAW} of the sliding-mode laws the rule designs."""
    return {x["name"]: x["core_law"] for x in _laws() if x["family"] == "sliding_mode" and not x["incremental"]}


def dob_base():
    """{observer law: the law whose surface it uses}."""
    return {x["name"]: x["base"] for x in _laws() if x["observer"]}


def __getattr__(name):  # smc_design.LAWS for the other tools (PEP 562)
    if name == "LAWS":
        return laws()
    raise AttributeError(name)


def vehicle_defaults():
    """The paper's test bed as the simulator's defaults (smc_sitl --describe:
    plant, ctrl.T_min, the [mc] spreads, alpha and beta, the period) with
    conf/sitl/mc_paper.ini's rotor lag, thrust limit and noise, and the rule's
    own budget."""
    try:
        p = sitl_facts.plant_defaults()
        d = sitl_facts.key_default
        v = {k: p[k] for k in ("m", "L", "Jxx", "Jyy", "Jzz", "c", "g", "kT", "kM", "motor_tau", "T_max")}
        v.update({"T_min": d("ctrl.T_min"), "gyro_noise": d("sensors.gyro_noise"),
                  "att_noise": d("sensors.att_noise"), "dt": sitl_facts.period()})
        v.update({k: d("mc." + k) for k in ("J_spread", "c_spread", "kT_spread", "kM_spread")})
        v.update({"alpha": int(d("ctrl.alpha")), "beta": int(d("ctrl.beta"))})
    except (sitl_facts.FactsError, KeyError) as e:
        raise DesignError(str(e))
    read_scenario(PAPER_SCENARIO, v)
    v.update({"d_ext": 0.0, "angle": 15.0, "chatter": 0.48, "separation": 4.0, "margin": 1.5, "f_max": 2.0})
    return v


def check_inputs(v):
    positive = ("m", "L", "Jxx", "Jyy", "Jzz", "g", "kT", "kM", "motor_tau", "T_max", "dt",
                "chatter", "separation", "margin", "f_max", "angle")
    for k in positive:
        if not (isinstance(v[k], (int, float)) and math.isfinite(v[k]) and v[k] > 0):
            raise DesignError("%s = %r: must be a finite number > 0" % (k, v[k]))
    for k in ("J_spread", "c_spread", "kT_spread", "kM_spread"):
        if not (0.0 <= v[k] < 1.0):
            raise DesignError("%s = %r: a relative error in [0, 1)" % (k, v[k]))
    for k in ("gyro_noise", "att_noise", "d_ext", "T_min"):
        if not (math.isfinite(v[k]) and v[k] >= 0):
            raise DesignError("%s = %r: must be a finite number >= 0" % (k, v[k]))
    if v["T_min"] >= v["T_max"]:
        raise DesignError("T_min = %g >= T_max = %g" % (v["T_min"], v["T_max"]))
    if v["gyro_noise"] == 0 and v["att_noise"] == 0:
        raise DesignError("gyro_noise = att_noise = 0: the noise budget needs a noise (use measured values)")
    a, b = v["alpha"], v["beta"]
    if not (a % 2 == 1 and b % 2 == 1 and 0 < a < b < 2 * a):
        raise DesignError("alpha = %r, beta = %r: odd with alpha < beta < 2 alpha" % (a, b))
    if v["margin"] <= 1.0:
        raise DesignError("margin = %g: the switching gain must exceed the bound (margin > 1)" % v["margin"])
    if v["f_max"] < 1.0:
        raise DesignError("f_max = %g: the slope function's upper bound must be >= 1 (the core refuses "
                          "ctrl.f_max < 1)" % v["f_max"])


FLT_MIN, FLT_MAX = 1.1754943508222875e-38, 3.4028234663852886e38  # the core's single precision


def jtext(v):
    """J' of the three axes for a message (the inputs that most often leave the rule's range)."""
    try:
        return "J' = %s kg m^2" % ", ".join("%g" % j for j in jprime(v))
    except ArithmeticError:
        return "m c^2 overflows: m = %g, c = %g" % (v["m"], v["c"])


def check_outputs(text, v):
    """Every gain of the INI block is a number the core takes: finite, > 0
    (dob_tau >= 0), a normal single-precision value; otherwise the inputs are
    beyond the rule's range and the one line names the gain and the inputs."""
    for line in text.splitlines():
        key, eq, val = line.partition(" = ")
        if not eq or line.startswith("#"):
            continue
        x = float(val)
        ok = math.isfinite(x) and (x > 0 or (x == 0 and key.startswith("ctrl.dob_tau"))) and \
            (x == 0 or FLT_MIN <= x <= FLT_MAX)
        if not ok:
            raise DesignError("the rule gives %s = %s, which the core refuses (not a finite single-precision "
                              "number > 0): the inputs are outside its range (%s)" % (key, val, jtext(v)))


def jprime(v):
    mc2 = v["m"] * v["c"] ** 2
    return (v["Jxx"] + mc2, v["Jyy"] + mc2, v["Jzz"])


def torque_authority(v):
    """Per-axis torque at full differential thrust (smc_airframe_defaults.h U_MAX_*)."""
    dT = 2.0 * (v["T_max"] - v["T_min"])
    rp = math.sqrt(0.5) * v["L"] * dT
    return (rp, rp, v["kM"] / v["kT"] * dT)


def w_noise(v, family):
    """Per-axis largest bandwidth whose noise-driven chattering is a third of the
    budget (closed form: a quadratic in w^2)."""
    a, b = NOISE_FORM[family]
    sw, sa = v["gyro_noise"] * D2R, v["att_noise"] * D2R
    A, B = (b * sa) ** 2, (a * sw) ** 2
    out = []
    for J in jprime(v):
        G = (v["chatter"] / 3.0) * v["dt"] * math.sqrt(math.pi) / (2.0 * J)
        x = G * G / B if A == 0 else (-B + math.sqrt(B * B + 4.0 * A * G * G)) / (2.0 * A)
        out.append(math.sqrt(x))
    return out


def w_authority(v):
    """Per-axis bandwidth at which a step of phi_b asks for half the torque authority."""
    phib = v["angle"] * D2R
    return [math.sqrt(0.5 * U / (J * phib)) for U, J in zip(torque_authority(v), jprime(v))]


def chattering_estimate(v, kd, kp):
    """Noise-only chattering (N m/s) of per-axis linear gains kd[i], kp[i] (rule step 1)."""
    sw, sa = v["gyro_noise"] * D2R, v["att_noise"] * D2R
    k = 2.0 / math.sqrt(math.pi) / v["dt"]
    return sum(J * k * math.hypot(kd[i] * sw, kp[i] * sa) for i, J in enumerate(jprime(v)))


def bandwidth(v, family):
    """Per-axis w_c = min(rotor-lag, noise, authority limits) (rule step 1)."""
    wl = 1.0 / (v["separation"] * v["motor_tau"])
    return [min(wl, wn, wa) for wn, wa in zip(w_noise(v, family), w_authority(v))]


def uncertainty_bound(v, w):
    """D_i (rad/s^2) per axis at bandwidths w[i] (rule step 2)."""
    phib = v["angle"] * D2R
    rel = lambda s: s / (1.0 - s)
    D = []
    for i, J in enumerate(jprime(v)):
        com = v["m"] * v["g"] * abs(v["c"]) * v["c_spread"] * math.sin(phib) / J if i < 2 else 0.0
        rotor = rel(v["kT_spread"]) if i < 2 else rel(v["kM_spread"])
        D.append(com + (rel(v["J_spread"]) + rotor) * w[i] * w[i] * phib + v["d_ext"] / J)
    return D


def ntsmc_gains(v, w, D):
    """NTSMC linearised at r ~ 1 inside the layer: sigma = e + xi edot,
    v = -k (edot + (mu / Phi) sigma), k = 1 / (r xi): poles with sum
    k + mu / (r Phi) and product k mu / Phi. Both at -w: k = y = w (1 +
    sqrt(1 - 1 / r)), mu / Phi = w^2 / y; authority k mu = w^2 Phi >= kappa D."""
    r = v["beta"] / v["alpha"]
    y = [wi * (1.0 + math.sqrt(1.0 - 1.0 / r)) for wi in w]
    phi_bl = max(v["margin"] * d / (wi * wi) for d, wi in zip(D, w))
    return {"phi_bl": phi_bl, "w": w, "D": D, "xi": [1.0 / (r * yi) for yi in y],
            "mu": [phi_bl * wi * wi / yi for wi, yi in zip(w, y)]}


def dob_design(v, w):
    """Disturbance observer per axis (rule step 5): bandwidth L = min(3 w_c, 1 / tau)
    (faster than the loop, not faster than the rotor lag it cannot see through),
    low-pass tau_d = tau, clamp at half the torque authority. The estimate lags a
    disturbance that moves at the loop's rate w_c by about w_c (1 / L + tau_d): the
    residual the switching gain must still cover is that fraction of D. Its gyro
    noise (gain L, then the low-pass) takes part of the chattering budget."""
    tau = v["motor_tau"]
    L = [min(3.0 * wi, 1.0 / tau, 1.9 / v["dt"]) for wi in w]
    frac = [min(1.0, wi * (1.0 / Li + tau)) for wi, Li in zip(w, L)]
    a = min(1.0, v["dt"] / tau)
    k = 2.0 / math.sqrt(math.pi) / v["dt"] * math.sqrt(2.0 * a * a / (2.0 - a))
    chat = sum(J * k * Li * v["gyro_noise"] * D2R for J, Li in zip(jprime(v), L))
    dmax = [0.5 * U / J for U, J in zip(torque_authority(v), jprime(v))]
    return {"L": L, "tau": tau, "max": dmax, "frac": frac, "chat": chat}


def dob_gains(v):
    """The *_dob laws: their base law's rule on the residual bound, with the
    observer's noise taken out of the chattering budget."""
    w0 = bandwidth(v, "sm")
    obs = dob_design(v, w0)
    vv = dict(v, chatter=max(v["chatter"] - obs["chat"], 0.1 * v["chatter"]))
    base = sliding_gains(vv, residual=obs["frac"])
    out = {}
    for law, b in dob_base().items():
        out[law] = dict(base[b], dob_L=obs["L"], dob_tau=obs["tau"], dob_max=obs["max"])
    return out


def sliding_gains(v, residual=(1.0, 1.0, 1.0)):
    """SMC / NTSMC / SVNTSMC / SVNTSMC_FA gains (rule step 3); residual: the
    fraction of the bound left to the switching gain (1 without an observer)."""
    w = bandwidth(v, "sm")
    D = [d * f for d, f in zip(uncertainty_bound(v, w), residual)]
    phi_bl = max(v["margin"] * d / wi for d, wi in zip(D, w))
    base = {"phi_bl": phi_bl, "w": w, "D": D}
    smc = dict(base, lam=list(w), mu=[phi_bl * wi for wi in w])
    nt = dict(ntsmc_gains(v, w, D), alpha=v["alpha"], beta=v["beta"])
    # SVNTSMC divides its authority by f <= f_max: scale mu and Phi by f_max
    # (same linear gain at f = 1, full authority at f = f_max).
    fm = v["f_max"]
    tau_f = 3.0 / min(w)
    sv = dict(nt, mu=[m * fm for m in nt["mu"]], phi_bl=nt["phi_bl"] * fm, tau_f=tau_f, f_max=fm)
    fa = dict(nt, tau_f=tau_f, f_max=fm)
    return {"smc": smc, "ntsmc": nt, "svntsmc": sv, "svntsmc_fa": fa}


def baseline_gains(v):
    """PID poles and INDI gains by the same bandwidth rule (rule step 4)."""
    wp = bandwidth(v, "pid")
    wi = bandwidth(v, "indi")
    filt_hz = min(max(1.0 / (2.0 * math.pi * v["motor_tau"]), 2.0), 0.45 / v["dt"])
    return {"pid": {"w": wp, "p1": list(wp), "p2": list(wp), "p3": [x / 2.0 for x in wp]},
            "indi": {"w": wi, "kp": [x * x for x in wi], "kd": [2.0 * x for x in wi], "filt_hz": filt_hz}}


def design(v):
    check_inputs(v)
    g = sliding_gains(v)
    g.update(dob_gains(v))
    g.update(baseline_gains(v))
    return g


def _axes(prefix, vals):
    return ["%s_%s = %.6g" % (prefix, a, x) for a, x in zip(AXES, vals)]


def law_lines(law, g):
    """SECTION.KEY = VALUE lines of one law's [law.NAME] section."""
    if law == "pid":
        return sum((_axes("pid." + k, g[k]) for k in ("p1", "p2", "p3")), [])
    if law == "indi":
        return _axes("indi.kp", g["kp"]) + _axes("indi.kd", g["kd"]) + ["indi.filt_hz = %.6g" % g["filt_hz"]]
    out = ["ctrl.phi_bl = %.6g" % g["phi_bl"]] + _axes("ctrl.mu", g["mu"])
    if "dob_L" in g:
        out += _axes("ctrl.dob_L", g["dob_L"]) + ["ctrl.dob_tau = %.6g" % g["dob_tau"]]
        out += _axes("ctrl.dob_max", g["dob_max"])
    if "lam" in g:
        return out + _axes("ctrl.lambda", g["lam"])
    out += _axes("ctrl.xi", g["xi"]) + ["ctrl.alpha = %d" % g["alpha"], "ctrl.beta = %d" % g["beta"]]
    if "tau_f" in g:
        out += ["ctrl.tau_f = %.6g" % g["tau_f"], "ctrl.f_max = %.6g" % g["f_max"]]
    return out


def ini_block(gains, names=None):
    out = []
    for law in laws() if names is None else names:
        out.append("[law.%s]" % law)
        out += law_lines(law, gains[law])
        out.append("")
    return "\n".join(out)


def airframe_block(law, g, v):
    """<section name="STABILIZATION_SMC"> defines of one sliding-mode law."""
    airframe = airframe_laws()
    if law not in airframe:
        raise DesignError("--airframe-law %s: the airframe flies a sliding-mode law (%s)"
                          % (law, ", ".join(airframe)))
    d = [("LAW", "%d" % airframe[law]), ("SWITCH", "1"), ("PHI_BL", "%.6g" % g["phi_bl"])]
    keys = [("XI", g.get("xi")), ("MU", g["mu"]), ("LAMBDA", g.get("lam")),
            ("DOB_L", g.get("dob_L")), ("DOB_TAU", [g["dob_tau"]] * 3 if "dob_tau" in g else g.get("dob_tau3")),
            ("DOB_MAX", g.get("dob_max")),
            ("ALPHA", [g.get("alpha")] * 3 if "alpha" in g else None),
            ("BETA", [g.get("beta")] * 3 if "beta" in g else None)]
    for name, vals in keys:
        for a, x in zip(("PHI", "THETA", "PSI"), vals or []):
            d.append(("%s_%s" % (name, a), "%d" % x if isinstance(x, int) else "%.6g" % x))
    if "tau_f" in g:
        d += [("TAU_F", "%.6g" % g["tau_f"]), ("F_MAX", "%.6g" % g["f_max"])]
    lines = ['  <section name="STABILIZATION_SMC" prefix="STABILIZATION_SMC_">']
    if "w" in g:
        lines.append("    <!-- tools/smc_design.py: bandwidth %s 1/s, bound D = %s rad/s^2 -->"
                     % (" / ".join("%.3g" % x for x in g["w"]), " / ".join("%.3g" % x for x in g["D"])))
    lines += ['    <define name="%s" value="%s"/>' % kv for kv in d]
    lines.append("  </section>")
    return "\n".join(lines)


def gains_from_section(pairs):
    """The gain dict of airframe_block() from a [law.NAME] section's
    (key, value) pairs (e.g. a tuned one): per-axis keys per axis, an all-axes
    key for the axes without an override."""
    flat = dict(pairs)
    g = {}
    names = {"mu": "mu", "lambda": "lam", "xi": "xi", "dob_L": "dob_L", "dob_max": "dob_max",
             "dob_tau": "dob_tau3"}
    for key, dst in names.items():
        vals = [flat.get("ctrl.%s_%s" % (key, a), flat.get("ctrl." + key)) for a in AXES]
        if any(x is not None for x in vals):
            if any(x is None for x in vals):
                raise DesignError("ctrl.%s: set for some axes only (give ctrl.%s too)" % (key, key))
            g[dst] = vals
    for key in ("phi_bl", "tau_f", "f_max"):
        if "ctrl." + key in flat:
            g[key] = flat["ctrl." + key]
    for key in ("alpha", "beta"):
        if "ctrl." + key in flat:
            g[key] = int(flat["ctrl." + key])
    if "phi_bl" not in g or "mu" not in g:
        raise DesignError("the section has no ctrl.phi_bl or ctrl.mu: not a sliding-mode law's gains")
    return g


def summary(v, gains):
    J = jprime(v)
    U = torque_authority(v)
    out = ["# tools/smc_design.py: J' = %s kg m^2, torque authority %s N m"
           % (" / ".join("%.4g" % x for x in J), " / ".join("%.3g" % x for x in U))]
    fmt = lambda xs: " / ".join("%.3g" % x for x in xs)
    out.append("# limits (roll / pitch / yaw, 1/s): rotor lag %.3g, authority %s"
               % (1.0 / (v["separation"] * v["motor_tau"]), fmt(w_authority(v))))
    for law, fam in (("sm", "sm"), ("pid", "pid"), ("indi", "indi")):
        out.append("# %-4s bandwidth %s (noise limit %s)"
                   % (law, fmt(gains["smc" if fam == "sm" else law]["w"]), fmt(w_noise(v, fam))))
    D = gains["smc"]["D"]
    out.append("# uncertainty bound D = %s rad/s^2; switching authority %s rad/s^2"
               % (" / ".join("%.3g" % x for x in D), " / ".join("%.3g" % x for x in gains["smc"]["mu"])))
    for i, name in enumerate(("roll", "pitch", "yaw")):
        need = gains["smc"]["mu"][i] * J[i]
        if need > 0.5 * U[i]:
            out.append("# WARNING: %s switching torque %.3g N m is over half the authority %.3g N m"
                       % (name, need, U[i]))
    return "\n".join(out)


def read_scenario(path, v):
    """Take the plant, sensors, mixer limits and [mc] spreads of a SITL scenario."""
    cp = configparser.ConfigParser(inline_comment_prefixes=("#", ";"), strict=False)
    if not cp.read(path):
        raise DesignError("--scenario %s: cannot read" % path)
    pick = {"plant": ("m", "L", "Jxx", "Jyy", "Jzz", "c", "g", "kT", "kM", "motor_tau", "T_max"),
            "ctrl": ("T_min",), "sensors": ("gyro_noise", "att_noise"),
            "mc": ("J_spread", "c_spread", "kT_spread", "kM_spread")}
    for sec, keys in pick.items():
        for k in keys:
            if cp.has_option(sec, k):
                try:
                    v[k] = float(cp.get(sec, k))
                except ValueError:
                    raise DesignError("%s: %s.%s = %r: not a number" % (path, sec, k, cp.get(sec, k)))


def parse_args(argv):
    d = vehicle_defaults()
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenario", help="SITL scenario to take the vehicle, noise and [mc] budget from")
    ap.add_argument("--model", help="model.json of tools/smc_identify.py: its inertias, c, motor_tau "
                    "(and mass) replace the vehicle's; prints the [ctrl] model keys and the [plant] "
                    "of the identified vehicle too")
    for k, x in d.items():
        ap.add_argument("--" + k.replace("_", "-"), dest=k, type=type(x), default=None,
                        help="default %g" % x)
    ap.add_argument("--laws", default=",".join(laws()), help="laws of the INI block")
    ap.add_argument("--airframe-law", default="ntsmc", help="law of the airframe block")
    ap.add_argument("--format", choices=("ini", "xml", "both"), default="both")
    ap.add_argument("--from-ini", help="print the airframe block of --airframe-law's [law.NAME] section "
                    "of this INI (e.g. conf/sitl/mc_tuned.ini) instead of designing")
    a = ap.parse_args(argv)
    if a.scenario:
        read_scenario(a.scenario, d)
    if a.model:
        vehicle_model.design_inputs(vehicle_model.load(a.model), d)
    for k in list(d):
        if getattr(a, k) is not None:
            d[k] = getattr(a, k)
    return a, d


def render(a, v):
    """The whole output (summary, INI block, airframe block), or DesignError: all or nothing."""
    known = laws()
    chosen = [x for x in a.laws.split(",") if x]
    for law in chosen:
        if law not in known:
            raise DesignError("--laws: unknown law %r (valid: %s)" % (law, ", ".join(known)))
    model = vehicle_model.load(a.model) if a.model else None  # its own errors (ModelError)
    try:
        gains = design(v)
        check_outputs(ini_block(gains, known), v)  # every law's, whatever --laws prints
        out = [summary(v, gains)]
        if model is not None:
            out.append(vehicle_model.ctrl_lines(model) + "\n")
            out.append(vehicle_model.plant_lines(model) + "\n")
        if a.format in ("ini", "both"):
            out.append(ini_block(gains, chosen))
        if a.format in ("xml", "both"):
            block = airframe_block(a.airframe_law, gains[a.airframe_law] if a.airframe_law in gains else {}, v)
            out.append(vehicle_model.with_airframe_model(block, model) if model is not None else block)
    except (ArithmeticError, ValueError) as e:
        if isinstance(e, DesignError):
            raise
        raise DesignError("the inputs are outside the rule's range (%s: %s; %s)" % (
            type(e).__name__, e, jtext(v))) from None
    return "\n".join(out)


def main(argv=None):
    try:
        a, v = parse_args(sys.argv[1:] if argv is None else argv)
        if a.from_ini:
            with open(a.from_ini) as f:
                pairs = smc_campaign.parse_section(f.read(), a.airframe_law)
            print(airframe_block(a.airframe_law, gains_from_section(pairs), v))
            return 0
        print(render(a, v))
    except (DesignError, vehicle_model.ModelError, ValueError, OSError) as e:
        print("smc_design: %s" % (str(e).splitlines()[0] if str(e) else type(e).__name__), file=sys.stderr)
        return 2
    except Exception as e:  # noqa: BLE001 - the promise is: never a traceback
        print("smc_design: internal error: %s: %s" % (type(e).__name__, e), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
