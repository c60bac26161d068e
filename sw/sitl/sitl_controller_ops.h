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
 * @file sitl/sitl_controller_ops.h
 * @brief What a SITL controller adapter implements: create from the
 *        scenario, enter, step, destroy, and the mixer's feedback.
 *
 * The sliding-mode laws wrap the airborne core (sitl_smc_ops.c), the
 * baselines their algorithms (sitl_baseline_ops.c); the registry
 * (sitl_controller.h) lists them, one row of sitl_controllers.def each. Adapters
 * receive the scenario and the core configuration the setup built from it
 * once (sitl_config.h), and never see the simulator.
 *
 * An instance is created per run (heap, host only) and only touched by the
 * thread flying that run: no globals, re-entrant.
 */

#ifndef SITL_CONTROLLER_OPS_H
#define SITL_CONTROLLER_OPS_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "sitl_config.h"

/** What a controller returns each tick. */
struct sitl_ctrl_out {
  float u[3];              ///< torques u2, u3, u4 requested, N m
  float sigma[3];          ///< sliding variables (or the law's nearest analogue; 0 if none)
  float f[3];              ///< slope function, 1 for laws without one
  uint32_t status;         ///< SMC_STATUS_* bits (baselines: same meaning where applicable)
  uint32_t bad_input_count; ///< ticks with rejected input since init
  bool safe;               ///< ask the mixer for its safe command
};

/** Operations of one law. */
struct sitl_controller_ops {
  /**
   * Create an instance from the run's setup: the scenario, resolved (no NaN
   * model keys), and the core's configuration built from it once and
   * validated once by the setup (sitl_setup.h; for a core law with its law,
   * sitl_ops_core_law; the baselines read its model and period). Neither is resolved,
   * converted or validated again here. Returns NULL on a refused
   * configuration of the adapter's own rules (the baselines'), with a
   * one-line reason in err.
   */
  void *(*create)(const struct sitl_scenario *sc, const struct smc_config *core, char *err, size_t errlen);
  /** Enter (arm) the controller; called once before the first step. */
  void (*enter)(void *self);
  /** One control tick (inputs as the flight computer sees them). */
  void (*step)(void *self, const struct smc_input *in, struct sitl_ctrl_out *out);
  /** Free the instance (NULL is accepted). */
  void (*destroy)(void *self);
  /**
   * Actuator feedback, optional (NULL: not used): the torques u2, u3, u4 the
   * simulator's mixer realised for the command of this tick, reported after
   * the mixer run and before the next step (none on a missed tick). The
   * only way an adapter learns what was realised: none runs a mixer.
   */
  void (*feedback)(void *self, const float u_real[3]);
};

/** The adapter of every row of sitl_controllers.def (sitl_smc_ops.c, sitl_baseline_ops.c). */
#define SITL_LAW(id, name, ops) extern const struct sitl_controller_ops ops;
#include "sitl_controllers.def"
#undef SITL_LAW

/**
 * The airborne core's law that ops flies (enum smc_law, the airframe's
 * STABILIZATION_SMC_LAW) into *law, true; false for an adapter that is not
 * the core's (the baselines). sitl_smc_ops.c, the one place that pairs them.
 */
bool sitl_ops_core_law(const struct sitl_controller_ops *ops, enum smc_law *law);

#ifdef __cplusplus
}
#endif

#endif /* SITL_CONTROLLER_OPS_H */
