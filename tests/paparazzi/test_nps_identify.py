#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""pprz_nps_identify: the pieces of make nps-identify that need no simulator.

    test_nps_identify.py REPO

The vehicle's home (scripts/nps_ident_variants.py home) carries the lag and
the CG offset into the JSBSim model, and its truth.json has the inertias in
kg m^2 and the hover torque of the CG offset, checked against the torque of
four equal rotor thrusts about the moved CG computed here (r x F); the
"design" airframe replaces the base's defines and adds the missing ones to
STABILIZATION_SMC, and the result parses; tools/nps_identify_report.py
gives the ratios of the step metrics and refuses a missing input (exit 2).
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import numpy as np

REPO = sys.argv[1]
sys.path.insert(0, os.path.join(REPO, "tests", "paparazzi"))
sys.path.insert(0, os.path.join(REPO, "scripts"))
import nps_ident_variants as v  # noqa: E402
sys.path.insert(0, os.path.join(REPO, "tools", "ppz"))
import nps_campaign  # noqa: E402
import nps_fixture  # noqa: E402

FAILS = []
PY = sys.executable

def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        FAILS.append(what)

def test_home():
    with tempfile.TemporaryDirectory() as tmp:
        ppz = os.path.join(tmp, "ppz")
        ac = os.path.join(ppz, "conf", "simulator", "jsbsim", "aircraft")
        os.makedirs(ac)
        with open(os.path.join(ac, "simple_ardrone2.xml"), "w") as f:
            f.write(nps_fixture.mini_model(nps_campaign.ROTORS))
        os.makedirs(os.path.join(ppz, "var"))
        home, tj = os.path.join(tmp, "home"), os.path.join(tmp, "truth.json")
        p = subprocess.run([PY, os.path.join(REPO, "scripts", "nps_ident_variants.py"), "home", ppz, home,
                            "0.025", "0.02", "-0.01", tj], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True)
        check(p.returncode == 0, "home written (%s)" % p.stderr.strip())
        root = ET.parse(os.path.join(home, "conf", "simulator", "jsbsim", "aircraft", "simple_ardrone2.xml")).getroot()
        lags = root.findall("flight_control/channel/lag_filter")
        check(len(lags) == 4 and all(abs(float(l.find("c1").text) - 40.0) < 1e-3 for l in lags),
              "a 25 ms lag on every rotor (c1 = 40 1/s)")
        cg = root.find("mass_balance/location")
        check(abs(float(cg.find("x").text) + 0.02) < 1e-9 and abs(float(cg.find("y").text) + 0.01) < 1e-9,
              "CG 2 cm forward = JSBSim x -0.02 (x aft), y -0.01")
        check(os.path.islink(os.path.join(home, "var")), "the home links the builds (var)")
        t = json.load(open(tj))
        check(abs(t["Jxx"]["value"] - 0.005 * 0.3048 ** 2 * 14.5939029) < 1e-9
              and abs(t["Jzz"]["value"] - 0.010 * 0.3048 ** 2 * 14.5939029) < 1e-9,
              "inertias in kg m^2 (slug ft^2 = 14.5939 kg x 0.3048^2 m^2)")
        # equal thrusts m g / 4 at the rotors (+-4.87 in), about the moved CG
        # (body x forward, y right, z down; force (0, 0, -T))
        m, g, a = 0.4, 9.81, 4.87 * 0.0254
        cgb = np.array([0.02, -0.01, 0.0])
        tau = sum(np.cross(np.array([sx * a, sy * a, 0.0]) - cgb, [0.0, 0.0, -m * g / 4])
                  for sx in (1, -1) for sy in (1, -1))
        check(abs(t["d_x"]["value"] - tau[0]) < 1e-9 and abs(t["d_y"]["value"] - tau[1]) < 1e-9
              and t["d_z"]["value"] == 0.0, "hover torque of the CG offset = r x F (%.4g, %.4g N m)" % tuple(tau[:2]))
        check(t["motor_tau"]["value"] == 0.025 and t["c"]["value"] == 0.0 and t["mass"] == 0.4,
              "motor_tau, c = 0 and the mass of the model")
        p = subprocess.run([PY, os.path.join(REPO, "scripts", "nps_ident_variants.py"), "home", ppz, home,
                            "0.025", "0.2", "0", tj], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True)
        check(p.returncode != 0 and "beyond 0.05 m" in p.stderr, "a CG offset of 20 cm refused: %s" % p.stderr.strip())

