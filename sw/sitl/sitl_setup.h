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
 * @file sitl/sitl_setup.h
 * @brief The resolved setup of one run, built once from the scenario and
 *        checked once: the stage between the scenario and the tick loop
 *        (docs/SITL.md section 10). Everything the loop reads comes from it:
 *        the controller's ops (its core configuration is built from sc by
 *        the law's constructor), the mixer's configuration, the physics'
 *        configuration, the initial state, the tick count and the missed
 *        ticks.
 *
 * Resolved once (sitl_scenario_resolve), converted once (sitl_config.h)
 * and validated once, here; every consumer reads the result: the run loop,
 * the adapters (ops->create gets sc and core), smc_mc per draw (one setup
 * per run). Where each rule is checked (once): the parser, each key's range
 * (the key table; a gain's is its row of smc_params.def);
 * sitl_scenario_check_resolved(), the cross-key rules and physics' own rules
 * (sitl_*_validate, named by key); here, the core's rules
 * (smc_model_validate, smc_mixer_config_validate, and smc_config_validate
 * for a core law); sitl_setup_controller(), a baseline's own rules (its
 * constructor). smc_init() keeps its own guard (the flight code's contract).
 */

#ifndef SITL_SETUP_H
#define SITL_SETUP_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stddef.h>

#include "sitl_controller.h"
#include "sitl_physics.h"
#include "sitl_scenario.h"
#include "smc_mixer.h"

/** One run's configuration, resolved. */
struct sitl_setup {
  struct sitl_scenario sc;               ///< the law's [law.NAME] keys applied, then resolved
  const struct sitl_controller_ops *ops; ///< run.law
  struct smc_config core;                ///< the core's configuration, converted once; validated
                                         ///< (the model for every law, whole for a core law, with
                                         ///< its law: sitl_ops_core_law)
  struct smc_mixer_config mixer;         ///< validated
  struct sitl_physics_config physics;    ///< valid by construction (asserted)
  float thrust;                          ///< ctrl.thrust, the collective given to the mixer, N
  double eul0[3], rates0[3];             ///< init.*, rad and rad/s
  long long n_ticks;                     ///< N = round(run.duration / dt)
  long long missed_first;                ///< first missed tick (fault.missed_*), -1 = none
  long long missed_end;                  ///< one past the last missed tick
  struct sitl_sources src;               ///< where each key came from ([law.NAME] keys recorded)
  int has_src;                           ///< src was given to sitl_setup_build()
};

/**
 * Build and check the setup of sc (as loaded: not yet resolved). src (may be
 * NULL) gives each key's source for the refusal. @return 0, or nonzero with
 * one line in err naming the key as written, its value, its source and the rule.
 */
int sitl_setup_build(struct sitl_setup *s, const struct sitl_scenario *sc, const struct sitl_sources *src,
                     char *err, size_t errlen);

/**
 * Create the law's controller on the setup (the law's own rules: its
 * constructor). @return the instance (ops->destroy frees it), or NULL with
 * the refusal in err, named like sitl_setup_build's.
 */
void *sitl_setup_controller(const struct sitl_setup *s, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

#endif /* SITL_SETUP_H */
