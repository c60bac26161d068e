#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""tools/paired_stats.py against known distributions: the bootstrap interval
of a normal sample's median has the width the asymptotic formula gives and
covers the true median about 95 % of the time; a paired difference with a
known sign is found with that sign, also where unpaired intervals overlap;
lost draws (NaN) are counted, not averaged.

usage: test_paired_stats.py TOOLS_DIR"""

import math
import os
import sys
import unittest

TOOLS = sys.argv.pop(1)
sys.path.insert(0, TOOLS)
import numpy as np  # noqa: E402
import paired_stats as ps  # noqa: E402


class Bootstrap(unittest.TestCase):
    def test_interval_widths_of_a_normal_sample(self):
        # mean of N(0,1): sd 1/sqrt(n); median: sqrt(pi/2)/sqrt(n) (asymptotic); 95 % width 2*1.96 sd.
        # The median's bootstrap is coarse (few distinct order statistics): averaged over 20 samples.
        n = 400
        rng = np.random.default_rng(7)
        x = rng.standard_normal(n)
        est, lo, hi = ps.bootstrap(x, "mean", b=4000, seed=3)
        self.assertAlmostEqual(est, float(np.mean(x)), places=12)
        self.assertLess(abs((hi - lo) / (2 * 1.96 / math.sqrt(n)) - 1.0), 0.1, hi - lo)
        widths = []
        for t in range(20):
            est, lo, hi = ps.bootstrap(rng.standard_normal(n), "median", b=1000, seed=t)
            self.assertTrue(lo <= est <= hi)
            widths.append(hi - lo)
        width = 2 * 1.96 * math.sqrt(math.pi / 2) / math.sqrt(n)
        self.assertLess(abs(np.mean(widths) / width - 1.0), 0.15, (np.mean(widths), width))

    def test_coverage_of_the_p95_of_an_exponential(self):
        # true p95 of Exp(1) is ln 20; a 95 % interval should cover it 85-99 % of the time
        true = math.log(20.0)
        rng = np.random.default_rng(11)
        hits = 0
        trials = 120
        for t in range(trials):
            _, lo, hi = ps.bootstrap(rng.exponential(size=200), "p95", b=400, seed=t)
            hits += lo <= true <= hi
        self.assertTrue(0.85 * trials <= hits <= trials - 1, hits)

    def test_deterministic(self):
        x = np.arange(50.0)
        self.assertEqual(ps.bootstrap(x, "p95", seed=5), ps.bootstrap(x, "p95", seed=5))


class Paired(unittest.TestCase):
    def test_known_sign_where_unpaired_intervals_overlap(self):
        rng = np.random.default_rng(1)
        z = rng.lognormal(0.0, 1.0, size=200)  # the draws: a wide spread shared by both controllers
        a, b = z, z * 1.05 + 0.01  # b is worse on every draw by 5 % + 0.01
        _, alo, ahi = ps.bootstrap(a, "median")
        _, blo, bhi = ps.bootstrap(b, "median")
        self.assertTrue(blo < ahi, "the unpaired intervals should overlap here")
        est, lo, hi = ps.paired(a, b, "median")
        self.assertLess(hi, 0.0, (lo, hi))
        self.assertAlmostEqual(est, float(np.median(a) - np.median(b)), places=12)
        self.assertEqual(ps.verdict(est, lo, hi), "a")
        est, lo, hi = ps.paired(b, a, "p95")
        self.assertGreater(lo, 0.0)
        self.assertEqual(ps.verdict(est, lo, hi), "b")

    def test_ratio(self):
        z = np.random.default_rng(2).lognormal(size=300)
        est, lo, hi = ps.paired(0.5 * z, z, "p95", ratio=True)
        self.assertAlmostEqual(est, 0.5, places=12)
        self.assertAlmostEqual(lo, 0.5, places=12)
        self.assertAlmostEqual(hi, 0.5, places=12)

    def test_equal_controllers_no_claim(self):
        z = np.random.default_rng(3).standard_normal(200)
        est, lo, hi = ps.paired(z, z.copy(), "median")
        self.assertEqual((est, lo, hi), (0.0, 0.0, 0.0))
        self.assertEqual(ps.verdict(est, lo, hi), "no claim")
        w = np.random.default_rng(4).standard_normal(200)
        est, lo, hi = ps.paired(z, w, "median")  # independent, same distribution
        self.assertTrue(lo < 0 < hi)
        self.assertEqual(ps.verdict(est, lo, hi), "no claim")

    def test_lost_draws_are_counted(self):
        a = np.ones(200)
        b = np.ones(200)
        b[:8] = np.nan  # 8 lost draws
        self.assertEqual(ps.statistic(b, "median"), 1.0)  # over the completed draws
        est, lo, hi = ps.paired(a, b, "lost")
        self.assertEqual(est, -8.0)
        self.assertLess(hi, 0.0)
        self.assertGreater(lo, -20.0)

    def test_bad_input(self):
        with self.assertRaises(ValueError):
            ps.paired(np.ones(3), np.ones(4), "median")
        with self.assertRaises(ValueError):
            ps.bootstrap(np.ones(3), "mode")
        with self.assertRaises(ValueError):
            ps.bootstrap(np.array([]), "median")


if __name__ == "__main__":
    unittest.main(verbosity=2)
