#!/usr/bin/env python3
"""Write the NPS comparison airframes derived from the free-flight airframe.

    nps_variants.py BASE_AIRFRAME OUT_DIR NAME:CONTROLLER:WIND ...

CONTROLLER is "own" (the base airframe renamed only: the SMC build whose law
is chosen at run time by the module smc_nps_run), an SMC-family law name (smc, ntsmc, svntsmc, svntsmc_fa, ...:
the airframe gets LAW = SMC_LAW_<NAME>, so a law added to enum smc_law needs
no change here) or one of Paparazzi's stock controllers "int_quat" and
"indi_simple", "int_quat_i" (int_quat with its integrator on) and "indi"
(Paparazzi's full INDI, stabilization_indi: WLS allocation to the rotors) (stock motor_mixing instead of the SMC modules, gains below
derived from the same JSBSim model). WIND is 0 or a wind speed in m/s (NPS
wind from the west, Milspec turbulence of the base airframe's severity).
Everything else (model, guidance, flight plan, telemetry) is the base
airframe's, so every flight differs in the controller and the wind only.
"""
import os
import re
import sys

# Paparazzi's stock ardrone2 attitude gains (conf/airframes/examples/ardrone2.xml),
# tuned on the same JSBSim model simple_ardrone2
INT_QUAT = """
  <section name="STABILIZATION_ATTITUDE" prefix="STABILIZATION_ATTITUDE_">
    <define name="SP_MAX_PHI" value="45" unit="deg"/>
    <define name="SP_MAX_THETA" value="45" unit="deg"/>
    <define name="SP_MAX_R" value="600" unit="deg/s"/>
    <define name="DEADBAND_A" value="0"/>
    <define name="DEADBAND_E" value="0"/>
    <define name="DEADBAND_R" value="250"/>
    <define name="REF_OMEGA_P" value="450" unit="deg/s"/>
    <define name="REF_ZETA_P" value="0.9"/>
    <define name="REF_MAX_P" value="600." unit="deg/s"/>
    <define name="REF_MAX_PDOT" value="RadOfDeg(8000.)"/>
    <define name="REF_OMEGA_Q" value="450" unit="deg/s"/>
    <define name="REF_ZETA_Q" value="0.9"/>
    <define name="REF_MAX_Q" value="600." unit="deg/s"/>
    <define name="REF_MAX_QDOT" value="RadOfDeg(8000.)"/>
    <define name="REF_OMEGA_R" value="200" unit="deg/s"/>
    <define name="REF_ZETA_R" value="0.9"/>
    <define name="REF_MAX_R" value="300." unit="deg/s"/>
    <define name="REF_MAX_RDOT" value="RadOfDeg(4000.)"/>
    <define name="PHI_PGAIN" value="850"/>
    <define name="PHI_DGAIN" value="425"/>
    <define name="PHI_IGAIN" value="0"/>
    <define name="THETA_PGAIN" value="850"/>
    <define name="THETA_DGAIN" value="425"/>
    <define name="THETA_IGAIN" value="0"/>
    <define name="PSI_PGAIN" value="1000"/>
    <define name="PSI_DGAIN" value="700"/>
    <define name="PSI_IGAIN" value="0"/>
    <define name="PHI_DDGAIN" value="0"/>
    <define name="THETA_DDGAIN" value="0"/>
    <define name="PSI_DDGAIN" value="100"/>
  </section>
"""

# the reference gains of both INDI variants: bebop2_indi's roll gains (170 / 14.3) on every
# axis (tools/ppz/nps_tune.py tunes yaw apart from roll and pitch)
INDI_REF_GAINS = "".join('    <define name="REF_%s_%s" value="%s"/>\n' % (k, ax, v)
                         for k, v in (("ERR", "170.0"), ("RATE", "14.3")) for ax in "PQR")

# INDI (simple): effectiveness of one command count on the model, with the
# stock QUAD_X mixer (every motor moves by the command):
#   G1_P = G1_Q = 4 (1.5569 N / 9600) 0.1237 m / 6.779e-3 kg m^2 = 0.0118
#   G1_R = 4 (1.5569 N / 9600) 0.1 m / 1.3558e-2 kg m^2     = 0.0048
#   G2_R = 0 (no rotor inertia in the model)
# reference gains and filters of Paparazzi's bebop2_indi example
INDI = """
  <section name="STABILIZATION_ATTITUDE_INDI" prefix="STABILIZATION_INDI_">
    <define name="G1_P" value="0.0118"/>
    <define name="G1_Q" value="0.0118"/>
    <define name="G1_R" value="0.0048"/>
    <define name="G2_R" value="0.0"/>
%s    <define name="FILT_CUTOFF" value="%s"/>
    <define name="FILT_CUTOFF_RDOT" value="%s"/>
    <define name="ACT_FREQ_P" value="%s"/>
    <define name="ACT_FREQ_Q" value="%s"/>
    <define name="ACT_FREQ_R" value="%s"/>
    <define name="USE_ADAPTIVE" value="FALSE"/>
    <define name="ADAPTIVE_MU" value="0.0001"/>
  </section>
"""


