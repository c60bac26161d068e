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
  FR_ROW    ///< its row's range (smc_params.def, smc_param_ok; smc_params_setup.def, smc_setup_ok)
};

/** One field the core validates: its code, key (without "ctrl."), where, rule. */
struct field {
  enum smc_err err;
  const char *key;
  enum field_at at;
  enum field_rule rule;
  int param; ///< enum smc_param_id of a gain, -1 otherwise
  int setup; ///< enum smc_setup_id of a shared parameter, -1 otherwise
};


/* Every code the host can provoke through a key. A code not listed here
 * (a rule the core gains later) is still refused, with the core's text. */
#define ROW_AT_AXIS AT_AXIS
#define ROW_AT_ONE AT_CFG

static const struct field fields[] = {
  /* every gain: its own range, the row of smc_params.def (key = the row's name) */
#define SMC_PARAM(name, af, axes, type, unit, def, lo, hi, bounds, err, ...) \
  {SMC_PARAM_ERR(err, af), #name, ROW_AT_##axes, FR_ROW, SMC_PARAM_##name, -1},
#include "smc_params.def"
#undef SMC_PARAM
  /* the core's rules over several values (smc_config.c) */
  {SMC_ERR_ALPHA_BETA_ORDER, "alpha", AT_AXIS, FR_JOINT, SMC_PARAM_alpha, -1},
  {SMC_ERR_ALPHA_BETA_ORDER, "beta", AT_AXIS, FR_JOINT, SMC_PARAM_beta, -1},
  {SMC_ERR_DOB_L_DT, "dob_L", AT_AXIS, FR_JOINT, SMC_PARAM_dob_L, -1},
  {SMC_ERR_INCR_WN_DT, "incr_wn", AT_CFG, FR_JOINT, SMC_PARAM_incr_wn, -1},
  /* every shared parameter with a key and a range (smc_params_setup.def):
   * the core's (the model, the arming threshold) its own range, the mixer's
   * alone (T_min, T_max, thrust) jointly with T_min < T_max */
#define SETUP_ERR_CODE(x) x
#define SETUP_ERR_NONE SMC_OK
#define SETUP_FIELD_C(grp, mem) AT_CFG, FR_ROW
#define SETUP_FIELD_NO AT_MIXER, FR_JOINT
#define SETUP_FIELD(err, name, cfg) {SETUP_ERR_##err, #name, SETUP_FIELD_##cfg, -1, SMC_SETUP_##name},
#define SMC_SETUP(name, af, type, unit, def, lo, hi, bounds, err, cfg, mix, scen, ...) \
  SETUP_FIELD_IF_##scen(err, name, cfg)
#define SETUP_FIELD_IF_DEF(err, name, cfg) SETUP_FIELD(err, name, cfg)
#define SETUP_FIELD_IF_PLANT(err, name, cfg) SETUP_FIELD(err, name, cfg)
#define SETUP_FIELD_IF_OWN(err, name, cfg) SETUP_FIELD(err, name, cfg)
#define SETUP_FIELD_IF_NO(err, name, cfg)
#include "smc_params_setup.def"
#undef SMC_SETUP
  /* the mixer's rules over several values (smc_mixer.c) */
  {SMC_ERR_MIXER_MAP, "T_max", AT_MIXER, FR_JOINT, -1, -1},
  {SMC_ERR_MIXER_SCALE, "L", AT_MIXER, FR_JOINT, -1, -1},
  {SMC_ERR_MIXER_SCALE, "kT", AT_MIXER, FR_JOINT, -1, -1},
  {SMC_ERR_MIXER_SCALE, "kM", AT_MIXER, FR_JOINT, -1, -1},
};

#define NFIELDS (sizeof fields / sizeof fields[0])

static const char *const axis_name[SMC_AXES] = {"roll", "pitch", "yaw"};
static const char *const axis_key[SMC_AXES] = {"phi", "theta", "psi"};

/* Does the field, as the core sees it, break its own rule? */
static bool breaks_alone(const struct field *f, const struct smc_config *cfg, int axis)
{
  if (f->rule == FR_JOINT || f->at == AT_MIXER) {
    return false;
  }
  if (f->setup >= 0) {
    return !smc_setup_ok((enum smc_setup_id)f->setup, smc_setup_get(cfg, (enum smc_setup_id)f->setup));
  }
  return !smc_param_ok(&cfg->gains, (enum smc_param_id)f->param, axis);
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
