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
 * @file modules/stabilization/smc_fmath.c
 * @brief Float-only tanh, sine/cosine and fixed-exponent power kernels
 *        (smc_fmath.h). Polynomials: near-minimax (Lawson-weighted least
 *        squares, relative error), coefficients rounded to float; their own
 *        approximation error is given at each; the bounds of smc_fmath.h are
 *        measured exhaustively (bench/smc_fmath_check).
 */

#include "smc_fmath.h"


void smc_pow_k_init(struct smc_fixed_pow *k, int32_t num, int32_t den)
{
  k->r = (float)num / (float)den;
  k->r_hi = smc_u2f(smc_f2u(k->r) & 0xFFFFF000u); /* e r_hi exact for |e| < 2^11 */
  k->r_lo = k->r - k->r_hi;
}


float smc_pow_k_wide(const struct smc_fixed_pow *k, float a)
{
  int32_t ex = 0;
  if (!(a >= FLT_MIN && a <= FLT_MAX)) {
    if (!(a > 0.0f && a < FLT_MIN)) {
      return (a == 0.0f) ? 0.0f : a; /* 0, +Inf, NaN */
    }
    a *= 16777216.0f; /* subnormal: normalise by 2^24 */
    ex = -24;
  }
  const float l2m = smc_log2_mant(smc_split_mant(a, &ex));
  /* as smc_pow_k, with a floor for n and two-step scaling: the exponent
   * reaches -300..257 here */
  const float fe = (float)ex;
  const float t = fe * k->r_hi;
  int32_t n = (int32_t)t;
  n -= ((float)n > t) ? 1 : 0; /* floor */
  const float g = (t - (float)n) + (fe * k->r_lo + k->r * l2m);
  const int32_t jg = (int32_t)(g + 1.5f) - 1; /* round(g), g + 1.5 > 0 */
  return smc_scale2(smc_exp2_frac(g - (float)jg), n + jg);
}

float smc_tanh_k_call(float x)
{
  return smc_tanh_k(x);
}

struct smc_sig_pair smc_sig_pow_pair_wide(const struct smc_fixed_pow *k, const struct smc_fixed_pow *k2, float z)
{
  const float a = fabsf(z);
  struct smc_sig_pair p = { 0.0f, 0.0f };
  if (a == 0.0f) {
    return p;
  }
  const float pr = smc_pow_k(k, a);
  const float p2r = (a >= 1e-18f && a <= 1e18f) ? (a * a) / pr : smc_pow_k(k2, a);
  p.r = (z > 0.0f) ? pr : -pr;
  p.r2 = (z > 0.0f) ? p2r : -p2r;
  return p;
}
