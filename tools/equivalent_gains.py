#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Equivalent INDI gains of an incremental sliding-mode law (CONTROL_SPEC 4.7.5).

Inside its boundary layer, where tanh(sigma / Phi) = sigma / Phi, the
incremental SMC law ismc IS an INDI (sw/sitl/baselines/baseline_indi.c):
the same filters, the same increment u = u_f + J (nu - omegadot_f), the
same map nu = M v + Mdot xdot, and the virtual control

    v = xddot_d - lambda edot - (mu / Phi)(edot + lambda e)
      = xddot_d - kd edot - kp e,   kp = lambda mu / Phi,   kd = lambda + mu / Phi

per axis; the filter and the actuator model are shared:
indi.filt_hz = incr_wn / (2 pi), indi.filt_zeta = incr_zeta,
indi.act_tau = incr_act_tau (left at the plant's nominal rotor lag, -1, when
the law leaves it so). The tuner flies INDI with these gains to separate what
the sliding-mode switching adds from what its linear part does.

intsmc has no linear part at the origin (the term k sig(edot)^(2-r), r > 1,
has an infinite slope at edot = 0): given --edot-ref R (rad/s) it reports
kp = k mu / Phi (exact: linear in e) and the SECANT derivative gain at
|edot| = R, kd = k R^(1-r) + (k mu xi / Phi) R^(r-1), k = 1 / (xi r),
r = beta / alpha; without --edot-ref it is refused.

The values come, in increasing priority, from the core's defaults as the
simulator states them (`smc_sitl --describe`, tools/sitl_facts.py; --sitl
names the executable), the file's [ctrl] section, the law's section ([law.ismc] by default) and
--set KEY=VALUE; per-axis keys (ctrl.mu_phi) override the all-axes key.

usage:
  tools/equivalent_gains.py --ini conf/sitl/tuned.ini [--law ismc] [--section law.ismc]
  tools/equivalent_gains.py --set ctrl.lambda=5 --set ctrl.mu=6 --set ctrl.phi_bl=1
  tools/equivalent_gains.py --ini FILE --law intsmc --edot-ref 0.5
