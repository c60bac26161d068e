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
 * @file sitl/sitl_scenario_print.c
 * @brief A scenario as text: one key's value, the whole scenario as INI
 *        (--print-scenario) with its [law.NAME] sections, the key reference
 *        (--list-keys); where each key's value came from (FILE:LINE, --set,
 *        [law.NAME], default, the plant's value), and a key described with its
 *        value and source the way every refusal names it (docs/SITL.md "Bad input").
 */

#include "sitl_scenario.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "sitl_scenario_keys.h"

/* A double key's text: "" for NaN (unset), "inf", or the shortest exact decimal. */
static void double_text(double v, char *buf, size_t len)
{
  if (isnan(v)) {
    snprintf(buf, len, "%s", "");
  } else if (isinf(v)) {
    snprintf(buf, len, "inf");
  } else {
    sitl_fmt_double(v, buf, len);
  }
}

void sitl_key_value_text(const struct sitl_scenario *sc, const struct sitl_key_def *k, char *buf, size_t len)
{
  const char *at = (const char *)sc + k->off;
  switch (k->type) {
    case KT_DOUBLE:
    case KT_DOUBLE3:
    case KT_ODD:
      double_text(*(const double *)(const void *)at, buf, len);
      break;
    case KT_INT:
      snprintf(buf, len, "%d", *(const int *)(const void *)at);
      break;
    case KT_UINT:
      snprintf(buf, len, "%u", *(const unsigned *)(const void *)at);
      break;
    case KT_U64:
      snprintf(buf, len, "%llu", (unsigned long long)*(const uint64_t *)(const void *)at);
      break;
    case KT_LAW:
      snprintf(buf, len, "%s", at);
      break;
    case KT_SWITCH:
      snprintf(buf, len, "%s", sitl_key_word_switch((int)*(const enum smc_switch *)(const void *)at));
      break;
    case KT_MODEL:
      snprintf(buf, len, "%s", sitl_key_word_model((int)*(const enum sitl_plant_model *)(const void *)at));
      break;
    case KT_MIXER:
      snprintf(buf, len, "%s", sitl_key_word_mixer((int)*(const enum smc_mixer_mode *)(const void *)at));
      break;
    case KT_REF:
      sitl_ref_format((const struct sitl_ref *)(const void *)at, buf, len);
      break;
  }
}

/* True when section sec already appears in sitl_keys[0..i-1]. */
static bool section_seen_before(size_t i, const char *sec)
{
  for (size_t j = 0; j < i; j++) {
    if (strcmp(sitl_keys[j].section, sec) == 0) {
      return true;
    }
  }
  return false;
}

/* A per-axis override (NAME_phi, _theta, _psi), whose unset value is the all-axes key's. */
static bool per_axis_key(const struct sitl_key_def *k)
{
  const size_t n = strlen(k->name);
  const char *sfx[] = { "_phi", "_theta", "_psi" };
  for (size_t i = 0; i < 3; i++) {
    const size_t m = strlen(sfx[i]);
    if (n > m && strcmp(k->name + n - m, sfx[i]) == 0) {
      return true;
    }
  }
  return false;
}

/* What an unset (NaN) key means: the plant's value, the all-axes key's, or
 * (pid.kp, ki, kd, kff: issue 23) the value the controller derives itself. */
static const char *unset_text(const struct sitl_key_def *k, bool ini)
{
  if (k->flags & KF_PLANT) {
    return ini ? "plant's value" : "plant's";
  }
  if (per_axis_key(k)) {
    return ini ? "per-axis: ctrl value" : "ctrl value";
  }
  return ini ? "unset: the controller's own" : "unset";
}

static void write_key_line(const struct sitl_scenario *sc, const struct sitl_key_def *k, FILE *fp)
{
  char val[128];
  sitl_key_value_text(sc, k, val, sizeof val);
  if (val[0] == '\0') {
    fprintf(fp, "; %s = (%s)\n", k->name, unset_text(k, true));
  } else {
    fprintf(fp, "%s = %s\n", k->name, val);
  }
}

/* One [section] per section name, in the order of first appearance, even
 * where the key table lists a section's keys in two places (the baselines'
 * per-axis keys follow their all-axes keys), so the output is a valid INI. */
/* The law sections as INI (after sitl_scenario_write_ini's sections). */
static void law_sets_write(const struct sitl_scenario *sc, FILE *fp)
{
  const struct sitl_law_sets *ls = &sc->law_sets;
  const unsigned n = (ls->n < SITL_LAW_SETS_MAX) ? ls->n : SITL_LAW_SETS_MAX;
  for (unsigned i = 0; i < n; i++) {
    unsigned first = 0;
    while (strcmp(ls->law[first], ls->law[i]) != 0) {
      first++; /* bounded by i */
    }
    if (first != i) {
      continue; /* this law's section is already printed */
    }
    fprintf(fp, "\n[%s%s]\n", SITL_LAW_SECTION_PREFIX, ls->law[i]);
    for (unsigned j = i; j < n; j++) {
      if (strcmp(ls->law[j], ls->law[i]) == 0) {
        const char *eq = strchr(ls->kv[j], '=');
        fprintf(fp, "%.*s = %s\n", (int)(eq - ls->kv[j]), ls->kv[j], eq + 1);
      }
    }
  }
}

