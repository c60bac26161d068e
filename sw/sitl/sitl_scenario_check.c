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
 * @file sitl/sitl_scenario_check.c
 * @brief The cross-key rules a single key cannot check (on the resolved
 *        scenario, sitl_scenario_resolve in sitl_scenario_defaults.c).
 */

#include "sitl_scenario.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sitl_law_names.h"

int sitl_scenario_check(const struct sitl_scenario *sc, char *err, size_t errlen)
{
  return sitl_scenario_check_src(sc, NULL, err, errlen);
}

/* A physics rule "KEY rule" (sitl_*_validate) as "KEY = VALUE (WHERE): rule". */
static void decorate_physics(const struct sitl_scenario *sc, const struct sitl_sources *src, char *err,
                             size_t errlen)
{
  char key[64], what[160], rule[256];
  const char *sp = strchr(err, ' ');
  size_t n = (sp != NULL) ? (size_t)(sp - err) : 0;
  if (n == 0 || n >= sizeof key) {
    return;
  }
  memcpy(key, err, n);
  key[n] = '\0';
  if (sitl_scenario_value(sc, key, what, sizeof what) != 0) {
    return; /* not a key of ours (e.g. "dt"): leave the message as it is */
  }
  snprintf(rule, sizeof rule, "%s", sp + 1);
  sitl_scenario_describe(sc, src, key, what, sizeof what);
  snprintf(err, errlen, "%s: %s", what, rule);
}

int sitl_scenario_check_src(const struct sitl_scenario *sc, const struct sitl_sources *src, char *err,
                            size_t errlen)
{
  struct sitl_scenario r = *sc;
  sitl_scenario_resolve(&r);
  return sitl_scenario_check_resolved(&r, sc, src, err, errlen);
}

int sitl_scenario_check_resolved(const struct sitl_scenario *res, const struct sitl_scenario *sc,
                                 const struct sitl_sources *src, char *err, size_t errlen)
{
  char names[256], a[160], b[160];
  if (!sitl_law_find(res->run.law, NULL)) {
    sitl_law_names(names, sizeof names);
    sitl_scenario_describe(sc, src, "run.law", a, sizeof a);
    snprintf(err, errlen, "%s: unknown law (valid: %s)", a, names);
    return 1;
  }
  if (!(res->ctrl.T_min < res->ctrl.T_max)) {
    sitl_scenario_describe(sc, src, "ctrl.T_min", a, sizeof a);
    sitl_scenario_describe(sc, src, "ctrl.T_max", b, sizeof b);
    snprintf(err, errlen, "%s must be below %s", a, b);
    return 1;
  }
  if (res->ctrl.mixer == SMC_MIXER_FLIGHT && !(res->ctrl.thrust >= 4.0 * res->ctrl.T_min && res->ctrl.thrust <= 4.0 * res->ctrl.T_max)) {
    sitl_scenario_describe(sc, src, "ctrl.thrust", a, sizeof a);
    snprintf(err, errlen, "%s must be within [4 ctrl.T_min, 4 ctrl.T_max] = [%g, %g] N in flight mode", a,
             4.0 * res->ctrl.T_min, 4.0 * res->ctrl.T_max);
    return 1;
  }
  /* Physics' own rules (messages name the keys). */
  if (sitl_plant_config_validate(&res->plant, err, errlen) != 0 ||
      sitl_wind_config_validate(&res->wind, err, errlen) != 0 ||
      sitl_aero_config_validate(&res->aero, err, errlen) != 0 ||
      sitl_sensors_config_validate(&res->sensors, err, errlen) != 0 ||
      sitl_faults_validate(&res->fault, err, errlen) != 0) {
    decorate_physics(sc, src, err, errlen);
    return 1;
  }
  /* The run loop's own count, N = round(duration / dt) (docs/spec/SITL_INTERFACE.md):
   * anything from dt / 2 on gives at least one tick. */
  if (llround(res->run.duration / SITL_DT) < 1) {
    sitl_scenario_describe(sc, src, "run.duration", a, sizeof a);
    snprintf(err, errlen, "%s gives N = round(duration / %g s) = 0 control ticks (need >= %g s)", a,
             SITL_DT, SITL_DT / 2.0);
    return 1;
  }
  return 0;
}