Prints a [law.indi] section (INI) on stdout; exit 2 with the reason on bad input.
"""

import argparse
import configparser
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sitl_facts  # noqa: E402

AXES = ("phi", "theta", "psi")
# The ctrl.* keys the linear part reads; their defaults are the simulator's
# (smc_sitl --describe: the rows of the core's smc_params.def through the key table).
DEFAULT_KEYS = ("lambda", "mu", "xi", "alpha", "beta", "phi_bl", "incr_wn", "incr_zeta")
PER_AXIS = ("lambda", "mu", "xi", "alpha", "beta")


class GainsError(ValueError):
    """Bad input: the message names the key, the value and where it came from."""


def incremental_laws(exe=None):
    """The incremental laws of the registry (ismc, intsmc), in its order."""
    try:
        return tuple(x["name"] for x in sitl_facts.laws(exe) if x["incremental"])
    except sitl_facts.FactsError as e:
        raise GainsError(str(e))


def core_defaults(exe=None):
    """The defaults of the keys above and of run.switch, as the simulator states them."""
    try:
        out = {k: (float(sitl_facts.key_default("ctrl." + k, exe)), "default (smc_sitl --describe)")
               for k in DEFAULT_KEYS}
        sw = (sitl_facts.key_default("run.switch", exe), "default")
    except (sitl_facts.FactsError, KeyError) as e:
        raise GainsError(str(e))
    return out, sw


def _number(key, text, where):
    try:
        v = float(text)
    except ValueError:
        raise GainsError("%s = %r (%s): not a number" % (key, text, where))
    if not math.isfinite(v):
        raise GainsError("%s = %r (%s): not finite" % (key, text, where))
    return v


def collect(ini=None, section=None, sets=(), exe=None):
    """Values {name: (value, where)} of ctrl.* keys (names without 'ctrl.'),
    and the switching function (run.switch)."""
    vals, sw = core_defaults(exe)
    layers = []
    if ini is not None:
        cp = configparser.ConfigParser(interpolation=None, inline_comment_prefixes=(";", "#"))
        cp.optionxform = str
        try:
            with open(ini, encoding="utf-8") as f:
                cp.read_file(f)
        except OSError as e:
            raise GainsError("cannot read %s: %s" % (ini, e.strerror))
        except configparser.Error as e:
            raise GainsError("%s: not an INI file: %s" % (ini, e))
        if section is not None and not cp.has_section(section):
            raise GainsError("%s: no section [%s]" % (ini, section))
        if cp.has_section("run") and cp.has_option("run", "switch"):
            sw = (cp.get("run", "switch").strip(), "%s [run]" % ini)
        if cp.has_section("ctrl"):
            layers.append(([("ctrl." + k, v) for k, v in cp.items("ctrl")], "%s [ctrl]" % ini))
        if section is not None:
            layers.append((cp.items(section), "%s [%s]" % (ini, section)))
    split = []
    for s in sets:
        if "=" not in s:
            raise GainsError("--set %r: expected KEY=VALUE" % s)
        split.append(s.split("=", 1))
    layers.append((split, "--set"))
    for items, where in layers:
        for key, text in items:
            key = key.strip()
            text = text.strip()
            if key == "run.switch":
                sw = (text, where)
                continue
            if not key.startswith("ctrl."):
                continue  # another section's key (indi.*, pid.*): not the law's
            vals[key[5:]] = (_number(key, text, where), where)
    if sw[0] not in ("tanh", "sign"):
        raise GainsError("run.switch = %r (%s): sign or tanh" % sw)
    return vals, sw


def axis_value(vals, name, i):
    return vals.get("%s_%s" % (name, AXES[i]), vals[name])


def _positive(vals, key, i=None):
    v, where = axis_value(vals, key, i) if i is not None else vals[key]
    if not v > 0:
        shown = key if i is None or ("%s_%s" % (key, AXES[i])) not in vals else "%s_%s" % (key, AXES[i])
        raise GainsError("ctrl.%s = %g (%s): must be > 0" % (shown, v, where))
    return v


def equivalent(vals, sw, law, edot_ref=None):
    """The [law.indi] keys of the law's linear part: {key: value} (ordered)."""
    if sw[0] != "tanh":
        raise GainsError("run.switch = %s (%s): the sign switch has no boundary layer, so no equivalent "
                         "linear gains" % sw)
    if law == "intsmc" and edot_ref is None:
        raise GainsError("intsmc has no linear part at edot = 0 (sig(edot)^(2-r)); give --edot-ref R "
                         "for the secant gains at |edot| = R")
    if edot_ref is not None and not (math.isfinite(edot_ref) and edot_ref > 0):
        raise GainsError("--edot-ref %r: must be a finite number > 0 (rad/s)" % edot_ref)
    phi = _positive(vals, "phi_bl")
    out = {}
    kp, kd = [], []
    for i in range(3):
        mu = _positive(vals, "mu", i)
        if law == "ismc":
            lam = _positive(vals, "lambda", i)
            kp.append(lam * mu / phi)
            kd.append(lam + mu / phi)
        else:
            xi = _positive(vals, "xi", i)
            r = _positive(vals, "beta", i) / _positive(vals, "alpha", i)
            if not 1.0 < r < 2.0:
                raise GainsError("ctrl.beta / ctrl.alpha = %g (%s): need alpha < beta < 2 alpha"
                                 % (r, axis_value(vals, "beta", i)[1]))
            k = 1.0 / (xi * r)
            kp.append(k * mu / phi)
            kd.append(k * edot_ref ** (1.0 - r) + k * mu * xi / phi * edot_ref ** (r - 1.0))
    for i, a in enumerate(AXES):
        out["indi.kp_" + a] = kp[i]
    for i, a in enumerate(AXES):
        out["indi.kd_" + a] = kd[i]
    wn = _positive(vals, "incr_wn")
    out["indi.filt_hz"] = wn / (2.0 * math.pi)
    out["indi.filt_zeta"] = _positive(vals, "incr_zeta")
    if "incr_act_tau" in vals:
        tau, where = vals["incr_act_tau"]
        if not tau >= 0:
            raise GainsError("ctrl.incr_act_tau = %g (%s): must be >= 0" % (tau, where))
        out["indi.act_tau"] = tau
    else:
        out["indi.act_tau"] = -1.0  # the plant's nominal rotor lag, as ctrl.incr_act_tau's default
    return out


def format_section(law, gains, source, edot_ref=None):
    head = "# tools/equivalent_gains.py: the linear part of %s (%s)" % (law, source)
    if edot_ref is not None:
        head += ", kd the secant at |edot| = %g rad/s" % edot_ref
    lines = [head, "[law.indi]"]
    lines += ["%s = %.10g" % (k, v) for k, v in gains.items()]
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--ini", help="scenario file with the law's section")
    ap.add_argument("--law", help="ismc (default) or intsmc (the incremental laws of smc_sitl --describe)")
    ap.add_argument("--section", help="the law's section (default law.LAW)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override a key")
    ap.add_argument("--edot-ref", type=float, help="intsmc: |edot| of the secant gain, rad/s")
    ap.add_argument("--sitl", help="smc_sitl or smc_mc whose --describe gives the defaults "
                    "(default: $SMC_SITL, else build/sw/sitl/smc_sitl)")
    a = ap.parse_args(argv)
    try:
        laws = incremental_laws(a.sitl)
        law = a.law
        if law is None:
            law = a.section[4:] if a.section is not None and a.section[4:] in laws else laws[0]
        if law not in laws:
            raise GainsError("--law %s: an incremental law (%s)" % (law, ", ".join(laws)))
        section = a.section
        if section is None and a.ini is not None:
            section = "law." + law
        vals, sw = collect(a.ini, section, a.set, a.sitl)
        gains = equivalent(vals, sw, law, a.edot_ref)
    except GainsError as e:
        print("equivalent_gains: %s" % e, file=sys.stderr)
        return 2
    src = "%s [%s]" % (a.ini, section) if a.ini is not None else "defaults and --set"
    sys.stdout.write(format_section(law, gains, src, a.edot_ref))
    return 0


if __name__ == "__main__":
    sys.exit(main())
