#!/usr/bin/env python3
"""Randomized, paired NPS campaign of the free-flight airframe (make nps-campaign).

    nps_campaign.py fly    OUT_DIR --runs N --seed S --controllers "smc_dob indi_simple ..."
                           [--jobs J] [--shard K/M] [--time-factor F] [--sim-seconds T] [--nominal]
    nps_campaign.py report OUT_DIR [--controllers ...]

fly: for every run r of this shard (r % M == K), draws one set of
disturbances from (S, r) (the same draw for every controller: a paired
campaign), writes the JSBSim model variant of simple_ardrone2.xml into a
per-run Paparazzi home of symbolic links (JSBSim reads the model at run time,
so no firmware is rebuilt), and flies every controller on it with one build
per controller: the SMC-family laws all on smc_ardrone2's simsitl (the law
chosen at run time, SMC_NPS_SET of the module smc_nps_run), each stock
controller on its own variant. Each flight is recorded by the simulator itself
(SMC_NPS_RECORD), stamped with the simulated clock and on its own Ivy bus,
so J flights run at once and the record does not depend on the time factor.
A row per flight (draw, metrics on the estimate and on the JSBSim truth,
wall and CPU seconds) is appended to OUT_DIR/rows[.K].jsonl as soon as it
is flown; a second call skips the flights already there (resumable).

report: merges every OUT_DIR/rows*.jsonl into OUT_DIR/summary.json,
summary.md and the plots (attitude, dhat, rotor commands of the hardest run),
of the controllers given by --controllers (default: every controller of the rows).
"""
import argparse
import concurrent.futures
import glob
import json
import math
import os
import re
import shutil
import subprocess
import sys
import threading
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import nps_authority as auth  # noqa: E402  (the rotor authority of a draw)
import nps_summary  # noqa: E402  (read_truth, measure: the same metrics as make nps-test)

MODEL = "simple_ardrone2"
STOCK = ("int_quat", "int_quat_i", "indi_simple", "indi")
LBF_PER_CMD = 0.35
HARD_HOVER_U = 0.8  # a run is hard when its most loaded rotor needs more than this at hover (or a rotor loss)


def smc_laws():
    """The SMC-family laws and their numbers: enum smc_law, the one registry."""
    path = os.path.join(SRC, "sw", "airborne", "modules", "stabilization", "smc_config.h")
    laws = {}
    for m in re.finditer(r"^\s*SMC_LAW_([A-Z0-9_]+)\s*=\s*(\d+)\s*,", open(path).read(), re.M):
        laws[m.group(1).lower()] = int(m.group(2))
    return laws


def draw(seed, run):
    """One run's disturbances, from (seed, run) only: every controller gets the same.

    The CG offset is a fraction U(0, 1) of the largest one the draw's rotors can
    hold at trimmed hover within nps_authority.HOVER_U_MAX (in the drawn direction,
    with the drawn mass and efficiencies, after any rotor loss); a loss that
    would leave the centred vehicle beyond that bound is reduced to it
    ("loss_bounded"). Each draw records its authority: the CG limit at full
    command, the fraction of it used and the hover command of the most loaded rotor.
    """
    g = np.random.default_rng([seed, run])
    d = {"run": run}
    frac, ang = float(g.uniform(0.0, 1.0)), float(g.uniform(0.0, 2.0 * math.pi))
    d["eff"] = [float(x) for x in g.uniform(0.92, 1.0, 4)]          # ne, se, sw, nw
    d["loss"] = None
    if g.uniform() < 0.3:   # a sudden loss of one rotor's effectiveness mid-flight
        d["loss"] = {"rotor": int(g.integers(0, 4)), "t_s": float(g.uniform(20.0, 45.0)),
                     "eff": float(g.uniform(0.7, 0.85))}
    d["mass_scale"] = float(g.uniform(0.95, 1.1))
    d["inertia_scale"] = [float(x) for x in g.uniform(0.8, 1.25, 3)]
    d["motor_tau_s"] = float(g.uniform(0.005, 0.04))
    d["wind"] = [float(g.uniform(0.0, 6.0)), float(g.uniform(0.0, 2.0 * math.pi)), int(g.integers(0, 4))]
    d["gust"] = [float(g.uniform(10.0, 50.0)), float(g.uniform(1.0, 4.0)), float(g.uniform(0.0, 4.0))]
    d["gyro_noise"] = float(g.uniform(0.002, 0.02))
    mass = auth.MASS_KG * d["mass_scale"]
    post = list(d["eff"])       # the efficiencies after the loss: the authority that remains
    if d["loss"] is not None:
        i = d["loss"]["rotor"]
        lo = auth.min_loss_eff(mass, d["eff"][i])
        d["loss_bounded"] = d["loss"]["eff"] < lo
        d["loss"]["eff"] = max(d["loss"]["eff"], lo)
        post[i] *= d["loss"]["eff"]
    cg = frac * auth.cg_limit(ang, mass, post, auth.HOVER_U_MAX)
    d["cg_x_m"], d["cg_y_m"], d["cg_m"] = cg * math.cos(ang), cg * math.sin(ang), cg
    d["cg_limit_m"] = auth.cg_limit(ang, mass, post, 1.0)
    d["cg_authority_frac"] = cg / d["cg_limit_m"]
    d["hover_u_max"] = max(auth.hover_commands(d["cg_x_m"], d["cg_y_m"], mass, post))
    d["hard"] = bool(d["hover_u_max"] > HARD_HOVER_U or d["loss"] is not None)
    return d