def test_design():
    base = open(os.path.join(REPO, "conf", "airframes", "smc_ardrone2.xml")).read()
    with tempfile.TemporaryDirectory() as tmp:
        blk = os.path.join(tmp, "b.xml")
        with open(blk, "w") as f:
            f.write('  <section name="STABILIZATION_SMC" prefix="STABILIZATION_SMC_">\n'
                    '    <define name="MU_PHI" value="2.5"/>\n    <define name="DOB_L_PHI" value="14.9"/>\n'
                    '    <define name="JXX" value="0.0068"/>\n  </section>\n')
        s = v.variant(base, "x", "design", blk)
    root = ET.fromstring(s)
    sec = [e for e in root.iter("section") if e.get("name") == "STABILIZATION_SMC"][0]
    d = {e.get("name"): e.get("value") for e in sec.findall("define")}
    check(d["MU_PHI"] == "2.5" and d["JXX"] == "0.0068", "existing defines replaced")
    check(d.get("DOB_L_PHI") == "14.9", "a define the base lacks is added to STABILIZATION_SMC")
    check(d["MU_THETA"] == "8.0", "the others kept")
    check(sum(1 for e in root.iter("section") if e.get("name") == "STABILIZATION_SMC") == 1, "one section")
    p = subprocess.run([PY, os.path.join(REPO, "scripts", "nps_ident_variants.py"),
                        os.path.join(REPO, "conf", "airframes", "smc_ardrone2.xml"), tempfile.gettempdir(), "x:wrong:abc"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    check(p.returncode != 0 and "x:wrong:abc" in p.stderr and "NPS_IDENT_WRONG" in p.stderr,
          "a scale that is not a number refused, naming it: %s" % p.stderr.strip())

def test_report():
    with tempfile.TemporaryDirectory() as out:
        ent = lambda x: {"value": x, "stderr": 0.0}
        keys = ("Jxx", "Jyy", "Jzz", "motor_tau", "c", "d_x", "d_y", "d_z")
        json.dump({k: ent(1.0) for k in keys}, open(os.path.join(out, "truth.json"), "w"))
        json.dump(dict({k: ent(1.0) for k in keys}, Jxx=ent(1.05)), open(os.path.join(out, "model.json"), "w"))
        fl = [{"law": "model", "rms_roll_deg": 2.2, "rms_pitch_deg": 1.0, "rms_roll_deg_truth": 2.0,
               "rms_pitch_deg_truth": 1.0, "max_err_deg_truth": 5.0},
              {"law": "true", "rms_roll_deg": 2.0, "rms_pitch_deg": 1.0, "rms_roll_deg_truth": 2.0,
               "rms_pitch_deg_truth": 1.0, "max_err_deg_truth": 5.0}]
        json.dump({"flights": fl}, open(os.path.join(out, "summary.json"), "w"))
        tool = os.path.join(REPO, "tools", "nps_identify_report.py")
        p = subprocess.run([PY, tool, out], stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
        check(p.returncode == 0 and "| Jxx | 1.05 | 0 | 1 | +5.0 % |" in p.stdout, "identified Jxx +5.0 %")
        check("| rms_roll_deg | 2.200 | 2.000 | 1.100 | yes |" in p.stdout
              and "| rms_roll_deg_truth | 2.000 | 2.000 | 1.000 | yes |" in p.stdout, "step ratios")
        os.remove(os.path.join(out, "summary.json"))
        p = subprocess.run([PY, tool, out], stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
        check(p.returncode == 2 and "summary.json" in p.stderr, "a missing summary refused: %s" % p.stderr.strip())

test_home()
test_design()
test_report()
print("%d failure(s)" % len(FAILS))
sys.exit(1 if FAILS else 0)
