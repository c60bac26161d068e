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
 * @file modules/stabilization/smc_math.h
 * @brief Small float helpers of the sliding-mode core: signed powers,
 *        switching functions, angle wrapping and the Euler kinematics
 *        (CONTROL_SPEC section 1).
 *
 * No Paparazzi header is included: the host tests, the SITL and the
 * autopilot link the same object code.
 */

#ifndef SMC_MATH_H
#define SMC_MATH_H

#ifdef __cplusplus
extern "C" {
#endif

#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "smc_fmath.h"

#include "smc_units.h" /* SMC_PI */

/* Which loops of the tick are unrolled whole (GCC, which -O2 does not do
 * by itself: no loop counter and branch per element, values kept in
 * registers across loops; the same operations in the same order, so the
 * same bits), site by site: smc_unroll.h. The per-rotor loops and
 * smc_all_finite are unrolled on 32-bit ARM only: x86-64 GCC -O2 runs such
 * a loop as one 4-wide SSE operation, which unrolling would undo (measured:
 * host mixer 232 -> 286 instructions). */
#include "smc_unroll.h"

/** On set-up and rejection code, which the ordinary tick never runs
 *  (smc_init, smc_set_*, the coefficients, the hold and safe paths):
 *  compiled for size and, with GCC, placed in .text.unlikely, away from the
 *  tick's code in the instruction cache (issue 21). It changes no
 *  arithmetic: no -ffast-math, no contraction, the same bits. */
#if defined(__GNUC__)
#define SMC_COLD __attribute__((cold))
#else
#define SMC_COLD
#endif

/** Switching function s(sigma) of the laws (CONTROL_SPEC section 1). */
enum smc_switch {
  SMC_SWITCH_SIGN = 0, ///< sign(sigma), sign(0) = 0 (paper Eq. 13)
  SMC_SWITCH_TANH = 1, ///< tanh(sigma / Phi), boundary layer Phi > 0
  SMC_SWITCH_COUNT
};

/** sign(z) with sign(0) = 0. */
float smc_signf(float z);

/**
 * Signed power sig(z)^a = sign(z) |z|^a (CONTROL_SPEC section 1).
 * Defined for every finite z and a > 0; sig(0)^a = 0, never NaN. Inline:
 * only the tests and tools call it (smc_slope_f0); the tick uses the float
 * kernels of smc_fmath.h (issue 21: no copy in the flight objects).
 */
static inline float smc_sig_powf(float z, float a)
{
  /* sig(z)^a = sign(z) |z|^a. powf of a negative base with a fractional
   * exponent is NaN, so the sign is taken apart (spec section 1). */
  if (z == 0.0f) {
    return 0.0f;
  }
  const float mag = powf(fabsf(z), a);
  return (z > 0.0f) ? mag : -mag;
}

/** Switching function: sign(sigma) or tanh(sigma / phi_bl) (the float
 *  kernel smc_tanh_k, smc_fmath.h; inline: three calls every tick). */
static inline float smc_switchf(enum smc_switch sw, float sigma, float phi_bl)
{
  if (sw == SMC_SWITCH_TANH) {
    return smc_tanh_k(sigma / phi_bl);
  }
  return smc_signf(sigma);
}

/** smc_wrap_pi() outside (-pi, pi]. */
float smc_wrap_pi_slow(float a);

/** Wrap an angle to (-pi, pi]; any finite input, bounded work (inline:
 *  four calls a tick, almost always already in range). */
static inline float smc_wrap_pi(float a)
{
  if (a > -SMC_PI && a <= SMC_PI) {
    return a; /* already in range: remainderf would return a exactly */
  }
  return smc_wrap_pi_slow(a);
}

/**
 * The bits of |x| as an unsigned integer. Non-negative IEEE floats are
 * ordered like their bit patterns and NaN's patterns lie above +Inf's, so for
 * any float x and any bound b >= 0 (b not NaN):
 *   fabsf(x) <= b  <=>  smc_abs_bits(x) <= smc_abs_bits(b),
 * false for NaN, and for +-Inf when b is finite. The difference
 * smc_abs_bits(b) - smc_abs_bits(x) (mod 2^32) then has its top bit set
 * exactly when the check fails: OR-ing many differences checks them all with
 * one test and no branch (smc_bits_ok).
 */
static inline uint32_t smc_abs_bits(float x)
{
  uint32_t u;
  memcpy(&u, &x, sizeof u);
  return u & 0x7FFFFFFFu;
}

/** Bits of FLT_MAX: |x| <= FLT_MAX is "x finite". */
#define SMC_FLT_MAX_BITS 0x7F7FFFFFu

/** true when no OR-ed difference (see smc_abs_bits) has its top bit set. */
static inline bool smc_bits_ok(uint32_t diff_or)
{
  return (diff_or & 0x80000000u) == 0u;
}

/** true when every one of the n values is finite (one test, no branch per value). */
static inline bool smc_all_finite(const float *v, int n)
{
  uint32_t d = 0u;
  SMC_LOOP(SMC_UNROLL_FINITE)
  for (int i = 0; i < n; i++) {
    d |= SMC_FLT_MAX_BITS - smc_abs_bits(v[i]);
  }
  return smc_bits_ok(d);
}

/** Sines and cosines of roll and pitch, computed once per tick. */
struct smc_trig {
  float sphi, cphi, stheta, ctheta;
};

/** smc_trig_from_att() inline (the controller's tick; issue 11). */
static inline void smc_trig_from_att_inline(const float att[3], struct smc_trig *t)
{
  smc_sincos_k(att[0], &t->sphi, &t->cphi);
  smc_sincos_k(att[1], &t->stheta, &t->ctheta);
}

/** smc_euler_rates_from_body() with precomputed trigonometry (tan = sin / cos), inline (the controller's tick). */
static inline void smc_euler_rates_inline(const struct smc_trig *t, const float pqr[3], float xdot[3])
{
  const float q_r = pqr[1] * t->sphi + pqr[2] * t->cphi;
  const float psidot = q_r / t->ctheta;
  xdot[0] = pqr[0] + psidot * t->stheta; /* (q sin phi + r cos phi) tan theta */
  xdot[1] = pqr[1] * t->cphi - pqr[2] * t->sphi;
  xdot[2] = psidot;
}

/** Fill struct smc_trig from phi, theta (inline, for the tests and tools;
 *  the step calls smc_trig_from_att_inline()). */
static inline void smc_trig_from_att(const float att[3], struct smc_trig *t)
{
  smc_trig_from_att_inline(att, t);
}

/**
 * Euler rates from body rates, the exact inverse of paper Eq. 1:
 *   phidot   = p + (q sin phi + r cos phi) tan theta
 *   thetadot = q cos phi - r sin phi
 *   psidot   = (q sin phi + r cos phi) / cos theta
 * @param[in]  att   phi, theta, psi (rad); |theta| < pi/2
 * @param[in]  pqr   p, q, r (rad/s)
 * @param[out] xdot  phidot, thetadot, psidot (rad/s)
 */
static inline void smc_euler_rates_from_body(const float att[3], const float pqr[3], float xdot[3])
{
  struct smc_trig t;
  smc_trig_from_att_inline(att, &t);
  smc_euler_rates_inline(&t, pqr, xdot);
}

/** Body rates from Euler rates (paper Eq. 1, omega = M(x) xdot; inline, for
 *  the tests and tools: no flight code calls it). */
static inline void smc_body_rates_from_euler(const float att[3], const float xdot[3], float pqr[3])
{
  const float sphi = sinf(att[0]);
  const float cphi = cosf(att[0]);
  const float stheta = sinf(att[1]);
  const float ctheta = cosf(att[1]);
  pqr[0] = xdot[0] - stheta * xdot[2];
  pqr[1] = cphi * xdot[1] + sphi * ctheta * xdot[2];
  pqr[2] = -sphi * xdot[1] + cphi * ctheta * xdot[2];
}

/** Clamp x to [lo, hi]; NaN is returned unchanged (callers check first). */
static inline float smc_clampf(float x, float lo, float hi)
{
  return (x < lo) ? lo : ((x > hi) ? hi : x);
}

#ifdef __cplusplus
}
#endif

#endif /* SMC_MATH_H */