def nominal(run):
    """The undisturbed vehicle (--nominal): the model as it is, no wind, no gyro noise."""
    d = {"run": run, "cg_x_m": 0.0, "cg_y_m": 0.0, "cg_m": 0.0, "eff": [1.0] * 4, "loss": None, "mass_scale": 1.0,
         "inertia_scale": [1.0] * 3, "motor_tau_s": 0.005, "wind": [0.0, 0.0, 0], "gust": [0.0, 0.0, 0.0],
         "gyro_noise": 0.0}
    d["cg_limit_m"] = auth.cg_limit(0.0, auth.MASS_KG, d["eff"])
    d["cg_authority_frac"] = 0.0
    d["hover_u_max"] = max(auth.hover_commands(0.0, 0.0, auth.MASS_KG, d["eff"]))
    d["hard"] = False
    return d


ROTORS = ("ne", "se", "sw", "nw")


def rotor_factor(d, i):
    """JSBSim function factor of rotor i: its efficiency, dropped at the loss time."""
    e = d["eff"][i]
    loss = d["loss"]
    if loss is None or loss["rotor"] != i:
        return "<value>%.6f</value>" % e
    return ("<ifthen><gt><property>simulation/sim-time-sec</property><value>%.3f</value></gt>"
            "<value>%.6f</value><value>%.6f</value></ifthen>" % (loss["t_s"], e * loss["eff"], e))


def model_variant(base, d):
    """The JSBSim model with the run's CG, mass, inertia, rotor efficiency and motor lag."""
    s = base
    for k, ax in enumerate(("ixx", "iyy", "izz")):
        s, n = re.subn(r"(<%s unit=\"SLUG\*FT2\">)\s*([0-9.eE+-]+)\s*(</%s>)" % (ax, ax),
                       lambda m: "%s %.6g %s" % (m.group(1), float(m.group(2)) * d["inertia_scale"][k], m.group(3)), s)
        assert n == 1, ax
    s, n = re.subn(r"(<emptywt unit=\"KG\">)\s*([0-9.eE+-]+)\s*(</emptywt>)",
                   lambda m: "%s %.6g %s" % (m.group(1), float(m.group(2)) * d["mass_scale"], m.group(3)), s)
    assert n == 1
    s, n = re.subn(r"(<location name=\"CG\" unit=\"M\">\s*<x>)[^<]*(</x>\s*<y>)[^<]*(</y>)",
                   lambda m: "%s %.6f %s %.6f %s" % (m.group(1), d["cg_x_m"], m.group(2), d["cg_y_m"], m.group(3)), s)
    assert n == 1
    for i, r in enumerate(ROTORS):
        # every force of rotor r (lift and yaw couple) takes the lagged command times its efficiency
        s, n = re.subn(r"<property>fcs/%s_motor</property>(\s*)<value> 0.35 </value>" % r,
                       lambda m, i=i, r=r: "<property>fcs/%s_motor_lag</property>%s<value> %g </value>%s%s" % (
                           r, m.group(1), LBF_PER_CMD, m.group(1), rotor_factor(d, i)), s)
        assert n == 3, (r, n)
        s = s.replace("<property>fcs/%s_motor</property>\n" % r,
                      "<property>fcs/%s_motor</property>\n    <property>fcs/%s_motor_lag</property>\n" % (r, r), 1)
    lags = "".join('      <lag_filter name="%s_lag"><input>fcs/%s_motor</input><c1>%.4f</c1>'
                   '<output>fcs/%s_motor_lag</output></lag_filter>\n' % (r, r, 1.0 / d["motor_tau_s"], r)
                   for r in ROTORS)
    fcs = '<flight_control name="FGFCS">\n    <channel name="motors">\n%s    </channel>\n  </flight_control>' % lags
    s, n = re.subn(r'<flight_control name="FGFCS"\s*/>', fcs, s)
    assert n == 1
    return s


