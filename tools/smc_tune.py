#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Gain tuner over build/sw/sitl/smc_mc (docs/TUNING.md section 3).

One procedure for every controller (sliding-mode laws, PID, INDI): CMA-ES
(the `cmaes` library) in log space of the free gains, with IPOP restarts,
the same number of smc_mc evaluations for every controller, and
feasibility-first ranking. One evaluation flies the candidate on every
training CONDITION: the campaign at each --scales aero scale (--train-runs
draws of seed --train-seed), the stress draws (CoM at the pivot side, seed
--stress-seed) at each --stress-scales scale, and each --fault-campaign
file (its own keys, --train-runs draws). Per condition:
  performance P_c = median + p95 RMS roll error + p95 max roll error after
  1 s + p95 max pitch and yaw errors after 1 s (deg) + 10 deg per second of
  mean rotor saturation time;
  constraints: no lost draw, and per axis the median chattering <= the
  bound b_i(c) (chattering_bounds: 0.48/3 N m/s per axis plus what the
  condition adds to the paper-gains PID's chattering on that axis).
Objective: the mean of ln P_c when every constraint holds; otherwise
1000 + 100 V, V the sum of each violation (lost draws, and per axis and
condition the relative chattering excess), so an infeasible candidate is
ranked by how far it is from feasibility and never above a feasible one.
A non-finite statistic is a failure (never feasible).

The state (every evaluation) is saved atomically after each evaluation;
--resume replays it (the search is deterministic: same options, same
candidates) and continues; SIGINT/SIGTERM stop after writing the best
feasible gains found so far and the history. Exit 0: feasible gains written
to --out; 1: none feasible (--out untouched); 2: bad input; 3: smc_mc could
not be run or another error (state kept); 130/143: interrupted (best so far
written if feasible).
"""

import json
import math
import os
import signal
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import smc_campaign as mc  # noqa: E402
import smc_design  # noqa: E402
import tool_io  # noqa: E402
from tool_io import InputError, OutputError  # noqa: E402

PROG = "smc_tune"
FIXED_KEYS = ("ctrl.alpha", "ctrl.beta")  # odd integers: not searched
INFEASIBLE = 1000.0
CHATTER_TOTAL = 0.48  # N m/s: the paper PID's median on mc_paper.ini (docs/TUNING.md section 1)
AXES = mc.AXES
STATE_VERSION = 1
# Keys the design rule does not set but each controller's users may tune
# (docs/TUNING.md section 3, "free keys"): key, start, per axis or not. The
# start is the key's default as the simulator states it (DEFAULT, smc_sitl
# --describe), the scenario's rotor lag (ROTOR_LAG), or a number the search
# starts from on purpose (indi.rate_lp_hz: its default, 0, is "off").
DEFAULT = "default"
ROTOR_LAG = "rotor lag"
EXTRA_KEYS = {
    "pid": [("pid.i_max", DEFAULT, True)],
    "indi": [("indi.filt_zeta", DEFAULT, True), ("indi.act_tau", ROTOR_LAG, True), ("indi.g1_scale", DEFAULT, True),
             ("indi.rate_lp_hz", 100.0, True)],
    "ismc": [("ctrl.incr_zeta", DEFAULT, False), ("ctrl.incr_act_tau", ROTOR_LAG, False)],
    "intsmc": [("ctrl.incr_zeta", DEFAULT, False), ("ctrl.incr_act_tau", ROTOR_LAG, False)],
}


def extra_start(key, start, v):
    """The start value of free key `key` (an EXTRA_KEYS row) for vehicle v."""
    if start == ROTOR_LAG:
        return v["motor_tau"]
    if start != DEFAULT:
        return start
    try:
        x = smc_design.sitl_facts.key_default(key)
    except KeyError as e:
        raise smc_design.DesignError(str(e).strip("'\"")) from None
    if not isinstance(x, (int, float)) or isinstance(x, bool) or not math.isfinite(x):
        raise smc_design.DesignError("%s: the simulator's default %r is not a start value" % (key, x))
    return float(x)


def rule_of():
    """Laws without a rule of their own (the incremental ones) take the rule of
    the law whose surface and reaching law they share (CONTROL_SPEC 4.7, the
    registry's base law: smc_sitl --describe), their filter INDI's rule."""
    return {x["name"]: x["base"] for x in smc_design.sitl_facts.laws() if x["incremental"]}
# Hard limits of keys (core or SITL rules, or a physical range): (low, high).
LIMITS = {"dob_L": (None, 900.0), "f_max": (1.0, None), "zeta": (0.2, 2.0), "rate_lp_hz": (2.0, 249.0),
          "filt_hz": (0.5, 100.0), "act_tau": (0.002, 0.2), "g1_scale": (0.2, 5.0), "incr_wn": (3.0, 600.0),
          "i_max": (0.01, 10.0)}
LOG_RANGE = 3.0  # search box: start x e^{+-3} (a factor of 20 either way)


class Interrupted(Exception):
    def __init__(self, signum):
        Exception.__init__(self, signal.Signals(signum).name)
        self.signum = signum


def _on_signal(signum, frame):
    raise Interrupted(signum)


# ---------------------------------------------------------------- conditions

def scenario_c(text):
    """Nominal plant.c and mc.c_spread of the scenario text (defaults of the SITL)."""
    c, spread, sec = 0.03, 0.5, None
    for raw in text.splitlines():
        line = raw.split("#")[0].split(";")[0].strip()
        if line.startswith("["):
            sec = line.strip("[]").strip()
        elif "=" in line:
            k, v = (x.strip() for x in line.split("=", 1))
            if sec == "plant" and k == "c":
                c = float(v)
            elif sec == "mc" and k == "c_spread":
                spread = float(v)
    return c, spread


def conditions(a):
    """The training conditions: (name, scenario path, --set list, runs, seed)."""
    common = list(a.set) + ["run.duration=%g" % a.duration]
    base = tool_io.read_text(a.scenario, "--scenario")
    c_nom, c_spread = scenario_c(base)
    stress = ["ctrl.c=%.9g" % c_nom, "plant.c=%.9g" % (c_nom * (1.0 - c_spread)), "mc.c_spread=0"]
    out = [("aero_%g" % s, a.scenario, common + mc.aero_sets(s), a.train_runs, a.train_seed) for s in a.scales]
    out += [("stress_%g" % s, a.scenario, common + mc.aero_sets(s) + stress, a.stress_runs, a.stress_seed)
            for s in a.stress_scales]
    for f in a.fault_campaign:
        out.append(("fault_" + os.path.splitext(os.path.basename(f))[0], f, common, a.train_runs, a.train_seed))
    return out


class Evaluator:
    """Flies a candidate [law.NAME] section on every condition (smc_mc subprocesses)."""

    def __init__(self, a, conds):
        self.a, self.conds = a, conds
        self.texts = {f: tool_io.read_text(f, "scenario") for _, f, _, _, _ in conds}

    def campaign(self, cond, law, section):
        name, path, sets, runs, seed = cond
        fd, tmp = tempfile.mkstemp(prefix="smc_tune_", suffix=".ini")
        with os.fdopen(fd, "w") as f:
            f.write(self.texts[path] + "\n" + section)
        try:
            rows = mc.run_smc_mc(self.a.smc_mc, tmp, [law], runs, seed, sets, self.a.jobs)
        finally:
            os.remove(tmp)
        return mc.law_stats(rows, law)

    def stats(self, law, section):
        return {c[0]: self.campaign(c, law, section) for c in self.conds}


def chattering_bounds(ref, first):
    """Per condition and axis: CHATTER_TOTAL / 3 (the design rule's split of the
    noise budget, docs/TUNING.md section 2) plus what condition c adds to the
    reference controller's (paper-gains PID) median chattering on that axis
    over condition `first` (the smallest aero scale). The disturbance itself
    asks every controller for torque variation; the bound does not call that
    chattering."""
    out = {}
    for name, st in ref.items():
        extra = [st["chat_axis_med"][i] - ref[first]["chat_axis_med"][i] for i in range(3)]
        out[name] = [CHATTER_TOTAL / 3.0 + (x if math.isfinite(x) and x > 0 else 0.0) for x in extra]
    return out


# ------------------------------------------------------------------ scoring

def perf_of(st):
    return (st["rms_med"] + st["rms_p95"] + st["max_p95"] + st["max_theta_p95"] + st["max_psi_p95"]
            + 10.0 * st["sat_mean"])


def score(stats, bounds):
    """Objective and feasibility of one evaluation (module docstring)."""
    viol, why, logs = 0.0, [], []
    for name, st in stats.items():
        if st["lost"]:
            viol += st["lost"]
            why.append("%s: %d lost" % (name, st["lost"]))
        for i, ax in enumerate(AXES):
            ch, b = st["chat_axis_med"][i], bounds[name][i]
            if not math.isfinite(ch):
                continue  # every draw lost: counted above
            if ch > b:
                viol += ch / b - 1.0
                why.append("%s: chattering %s %.3f > %.3f" % (name, ax, ch, b))
        p = perf_of(st)
        if not (math.isfinite(p) and p > 0):
            why.append("%s: non-finite objective" % name)
            viol += INFEASIBLE if st["lost"] < st["n"] else 0.0
            p = float("nan")
        logs.append(p)
    perf = sum(math.log(p) for p in logs) / len(logs) if all(math.isfinite(p) for p in logs) else float("nan")
    if not math.isfinite(perf):
        viol = max(viol, INFEASIBLE)
    feasible = viol == 0.0
    J = perf if feasible else INFEASIBLE + 100.0 * min(viol, 1e6)
    return {"J": J, "feasible": feasible, "perf": perf, "viol": viol, "why": why[:6],
            "conditions": {n: {k: st[k] for k in ("lost", "rms_med", "rms_p95", "max_p95", "chat_axis_med",
                                                  "sat_mean")} for n, st in stats.items()}}


# ------------------------------------------------------------- search space

def section_text(law, params):
    lines = ["[law.%s]" % law]
    for k, v in params:
        lines.append("%s = %d" % (k, v) if k in FIXED_KEYS else "%s = %.6g" % (k, v))
    return "\n".join(lines) + "\n"


def design_start(a, law, chatter):
    """Start point of `law` from tools/smc_design.py's rule at chattering budget `chatter`."""
    v = smc_design.vehicle_defaults()
    smc_design.read_scenario(a.scenario, v)
    v["chatter"] = chatter
    g = smc_design.design(v)
    rule = rule_of().get(law, law)
    pairs = mc.parse_section(smc_design.ini_block(g, [rule]), rule)
    if law == "pid":
        pairs = pid_gains(pairs, smc_design.jprime(v))
    elif law == "indi":
        pairs = [(k, x) for k, x in pairs if k != "indi.filt_hz"]
        pairs += [("indi.filt_hz_%s" % ax, g["indi"]["filt_hz"]) for ax in AXES]
    elif law in rule_of():  # the incremental laws: INDI's filter (rule step 5)
        pairs.append(("ctrl.incr_wn", 2.0 * math.pi * g["indi"]["filt_hz"]))
    have = dict(pairs)
    for key, start, per_axis in EXTRA_KEYS.get(law, []):
        x0 = extra_start(key, start, v)
        for k in (["%s_%s" % (key, ax) for ax in AXES] if per_axis else [key]):
            if k not in have:
                pairs.append((k, x0))
    return pairs


def pid_gains(pairs, jp):
    """Free PID gains from the rule's poles: (s+p1)(s+p2)(s+p3) placed on J'
    (baseline_pid_gains_place): kd = J' a1, kp = J' a2, ki = J' a3, kff = J'."""
    d = dict(pairs)
    out = []
    for i, ax in enumerate(AXES):
        p = [d["pid.p%d_%s" % (n, ax)] for n in (1, 2, 3)]
        a1, a2, a3 = sum(p), p[0] * p[1] + p[0] * p[2] + p[1] * p[2], p[0] * p[1] * p[2]
        out += [("pid.kp_" + ax, jp[i] * a2), ("pid.ki_" + ax, jp[i] * a3), ("pid.kd_" + ax, jp[i] * a1),
                ("pid.kff_" + ax, jp[i])]
    return out


def limits(key):
    for frag, lim in LIMITS.items():
        if frag in key:
            return lim
    return (None, None)


def space(params):
    """Free keys, their start values and the log-space box of each."""
    free = [(k, v) for k, v in params if k not in FIXED_KEYS]
    bad = [(k, v) for k, v in free if not (math.isfinite(v) and v > 0)]
    if bad:
        raise InputError("start point: %s = %r: a searched gain must be a finite number > 0" % bad[0])
    lo, hi = [], []
    for k, v in free:
        lmin, lmax = limits(k)
        lo.append(-LOG_RANGE if lmin is None else max(-LOG_RANGE, math.log(lmin / v)))
        hi.append(LOG_RANGE if lmax is None else min(LOG_RANGE, math.log(lmax / v)))
        if lo[-1] >= hi[-1]:
            raise InputError("start point: %s = %g is outside its limits %r" % (k, v, (lmin, lmax)))
    return free, lo, hi


def params_at(params, free, z):
    vals = {k: v * math.exp(zi) for (k, v), zi in zip(free, z)}
    return [(k, vals.get(k, v)) for k, v in params]


# -------------------------------------------------------------------- state

class State:
    """Every evaluation in order, saved atomically after each (--state)."""

    def __init__(self, path, fingerprint, resume):
        self.path, self.fp, self.hist, self.pos = path, fingerprint, [], 0
        if resume:
            try:
                with open(path) as f:
                    d = json.load(f)
            except FileNotFoundError:
                raise InputError("--resume: state file %s does not exist" % path) from None
            except (ValueError, OSError) as e:
                raise InputError("--resume: state file %s unreadable: %s" % (path, e)) from None
            if d.get("version") != STATE_VERSION or d.get("fingerprint") != fingerprint:
                raise InputError("--resume: %s was written by a search with other options (law, budget, "
                                 "conditions or seeds differ); resume with the same options" % path)
            self.hist = d["history"]
            self.bounds = d.get("bounds")

    def replay(self, tag, z):
        """The recorded result of the next evaluation, or None (then evaluate it)."""
        if self.pos >= len(self.hist):
            return None
        h = self.hist[self.pos]
        if h["tag"] != tag or any(abs(x - y) > 1e-9 for x, y in zip(h["z"], z)):
            raise InputError("--resume: %s: evaluation %d differs from the replayed search (edited state?)"
                             % (self.path, self.pos + 1))
        self.pos += 1
        return h

    def record(self, h, bounds, status="running"):
        self.hist.append(h)
        self.pos += 1
        self.save(bounds, status)

    def save(self, bounds, status):
        d = {"version": STATE_VERSION, "fingerprint": self.fp, "bounds": bounds, "status": status,
             "history": self.hist}
        tool_io.write_atomic(self.path, lambda p: _dump(p, d))


def _dump(path, obj):
    with open(path, "w") as f:
        json.dump(obj, f, indent=None, sort_keys=True, allow_nan=True)
        f.write("\n")


# ------------------------------------------------------------------- search

class Search:
    def __init__(self, a, ev, state, bounds, params):
        self.a, self.ev, self.state, self.bounds = a, ev, state, bounds
        self.params = params
        self.free, self.lo, self.hi = space(params)
        self.best = None
        self.t0 = time.monotonic()

    def evaluate(self, tag, z, params=None):
        params = params or params_at(self.params, self.free, z)
        h = self.state.replay(tag, z)
        if h is None:
            try:
                res = score(self.ev.stats(self.a.law, section_text(self.a.law, params)), self.bounds)
            except (mc.CampaignError, ValueError) as e:
                res = {"J": INFEASIBLE * 1e3, "feasible": False, "perf": float("nan"), "viol": float("inf"),
                       "why": ["smc_mc refused the candidate: %s" % str(e)[-200:]]}
            h = dict(res, tag=tag, z=list(z), params=dict(params), eval=len(self.state.hist) + 1)
            self.state.record(h, self.bounds)
        if self.best is None or h["J"] < self.best["J"]:
            self.best = h
        self.progress(h)
        return h

    def progress(self, h):
        b = self.best
        print("%s: %s eval %d/%d %-6s J %.4f %s | best J %.4f %s (%.0f s)%s"
              % (PROG, self.a.law, h["eval"], self.a.evals, h["tag"], h["J"],
                 "feasible" if h["feasible"] else "infeasible", b["J"],
                 "feasible" if b["feasible"] else "infeasible", time.monotonic() - self.t0,
                 "" if h["feasible"] else " [" + "; ".join(h["why"][:2]) + "]"), file=sys.stderr, flush=True)

    def used(self):
        return self.state.pos

    def start(self):
        """The design rule's gains with its chattering budget cut by 0.7 until the
        start is feasible (at most --start-tries evaluations, counted in the budget)."""
        if self.a.start != "design":
            return self.evaluate("start", [0.0] * len(self.free))
        h = None
        for k in range(self.a.start_tries):
            p = design_start(self.a, self.a.law, CHATTER_TOTAL * 0.7 ** k)
            z = [math.log(dict(p)[key] / v) for key, v in self.free]
            z = [min(max(x, lo), hi) for x, lo, hi in zip(z, self.lo, self.hi)]
            h = self.evaluate("start%d" % k, z)
            if h["feasible"] or self.used() >= self.a.evals:
                break
        return h

    def cma(self, z0):
        import numpy as np
        from cmaes import CMA
        bounds = np.array([self.lo, self.hi]).T
        pop, restart = None, 0
        mean = np.array(z0, dtype=float)
        while self.used() < self.a.evals:
            opt = CMA(mean=mean, sigma=self.a.sigma0, bounds=bounds, seed=self.a.seed + restart,
                      population_size=pop)
            pop = opt.population_size
            while self.used() < self.a.evals and not opt.should_stop():
                sols = []
                for _ in range(opt.population_size):
                    if self.used() >= self.a.evals:
                        return
                    z = opt.ask()
                    h = self.evaluate("cma%d" % restart, [float(x) for x in z])
                    sols.append((z, h["J"]))
                opt.tell(sols)
            # IPOP: restart from the best point so far with twice the population.
            restart += 1
            pop *= 2
            mean = np.array(self.best["z"], dtype=float)


def fingerprint(a, params):
    keys = ("law", "scenario", "start", "set", "train_runs", "train_seed", "stress_runs", "stress_seed",
            "duration", "sigma0", "seed", "scales", "stress_scales", "fault_campaign", "start_tries")
    d = {k: getattr(a, k) for k in keys}
    d["start_params"] = params
    return json.loads(json.dumps(d))  # the form it has when read back from the state file


def reference_bounds(a, ev, conds):
    """Chattering bounds from the paper-gains PID on the same training draws."""
    ref = {c[0]: ev.campaign(c, "pid", "") for c in conds}
    return chattering_bounds(ref, conds[0][0])


# ------------------------------------------------------------------- options

def _pos_float(s):
    try:
        x = float(s)
    except ValueError:
        raise tool_io.argparse.ArgumentTypeError("%r is not a number" % s) from None
    if not (math.isfinite(x) and x > 0):
        raise tool_io.argparse.ArgumentTypeError("%r: must be a finite number > 0" % s)
    return x


def _scales(s):
    if s == "":
        return []
    return [_pos_float(x) for x in s.split(",")]


def _count(lo):
    def f(s):
        try:
            x = int(s)
        except ValueError:
            raise tool_io.argparse.ArgumentTypeError("%r is not an integer" % s) from None
        if x < lo:
            raise tool_io.argparse.ArgumentTypeError("%d: must be >= %d" % (x, lo))
        return x
    return f


def parse_args(argv):
    ap = tool_io.ArgParser(prog="smc_tune.py", description=__doc__.split("\n")[0])
    ap.add_argument("--smc-mc", default="build/sw/sitl/smc_mc")
    ap.add_argument("--scenario", default="conf/sitl/mc_paper.ini")
    ap.add_argument("--law", required=True)
    ap.add_argument("--start", default="design", help="design (tools/smc_design.py) or an INI with [law.NAME]")
    ap.add_argument("--start-tries", type=_count(1), default=5,
                    help="design start: budget cuts (x0.7 each) tried until feasible")
    ap.add_argument("--set", action="append", default=[], help="SECTION.KEY=VALUE for every campaign")
    ap.add_argument("--scales", type=_scales, default=[0.02, 1.0], help="training aero scales")
    ap.add_argument("--stress-scales", type=_scales, default=[1.0], help="aero scales of the stress set")
    ap.add_argument("--fault-campaign", action="append", default=[], help="a fault campaign file (repeatable)")
    ap.add_argument("--train-runs", type=_count(1), default=8)
    ap.add_argument("--train-seed", type=_count(0), default=1001)
    ap.add_argument("--stress-runs", type=_count(1), default=4)
    ap.add_argument("--stress-seed", type=_count(0), default=2002)
    ap.add_argument("--duration", type=_pos_float, default=7.0, help="s per training run (gust at 4-6 s)")
    ap.add_argument("--evals", type=_count(1), default=100, help="smc_mc evaluations (every law the same)")
    ap.add_argument("--sigma0", type=_pos_float, default=0.5, help="CMA-ES initial step in ln(gain)")
    ap.add_argument("--seed", type=_count(0), default=1, help="CMA-ES seed")
    ap.add_argument("--jobs", type=_count(1), default=None)
    ap.add_argument("--out", required=True, help="INI file for the tuned [law.NAME] section")
    ap.add_argument("--json", help="record of the search (default OUT with .json)")
    ap.add_argument("--state", help="resumable state (default OUT with .state.json)")
    ap.add_argument("--resume", action="store_true", help="continue the search in --state")
    a = ap.parse_args(argv)
    if not a.scales:
        raise InputError("--scales: at least one aero scale")
    a.json = a.json or os.path.splitext(a.out)[0] + ".json"
    a.state = a.state or os.path.splitext(a.out)[0] + ".state.json"
    try:
        designed, rules = smc_design.laws(), rule_of()
    except (smc_design.DesignError, smc_design.sitl_facts.FactsError) as e:
        raise InputError(str(e))
    if a.start == "design" and a.law not in designed and a.law not in rules:
        raise InputError("--law %s: tools/smc_design.py has no rule for it (laws: %s); give --start FILE"
                         % (a.law, ", ".join(designed + tuple(rules))))
    if a.start != "design" and not os.path.isfile(a.start):
        raise InputError("--start %s: no such file" % a.start)
    for f in [a.scenario] + a.fault_campaign:
        tool_io.read_text(f, "scenario")
    if not (os.path.isfile(a.smc_mc) and os.access(a.smc_mc, os.X_OK)):
        raise InputError("--smc-mc %s: not an executable (build first: make)" % a.smc_mc)
    for opt, p in (("--out", a.out), ("--json", a.json), ("--state", a.state)):
        writable(opt, p)
    return a


def writable(opt, path):
    """Refuse an output that cannot be written, before any evaluation."""
    d = os.path.dirname(os.path.abspath(path))
    if os.path.isdir(path):
        raise InputError("%s %s: is a directory" % (opt, path))
    if not os.path.isdir(d):
        raise InputError("%s %s: directory %s does not exist (not created)" % (opt, path, d))
    if not os.access(d, os.W_OK | os.X_OK) or (os.path.exists(path) and not os.access(path, os.W_OK)):
        raise InputError("%s %s: not writable" % (opt, path))


# ---------------------------------------------------------------------- main

def start_params(a):
    if a.start == "design":
        return design_start(a, a.law, CHATTER_TOTAL)
    return mc.parse_section(tool_io.read_text(a.start, "--start"), a.law)


def write_outputs(a, s, status, conds):
    b = s.best
    rec = {"law": a.law, "status": status, "evals": s.used(), "budget": a.evals, "conditions":
           [c[:2] + (c[3], c[4]) for c in conds], "bounds": s.bounds, "free_keys": [k for k, _ in s.free],
           "best": b, "start": s.state.hist[0] if s.state.hist else None, "wall_s": time.monotonic() - s.t0,
           "history": [{k: h[k] for k in ("eval", "tag", "J", "feasible", "perf", "viol")} for h in s.state.hist]}
    if b is not None and b["feasible"]:
        head = "# tools/smc_tune.py --law %s: %d evaluations (CMA-ES), objective %.4g, feasible%s\n" % (
            a.law, s.used(), b["J"], "" if status == "done" else " (%s)" % status)
        tool_io.write_text_atomic(a.out, head + section_text(a.law, list(b["params"].items())))
    tool_io.write_atomic(a.json, lambda p: _dump(p, rec))
    s.state.save(s.bounds, status)
    return b is not None and b["feasible"]


def main(argv):
    a = parse_args(argv)
    params = start_params(a)
    conds = conditions(a)
    ev = Evaluator(a, conds)
    state = State(a.state, fingerprint(a, params), a.resume)
    old = {sg: signal.signal(sg, _on_signal) for sg in (signal.SIGINT, signal.SIGTERM)}
    s = None
    try:
        try:
            bounds = state.bounds if a.resume and state.bounds else reference_bounds(a, ev, conds)
        except mc.CampaignError as e:
            raise InputError("reference PID campaign refused: %s" % str(e)[-300:]) from None
        s = Search(a, ev, state, bounds, params)
        state.save(bounds, "running")
        h = s.start()
        if s.used() < a.evals:
            s.cma(h["z"])
        status = "done"
    except Interrupted as e:
        status = "interrupted by %s" % e
        if s is None or s.best is None:
            print("%s: %s before the first evaluation (no output replaced)" % (PROG, status), file=sys.stderr)
            return 128 + e.signum
    finally:
        for sg, h in old.items():
            signal.signal(sg, h)
    ok = write_outputs(a, s, status, conds)
    b = s.best
    print("%s: %s: %s after %d/%d evaluations, best J %.4f (%s)%s" % (
        PROG, a.law, status, s.used(), a.evals, b["J"], "feasible" if b["feasible"] else "INFEASIBLE",
        (", gains in " + a.out) if ok else ": " + "; ".join(b["why"][:3]) + " (--out not written)"),
        file=sys.stderr)
    if status != "done":
        return 130 if "SIGINT" in status else 143
    return 0 if ok else 1


def entry(argv):
    """Exit codes: 0 feasible, 1 infeasible (only), 2 bad input, 3 environment or
    internal error (the state so far is kept: --resume), 130/143 signals."""
    try:
        return main(argv)
    except InputError as e:
        print("%s: %s" % (PROG, e), file=sys.stderr)
        return 2
    except (OutputError, OSError) as e:
        print("%s: %s (state kept: --resume continues)" % (PROG, e), file=sys.stderr)
        return 3
    except Exception as e:  # noqa: BLE001 - the promise is: never a traceback, never exit 1 (= infeasible)
        print("%s: internal error: %s: %s" % (PROG, type(e).__name__, str(e).splitlines()[0] if str(e) else ""),
              file=sys.stderr)
        return 3


if __name__ == "__main__":
    sys.exit(entry(sys.argv[1:]))
