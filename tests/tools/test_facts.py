#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""The simulator's facts, and the tools that read them, against independent
sources (issue 18): `smc_sitl --describe` / `smc_mc --describe` against what
the programs do (a log's header, a runs CSV's header, --list-keys,
--print-scenario) and against the C sources (the core's enum smc_law and
smc_law_base, sitl_controllers.def, sitl_mc_keys.def, smc_params.def); then every
tool that uses a fact against the binary. A tool or binary that changes
alone fails here.

usage: test_facts.py SMC_SITL SMC_MC SOURCE_DIR WORK_DIR
"""
import configparser
import json
import math
import os
import re
import shutil
import subprocess
import sys
import unittest

SITL, MC, SRC, WORK = (os.path.abspath(x) for x in sys.argv[1:5])
del sys.argv[1:5]
TOOLS = os.path.join(SRC, "tools")
STAB = os.path.join(SRC, "sw", "airborne", "modules", "stabilization")
os.environ["SMC_SITL"] = SITL
sys.path.insert(0, TOOLS)
import sitl_facts  # noqa: E402


def describe(exe):
    p = subprocess.run([exe, "--describe"], stdout=subprocess.PIPE, universal_newlines=True, check=True)
    return json.loads(p.stdout)


def read(*parts):
    with open(os.path.join(SRC, *parts)) as f:
        return f.read()


def core_enum():
    """{law name: number} of enum smc_law (smc_config.h), the core's own text."""
    return {m.group(1).lower(): int(m.group(2))
            for m in re.finditer(r"^\s*SMC_LAW_([A-Z_]+) = (\d+),", read(STAB, "smc_config.h"), re.M)}


def core_base():
    """{observer or incremental law: base law} of smc_law_base (smc_config.h)."""
    return {a.lower(): b.lower() for a, b in
            re.findall(r"case SMC_LAW_([A-Z_]+): return SMC_LAW_([A-Z_]+);", read(STAB, "smc_config.h"))}


def same(a, b):
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return a == b or (math.isinf(a) and math.isinf(b) and (a > 0) == (b > 0))
    return a == b


D = describe(SITL)


class Binary(unittest.TestCase):
    """--describe against what the programs do and the C sources."""

    def test_mc_describes_the_same(self):
        m = describe(MC)
        self.assertEqual(m["program"], "smc_mc")
        for k in D:
            if k != "program":
                self.assertEqual(m[k], D[k], k)
        self.assertEqual(m["runs_columns"][-1]["name"], "crc32")

    def test_laws_are_the_registry_and_the_core(self):
        rows = re.findall(r'^SITL_LAW\(\s*\w+,\s*"(\w+)"', read("sw", "sitl", "sitl_controllers.def"), re.M)
        self.assertEqual([x["name"] for x in D["laws"]], rows)
        self.assertEqual([x["id"] for x in D["laws"]], list(range(len(rows))))
        enum, base = core_enum(), core_base()
        core = {x["name"]: x for x in D["laws"] if x["family"] == "sliding_mode"}
        self.assertEqual(sorted(core), sorted(enum))  # every core law flown, none twice
        for name, x in core.items():
            self.assertEqual(x["core_law"], enum[name], name)
            self.assertEqual(x["base"], base.get(name, name), name)
            self.assertEqual(x["observer"], name.endswith("_dob"), name)
        for x in D["laws"]:
            if x["family"] == "baseline":
                self.assertIsNone(x["core_law"], x["name"])

    def test_columns_are_the_logs(self):
        log = os.path.join(WORK, "t.csv")
        subprocess.run([SITL, "--scenario", os.path.join(SRC, "conf", "sitl", "ideal.ini"),
                        "--set", "run.duration=0.01", "--out", log], check=True)
        with open(log) as f:
            header = f.readline().strip().split(",")
        self.assertEqual([c["name"] for c in D["columns"]], header)
        fixed = int(re.search(r"#define SITL_LOG_BASE_COLUMNS (\d+)", read("sw", "sitl", "sitl_log.h")).group(1))
        self.assertEqual([c["fixed"] for c in D["columns"]], [True] * fixed + [False] * (len(header) - fixed))

    def test_runs_columns_are_the_campaigns(self):
        out = os.path.join(WORK, "runs.csv")
        for f in (out, out + ".meta"):
            if os.path.exists(f):
                os.remove(f)
        subprocess.run([MC, "--scenario", os.path.join(SRC, "conf", "sitl", "ideal.ini"), "--runs", "1",
                        "--set", "run.duration=0.01", "--set", "mc.laws=smc", "--set", "mc.rotor_loss_max=0.1",
                        "--out", out], check=True, stdout=subprocess.DEVNULL)
        with open(out) as f:
            header = f.readline().strip().split(",")
        self.assertEqual([c["name"] for c in describe(MC)["runs_columns"]], header)

    def test_keys_are_list_keys(self):
        p = subprocess.run([SITL, "--list-keys"], stdout=subprocess.PIPE, universal_newlines=True, check=True)
        rows = [line.split("\t") for line in p.stdout.splitlines() if line]
        self.assertEqual([r[0] for r in rows], [k["key"] for k in D["keys"]])
        for r, k in zip(rows, D["keys"]):
            self.assertEqual(r[2], k["unit"], k["key"])
            self.assertEqual(r[3], k["doc"], k["key"])
            if k["default"] is not None:
                want = sitl_facts.number(k["default"])
                got = r[1] if isinstance(want, str) else float(r[1])
                self.assertTrue(same(got, want), "%s: --list-keys %r, --describe %r" % (k["key"], r[1], want))

    def test_resolved_is_print_scenario(self):
        empty = os.path.join(WORK, "empty.ini")
        open(empty, "w").close()
        p = subprocess.run([SITL, "--scenario", empty, "--print-scenario"], stdout=subprocess.PIPE,
                           universal_newlines=True, check=True)
        cp = configparser.ConfigParser(interpolation=None)
        cp.optionxform = str
        cp.read_string(p.stdout)
        n = 0
        for k in D["keys"]:
            sec, name = k["key"].split(".", 1)
            if not cp.has_option(sec, name) or k["resolved"] is None:
                continue
            text, want = cp.get(sec, name), sitl_facts.number(k["resolved"])
            got = text if isinstance(want, str) else float(text)
            self.assertTrue(same(got, want), "%s: --print-scenario %r, --describe %r" % (k["key"], text, want))
            n += 1
        self.assertGreater(n, 140)  # the test compared the table (145 of 218 keys: not the unset overrides)

    def test_spreads_are_the_mc_table(self):
        rows = re.findall(r'^SITL_MC_KEY\((\w+), ([-+0-9.e]+), ([-+0-9.e]+), ([-+0-9.e]+), "([^"]*)"',
                          read("sw", "sitl", "sitl_mc_keys.def"), re.M)
        self.assertEqual(len(rows), len(D["mc_spreads"]))
        for (name, d, lo, hi, unit), s in zip(rows, D["mc_spreads"]):
            self.assertEqual((s["name"], s["key"], s["unit"]), (name, "mc." + name, unit))
            self.assertEqual((s["default"], s["min"], s["max"]), (float(d), float(lo), float(hi)), name)

    def test_plant_defaults_are_the_keys(self):
        plant = {k["key"][6:]: k["default"] for k in D["keys"] if k["key"].startswith("plant.") and
                 k["type"] == "double"}
        self.assertEqual(D["plant_defaults"], plant)
        self.assertEqual(D["period_s"], 0.002)


