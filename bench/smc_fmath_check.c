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
 * @file bench/smc_fmath_check.c
 * @brief Exhaustive accuracy of the float kernels of smc_fmath.h against
 *        double precision (issue 11; not a test: it prints the figures of
 *        docs/PERFORMANCE.md section 8, the unit tests assert the bounds on
 *        samples, tests/core/test_fmath.c).
 *
 *   smc_fmath_check [--stride N] [--alpha A --beta B]
 *
 * Every float of each kernel's domain (every N-th bit pattern with --stride):
 *   tanh:   all non-negative floats (the kernel is odd by construction; the
 *           negative half is sampled and must agree bit for bit),
 *   sincos: all floats in [0, SMC_SINCOS_K_MAX] (sin odd, cos even by
 *           construction; the negative half sampled likewise),
 *   pow:    all positive floats, exponent beta/alpha and 2 - beta/alpha,
 *           and the pair sig(z)^r, sig(z)^(2-r) exactly as the laws take it.
 * Error in ulp: |f - d| / ulp(d), ulp(d) the float spacing at the double
 * result d (2^-149 below FLT_MIN). Reference: double libm (tanh, sin, cos, pow).
 */

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "smc_fmath.h"

static float u2f(uint32_t u)
{
  float x;
  memcpy(&x, &u, sizeof x);
  return x;
}

static uint32_t f2u(float x)
{
  uint32_t u;
  memcpy(&u, &x, sizeof u);
  return u;
}

static double ulp_of(double d)
{
  d = fabs(d);
  if (d < (double)FLT_MIN) {
    return ldexp(1.0, -149);
  }
  int e;
  (void)frexp(d, &e); /* d = m 2^e, m in [0.5, 1) */
  return ldexp(1.0, e - 24);
}

struct acc {
  const char *name;
  double max_ulp;
  float at_ulp;
  double max_abs;
  float at_abs;
  uint64_t n;
};

static void acc_add(struct acc *a, float x, float f, double d)
{
  /* beyond FLT_MAX the correctly rounded float is +-Inf: Inf of the right sign is exact */
  const double err = (isinf((float)d) && (double)f == (double)(float)d) ? 0.0 : fabs((double)f - d);
  const double u = err / ulp_of(d);
  if (!(u <= a->max_ulp)) {
    a->max_ulp = u;
    a->at_ulp = x;
  }
  if (!(err <= a->max_abs)) {
    a->max_abs = err;
    a->at_abs = x;
  }
  a->n++;
}

static void acc_print(const struct acc *a)
{
  printf("fmath fn=%s points=%llu max_ulp=%.3f at=%.9g max_abs=%.3g at=%.9g\n", a->name,
         (unsigned long long)a->n, a->max_ulp, (double)a->at_ulp, a->max_abs, (double)a->at_abs);
}

static int check_tanh(uint32_t stride)
{
  struct acc a = { "tanh", 0.0, 0.0f, 0.0, 0.0f, 0u };
  int odd_bad = 0;
  for (uint64_t u = 0u; u <= 0x7F800000u; u += stride) {
    const float x = u2f((uint32_t)u);
    const float f = smc_tanh_k(x);
    acc_add(&a, x, f, tanh((double)x));
    if ((u & 0xFFFu) == 0u && f2u(smc_tanh_k(-x)) != (f2u(f) ^ 0x80000000u)) {
      odd_bad++;
      printf("fmath fn=tanh odd_mismatch_at=%.9g\n", (double)x);
    }
  }
  acc_print(&a);
  const int nan_ok = isnan(smc_tanh_k(NAN));
  printf("fmath fn=tanh odd_mismatch=%d nan_propagates=%d\n", odd_bad, nan_ok);
  return odd_bad == 0 && nan_ok;
}