def link_tree(src, dst, keep):
    """dst mirrors src with symbolic links, except the entry named keep (a real directory)."""
    os.makedirs(dst, exist_ok=True)
    for e in os.listdir(src):
        if e != keep:
            symlink(os.path.join(src, e), os.path.join(dst, e))
    os.makedirs(os.path.join(dst, keep), exist_ok=True)
    return os.path.join(dst, keep)


def symlink(src, dst):
    """dst -> src, unless dst is there (another process of the campaign made it)."""
    try:
        os.symlink(src, dst)
    except FileExistsError:
        pass


HOME_LOCK = threading.Lock()


def run_home(ppz, work, d):
    """A Paparazzi home for run d: links to ppz, with the run's JSBSim model."""
    home = os.path.join(work, "home%04d" % d["run"])
    acdir = os.path.join(ppz, "conf", "simulator", "jsbsim", "aircraft")
    with HOME_LOCK:   # the controllers of one run share its home
        return make_home(ppz, home, acdir, d)


def make_home(ppz, home, acdir, d):
    if not os.path.isfile(os.path.join(home, ".ready")):
        conf = link_tree(ppz, home, "conf")
        sim = link_tree(os.path.join(ppz, "conf"), conf, "simulator")
        jsb = link_tree(os.path.join(ppz, "conf", "simulator"), sim, "jsbsim")
        ac = link_tree(os.path.join(ppz, "conf", "simulator", "jsbsim"), jsb, "aircraft")
        for e in os.listdir(acdir):
            if e != MODEL + ".xml":
                symlink(os.path.join(acdir, e), os.path.join(ac, e))
        # written whole then renamed: a process flying the same run beside this one
        # (a second invocation on the same OUT_DIR) never reads half a model
        tmp = os.path.join(ac, "%s.xml.%d" % (MODEL, os.getpid()))
        with open(tmp, "w") as f:
            f.write(model_variant(open(os.path.join(acdir, MODEL + ".xml")).read(), d))
        os.replace(tmp, os.path.join(ac, MODEL + ".xml"))
        open(os.path.join(home, ".ready"), "w").close()
    return home


TUNED_FILE = os.path.join(SRC, "conf", "nps_tuned.json")   # gains of the *_tuned controllers (nps_tune.py)
TUNED_SUFFIX = "_tuned"


EQ_PREFIX = "indi_simple_eq_"   # indi_simple_eq_LAW: INDI-simple with the linear gains of LAW's tuned gains


def base_controller(ctrl):
    """The build/law a controller flies: NAME_tuned flies NAME with the gains of TUNED_FILE,
    indi_simple_eq_LAW flies indi_simple with the equivalent gains of LAW's tuned ones."""
    if ctrl.startswith(EQ_PREFIX):
        return "indi_simple"
    return ctrl[:-len(TUNED_SUFFIX)] if ctrl.endswith(TUNED_SUFFIX) else ctrl


# INDI-simple's effectiveness of the model (scripts/nps_variants.py, section INDI)
INDI_G1_PQ, INDI_G1_R = 0.0118, 0.0048


