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

/**
 * Parameters of one axis: one float member per SMC_REF_AXIS row of
 * smc_params_ref.def, in the rows' order (omega, zeta, max_rate: limit of
 * |xdot_d|, max_accel: limit of |xddot_d|).
 */
struct smc_ref_axis_config {
#define SMC_REF_AXIS(name, ...) float name;
#include "smc_params_ref.def"
#undef SMC_REF_AXIS
};

/** Row ids of the SMC_REF_AXIS rows of smc_params_ref.def. */
enum smc_ref_param_id {
#define SMC_REF_AXIS(name, ...) SMC_REF_P_##name,
#include "smc_params_ref.def"
#undef SMC_REF_AXIS
  SMC_REF_NPARAMS
};

/** One SMC_REF_AXIS row as the core holds it. */
struct smc_ref_param_def {
  const char *name;         ///< member of struct smc_ref_axis_config
  const char *unit;         ///< SI unit ("" for none)
  float def[SMC_REF_AXES];  ///< default per axis (roll, pitch, yaw)
  float lo, hi;             ///< range
  unsigned char bounds;     ///< SMC_PB_* (smc_config.h)
};

/** The rows of smc_params_ref.def, by enum smc_ref_param_id. */
extern const struct smc_ref_param_def smc_ref_params[SMC_REF_NPARAMS];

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

/** Validate parameters: every field finite and in its row's range
 *  (smc_params_ref.def: every row (0, inf)). */
bool smc_ref_config_valid(const struct smc_ref_config *p);

/** Does value v lie in row id's range (finite, inside LO, HI as BOUNDS says)? */
bool smc_ref_param_ok(enum smc_ref_param_id id, float v);

/** The rows' defaults, per axis (a valid configuration). */
void smc_ref_config_default(struct smc_ref_config *p);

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
