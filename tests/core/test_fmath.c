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
 * @file tests/core/test_fmath.c
 * @brief The float kernels of smc_fmath.h against double precision: tanh,
 *        sin/cos and the fixed-exponent powers, on a sample of every float
 *        (every 65,537th bit pattern, so every binade) plus the special and
 *        boundary values; the exhaustive run over all floats is
 *        bench/smc_fmath_check (docs/PERFORMANCE.md section 8). The bounds
 *        asserted here are the exhaustive ones, so a sample can only confirm
 *        them, and a kernel that got worse fails.
 */

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "smc_fmath.h"
#include "test_main.h"

/* Bounds in ulp: the exhaustive maxima of bench/smc_fmath_check (PERFORMANCE.md
 * section 8) for tanh, sin/cos and the paper's exponent 13/11 (pow 3.54, its
 * 2 - r 3.17, the pair 4.58); for the other exponents below the worst found on
 * every 997th float (3.96 for 199/101). */
#define K_TANH_ULP 2.1
#define K_SINCOS_ULP 1.6 /* where |result| >= 2^-8 */
#define K_SINCOS_ULP_ALL 14.0 /* near the zeros beyond pi (x = 3 pi/2, 3 pi) */
#define K_SINCOS_ABS 9.4e-8 /* absolute, everywhere */
#define K_POW_ULP 4.0 /* over r in (1, 2) and 2 - r: the sampled worst, 199/101, is 3.96 */
#define K_PAIR_ULP 4.6 /* exhaustive for 13/11: 4.58 */
/* the sample: every K_STRIDE-th bit pattern */
#define K_STRIDE 65537u

static float u2f(uint32_t u)
{
  float x;
  memcpy(&x, &u, sizeof x);
  return x;
}

/** |f - d| in units of the float spacing at d (2^-149 below FLT_MIN); an
 *  Inf of the right sign is exact where d overflows float. */
static double ulp_err(float f, double d)
{
  if (isinf((float)d) && (double)f == (double)(float)d) {
    return 0.0;
  }
  const double a = fabs(d);
  double ulp = ldexp(1.0, -149);
  if (a >= (double)FLT_MIN) {
    int e;
    (void)frexp(a, &e);
    ulp = ldexp(1.0, e - 24);
  }
  return fabs((double)f - d) / ulp;
}

START_TEST(test_tanh)
{
  for (uint64_t u = 0u; u <= 0x7F800000u; u += K_STRIDE) {
    const float x = u2f((uint32_t)u);
    const float t = smc_tanh_k(x);
    CK_REQUIRE(ulp_err(t, tanh((double)x)) <= K_TANH_ULP, "tanh(%.9g) = %.9g, ref %.17g", (double)x, (double)t,
               tanh((double)x));
    CK_REQUIRE(smc_tanh_k(-x) == -t, "tanh not odd at %.9g", (double)x);
  }
  /* the branch points and the limits */
  static const float xs[] = { 0.0f, 1e-30f, 0.6249999f, 0.625f, 0.6250001f, 1.0f, 9.0999994f, 9.1f, 9.1000004f, 20.0f };
  for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++) {
    CK_REQUIRE(ulp_err(smc_tanh_k(xs[i]), tanh((double)xs[i])) <= K_TANH_ULP, "tanh(%.9g)", (double)xs[i]);
  }
  ck_assert(smc_tanh_k(INFINITY) == 1.0f && smc_tanh_k(-INFINITY) == -1.0f);
  ck_assert(isnan(smc_tanh_k(NAN)));
  ck_assert(signbit(smc_tanh_k(-0.0f)) && smc_tanh_k(-0.0f) == 0.0f);
  /* |tanh| <= 1 everywhere, the switching function's saturation */
  ck_assert(smc_tanh_k(FLT_MAX) == 1.0f && smc_tanh_k(5.0f) < 1.0f);
}
END_TEST

