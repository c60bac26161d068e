/*
 * Copyright (C) 2026 The SMC attitude module authors
 *
 * This file is part of paparazzi.
 *
 * paparazzi is free software; you can redistribute it and/or modify
 * it under the terms of the GNU General Public License as published by
 * the Free Software Foundation; either version 2, or (at your option)
 * any later version.
 *
 * paparazzi is distributed in the hope that it will be useful,
 * but WITHOUT ANY WARRANTY; without even the implied warranty of
 * MERCHANTABILITY or FITNESS FOR A PARTICULAR PURPOSE.  See the
 * GNU General Public License for more details.
 *
 * You should have received a copy of the GNU General Public License
 * along with paparazzi; see the file COPYING.  If not, see
 * <http://www.gnu.org/licenses/>.
 */

/**
 * @file tests/sitl_physics/test_rng.c
 * @brief The ziggurat Gaussian of sitl_rng: the tables' defining relations,
 *        moments, chi-square and Kolmogorov-Smirnov against the normal CDF,
 *        the tail beyond the base strip, independence of successive draws.
 *
 * Statistical bounds are 5 standard errors of the estimate under the null
 * hypothesis (a normal generator), from closed forms: with the fixed seeds
 * the tests are deterministic, and a generator off by more than about
 * 5 standard errors fails.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"

#include "sitl_rng.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static double fdens(double x)
{
  return exp(-0.5 * x * x);
}

/* Standard normal CDF. */
static double Phi(double x)
{
  return 0.5 * erfc(-x / sqrt(2.0));
}

/* The tables' defining relations (tools/gen_ziggurat.py) to 1e-12. */
START_TEST(test_tables)
{
  const double r = sitl_zig_r, v = sitl_zig_v;
  const double *x = sitl_zig_x, *f = sitl_zig_f;
  ck_assert(x[1] == r);
  ck_assert(x[SITL_ZIG_N] == 0.0);
  ck_assert(f[SITL_ZIG_N] == 1.0);
  /* the base strip: the rectangle [0, r] x [0, f(r)] plus the tail */
  const double base = r * fdens(r) + sqrt(M_PI / 2.0) * erfc(r / sqrt(2.0));
  CK_REQUIRE(fabs(base / v - 1.0) < 1e-12, "base strip %.17g vs v %.17g", base, v);
  CK_REQUIRE(fabs(x[0] * fdens(r) / v - 1.0) < 1e-12, "x0 f(r) = %.17g vs v", x[0] * fdens(r));
  double worst = 0.0;
  for (int i = 1; i < SITL_ZIG_N; i++) {
    ck_assert(x[i + 1] < x[i]);
    CK_REQUIRE(fabs(f[i] - fdens(x[i])) <= 1e-15 * fdens(x[i]), "f[%d] = %.17g vs %.17g", i, f[i], fdens(x[i]));
    const double area = x[i] * (f[i + 1] - f[i]);
    worst = fmax(worst, fabs(area / v - 1.0));
    CK_REQUIRE(fabs(area / v - 1.0) < 1e-12, "strip %d area %.17g vs v %.17g", i, area, v);
  }
  /* r of 256 strips (Marsaglia and Tsang 2000: 3.6541528853610088) */
  CK_CLOSE(r, 3.6541528853610088, 1e-15);
  /* the probability that a draw ends in the rectangle test (the fast path):
   * the base strip's r / x0 and strip i's x[i + 1] / x[i], over the strips */
  double fast = r / x[0];
  for (int i = 1; i < SITL_ZIG_N; i++) {
    fast += x[i + 1] / x[i];
  }
  fast /= (double)SITL_ZIG_N;
  printf("ziggurat tables: r = %.16f, v = %.16g, strips' largest relative area error %.2e, "
         "fast-path probability %.4f, acceptance %.5f\n",
         r, v, worst, fast, sqrt(M_PI / 2.0) / ((double)SITL_ZIG_N * v));
  ck_assert(fast > 0.98);
}
END_TEST

