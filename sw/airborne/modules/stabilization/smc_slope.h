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
 * @file modules/stabilization/smc_slope.h
 * @brief Slope function f(t) of the SVNTSMC surface (CONTROL_SPEC 4.3,
 *        paper Eq. 32) with its f0 rule and tick-based time.
 */

#ifndef SMC_SLOPE_H
#define SMC_SLOPE_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stdint.h>

#include "smc_fmath.h"
#include "smc_math.h" /* smc_sig_powf of the inline smc_slope_f0 */

/** Per-axis slope-function state: f0 chosen at the arming tick, ticks since. */
struct smc_slope {
  float f0;       ///< f at the arming tick
  uint32_t ticks; ///< control ticks since arming (saturates, never wraps)
};


/** smc_slope_f0() given sig_r = sig(edot0)^r as the surface computes it (the
 *  SVNTSMC law passes its own power, smc_law_eval_arm() in smc_surface.h, so
 *  that the armed state lies on the surface to the rounding of one product). */
float smc_slope_f0_sig(float e0, float sig_r, float xi, float f_min, float f_max);

/**
 * f0 from the state at arming, the table of CONTROL_SPEC 4.3, rows top-down:
 * e0 == 0 -> 1; f0_raw = -e0 / (xi sig(edot0)^r) not finite -> f_max;
 * f0_raw <= 0 -> 1; otherwise clamp(f0_raw, f_min, f_max).
 * Inline, for the tests and tools (the controller arms through smc_slope_f0_sig()).
 */
static inline float smc_slope_f0(float e0, float edot0, float xi, float r, float f_min, float f_max)
{
  return smc_slope_f0_sig(e0, smc_sig_powf(edot0, r), xi, f_min, f_max);
}

/** Arm: f = f0 at this tick. */
void smc_slope_arm(struct smc_slope *s, float f0);


/** tanh(t / tau_f) of Eq. 32 at the slope's current tick (the float kernel;
 *  inline, as the next two: every tick of the SVNTSMC laws). */
static inline float smc_slope_tanh(const struct smc_slope *s, float dt, float tau_f)
{
  /* Eq. 32 with t counted in control ticks, never a wall clock. */
  const float t = (float)s->ticks * dt;
  return smc_tanh_k(t / tau_f);
}

/** f and fdot given th = smc_slope_tanh(s, dt, tau_f); axes on the same tick share th. */
static inline void smc_slope_eval_tanh(const struct smc_slope *s, float th, float tau_f, float *f, float *fdot)
{
  *f = s->f0 + (1.0f - s->f0) * th;
  *fdot = (1.0f - s->f0) * (1.0f - th * th) / tau_f;
}

/** smc_slope_eval_tanh() given also q = (1 - th^2) / tau_f, shared by the
 *  axes on the same tick: fdot = (1 - f0) q (one rounding from the other). */
static inline void smc_slope_eval_q(const struct smc_slope *s, float th, float q, float *f, float *fdot)
{
  const float g = 1.0f - s->f0;
  *f = s->f0 + g * th;
  *fdot = g * q;
}

/** Beyond t / tau_f = 20, tanh is exactly 1 and f = 1: stop counting. */
#define SMC_SLOPE_SETTLED 20.0f

/** Advance one control tick (saturating once tanh(t/tau_f) is 1 in float). */
static inline void smc_slope_advance(struct smc_slope *s, float dt, float tau_f)
{
  if (s->ticks < UINT32_MAX && (float)s->ticks * dt < SMC_SLOPE_SETTLED * tau_f) {
    s->ticks++;
  }
}

/**
 * f and fdot at the current tick, t = ticks * dt (Eq. 32):
 *   f    = f0 + (1 - f0) tanh(t / tau_f)
 *   fdot = (1 - f0) (1 - tanh^2(t / tau_f)) / tau_f
 * Inline, for the tests and tools (the controller evaluates the slope with
 * smc_slope_eval_q()).
 */
static inline void smc_slope_eval(const struct smc_slope *s, float dt, float tau_f, float *f, float *fdot)
{
  smc_slope_eval_tanh(s, smc_slope_tanh(s, dt, tau_f), tau_f, f, fdot);
}

#ifdef __cplusplus
}
#endif

#endif /* SMC_SLOPE_H */