def indi_equivalent(law, settings):
    """SMC_NPS_INDI of the INDI-simple equivalent to law's run-time settings "name=value,...".

    ismc: inside its boundary layer ismc is an INDI (CONTROL_SPEC 4.7.5,
    tools/equivalent_gains.py): angular acceleration kp e - kd edot with
    kp = lambda mu / PHI_BL, kd = lambda + mu / PHI_BL, its increment
    filtered by a second-order filter of natural frequency incr_wn and its
    rotors modelled by a first-order lag incr_act_tau. Paparazzi's
    INDI-simple computes kd (kp q_err / kd - rate) with the quaternion error
    q_err = sin(e / 2), so its kp is twice the angle gain; its filter cut-off
    is incr_wn / (2 pi) Hz (a Butterworth: damping 0.707, incr_zeta's
    default) and its actuator frequency 1 / incr_act_tau; the effectiveness
    is the model's (ismc inverts the same model).

    smc_dob (an approximation, not an identity): its linear part inside the
    layer is the same (CONTROL_SPEC 4.1 with tanh: v = xddot_d - lambda edot
    - (mu / PHI_BL)(edot + lambda e)), so kp and kd are ismc's formulas; its
    disturbance estimate lags the disturbance by the observer (rate L) and
    its low-pass (dob_tau, CONTROL_SPEC 4.5), about 1 / L + dob_tau at low
    frequency, where INDI-simple's increment lags by its filter's 2 zeta / wn
    = sqrt(2) / wn: the cut-off is chosen so the two delays are equal,
    sqrt(2) / (1 / L + dob_tau) / (2 pi) Hz. smc_dob has no rotor model (it
    takes the realised torque from the mixer), so the actuator model stays
    INDI-simple's (not written)."""
    if law not in ("ismc", "smc_dob"):
        sys.exit("nps_campaign: %s%s: only ismc (CONTROL_SPEC 4.7.5) and smc_dob (its linear part and"
                 " observer delay) have an INDI-simple equivalent" % (EQ_PREFIX, law))
    g = {"lambda_phi": 6.0, "mu_phi": 8.0, "lambda_psi": 3.0, "mu_psi": 4.0, "phi_bl": 1.0,
         "incr_wn": 50.265482, "incr_act_tau": 0.02,
         "dob_L_phi": 30.0, "dob_tau_phi": 0.02}   # the airframe's (smc_ardrone2.xml) and the defaults
    for item in settings.split(","):
        k, _, v = item.partition("=")
        if k in g:
            g[k] = float(v)
    if law == "smc_dob":
        g["incr_wn"] = math.sqrt(2.0) / (1.0 / g["dob_L_phi"] + g["dob_tau_phi"])
        g["incr_act_tau"] = 0.0
    phi = g["phi_bl"]
    out = {"kp_p": 2.0 * g["lambda_phi"] * g["mu_phi"] / phi, "kd_p": g["lambda_phi"] + g["mu_phi"] / phi,
           "ctl_eff_p": INDI_G1_PQ, "kp_r": 2.0 * g["lambda_psi"] * g["mu_psi"] / phi,
           "kd_r": g["lambda_psi"] + g["mu_psi"] / phi, "ctl_eff_r": INDI_G1_R,
           "filt_cutoff": g["incr_wn"] / (2.0 * math.pi), "filt_cutoff_rdot": g["incr_wn"] / (2.0 * math.pi)}
    for k in ("kp", "kd", "ctl_eff"):
        out[k + "_q"] = out[k + "_p"]
    if g["incr_act_tau"] > 0.0:
        for k in ("act_freq_p", "act_freq_q", "act_freq_r"):
            out[k] = 1.0 / g["incr_act_tau"]
    # within INDI-simple's setting ranges (smc_nps_run.c, those of Paparazzi's settings
    # file): an equivalent beyond them is flown at the bound, and said so on stderr
    for k, v in sorted(out.items()):
        lo, hi = INDI_SIMPLE_RANGES[k]
        if not lo <= v <= hi:
            out[k] = min(max(v, lo), hi)
            msg = ("nps_campaign: %s%s: the equivalent %s = %.6g is outside INDI-simple's range [%g, %g]:"
                   " flown at %g" % (EQ_PREFIX, law, k, v, lo, hi, out[k]))
            if msg not in CLAMPED:   # once per campaign, not per flight
                CLAMPED.add(msg)
                print(msg, file=sys.stderr)
    return ",".join("%s=%.6g" % kv for kv in sorted(out.items()))


