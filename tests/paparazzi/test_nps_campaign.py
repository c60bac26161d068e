#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""pprz_nps_campaign: the NPS campaign's draws, JSBSim model variants and report.

    test_nps_campaign.py REPO

No simulator needed: the draws are a function of (seed, run) only, within
their ranges and within the rotors' authority (the hover solved by numpy); the model variant of simple_ardrone2.xml (a copy of its
mass_balance and one rotor written here, the structure Paparazzi's has)
carries the draw's CG, mass, inertia, rotor efficiencies and the motor lag,
and parses as XML; the report's statistics equal numpy's computed
independently on synthetic rows, crashed flights are counted and left out,
and the paired differences are per run; a record cut short by a killed
simulator (inside its last line) is measured as a crashed flight saying
where it ends, never an exception.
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
import nps_fixture  # noqa: E402
import nps_campaign_report as rep  # noqa: E402
import nps_authority as auth  # noqa: E402

FAILS = []

def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        FAILS.append(what)

def test_draws():
    a, b = c.draw(7, 3), c.draw(7, 3)
    check(a == b, "a run's draw depends on (seed, run) only")
    check(c.draw(7, 4) != a and c.draw(8, 3) != a, "another run or seed draws differently")
    ds = [c.draw(1, r) for r in range(300)]
    check(all(abs(math.hypot(d["cg_x_m"], d["cg_y_m"]) - d["cg_m"]) < 1e-12 for d in ds),
          "CG offset components of its length")
    check(all(0.92 <= e <= 1.0 for d in ds for e in d["eff"]), "rotor efficiencies in [0.92, 1]")
    losses = [d for d in ds if d["loss"]]
    check(0.2 < len(losses) / len(ds) < 0.4, "about 30 %% of the runs lose a rotor (%d/300)" % len(losses))
    check(all(0.7 <= d["loss"]["eff"] <= 0.85 or (d["loss_bounded"] and d["loss"]["eff"] > 0.7) for d in losses),
          "a loss keeps U(0.70, 0.85) of the rotor's efficiency, or is reduced to stay hoverable")
    us = [max(hover_numpy(d)) for d in ds]
    check(all(u <= auth.HOVER_U_MAX + 1e-9 for u in us),
          "every draw hovers (trimmed, after any loss) with every rotor at most %.2f of full command (numpy solve)"
          % auth.HOVER_U_MAX)
    check(max(us) > auth.HOVER_U_MAX - 0.01, "and some draws come within 1 %% of that bound (max %.4f)" % max(us))
    check(all(abs(u - d["hover_u_max"]) < 1e-9 for u, d in zip(us, ds)), "the recorded hover_u_max is numpy's")
    check(all(abs(d["cg_authority_frac"] - d["cg_m"] / d["cg_limit_m"]) < 1e-12 and d["cg_authority_frac"] < 1
              for d in ds), "CG offset recorded as a fraction (< 1) of the draw's limit at full command")
    d0 = {"cg_x_m": 0.0, "cg_y_m": 0.0, "mass_scale": 1.0, "eff": [1.0] * 4, "loss": None}
    check(abs(max(hover_numpy(d0)) - 0.4 * 9.81 / 4 / auth.T_MAX_N) < 1e-12, "nominal hover: m g / 4 per rotor")
    # the nominal limits: on a body axis 2 rotors share the load, on a diagonal one rotor carries it
    a = 4.87 * 0.0254
    h = 4 * auth.T_MAX_N / (0.4 * 9.81) - 1
    check(abs(auth.cg_limit(0.0, 0.4, [1.0] * 4) - a * h) < 1e-12
          and abs(auth.cg_limit(math.pi / 4, 0.4, [1.0] * 4) - a * h / math.sqrt(2)) < 1e-12,
          "nominal CG limit %.2f cm on an axis, %.2f cm on a diagonal" % (100 * a * h, 100 * a * h / math.sqrt(2)))
    check(all(d["hard"] == (d["hover_u_max"] > c.HARD_HOVER_U or d["loss"] is not None) for d in ds),
          "hard = the most loaded rotor over %.2f at hover, or a rotor loss" % c.HARD_HOVER_U)