/* Mean, variance, skewness and excess kurtosis of 4e6 draws. */
START_TEST(test_moments)
{
  const long n = 4000000;
  struct sitl_rng r;
  sitl_rng_seed(&r, 20261222u, 3u);
  double s1 = 0.0, s2 = 0.0, s3 = 0.0, s4 = 0.0;
  long neg = 0;
  for (long k = 0; k < n; k++) {
    const double x = sitl_rng_gauss(&r);
    CK_FINITE(x);
    s1 += x;
    s2 += x * x;
    s3 += x * x * x;
    s4 += x * x * x * x;
    neg += (x < 0.0);
  }
  const double dn = (double)n;
  const double m = s1 / dn, m2 = s2 / dn, m3 = s3 / dn, m4 = s4 / dn;
  printf("moments of %ld draws: mean %.2e, E x^2 %.6f, E x^3 %.2e, E x^4 - 3 %.2e, negative %.6f\n", n, m, m2, m3,
         m4 - 3.0, (double)neg / dn);
  /* standard errors of the raw moments of N(0, 1): sqrt(Var x^k / n),
   * Var x = 1, Var x^2 = 2, Var x^3 = 15, Var x^4 = 105 - 9 = 96 */
  CK_REQUIRE(fabs(m) < 5.0 * sqrt(1.0 / dn), "mean %g", m);
  CK_REQUIRE(fabs(m2 - 1.0) < 5.0 * sqrt(2.0 / dn), "E x^2 %g", m2);
  CK_REQUIRE(fabs(m3) < 5.0 * sqrt(15.0 / dn), "E x^3 %g", m3);
  CK_REQUIRE(fabs(m4 - 3.0) < 5.0 * sqrt(96.0 / dn), "E x^4 %g", m4);
  CK_REQUIRE(fabs((double)neg / dn - 0.5) < 5.0 * 0.5 / sqrt(dn), "negative fraction %g", (double)neg / dn);
}
END_TEST

/* Chi-square of 1e7 draws in 1000 bins of equal normal probability. */
START_TEST(test_chi_square)
{
  enum { BINS = 1000 };
  const long n = 10000000;
  static long count[BINS];
  memset(count, 0, sizeof count);
  struct sitl_rng r;
  sitl_rng_seed(&r, 7u, 21u);
  for (long k = 0; k < n; k++) {
    const double p = Phi(sitl_rng_gauss(&r));
    int b = (int)(p * BINS);
    b = (b < 0) ? 0 : (b >= BINS) ? BINS - 1 : b;
    count[b]++;
  }
  const double e = (double)n / BINS;
  double chi2 = 0.0;
  for (int b = 0; b < BINS; b++) {
    chi2 += ((double)count[b] - e) * ((double)count[b] - e) / e;
  }
  const double dof = BINS - 1;
  printf("chi-square of %ld draws, %d equiprobable bins: %.1f (dof %.0f, bound %.1f)\n", n, BINS, chi2, dof,
         dof + 5.0 * sqrt(2.0 * dof));
  CK_REQUIRE(chi2 < dof + 5.0 * sqrt(2.0 * dof), "chi2 %g", chi2);
}
END_TEST

