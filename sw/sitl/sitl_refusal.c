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
 * @file sitl/sitl_refusal.c
 * @brief Core refusals mapped to keys (sitl_refusal.h).
 */

#include "sitl_refusal.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/** Where the core reads a field from (struct smc_config, per axis, or the mixer). */
enum field_at { AT_AXIS, AT_CFG, AT_MIXER };

/** The rule a field breaks on its own (CONTROL_SPEC 6, smc_config.c). */
enum field_rule {
  FR_JOINT, ///< only jointly with the other fields of its code
  FR_POS,   ///< finite and > 0
  FR_NONNEG, ///< finite and >= 0
  FR_FINITE, ///< finite
  FR_ODD    ///< odd and > 0 (int32)
};

/** One field the core validates: its code, key (without "ctrl."), where, rule. */
struct field {
  enum smc_err err;
  const char *key;
  enum field_at at;
  size_t off;
  enum field_rule rule;
};

#define AXF(f) offsetof(struct smc_axis_gains, f)
#define CFF(f) offsetof(struct smc_config, f)

/* Every code the host can provoke through a key. A code not listed here
 * (a rule the core gains later) is still refused, with the core's text. */
static const struct field fields[] = {
  {SMC_ERR_ALPHA, "alpha", AT_AXIS, AXF(alpha), FR_ODD},
  {SMC_ERR_BETA, "beta", AT_AXIS, AXF(beta), FR_ODD},
  {SMC_ERR_ALPHA_BETA_ORDER, "alpha", AT_AXIS, AXF(alpha), FR_JOINT},
  {SMC_ERR_ALPHA_BETA_ORDER, "beta", AT_AXIS, AXF(beta), FR_JOINT},
  {SMC_ERR_XI, "xi", AT_AXIS, AXF(xi), FR_POS},
  {SMC_ERR_MU, "mu", AT_AXIS, AXF(mu), FR_POS},
  {SMC_ERR_LAMBDA, "lambda", AT_AXIS, AXF(lambda), FR_POS},
  {SMC_ERR_PHI_BL, "phi_bl", AT_CFG, CFF(gains.phi_bl), FR_POS},
  {SMC_ERR_TAU_F, "tau_f", AT_CFG, CFF(gains.tau_f), FR_POS},
  {SMC_ERR_F_MIN, "f_min", AT_CFG, CFF(gains.f_min), FR_JOINT},
  {SMC_ERR_F_MAX, "f_max", AT_CFG, CFF(gains.f_max), FR_JOINT},
  {SMC_ERR_MODEL_MASS, "m", AT_CFG, CFF(model.m), FR_POS},
  {SMC_ERR_MODEL_ARM, "L", AT_CFG, CFF(model.L), FR_POS},
  {SMC_ERR_MODEL_INERTIA, "Jxx", AT_CFG, CFF(model.Jxx), FR_POS},
  {SMC_ERR_MODEL_INERTIA, "Jyy", AT_CFG, CFF(model.Jyy), FR_POS},
  {SMC_ERR_MODEL_INERTIA, "Jzz", AT_CFG, CFF(model.Jzz), FR_POS},
  {SMC_ERR_MODEL_INERTIA, "Jr", AT_CFG, CFF(model.Jr), FR_NONNEG},
  {SMC_ERR_MODEL_ROTOR, "kT", AT_CFG, CFF(model.kT), FR_POS},
  {SMC_ERR_MODEL_ROTOR, "kM", AT_CFG, CFF(model.kM), FR_POS},
  {SMC_ERR_MODEL_COM, "c", AT_CFG, CFF(model.c), FR_FINITE},
  {SMC_ERR_MODEL_COM, "g", AT_CFG, CFF(model.g), FR_NONNEG},
  {SMC_ERR_ARM_THRESHOLD, "arm_threshold", AT_CFG, CFF(arm_threshold), FR_POS},
  {SMC_ERR_DOB_L, "dob_L", AT_AXIS, AXF(dob_L), FR_POS},
  {SMC_ERR_DOB_L_DT, "dob_L", AT_AXIS, AXF(dob_L), FR_JOINT},
  {SMC_ERR_DOB_TAU, "dob_tau", AT_AXIS, AXF(dob_tau), FR_NONNEG},
  {SMC_ERR_DOB_MAX, "dob_max", AT_AXIS, AXF(dob_max), FR_POS},
  {SMC_ERR_INCR_WN, "incr_wn", AT_CFG, CFF(gains.incr_wn), FR_POS},
  {SMC_ERR_INCR_WN_DT, "incr_wn", AT_CFG, CFF(gains.incr_wn), FR_JOINT},
  {SMC_ERR_INCR_ZETA, "incr_zeta", AT_CFG, CFF(gains.incr_zeta), FR_JOINT},
  {SMC_ERR_INCR_ACT_TAU, "incr_act_tau", AT_CFG, CFF(gains.incr_act_tau), FR_NONNEG},
  {SMC_ERR_MIXER_THRUST, "T_min", AT_MIXER, 0, FR_JOINT},
  {SMC_ERR_MIXER_THRUST, "T_max", AT_MIXER, 0, FR_JOINT},
  {SMC_ERR_MIXER_THRUST, "thrust", AT_MIXER, 0, FR_JOINT},
  {SMC_ERR_MIXER_MAP, "T_max", AT_MIXER, 0, FR_JOINT},
  {SMC_ERR_MIXER_SCALE, "L", AT_MIXER, 0, FR_JOINT},
  {SMC_ERR_MIXER_SCALE, "kT", AT_MIXER, 0, FR_JOINT},
  {SMC_ERR_MIXER_SCALE, "kM", AT_MIXER, 0, FR_JOINT},
};

