#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""pprz_nps_campaign: the NPS campaign's draws, JSBSim model variants and report.

    test_nps_campaign.py REPO

No simulator needed: the draws are a function of (seed, run) only and within
their ranges; the model variant of simple_ardrone2.xml (a copy of its
mass_balance and one rotor written here, the structure Paparazzi's has)
carries the draw's CG, mass, inertia, rotor efficiencies and the motor lag,
and parses as XML; the report's statistics equal numpy's computed
independently on synthetic rows, crashed flights are counted and left out,
and the paired differences are per run.
"""
import json
import math
import os
import sys
import tempfile
import types
import xml.etree.ElementTree as ET

import numpy as np

REPO = sys.argv[1]
sys.path.insert(0, os.path.join(REPO, "tools", "ppz"))
import nps_campaign as c  # noqa: E402
import nps_campaign_report as rep  # noqa: E402

FAILS = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        FAILS.append(what)


ROTOR = """    <force name="{r}_motor" frame="BODY" unit="LBS">
      <function>
        <product>
          <property>fcs/{r}_motor</property>
          <value> 0.35 </value>
        </product>
      </function>
    </force>
"""


def mini_model():
    props = "".join("    <property>fcs/%s_motor</property>\n" % r for r in c.ROTORS)
    forces = "".join(ROTOR.format(r=r) * 3 for r in c.ROTORS)   # lift and two couples per rotor
    return ("<fdm_config>\n  <mass_balance>\n    <ixx unit=\"SLUG*FT2\"> 0.005 </ixx>\n"
            "    <iyy unit=\"SLUG*FT2\"> 0.005 </iyy>\n    <izz unit=\"SLUG*FT2\"> 0.010 </izz>\n"
            "    <emptywt unit=\"KG\"> 0.4 </emptywt>\n    <location name=\"CG\" unit=\"M\">\n"
            "      <x> 0 </x>\n      <y> 0 </y>\n      <z> 0 </z>\n    </location>\n  </mass_balance>\n"
            "  <external_reactions>\n" + props + forces + "  </external_reactions>\n"
            "  <flight_control name=\"FGFCS\"/>\n</fdm_config>\n")


def test_draws():
    a, b = c.draw(7, 3), c.draw(7, 3)
    check(a == b, "a run's draw depends on (seed, run) only")
    check(c.draw(7, 4) != a and c.draw(8, 3) != a, "another run or seed draws differently")
    ds = [c.draw(1, r) for r in range(300)]
    check(all(0.0 <= d["cg_m"] <= 0.055 and abs(math.hypot(d["cg_x_m"], d["cg_y_m"]) - d["cg_m"]) < 1e-12
              for d in ds), "CG offset within 0..5.5 cm, its components of that length")
    check(all(0.92 <= e <= 1.0 for d in ds for e in d["eff"]), "rotor efficiencies in [0.92, 1]")
    losses = [d for d in ds if d["loss"]]
    check(0.2 < len(losses) / len(ds) < 0.4, "about 30 %% of the runs lose a rotor (%d/300)" % len(losses))
    check(all(d["hard"] == (d["cg_m"] > c.HARD_CG_M or d["loss"] is not None) for d in ds),
          "hard = CG beyond 4.5 cm or a rotor loss")


def test_model():
    d = c.draw(1, next(r for r in range(100) if c.draw(1, r)["loss"]))
    s = c.model_variant(mini_model(), d)
    root = ET.fromstring(s)
    mb = root.find("mass_balance")
    check(abs(float(mb.find("ixx").text) - 0.005 * d["inertia_scale"][0]) < 1e-8, "ixx scaled")
    check(abs(float(mb.find("izz").text) - 0.010 * d["inertia_scale"][2]) < 1e-8, "izz scaled")
    check(abs(float(mb.find("emptywt").text) - 0.4 * d["mass_scale"]) < 1e-6, "mass scaled")
    cg = mb.find("location")
    check(abs(float(cg.find("y").text) - d["cg_y_m"]) < 1e-6 and abs(float(cg.find("x").text) - d["cg_x_m"]) < 1e-6,
          "CG moved by the draw")
    lags = root.findall("flight_control/channel/lag_filter")
    check(len(lags) == 4 and all(abs(float(l.find("c1").text) - 1.0 / d["motor_tau_s"]) < 1e-3 for l in lags),
          "one lag filter per rotor with c1 = 1/tau")
    loss = d["loss"]
    for i, r in enumerate(c.ROTORS):
        fs = [f for f in root.iter("force") if f.get("name") == "%s_motor" % r]
        prods = [f.find("function/product") for f in fs]
        ok = all(p.find("property").text == "fcs/%s_motor_lag" % r for p in prods)
        if loss and loss["rotor"] == i:
            vals = [[float(p.find("ifthen/gt/value").text)] + [float(v.text) for v in p.find("ifthen").findall("value")]
                    for p in prods]
            ok = ok and all(abs(v[0] - loss["t_s"]) < 1e-3 and abs(v[1] - d["eff"][i] * loss["eff"]) < 1e-5
                            and abs(v[2] - d["eff"][i]) < 1e-5 for v in vals)
        else:
            ok = ok and all(abs(float(p.findall("value")[1].text) - d["eff"][i]) < 1e-5 for p in prods)
        check(ok and len(fs) == 3, "rotor %s: its 3 forces on the lagged command x efficiency%s"
              % (r, " (loss at %.1f s)" % loss["t_s"] if loss and loss["rotor"] == i else ""))


def row(run, ctrl, hold, mx, crashed=False, hard=False):
    return {"run": run, "controller": ctrl, "crashed": crashed, "wall_s": 5.0, "cpu_s": 4.0,
            "draw": {"hard": hard, "cg_m": 0.05 if hard else 0.01},
            "rms_deg": hold * 2, "rms_deg_truth": hold * 3, "rms_hold_deg": hold, "rms_hold_deg_truth": hold * 1.5,
            "max_after_1s_deg": mx, "max_after_1s_deg_truth": mx * 1.2}


def test_report():
    g = np.random.default_rng(3)
    hold_a, hold_b = g.uniform(0.1, 1.0, 40), g.uniform(0.1, 1.0, 40)
    rows = [row(r, "smc_dob", hold_a[r], 2 * hold_a[r], hard=r % 4 == 0) for r in range(40)]
    rows += [row(r, "indi_simple", hold_b[r], 2 * hold_b[r], crashed=(r == 5), hard=r % 4 == 0) for r in range(40)]
    with tempfile.TemporaryDirectory() as out:
        with open(os.path.join(out, "rows.jsonl"), "w") as f:
            f.write("".join(json.dumps(r) + "\n" for r in rows) + '{"cut": \n')
        with open(os.path.join(out, "timing.json"), "w") as f:
            f.write(json.dumps({"flights": 80, "wall_s": 144.0}) + "\n")
        a = types.SimpleNamespace(out=out, controllers=["smc_dob", "indi_simple"], reference="indi_simple")
        rep.report(a)
        s = json.load(open(os.path.join(out, "summary.json")))
    check(s["flights_per_hour"] == 2000.0, "flights per hour = 80 flights / 144 s")
    sd, si = s["controllers"]["smc_dob"], s["controllers"]["indi_simple"]
    check(sd["flights"] == 40 and sd["crashed"] == 0 and si["crashed"] == 1 and si["crashed_runs"] == [5],
          "flights and crashes counted per controller (a cut line ignored)")
    check(abs(sd["hold_deg"]["p95"] - round(float(np.percentile(hold_a, 95)), 4)) < 1e-9
          and abs(sd["hold_deg_truth"]["median"] - round(float(np.median(hold_a * 1.5)), 4)) < 1e-9,
          "median and p95 equal numpy's, on the estimate and the truth")
    keep = [r for r in range(40) if r != 5]
    check(abs(si["hold_deg"]["median"] - round(float(np.median(hold_b[keep])), 4)) < 1e-9,
          "a crashed flight is left out of the statistics")
    p = s["paired"]["smc_dob"]["hold_deg_truth"]
    diff = 1.5 * (hold_a[keep] - hold_b[keep])
    check(p["all"]["n"] == 39 and abs(p["all"]["median_diff"] - round(float(np.median(diff)), 4)) < 1e-9,
          "paired median difference over the runs both flew")
    check(p["all"]["ci95"][0] <= p["all"]["median_diff"] <= p["all"]["ci95"][1], "bootstrap interval brackets it")
    check(p["hard"]["n"] == 10, "hard subset: the 10 hard runs")


test_draws()
test_model()
test_report()
print("%d failure(s)" % len(FAILS))
sys.exit(1 if FAILS else 0)
