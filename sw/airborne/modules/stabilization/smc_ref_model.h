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
 * @file modules/stabilization/smc_ref_model.h
 * @brief Second-order attitude reference model with rate and acceleration
 *        limits: turns a commanded attitude (possibly a step) into a smooth
 *        reference x_d, xdot_d, xddot_d for the sliding-mode laws
 *        (CONTROL_SPEC section 4: the laws need all three).
 *
 * Per axis, with the commanded angle c and the reference state (x, v):
 *
 *     a = -2 zeta omega v - omega^2 (x - c)        (yaw: x - c wrapped)
 *     a = clamp(a, -max_accel, max_accel)
 *     a = clamp(a, (-max_rate - v)/dt, (max_rate - v)/dt)   (rate limit)
 *
 * The tick outputs (x, v, a) and then advances the state exactly for a
 * constant acceleration over dt:
 *
 *     x <- x + v dt + a dt^2 / 2,   v <- v + a dt
 *
 * so the triple handed to the law is consistent (xddot_d is the derivative
 * of xdot_d, xdot_d of x_d, over every tick), and |v| never exceeds
 * max_rate, |a| never exceeds max_accel. Because a is computed from the
 * state before the step, a commanded step shows up as xddot_d at once and as
 * x_d one tick later (never as a jump of x_d).
 *
 * No Paparazzi header: the host tests link the same object code.
 */

#ifndef SMC_REF_MODEL_H
#define SMC_REF_MODEL_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stdbool.h>

/** Number of axes of the reference model (roll, pitch, yaw). */
#define SMC_REF_AXES 3

/** Parameters of one axis. */
struct smc_ref_axis_config {
  float omega;     ///< natural frequency, rad/s (> 0)
  float zeta;      ///< damping ratio (> 0)
  float max_rate;  ///< limit of |xdot_d|, rad/s (> 0)
  float max_accel; ///< limit of |xddot_d|, rad/s^2 (> 0)
};

/** Parameters of the three axes. */
struct smc_ref_config {
  struct smc_ref_axis_config axis[SMC_REF_AXES];
};

/** Reference model state: x_d and xdot_d of the next tick. */
struct smc_ref_model {
  struct smc_ref_config p; ///< validated parameters
  float x[SMC_REF_AXES];    ///< reference angle, rad (yaw in (-pi, pi])
  float v[SMC_REF_AXES];    ///< reference rate, rad/s
};

/** Validate parameters: every field finite and > 0. */
bool smc_ref_config_valid(const struct smc_ref_config *p);

/**
 * Initialise with parameters and a zero state. Refuses (returns false and
 * leaves *r untouched) if p is NULL or invalid.
 */
bool smc_ref_model_init(struct smc_ref_model *r, const struct smc_ref_config *p);

/**
 * Replace the parameters, keeping the state; refused (false) if invalid.
 */
bool smc_ref_model_set_params(struct smc_ref_model *r, const struct smc_ref_config *p);

/**
 * Restart from an attitude at rest: x = x0 (yaw wrapped), v = 0.
 * Non-finite components of x0 are replaced by 0 (never poison the state).
 */
void smc_ref_model_reset(struct smc_ref_model *r, const float x0[SMC_REF_AXES]);

/**
 * One tick: output x_d, xdot_d, xddot_d for the commanded attitude c and
 * advance the state by dt.
 * @return false (state untouched, outputs = current x, v and zero
 *         acceleration) when c or dt is not finite or dt <= 0.
 */
bool smc_ref_model_step(struct smc_ref_model *r, const float c[SMC_REF_AXES], float dt,
                        float x_d[SMC_REF_AXES], float xdot_d[SMC_REF_AXES],
                        float xddot_d[SMC_REF_AXES]);

#ifdef __cplusplus
}
#endif

#endif /* SMC_REF_MODEL_H */