CLAMPED = set()
# the ranges of INDI-simple's settings that indi_equivalent writes (smc_nps_run.c's tables)
INDI_SIMPLE_RANGES = {"kp_p": (0.0, 2500.0), "kp_q": (0.0, 2500.0), "kp_r": (0.0, 2500.0),
                      "kd_p": (1e-3, 100.0), "kd_q": (1e-3, 100.0), "kd_r": (1e-3, 100.0),
                      "ctl_eff_p": (0.001, 10.0), "ctl_eff_q": (0.001, 10.0), "ctl_eff_r": (0.0001, 10.0),
                      "filt_cutoff": (0.5, 100.0), "filt_cutoff_rdot": (0.5, 100.0),
                      "act_freq_p": (1.0, 1000.0), "act_freq_q": (1.0, 1000.0), "act_freq_r": (1.0, 1000.0)}


def build_name(ctrl):
    c = base_controller(ctrl)
    return "smc_ardrone2" if c not in STOCK else "smc_ardrone2_nps_" + c


def tuned_gains(ctrl, path=TUNED_FILE):
    """The run-time settings of NAME_tuned: {"SMC_NPS_SET"|"SMC_NPS_INDI": "name=value,..."}."""
    try:
        t = json.load(open(path))[base_controller(ctrl)]
    except (OSError, ValueError, KeyError) as e:
        sys.exit("nps_campaign: no tuned gains of %s in %s (%s): run tools/ppz/nps_tune.py %s first"
                 % (base_controller(ctrl), path, e, base_controller(ctrl)))
    return {t["variable"]: t["settings"]}


def controller_settings(ctrl, laws, tuned_file=TUNED_FILE):
    """Run-time settings of one controller: its law (SMC family) and, for NAME_tuned, its tuned gains."""
    if ctrl.startswith(EQ_PREFIX):
        law = ctrl[len(EQ_PREFIX):]
        return {"SMC_NPS_INDI": indi_equivalent(law, tuned_gains(law + TUNED_SUFFIX, tuned_file)["SMC_NPS_SET"])}
    env = tuned_gains(ctrl, tuned_file) if ctrl.endswith(TUNED_SUFFIX) else {}
    c = base_controller(ctrl)
    if c not in STOCK:
        env["SMC_NPS_SET"] = ",".join(["law=%d" % laws[c]] + ([env["SMC_NPS_SET"]] if "SMC_NPS_SET" in env else []))
    return env


def flight_env(ppz, home, settings, d, rec, sim_s):
    env = dict(os.environ, PAPARAZZI_HOME=home, PAPARAZZI_SRC=ppz, SMC_NPS_RECORD=rec,
               SMC_NPS_STOP_S="%g" % sim_s, SMC_NPS_STOP_TILT="1.5", SMC_NPS_WIND="%.4f %.4f %d" % tuple(d["wind"]),
               SMC_NPS_GUST="%.3f %.3f %.3f" % tuple(d["gust"]), SMC_NPS_GYRO_NOISE="%.5f" % d["gyro_noise"])
    env.pop("SMC_NPS_SET", None)
    env.pop("SMC_NPS_INDI", None)
    env.update(settings)
    return env


def fly_one(a, ppz, laws, d, ctrl, slot, settings=None, label=None):
    """Fly one controller on run d; returns its row (metrics, draw, times).

    settings: the run-time settings (default controller_settings(ctrl)); label:
    the record's name (default the controller's).
    """
    home = run_home(ppz, os.path.join(a.out, "work"), d)
    logs = os.path.join(a.out, "logs")
    rec = os.path.join(logs, "r%04d_%s.data" % (d["run"], label or ctrl))
    sim = os.path.join(ppz, "var", "aircrafts", build_name(ctrl), "nps", "simsitl")
    cmd = [sim, "--norc", "--nodisplay", "--ivy_bus", "127.255.255.255:%d" % (a.ivy_port + slot),
           "--time_factor", "%g" % a.time_factor]
    if settings is None:
        settings = controller_settings(ctrl, laws)
    t0 = time.time()
    with open(rec + ".out", "w") as out:
        p = subprocess.Popen(cmd, cwd=home, env=flight_env(ppz, home, settings, d, rec, a.sim_seconds),
                             stdout=out, stderr=subprocess.STDOUT)
        timer = threading.Timer(a.wall_limit, p.kill)
        timer.start()
        _, status, ru = os.wait4(p.pid, 0)
        timer.cancel()
        p.returncode = os.waitstatus_to_exitcode(status)
    row = {"run": d["run"], "controller": ctrl, "exit": p.returncode,
           "wall_s": round(time.time() - t0, 3), "cpu_s": round(ru.ru_utime + ru.ru_stime, 3), "draw": d}
    rows = nps_summary.read_truth(rec)
    row.update(nps_summary.measure(rows))
    row.update(extra_metrics(rows))
    if p.returncode != 0:
        row["crashed"] = True
        row["reason"] = (row.get("reason", "") + " simsitl exit %d" % p.returncode).strip()
    if d["run"] >= a.keep_runs:
        for f in (rec, rec + ".out"):
            if os.path.exists(f):
                os.remove(f)
    return row