static int check_sincos(uint32_t stride)
{
  struct acc as = { "sin", 0.0, 0.0f, 0.0, 0.0f, 0u };
  struct acc ac = { "cos", 0.0, 0.0f, 0.0, 0.0f, 0u };
  struct acc as8 = { "sin(|sin|>=2^-8)", 0.0, 0.0f, 0.0, 0.0f, 0u };
  struct acc ac8 = { "cos(|cos|>=2^-8)", 0.0, 0.0f, 0.0, 0.0f, 0u };
  int sym_bad = 0;
  const uint32_t top = f2u(SMC_SINCOS_K_MAX);
  for (uint64_t u = 0u; u <= top; u += stride) {
    const float x = u2f((uint32_t)u);
    float s;
    float c;
    smc_sincos_k(x, &s, &c);
    const double ds = sin((double)x);
    const double dc = cos((double)x);
    acc_add(&as, x, s, ds);
    acc_add(&ac, x, c, dc);
    if (fabs(ds) >= 0x1p-8) {
      acc_add(&as8, x, s, ds);
    }
    if (fabs(dc) >= 0x1p-8) {
      acc_add(&ac8, x, c, dc);
    }
    if ((u & 0xFFFu) == 0u) {
      float sn;
      float cn;
      smc_sincos_k(-x, &sn, &cn);
      if (f2u(sn) != (f2u(s) ^ 0x80000000u) || f2u(cn) != f2u(c)) {
        sym_bad++;
        printf("fmath fn=sincos symmetry_mismatch_at=%.9g\n", (double)x);
      }
    }
  }
  acc_print(&as);
  acc_print(&ac);
  acc_print(&as8);
  acc_print(&ac8);
  printf("fmath fn=sincos symmetry_mismatch=%d\n", sym_bad);
  return sym_bad == 0;
}

static void check_pow(uint32_t stride, int32_t alpha, int32_t beta)
{
  struct smc_fixed_pow k;
  struct smc_fixed_pow k2;
  smc_pow_k_init(&k, beta, alpha);
  smc_pow_k_init(&k2, 2 * alpha - beta, alpha);
  char n1[64];
  char n2[64];
  char n3[64];
  snprintf(n1, sizeof n1, "pow(r=%d/%d)", (int)beta, (int)alpha);
  snprintf(n2, sizeof n2, "pow(2-r=%d/%d)", (int)(2 * alpha - beta), (int)alpha);
  snprintf(n3, sizeof n3, "sig_pow_pair(2-r=%d/%d)", (int)(2 * alpha - beta), (int)alpha);
  struct acc a1 = { n1, 0.0, 0.0f, 0.0, 0.0f, 0u };
  struct acc a2 = { n2, 0.0, 0.0f, 0.0, 0.0f, 0u };
  struct acc a3 = { n3, 0.0, 0.0f, 0.0, 0.0f, 0u };
  /* the reference takes the same float exponents as powf(a, r) would */
  const double r = (double)k.r;
  const double r2 = (double)k2.r;
  for (uint64_t u = 1u; u < 0x7F800000u; u += stride) {
    const float x = u2f((uint32_t)u);
    acc_add(&a1, x, smc_pow_k(&k, x), pow((double)x, r));
    acc_add(&a2, x, smc_pow_k(&k2, x), pow((double)x, r2));
    float sr;
    float s2r;
    smc_sig_pow_pair_k(&k, &k2, x, &sr, &s2r);
    /* in [2^-60, 2^60) (smc_pow_k's inline range) the pair computes
     * x^2 / x^r, i.e. the exponent 2 - r of the float r; outside it x^(2-r)
     * with the float of (2 alpha - beta)/alpha */
    const double e2 = (x >= 0x1p-60f && x < 0x1p60f) ? 2.0 - r : r2;
    acc_add(&a3, x, s2r, pow((double)x, e2));
  }
  acc_print(&a1);
  acc_print(&a2);
  acc_print(&a3);
}

int main(int argc, char **argv)
{
  uint32_t stride = 1u;
  int32_t alpha = 11;
  int32_t beta = 13;
  for (int i = 1; i + 1 < argc; i += 2) {
    const long v = strtol(argv[i + 1], NULL, 10);
    if (strcmp(argv[i], "--stride") == 0 && v > 0) {
      stride = (uint32_t)v;
    } else if (strcmp(argv[i], "--alpha") == 0 && v > 0) {
      alpha = (int32_t)v;
    } else if (strcmp(argv[i], "--beta") == 0 && v > 0) {
      beta = (int32_t)v;
    } else {
      fprintf(stderr, "smc_fmath_check: bad argument '%s %s' (--stride N, --alpha A, --beta B)\n", argv[i],
              argv[i + 1]);
      return 2;
    }
  }
  const int ok = check_tanh(stride) & check_sincos(stride);
  check_pow(stride, alpha, beta);
  return ok ? 0 : 1;
}