START_TEST(test_sincos)
{
  const uint32_t top = 0x42800000u; /* 64 = SMC_SINCOS_K_MAX */
  ck_assert(u2f(top) == SMC_SINCOS_K_MAX);
  for (uint64_t u = 0u; u <= top + 100u * K_STRIDE; u += K_STRIDE) {
    const float x = u2f((uint32_t)u); /* beyond 64 the libm fallback */
    float s;
    float c;
    smc_sincos_k(x, &s, &c);
    const double ds = sin((double)x);
    const double dc = cos((double)x);
    CK_REQUIRE(ulp_err(s, ds) <= (fabs(ds) >= 0x1p-8 ? K_SINCOS_ULP : K_SINCOS_ULP_ALL) &&
                 fabs((double)s - ds) <= K_SINCOS_ABS, "sin(%.9g) = %.9g", (double)x, (double)s);
    CK_REQUIRE(ulp_err(c, dc) <= (fabs(dc) >= 0x1p-8 ? K_SINCOS_ULP : K_SINCOS_ULP_ALL) &&
                 fabs((double)c - dc) <= K_SINCOS_ABS, "cos(%.9g) = %.9g", (double)x, (double)c);
    float sn;
    float cn;
    smc_sincos_k(-x, &sn, &cn);
    CK_REQUIRE(sn == -s && cn == c, "sin odd / cos even broken at %.9g", (double)x);
  }
  /* quadrant boundaries, pi, the attitude limits */
  static const float xs[] = { 0.7853981f, 0.7853982f, 1.5707963f, 1.5707964f, 3.1415925f, 3.1415927f,
                              1.553343f, 4.712389f, 6.2831855f };
  for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++) {
    float s;
    float c;
    smc_sincos_k(xs[i], &s, &c);
    CK_REQUIRE(fabs((double)s - sin((double)xs[i])) <= K_SINCOS_ABS && fabs((double)c - cos((double)xs[i])) <= K_SINCOS_ABS,
               "sincos(%.9g)", (double)xs[i]);
  }
  float s;
  float c;
  smc_sincos_k(NAN, &s, &c);
  ck_assert(isnan(s) && isnan(c));
}
END_TEST

/* (beta, alpha) of the paper and others the configuration accepts */
static const int32_t k_ratios[][2] = { { 13, 11 }, { 5, 3 }, { 7, 5 }, { 9, 7 }, { 15, 13 }, { 101, 99 } };

START_TEST(test_pow)
{
  for (size_t j = 0; j < sizeof k_ratios / sizeof k_ratios[0]; j++) {
    const int32_t beta = k_ratios[j][0];
    const int32_t alpha = k_ratios[j][1];
    struct smc_fixed_pow k;
    struct smc_fixed_pow k2;
    smc_pow_k_init(&k, beta, alpha);
    smc_pow_k_init(&k2, 2 * alpha - beta, alpha);
    ck_assert(k.r == (float)beta / (float)alpha && k.r_hi + k.r_lo == k.r);
    for (uint64_t u = 1u; u < 0x7F800000u; u += K_STRIDE) {
      const float x = u2f((uint32_t)u);
      const float p = smc_pow_k(&k, x);
      CK_REQUIRE(ulp_err(p, pow((double)x, (double)k.r)) <= K_POW_ULP, "%.9g^(%d/%d) = %.9g", (double)x, (int)beta,
                 (int)alpha, (double)p);
      CK_REQUIRE(ulp_err(smc_pow_k(&k2, x), pow((double)x, (double)k2.r)) <= K_POW_ULP, "%.9g^(2-r)", (double)x);
      float sr;
      float s2r;
      smc_sig_pow_pair_k(&k, &k2, -x, &sr, &s2r);
      /* z^2 / |z|^r is |z|^(2 - r) in the inline range of smc_pow_k, the k2 power beyond */
      const double e2 = (x >= 0x1p-60f && x < 0x1p60f) ? 2.0 - (double)k.r : (double)k2.r;
      CK_REQUIRE(sr == -p, "pair sig_r at -%.9g", (double)x);
      CK_REQUIRE(ulp_err(-s2r, pow((double)x, e2)) <= K_PAIR_ULP, "pair sig_2r at -%.9g", (double)x);
      CK_REQUIRE(smc_sig_pow_k(&k, -x) == -p && smc_sig_pow_k(&k, x) == p, "sig pow at %.9g", (double)x);
    }
    ck_assert(smc_pow_k(&k, 0.0f) == 0.0f && smc_pow_k(&k, 1.0f) == 1.0f);
    ck_assert(smc_pow_k(&k, INFINITY) == INFINITY && isnan(smc_pow_k(&k, NAN)));
    ck_assert(smc_sig_pow_k(&k, 0.0f) == 0.0f);
    /* exact powers: 2^(alpha r) = 2^beta */
    CK_REQUIRE(ulp_err(smc_pow_k(&k, ldexpf(1.0f, alpha)), ldexp(1.0, beta) * pow(2.0, (double)alpha * ((double)k.r -
                                                                                        (double)beta / alpha))) <= K_POW_ULP,
               "2^%d", (int)alpha);
  }
}
END_TEST

static Suite *fmath_suite(void)
{
  Suite *s = suite_create("smc_fmath");
  TCase *tc = tcase_create("fmath");
  tcase_set_timeout(tc, 300);
  tcase_add_test(tc, test_tanh);
  tcase_add_test(tc, test_sincos);
  tcase_add_test(tc, test_pow);
  suite_add_tcase(s, tc);
  return s;
}

int main(void)
{
  return test_run_suite(fmath_suite());
}