def extra_metrics(rows):
    """rms_deg (roll and pitch together) and max_after_1s_deg, on the estimate and the truth,
    and the estimator's part of the true error: rms_hold_deg_esterr and max_after_1s_deg_esterr,
    the same metrics of truth - estimate (the true error is that plus the estimate's error,
    the control part: neither part alone can exceed their sum)."""
    deg = 180.0 / math.pi
    t, sp = rows["t"], rows["sp"]
    start = nps_summary.window_start(rows)
    if start is None:
        return {}
    stop = next((i for i in range(start, len(t)) if t[i] > t[start] + nps_summary.WINDOW_S), len(t))
    out, last, prev, settled = {}, t[start], sp[start], []
    for i in range(start, stop):
        if max(abs(nps_summary.wrap(sp[i][k] - prev[k])) for k in range(3)) * deg > 0.5:
            last = t[i]
        prev = sp[i]
        if t[i] - last >= 1.0:
            settled.append(i)
    for src, sfx in (("est", ""), ("true", "_truth")):
        e = [[nps_summary.wrap(rows[src][i][k] - sp[i][k]) * deg for k in range(2)] for i in range(start, stop)]
        out["rms_deg" + sfx] = round(math.sqrt(sum(x * x for r in e for x in r) / (2 * len(e))), 4)
        es = [max(abs(nps_summary.wrap(rows[src][i][k] - sp[i][k])) for k in range(2)) * deg for i in settled]
        if es:
            out["max_after_1s_deg" + sfx] = round(max(es), 4)
    err = [[nps_summary.wrap(rows["true"][i][k] - rows["est"][i][k]) * deg for k in range(2)] for i in range(len(t))]
    hold = nps_summary.hold_samples(rows, start, stop)
    if hold:
        out["rms_hold_deg_esterr"] = round(math.sqrt(sum(err[i][0] ** 2 + err[i][1] ** 2 for i in hold) / (2 * len(hold))), 4)
    if settled:
        out["max_after_1s_deg_esterr"] = round(max(max(abs(x) for x in err[i]) for i in settled), 4)
    return out


def rows_path(a):
    return os.path.join(a.out, "rows.jsonl" if a.shard is None else "rows.%d.jsonl" % a.shard[0])


def done_keys(out):
    keys = set()
    for p in glob.glob(os.path.join(out, "rows*.jsonl")):
        for line in open(p):
            try:
                r = json.loads(line)
                keys.add((r["run"], r["controller"]))
            except (ValueError, KeyError):
                continue   # a line cut by an interrupted run is flown again
    return keys


