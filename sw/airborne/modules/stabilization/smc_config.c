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
 * @file modules/stabilization/smc_config.c
 * @brief Defaults (CONTROL_SPEC section 2; the values are smc_defaults.h) and
 *        validation (section 6).
 */

#include "smc_config.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

static const char *const smc_err_text[SMC_ERR_COUNT] = {
  [SMC_OK] = "ok",
  [SMC_ERR_NULL] = "null pointer",
  [SMC_ERR_LAW] = "unknown law (smc, ntsmc, svntsmc, svntsmc_fa, ntsmc_dob, svntsmc_dob, smc_dob, ismc, intsmc)",
  [SMC_ERR_SWITCH] = "unknown switching function (sign, tanh)",
  [SMC_ERR_ALPHA] = "alpha must be an odd positive integer",
  [SMC_ERR_BETA] = "beta must be an odd positive integer",
  [SMC_ERR_ALPHA_BETA_ORDER] = "need alpha < beta < 2 alpha",
  [SMC_ERR_XI] = "xi must be finite and > 0",
  [SMC_ERR_MU] = "mu must be finite and > 0",
  [SMC_ERR_LAMBDA] = "lambda must be finite and > 0",
  [SMC_ERR_PHI_BL] = "boundary layer Phi must be finite and > 0",
  [SMC_ERR_TAU_F] = "tau_f must be finite and > 0",
  [SMC_ERR_F_MIN] = "need 0 < f_min <= 1",
  [SMC_ERR_F_MAX] = "need 1 <= f_max, finite",
  [SMC_ERR_DOB_L] = "observer gain dob_L must be finite and > 0",
  [SMC_ERR_DOB_TAU] = "observer filter constant dob_tau must be finite and >= 0",
  [SMC_ERR_DOB_MAX] = "observer clamp dob_max must be finite and > 0",
  [SMC_ERR_INCR_WN] = "incremental filter frequency incr_wn must be finite and > 0",
  [SMC_ERR_INCR_ZETA] = "incremental filter damping: need 0 < incr_zeta <= 10",
  [SMC_ERR_INCR_ACT_TAU] = "incremental actuator model constant incr_act_tau must be finite and >= 0",
  [SMC_ERR_INCR_WN_DT] = "incremental filter beyond Nyquist: need incr_wn * dt < pi",
  [SMC_ERR_MODEL_MASS] = "mass m must be finite and > 0",
  [SMC_ERR_MODEL_ARM] = "arm L must be finite and > 0",
  [SMC_ERR_MODEL_INERTIA] = "need Jxx, Jyy, Jzz finite > 0 and Jr finite >= 0",
  [SMC_ERR_MODEL_ROTOR] = "kT and kM must be finite and > 0",
  [SMC_ERR_MODEL_COM] = "need c finite and g finite >= 0",
  [SMC_ERR_DT] = "control period dt must be finite and > 0",
  [SMC_ERR_DOB_L_DT] = "discrete observer unstable: need dob_L * dt < 2",
  [SMC_ERR_LIMITS] = "limits: need finite min < max around 0, sanity bounds > 0, theta_state_max < pi/2",
  [SMC_ERR_ARM_THRESHOLD] = "arm threshold must be finite and > 0",
  [SMC_ERR_U_MAX] = "torque limits u_max must be finite and > 0",
  [SMC_ERR_MIXER_MODE] = "unknown mixer mode or command map",
  [SMC_ERR_MIXER_THRUST] = "need finite 0 <= T_min < T_max (T_max may be inf) and finite failsafe thrust",
  [SMC_ERR_MIXER_MAP] = "command map: need finite T_full > T_min and cmd_min < cmd_max",
  [SMC_ERR_MIXER_SCALE] = "L, kT, kM out of scale: a mixer constant or rotor speed is not finite",
  /* the OWN codes of smc_params.def */
#define SMC_PARAM_TEXT_CODE(x) SMC_PARAM_EAT
#define SMC_PARAM_TEXT_OWN(af, name) [SMC_ERR_##af] = #name " outside the range of its row (smc_params.def)",
#define SMC_PARAM(name, af, axes, type, unit, def, lo, hi, bounds, err, ...) SMC_PARAM_TEXT_##err(af, name)
#include "smc_params.def"
#undef SMC_PARAM
};