def hover_numpy(d):
    """Rotor commands at trimmed hover, solved from the 4 equations (lift, 2 moments, yaw) by numpy."""
    x = np.array([-1.0, 1.0, 1.0, -1.0]) * 4.87 * 0.0254   # ne se sw nw, structural frame
    y = np.array([1.0, 1.0, -1.0, -1.0]) * 4.87 * 0.0254
    A = np.array([np.ones(4), x - d["cg_x_m"], y - d["cg_y_m"], [1.0, -1.0, 1.0, -1.0]])
    w = 0.4 * d["mass_scale"] * 9.81
    f = np.linalg.solve(A, [w, 0.0, 0.0, 0.0])
    eff = list(d["eff"])
    if d["loss"]:
        eff[d["loss"]["rotor"]] *= d["loss"]["eff"]
    return f / (np.array(eff) * 0.35 * 4.4482216152605)

def test_model():
    d = c.draw(1, next(r for r in range(100) if c.draw(1, r)["loss"]))
    s = c.model_variant(nps_fixture.mini_model(c.ROTORS), d)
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
    # two shards at once over [0, 100] and [50, 120], a third invocation later over [200, 230]
    w = rep.flying_wall([{"t_start": 0, "t_end": 100, "wall_s": 100}, {"t_start": 50, "t_end": 120, "wall_s": 70},
                         {"t_start": 200, "t_end": 230, "wall_s": 30}])
    check(w == 150.0, "overlapping invocations count once in the flying wall time (150 s, got %s)" % w)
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
    lo, hi = p["all"]["p95_ratio_ci95"]
    check(lo <= p["all"]["p95_ratio"] <= hi and lo < hi, "the p95 ratio's paired interval brackets it (%s, %s)" % (lo, hi))
    # a law at exactly half the reference on every run: p95(a) / p95(b) is 0.5 in every resample
    b = g.uniform(0.1, 1.0, 30)
    half = rep.p95_ratio_ci(0.5 * b, b)
    check(abs(half[0] - 0.5) < 1e-9 and abs(half[1] - 0.5) < 1e-9, "p95 ratio interval of a = b / 2 is [0.5, 0.5]: %s" % half)
    check(rep.p95_ratio_ci(b, np.zeros(30)) is None, "no ratio interval against a zero reference p95")
    import paired_stats
    d = 1.5 * (hold_a[keep] - hold_b[keep])
    _, lo, hi = paired_stats.bootstrap(d, "median")
    check(p["all"]["ci95"] == [round(lo, 4), round(hi, 4)], "the median's interval is paired_stats.bootstrap's")

    # an invocation killed before its timing line: its rows give its flights and its interval;
    # rows of a controller not asked for are left out and counted; the estimator's part
    est = g.uniform(0.02, 0.2, 20)
    rows = [dict(row(r, "ismc", 0.1, 1.0, hard=r < 10), invocation=1000.0, t_done=1000.0 + 9.0 * (r + 1),
                 rms_hold_deg_esterr=est[r], max_after_1s_deg_esterr=5 * est[r]) for r in range(20)]
    rows += [dict(row(r, "indi_simple_tuned", 0.2, 2.0, hard=r < 10), invocation=1000.0, t_done=1000.0 + 9.0 * (r + 1) + 4.5,
                  rms_hold_deg_esterr=est[r], max_after_1s_deg_esterr=5 * est[r]) for r in range(20)]
    rows += [row(r, "int_quat_i", 1.0, 5.0) for r in range(3)]
    with tempfile.TemporaryDirectory() as out:
        with open(os.path.join(out, "rows.jsonl"), "w") as f:
            f.write("".join(json.dumps(r) + "\n" for r in rows))
        a = types.SimpleNamespace(out=out, controllers=["ismc", "indi_simple_tuned"], reference="indi_simple_tuned")
        rep.report(a)
        s = json.load(open(os.path.join(out, "summary.json")))
        md = open(os.path.join(out, "summary.md")).read()
    # 43 flights from 1000 s to 1184.5 s (the int_quat_i rows carry no invocation: untimed)
    check(s["timing"]["killed_invocations"] == 1 and s["timing"]["flights_timed"] == 40
          and s["flights_per_hour"] == round(40 / 184.5 * 3600.0, 1),
          "a killed invocation is timed from its rows: 40 flights in 184.5 s (%s per hour)" % s["flights_per_hour"])
    check(list(s["controllers"]) == ["ismc", "indi_simple_tuned"] and s["left_out"] == {"int_quat_i": 3}
          and "int_quat_i 3" in md, "rows of a controller not asked for are left out of the report, and counted")
    e = s["estimator_part"]["ismc"]
    check(abs(e["hold_deg"]["hard"]["p95"] - round(float(np.percentile(est[:10], 95)), 4)) < 1e-9
          and abs(e["max_after_1s_deg"]["all"]["median"] - round(float(np.median(5 * est)), 4)) < 1e-9
          and e["hold_deg"]["hard"]["n"] == 10, "the estimator's part: p95 and median of the rows' values (numpy)")
    bd = s["estimator_bound"]["max_after_1s_deg"]
    want = float(np.percentile(5 * est[:10], 95)) > 0.5 * 2.0 * 1.2
    check(bd["half_reference_hard"] == 1.2 and bd["estimator_alone_exceeds_half"] == want,
          "the estimator bound: half the reference's true p95 on the hard runs (1.2 deg) against the estimator's part")
    check(s["truth_over_estimate"]["ismc"]["hold_median"] == 1.5, "truth / estimate of the hold median (1.5 by construction)")

