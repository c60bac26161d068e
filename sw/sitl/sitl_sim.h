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
 * @file sitl/sitl_sim.h
 * @brief One closed-loop SITL run (docs/spec/SITL_INTERFACE.md "Semantics of a run")
 *        and its summary metrics.
 *
 * sitl_run() has no globals and allocates per run, so independent runs may
 * execute in parallel threads (Monte Carlo).
 */

#ifndef SITL_SIM_H
#define SITL_SIM_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stdint.h>
#include <stdio.h>
#include "sitl_metrics.h"
#include "sitl_scenario.h"
#include "sitl_setup.h"

/* The control period SITL_DT (500 Hz) is the scenario's (sitl_scenario.h). */

/* Return codes SITL_RUN_OK, _DIVERGED, _CONFIG: sitl_metrics.h (the outcome the metrics record). */

/**
 * Run a scenario. log (may be NULL) receives the CSV log, flushed before
 * return (also on divergence). out (may be NULL) receives the metrics.
 * err (may be NULL) receives the reason of a SITL_RUN_CONFIG return.
 * @return SITL_RUN_OK, SITL_RUN_DIVERGED or SITL_RUN_CONFIG.
 */
int sitl_run_ex(const struct sitl_scenario *sc, FILE *log, struct sitl_metrics *out,
                char *err, size_t errlen);

/** sitl_run_ex_flags(): the disturbance torque is not computed when there
 *  is no log: the metrics' dist_mean_Nm and dist_max_abs_Nm are then 0 (a
 *  campaign that reports neither; every other metric is the same double). */
#define SITL_RUN_NO_DISTURBANCE 1u

/** sitl_run_ex() with flags (SITL_RUN_NO_DISTURBANCE or 0). */
int sitl_run_ex_flags(const struct sitl_scenario *sc, FILE *log, struct sitl_metrics *out, unsigned flags,
                      char *err, size_t errlen);

/**
 * Everything sitl_run_ex() checks before its first tick (scenario, mixer,
 * physics, controller creation), without flying: SITL_RUN_OK, or
 * SITL_RUN_CONFIG with the same reason in err as sitl_run_ex() would give.
 */
int sitl_run_check(const struct sitl_scenario *sc, char *err, size_t errlen);

/** sitl_run_ex without an error buffer (the reason goes nowhere). */
int sitl_run(const struct sitl_scenario *sc, FILE *log, struct sitl_metrics *out);

/**
 * Fly a setup built and checked by sitl_setup_build() (or sitl_preflight_setup()):
 * the controller is created and the world initialised, then the ticks run.
 * log, out, err as for sitl_run_ex().
 */
int sitl_run_setup(const struct sitl_setup *s, FILE *log, struct sitl_metrics *out, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

#endif /* SITL_SIM_H */
