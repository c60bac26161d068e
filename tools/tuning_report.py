#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Held-out campaign tables of docs/TUNING.md section 5: every law of a
campaign file (default conf/sitl/mc_tuned.ini, each law with its
[law.NAME] gains) at several aero scales (aero.cd_area = 0.025 s,
aero.k_flap = 0.001 s) and on each --fault-campaign (the campaign's keys
with the tuned law sections appended), on draws of --seed (held out: the
tuner trains on seeds 1001 and 2002).

The best sliding-mode-family law is chosen on TRAINING draws (--train-seed,
the tuner's objective per condition, tools/smc_tune.py), never on the
held-out ones; it is then compared with INDI and PID (and with INDI flown
with the law's equivalent linear gains, --equivalent-ini) by paired
bootstrap intervals over the same held-out draws (tools/paired_stats.py).

usage: tuning_report.py --smc-mc build/sw/sitl/smc_mc --out DIR
         [--scenario conf/sitl/mc_tuned.ini] [--runs 200] [--seed 1]
         [--scales 0.02,0.1,0.2,0.5,1] [--fault-campaign FILE ...]
         [--equivalent-ini FILE] [--label tuned] [--jobs J] [--no-paired]
Writes DIR/COND/runs.csv per condition and DIR/tables.md; prints the tables.
DIR's parent must exist (DIR itself is created, no deeper tree)."""

import csv
import math
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sitl_facts  # noqa: E402
import smc_campaign as mc  # noqa: E402
import tool_io  # noqa: E402
from tool_io import InputError  # noqa: E402

PROG = "tuning_report"
EQ = "indi_eq"  # INDI with the best law's equivalent linear gains (tools/equivalent_gains.py)
# (label, CSV column, statistic): the paired comparisons (lower is better for each)
METRICS = (("median RMS roll (deg)", "rms_phi_deg", "median"), ("p95 RMS roll (deg)", "rms_phi_deg", "p95"),
           ("p95 max roll after 1 s (deg)", "max_phi_deg", "p95"),
           ("median chattering (N m/s)", "chattering", "median"), ("lost draws", "chattering", "lost"))


def read_ini_text(path, opt):
    """An INI file's text; a clear InputError for a binary or missing file."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except FileNotFoundError:
        raise InputError("%s %s: no such file" % (opt, path)) from None
    except IsADirectoryError:
        raise InputError("%s %s: is a directory" % (opt, path)) from None
    except OSError as e:
        raise InputError("%s %s: cannot read: %s" % (opt, path, e.strerror or e)) from None
    bad = next((i for i, c in enumerate(data) if c == 0 or c > 126 or (c < 32 and c not in (9, 10, 13))), None)
    if bad is not None:
        raise InputError("%s %s: not a text INI file (byte %d is 0x%02x): a scenario is ASCII text"
                         % (opt, path, bad, data[bad]))
    if not data.strip():
        raise InputError("%s %s: empty file" % (opt, path))
    return data.decode("ascii")


def laws_of(text):
    """mc.laws of the campaign text ([mc] laws = ...), or None: every registered law."""
    sec = None
    for raw in text.splitlines():
        line = raw.split("#")[0].strip()
        if line.startswith("["):
            sec = line.strip("[]").strip()
        elif sec == "mc" and line.replace(" ", "").startswith("laws="):
            return [x.strip() for x in line.split("=", 1)[1].split(",") if x.strip()]
    return None


def law_sections(text):
    """The [law.NAME] sections of an INI text, verbatim."""
    out, keep = [], False
    for raw in text.splitlines():
        s = raw.strip()
        if s.startswith("[") and s.endswith("]"):
            keep = s[1:-1].strip().startswith("law.")
        if keep:
            out.append(raw)
    return "\n".join(out) + "\n"


def drop_section(text, name):
    """text without the [name] section (INDI's tuned keys, per axis, would
    otherwise override the equivalent gains' all-axes keys)."""
    out, skip = [], False
    for raw in text.splitlines():
        t = raw.strip()
        if t.startswith("[") and t.endswith("]"):
            skip = t[1:-1].strip() == name
        if not skip:
            out.append(raw)
    return "\n".join(out) + "\n"


def laws_in(rows):
    out = []
    for r in rows:
        if r["law"] not in out:
            out.append(r["law"])
    return out


def fmt(x, nd=2):
    return "-" if x != x else "%.*f" % (nd, x)


def table(stats):
    out = ["| law | lost | RMS roll median (deg) | RMS roll p95 (deg) | max roll err after 1 s p95 (deg) "
           "| chattering median (N m/s) | per axis roll/pitch/yaw | saturation max (s) |",
           "|---|---|---|---|---|---|---|---|"]
    for s in stats:
        ax = "/".join(fmt(x, 3) for x in s["chat_axis_med"])
        out.append("| %s | %d/%d | %s | %s | %s | %s | %s | %s |"
                   % (s["law"], s["lost"], s["n"], fmt(s["rms_med"]), fmt(s["rms_p95"]), fmt(s["max_p95"]),
                      fmt(s["chat_med"], 3), ax, fmt(s["sat_max"], 3)))
    return "\n".join(out)


# --------------------------------------------------------------- conditions

class Conditions:
    """Held-out and training campaigns of every condition (aero scales, faults)."""

    def __init__(self, a, text):
        self.a, self.text = a, text
        self.sections = law_sections(text)
        self.list = [("aero_%g" % s, text, mc.aero_sets(s)) for s in a.scales]
        for f in a.fault_campaign:
            ft = read_ini_text(f, "--fault-campaign")
            self.list.append(("fault_" + os.path.splitext(os.path.basename(f))[0], ft + "\n" + self.sections, []))

    def run(self, text, laws, runs, seed, sets, csv_path=None):
        fd, tmp = tempfile.mkstemp(prefix="tuning_report_", suffix=".ini")
        with os.fdopen(fd, "w") as f:
            f.write(text)
        try:
            return mc.run_smc_mc(self.a.smc_mc, tmp, laws, runs, seed, sets, self.a.jobs, csv_path=csv_path)
        finally:
            os.remove(tmp)


def choose_best(a, conds, laws):
    """The sliding-mode-family law with the fewest lost draws, then the smallest
    mean ln P_c (tools/smc_tune.py's objective) over every condition, on the
    TRAINING draws (--train-seed): the held-out draws choose nothing."""
    import smc_tune
    try:  # the family as the simulator states it (smc_sitl --describe; indi_eq is INDI)
        sliding = {x["name"] for x in sitl_facts.laws() if x["family"] == "sliding_mode"}
    except sitl_facts.FactsError as e:
        raise InputError(str(e))
    fam = [x for x in laws if x in sliding]
    if not fam:
        return None, {}
    score = {law: [0, 0.0] for law in fam}
    for name, text, sets in conds.list:
        rows = conds.run(text, fam, a.train_runs, a.train_seed, sets + ["run.duration=%g" % a.train_duration])
        for law in fam:
            st = mc.law_stats(rows, law)
            score[law][0] += st["lost"]
            p = smc_tune.perf_of(st)
            score[law][1] += math.log(p) / len(conds.list) if math.isfinite(p) and p > 0 else float("inf")
    best = min(fam, key=lambda x: (score[x][0], score[x][1]))
    return best, score


def per_draw(rows, law, col):
    """Per-draw values of one law by run index (NaN = lost draw)."""
    mine = sorted((r for r in rows if r["law"] == law), key=lambda r: int(r["run"]))
    return [float(r[col]) if r["status"] == "ok" and r[col] != "" else float("nan") for r in mine]


def paired_table(rows, best, others, b):
    import paired_stats as ps
    out = ["| %s vs | metric | %s | other | difference [95 %% CI] | paired verdict |" % (best, best),
           "|---|---|---|---|---|---|"]
    res = {}
    for o in others:
        for label, col, stat in METRICS:
            x, y = per_draw(rows, best, col), per_draw(rows, o, col)
            if len(x) != len(y) or not x:
                continue
            est, lo, hi = ps.paired(x, y, stat, b=b)
            v = ps.verdict(est, lo, hi)
            res[(o, label)] = (est, lo, hi)
            nd = 3 if "chattering" in label else (0 if stat == "lost" else 2)
            out.append("| %s | %s | %s | %s | %s [%s, %s] | %s |" % (
                o, label, fmt(ps.statistic(x, stat), nd), fmt(ps.statistic(y, stat), nd), fmt(est, nd),
                fmt(lo, nd), fmt(hi, nd), {"a": best + " better", "b": o + " better"}.get(v, v)))
    return "\n".join(out), res


def ratio_line(rows, best, other, limit, b):
    import paired_stats as ps
    x, y = per_draw(rows, best, "max_phi_deg"), per_draw(rows, other, "max_phi_deg")
    est, lo, hi = ps.paired(x, y, "p95", b=b, ratio=True)
    v = "met" if hi <= limit else ("NOT met" if lo > limit else "undecided (interval contains %g)" % limit)
    return ("p95 max roll error after 1 s, %s / %s = %s [%s, %s] (goal <= %g): %s"
            % (best, other, fmt(est), fmt(lo), fmt(hi), limit, v))


def condition_text(a, name, rows, laws, best):
    stats = [mc.law_stats(rows, law) for law in laws]
    text = [table(stats), ""]
    if best and not a.no_paired:
        others = [o for o in ("indi", EQ, "pid") if o in laws]
        t, _ = paired_table(rows, best, others, a.boot)
        text += ["Paired differences (%s minus the other; lower is better; %d bootstrap resamples of the "
                 "draws):" % (best, a.boot), "", t, ""]
        lim = 0.5 if "lag" in name else 0.7
        if name == "aero_1" or name.startswith("fault_"):
            for o in ("indi", EQ):
                if o in laws:
                    text += ["- " + ratio_line(rows, best, o, lim, a.boot)]
            text.append("")
    return text


def held_out(a, conds, name, text, sets, laws):
    d = os.path.join(a.out, name)
    if not os.path.isdir(d):
        os.mkdir(d)
    path = os.path.join(d, "runs.csv")
    if a.reuse and os.path.exists(path):
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    return conds.run(text, laws, a.runs, a.seed, sets, csv_path=path)


def held_out_eq(a, conds, name, text, sets):
    """INDI flown with the equivalent gains alone (its tuned section dropped), same draws."""
    eq = os.path.join(a.out, name, "runs_indi_eq.csv")
    if not (a.reuse and os.path.exists(eq)):
        conds.run(drop_section(text, "law.indi") + "\n" + a.eq_section, ["indi"], a.runs, a.seed, sets,
                  csv_path=eq)
    with open(eq, newline="") as f:
        return [dict(r, law=EQ) for r in csv.DictReader(f)]


EDOT_REF = 0.5  # rad/s: the secant of intsmc's derivative gain (tools/equivalent_gains.py --edot-ref)


def equivalent_section(a, best):
    """[law.indi] of the best law's linear part inside its boundary layer
    (tools/equivalent_gains.py): the incremental laws with their own filter;
    another law of the SMC surface through its lambda, mu, phi_bl (as ismc),
    of the NTSMC surface through its mu, xi, phi_bl (as intsmc, secant at EDOT_REF)."""
    import subprocess
    try:
        base = {x["name"]: x["base"] for x in sitl_facts.laws()}
    except sitl_facts.FactsError as e:
        raise InputError(str(e)) from None
    if base.get(best) is None:
        raise InputError("equivalent gains of %s: not a sliding-mode law of %s" % (best, sitl_facts.executable()))
    ntsmc_like = base[best] != "smc"  # the surface of its base law (smc_sitl --describe)
    cmd = [sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)), "equivalent_gains.py"),
           "--ini", a.scenario, "--law", "intsmc" if ntsmc_like else "ismc", "--section", "law." + best]
    if ntsmc_like:
        cmd += ["--edot-ref", "%g" % EDOT_REF]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    if p.returncode != 0:
        raise InputError("equivalent gains of %s: %s" % (best, p.stderr.strip()))
    return p.stdout


