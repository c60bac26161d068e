#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Airframes of the NPS identification demonstration (scripts/nps_identify.sh),
derived from the free-flight airframe conf/airframes/smc_ardrone2.xml:

    nps_ident_variants.py BASE OUT_DIR NAME:KIND[:ARG] ...

KIND wrong:S     the model's JXX, JYY, JZZ times S (a new vehicle's guess),
                 with the module stabilization_smc_ident (the manoeuvre);
     wrong_steps:S the same model without the module (its step flight);
     model:FILE  the model's JXX, JYY, JZZ, COM_OFFSET from FILE (model.json of
                 tools/smc_identify.py), everything else the base's;
     true        the base airframe as it is (the JSBSim model's values).
Gains, law, guidance and the rest stay the base's, so the flights differ in
the controller's model only.
"""

import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import vehicle_model  # noqa: E402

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
        for k in ("JXX", "JYY", "JZZ"):
            s = set_define(s, k, "%.6g" % (get_define(base, k) * float(arg)))
    if kind == "wrong":
        if '<module name="smc_motor_mixing"/>' not in s:
            fail("base airframe has no smc_motor_mixing module")
        s = s.replace('    <module name="smc_motor_mixing"/>', IDENT_MODULE, 1)
        s = s.replace('\n  <section name="STABILIZATION_SMC"', IDENT_SECTION + '\n  <section name="STABILIZATION_SMC"', 1)
    elif kind == "model":
        m = vehicle_model.load(arg)
        for d, k in vehicle_model.AIRFRAME_DEFINES:
            s = set_define(s, d, "%.6g" % m[k][0])
    elif kind not in ("true", "wrong_steps"):
        fail("kind %r: wrong, wrong_steps, model or true" % kind)
    return s


def main(argv):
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