#define NFIELDS (sizeof fields / sizeof fields[0])

static const char *const axis_name[SMC_AXES] = {"roll", "pitch", "yaw"};
static const char *const axis_key[SMC_AXES] = {"phi", "theta", "psi"};

/* Does the field, as the core sees it, break its own rule? */
static bool breaks_alone(const struct field *f, const struct smc_config *cfg, int axis)
{
  const char *base = (f->at == AT_AXIS) ? (const char *)&cfg->gains.axis[axis] : (const char *)cfg;
  if (f->rule == FR_JOINT || f->at == AT_MIXER) {
    return false;
  }
  if (f->rule == FR_ODD) {
    int32_t n;
    memcpy(&n, base + f->off, sizeof n);
    return !(n > 0 && n % 2 == 1);
  }
  {
    float v;
    memcpy(&v, base + f->off, sizeof v);
    if (!isfinite(v)) {
      return true;
    }
    return (f->rule == FR_POS) ? !(v > 0.0f) : (f->rule == FR_NONNEG) ? !(v >= 0.0f) : false;
  }
}

/* The key as the user wrote it: ctrl.NAME_AXIS when that override is set. */
static void key_as_written(const struct sitl_scenario *sc, const struct field *f, int axis, char *buf,
                           size_t len)
{
  char k[48], v[64];
  snprintf(k, sizeof k, "ctrl.%s_%s", f->key, axis_key[axis]);
  if (f->at == AT_AXIS && sitl_scenario_value(sc, k, v, sizeof v) == 0 && v[0] != '\0') {
    snprintf(buf, len, "%s", k);
  } else {
    snprintf(buf, len, "ctrl.%s", f->key);
  }
}

/* " (VALUE in single precision)" when the core's float lost what was written. */
static void precision_note(const struct sitl_scenario *sc, const char *key, char *buf, size_t len)
{
  char v[64];
  double d;
  float f;
  buf[0] = '\0';
  if (sitl_scenario_value(sc, key, v, sizeof v) != 0) {
    return;
  }
  d = strtod(v, NULL);
  f = (float)d;
  if (isfinite(d) && d != 0.0 && (f == 0.0f || isinf(f) || !isnormal(f))) {
    snprintf(buf, len, " (%g in single precision)", (double)f);
  }
}