def indi_define(i, value):
    """An INDI-simple compile-time define read at run time: smc_nps_indi_define(i, value)
    of the module smc_nps_run (its table smc_nps_indi_defines, the same order), which
    returns the item of SMC_NPS_INDI of that name (filt_cutoff, ...) or value. A GNU C
    statement expression (NPS compiles with -std=gnu99), so no header is needed."""
    return "({ extern float smc_nps_indi_define(int i, float dflt); smc_nps_indi_define(%d, %sf); })" % (i, value)


# the defaults: FILT_CUTOFF 3.2 Hz (also FILT_CUTOFF_RDOT), ACT_FREQ 31.7 rad/s (bebop2_indi);
# FILT_CUTOFF_P, _Q, _R stay undefined: defining one switches on a feedback rate filter
INDI = INDI % ((INDI_REF_GAINS,) + tuple(indi_define(i, v) for i, v in enumerate(("3.2", "3.2", "31.7", "31.7", "31.7"))))

# Full INDI (stabilization_indi: WLS allocation straight to the four rotors).
# No ardrone2 airframe of Paparazzi flies it; the effectiveness is the same
# JSBSim model's, per rotor in servo order (NW, NE, SE, SW = front left,
# front right, back right, back left), scaled by INDI_G_SCALING (1000):
#   roll, pitch: 1000 (1.5569 N / 9600) 0.1237 m / 6.779e-3 kg m^2 = 2.959
#   yaw:         1000 (1.5569 N / 9600) 0.1 m / 1.3558e-2 kg m^2   = 1.196
#     (signs of the stock QUAD_X mixer: front left and back right CW)
#   thrust:      1000 (1.5569 N / 9600) / 0.4 kg                   = 0.405 (down)
# gains, filter and actuator model those of INDI-simple above (bebop2_indi);
# the rest the module's documented defaults. FILT_CUTOFF and
# ESTIMATION_FILT_CUTOFF are read at run time (smc_nps_indi_define, indices 0
# and 5), its GCS gains and ACT_FREQ are set at run time by SMC_NPS_INDI
# (ACT_FREQ initializes an array, so it cannot be routed the same way)
INDI_FULL = """
  <section name="STABILIZATION_ATTITUDE_INDI" prefix="STABILIZATION_INDI_">
    <define name="G1_ROLL" value="{2.959, -2.959, -2.959, 2.959}"/>
    <define name="G1_PITCH" value="{2.959, 2.959, -2.959, -2.959}"/>
    <define name="G1_YAW" value="{-1.196, 1.196, -1.196, 1.196}"/>
    <define name="G1_THRUST" value="{-0.405, -0.405, -0.405, -0.405}"/>
    <define name="G2" value="{0.0, 0.0, 0.0, 0.0}"/>
%s    <define name="FILT_CUTOFF" value="%s"/>
    <define name="ESTIMATION_FILT_CUTOFF" value="%s"/>
    <define name="ACT_FREQ" value="{31.7, 31.7, 31.7, 31.7}"/>
    <define name="ACT_IS_SERVO" value="{0, 0, 0, 0}"/>
    <define name="ACT_PREF" value="{0.0, 0.0, 0.0, 0.0}"/>
    <define name="USE_ADAPTIVE" value="FALSE"/>
    <define name="ADAPTIVE_MU" value="0.0001"/>
  </section>
""" % (INDI_REF_GAINS, indi_define(0, "3.2"), indi_define(5, "3.2"))

# full INDI writes actuators_pprz[] itself (servo order): NPS reads it (NO_MOTOR_MIXING)
INDI_FULL_LAWS = """
  <command_laws>
    <set servo="TOP_LEFT" value="actuators_pprz[0]"/>
    <set servo="TOP_RIGHT" value="actuators_pprz[1]"/>
    <set servo="BOTTOM_RIGHT" value="actuators_pprz[2]"/>
    <set servo="BOTTOM_LEFT" value="actuators_pprz[3]"/>
  </command_laws>
"""

STOCK_MIXING = """
  <section name="MIXING" prefix="MOTOR_MIXING_">
    <define name="TYPE" value="QUAD_X"/>
  </section>

  <command_laws>
    <call fun="motor_mixing_run(autopilot_get_motors_on(),FALSE,values)"/>
    <set servo="TOP_LEFT" value="motor_mixing.commands[MOTOR_FRONT_LEFT]"/>
    <set servo="TOP_RIGHT" value="motor_mixing.commands[MOTOR_FRONT_RIGHT]"/>
    <set servo="BOTTOM_RIGHT" value="motor_mixing.commands[MOTOR_BACK_RIGHT]"/>
    <set servo="BOTTOM_LEFT" value="motor_mixing.commands[MOTOR_BACK_LEFT]"/>
  </command_laws>
"""