class Tools(unittest.TestCase):
    """Every tool that uses a fact agrees with the binary."""

    def test_smc_design(self):
        import smc_design as sd
        names = [x["name"] for x in D["laws"]]
        self.assertTrue(set(sd.laws()) <= set(names))
        enum = core_enum()
        for law, n in sd.airframe_laws().items():
            self.assertEqual(n, enum[law], law)
        self.assertEqual(sd.dob_base(), {k: v for k, v in core_base().items() if k.endswith("_dob")})
        v = sd.vehicle_defaults()
        cp = configparser.ConfigParser(inline_comment_prefixes=("#", ";"), strict=False)
        cp.read(os.path.join(SRC, "conf", "sitl", "mc_paper.ini"))
        for k in ("m", "L", "Jxx", "Jyy", "Jzz", "c", "g", "kT", "kM", "motor_tau", "T_max"):
            want = float(cp.get("plant", k)) if cp.has_option("plant", k) else sitl_facts.number(
                D["plant_defaults"][k])
            self.assertEqual(v[k], want, k)
        self.assertEqual(v["dt"], D["period_s"])

    def test_plot_sitl(self):
        import plot_sitl
        cols, dt = plot_sitl.facts()
        log = os.path.join(WORK, "t.csv")
        with open(log) if os.path.exists(log) else open(os.devnull) as f:
            header = f.readline().strip().split(",")
        if header != [""]:
            self.assertEqual(cols, header[:len(cols)])
        self.assertEqual(dt, 0.002)
        self.assertIn("sigma3", cols)

    def test_smc_tune(self):
        import smc_tune
        self.assertEqual(smc_tune.rule_of(), {k: v for k, v in core_base().items() if not k.endswith("_dob")})
        # The free keys' start points, as the tuner's design start writes them:
        # the binary's defaults, the scenario's rotor lag, or a deliberate number.
        import types
        ini = os.path.join(SRC, "conf", "sitl", "mc_paper.ini")
        p = subprocess.run([SITL, "--scenario", ini, "--print-scenario"], stdout=subprocess.PIPE,
                           universal_newlines=True, check=True)
        cp = configparser.ConfigParser(interpolation=None)
        cp.read_string(p.stdout)
        lag = float(cp.get("plant", "motor_tau"))
        defaults = {k["key"]: k["default"] for k in D["keys"]}
        n = 0
        for law, keys in smc_tune.EXTRA_KEYS.items():
            start = dict(smc_tune.design_start(types.SimpleNamespace(scenario=ini), law, smc_tune.CHATTER_TOTAL))
            for key, how, per_axis in keys:
                for k in (["%s_%s" % (key, ax) for ax in ("phi", "theta", "psi")] if per_axis else [key]):
                    if how == smc_tune.DEFAULT:
                        want = defaults[key]
                    elif how == smc_tune.ROTOR_LAG:
                        want = lag
                    else:
                        # only the filter that is off by default (0) starts at a number of the tuner's
                        self.assertEqual((key, defaults[key]), ("indi.rate_lp_hz", 0),
                                         "%s of %s: the tuner starts at its own %r, the binary's default is %r"
                                         % (key, law, how, defaults[key]))
                        want = how
                    self.assertEqual(start[k], want, "%s of %s: the tuner starts at %r, the binary says %r"
                                     % (k, law, start[k], want))
                    n += 1
        self.assertEqual(n, 3 + 12 + 2 + 2)

    def test_equivalent_gains(self):
        import equivalent_gains as eg
        vals, sw = eg.core_defaults()
        text = read(STAB, "smc_params.def")  # the gains' table: DEF is the 6th column of a row
        for k, (v, _) in vals.items():
            m = re.search(r'^SMC_PARAM\(%s, \w+, \w+, \w+, "[^"]*", ([-+0-9.eE]+),' % k, text, re.M)
            self.assertIsNotNone(m, k)
            self.assertEqual(v, float(m.group(1)), k)
        self.assertEqual(sw[0], "tanh")
        self.assertEqual(eg.incremental_laws(), tuple(x["name"] for x in D["laws"] if x["incremental"]))

    def test_pid_tuning_check(self):
        import pid_tuning_check as ptc
        k = ptc.constants()
        self.assertEqual(k["P"], tuple(sitl_facts.key_default("pid.p%d" % i) for i in (1, 2, 3)))
        self.assertEqual(k["DT"], D["period_s"])
        m, c = D["plant_defaults"]["m"], D["plant_defaults"]["c"]
        self.assertEqual(k["J"], D["plant_defaults"]["Jxx"] + m * c * c)

    def test_mc_report_columns(self):
        import mc_report
        mc_report.SMC_MC = MC
        runs = describe(MC)["runs_columns"]
        cols = [c["name"] for c in runs]
        # the drawn parameters: the columns between seed and status, then the fault columns before crc32
        drawn, faults, units = mc_report.facts()
        self.assertEqual(drawn, cols[cols.index("seed") + 1:cols.index("status")])
        self.assertEqual(faults, cols[cols.index("chattering_psi") + 1:-1])
        for col in [m[0] for m in mc_report.METRICS] + mc_report.BOXES:
            self.assertEqual([c["role"] for c in runs if c["name"] == col], ["metric"], col)
            self.assertEqual(mc_report.unit(col), {c["name"]: c["unit"] for c in runs}[col], col)

    def test_runs_roles_are_the_csv_writers(self):
        # The role of each runs column against the accessor that writes it (mc_csv.c's table).
        role = {"g_law": "key", "g_run": "key", "g_seed": "key", "g_draw": "drawn", "g_status": "outcome",
                "g_diverged": "outcome", "g_metric": "metric", "g_fault": "fault"}
        rows = re.findall(r'\{"(\w+)", "[^"]*", (g_\w+), \d+\}', read("sw", "sitl", "mc", "mc_csv.c"))
        runs = describe(MC)["runs_columns"]
        self.assertEqual([(c["name"], c["role"]) for c in runs],
                         [(n, role[g]) for n, g in rows] + [("crc32", "check")])

    def test_report_reads_the_binary(self):
        # A runs CSV of this smc_mc through mc_report.py: every drawn column in its table.
        out = os.path.join(WORK, "runs.csv")
        rep = os.path.join(WORK, "report")
        p = subprocess.run([sys.executable, os.path.join(TOOLS, "mc_report.py"), "--runs", out, "--out", rep,
                            "--smc-mc", MC], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(os.path.join(rep, "summary.md")) as f:
            text = f.read()
        for c in describe(MC)["runs_columns"]:
            if c["role"] in ("drawn", "fault"):
                self.assertIn("\n| %s | " % c["name"], text, c["name"])

    def test_law_selections(self):
        # The tools that fly a chosen set of laws name laws of the registry.
        import model_error_cost
        import pid_tuning_check
        names = {x["name"] for x in D["laws"]}
        for tool in (model_error_cost, pid_tuning_check):
            self.assertLessEqual(set(tool.LAWS), names, tool.__name__)

    def test_identify_demo_nominal(self):
        import identify_demo
        mass, nom = identify_demo.nominal(SITL)
        self.assertEqual(mass, D["plant_defaults"]["m"])  # identify.ini keeps the default mass
        for k in ("Jxx", "Jyy", "Jzz"):
            self.assertEqual(nom[k], D["plant_defaults"][k], k)

    def test_tuning_report_family(self):
        sliding = {x["name"] for x in D["laws"] if x["family"] == "sliding_mode"}
        self.assertEqual(sliding, set(core_enum()))


if __name__ == "__main__":
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    unittest.main(verbosity=2)