void sitl_scenario_write_ini(const struct sitl_scenario *sc, FILE *fp)
{
  for (size_t i = 0; i < sitl_nkeys; i++) {
    if (section_seen_before(i, sitl_keys[i].section)) {
      continue;
    }
    fprintf(fp, "%s[%s]\n", i == 0 ? "" : "\n", sitl_keys[i].section);
    for (size_t j = i; j < sitl_nkeys; j++) {
      if (strcmp(sitl_keys[j].section, sitl_keys[i].section) == 0) {
        write_key_line(sc, &sitl_keys[j], fp);
      }
    }
  }
  law_sets_write(sc, fp);
}

void sitl_scenario_write_keys(FILE *fp)
{
  struct sitl_scenario d;
  char val[128];
  sitl_scenario_defaults(&d);
  for (size_t i = 0; i < sitl_nkeys; i++) {
    sitl_key_value_text(&d, &sitl_keys[i], val, sizeof val);
    if (val[0] == '\0') {
      snprintf(val, sizeof val, "%s", unset_text(&sitl_keys[i], false));
    }
    fprintf(fp, "%s.%s\t%s\t%s\t%s\n", sitl_keys[i].section, sitl_keys[i].name, val, sitl_keys[i].unit, sitl_keys[i].doc);
  }
}

int sitl_scenario_value(const struct sitl_scenario *sc, const char *key, char *buf, size_t len)
{
  const struct sitl_key_def *k = sitl_key_find_dotted(key);
  struct sitl_scenario r = *sc;
  if (k == NULL) {
    return 1;
  }
  sitl_scenario_resolve(&r);
  sitl_key_value_text(&r, k, buf, len);
  return 0;
}

/* ---- Where each value came from ---- */

void sitl_sources_init(struct sitl_sources *src)
{
  memset(src, 0, sizeof *src);
}

void sitl_sources_where(const struct sitl_sources *src, const char *key, char *buf, size_t len)
{
  const struct sitl_key_def *k = sitl_key_find_dotted(key);
  int line;
  if (src == NULL) {
    snprintf(buf, len, "%s", "");
    return;
  }
  if (k == NULL) {
    snprintf(buf, len, "?");
    return;
  }
  line = src->line[k - sitl_keys];
  if (line > 0) {
    snprintf(buf, len, "%s:%d", src->file != NULL ? src->file : "?", line);
  } else if (line == SITL_SRC_SET) {
    snprintf(buf, len, "--set");
  } else if (line == SITL_SRC_LAW) {
    snprintf(buf, len, "[law.NAME]"); /* sitl_scenario_describe names the law */
  } else if ((k->flags & KF_PLANT) && strcmp(k->name, "thrust") != 0) {
    /* Left at the plant's value: that value came from plant.NAME. */
    char pk[48], pw[160];
    /* ctrl.incr_act_tau is the nominal rotor lag, plant.motor_tau */
    snprintf(pk, sizeof pk, "plant.%s", (strcmp(k->name, "incr_act_tau") == 0) ? "motor_tau" : k->name);
    sitl_sources_where(src, pk, pw, sizeof pw);
    snprintf(buf, len, "default: %s, %s", pk, pw);
  } else if (k->flags & KF_PLANT) {
    snprintf(buf, len, "default: ctrl.m * ctrl.g");
  } else {
    snprintf(buf, len, "default");
  }
}

void sitl_scenario_describe(const struct sitl_scenario *sc, const struct sitl_sources *src,
                            const char *key, char *buf, size_t len)
{
  char val[128], where[200];
  if (sitl_scenario_value(sc, key, val, sizeof val) != 0) {
    snprintf(val, sizeof val, "?");
  }
  if (val[0] == '\0') {
    snprintf(val, sizeof val, "(unset)");
  }
  const struct sitl_key_def *k = sitl_key_find_dotted(key);
  if (src != NULL && k != NULL && src->line[k - sitl_keys] == SITL_SRC_LAW) {
    snprintf(where, sizeof where, "[law.%s]", sc->run.law);
  } else {
    sitl_sources_where(src, key, where, sizeof where);
  }
  if (where[0] != '\0') {
    snprintf(buf, len, "%s = %s (%s)", key, val, where);
  } else {
    snprintf(buf, len, "%s = %s", key, val);
  }
}