def test_tuned():
    laws = {"smc": 0, "smc_dob": 6}
    with tempfile.TemporaryDirectory() as tmp:
        f = os.path.join(tmp, "tuned.json")
        with open(f, "w") as fh:
            json.dump({"smc_dob": {"variable": "SMC_NPS_SET", "settings": "lambda_phi=7,mu_phi=9"},
                       "indi_simple": {"variable": "SMC_NPS_INDI", "settings": "kp_p=200"}}, fh)
        check(c.controller_settings("smc_dob", laws, f) == {"SMC_NPS_SET": "law=6"}, "a law flies by its number")
        check(c.controller_settings("smc_dob_tuned", laws, f) == {"SMC_NPS_SET": "law=6,lambda_phi=7,mu_phi=9"},
              "NAME_tuned: the law, then its tuned settings")
        check(c.controller_settings("indi_simple_tuned", laws, f) == {"SMC_NPS_INDI": "kp_p=200"}
              and c.controller_settings("indi_simple", laws, f) == {}, "INDI tuned through SMC_NPS_INDI only")
        check(c.build_name("indi_simple_tuned") == c.build_name("indi_simple") == "smc_ardrone2_nps_indi_simple"
              and c.build_name("smc_dob_tuned") == "smc_ardrone2", "NAME_tuned flies NAME's build")
        try:
            c.controller_settings("smc_tuned", laws, f)
            check(False, "a controller without tuned gains is refused")
        except SystemExit as e:
            check("smc" in str(e) and f in str(e), "a controller without tuned gains is refused, naming it and the file")