/* Append "KEY = VALUE (WHERE)" of every field of code e the refusal blames. */
static void blame_fields(const struct sitl_scenario *sc, const struct sitl_sources *src,
                         const struct smc_config *cfg, enum smc_err e, int axis, char *buf, size_t len)
{
  bool any_alone = false;
  size_t used = 0;
  buf[0] = '\0';
  for (size_t i = 0; i < NFIELDS; i++) {
    any_alone = any_alone || (fields[i].err == e && breaks_alone(&fields[i], cfg, axis));
  }
  for (size_t i = 0; i < NFIELDS && used < len; i++) {
    char key[48], one[256], note[48];
    if (fields[i].err != e || (any_alone && !breaks_alone(&fields[i], cfg, axis))) {
      continue;
    }
    key_as_written(sc, &fields[i], axis, key, sizeof key);
    sitl_scenario_describe(sc, src, key, one, sizeof one);
    precision_note(sc, key, note, sizeof note);
    int w = snprintf(buf + used, len - used, "%s%s%s", used ? ", " : "", one, note);
    used = (w < 0) ? len : used + (size_t)w;
  }
}

/* For a code fields[] does not list (a rule the core gains later): every
 * ctrl key the core's text names ("observer gain dob_L must be ..."). */
static void blame_by_text(const struct sitl_scenario *sc, const struct sitl_sources *src, enum smc_err e,
                          char *buf, size_t len)
{
  const char *t = smc_err_str(e);
  size_t used = 0;
  buf[0] = '\0';
  while (*t != '\0' && used < len) {
    char key[48], val[64], one[256];
    size_t n = strspn(t, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_");
    if (n == 0) {
      t++;
      continue;
    }
    snprintf(key, sizeof key, "ctrl.%.*s", (int)(n < 40 ? n : 40), t);
    t += n;
    if (sitl_scenario_value(sc, key, val, sizeof val) != 0 || strstr(buf, key) != NULL) {
      continue;
    }
    sitl_scenario_describe(sc, src, key, one, sizeof one);
    int w = snprintf(buf + used, len - used, "%s%s", used ? ", " : "", one);
    used = (w < 0) ? len : used + (size_t)w;
  }
}

/* The first axis whose own gains give code e (gains copied to every axis);
 * -1 for a code of no per-axis field. */
static int failing_axis(const struct smc_config *cfg, enum smc_err e)
{
  const struct smc_gains *g = &cfg->gains;
  bool per_axis = false;
  for (size_t i = 0; i < NFIELDS; i++) {
    per_axis = per_axis || (fields[i].err == e && fields[i].at == AT_AXIS);
  }
  for (int i = 0; per_axis && i < SMC_AXES; i++) {
    struct smc_config one = *cfg; /* whole config: some rules need dt (dob_L dt < 2) */
    for (int j = 0; j < SMC_AXES; j++) {
      one.gains.axis[j] = g->axis[i];
    }
    if (smc_config_validate(&one) == e) {
      return i;
    }
  }
  return -1;
}

/* The one-line refusal for core code e. */
int sitl_refuse_core(const struct sitl_scenario *sc, const struct sitl_sources *src,
                     const struct smc_config *cfg, enum smc_err e, char *err, size_t errlen)
{
  char blamed[600], axis_txt[48] = "";
  int axis = failing_axis(cfg, e);
  if (axis >= 0) {
    snprintf(axis_txt, sizeof axis_txt, ", %s axis", axis_name[axis]);
  }
  blame_fields(sc, src, cfg, e, axis < 0 ? 0 : axis, blamed, sizeof blamed);
  if (blamed[0] == '\0') {
    blame_by_text(sc, src, e, blamed, sizeof blamed);
  }
  if (blamed[0] == '\0') {
    snprintf(blamed, sizeof blamed, "ctrl");
  }
  snprintf(err, errlen, "%s%s: refused by the core: %s", blamed, axis_txt, smc_err_str(e));
  return 1;
}