static int cmp_double(const void *a, const void *b)
{
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Kolmogorov-Smirnov distance of 1e6 draws to the normal CDF. */
START_TEST(test_ks)
{
  const long n = 1000000;
  double *x = malloc(sizeof(double) * (size_t)n);
  ck_assert_ptr_nonnull(x);
  struct sitl_rng r;
  sitl_rng_seed(&r, 11u, 5u);
  for (long k = 0; k < n; k++) {
    x[k] = sitl_rng_gauss(&r);
  }
  qsort(x, (size_t)n, sizeof(double), cmp_double);
  double d = 0.0;
  for (long k = 0; k < n; k++) {
    const double p = Phi(x[k]);
    d = fmax(d, fmax((double)(k + 1) / (double)n - p, p - (double)k / (double)n));
  }
  /* P(sqrt(n) D > 1.95) = 0.001 (Kolmogorov's limit law) */
  printf("KS distance of %ld draws: %.2e (sqrt(n) D = %.3f, bound 1.95)\n", n, d, sqrt((double)n) * d);
  CK_REQUIRE(sqrt((double)n) * d < 1.95, "sqrt(n) D = %g", sqrt((double)n) * d);
  free(x);
}
END_TEST

/*
 * The tail beyond the base strip's r (drawn by Marsaglia's tail method) and
 * further out: P(|x| > a) = erfc(a / sqrt2) for a = r, 4, 4.5, counts of
 * 2e7 draws within 5 binomial standard errors.
 */
START_TEST(test_tail)
{
  const long n = 20000000;
  const double a[3] = { sitl_zig_r, 4.0, 4.5 };
  long c[3] = { 0, 0, 0 };
  double beyond_sum = 0.0;
  struct sitl_rng r;
  sitl_rng_seed(&r, 3u, 99u);
  for (long k = 0; k < n; k++) {
    const double x = fabs(sitl_rng_gauss(&r));
    for (int j = 0; j < 3; j++) {
      c[j] += (x > a[j]);
    }
    if (x > sitl_zig_r) {
      beyond_sum += x - sitl_zig_r;
    }
  }
  for (int j = 0; j < 3; j++) {
    const double p = erfc(a[j] / sqrt(2.0));
    const double e = (double)n * p, se = sqrt((double)n * p * (1.0 - p));
    printf("tail |x| > %.4f: %ld draws of %ld, expected %.1f +- %.1f\n", a[j], c[j], n, e, se);
    CK_REQUIRE(fabs((double)c[j] - e) < 5.0 * se, "|x| > %g: %ld vs %g", a[j], c[j], e);
  }
  /* mean excess over r given |x| > r: f(r) / (sqrt(2 pi) Q(r)) - r (Mills' ratio),
   * standard error from its conditional variance (bounded by 1 / r^2) */
  const double Q = 0.5 * erfc(sitl_zig_r / sqrt(2.0));
  const double mills = fdens(sitl_zig_r) / (sqrt(2.0 * M_PI) * Q) - sitl_zig_r;
  const double got = beyond_sum / (double)c[0];
  printf("tail mean excess over r: %.5f, closed form %.5f\n", got, mills);
  CK_REQUIRE(fabs(got - mills) < 5.0 / (sitl_zig_r * sqrt((double)c[0])), "excess %g vs %g", got, mills);
}
END_TEST

/* Successive draws uncorrelated, their squares too (the strip and the
 * uniform come from disjoint bits of one 64-bit draw). */
START_TEST(test_independent)
{
  const long n = 4000000;
  struct sitl_rng r;
  sitl_rng_seed(&r, 5u, 1u);
  double prev = sitl_rng_gauss(&r);
  double sxy = 0.0, sq = 0.0;
  for (long k = 0; k < n; k++) {
    const double x = sitl_rng_gauss(&r);
    sxy += x * prev;
    sq += (x * x - 1.0) * (prev * prev - 1.0);
    prev = x;
  }
  const double rho = sxy / (double)n, rho2 = sq / (double)n / 2.0;
  printf("lag-1 correlation of %ld draws: %.2e, of their squares %.2e (bound %.2e)\n", n, rho, rho2,
         5.0 / sqrt((double)n));
  CK_REQUIRE(fabs(rho) < 5.0 / sqrt((double)n), "rho %g", rho);
  CK_REQUIRE(fabs(rho2) < 5.0 / sqrt((double)n), "rho of squares %g", rho2);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("sitl_physics_rng");
  TCase *tc = tcase_create("rng");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_tables);
  tcase_add_test(tc, test_moments);
  tcase_add_test(tc, test_chi_square);
  tcase_add_test(tc, test_ks);
  tcase_add_test(tc, test_tail);
  tcase_add_test(tc, test_independent);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