def test_tune():
    import nps_tune as t
    rows = [{"rms_hold_deg_truth": 0.2, "max_after_1s_deg_truth": 1.0}, {"crashed": True},
            {"rms_hold_deg_truth": float("nan"), "max_after_1s_deg_truth": 1.0}]
    check(abs(t.objective(rows) - (1.2 + 2 * t.CRASH_DEG) / 3) < 1e-12,
          "tuner objective: mean of hold + max after 1 s, a crash or a missing metric counting %g" % t.CRASH_DEG)
    s = t.settings_string("smc_dob", [6, 8, 1, 30, 3, 4])
    check(s == "lambda_phi=6,lambda_theta=6,mu_phi=8,mu_theta=8,phi_bl=1,dob_L_phi=30,dob_L_theta=30,"
          "lambda_psi=3,mu_psi=4", "roll and pitch tied in the SMC knobs")
    check(all(len(t.KNOBS["indi_simple"][1]) >= len(k[1]) for k in t.KNOBS.values()),
          "INDI-simple, the reference, gets at least as many knobs as each SMC-family law")
    check(set(t.KNOBS) >= {"smc_dob", "ismc", "indi_simple"}, "smc_dob, ismc and indi_simple tunable")
    x = t.extra_vector("indi_simple", "kp_p=244,kp_q=244,kd_p=10,ctl_eff_p=0.0045")
    check(list(x) == [244, 10, 0.0045, 170, 14.3, 0.0048, 3.2, 3.2, 31.7, 31.7, 10.472],
          "--extra: the knobs it names, the others at their start values")
    check(set(t.KNOBS) >= {"smc_dob", "ismc", "indi_simple", "indi"}, "full INDI tunable too")
    # every setting a knob writes is one the build's C table of smc_nps_run.c takes:
    # INDI-simple's (the first smc_nps_indi_settings, #ifndef ..._INDI_FULL), full INDI's
    # (the second) or a routed define (smc_nps_indi_defines)
    import re
    src = open(os.path.join(REPO, "sw", "airborne", "modules", "stabilization", "smc_nps_run.c")).read()

    def names(start):
        body = src[start:]
        return re.findall(r'\{ "([a-z0-9_]+)",', body[:body.index("};")])
    starts = [m.start() for m in re.finditer(r"smc_nps_indi_settings\[\] = \{", src)]
    defines = names(src.index("smc_nps_indi_defines[] = {"))
    simple, full = names(starts[0]), names(starts[1])
    for ctrl, table in (("indi_simple", simple), ("indi", full)):
        used = [n for _, ns, _, _, _ in t.KNOBS[ctrl][1] for n in ns]
        missing = [n for n in used if n not in table and n not in defines]
        check(len(starts) == 2 and not missing, "%s's knobs are settings of its build's table (%d; missing %s)"
              % (ctrl, len(used), missing))
    check(src.index("#ifndef STABILIZATION_ATTITUDE_INDI_FULL\nstatic const struct smc_nps_indi_setting") < starts[0]
          < src.index("#else", starts[0]) < starts[1], "the first table is INDI-simple's, the second full INDI's")
    # yaw apart from roll/pitch wherever INDI-simple has a yaw knob of its own (ctl_eff_r, filt_cutoff_rdot, act_freq_r)
    tied = {n: ns for _, ns, _, _, _ in t.KNOBS["indi_simple"][1] for n in ns}
    check(all(len(tied[n]) == 1 for n in ("kp_r", "kd_r", "ctl_eff_r", "filt_cutoff_rdot", "act_freq_r"))
          and tied["kp_p"] == ("kp_p", "kp_q") and tied["act_freq_p"] == ("act_freq_p", "act_freq_q"),
          "INDI-simple: roll and pitch tied, yaw its own knobs")
    try:
        t.extra_vector("indi_simple", "kp_p=244,lambda_phi=3")
        check(False, "--extra with a knob of another controller is refused")
    except SystemExit as e:
        check("lambda_phi" in str(e) and "indi_simple" in str(e), "--extra with a foreign knob is refused, naming it")
    check(all(lo <= x0 <= hi for k in t.KNOBS.values() for _, _, x0, lo, hi in k[1]), "start values within the ranges")
    # the record: the best of the search's best and the extras, the search's own kept beside it
    a = types.SimpleNamespace(budget=36, popsize=6, train_seed=1001, train_runs=8, note="why",
                              extra=["kp_p=300", "kp_p=50"])
    xs, x1, x2 = (t.extra_vector("indi_simple", v) for v in ("kp_p=163", "kp_p=300", "kp_p=50"))
    r = t.record("indi_simple", a, (xs, 0.769, 37), 1.737, [(x1, 0.5834), (x2, 4.54)])
    check(r["settings"] == t.settings_string("indi_simple", x1) and r["objective"] == 0.5834
          and r["evaluations"] == 39 and r["search_best"] == {"settings": t.settings_string("indi_simple", xs),
                                                              "objective": 0.769, "evaluations": 37}
          and [(e["candidate"], e["objective"]) for e in r["extras"]] == [(37, 0.5834), (38, 4.54)]
          and r["note"] == "why" and r["command"].endswith(" --extra kp_p=300 --extra kp_p=50")
          and r["variable"] == "SMC_NPS_INDI", "an extra that beats the search is the tuned entry, the search's best kept")
    r = t.record("indi_simple", a, (xs, 0.769, 37), 1.737, [(x1, 0.769), (x2, 4.54)])
    check(r["settings"] == t.settings_string("indi_simple", xs) and r["objective"] == 0.769,
          "an extra that only ties the search's best does not replace it")
    a.extra, a.note = [], ""
    r = t.record("smc_dob", a, (np.array([6, 8, 1, 30, 3, 4]), 0.9, 37), 0.96, [])
    check("search_best" not in r and "extras" not in r and "note" not in r and r["evaluations"] == 37,
          "without extras the record is the search's best only")

