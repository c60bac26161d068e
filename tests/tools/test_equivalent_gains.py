#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Unit tests of tools/equivalent_gains.py (CONTROL_SPEC 4.7.5): the closed
forms recomputed by hand, the key priorities (defaults < [ctrl] < [law.X] <
--set, per-axis over all-axes), bad input, and (given smc_sitl) the claim
itself: ismc inside its boundary layer and INDI with the printed gains fly
the same torques.

usage: test_equivalent_gains.py TOOLS_DIR [SMC_SITL CONF_DIR]"""

import csv
import math
import os
import subprocess
import sys
import tempfile
import unittest

TOOLS = sys.argv[1] if len(sys.argv) > 1 else "tools"
SITL = sys.argv[2] if len(sys.argv) > 2 else None
CONF = sys.argv[3] if len(sys.argv) > 3 else None
sys.path.insert(0, TOOLS)
import equivalent_gains as eg  # noqa: E402

TOOL = os.path.join(TOOLS, "equivalent_gains.py")


def run_tool(*args):
    p = subprocess.run([sys.executable, TOOL] + list(args), capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def parse(out):
    vals = {}
    for line in out.splitlines():
        if "=" in line and not line.startswith("#"):
            k, v = line.split("=", 1)
            vals[k.strip()] = float(v)
    return vals


class ClosedForms(unittest.TestCase):
    def test_ismc_by_hand(self):
        rc, out, err = run_tool("--set", "ctrl.lambda=4", "--set", "ctrl.mu=10", "--set", "ctrl.phi_bl=2",
                                "--set", "ctrl.lambda_psi=3", "--set", "ctrl.mu_theta=7",
                                "--set", "ctrl.incr_wn=62.83185307", "--set", "ctrl.incr_zeta=0.9",
                                "--set", "ctrl.incr_act_tau=0.03")
        self.assertEqual(rc, 0, err)
        v = parse(out)
        # kp = lambda mu / Phi, kd = lambda + mu / Phi
        self.assertAlmostEqual(v["indi.kp_phi"], 4 * 10 / 2, places=9)
        self.assertAlmostEqual(v["indi.kd_phi"], 4 + 10 / 2, places=9)
        self.assertAlmostEqual(v["indi.kp_theta"], 4 * 7 / 2, places=9)
        self.assertAlmostEqual(v["indi.kd_theta"], 4 + 7 / 2, places=9)
        self.assertAlmostEqual(v["indi.kp_psi"], 3 * 10 / 2, places=9)
        self.assertAlmostEqual(v["indi.kd_psi"], 3 + 10 / 2, places=9)
        self.assertAlmostEqual(v["indi.filt_hz"], 10.0, places=7)
        self.assertEqual(v["indi.filt_zeta"], 0.9)
        self.assertEqual(v["indi.act_tau"], 0.03)

    def test_defaults_are_the_cores(self):
        # the paper's lambda 5, mu 6, Phi 1: the INDI baseline's own defaults kp 30, kd 11
        rc, out, err = run_tool()
        self.assertEqual(rc, 0, err)
        v = parse(out)
        for a in eg.AXES:
            self.assertAlmostEqual(v["indi.kp_" + a], 30.0, places=9)
            self.assertAlmostEqual(v["indi.kd_" + a], 11.0, places=9)
        self.assertAlmostEqual(v["indi.filt_hz"], 8.0, places=6)
        self.assertEqual(v["indi.act_tau"], -1.0)  # the plant's nominal lag, as the law's default

    def test_intsmc_secant(self):
        rc, out, err = run_tool("--law", "intsmc", "--edot-ref", "0.4", "--set", "ctrl.xi=0.2",
                                "--set", "ctrl.mu=3", "--set", "ctrl.phi_bl=0.5", "--set", "ctrl.alpha=5",
                                "--set", "ctrl.beta=7")
        self.assertEqual(rc, 0, err)
        v = parse(out)
        r = 7 / 5
        k = 1 / (0.2 * r)
        self.assertAlmostEqual(v["indi.kp_phi"], k * 3 / 0.5, places=7)
        # the secant of k sig(edot)^(2-r) + (k mu / Phi) xi sig(edot)^r at |edot| = 0.4
        R = 0.4
        secant = (k * R ** (2 - r) + k * 3 / 0.5 * 0.2 * R ** r) / R
        self.assertAlmostEqual(v["indi.kd_phi"], secant, places=7)

    def test_priorities(self):
        with tempfile.TemporaryDirectory() as d:
            ini = os.path.join(d, "s.ini")
            with open(ini, "w") as f:
                f.write("[run]\nswitch = tanh\n[ctrl]\nlambda = 2\nmu = 8\nphi_bl = 4\n"
                        "[law.ismc]\nctrl.mu_phi = 12\nindi.kp = 99\n")
            rc, out, err = run_tool("--ini", ini)
            self.assertEqual(rc, 0, err)
            v = parse(out)
            self.assertAlmostEqual(v["indi.kp_phi"], 2 * 12 / 4)   # [law.ismc] per axis
            self.assertAlmostEqual(v["indi.kp_theta"], 2 * 8 / 4)  # [ctrl]
            rc, out, err = run_tool("--ini", ini, "--set", "ctrl.mu_phi=20")
            self.assertAlmostEqual(parse(out)["indi.kp_phi"], 2 * 20 / 4)  # --set last
            # a per-axis key beats the all-axes key whatever the layer
            rc, out, err = run_tool("--ini", ini, "--set", "ctrl.mu=40")
            v = parse(out)
            self.assertAlmostEqual(v["indi.kp_phi"], 2 * 12 / 4)
            self.assertAlmostEqual(v["indi.kp_psi"], 2 * 40 / 4)


class BadInput(unittest.TestCase):
    def check(self, args, text):
        rc, out, err = run_tool(*args)
        self.assertEqual(rc, 2, (out, err))
        self.assertEqual(out, "")
        self.assertIn(text, err)

    def test_refusals(self):
        self.check(["--set", "ctrl.mu_theta=-1"], "ctrl.mu_theta = -1 (--set): must be > 0")
        self.check(["--set", "ctrl.phi_bl=0"], "ctrl.phi_bl = 0 (--set): must be > 0")
        self.check(["--set", "ctrl.mu=abc"], "ctrl.mu = 'abc' (--set): not a number")
        self.check(["--set", "ctrl.mu=inf"], "not finite")
        self.check(["--set", "ctrl.mu"], "expected KEY=VALUE")
        self.check(["--set", "run.switch=sign"], "sign switch has no boundary layer")
        self.check(["--set", "run.switch=tan"], "run.switch = 'tan' (--set): sign or tanh")
        self.check(["--law", "intsmc"], "give --edot-ref")
        self.check(["--law", "intsmc", "--edot-ref", "-1"], "--edot-ref -1.0")
        self.check(["--law", "intsmc", "--edot-ref", "1", "--set", "ctrl.beta=23"], "need alpha < beta < 2 alpha")
        self.check(["--ini", "/nonexistent/x.ini"], "cannot read /nonexistent/x.ini")
        self.check(["--set", "ctrl.incr_act_tau=-0.1"], "ctrl.incr_act_tau = -0.1 (--set): must be >= 0")
        with tempfile.TemporaryDirectory() as d:
            ini = os.path.join(d, "s.ini")
            with open(ini, "w") as f:
                f.write("[ctrl]\nmu = 3\n")
            self.check(["--ini", ini], "no section [law.ismc]")
            with open(ini, "w") as f:
                f.write("garbage\n")
            self.check(["--ini", ini], "not an INI file")


def read_cols(path, cols):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {c: [float(r[c]) for r in rows] for c in cols}


@unittest.skipIf(SITL is None, "no smc_sitl given")
class FliesLikeIndi(unittest.TestCase):
    def test_ismc_in_its_layer_is_indi(self):
        # a wide boundary layer keeps tanh linear; the rig with real rotor lag
        law = ["--set", "ctrl.phi_bl=100", "--set", "ctrl.mu=600", "--set", "ctrl.lambda=5",
               "--set", "ctrl.lambda_theta=8", "--set", "ctrl.incr_wn=50", "--set", "ctrl.incr_zeta=0.8"]
        rc, out, err = run_tool(*law)
        self.assertEqual(rc, 0, err)
        indi = []
        for k, v in parse(out).items():
            indi += ["--set", "%s=%r" % (k, v)]
        base = ["--scenario", os.path.join(CONF, "paper.ini"), "--set", "plant.motor_tau=0.02",
                "--set", "plant.model=full", "--set", "ref.theta=step:3@1"]
        with tempfile.TemporaryDirectory() as d:
            a, b = os.path.join(d, "a.csv"), os.path.join(d, "b.csv")
            subprocess.run([SITL] + base + ["--set", "run.law=ismc", "--out", a] + law, check=True)
            subprocess.run([SITL] + base + ["--set", "run.law=indi", "--out", b] + indi, check=True)
            cols = ("u2", "u3", "u4", "phi", "theta", "sigma1", "sigma2")
            x, y = read_cols(a, cols), read_cols(b, cols)
            # the comparison can fail: INDI with kd_phi 5 % off flies visibly differently
            off = [s if not s.startswith("indi.kd_phi=") else "indi.kd_phi=%r" % (1.05 * parse(out)["indi.kd_phi"])
                   for s in indi]
            subprocess.run([SITL] + base + ["--set", "run.law=indi", "--out", b] + off, check=True)
            z = read_cols(b, ("u2",))
        self.assertLess(max(abs(s) for s in x["sigma1"] + x["sigma2"]), 0.02 * 100)  # tanh linear to 1e-4
        for c in ("u2", "u3", "u4", "phi", "theta"):
            scale = max(abs(v) for v in y[c])
            diff = max(abs(p - q) for p, q in zip(x[c], y[c]))
            # float rounding of two discretisations of one filter, over 5000 ticks
            self.assertLess(diff, 1e-3 * scale, "%s: %g of %g" % (c, diff, scale))
        scale = max(abs(v) for v in y["u2"])
        self.assertGreater(max(abs(p - q) for p, q in zip(x["u2"], z["u2"])), 1e-2 * scale)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