def parse_args(argv):
    ap = tool_io.ArgParser(prog="tuning_report.py", description=__doc__.split("\n")[0])
    ap.add_argument("--smc-mc", default="build/sw/sitl/smc_mc")
    ap.add_argument("--scenario", default="conf/sitl/mc_tuned.ini")
    ap.add_argument("--out", required=True)
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--scales", default="0.02,0.1,0.2,0.5,1")
    ap.add_argument("--fault-campaign", action="append", default=[])
    ap.add_argument("--equivalent-ini", help="[law.indi] section: INDI with the best law's equivalent gains "
                    "(auto: tools/equivalent_gains.py of the best law; default none)")
    ap.add_argument("--train-runs", type=int, default=16)
    ap.add_argument("--train-seed", type=int, default=1001)
    ap.add_argument("--train-duration", type=float, default=7.0)
    ap.add_argument("--boot", type=int, default=2000, help="bootstrap resamples")
    ap.add_argument("--label", default="tuned gains")
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--no-paired", action="store_true", help="absolute tables only (no best-law choice)")
    ap.add_argument("--best", help="the best sliding-mode-family law as chosen on training draws elsewhere "
                    "(the lowest training objective of tools/smc_tune.py, out/tune/LAW.json), instead of "
                    "choosing it here; for reports split over several processes")
    ap.add_argument("--gains-table", action="store_true",
                    help="print the Markdown table of the scenario's [law.NAME] sections and exit")
    ap.add_argument("--reuse", action="store_true", help="read DIR/COND/runs.csv if present instead of running")
    a = ap.parse_args(argv)
    try:
        a.scales = [float(x) for x in a.scales.split(",")] if a.scales.strip() else []
    except ValueError:
        raise InputError("--scales %s: expected comma-separated numbers" % a.scales) from None
    if not a.scales and not a.fault_campaign:
        raise InputError("--scales empty and no --fault-campaign: nothing to report")
    if not all(math.isfinite(s) and s > 0 for s in a.scales):
        raise InputError("--scales %s: every scale a finite number > 0" % ",".join(map(str, a.scales)))
    for k in ("runs", "train_runs", "boot"):
        if getattr(a, k) < 1:
            raise InputError("--%s %d: must be >= 1" % (k.replace("_", "-"), getattr(a, k)))
    if not (os.path.isfile(a.smc_mc) and os.access(a.smc_mc, os.X_OK)):
        raise InputError("--smc-mc %s: not an executable (build first: make)" % a.smc_mc)
    a.eq_section = ""
    if a.equivalent_ini and a.equivalent_ini != "auto":
        t = read_ini_text(a.equivalent_ini, "--equivalent-ini")
        a.eq_section = law_sections(t)
        if "[law.indi]" not in a.eq_section.replace(" ", ""):
            raise InputError("--equivalent-ini %s: no [law.indi] section" % a.equivalent_ini)
    return a