def test_equivalent():
    # ismc inside its boundary layer: kp = lambda mu / PHI_BL (angle), INDI-simple's kp twice that
    # (it feeds the quaternion error sin(e/2)), kd = lambda + mu / PHI_BL; by hand:
    # lambda 5, mu 8, PHI_BL 2: kp 2 * 5 * 8 / 2 = 40, kd 5 + 4 = 9; yaw 2, 6: kp 2 * 2 * 6 / 2 = 12, kd 5;
    # incr_wn 62.83185 rad/s = 10 Hz; incr_act_tau 0.025 s = 40 rad/s
    e = dict(x.split("=") for x in c.indi_equivalent(
        "ismc", "law=7,lambda_phi=5,lambda_theta=5,mu_phi=8,mu_theta=8,phi_bl=2,lambda_psi=2,mu_psi=6,"
        "incr_wn=62.83185,incr_act_tau=0.025").split(","))
    e = {k: float(v) for k, v in e.items()}
    want = {"kp_p": 40, "kp_q": 40, "kd_p": 9, "kd_q": 9, "kp_r": 12, "kd_r": 5, "filt_cutoff": 10.0,
            "filt_cutoff_rdot": 10.0, "act_freq_p": 40, "act_freq_q": 40, "act_freq_r": 40,
            "ctl_eff_p": 0.0118, "ctl_eff_q": 0.0118, "ctl_eff_r": 0.0048}
    check(set(e) == set(want) and all(abs(e[k] - v) < 1e-4 * max(1.0, v) for k, v in want.items()),
          "INDI-simple gains equivalent to ismc's (kp twice lambda mu / PHI_BL, kd, filter in Hz, actuator)")
    laws = {"ismc": 7}
    with tempfile.TemporaryDirectory() as tmp:
        f = os.path.join(tmp, "tuned.json")
        with open(f, "w") as fh:
            json.dump({"ismc": {"variable": "SMC_NPS_SET", "settings": "lambda_phi=5,mu_phi=8"}}, fh)
        env = c.controller_settings("indi_simple_eq_ismc", laws, f)
        check(list(env) == ["SMC_NPS_INDI"] and "kp_p=80," in env["SMC_NPS_INDI"]
              and c.build_name("indi_simple_eq_ismc") == "smc_ardrone2_nps_indi_simple",
              "indi_simple_eq_ismc: INDI-simple's build with ismc's tuned gains (PHI_BL 1: kp 2 * 5 * 8)")
        # an equivalent beyond INDI-simple's setting range is flown at its bound, said once on stderr:
        # lambda 22.5, mu 17, PHI_BL 0.277: kp 2 * 22.5 * 17 / 0.277 = 2761.7 > 2500
        import contextlib
        import io
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            e2 = dict(x.split("=") for x in c.indi_equivalent(
                "ismc", "lambda_phi=22.5,mu_phi=17,phi_bl=0.277,lambda_psi=3,mu_psi=4").split(","))
            c.indi_equivalent("ismc", "lambda_phi=22.5,mu_phi=17,phi_bl=0.277,lambda_psi=3,mu_psi=4")
        check(float(e2["kp_p"]) == 2500.0 and abs(float(e2["kd_p"]) - (22.5 + 17 / 0.277)) < 1e-3
              and abs(float(e2["kp_r"]) - 2 * 3 * 4 / 0.277) < 1e-2
              and err.getvalue().count("kp_p = 2761.73") == 1 and "flown at 2500" in err.getvalue(),
              "an equivalent kp beyond INDI-simple's range (2761.7) is flown at 2500, said once: %r" % err.getvalue())
        import re
        src = open(os.path.join(REPO, "sw", "airborne", "modules", "stabilization", "smc_nps_run.c")).read()
        rng = {m.group(1): (float(m.group(2)), float(m.group(3))) for m in
               re.finditer(r'\{ "([a-z_]+)", ([0-9.e-]+)f, ([0-9.e-]+)f \}', src[:src.index("#else", src.index(
                   "smc_nps_indi_settings[] = {"))] + src[src.index("smc_nps_indi_defines[] = {"):])}
        check(all(rng.get(k) == v for k, v in c.INDI_SIMPLE_RANGES.items()),
              "the equivalent's ranges are those of smc_nps_run.c's INDI-simple tables")
        try:
            c.controller_settings("indi_simple_eq_ntsmc_dob", laws, f)
            check(False, "an equivalent of a law with no linear part is refused")
        except SystemExit as x:
            check("ntsmc_dob" in str(x), "an equivalent of a law with no linear part is refused, naming it")
    # smc_dob: the same linear part (kp 2 * 5 * 8 / 2 = 40, kd 5 + 8 / 2 = 9; yaw 2, 6: 12, 5) and a
    # filter whose low-frequency delay sqrt(2) / wn equals the observer's 1 / L + dob_tau:
    # L 50, tau 0.02: 1 / 50 + 0.02 = 0.04 s, wn = sqrt(2) / 0.04 = 35.3553 rad/s = 5.62698 Hz;
    # no rotor model in smc_dob, so no act_freq (INDI-simple's own stays)
    e = {k: float(v) for k, v in (x.split("=") for x in c.indi_equivalent(
        "smc_dob", "law=6,lambda_phi=5,lambda_theta=5,mu_phi=8,mu_theta=8,phi_bl=2,dob_L_phi=50,"
        "dob_L_theta=50,lambda_psi=2,mu_psi=6,dob_tau_phi=0.02").split(","))}
    want = {"kp_p": 40, "kp_q": 40, "kd_p": 9, "kd_q": 9, "kp_r": 12, "kd_r": 5, "filt_cutoff": 5.62698,
            "filt_cutoff_rdot": 5.62698, "ctl_eff_p": 0.0118, "ctl_eff_q": 0.0118, "ctl_eff_r": 0.0048}
    check(set(e) == set(want) and all(abs(e[k] - v) < 1e-4 * max(1.0, v) for k, v in want.items()),
          "INDI-simple gains equivalent to smc_dob's (ismc's kp, kd; the observer's delay as the filter's): %s" % e)
    e = {k: float(v) for k, v in (x.split("=") for x in c.indi_equivalent("smc_dob", "lambda_phi=5").split(","))}
    check(abs(e["filt_cutoff"] - math.sqrt(2) / (1 / 30.0 + 0.02) / (2 * math.pi)) < 1e-4,
          "smc_dob's equivalent without L: the observer's default L 30 and dob_tau 0.02 s")


