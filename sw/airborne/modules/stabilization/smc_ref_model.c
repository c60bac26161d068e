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
 * @file modules/stabilization/smc_ref_model.c
 * @brief Second-order attitude reference model with rate and acceleration
 *        limits (see smc_ref_model.h for the equations).
 */

#include "smc_ref_model.h"
#include "smc_config.h" /* SMC_PB_*, SMC_AT_*: the tables' column values */
#include "smc_math.h" /* smc_wrap_pi: the one float wrap to (-pi, pi] */

#include <math.h>
#include <stddef.h>

const struct smc_ref_param_def smc_ref_params[SMC_REF_NPARAMS] = {
#define SMC_REF_AXIS(name, head, tail, unit, dp, dq, dr, lo, hi, bounds, doc, where) \
  { #name, unit, { dp##f, dq##f, dr##f }, (float)(lo), (float)(hi), (unsigned char)(bounds) },
#include "smc_params_ref.def"
#undef SMC_REF_AXIS
};

/* Every row applies to the airframe only (WHERE: AF, + GCS with a setting). */
#define SMC_REF_AXIS(name, head, tail, unit, dp, dq, dr, lo, hi, bounds, doc, where) \
  typedef char smc_ref_where_##name[(((where) & (SMC_AT_CORE | SMC_AT_MIXER | SMC_AT_SCEN)) == 0u && \
                                     ((where) & SMC_AT_AF) != 0u) ? 1 : -1];
#include "smc_params_ref.def"
#undef SMC_REF_AXIS

bool smc_ref_param_ok(enum smc_ref_param_id id, float v)
{
  if ((int)id < 0 || id >= SMC_REF_NPARAMS) {
    return false;
  }
  const struct smc_ref_param_def *p = &smc_ref_params[id];
  const bool above = (p->bounds & SMC_PB_OC) ? (v > p->lo) : (v >= p->lo);
  const bool below = (p->bounds & SMC_PB_CO) ? (v < p->hi) : (v <= p->hi);
  return isfinite(v) && above && below;
}

void smc_ref_config_default(struct smc_ref_config *p)
{
  if (p == NULL) {
    return;
  }
  for (int i = 0; i < SMC_REF_AXES; i++) {
#define SMC_REF_AXIS(name, ...) p->axis[i].name = smc_ref_params[SMC_REF_P_##name].def[i];
#include "smc_params_ref.def"
#undef SMC_REF_AXIS
  }
}

static float ref_clampf(float x, float lo, float hi)
{
  return (x < lo) ? lo : ((x > hi) ? hi : x);
}

bool smc_ref_config_valid(const struct smc_ref_config *p)
{
  if (p == NULL) {
    return false;
  }
  for (int i = 0; i < SMC_REF_AXES; i++) {
    const struct smc_ref_axis_config *a = &p->axis[i];
#define SMC_REF_AXIS(name, ...)                  \
    if (!smc_ref_param_ok(SMC_REF_P_##name, a->name)) { \
      return false;                              \
    }
#include "smc_params_ref.def"
#undef SMC_REF_AXIS
  }
  return true;
}

bool smc_ref_model_init(struct smc_ref_model *r, const struct smc_ref_config *p)
{
  if (r == NULL || !smc_ref_config_valid(p)) {
    return false;
  }
  r->p = *p;
  for (int i = 0; i < SMC_REF_AXES; i++) {
    r->x[i] = 0.0f;
    r->v[i] = 0.0f;
  }
  return true;
}

bool smc_ref_model_set_params(struct smc_ref_model *r, const struct smc_ref_config *p)
{
  if (r == NULL || !smc_ref_config_valid(p)) {
    return false;
  }
  r->p = *p;
  return true;
}

void smc_ref_model_reset(struct smc_ref_model *r, const float x0[SMC_REF_AXES])
{
  if (r == NULL) {
    return;
  }
  for (int i = 0; i < SMC_REF_AXES; i++) {
    float x = (x0 != NULL && isfinite(x0[i])) ? x0[i] : 0.0f;
    r->x[i] = (i == SMC_REF_AXES - 1) ? smc_wrap_pi(x) : x;
    r->v[i] = 0.0f;
  }
}

bool smc_ref_model_step(struct smc_ref_model *r, const float c[SMC_REF_AXES], float dt,
                        float x_d[SMC_REF_AXES], float xdot_d[SMC_REF_AXES],
                        float xddot_d[SMC_REF_AXES])
{
  bool ok = (r != NULL) && (c != NULL) && isfinite(dt) && dt > 0.0f;
  for (int i = 0; ok && i < SMC_REF_AXES; i++) {
    ok = isfinite(c[i]);
  }
  if (r == NULL) {
    return false;
  }
  for (int i = 0; i < SMC_REF_AXES; i++) {
    const struct smc_ref_axis_config *a = &r->p.axis[i];
    float acc = 0.0f;
    if (ok) {
      float err = r->x[i] - c[i];
      if (i == SMC_REF_AXES - 1) {
        err = smc_wrap_pi(err); /* yaw: shortest way round */
      }
      acc = -2.0f * a->zeta * a->omega * r->v[i] - a->omega * a->omega * err;
      /* rate limit first (keeps |v| <= max_rate after the step), then the
       * acceleration limit, which wins if the two conflict */
      acc = ref_clampf(acc, (-a->max_rate - r->v[i]) / dt, (a->max_rate - r->v[i]) / dt);
      acc = ref_clampf(acc, -a->max_accel, a->max_accel);
    }
    if (x_d != NULL) {
      x_d[i] = r->x[i];
    }
    if (xdot_d != NULL) {
      xdot_d[i] = r->v[i];
    }
    if (xddot_d != NULL) {
      xddot_d[i] = acc;
    }
    if (ok) {
      float x = r->x[i] + r->v[i] * dt + 0.5f * acc * dt * dt;
      r->x[i] = (i == SMC_REF_AXES - 1) ? smc_wrap_pi(x) : x;
      r->v[i] = ref_clampf(r->v[i] + acc * dt, -a->max_rate, a->max_rate);
    }
  }
  return ok;
}
