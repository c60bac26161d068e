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
 * @file modules/stabilization/smc_dob.h
 * @brief Per-axis nonlinear disturbance observer of the *_dob laws
 *        (docs/CONTROL.md section "Disturbance-observer laws"): Chen's
 *        NDOB for xddot = a + d, with a first-order low-pass on the
 *        estimate, an estimate clamp with anti-windup, and a fade to zero
 *        when the law in force has no observer.
 *
 * Continuous form (Chen, IEEE Trans. Ind. Electron. 47(4), 2000, Eq. 12
 * specialised to one rate state): with a the REALISED virtual acceleration
 *   dhat = z + L xdot,   zdot = -L dhat - L a   =>   dhat' = L (d - dhat),
 * then the used estimate dhat_f' = (dhat - dhat_f) / tau.
 *
 * Discrete form at tick n (forward Euler on z, a_{n-1} the virtual
 * acceleration realised over [t_{n-1}, t_n], backward Euler on the filter):
 *   z_n      = z_{n-1} - L dt (dhat_{n-1} + a_{n-1})
 *   dhat_n   = clamp(z_n + L xdot_n, +-dmax)    (z re-anchored when clamped)
 *   dhat_f,n = dhat_f,n-1 + beta (dhat_n - dhat_f,n-1),  beta = dt / (tau + dt)
 * For a constant d and a zero-order-held a this is exact:
 *   d - dhat_n = (1 - L dt)^n (d - dhat_0), stable for 0 < L dt < 2.
 */

#ifndef SMC_DOB_H
#define SMC_DOB_H

#ifdef __cplusplus
extern "C" {
#endif

#include "smc_config.h"

/** Per-axis observer coefficients derived once from validated gains and dt. */
struct smc_dob_coeffs {
  float L;    ///< observer gain, 1/s
  float Ldt;  ///< L dt (0 < L dt < 2, validated)
  float beta; ///< low-pass coefficient dt / (tau + dt), in (0, 1]
  float dmax; ///< estimate clamp, rad/s^2
};

/** Per-axis observer state. */
struct smc_dob {
  float z;   ///< internal state: dhat - L xdot
  float raw; ///< dhat, the unfiltered estimate (rad/s^2)
  float est; ///< dhat_f, the filtered estimate subtracted from v (rad/s^2)
};

/** Coefficients of one axis (gains and dt assumed validated). */
void smc_dob_coeffs_from_gains(const struct smc_axis_gains *g, float dt, struct smc_dob_coeffs *c);

/**
 * Re-anchor at tick n without an update: both estimates take est (clamped)
 * and z = est - L xdot, so the next update starts from est whatever xdot
 * was. Used on entry, on switching into an observer law, after gain changes
 * and on recovery from bad input.
 */
void smc_dob_anchor(const struct smc_dob_coeffs *c, struct smc_dob *d, float est, float xdot);

/**
 * One observer tick from the state prev into next (prev == next allowed:
 * every field of prev is read before it is written): xdot = measured rate
 * at this tick, a_prev = virtual acceleration realised since the last tick.
 * Returns the filtered estimate. Inline: every tick of the observer laws,
 * three times; the controller writes a working copy without copying the
 * state in first (issue 11).
 */
static inline float smc_dob_update_to(const struct smc_dob_coeffs *c, const struct smc_dob *prev,
                                      struct smc_dob *next, float xdot, float a_prev)
{
  const float est = prev->est;
  /* zdot = -L (dhat + a): forward Euler over the last tick. */
  float z = prev->z - c->Ldt * (prev->raw + a_prev);
  const float lxd = c->L * xdot;
  float raw = z + lxd;
  if (fabsf(raw) > c->dmax) {
    /* Anti-windup: the estimate stays at its bound and z follows it, so
     * leaving the bound needs no unwinding. (NaN fails the test and is
     * caught by the step's finiteness check.) */
    raw = smc_clampf(raw, -c->dmax, c->dmax);
    z = raw - lxd;
  }
  next->z = z;
  next->raw = raw;
  next->est = est + c->beta * (raw - est);
  return next->est;
}

/** smc_dob_update_to() in place. */
static inline float smc_dob_update(const struct smc_dob_coeffs *c, struct smc_dob *d, float xdot, float a_prev)
{
  return smc_dob_update_to(c, d, d, xdot, a_prev);
}

/**
 * One tick of a law without observer: the filter's input is zero, so a
 * residual estimate left by an observer law relaxes to 0 with tau (bumpless
 * switch out); below SMC_DOB_FLUSH it is set to exactly 0. Returns est.
 */
float smc_dob_fade(const struct smc_dob_coeffs *c, struct smc_dob *d);

/** |est| below which a fading estimate is flushed to exactly 0, rad/s^2. */
#define SMC_DOB_FLUSH 1e-6f

#ifdef __cplusplus
}
#endif

#endif /* SMC_DOB_H */