def test_variants():
    sys.path.insert(0, os.path.join(REPO, "scripts"))
    import nps_variants as v
    base = open(os.path.join(REPO, "conf", "airframes", "smc_ardrone2.xml")).read()
    # INDI-simple's defines read at run time: index i of the variant = row i of the C table
    src = open(os.path.join(REPO, "sw", "airborne", "modules", "stabilization", "smc_nps_run.c")).read()
    table = src[src.index("smc_nps_indi_defines[] = {"):]
    names = [m for m in __import__("re").findall(r'\{ "([a-z_]+)",', table[:table.index("};")])]
    s = v.variant(base, "x", "indi_simple", 0)
    ok = True
    for define, name in (("FILT_CUTOFF", "filt_cutoff"), ("FILT_CUTOFF_RDOT", "filt_cutoff_rdot"),
                         ("ACT_FREQ_P", "act_freq_p"), ("ACT_FREQ_Q", "act_freq_q"), ("ACT_FREQ_R", "act_freq_r")):
        m = __import__("re").search(r'<define name="%s" value="[^"]*smc_nps_indi_define\((\d+), ' % define, s)
        ok = ok and m is not None and name in names and int(m.group(1)) == names.index(name)
    check(ok and len(names) == 6, "INDI-simple's FILT_CUTOFF, _RDOT, ACT_FREQ_P, _Q, _R read at run time, "
          "each by its row of smc_nps_run.c's table")
    sf = v.variant(base, "z", "indi", 0)
    ok = True
    for define, name in (("FILT_CUTOFF", "filt_cutoff"), ("ESTIMATION_FILT_CUTOFF", "estimation_filt_cutoff")):
        m = __import__("re").search(r'<define name="%s" value="[^"]*smc_nps_indi_define\((\d+), 3.2f\)' % define, sf)
        ok = ok and m is not None and int(m.group(1)) == names.index(name)
    check(ok and '<define name="ACT_FREQ" value="{31.7, 31.7, 31.7, 31.7}"/>' in sf,
          "full INDI's FILT_CUTOFF and ESTIMATION_FILT_CUTOFF read at run time by their rows; ACT_FREQ an array")
    ref = ['<define name="REF_%s_%s" value="%s"/>' % (k, ax, val) for k, val in (("ERR", "170.0"), ("RATE", "14.3"))
           for ax in "PQR"]
    vsrc = open(os.path.join(REPO, "scripts", "nps_variants.py")).read()
    check(all(s.count(x) == 1 and sf.count(x) == 1 for x in ref) and vsrc.count("\"170.0\"") == 1
          and vsrc.count("\"14.3\"") == 1, "both INDI variants: bebop2_indi's reference gains, written once in the script")
    check("FILT_CUTOFF_P" not in s, "FILT_CUTOFF_P stays undefined (defining it switches on a rate filter)")
    ET.fromstring(s)
    f = ET.fromstring(v.variant(base, "y", "indi", 0))
    mods = [m.get("type") for m in f.iter("module") if m.get("name") == "stabilization"]
    mix = [m for m in f.iter("module") if "motor_mixing" in (m.get("name") or "")]
    d = {e.get("name"): e.get("value") for sec in f.iter("section")
         if sec.get("name") == "STABILIZATION_ATTITUDE_INDI" for e in sec.iter("define")}
    # per rotor, x 1000 (INDI_G_SCALING): full command 1.5569 N over 9600 counts, arms
    # 4.87 in = 0.1237 m, Jxx 6.779e-3, Jzz 1.3558e-2 kg m^2, the yaw couple 0.1 m, mass 0.4 kg
    f1 = 1.5569 / 9600 * 1000
    row = lambda k: [float(x) for x in d[k].strip("{}").split(",")]  # noqa: E731
    g = {"G1_ROLL": [1, -1, -1, 1], "G1_PITCH": [1, 1, -1, -1]}
    close = all(abs(a - sg * f1 * 0.123698 / 6.779e-3) < 2e-3 for k, sgn in g.items() for a, sg in zip(row(k), sgn))
    close = close and all(abs(a - sg * f1 * 0.1 / 1.3558e-2) < 2e-3 for a, sg in zip(row("G1_YAW"), [-1, 1, -1, 1]))
    close = close and all(abs(a + f1 / 0.4) < 2e-3 for a in row("G1_THRUST"))
    check(mods == ["indi"] and not mix and close,
          "full INDI variant: stabilization indi, no mixer, effectiveness of the model per rotor")