const char *smc_err_str(enum smc_err err)
{
  if ((int)err < 0 || err >= SMC_ERR_COUNT || smc_err_text[err] == NULL) {
    return "unknown error";
  }
  return smc_err_text[err];
}

/* ---- the rows of smc_params.def ---- */

/** Where a row's value lives, by AXES. */
#define SMC_PARAM_OFF_AXIS(n) offsetof(struct smc_axis_gains, n)
#define SMC_PARAM_OFF_ONE(n) offsetof(struct smc_gains, n)
#define SMC_PARAM_PER_AXIS_AXIS 1u
#define SMC_PARAM_PER_AXIS_ONE 0u
#define SMC_PARAM_IS_ODD_F32 0u
#define SMC_PARAM_IS_ODD_ODD 1u
/** A default token as the float the core stores (DEF##f: never rounded through double). */
#define SMC_PARAM_DEF_F32(x) SMC_DEFAULT_F(x)
#define SMC_PARAM_DEF_ODD(x) ((float)(x))

const struct smc_param_def smc_params[SMC_PARAM_COUNT] = {
#define SMC_PARAM(name, af, axes, type, unit, def, lo, hi, bounds, err, scen, gmin, gmax, gstep, doc, where) \
  { (uint16_t)SMC_PARAM_OFF_##axes(name), SMC_PARAM_PER_AXIS_##axes, SMC_PARAM_IS_ODD_##type, (uint8_t)(bounds), \
    (uint8_t)(SMC_PARAM_ERR(err, af)), (uint8_t)(where), SMC_PARAM_DEF_##type(def), (float)(lo), (float)(hi) },
#include "smc_params.def"
#undef SMC_PARAM
};

/* ---- the rows of smc_params_setup.def ---- */

/** CFG column: the row's group and the member's offset in the group's struct. */
#define SMC_SP_STRUCT_top struct smc_config
#define SMC_SP_STRUCT_model struct smc_model
#define SMC_SP_STRUCT_limits struct smc_limits
#define SMC_SP_GROUP_top SMC_SG_TOP
#define SMC_SP_GROUP_model SMC_SG_MODEL
#define SMC_SP_GROUP_limits SMC_SG_LIMITS
#define SMC_SP_OFF_C(grp, mem) offsetof(SMC_SP_STRUCT_##grp, mem)
#define SMC_SP_OFF_NO 0u
#define SMC_SP_GRP_C(grp, mem) SMC_SP_GROUP_##grp
#define SMC_SP_GRP_NO SMC_SG_NONE
/** ERR column: CODE(x) is x, NONE no range check (SMC_OK). */
#define SMC_SP_ERR_CODE(x) x
#define SMC_SP_ERR_NONE SMC_OK
/** DEF column as the float the core stores: N(token) is token##f (never
 *  rounded through double), E(expr) the float expression; DEG N(token) is
 *  token##f * pi/180 in float; U32 and MIXER the integer. */
#define SMC_SP_FV_N(x) SMC_DEFAULT_F(x)
#define SMC_SP_FV_E(e) (e)
#define SMC_SP_IV_N(x) (x)
#define SMC_SP_DEF_F32(d) SMC_SP_FV_##d
#define SMC_SP_DEF_F32INF(d) SMC_SP_FV_##d
#define SMC_SP_DEF_DEG(d) (SMC_SP_FV_##d * SMC_DEG2RAD)
#define SMC_SP_DEF_U32(d) ((float)SMC_SP_IV_##d)
#define SMC_SP_DEF_MIXER(d) ((float)SMC_SP_IV_##d)

const struct smc_setup_def smc_setup_params[SMC_SETUP_COUNT] = {
#define SMC_SETUP(name, af, type, unit, def, lo, hi, bounds, err, cfg, mix, scen, doc, where) \
  { (uint16_t)SMC_SP_OFF_##cfg, (uint8_t)SMC_SP_GRP_##cfg, (uint8_t)SMC_ST_##type, (uint8_t)(bounds), \
    (uint8_t)SMC_SP_ERR_##err, (uint8_t)(where), SMC_SP_DEF_##type(def), (float)(lo), (float)(hi) },
#include "smc_params_setup.def"
#undef SMC_SETUP
};

/* WHERE must say what the CFG, MIX and SCEN columns say (a negative array
 * size otherwise); AF and GCS are checked against the module XML (CTest
 * params_xml). */
#define SMC_SP_HAS_C(grp, mem) 1
#define SMC_SP_HAS_NO 0
#define SMC_SP_HAS_M(mem) 1
#define SMC_SP_HAS_DEF 1
#define SMC_SP_HAS_PLANT 1
#define SMC_SP_HAS_OWN 1
#define SMC_SETUP(name, af, type, unit, def, lo, hi, bounds, err, cfg, mix, scen, doc, where)          \
  typedef char smc_setup_where_##name[((((where) & SMC_AT_CORE) != 0) == SMC_SP_HAS_##cfg &&          \
                                       (((where) & SMC_AT_MIXER) != 0) == SMC_SP_HAS_##mix &&         \
                                       (((where) & SMC_AT_SCEN) != 0) == SMC_SP_HAS_##scen) ? 1 : -1];
#include "smc_params_setup.def"
#undef SMC_SETUP
#define SMC_PARAM(name, af, axes, type, unit, def, lo, hi, bounds, err, scen, gmin, gmax, gstep, doc, where) \
  typedef char smc_param_where_##name[((where) & (SMC_AT_CORE | SMC_AT_SCEN)) == (SMC_AT_CORE | SMC_AT_SCEN) ? 1 : -1];
#include "smc_params.def"
#undef SMC_PARAM

bool smc_setup_ok(enum smc_setup_id id, float v)
{
  const struct smc_setup_def *p = &smc_setup_params[id];
  const bool above = (p->bounds & SMC_PB_OC) ? (v > p->lo) : (v >= p->lo);
  const bool below = (p->bounds & SMC_PB_CO) ? (v < p->hi) : (v <= p->hi);
  const bool number = (p->type == SMC_ST_F32INF) ? !isnan(v) : isfinite(v);
  return number && above && below;
}

/* The address of a core row's member, given the struct of its group. */
static const char *setup_at(const void *base, const struct smc_setup_def *p)
{
  return (const char *)base + p->off;
}

/* Row p's value at base (its group's struct) as a float. */
static float setup_value(const void *base, const struct smc_setup_def *p)
{
  if (p->type == SMC_ST_U32) {
    uint32_t n;
    memcpy(&n, setup_at(base, p), sizeof n);
    return (float)n;
  }
  float v;
  memcpy(&v, setup_at(base, p), sizeof v);
  return v;
}

/* Every row of group's default into base (its group's struct). */
static void setup_default(void *base, enum smc_setup_group group)
{
  for (int id = 0; id < SMC_SETUP_COUNT; id++) {
    const struct smc_setup_def *p = &smc_setup_params[id];
    char *at = (char *)base + p->off;
    if (p->group != (uint8_t)group) {
      continue;
    }
    if (p->type == SMC_ST_U32) {
      const uint32_t n = (uint32_t)p->def;
      memcpy(at, &n, sizeof n);
    } else {
      memcpy(at, &p->def, sizeof p->def);
    }
  }
}

/* The ranges of group's rows whose code is in [first, last], in code order
 * (rows of one code in row order): SMC_OK or the first broken row's code. */
static enum smc_err setup_check(const void *base, enum smc_setup_group group, enum smc_err first, enum smc_err last)
{
  for (int e = (int)first; e <= (int)last; e++) {
    for (int id = 0; id < SMC_SETUP_COUNT; id++) {
      const struct smc_setup_def *p = &smc_setup_params[id];
      if (p->group == (uint8_t)group && p->err == e && !smc_setup_ok((enum smc_setup_id)id, setup_value(base, p))) {
        return (enum smc_err)e;
      }
    }
  }
  return SMC_OK;
}

float smc_setup_get(const struct smc_config *c, enum smc_setup_id id)
{
  const struct smc_setup_def *p = &smc_setup_params[id];
  switch ((enum smc_setup_group)p->group) {
    case SMC_SG_TOP: return setup_value(c, p);
    case SMC_SG_MODEL: return setup_value(&c->model, p);
    case SMC_SG_LIMITS: return setup_value(&c->limits, p);
    default: return 0.0f;
  }
}

void smc_model_default(struct smc_model *m)
{
  setup_default(m, SMC_SG_MODEL);
}

/* The address of row p's value on axis in g. */
static const char *param_at(const struct smc_gains *g, const struct smc_param_def *p, int axis)
{
  const char *base = p->per_axis ? (const char *)&g->axis[axis] : (const char *)g;
  return base + p->off;
}

float smc_param_get(const struct smc_gains *g, enum smc_param_id id, int axis)
{
  const struct smc_param_def *p = &smc_params[id];
  if (p->is_odd) {
    int32_t n;
    memcpy(&n, param_at(g, p, axis), sizeof n);
    return (float)n;
  }
  float v;
  memcpy(&v, param_at(g, p, axis), sizeof v);
  return v;
}

bool smc_param_ok(const struct smc_gains *g, enum smc_param_id id, int axis)
{
  const struct smc_param_def *p = &smc_params[id];
  const float v = smc_param_get(g, id, axis);
  if (p->is_odd) {
    int32_t n;
    memcpy(&n, param_at(g, p, axis), sizeof n);
    if ((n % 2) == 0) {
      return false;
    }
  }
  const bool above = (p->bounds & SMC_PB_OC) ? (v > p->lo) : (v >= p->lo);
  const bool below = (p->bounds & SMC_PB_CO) ? (v < p->hi) : (v <= p->hi);
  return isfinite(v) && above && below;
}

enum smc_err smc_params_check(const struct smc_gains *g, enum smc_err first, enum smc_err last)
{
  /* Rule-major in code order: each row over axes 0, 1, 2 before the next,
   * so the code returned is that of the first rule any axis breaks. */
  for (int e = (int)first; e <= (int)last; e++) {
    for (int id = 0; id < SMC_PARAM_COUNT; id++) {
      const int axes = smc_params[id].per_axis ? SMC_AXES : 1;
      for (int i = 0; smc_params[id].err == e && i < axes; i++) {
        if (!smc_param_ok(g, (enum smc_param_id)id, i)) {
          return (enum smc_err)e;
        }
      }
    }
  }
  return SMC_OK;
}

void smc_gains_default(struct smc_gains *g)
{
  for (int id = 0; id < SMC_PARAM_COUNT; id++) {
    const struct smc_param_def *p = &smc_params[id];
    const int axes = p->per_axis ? SMC_AXES : 1;
    for (int i = 0; i < axes; i++) {
      char *at = (char *)(p->per_axis ? (void *)&g->axis[i] : (void *)g) + p->off;
      if (p->is_odd) {
        const int32_t n = (int32_t)p->def;
        memcpy(at, &n, sizeof n);
      } else {
        memcpy(at, &p->def, sizeof p->def);
      }
    }
  }
}

void smc_limits_default(struct smc_limits *l)
{
  setup_default(l, SMC_SG_LIMITS); /* phi_min, phi_max, theta_min, theta_max */
  l->angle_max = SMC_PI;
  l->theta_state_max = 89.0f * SMC_DEG2RAD;
  l->heading_max = 1000.0f;
  l->sp_angle_max = 2.0f * SMC_PI;
  l->rate_max = 50.0f;
  l->accel_max = 1e4f;
  l->omr_max = 1e4f;
}

void smc_config_default(struct smc_config *c)
{
  smc_model_default(&c->model);
  smc_gains_default(&c->gains);
  smc_limits_default(&c->limits);
  c->law = SMC_DEFAULT_LAW;
  c->sw = SMC_DEFAULT_SWITCH;
  c->dt = SMC_DEFAULT_F(SMC_DEFAULT_DT);
  setup_default(c, SMC_SG_TOP); /* arm_threshold, hold_ticks */
  for (int i = 0; i < SMC_AXES; i++) {
    c->u_max[i] = SMC_DEFAULT_F(SMC_DEFAULT_U_MAX);
  }
}

/** finite and strictly positive (NaN fails). */
static bool pos_finite(float x)
{
  return isfinite(x) && x > 0.0f;
}

enum smc_err smc_gains_validate(const struct smc_gains *g)
{
  if (g == NULL) {
    return SMC_ERR_NULL;
  }
  /* The rows' ranges (smc_params.def) in code order; the one rule over two
   * rows, alpha < beta < 2 alpha (1 < r < 2, spec section 2), right after
   * the rows it reads: 2 alpha in 64 bits so a huge alpha cannot overflow. */
  enum smc_err err = smc_params_check(g, (enum smc_err)(SMC_ERR_NULL + 1),
                                      (enum smc_err)(SMC_ERR_ALPHA_BETA_ORDER - 1));
  if (err != SMC_OK) {
    return err;
  }
  for (int i = 0; i < SMC_AXES; i++) {
    const struct smc_axis_gains *a = &g->axis[i];
    if (!(a->alpha < a->beta && (int64_t)a->beta < 2 * (int64_t)a->alpha)) {
      return SMC_ERR_ALPHA_BETA_ORDER;
    }
  }
  return smc_params_check(g, (enum smc_err)(SMC_ERR_ALPHA_BETA_ORDER + 1), (enum smc_err)(SMC_ERR_COUNT - 1));
}

enum smc_err smc_gains_validate_dt(const struct smc_gains *g, float dt)
{
  if (g == NULL) {
    return SMC_ERR_NULL;
  }
  for (int i = 0; i < SMC_AXES; i++) {
    /* Discrete error recursion e_n = (1 - L dt) e_{n-1} (smc_dob.h). */
    if (!(g->axis[i].dob_L * dt < 2.0f)) {
      return SMC_ERR_DOB_L_DT;
    }
  }
  /* A filter beyond the Nyquist frequency pi / dt filters nothing (spec 4.7). */
  if (!(g->incr_wn * dt < SMC_PI)) {
    return SMC_ERR_INCR_WN_DT;
  }
  return SMC_OK;
}

enum smc_err smc_model_validate(const struct smc_model *m)
{
  if (m == NULL) {
    return SMC_ERR_NULL;
  }
  /* the model's rows (smc_params_setup.def): m, L, inertias, rotor constants, c and g */
  return setup_check(m, SMC_SG_MODEL, SMC_ERR_MODEL_MASS, SMC_ERR_MODEL_COM);
}

enum smc_err smc_limits_validate(const struct smc_limits *l)
{
  if (l == NULL) {
    return SMC_ERR_NULL;
  }
  /* the setpoint limits are rows (smc_params_setup.def: finite, min < 0 < max);
   * the input sanity bounds are the core's own */
  const bool ranges = setup_check(l, SMC_SG_LIMITS, SMC_ERR_LIMITS, SMC_ERR_LIMITS) == SMC_OK;
  const bool sanity =
    pos_finite(l->angle_max) && pos_finite(l->theta_state_max) && l->theta_state_max < 0.5f * SMC_PI &&
    pos_finite(l->heading_max) && pos_finite(l->sp_angle_max) && pos_finite(l->rate_max) &&
    pos_finite(l->accel_max) && pos_finite(l->omr_max);
  if (!(ranges && sanity)) {
    return SMC_ERR_LIMITS;
  }
  return SMC_OK;
}

enum smc_err smc_config_validate(const struct smc_config *c)
{
  if (c == NULL) {
    return SMC_ERR_NULL;
  }
  if ((int)c->law < 0 || c->law >= SMC_LAW_COUNT) {
    return SMC_ERR_LAW;
  }
  if ((int)c->sw < 0 || c->sw >= SMC_SWITCH_COUNT) {
    return SMC_ERR_SWITCH;
  }
  enum smc_err err = smc_gains_validate(&c->gains);
  if (err != SMC_OK) {
    return err;
  }
  err = smc_model_validate(&c->model);
  if (err != SMC_OK) {
    return err;
  }
  if (!pos_finite(c->dt)) {
    return SMC_ERR_DT;
  }
  err = smc_gains_validate_dt(&c->gains, c->dt);
  if (err != SMC_OK) {
    return err;
  }
  err = smc_limits_validate(&c->limits);
  if (err != SMC_OK) {
    return err;
  }
  err = setup_check(c, SMC_SG_TOP, SMC_ERR_ARM_THRESHOLD, SMC_ERR_ARM_THRESHOLD); /* its row */
  if (err != SMC_OK) {
    return err;
  }
  for (int i = 0; i < SMC_AXES; i++) {
    if (!pos_finite(c->u_max[i])) {
      return SMC_ERR_U_MAX;
    }
  }
  return SMC_OK;
}
