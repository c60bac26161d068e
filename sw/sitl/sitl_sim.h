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
#include "sitl_scenario.h"
#include "smc_units.h"

/** Control period: 500 Hz (smc_units.h). */
#define SITL_DT SMC_PERIOD_S_D

/** Return codes of sitl_run (also the process exit codes of smc_sitl). */
#define SITL_RUN_OK 0       ///< completed
#define SITL_RUN_DIVERGED 1 ///< stopped on divergence (log so far written)
#define SITL_RUN_CONFIG 2   ///< refused configuration (nothing simulated)

/** Metrics of one axis. Angles in degrees; NaN where not defined (JSON null). */
struct sitl_axis_metrics {
  double rms_err_deg;           ///< RMS of e = x - x_d over all ticks
  double max_err_after_1s_deg;  ///< max |e| over ticks with t >= 1 s (NaN if none)
  double step_deg;              ///< step size |A| of a step reference, NaN if not a step
  double settling_time_s;       ///< 2 % settling time after the step, NaN if no step or never settled
  double overshoot_pct;         ///< overshoot beyond the step, % of |A|, NaN if no step
  double dist_mean_Nm;          ///< mean aerodynamic disturbance torque about this body axis, N m
  double dist_max_abs_Nm;       ///< its maximum magnitude, N m
};

/** Metrics of a run (definitions in docs/SITL.md). */
struct sitl_metrics {
  struct sitl_axis_metrics axis[3]; ///< phi, theta, psi
  double control_effort;    ///< sum (u2^2 + u3^2 + u4^2) dt, N^2 m^2 s
  double chattering;        ///< sum |u_i[n] - u_i[n-1]| over i and n, / simulated time, N m / s
  double saturation_time_s; ///< time with a rotor limited (see docs/SITL.md)
  uint32_t bad_input_events; ///< number of runs of consecutive rejected-input ticks
  uint32_t bad_input_ticks;  ///< ticks with rejected input
  uint32_t missed_ticks;     ///< control ticks skipped by fault.missed_*
  int diverged;             ///< 1 if the run diverged
  double t_end;             ///< simulated time reached, s
  double duration;          ///< run.duration, s
  uint64_t ticks;           ///< control ticks executed
  uint64_t seed;            ///< run.seed
  char law[SITL_LAW_NAME_MAX]; ///< run.law
  char plant[8];            ///< plant.model
  char reason[96];          ///< why the run diverged ("" otherwise)
};

/**
 * Run a scenario. log (may be NULL) receives the CSV log, flushed before
 * return (also on divergence). out (may be NULL) receives the metrics.
 * err (may be NULL) receives the reason of a SITL_RUN_CONFIG return.
 * @return SITL_RUN_OK, SITL_RUN_DIVERGED or SITL_RUN_CONFIG.
 */
int sitl_run_ex(const struct sitl_scenario *sc, FILE *log, struct sitl_metrics *out,
                char *err, size_t errlen);

/**
 * Everything sitl_run_ex() checks before its first tick (scenario, mixer,
 * physics, controller creation), without flying: SITL_RUN_OK, or
 * SITL_RUN_CONFIG with the same reason in err as sitl_run_ex() would give.
 */
int sitl_run_check(const struct sitl_scenario *sc, char *err, size_t errlen);

/** sitl_run_ex without an error buffer (the reason goes nowhere). */
int sitl_run(const struct sitl_scenario *sc, FILE *log, struct sitl_metrics *out);

/** The metrics as one JSON object (NaN as null), newline-terminated. */
void sitl_metrics_write_json(const struct sitl_metrics *m, FILE *fp);

/** The exact first 24 columns of the log header (docs/spec/SITL_INTERFACE.md). */
extern const char sitl_log_header_base[];

#ifdef __cplusplus
}
#endif

#endif /* SITL_SIM_H */
