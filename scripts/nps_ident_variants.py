#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Airframes of the NPS identification demonstration (scripts/nps_identify.sh),
derived from the free-flight airframe conf/airframes/smc_ardrone2.xml:

    nps_ident_variants.py BASE OUT_DIR NAME:KIND[:ARG] ...
    nps_ident_variants.py home PAPARAZZI_HOME RUN_HOME MOTOR_TAU CG_X CG_Y TRUTH_JSON

KIND wrong:S     the model's JXX, JYY, JZZ times S (a new vehicle's guess),
                 with the module stabilization_smc_ident (the manoeuvre);
     wrong_steps:S the same model without the module (its step flight);
     model:FILE  the model's JXX, JYY, JZZ, COM_OFFSET from FILE (model.json of
                 tools/smc_identify.py), everything else the base's;
     true        the base airframe as it is (the JSBSim model's values);
     design:FILE every define of the STABILIZATION_SMC block in FILE (the
                 airframe block of tools/smc_design.py --model) replaces the
                 base's (or is added to its section).
home: the vehicle NPS flies, a Paparazzi home of symbolic links to
PAPARAZZI_HOME whose JSBSim model simple_ardrone2.xml has a first-order lag
of MOTOR_TAU s on every rotor and its CG at (CG_X, CG_Y) m in the rotor
plane (the campaign's model variant, tools/ppz/nps_campaign.py, with unit
mass, inertia and efficiencies); TRUTH_JSON gets that model's true values
in the format of model.json (inertias about the CG from the JSBSim model,
motor_tau, c = 0 in free flight, the hover torque of the CG offset as d_x,
d_y), the reference of the identification and the input of the true
airframe's design.
Gains, law, guidance and the rest stay the base's, so the flights differ in
the controller's model only.
"""

import json
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import vehicle_model  # noqa: E402
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools", "ppz"))
import nps_campaign  # noqa: E402  (model_variant, make_home: the campaign's JSBSim variants)

SLUG_FT2 = 1.3558179483314   # kg m^2 per slug ft^2
G = 9.81

IDENT_MODULE = '''    <module name="smc_motor_mixing"/>
    <module name="stabilization_smc_ident"/>'''
#: the ardrone2's manoeuvre: 0.03 N m is 4.4 rad/s^2 on roll (a tenth of the authority at hover)
IDENT_SECTION = '''
  <section name="STABILIZATION_SMC_IDENT" prefix="STABILIZATION_SMC_IDENT_">
    <define name="AMP_PHI" value="0.03"/>
    <define name="AMP_THETA" value="0.03"/>
    <define name="AMP_PSI" value="0.03"/>
    <define name="BIT_TICKS" value="5"/>
    <define name="BITS" value="127"/>
    <define name="REST_TICKS" value="256"/>
    <define name="ANGLE_MAX" value="0.35"/>
    <define name="RATE_MAX" value="3.5"/>
  </section>
'''


def fail(msg):
    sys.exit("nps_ident_variants: " + msg)


def set_define(s, name, value):
    s, n = re.subn(r'(<define name="%s" value=")[^"]*(")' % name, r"\g<1>%s\g<2>" % value, s, count=1)
    if n != 1:
        fail("base airframe has no define %s" % name)
    return s


def get_define(s, name):
    m = re.search(r'<define name="%s" value="([^"]*)"' % name, s)
    if not m:
        fail("base airframe has no define %s" % name)
    return float(m.group(1))


#: the telemetry's UDP ports of these flights (NPS_IDENT_PORT, +1 uplink): not make nps-test's
#: 4242, so that another NPS run on the machine does not feed the logger
PORT = int(os.environ.get("NPS_IDENT_PORT", "4272"))
NPS_TELEMETRY = '<configure name="MODEM_BROADCAST" value="FALSE"/>'


def variant(base, name, kind, arg):
    s = base.replace('<airframe name="smc_ardrone2">', '<airframe name="%s">' % name)
    if NPS_TELEMETRY not in s:
        fail("base airframe has no NPS telemetry configure %s" % NPS_TELEMETRY)
    s = s.replace(NPS_TELEMETRY, NPS_TELEMETRY + '\n        <configure name="MODEM_PORT_OUT" value="%d"/>'
                  '\n        <configure name="MODEM_PORT_IN" value="%d"/>' % (PORT, PORT + 1), 1)
    if kind in ("wrong", "wrong_steps"):
        try:
            scale = float(arg)
        except ValueError:
            scale = float("nan")
        if not (0.1 <= scale <= 10.0):
            fail("%s:%s:%s: the inertia scale (NPS_IDENT_WRONG) must be a number in [0.1, 10]" % (name, kind, arg))
        for k in ("JXX", "JYY", "JZZ"):
            s = set_define(s, k, "%.6g" % (get_define(base, k) * scale))
    if kind == "wrong":
        if '<module name="smc_motor_mixing"/>' not in s:
            fail("base airframe has no smc_motor_mixing module")
        s = s.replace('    <module name="smc_motor_mixing"/>', IDENT_MODULE, 1)
        s = s.replace('\n  <section name="STABILIZATION_SMC"', IDENT_SECTION + '\n  <section name="STABILIZATION_SMC"', 1)
    elif kind == "model":
        m = vehicle_model.load(arg)
        for d, k in vehicle_model.AIRFRAME_DEFINES:
            s = set_define(s, d, "%.6g" % m[k][0])
    elif kind == "design":
        with open(arg) as f:
            block = f.read()
        pairs = re.findall(r'<define name="([A-Z0-9_]+)" value="([^"]*)"', block)
        if not pairs:
            fail("%s: no <define> in the airframe block" % arg)
        for d, v in pairs:
            if re.search(r'<define name="%s" value=' % d, s):
                s = set_define(s, d, v)
            else:   # into the STABILIZATION_SMC section
                s = s.replace('\n  </section>\n\n  <section name="SMC_MOTOR_MIXING"',
                              '\n    <define name="%s" value="%s"/>\n  </section>\n\n  <section name="SMC_MOTOR_MIXING"'
                              % (d, v), 1)
                if '<define name="%s" value="%s"/>' % (d, v) not in s:
                    fail("base airframe: no STABILIZATION_SMC section before SMC_MOTOR_MIXING for %s" % d)
    elif kind not in ("true", "wrong_steps"):
        fail("kind %r: wrong, wrong_steps, model, design or true" % kind)
    return s


def jsbsim_value(model, tag):
    m = re.search(r"<%s unit=\"([A-Z*0-9]+)\">\s*([0-9.eE+-]+)\s*</%s>" % (tag, tag), model)
    if not m:
        fail("JSBSim model: no <%s>" % tag)
    return float(m.group(2)), m.group(1)


def truth(model, motor_tau, cg):
    """model.json of the JSBSim model's true values (home's docstring)."""
    J = {}
    for k, tag in (("Jxx", "ixx"), ("Jyy", "iyy"), ("Jzz", "izz")):
        v, unit = jsbsim_value(model, tag)
        J[k] = v * (SLUG_FT2 if unit == "SLUG*FT2" else 1.0)
    m, unit = jsbsim_value(model, "emptywt")
    if unit != "KG":
        fail("JSBSim model: emptywt in %s, expected KG" % unit)
    doc = {k: {"value": v, "stderr": 0.0} for k, v in J.items()}
    # the rotors hold the weight away from the CG (x forward, y right, z down):
    # -cg x (0, 0, -m g) = (m g y_cg, -m g x_cg, 0) beside the mixer's torque
    doc.update({"c": {"value": 0.0, "stderr": 0.0}, "motor_tau": {"value": motor_tau, "stderr": 0.0},
                "d_x": {"value": m * G * cg[1], "stderr": 0.0}, "d_y": {"value": -m * G * cg[0], "stderr": 0.0},
                "d_z": {"value": 0.0, "stderr": 0.0}, "mass": m,
                "source": "JSBSim model simple_ardrone2.xml of the NPS home"})
    return doc


def home(argv):
    """nps_ident_variants.py home PAPARAZZI_HOME RUN_HOME MOTOR_TAU CG_X CG_Y TRUTH_JSON"""
    if len(argv) != 6:
        fail("usage: " + home.__doc__)
    ppz, run_home, json_out = argv[0], argv[1], argv[5]
    try:
        tau, cgx, cgy = (float(x) for x in argv[2:5])
    except ValueError:
        fail("home: MOTOR_TAU %r, CG_X %r, CG_Y %r: expected numbers" % tuple(argv[2:5]))
    if not (0.0 < tau <= 0.2) or max(abs(cgx), abs(cgy)) > 0.05:
        fail("home: MOTOR_TAU %g s outside (0, 0.2] or CG (%g, %g) m beyond 0.05 m" % (tau, cgx, cgy))
    # JSBSim's structural x points aft: the CG forward by cgx is x = -cgx
    d = {"run": 0, "inertia_scale": [1.0, 1.0, 1.0], "mass_scale": 1.0, "cg_x_m": -cgx, "cg_y_m": cgy,
         "eff": [1.0] * 4, "loss": None, "motor_tau_s": tau}
    acdir = os.path.join(ppz, "conf", "simulator", "jsbsim", "aircraft")
    if not os.path.isfile(os.path.join(acdir, nps_campaign.MODEL + ".xml")):
        fail("home: PAPARAZZI_HOME %s has no JSBSim model %s.xml in %s" % (ppz, nps_campaign.MODEL, acdir))
    try:
        h = nps_campaign.make_home(ppz, run_home, acdir, d)
    except (OSError, AssertionError) as e:
        fail("home: cannot write the NPS home %s from %s (%s)" % (run_home, ppz, e or "unexpected JSBSim model"))
    with open(os.path.join(h, "conf", "simulator", "jsbsim", "aircraft", nps_campaign.MODEL + ".xml")) as f:
        model = f.read()
    with open(json_out, "w") as f:
        json.dump(truth(model, tau, (cgx, cgy)), f, indent=2, sort_keys=True)
        f.write("\n")
    print("nps_ident_variants: NPS home %s (motor_tau %g s, CG %g, %g m), truth %s" % (h, tau, cgx, cgy, json_out))
    return 0


def main(argv):
    if len(argv) > 1 and argv[1] == "home":
        return home(argv[2:])
    if len(argv) < 4:
        fail("usage: nps_ident_variants.py BASE OUT_DIR NAME:KIND[:ARG] ...")
    with open(argv[1]) as f:
        base = f.read()
    for spec in argv[3:]:
        p = spec.split(":", 2)
        name, kind, arg = p[0], p[1] if len(p) > 1 else "", p[2] if len(p) > 2 else ""
        try:
            text = variant(base, name, kind, arg)
        except vehicle_model.ModelError as e:
            fail(str(e))
        with open(os.path.join(argv[2], name + ".xml"), "w") as f:
            f.write(text)
        print("nps_ident_variants: wrote %s (%s)" % (name, kind))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
