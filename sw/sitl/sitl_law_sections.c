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
 * @file sitl/sitl_law_sections.c
 * @brief Law-scoped keys ([law.NAME] sections), see sitl_law_sections.h.
 */

#include "sitl_law_sections.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sitl_law_names.h"
#include "sitl_scenario.h"

/* Sections a law may not scope: they describe the plant, the environment or
 * the campaign, which every law of a paired comparison must share. */
static const char *const law_sets_denied[] = { "run", "plant", "init", "ref", "wind",
                                               "aero", "sensors", "fault", "mc", "ident" };

static int law_sets_section_denied(const char *sec, size_t n)
{
  for (size_t i = 0; i < sizeof law_sets_denied / sizeof law_sets_denied[0]; i++) {
    if (strlen(law_sets_denied[i]) == n && strncmp(law_sets_denied[i], sec, n) == 0) {
      return 1;
    }
  }
  return 0;
}

int sitl_law_sections_add(struct sitl_scenario *sc, const char *section, const char *key, const char *value,
                      char *err, size_t errlen)
{
  char ssec[80], skey[80], names[256];
  sitl_scenario_sanitize(section, ssec, sizeof ssec);
  sitl_scenario_sanitize(key, skey, sizeof skey);
  const char *law = section + strlen(SITL_LAW_SECTION_PREFIX);
  if (!sitl_law_find(law, NULL)) {
    sitl_law_names(names, sizeof names);
    snprintf(err, errlen, "[%s]: unknown law in section name (valid: %s)", ssec, names);
    return 1;
  }
  const char *dot = strchr(key, '.');
  if (dot == NULL || dot == key || dot[1] == '\0') {
    snprintf(err, errlen, "[%s] %s: expected SECTION.KEY = VALUE (e.g. ctrl.mu_phi = 12)", ssec, skey);
    return 1;
  }
  if (law_sets_section_denied(key, (size_t)(dot - key))) {
    snprintf(err, errlen, "[%s] %s: only controller keys (ctrl.*, pid.*, indi.*, ...) can be law-scoped; "
             "plant, environment, run and mc keys are shared by every law", ssec, skey);
    return 1;
  }
  struct sitl_law_sets *ls = &sc->law_sets;
  if (ls->n >= SITL_LAW_SETS_MAX) {
    snprintf(err, errlen, "[%s] %s: more than %d law-scoped keys", ssec, skey, SITL_LAW_SETS_MAX);
    return 1;
  }
  char kv[SITL_LAW_SET_LEN];
  int w = snprintf(kv, sizeof kv, "%s=%s", key, value);
  if (w < 0 || (size_t)w >= sizeof kv) {
    snprintf(err, errlen, "[%s] %s: assignment longer than %d characters", ssec, skey, SITL_LAW_SET_LEN - 1);
    return 1;
  }
  /* The key and value must be valid now, not at the first run of that law. */
  struct sitl_scenario *tmp = malloc(sizeof *tmp);
  if (tmp == NULL) {
    snprintf(err, errlen, "[%s] %s: out of memory", ssec, skey);
    return 1;
  }
  *tmp = *sc;
  char msg[300];
  int rc = sitl_scenario_set(tmp, kv, msg, sizeof msg);
  free(tmp);
  if (rc != 0) {
    snprintf(err, errlen, "[%s] %s", ssec, msg);
    return 1;
  }
  snprintf(ls->law[ls->n], sizeof ls->law[ls->n], "%s", law);
  memcpy(ls->kv[ls->n], kv, (size_t)w + 1u);
  ls->n++;
  return 0;
}

int sitl_law_sections_apply(struct sitl_scenario *sc, struct sitl_sources *src, char *err, size_t errlen)
{
  const struct sitl_law_sets *ls = &sc->law_sets;
  for (unsigned i = 0; i < ls->n && i < SITL_LAW_SETS_MAX; i++) {
    if (strcmp(ls->law[i], sc->run.law) != 0) {
      continue;
    }
    char msg[300];
    if (sitl_scenario_set_marked(sc, src, ls->kv[i], SITL_SRC_LAW, msg, sizeof msg) != 0) {
      snprintf(err, errlen, "[law.%s] %s", ls->law[i], msg);
      return 1;
    }
  }
  return 0;
}
