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
 * @file sitl/sitl_setup.c
 * @brief The resolved setup of a run, built and checked once (sitl_setup.h).
 */

#include "sitl_setup.h"

#include <assert.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sitl_config.h"
#include "sitl_law_sections.h"
#include "sitl_refusal.h"

#include "smc_units.h"

/* The sources to name in a refusal (none when the caller gave none). */
#define SRC(s) ((s)->has_src ? &(s)->src : NULL)

/* The physics configuration of the resolved scenario. */
static void physics_config(const struct sitl_scenario *sc, struct sitl_physics_config *pc)
{
  sitl_physics_config_default(pc);
  pc->plant = sc->plant;
  pc->wind = sc->wind;
  pc->aero = sc->aero;
  pc->sensors = sc->sensors;
  pc->faults = sc->fault;
  pc->seed = sc->run.seed;
  pc->dt = SITL_DT;
  pc->substeps = sc->run.substeps;
}

/* The core's and the mixer's configurations, converted once from the
 * resolved scenario and validated once: the model and the mixer for every
 * law (every law reads the model, the mixer too: ctrl.kT = 0 is kT's fault,
 * so the model first), the whole core configuration for a core law. */
static int core_config(struct sitl_setup *s, const struct sitl_scenario *as_loaded, const struct sitl_sources *src,
                       char *err, size_t errlen)
{
  /* a core law's own law; a baseline reads only the model and the period (NTSMC there is a placeholder) */
  enum smc_law law = SMC_LAW_NTSMC;
  const bool core_law = sitl_ops_core_law(s->ops, &law);
  sitl_scenario_smc_config(&s->sc, law, &s->core);
  sitl_scenario_mixer_config(&s->sc, &s->mixer);
  enum smc_err e = smc_model_validate(&s->core.model);
  if (e == SMC_OK) {
    e = smc_mixer_config_validate(&s->mixer);
  }
  if (e == SMC_OK && core_law) {
    e = smc_config_validate(&s->core);
  }
  return (e == SMC_OK) ? 0 : sitl_refuse_core(as_loaded, src, &s->core, e, err, errlen);
}

/* The loop's own quantities: initial state, tick count, missed ticks. */
static void loop_config(struct sitl_setup *s)
{
  const struct sitl_init_config *in = &s->sc.init;
  const double eul0[3] = { in->phi * SMC_DEG2RAD_D, in->theta * SMC_DEG2RAD_D, in->psi * SMC_DEG2RAD_D };
  const double rates0[3] = { in->phidot * SMC_DEG2RAD_D, in->thetadot * SMC_DEG2RAD_D, in->psidot * SMC_DEG2RAD_D };
  for (int i = 0; i < 3; i++) {
    s->eul0[i] = eul0[i];
    s->rates0[i] = rates0[i];
  }
  s->n_ticks = llround(s->sc.run.duration / SITL_DT);
  s->missed_first = (s->sc.loop_fault.missed_ticks > 0) ? sitl_time_to_tick(s->sc.loop_fault.missed_t, SITL_DT) : -1;
  s->missed_end = s->missed_first + (long long)s->sc.loop_fault.missed_ticks;
}

int sitl_setup_build(struct sitl_setup *s, const struct sitl_scenario *sc, const struct sitl_sources *src,
                     char *err, size_t errlen)
{
  /* This law's [law.NAME] keys win over the shared ones (sitl_law_sections.h);
   * their source is recorded so that a refusal names them as written. */
  struct sitl_scenario loaded;
  memset(s, 0, sizeof *s);
  if (src != NULL) {
    s->src = *src;
    s->has_src = 1;
  } else {
    sitl_sources_init(&s->src);
  }
  s->sc = *sc;
  if (sitl_law_sections_apply(&s->sc, &s->src, err, errlen) != 0) {
    return 1;
  }
  /* Resolved once; the scenario as loaded only names keys in refusals. */
  loaded = s->sc;
  sitl_scenario_resolve(&s->sc);
  if (sitl_scenario_check_resolved(&s->sc, &loaded, SRC(s), err, errlen) != 0) {
    return 1;
  }
  s->ops = sitl_controller_find(s->sc.run.law)->ops;
  if (core_config(s, &loaded, SRC(s), err, errlen) != 0) {
    return 1;
  }
  s->thrust = (float)s->sc.ctrl.thrust;
  physics_config(&s->sc, &s->physics);
  /* Physics' rules were checked on the scenario (sitl_scenario_check_src),
   * run.substeps' range by the key table: valid by construction. */
  assert(sitl_physics_config_validate(&s->physics, NULL, 0) == 0);
  loop_config(s);
  return 0;
}

void *sitl_setup_controller(const struct sitl_setup *s, char *err, size_t errlen)
{
  char msg[400];
  void *ctrl = s->ops->create(&s->sc, &s->core, msg, sizeof msg);
  if (ctrl != NULL) {
    return ctrl;
  }
  /* The core's rules were checked by sitl_setup_build: this is the law's own
   * constructor (a baseline's rules). */
  sitl_scenario_describe(&s->sc, SRC(s), "run.law", err, errlen);
  snprintf(err + strlen(err), errlen - strlen(err), ": %s", msg);
  return NULL;
}
