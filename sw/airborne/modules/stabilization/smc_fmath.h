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
 * @file modules/stabilization/smc_fmath.h
 * @brief Float-only kernels of the control step: tanh, sine/cosine and the
 *        signed powers |z|^r with r = beta/alpha fixed at configuration time.
 *
 * They replace libm's tanhf, sinf/cosf and powf on the hot path (issue 11).
 * Every kernel is single precision only (no double, no table), bounded work,
 * and its error against double precision is measured exhaustively over its
 * float domain by bench/smc_fmath_check (docs/PERFORMANCE.md section 8):
 *   smc_tanh_k          2.09 ulp, all floats;
 *   smc_sincos_k        1.56 ulp where |result| >= 2^-8 (13.8 ulp next to the
 *                       zeros beyond pi), absolute 9.3e-8, all |x| <= 64;
 *   smc_pow_k           3.54 ulp (r = 13/11), 3.21 (9/11), all positive floats;
 *   smc_sig_pow_pair_k  4.58 ulp for its |z|^(2-r) (13/11), all positive floats;
 *   other exponents in (1, 2): below 4 ulp (4.5 for the pair) on every 997th float.
 * The command and the table are in docs/PERFORMANCE.md section 8.
 */

#ifndef SMC_FMATH_H
#define SMC_FMATH_H

