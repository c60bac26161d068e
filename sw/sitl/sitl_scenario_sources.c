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
 * @file sitl/sitl_scenario_sources.c
 * @brief Where each key's value came from (FILE:LINE, --set, [law.NAME],
 *        default, the plant's value), and a key described with its value and
 *        source the way every refusal names it (docs/SITL.md "Bad input").
 */

#include "sitl_scenario.h"

#include <stdio.h>
#include <string.h>

#include "sitl_scenario_keys.h"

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
