#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Tune a controller's run-time gains in NPS, the same way for every controller.

    nps_tune.py CONTROLLER OUT_DIR [--budget 36] [--popsize 6] [--train-seed 1001]
                [--train-runs 8] [--jobs J] [--tuned-file conf/nps_tuned.json]
                [--extra name=value,...] [--note TEXT]

CONTROLLER is smc_dob, ismc, indi_simple or indi (KNOBS, roll and pitch
tied: the model is symmetric; yaw apart): SMC_DOB's lambda, mu, PHI_BL,
observer gain L and the yaw lambda, mu (GCS settings); ISMC's lambda, mu,
PHI_BL, yaw lambda, mu and its increment's filter frequency incr_wn and
rotor model incr_act_tau (GCS settings); INDI-simple's attitude and rate
gains kp, kd and effectiveness ctl_eff on roll/pitch and on yaw and its
attitude yaw-rate bound (GCS settings), its filter cut-offs FILT_CUTOFF
(roll/pitch) and FILT_CUTOFF_RDOT (yaw) and actuator models ACT_FREQ_P/_Q
and ACT_FREQ_R (compile-time defines, read at run time by the NPS variant);
full INDI's kp, kd (GCS settings), factors of its effectiveness rows, its
filter cut-off FILT_CUTOFF and actuator model ACT_FREQ on roll/pitch and
yaw where it has them (SMC_NPS_INDI of the module smc_nps_run).
The procedure is the one of tools/smc_tune.py (docs/TUNING.md section 3)
reduced to NPS's cost: CMA-ES (the cmaes library) in log space around the
controller's untuned gains (sigma 0.3, i.e. x/1.35 .. x1.35 at one sigma,
bounded by the settings' ranges), population --popsize, --budget candidates
after the start point, every candidate flown on the same --train-runs draws
of the campaign's generator with seed --train-seed (never the campaign's
SEED: the report is on held-out draws). Objective per candidate: the mean
over the draws of the true hold error plus the true largest error after
1 s (deg, the goal's two metrics), a crashed flight counting CRASH_DEG.
Every evaluation is appended to OUT_DIR/history.jsonl (a second call with
the same options takes the candidates recorded there instead of flying them
again: the search is deterministic); --extra candidates (e.g. a previous
search's best; knobs it leaves out at their start values) are flown on the
same draws after the search; the best candidate
(the start point if none beats it) is written into --tuned-file under the
controller's name, where nps_campaign.py's CONTROLLER_tuned reads it. With
--extra the record also keeps the search's own best ("search_best") and each
extra candidate's objective ("extras"); --note is kept as "note".
Exit 0: written; 2: bad input.
"""
import argparse
import concurrent.futures
import json
import math
import os
import sys
import tempfile
import threading
import time
import types

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import nps_campaign as camp  # noqa: E402

CRASH_DEG = 30.0
SIGMA0 = 0.3
# controller: (run-time variable, [(knob, settings it writes, start value, min, max)])
KNOBS = {
    "smc_dob": ("SMC_NPS_SET", [
        ("lambda", ("lambda_phi", "lambda_theta"), 6.0, 0.1, 50.0),
        ("mu", ("mu_phi", "mu_theta"), 8.0, 0.1, 50.0),
        ("phi_bl", ("phi_bl",), 1.0, 0.01, 10.0),
        ("dob_L", ("dob_L_phi", "dob_L_theta"), 30.0, 0.5, 900.0),
        ("lambda_psi", ("lambda_psi",), 3.0, 0.1, 50.0),
        ("mu_psi", ("mu_psi",), 4.0, 0.1, 50.0)]),
    # the airframe's gains (smc_ardrone2.xml) and the increment's defaults (smc_params.def)
    "ismc": ("SMC_NPS_SET", [
        ("lambda", ("lambda_phi", "lambda_theta"), 6.0, 0.1, 50.0),
        ("mu", ("mu_phi", "mu_theta"), 8.0, 0.1, 50.0),
        ("phi_bl", ("phi_bl",), 1.0, 0.01, 10.0),
        ("lambda_psi", ("lambda_psi",), 3.0, 0.1, 50.0),
        ("mu_psi", ("mu_psi",), 4.0, 0.1, 50.0),
        ("incr_wn", ("incr_wn",), 50.265482, 6.0, 300.0),
        ("incr_act_tau", ("incr_act_tau",), 0.02, 0.002, 0.2)]),
    # the start: the INDI section of scripts/nps_variants.py (bebop2_indi's gains, the model's G1);
    # its filter cut-offs and actuator models are compile-time defines that the NPS variant
    # reads at run time (smc_nps_indi_define of the module smc_nps_run); every run-time knob
    # of Paparazzi's INDI-simple, roll and pitch tied (the model is symmetric), yaw its own:
    # its GCS gains and effectiveness, the cut-off of the rate and command filters of roll
    # and pitch (FILT_CUTOFF) and of yaw (FILT_CUTOFF_RDOT), the actuator model (ACT_FREQ_P,
    # _Q and _R) and the attitude loop's yaw-rate bound max_yaw_rate_attitude (rad/s,
    # SP_MAX_R = 600 deg/s); not g2 (0: the model has no rotor inertia), use_adaptive (a
    # switch, off as in bebop2_indi) nor max_rate and r_cutoff_hz (unused in attitude flight)
    "indi_simple": ("SMC_NPS_INDI", [
        ("kp", ("kp_p", "kp_q"), 170.0, 1.0, 2500.0),
        ("kd", ("kd_p", "kd_q"), 14.3, 0.1, 100.0),
        ("ctl_eff", ("ctl_eff_p", "ctl_eff_q"), 0.0118, 0.001, 10.0),
        ("kp_r", ("kp_r",), 170.0, 1.0, 2500.0),
        ("kd_r", ("kd_r",), 14.3, 0.1, 100.0),
        ("ctl_eff_r", ("ctl_eff_r",), 0.0048, 0.0001, 10.0),
        ("filt_cutoff", ("filt_cutoff",), 3.2, 0.5, 100.0),
        ("filt_cutoff_rdot", ("filt_cutoff_rdot",), 3.2, 0.5, 100.0),
        ("act_freq", ("act_freq_p", "act_freq_q"), 31.7, 1.0, 1000.0),
        ("act_freq_r", ("act_freq_r",), 31.7, 1.0, 1000.0),
        ("max_yaw_rate_attitude", ("max_yaw_rate_attitude",), 10.472, 0.5, 400.0)]),
    # Paparazzi's full INDI (stabilization_indi, WLS to the rotors), the start the INDI_FULL
    # section of scripts/nps_variants.py, its knobs those of INDI-simple: its GCS gains, its
    # effectiveness (factors of the rows G1_ROLL, G1_PITCH, G1_YAW: INDI-simple's ctl_eff),
    # the cut-off of its rate and command filters (FILT_CUTOFF, every axis: full INDI has no
    # yaw cut-off of its own) and its actuator model ACT_FREQ (every rotor the same); not
    # use_adaptive (a switch, off) with ESTIMATION_FILT_CUTOFF (used only by the adaptation)
    # nor lim_yaw_spec_moment (a yaw disturbance bound, unbounded by default)
    "indi": ("SMC_NPS_INDI", [
        ("kp", ("kp_p", "kp_q"), 170.0, 1.0, 2500.0),
        ("kd", ("kd_p", "kd_q"), 14.3, 0.1, 100.0),
        ("g1_scale", ("g1_scale_p", "g1_scale_q"), 1.0, 0.1, 10.0),
        ("kp_r", ("kp_r",), 170.0, 1.0, 2500.0),
        ("kd_r", ("kd_r",), 14.3, 0.1, 100.0),
        ("g1_scale_r", ("g1_scale_r",), 1.0, 0.1, 10.0),
        ("filt_cutoff", ("filt_cutoff",), 3.2, 0.5, 100.0),
        ("act_freq", ("act_freq",), 31.7, 1.0, 1000.0)]),
}


def settings_string(ctrl, x):
    """name=value,... of the knob values x."""
    return ",".join("%s=%.6g" % (n, v) for (_, names, _, _, _), v in zip(KNOBS[ctrl][1], x) for n in names)


def extra_vector(ctrl, settings):
    """The knob values of "name=value,..." (a knob's first setting name; absent: its start value)."""
    given = {}
    for item in settings.split(","):
        k, eq, v = item.partition("=")
        try:
            given[k.strip()] = float(v)
        except ValueError:
            sys.exit("nps_tune: --extra '%s': item '%s' is not name=number" % (settings, item))
    names = {n for _, ns, _, _, _ in KNOBS[ctrl][1] for n in ns}
    unknown = sorted(set(given) - names)
    if unknown:
        sys.exit("nps_tune: --extra '%s': %s not a knob of %s (%s)" % (settings, ", ".join(unknown), ctrl,
                                                                      ", ".join(sorted(names))))
    x = np.array([given.get(ns[0], x0) for _, ns, x0, _, _ in KNOBS[ctrl][1]])
    for (k, _, _, lo, hi), v in zip(KNOBS[ctrl][1], x):
        if not lo <= v <= hi:
            sys.exit("nps_tune: --extra '%s': %s = %g outside [%g, %g]" % (settings, k, v, lo, hi))
    return x


def objective(rows):
    """Mean over the training draws of true hold + true max after 1 s (deg); CRASH_DEG per crash."""
    v = []
    for r in rows:
        j = (r.get("rms_hold_deg_truth", math.nan) + r.get("max_after_1s_deg_truth", math.nan)
             if not r.get("crashed") else CRASH_DEG)
        v.append(j if math.isfinite(j) else CRASH_DEG)
    return float(np.mean(v))


def record(ctrl, a, search, start_j, extras):
    """The entry of --tuned-file: the best of the search's best search = (x, objective,
    evaluations) and the --extra candidates extras = [(x, objective)] (the search's on a tie),
    its objective, the start's, the command; with extras also the search's own best
    ("search_best") and every extra's candidate number, settings and objective ("extras")."""
    best_x, best_j, n = search
    rec = []
    for i, (x, j) in enumerate(extras):
        rec.append({"candidate": n + i, "settings": settings_string(ctrl, x), "objective": round(j, 4)})
        if j < best_j:
            best_x, best_j = x, j
    out = {"variable": KNOBS[ctrl][0], "settings": settings_string(ctrl, best_x), "objective": round(best_j, 4),
           "start_objective": round(start_j, 4), "evaluations": n + len(extras), "train_seed": a.train_seed,
           "train_runs": a.train_runs, "popsize": a.popsize,
           "command": "tools/ppz/nps_tune.py %s OUT --budget %d --popsize %d --train-seed %d --train-runs %d%s"
           % (ctrl, a.budget, a.popsize, a.train_seed, a.train_runs, "".join(" --extra %s" % e for e in a.extra))}
    if extras:
        out["search_best"] = {"settings": settings_string(ctrl, search[0]), "objective": round(search[1], 4),
                              "evaluations": n}
        out["extras"] = rec
    if getattr(a, "note", ""):
        out["note"] = a.note
    return out


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("controller", choices=sorted(KNOBS))
    ap.add_argument("out")
    ap.add_argument("--budget", type=int, default=36)
    ap.add_argument("--popsize", type=int, default=6)
    ap.add_argument("--train-seed", type=int, default=1001)
    ap.add_argument("--train-runs", type=int, default=8)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--tuned-file", default=camp.TUNED_FILE)
    ap.add_argument("--time-factor", type=float, default=100.0)
    ap.add_argument("--ivy-port", type=int, default=23500)
    ap.add_argument("--extra", action="append", default=[],
                    help="one more candidate name=value,... flown after the search on the same draws")
    ap.add_argument("--note", default="", help="a sentence kept in the record (where the --extra candidates come from)")
    a = ap.parse_args(argv[1:])
    if a.budget < 1 or a.popsize < 2 or a.train_runs < 1 or a.jobs < 1:
        sys.exit("nps_tune: --budget >= 1, --popsize >= 2, --train-runs >= 1, --jobs >= 1 (got %d, %d, %d, %d)"
                 % (a.budget, a.popsize, a.train_runs, a.jobs))
    import cmaes
    ctrl, (var, knobs) = a.controller, KNOBS[a.controller]
    ppz = os.environ.get("PAPARAZZI_HOME", "")
    sim = os.path.join(ppz, "var", "aircrafts", camp.build_name(ctrl), "nps", "simsitl")
    if not os.access(sim, os.X_OK):
        sys.exit("nps_tune: no NPS build %s (make nps-campaign CONTROLLERS=%s builds it)" % (sim, ctrl))
    fa = types.SimpleNamespace(out=os.path.abspath(a.out), ivy_port=a.ivy_port, time_factor=a.time_factor,
                               sim_seconds=60.0, wall_limit=300.0, keep_runs=0)
    os.makedirs(os.path.join(fa.out, "logs"), exist_ok=True)
    laws = camp.smc_laws()
    draws = [camp.draw(a.train_seed, r) for r in range(a.train_runs)]
    start = np.array([k[2] for k in knobs])
    lo = np.log(np.array([k[3] for k in knobs]) / start)
    hi = np.log(np.array([k[4] for k in knobs]) / start)
    lock, slots = threading.Lock(), list(range(a.jobs))
    # resumable: the search is deterministic (CMA-ES seed 0, the same draws), so a
    # candidate already in the history with the same settings is not flown again
    done = {}
    hpath = os.path.join(fa.out, "history.jsonl")
    if os.path.isfile(hpath):
        for line in open(hpath):
            try:
                h = json.loads(line)
                done[(h["candidate"], h["settings"])] = h["objective"]
            except (ValueError, KeyError):
                continue
    hist = open(hpath, "a")

    def fly(item):
        k, x, d = item
        with lock:
            slot = slots.pop()
        try:
            env = camp.controller_settings(ctrl, laws)
            s = settings_string(ctrl, x)
            env[var] = ",".join(v for v in (env.get(var), s) if v)
            return k, camp.fly_one(fa, ppz, laws, d, ctrl, slot, settings=env, label="%s_c%03d" % (ctrl, k))
        finally:
            with lock:
                slots.append(slot)

    def evaluate(cands, first):
        known = {i: done[(first + i, settings_string(ctrl, x))] for i, x in enumerate(cands)
                 if (first + i, settings_string(ctrl, x)) in done}
        items = [(first + i, x, d) for i, x in enumerate(cands) if i not in known for d in draws]
        res = {}
        with concurrent.futures.ThreadPoolExecutor(a.jobs) as ex:
            for k, row in ex.map(fly, items):
                res.setdefault(k, []).append(row)
        out = []
        for i, x in enumerate(cands):
            if i in known:
                print("nps_tune %s: candidate %d objective %.4f (recorded)" % (ctrl, first + i, known[i]), flush=True)
                out.append(known[i])
                continue
            j = objective(res[first + i])
            crashed = sum(1 for r in res[first + i] if r.get("crashed"))
            hist.write(json.dumps({"candidate": first + i, "settings": settings_string(ctrl, x), "objective": j,
                                   "crashed": crashed, "cpu_s": sum(r["cpu_s"] for r in res[first + i])}) + "\n")
            hist.flush()
            print("nps_tune %s: candidate %d objective %.4f (%d crashed) %s"
                  % (ctrl, first + i, j, crashed, settings_string(ctrl, x)), flush=True)
            out.append(j)
        return out

    t0 = time.time()
    best_x, best_j = start, evaluate([start], 0)[0]
    start_j, n = best_j, 1
    opt = cmaes.CMA(mean=np.zeros(len(knobs)), sigma=SIGMA0, bounds=np.array([lo, hi]).T, seed=0,
                    population_size=a.popsize)
    while n <= a.budget:
        zs = [opt.ask() for _ in range(opt.population_size)]
        js = evaluate([start * np.exp(z) for z in zs], n)
        n += len(zs)
        opt.tell(list(zip(zs, js)))
        for z, j in zip(zs, js):
            if j < best_j:
                best_x, best_j = start * np.exp(z), j
    # --extra: given candidates (a previous search's best) flown on the same draws, after the search
    extras = [extra_vector(ctrl, e) for e in a.extra]
    extra_j = evaluate(extras, n) if extras else []
    try:
        tuned = json.load(open(a.tuned_file))
    except (OSError, ValueError):
        tuned = {}
    tuned[ctrl] = record(ctrl, a, (best_x, best_j, n), start_j, list(zip(extras, extra_j)))
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(a.tuned_file)))
    with os.fdopen(fd, "w") as f:
        json.dump(tuned, f, indent=1, sort_keys=True)
        f.write("\n")
    os.replace(tmp, a.tuned_file)
    print("nps_tune %s: best objective %.4f (start %.4f) after %d candidates, %.0f s: %s"
          % (ctrl, tuned[ctrl]["objective"], start_j, tuned[ctrl]["evaluations"], time.time() - t0,
             tuned[ctrl]["settings"]), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