#ifdef __cplusplus
extern "C" {
#endif

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>


/** Beyond |x| > SMC_SINCOS_K_MAX the kernel calls libm (never in flight: |phi| <= pi by default). */
#define SMC_SINCOS_K_MAX 64.0f


/** A fixed exponent r, prepared once (smc_pow_k_init) for smc_pow_k(). */
struct smc_fixed_pow {
  float r;    ///< the exponent as a float (as powf(a, r) would take it)
  float r_hi; ///< r with its 12 low mantissa bits cleared: e * r_hi is exact for |e| < 2^11
  float r_lo; ///< r - r_hi (exact)
};

/** Prepare the exponent r = num / den (configuration time; den > 0). */
void smc_pow_k_init(struct smc_fixed_pow *k, int32_t num, int32_t den);



static inline uint32_t smc_f2u(float x)
{
  uint32_t u;
  memcpy(&u, &x, sizeof u);
  return u;
}

static inline float smc_u2f(uint32_t u)
{
  float x;
  memcpy(&x, &u, sizeof x);
  return x;
}

/** 2^h for |h| <= 0.5: 1 + h P(h), relative approximation error 9.2e-8. */
static inline float smc_exp2_frac(float h)
{
  const float p = 6.931470037e-01f +
                  h * (2.402224243e-01f + h * (5.550733581e-02f + h * (9.671512991e-03f + h * 1.326472615e-03f)));
  return 1.0f + h * p;
}

/** y 2^k for any int k (two steps outside the normal exponent range). */
static inline float smc_scale2(float y, int32_t k)
{
  if (k > 127) {
    y *= 1.70141183e38f; /* 2^127 */
    k -= 127;
    k = (k > 127) ? 127 : k;
  } else if (k < -126) {
    y *= 1.17549435e-38f; /* 2^-126 */
    k += 126;
    k = (k < -126) ? -126 : k;
  }
  return y * smc_u2f((uint32_t)(k + 127) << 23);
}

/* ---- kernels (inline: they are the step's inner loop) ---- */

/** Beyond this |x|, tanh(x) rounds to +-1 in float (1 - tanh(9.1) < 2^-26). */
#define SMC_TANH_ONE 9.1f
/** Below this |x| the odd polynomial; above, 1 - 2 / (e^(2|x|) + 1). */
#define SMC_TANH_POLY 0.625f

/** tanh(x) for every float x (NaN in, NaN out; +-1 beyond |x| > 9.1). */
static inline float smc_tanh_k(float x)
{
  const float a = fabsf(x);
  if (a < SMC_TANH_POLY) {
    /* tanh a = a + a^3 Q(a^2) on a = |x| (odd by construction, -0 kept);
     * subnormal x: x exactly */
    const float s = a * a;
    const float q = -3.333328068e-01f +
                    s * (1.333144158e-01f + s * (-5.373971537e-02f + s * (2.063908428e-02f + s * -5.704984069e-03f)));
    return copysignf(a + a * (s * q), x);
  }
  if (!(a <= SMC_TANH_ONE)) {
    return (a > SMC_TANH_ONE) ? copysignf(1.0f, x) : x; /* NaN stays NaN */
  }
  /* e^(2a) = 2^y, y = 2a log2(e) in [1.8, 26.3]: y = k + h, |h| <= 0.5 exactly */
  const float y = a * 2.885390082f;
  const int32_t k = (int32_t)(y + 0.5f);
  const float e = smc_exp2_frac(y - (float)k) * smc_u2f((uint32_t)(k + 127) << 23);
  const float t = 1.0f - 2.0f / (e + 1.0f);
  return (x < 0.0f) ? -t : t; /* x != 0 here */
}

/* pi/2 = P1 + P2 + P3 (Cody-Waite): j * P1 and j * P2 exact for |j| < 2^11 */
#define SMC_PIO2_1 1.5703125f
#define SMC_PIO2_2 4.837512969970703125e-4f
#define SMC_PIO2_3 7.54978995489188216e-8f

/** sin(x) and cos(x) together (any float; libm beyond SMC_SINCOS_K_MAX or for NaN/Inf). */
static inline void smc_sincos_k(float x, float *s, float *c)
{
  const float a = fabsf(x);
  if (!(a <= SMC_SINCOS_K_MAX)) {
    *s = sinf(x);
    *c = cosf(x);
    return;
  }
  /* on a = |x| (sin odd, cos even by construction): a = j pi/2 + r,
   * |r| <= pi/4 (a little more at rounding ties) */
  const int32_t j = (int32_t)(a * 0.636619772f + 0.5f);
  float r = a; /* j = 0: the reduction below would give a exactly */
  if (j != 0) {
    const float fj = (float)j;
    r = ((a - fj * SMC_PIO2_1) - fj * SMC_PIO2_2) - fj * SMC_PIO2_3;
  }
  const float r2 = r * r;
  /* Cephes sinf/cosf minimax polynomials on |r| <= pi/4 (S. Moshier) */
  const float sr = r + r * r2 * (-1.6666654611e-1f + r2 * (8.3321608736e-3f + r2 * -1.9515295891e-4f));
  const float cr = 1.0f - 0.5f * r2 + r2 * r2 * (4.166664568e-2f + r2 * (-1.388731625e-3f +
                                                                              r2 * 2.443315712e-5f));
  float sa;
  switch ((uint32_t)j & 3u) {
    case 0u: sa = sr; *c = cr; break;
    case 1u: sa = cr; *c = -sr; break;
    case 2u: sa = -sr; *c = -cr; break;
    default: sa = -cr; *c = sr; break;
  }
  *s = signbit(x) ? -sa : sa;
}

/** log2 m for m in [sqrt(1/2), sqrt(2)): (2 / ln 2) atanh(s), s = (m - 1)/(m + 1),
 *  |s| <= 0.1716: s P(s^2), P minimax of degree 3 (relative approximation error 6.9e-10). */
static inline float smc_log2_mant(float m)
{
  const float sm = (m - 1.0f) / (m + 1.0f);
  const float s2 = sm * sm;
  return sm * (2.885390043f + s2 * (9.617988467e-01f + s2 * (5.767143965e-01f + s2 * 4.317358732e-01f)));
}

/** The mantissa m of a normal a = 2^e m in [sqrt(1/2), sqrt(2)), e added to *ex. */
static inline float smc_split_mant(float a, int32_t *ex)
{
  uint32_t u = smc_f2u(a);
  *ex += (int32_t)(u >> 23) - 127;
  u = (u & 0x007FFFFFu) | 0x3F800000u;
  if (u > 0x3FB504F3u) { /* m > sqrt(2) */
    u -= 0x00800000u;
    *ex += 1;
  }
  return smc_u2f(u);
}

/** smc_pow_k() for any a >= 0 (out of line: subnormal, huge, 0, Inf, NaN). */
float smc_pow_k_wide(const struct smc_fixed_pow *k, float a);

/** The fast path of smc_pow_k(): a in [2^-60, 2^60), bits of a minus those of 2^-60. */
#define SMC_POW_FAST_LO 0x21800000u
#define SMC_POW_FAST_SPAN 0x3C000000u

/**
 * a^r for a >= 0 (0 -> 0, +Inf -> +Inf, NaN -> NaN), r in (0, 2]. Inline for
 * a in [2^-60, 2^60) (every rate the input checks let through): a = 2^ex m,
 * r ex = n + (t - n) exactly (ex r_hi has at most 20 significant bits,
 * n = trunc(t)), a^r = 2^(n + j) 2^(g - j), g = (t - n) + ex r_lo + r log2 m
 * in (-2.1, 2.1), j = round(g); 2^(n + j) is normal, so one multiply.
 */
static inline float smc_pow_k(const struct smc_fixed_pow *k, float a)
{
  if (!(smc_f2u(a) - SMC_POW_FAST_LO < SMC_POW_FAST_SPAN)) {
    return smc_pow_k_wide(k, a);
  }
  int32_t ex = 0;
  const float l2m = smc_log2_mant(smc_split_mant(a, &ex));
  const float fe = (float)ex;
  const float t = fe * k->r_hi;
  const int32_t n = (int32_t)t;
  const float g = (t - (float)n) + (fe * k->r_lo + k->r * l2m);
  const int32_t jg = (int32_t)(g + 2.5f) - 2; /* round(g), g + 2.5 > 0 */
  return smc_exp2_frac(g - (float)jg) * smc_u2f((uint32_t)(n + jg + 127) << 23);
}

/** sig(z)^r = sign(z) |z|^r, sig(0)^r = 0 (the same bits as the pair's sig_r). */
static inline float smc_sig_pow_k(const struct smc_fixed_pow *k, float z)
{
  const float a = fabsf(z);
  const float p = (a == 0.0f) ? 0.0f : smc_pow_k(k, a);
  return (z > 0.0f) ? p : -p;
}

/** smc_tanh_k() out of line, the same bits: the slope function's tanh(t / tau_f),
 *  once a tick until it settles, and configuration-time code (issue 21). */
float smc_tanh_k_call(float x);

/** sig(z)^r and sig(z)^(2-r) as one value. */
struct smc_sig_pair {
  float r;  ///< sig(z)^r
  float r2; ///< sig(z)^(2-r)
};

/** smc_sig_pow_pair_k() for any z (out of line: outside the fast range of
 *  smc_pow_k). Returned by value, not through pointers: the inline caller's
 *  results then stay in registers (issue 21). */
struct smc_sig_pair smc_sig_pow_pair_wide(const struct smc_fixed_pow *k, const struct smc_fixed_pow *k2, float z);

/**
 * sig(z)^r and sig(z)^(2-r) of the NTSMC surfaces (CONTROL_SPEC section 1)
 * with one kernel power: |z|^(2-r) = z^2 / |z|^r, exact in real arithmetic.
 * Inline for |z| in smc_pow_k's fast range [2^-60, 2^60), where z^2 is
 * normal; elsewhere (0, tiny, huge, Inf, NaN) smc_sig_pow_pair_wide, which
 * takes the second power directly with k2 (exponent 2 - r) where z^2 would
 * underflow or overflow.
 */
static inline void smc_sig_pow_pair_k(const struct smc_fixed_pow *k, const struct smc_fixed_pow *k2, float z,
                                      float *sig_r, float *sig_2r)
{
  const float a = fabsf(z);
  if (!(smc_f2u(a) - SMC_POW_FAST_LO < SMC_POW_FAST_SPAN)) {
    const struct smc_sig_pair w = smc_sig_pow_pair_wide(k, k2, z);
    *sig_r = w.r;
    *sig_2r = w.r2;
    return;
  }
  const float pr = smc_pow_k(k, a);
  const float p2r = (a * a) / pr;
  *sig_r = (z > 0.0f) ? pr : -pr;
  *sig_2r = (z > 0.0f) ? p2r : -p2r;
}

#ifdef __cplusplus
}
#endif

#endif /* SMC_FMATH_H */
