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
 * @file sitl/sitl_controller.h
 * @brief Controller interface of the SITL simulator: an ops table per
 *        attitude law and a registry mapping run.law names to it.
 *
 * The sliding-mode laws (smc, ntsmc, svntsmc, svntsmc_fa and the observer
 * laws ntsmc_dob, svntsmc_dob, smc_dob) wrap the airborne core
 * (smc_controller.h) unchanged. Baselines (pid, indi, ...) implement the same
 * ops and are listed in the registry (sitl_controller.c, marked spot; their
 * header baselines/sitl_baselines.h defines SITL_BASELINE_OPS as a
 * comma-terminated list of `&ops,` pointers).
 *
 * A controller instance is created per run (heap, host only) and is only
 * touched by the thread running that run: no globals, re-entrant.
 */

#ifndef SITL_CONTROLLER_H
#define SITL_CONTROLLER_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stddef.h>
#include <stdint.h>
#include "smc_controller.h"
#include "smc_mixer.h"
#include "sitl_scenario.h"

/** What a controller returns each tick. */
struct sitl_ctrl_out {
  float u[3];              ///< torques u2, u3, u4 requested, N m
  float sigma[3];          ///< sliding variables (or the law's nearest analogue; 0 if none)
  float f[3];              ///< slope function, 1 for laws without one
  uint32_t status;         ///< SMC_STATUS_* bits (baselines: same meaning where applicable)
  uint32_t bad_input_count; ///< ticks with rejected input since init
  int safe;                ///< nonzero: ask the mixer for its safe command
};

/** Operations of one law. */
struct sitl_controller_ops {
  const char *name; ///< run.law value
  /**
   * Create an instance from the scenario (already resolved: no NaN model
   * keys). Returns NULL on a refused configuration, with a one-line reason in
   * err naming the rule or key (for the core: smc_err_str()).
   */
  void *(*create)(const struct sitl_scenario *sc, char *err, size_t errlen);
  /** Enter (arm) the controller; called once before the first step. */
  void (*enter)(void *self);
  /** One control tick (inputs as the flight computer sees them). */
  void (*step)(void *self, const struct smc_input *in, struct sitl_ctrl_out *out);
  /** Free the instance (NULL is accepted). */
  void (*destroy)(void *self);
  /**
   * Actuator feedback, optional (NULL: not used): the torques u2, u3, u4 the
   * mixer realised for the command of this tick, reported after the mixer
   * run and before the next step (smc_feedback()).
   */
  void (*feedback)(void *self, const float u_real[3]);
};

/** The registered law called name, or NULL. */
const struct sitl_controller_ops *sitl_controller_find(const char *name);

/** Number of registered laws. */
size_t sitl_controller_count(void);

/** The i-th registered law (NULL past the end). */
const struct sitl_controller_ops *sitl_controller_at(size_t i);

/** "smc, ntsmc, svntsmc[, ...]" into buf (always NUL-terminated). */
void sitl_controller_names(char *buf, size_t len);

/**
 * The core's configuration for a scenario and law (model copy, gains,
 * switch, dt, arm threshold, hold ticks). Does not validate; the caller runs
 * smc_config_validate(). Baselines may use it for the model copy.
 */
void sitl_scenario_smc_config(const struct sitl_scenario *sc, enum smc_law law,
                              struct smc_config *cfg);

/** The mixer configuration of a scenario (mode, T_min, T_max, model copy). */
void sitl_scenario_mixer_config(const struct sitl_scenario *sc, struct smc_mixer_config *mc);

#ifdef __cplusplus
}
#endif

#endif /* SITL_CONTROLLER_H */