def test_window():
    import nps_summary
    # 64 Hz: a take-off whose position hold asks for 6-8 deg (moving every tick) for 5 s,
    # then a constant 15 deg step at 8 s
    t = [i / 64.0 for i in range(64 * 20)]
    sp = [[math.radians(7.0 + math.sin(40 * x)), 0.0, 0.0] if 3.0 <= x < 8.0 else
          [math.radians(15.0) if x >= 8.0 else 0.0, 0.0, 0.0] for x in t]
    rows = {"t": t, "sp": sp}
    i = nps_summary.window_start(rows)
    check(i is not None and abs(t[i] - 8.0) < 1e-9, "the window starts at the held step (8 s), not the take-off's bank")
    check(nps_summary.window_start({"t": t[:64 * 8 + 32], "sp": sp[:64 * 8 + 32]}) is None,
          "a step held under 1 s is no window start")


def _write(path, text):
    with open(path, "w") as fh:
        fh.write(text)
    return path


def rec_line(t, roll_sp_deg, err_deg, alt=1.0):
    """One SMC_NPS_REC line of the record smc_nps_run writes (angles in rad)."""
    sp, e = math.radians(roll_sp_deg), math.radians(err_deg)
    v = "%.4f 1 0 %.6f,0,0 %.6f,0,0 %.6f,0,0 0,0,0 %.4f 0,0,0,0 0,0,0" % (t, sp, sp + e, sp + 2 * e, alt)
    return "%.4f 1 SMC_NPS_REC %s\n" % (t, v)