def fly(a):
    laws = smc_laws()
    ppz = os.environ.get("PAPARAZZI_HOME", "")
    for c in a.controllers:
        if base_controller(c) not in laws and base_controller(c) not in STOCK:
            sys.exit("nps_campaign: controller '%s' is neither an enum smc_law name (%s) nor one of %s"
                     " (either may end in %s; %sLAW: INDI-simple with LAW's tuned linear gains)"
                     % (c, ", ".join(sorted(laws)), ", ".join(STOCK), TUNED_SUFFIX, EQ_PREFIX))
        if c.endswith(TUNED_SUFFIX) or c.startswith(EQ_PREFIX):
            controller_settings(c, laws)
        sim = os.path.join(ppz, "var", "aircrafts", build_name(c), "nps", "simsitl")
        if not os.access(sim, os.X_OK):
            sys.exit("nps_campaign: no NPS build %s for controller %s (make ppz-build, then make nps-campaign builds it)"
                     % (sim, c))
    os.makedirs(os.path.join(a.out, "logs"), exist_ok=True)
    done = done_keys(a.out)
    runs = [r for r in range(a.runs) if a.shard is None or r % a.shard[1] == a.shard[0]]
    gen = (lambda r: nominal(r)) if a.nominal else (lambda r: draw(a.seed, r))
    todo = [(gen(r), c) for r in runs for c in a.controllers if (r, c) not in done]
    print("nps_campaign: %d flights to fly (%d already recorded), %d at once"
          % (len(todo), len(runs) * len(a.controllers) - len(todo), a.jobs), flush=True)
    lock, slots = threading.Lock(), list(range(a.jobs))
    t0 = time.time()

    def task(item):
        with lock:
            slot = slots.pop()
        try:
            return fly_one(a, ppz, laws, item[0], item[1], slot)
        finally:
            with lock:
                slots.append(slot)

    with open(rows_path(a), "a") as fh, concurrent.futures.ThreadPoolExecutor(a.jobs) as ex:
        for n, row in enumerate(ex.map(task, todo), 1):
            # which invocation flew it and when it was written: the report times an
            # invocation killed before its timing line from its rows (nps_campaign_report.rates)
            row["invocation"], row["t_done"] = round(t0, 1), round(time.time(), 1)
            fh.write(json.dumps(row, sort_keys=True) + "\n")
            fh.flush()
            print("nps_campaign: %d/%d run %d %s: %s hold %.3f/%.3f deg (est/truth), %.1f s wall, %.1f s CPU"
                  % (n, len(todo), row["run"], row["controller"], "CRASHED" if row.get("crashed") else "ok",
                     row.get("rms_hold_deg", float("nan")), row.get("rms_hold_deg_truth", float("nan")),
                     row["wall_s"], row["cpu_s"]), flush=True)
    el = time.time() - t0
    with open(os.path.join(a.out, "timing%s.json" % ("" if a.shard is None else ".%d" % a.shard[0])), "a") as fh:
        fh.write(json.dumps({"flights": len(todo), "wall_s": round(el, 2), "jobs": a.jobs,
                             "t_start": round(t0, 1), "t_end": round(t0 + el, 1), "invocation": round(t0, 1),
                             "time_factor": a.time_factor, "load_avg": os.getloadavg()}) + "\n")
    return 0


FLY_DEFAULT = "smc_dob smc indi_simple int_quat_i"


def parse_shard(s):
    m = re.fullmatch(r"(\d+)/(\d+)", s or "")
    if not m or not int(m.group(1)) < int(m.group(2)):
        raise argparse.ArgumentTypeError("--shard must be K/M with 0 <= K < M, got '%s'" % s)
    return int(m.group(1)), int(m.group(2))


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("mode", choices=("fly", "report"))
    ap.add_argument("out")
    ap.add_argument("--runs", type=int, default=None, help="fly: runs (200); report: only the runs below it")
    ap.add_argument("--seed", type=int, default=1)
    # fly: default FLY_DEFAULT; report: default every controller of the rows, else only those given
    ap.add_argument("--controllers", default=None)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--shard", type=parse_shard, default=None)
    ap.add_argument("--time-factor", type=float, default=100.0)
    # the steps end 44 s after the first (at 11-12.2 s): 60 s keeps a margin, 66 s cost 10 % more CPU
    ap.add_argument("--sim-seconds", type=float, default=60.0)
    ap.add_argument("--wall-limit", type=float, default=300.0)
    ap.add_argument("--ivy-port", type=int, default=23100)
    ap.add_argument("--keep-runs", type=int, default=4, help="keep the records of the first runs (plots)")
    ap.add_argument("--reference", default="indi_simple")
    ap.add_argument("--nominal", action="store_true", help="fly the undisturbed vehicle (every run the same)")
    a = ap.parse_args(argv[1:])
    if a.controllers is None and a.mode == "fly":
        a.controllers = FLY_DEFAULT
    a.controllers = a.controllers.split() if a.controllers is not None else None
    a.out = os.path.abspath(a.out)
    if a.mode == "fly" and a.runs is None:
        a.runs = 200
    if (a.runs is not None and a.runs < 1) or a.jobs < 1:
        sys.exit("nps_campaign: --runs and --jobs must be >= 1 (got %s, %d)" % (a.runs, a.jobs))
    if a.mode == "fly":
        return fly(a)
    import nps_campaign_report
    return nps_campaign_report.report(a)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