def fail(msg):
    sys.exit("nps_variants: " + msg)


def remove_section(s, name):
    return re.sub(r'\n  <section name="%s".*?</section>\n' % name, "\n", s, flags=re.S)


# the stock controllers a variant can fly; int_quat_i is int_quat with its
# integrator on (IGAIN 200 on every axis, the value most of Paparazzi's
# int_quat examples use; the ardrone2 example has 0)
STOCK_CONTROLLERS = ("int_quat", "int_quat_i", "indi_simple", "indi")
INT_QUAT_IGAIN = "200"


def stock(s, ctrl):
    if ctrl == "int_quat_i":
        s = stock(s, "int_quat")
        return re.sub(r'(<define name="(PHI|THETA|PSI)_IGAIN" value=")0"', r'\g<1>%s"' % INT_QUAT_IGAIN, s)
    if ctrl == "indi":
        s = s.replace('<module name="stabilization" type="smc"/>', '<module name="stabilization" type="indi"/>')
        s = s.replace('    <module name="smc_motor_mixing"/>\n', "")
        s = re.sub(r"\n  <command_laws>.*?</command_laws>\n", INDI_FULL_LAWS, s, flags=re.S)
        for sec in ("STABILIZATION_SMC", "SMC_MOTOR_MIXING", "STABILIZATION_ATTITUDE"):
            s = remove_section(s, sec)
        # the setpoint limits of STABILIZATION_ATTITUDE (INT_QUAT's section) are read by INDI too
        return s.replace("\n  <section name=\"IMU\"", INT_QUAT + INDI_FULL + "\n  <section name=\"IMU\"", 1)
    s = s.replace('<module name="stabilization" type="smc"/>', '<module name="stabilization" type="%s"/>' % ctrl)
    s = s.replace('<module name="smc_motor_mixing"/>', '<module name="motor_mixing"/>')
    s = re.sub(r"\n  <command_laws>.*?</command_laws>\n", "\n", s, flags=re.S)
    for sec in ("STABILIZATION_SMC", "SMC_MOTOR_MIXING", "STABILIZATION_ATTITUDE"):
        s = remove_section(s, sec)
    s = s.replace('    <define name="NO_MOTOR_MIXING" value="TRUE"/>\n', "")
    # the setpoint limits of STABILIZATION_ATTITUDE are read by INDI too
    extra = STOCK_MIXING + INT_QUAT + (INDI if ctrl == "indi_simple" else "")
    return s.replace("\n  <section name=\"IMU\"", extra + "\n  <section name=\"IMU\"", 1)


def variant(base, name, ctrl, wind):
    s, n = re.subn(r'<airframe name="[^"]*">', '<airframe name="%s">' % name, base, count=1)
    if n != 1:
        fail("base airframe has no <airframe name=...> element")
    if ctrl == "own":
        return s    # the user's airframe as it is (AIRFRAME=path): the law at run time
    if ctrl in STOCK_CONTROLLERS:
        s = stock(s, ctrl)
    else:
        if not re.fullmatch(r"[a-z][a-z0-9_]*", ctrl):
            fail("controller '%s' is neither a law name nor int_quat/indi_simple" % ctrl)
        s, n = re.subn(r'<define name="LAW" value="[^"]*"', '<define name="LAW" value="SMC_LAW_%s"' % ctrl.upper(), s)
        if n != 1:
            fail("base airframe has %d LAW defines, expected 1" % n)
    if wind > 0:
        s = s.replace('<define name="JSBSIM_MODEL"', '<define name="WIND_SPEED" value="%g"/>\n'
                      '    <define name="WIND_DIR" value="4.712389"/>\n    <define name="JSBSIM_MODEL"' % wind, 1)
    return s


def main(argv):
    if len(argv) < 4:
        fail("usage: nps_variants.py BASE_AIRFRAME OUT_DIR NAME:CONTROLLER:WIND ...")
    base = open(argv[1]).read()
    os.makedirs(argv[2], exist_ok=True)
    for spec in argv[3:]:
        try:
            name, ctrl, wind = spec.split(":")
            wind = float(wind)
        except ValueError:
            fail("bad variant '%s' (NAME:CONTROLLER:WIND)" % spec)
        with open(os.path.join(argv[2], name + ".xml"), "w") as f:
            f.write(variant(base, name, ctrl, wind))


if __name__ == "__main__":
    main(sys.argv)