def test_cut_record():
    import nps_summary as ns
    # 64 Hz; level to 10 s, then a constant 10 deg roll step; estimate 0.1 deg and
    # truth 0.2 deg off the setpoint throughout, height 1 m
    lines = [rec_line(i / 64.0, 10.0 if i >= 640 else 0.0, 0.1) for i in range(64 * 60)]
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "r.data")

        def measure(text):
            with open(path, "w") as fh:
                fh.write(text)
            return ns.measure(ns.read_truth(path))

        whole = measure("".join(lines))
        # hold samples: roll 0.1 (estimate) or 0.2 deg (truth), pitch 0: RMS = err / sqrt(2)
        check(not whole["crashed"] and abs(whole["rms_hold_deg"] - 0.1 / math.sqrt(2)) < 2e-3
              and abs(whole["rms_hold_deg_truth"] - 0.2 / math.sqrt(2)) < 2e-3,
              "a whole record: not crashed, hold RMS 0.071 / 0.141 deg (%s / %s)"
              % (whole.get("rms_hold_deg"), whole.get("rms_hold_deg_truth")))
        # the simulator killed 30 s in: the record ends inside a line, cut at any character
        head = "".join(lines[:64 * 30])
        at_line = measure(head)
        ok, errors = True, []
        for k in range(len(lines[64 * 30])):
            try:
                r = measure(head + lines[64 * 30][:k])
            except Exception as ex:  # noqa: BLE001  (the defect: IndexError on a cut line)
                errors.append("%d: %r" % (k, ex))
                continue
            ok = ok and r == at_line
        check(not errors and ok, "a record cut inside its last line measures as if cut before it (%d of %d cuts raised%s)"
              % (len(errors), len(lines[64 * 30]), ": " + errors[0] if errors else ""))
        # the estimator's part: truth - estimate = err on roll (rec_line), 0 on pitch
        em = c.extra_metrics(ns.read_truth(_write(path, "".join(lines))))
        check(abs(em["rms_hold_deg_esterr"] - 0.1 / math.sqrt(2)) < 2e-3 and abs(em["max_after_1s_deg_esterr"] - 0.1) < 2e-3
              and abs(whole["rms_hold_deg_truth"] - whole["rms_hold_deg"] - em["rms_hold_deg_esterr"]) < 3e-3,
              "estimator's part: hold RMS 0.071, largest 0.1 deg; with aligned errors truth = estimate's + its (%s, %s)"
              % (em.get("rms_hold_deg_esterr"), em.get("max_after_1s_deg_esterr")))
        check(at_line["crashed"] and at_line["samples"] == 64 * 30
              and at_line.get("reason") == "log ends 20.0 s after the first step",
              "the cut record is a crashed flight saying where it ends (%s)" % at_line.get("reason"))
        early = measure("".join(lines[:64 * 5]) + lines[64 * 5][:20])
        check(early["crashed"] and early["reason"] == "no attitude step reached",
              "a record cut before the first step: crashed, no attitude step reached")
        none = measure(lines[0][:30])
        check(none["crashed"] and none["reason"] == "no data" and none["samples"] == 0,
              "a record holding only a cut first line: crashed, no data")
    # rows of unequal length (a reader that appended part of a cut line) are cut to the shortest
    t = [i / 64.0 for i in range(64 * 30)]
    sp = [[math.radians(10.0) if x >= 10.0 else 0.0, 0.0, 0.0] for x in t]
    rows = {"t": t, "sp": sp, "est": [list(s) for s in sp], "true": [list(s) for s in sp], "alt": [1.0] * (len(t) - 1)}
    try:
        r = ns.measure(rows)
        check(r["crashed"] and r["samples"] == len(t) - 1, "ragged rows: cut to the shortest list, crashed")
    except Exception as ex:  # noqa: BLE001
        check(False, "ragged rows: cut to the shortest list, crashed (raised %r)" % ex)

test_draws()
test_window()
test_cut_record()
test_tune()
test_tuned()
test_equivalent()
test_variants()
test_model()
test_report()
print("%d failure(s)" % len(FAILS))
sys.exit(1 if FAILS else 0)
