#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Unit tests of tools/smc_design.py: the rule's closed forms recomputed by
hand on a made-up vehicle (not the paper's), invariants of the designed
gains, bad input, and (given smc_sitl) that its INI block loads.

usage: test_smc_design.py TOOLS_DIR [SMC_SITL CONF_DIR]"""

import math
import os
import contextlib
import io
import subprocess
import types
import sys
import tempfile
import unittest

TOOLS = sys.argv[1] if len(sys.argv) > 1 else "tools"
SITL = sys.argv[2] if len(sys.argv) > 2 else None
CONF = sys.argv[3] if len(sys.argv) > 3 else None
sys.path.insert(0, TOOLS)
import smc_design as sd  # noqa: E402

SQPI = math.sqrt(math.pi)


def vehicle(**kw):
    v = sd.vehicle_defaults()
    v.update(m=1.0, L=0.25, Jxx=0.01, Jyy=0.02, Jzz=0.03, c=0.05, g=10.0, kT=1e-5, kM=2e-7,
             motor_tau=0.05, T_min=0.5, T_max=5.0, gyro_noise=0.1, att_noise=0.0, dt=0.002,
             J_spread=0.2, c_spread=0.4, kT_spread=0.1, kM_spread=0.1, d_ext=0.0, angle=30.0,
             chatter=0.3, separation=5.0, margin=2.0, f_max=2.0, alpha=11, beta=13)
    v.update(kw)
    return v


class ClosedForms(unittest.TestCase):
    def setUp(self):
        self.v = vehicle()
        self.J = (0.01 + 0.0025, 0.02 + 0.0025, 0.03)
        self.sw = 0.1 * math.pi / 180.0

    def test_inertia_and_authority(self):
        for a, b in zip(sd.jprime(self.v), self.J):
            self.assertAlmostEqual(a, b, places=15)
        U = sd.torque_authority(self.v)
        self.assertAlmostEqual(U[0], math.sqrt(0.5) * 0.25 * 2 * 4.5, places=12)
        self.assertAlmostEqual(U[2], 0.02 * 2 * 4.5, places=12)

    def test_noise_limit_without_attitude_noise(self):
        # att_noise = 0: J' (2/sqrt(pi)) / dt * a w sigma_w = C / 3  ->  w = C dt sqrt(pi) / (6 J' a sigma_w)
        for fam, a in (("sm", 2.0), ("pid", 2.5)):
            for i, w in enumerate(sd.w_noise(self.v, fam)):
                self.assertAlmostEqual(w, 0.3 * 0.002 * SQPI / (6 * self.J[i] * a * self.sw), places=9)

    def test_noise_limit_quadratic(self):
        v = vehicle(att_noise=0.02)
        sa = 0.02 * math.pi / 180.0
        for i, w in enumerate(sd.w_noise(v, "sm")):
            lhs = self.J[i] * 2 / SQPI / 0.002 * math.sqrt((2 * w * self.sw) ** 2 + (w * w * sa) ** 2)
            self.assertAlmostEqual(lhs, 0.1, places=9)

    def test_bandwidth_is_the_smallest_limit(self):
        w = sd.bandwidth(self.v, "sm")
        wl = 1 / (5 * 0.05)
        U = sd.torque_authority(self.v)
        for i in range(3):
            wn = 0.3 * 0.002 * SQPI / (6 * self.J[i] * 2 * self.sw)
            wa = math.sqrt(0.5 * U[i] / (self.J[i] * math.pi / 6))
            self.assertAlmostEqual(w[i], min(wl, wn, wa), places=9)
        # a quieter gyro moves roll to the rotor-lag limit
        self.assertAlmostEqual(sd.bandwidth(vehicle(gyro_noise=0.001), "sm")[0], wl, places=12)

    def test_uncertainty_bound(self):
        w = [3.0, 2.0, 1.0]
        D = sd.uncertainty_bound(self.v, w)
        phib = math.pi / 6
        rp = 0.2 / 0.8 + 0.1 / 0.9
        self.assertAlmostEqual(D[0], 1 * 10 * 0.05 * 0.4 * 0.5 / self.J[0] + rp * 9 * phib, places=9)
        self.assertAlmostEqual(D[1], 1 * 10 * 0.05 * 0.4 * 0.5 / self.J[1] + rp * 4 * phib, places=9)
        self.assertAlmostEqual(D[2], (0.25 + 0.1 / 0.9) * 1 * phib, places=9)
        self.assertAlmostEqual(sd.uncertainty_bound(vehicle(d_ext=0.01), w)[2] - D[2], 0.01 / 0.03, places=9)


class DesignedGains(unittest.TestCase):
    def setUp(self):
        self.v = vehicle()
        self.g = sd.design(self.v)
        self.w = sd.bandwidth(self.v, "sm")
        self.D = sd.uncertainty_bound(self.v, self.w)

    def test_smc(self):
        g = self.g["smc"]
        for i in range(3):
            self.assertAlmostEqual(g["lam"][i], self.w[i])
            self.assertAlmostEqual(g["mu"][i] / g["phi_bl"], self.w[i])   # linear gain = bandwidth
            self.assertGreaterEqual(g["mu"][i], 2.0 * self.D[i] * (1 - 1e-12))  # authority >= margin D
        self.assertAlmostEqual(min(g["mu"][i] / (2 * self.D[i]) for i in range(3)), 1.0)  # tight on one axis
        self.assertNotAlmostEqual(g["mu"][0], g["mu"][2])  # roll and yaw differ

    def test_ntsmc_double_pole(self):
        g = self.g["ntsmc"]
        r = 13 / 11
        for i in range(3):
            k = 11 / (g["xi"][i] * 13)
            s1 = k + g["mu"][i] / (r * g["phi_bl"])
            p = k * g["mu"][i] / g["phi_bl"]
            self.assertAlmostEqual(s1, 2 * self.w[i], places=9)
            self.assertAlmostEqual(p, self.w[i] ** 2, places=9)
            self.assertGreaterEqual(k * g["mu"][i], 2.0 * self.D[i] * (1 - 1e-12))

    def test_svntsmc_keeps_authority_at_f_max(self):
        nt, sv = self.g["ntsmc"], self.g["svntsmc"]
        for i in range(3):
            self.assertAlmostEqual(sv["mu"][i] / 2.0, nt["mu"][i])
            self.assertAlmostEqual(sv["mu"][i] / sv["phi_bl"], nt["mu"][i] / nt["phi_bl"])
        self.assertEqual(sv["f_max"], 2.0)

    def test_dob_residual_and_observer(self):
        d, nt = self.g["ntsmc_dob"], self.g["ntsmc"]
        for i in range(3):
            self.assertAlmostEqual(d["dob_L"][i], min(3 * self.w[i], 1 / 0.05, 1.9 / 0.002))
            self.assertLess(d["dob_L"][i] * 0.002, 2.0)
        self.assertLess(d["phi_bl"], nt["phi_bl"])  # the observer takes part of the bound

    def test_baselines(self):
        wp = sd.bandwidth(self.v, "pid")
        for i in range(3):
            self.assertEqual(self.g["pid"]["p1"][i], wp[i])
            self.assertEqual(self.g["pid"]["p3"][i], wp[i] / 2)
            wi = sd.bandwidth(self.v, "indi")[i]
            self.assertAlmostEqual(self.g["indi"]["kp"][i], wi * wi)
            self.assertAlmostEqual(self.g["indi"]["kd"][i], 2 * wi)
        self.assertAlmostEqual(self.g["indi"]["filt_hz"], 1 / (2 * math.pi * 0.05))
        # noise-limited PID fills the budget exactly (kd = 2.5 w, kp = 2 w^2, att_noise = 0)
        kd = [2.5 * x for x in wp]
        kp = [2 * x * x for x in wp]
        self.assertAlmostEqual(sd.chattering_estimate(self.v, kd, kp), 0.3, places=9)

    def test_blocks(self):
        ini = sd.ini_block(self.g)
        for law in sd.LAWS:
            self.assertIn("[law.%s]" % law, ini)
        self.assertIn("ctrl.lambda_psi = %.6g" % self.w[2], ini)
        xml = sd.airframe_block("ntsmc_dob", self.g["ntsmc_dob"], self.v)
        self.assertIn('<define name="LAW" value="4"/>', xml)
        self.assertIn('<define name="DOB_L_PSI" value="%.6g"/>' % self.g["ntsmc_dob"]["dob_L"][2], xml)
        with self.assertRaises(sd.DesignError):
            sd.airframe_block("pid", self.g["pid"], self.v)


class FromSection(unittest.TestCase):
    def test_round_trip(self):
        # design -> [law.NAME] text -> parsed back -> same airframe defines
        v = vehicle()
        g = sd.design(v)
        for law in ("smc", "ntsmc_dob", "svntsmc"):
            pairs = sd.smc_campaign.parse_section(sd.ini_block(g, [law]), law)
            back = sd.airframe_block(law, sd.gains_from_section(pairs), v).splitlines()
            direct = sd.airframe_block(law, g[law], v).splitlines()
            self.assertEqual(back, [direct[0]] + direct[2:])  # minus the design comment

    def test_all_axes_key_and_refusals(self):
        g = sd.gains_from_section([("ctrl.phi_bl", 2.0), ("ctrl.mu", 5.0), ("ctrl.mu_psi", 3.0)])
        self.assertEqual(g["mu"], [5.0, 5.0, 3.0])
        with self.assertRaises(sd.DesignError):
            sd.gains_from_section([("ctrl.phi_bl", 2.0), ("ctrl.mu_phi", 5.0)])
        with self.assertRaises(sd.DesignError):
            sd.gains_from_section([("pid.p1", 5.0)])


class BadInput(unittest.TestCase):
    def test_refused(self):
        for kw, name in ((dict(Jxx=-1.0), "Jxx"), (dict(c_spread=1.0), "c_spread"), (dict(alpha=12), "alpha"),
                         (dict(T_min=6.0), "T_min"), (dict(margin=1.0), "margin"),
                         (dict(motor_tau=float("nan")), "motor_tau")):
            with self.assertRaises(sd.DesignError) as cm:
                sd.design(vehicle(**kw))
            self.assertIn(name, str(cm.exception))

    def test_cli_exit_code(self):
        p = subprocess.run([sys.executable, os.path.join(TOOLS, "smc_design.py"), "--Jxx", "0"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn("Jxx = 0", p.stderr)
        self.assertEqual(p.stdout, "")


EXTREMES = ("0", "-1", "nan", "inf", "-inf", "1e39", "1e-39", "1e300", "1e-300", "abc", "")


def run_cli(*args):
    """smc_design's main in this process (as its command line: exit code, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = sd.main(list(args))
        except SystemExit as e:  # argparse's refusal of a value that is not a number
            rc = e.code
    return types.SimpleNamespace(returncode=rc, stdout=out.getvalue(), stderr=err.getvalue())


class ExtremeInputs(unittest.TestCase):
    """Every numeric option at every extreme: exit 0 with a design whose every
    gain the core takes, or exit 2 and one line; never a traceback, never a
    half-printed design (the issue's --Jxx 1e39 and --f-max 0.5)."""

    def test_named_cases(self):
        p = run_cli("--Jxx", "1e39")
        self.assertEqual((p.returncode, p.stdout), (2, ""), p.stderr)
        self.assertIn("outside the rule's range", p.stderr)
        p = run_cli("--f-max", "0.5")
        self.assertEqual((p.returncode, p.stdout), (2, ""), p.stderr)
        self.assertIn("f_max = 0.5: the slope function's upper bound must be >= 1", p.stderr)

    def test_every_option(self):
        accepted = []
        for k in sd.vehicle_defaults():
            for x in EXTREMES:
                p = run_cli("--" + k.replace("_", "-"), x, "--format", "ini")
                ctx = "--%s %s: exit %d, stderr %r" % (k, x, p.returncode, p.stderr[-300:])
                self.assertNotIn("Traceback", p.stderr, ctx)
                self.assertIn(p.returncode, (0, 2), ctx)
                if p.returncode == 2:
                    self.assertEqual(p.stdout, "", ctx)
                    if not p.stderr.startswith("usage:"):  # argparse's own refusal: usage + one line
                        self.assertEqual(len(p.stderr.strip().splitlines()), 1, ctx)
                else:
                    for line in p.stdout.splitlines():
                        key, eq, val = line.partition(" = ")
                        if eq and not line.startswith("#"):
                            v = float(val)
                            self.assertTrue(v == 0 or sd.FLT_MIN <= abs(v) <= sd.FLT_MAX, ctx + " " + line)
                    accepted.append((k, x, p.stdout))
        self.assertTrue(accepted)  # some extremes are in range (e.g. --chatter 1e300)
        if SITL is not None:
            for k, x, text in accepted[:6]:
                refused = sections_refused(text)
                self.assertEqual(refused, [], "--%s %s: the core refuses %s" % (k, x, refused))


def sections_refused(text, laws=sd.LAWS):
    """The laws whose [law.NAME] section of text smc_sitl refuses (each flown 1 tick)."""
    with open(os.path.join(CONF, "paper.ini")) as f:
        base = f.read()
    with tempfile.NamedTemporaryFile("w", suffix=".ini", delete=False) as f:
        f.write(base + "\n" + text)
    bad = []
    try:
        for law in laws:
            p = subprocess.run([SITL, "--scenario", f.name, "--set", "run.law=" + law, "--set",
                                "run.duration=0.002", "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               universal_newlines=True)
            if p.returncode != 0:
                bad.append("%s (%s)" % (law, p.stderr.strip()))
    finally:
        os.remove(f.name)
    return bad


@unittest.skipIf(SITL is None, "no smc_sitl given")
class LoadsInTheSitl(unittest.TestCase):
    def test_every_law_section_flies(self):
        self.assertEqual(sections_refused(sd.ini_block(sd.design(sd.vehicle_defaults()))), [])

    def test_ini_block_loads(self):
        text = sd.ini_block(sd.design(sd.vehicle_defaults()))
        with open(os.path.join(CONF, "paper.ini")) as f:
            base = f.read()
        with tempfile.NamedTemporaryFile("w", suffix=".ini", delete=False) as f:
            f.write(base + "\n" + text)
        try:
            p = subprocess.run([SITL, "--scenario", f.name, "--print-scenario"], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, universal_newlines=True)
        finally:
            os.remove(f.name)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("[law.svntsmc_dob]", p.stdout)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=1)