def gains_table(text):
    """docs/TUNING.md section 4: one row per [law.NAME] section, prefixes dropped."""
    out = ["| law | tuned gains (`[law.NAME]` of the campaign file; ctrl./pid./indi. prefixes dropped) |",
           "|---|---|"]
    law, keys = None, []
    for raw in (text + "\n[end]").splitlines():
        t = raw.split("#")[0].strip()
        if t.startswith("[") and t.endswith("]"):
            if law:
                out.append("| %s | %s |" % (law, ", ".join("`%s`" % k for k in keys)))
            name = t[1:-1].strip()
            law, keys = (name[4:] if name.startswith("law.") else None), []
        elif law and "=" in t:
            k, v = (x.strip() for x in t.split("=", 1))
            keys.append("%s=%s" % (k.split(".", 1)[-1], v))
    return "\n".join(out)


def main(argv):
    a = parse_args(argv)
    text = read_ini_text(a.scenario, "--scenario")
    if a.gains_table:
        print(gains_table(text))
        return 0
    conds = Conditions(a, text)
    tool_io.prepare_outdir(a.out, "--out")
    laws = laws_of(text)
    out = ["# Held-out campaign tables (%s)\n" % a.label,
           "`%s`, %d draws per law, seed %d; generated by tools/tuning_report.py.\n" % (a.scenario, a.runs, a.seed)]
    best = None
    for i, (name, ctext, sets) in enumerate(conds.list):
        t0 = time.monotonic()
        try:
            rows = held_out(a, conds, name, ctext, sets, laws)
            if laws is None:
                laws = laws_in(rows)
            if i == 0 and not a.no_paired and a.best:
                best = a.best
                out += ["Best sliding-mode-family law, chosen on the TRAINING draws by the tuner's objective "
                        "(given, --best): **%s**.\n" % best]
            elif i == 0 and not a.no_paired:
                best, score = choose_best(a, conds, laws)
                out += ["Best sliding-mode-family law on the TRAINING draws (seed %d, %d per condition, %g s; "
                        "lost draws, then mean ln P over the conditions): **%s** (%s).\n"
                        % (a.train_seed, a.train_runs, a.train_duration, best,
                           ", ".join("%s %d lost %.3f" % (k, v[0], v[1]) for k, v in
                                     sorted(score.items(), key=lambda kv: (kv[1][0], kv[1][1]))))]
            if i == 0 and best:
                if a.equivalent_ini == "auto":
                    a.eq_section = equivalent_section(a, best)
                if a.eq_section:
                    out += ["`%s` is INDI flown with %s's equivalent linear gains (tools/equivalent_gains.py; "
                            "INDI's other keys at their defaults):\n" % (EQ, best),
                            "```\n" + a.eq_section.strip() + "\n```\n"]
            if a.eq_section:
                rows = rows + held_out_eq(a, conds, name, ctext, sets)
        except mc.CampaignError as e:
            raise InputError("%s: %s" % (name, e)) from None
        shown = laws + ([EQ] if a.eq_section else [])
        title = ("Aero scale " + name[5:]) if name.startswith("aero_") else ("Fault campaign " + name[6:])
        out += ["## %s%s\n" % (title, " (aero.cd_area = %.6g, aero.k_flap = %.6g)" % (
            0.025 * float(name[5:]), 0.001 * float(name[5:])) if name.startswith("aero_") else "")]
        out += condition_text(a, name, rows, shown, best)
        out += ["(%d runs%s)\n" % (len(rows), "" if a.reuse else ", %.0f s" % (time.monotonic() - t0))]
        print("%s: %s done (%.0f s)" % (PROG, name, time.monotonic() - t0), file=sys.stderr)
    body = "\n".join(out)
    tool_io.write_text_atomic(os.path.join(a.out, "tables.md"), body)
    print(body)
    return 0


if __name__ == "__main__":
    sys.exit(tool_io.run_main(PROG, main, sys.argv[1:]))
