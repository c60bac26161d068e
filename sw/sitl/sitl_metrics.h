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
 * @file sitl/sitl_metrics.h
 * @brief The run's summary metrics (docs/SITL.md section 5), a sink of the
 *        tick loop apart from the log: an accumulator fed one sample per
 *        executed tick, finished once at the end of the run.
 */

#ifndef SITL_METRICS_H
#define SITL_METRICS_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "sitl_scenario.h"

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
  double chattering_axis[3]; ///< the same per axis i (roll, pitch, yaw torque), N m / s; sums to chattering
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

/** Running sums of the metrics. */
struct sitl_metrics_acc {
  struct sitl_ref ref[3]; ///< the references (step metrics)
  double sum_e2[3];
  double dist_sum[3];
  double dist_max[3];
  double max_e_1s[3];
  bool has_1s;
  double last_out[3]; ///< last tick time out of the 2 % band (NAN = none)
  double over[3];     ///< max signed excursion beyond the step, rad
  bool out_at_end[3];
  double effort;
  double tv;
  double tv_axis[3];  ///< tv per axis (tv keeps its own sum: the total stays bit-identical)
  float u_prev[3];
  double sat_ticks;
  uint32_t bad_events;
  bool bad_prev;
  uint32_t bad_ticks;    ///< the controller's count at the last tick
  uint64_t n;
};

/** One executed tick, as the metrics see it. */
struct sitl_metrics_sample {
  double t;              ///< n dt, s
  long long n;           ///< tick index
  const double *eul;     ///< true attitude at t, rad (3)
  const double *xd;      ///< reference at t, rad (3)
  const double *tau_d;   ///< disturbance torque at t, N m (3); NULL = not computed (dist_* stay 0, as zeros give)
  const float *u;        ///< the controller's u2..u4 (held on a missed tick), N m
  uint32_t status;       ///< the controller's status bits
  uint32_t bad_input_count; ///< the controller's rejected-input count
  bool missed;           ///< a missed tick (fault.missed_*): the command is held
  bool saturated;        ///< a rotor limited (docs/SITL.md "saturation")
};

/** How the run ended, for sitl_metrics_acc_finish(). */
struct sitl_metrics_end {
  int rc;               ///< SITL_RUN_OK or SITL_RUN_DIVERGED
  const char *why;      ///< divergence reason or NULL
  long long n;          ///< ticks done (the time of the reason)
  uint32_t missed_ticks; ///< ticks skipped by fault.missed_* (counted by the loop)
  double duration;      ///< run.duration, s
  uint64_t seed;        ///< run.seed
  const char *law;      ///< run.law
  const char *plant;    ///< plant.model
};

void sitl_metrics_acc_init(struct sitl_metrics_acc *a, const struct sitl_ref ref[3]);
void sitl_metrics_acc_tick(struct sitl_metrics_acc *a, const struct sitl_metrics_sample *s);
void sitl_metrics_acc_finish(const struct sitl_metrics_acc *a, const struct sitl_metrics_end *e,
                             struct sitl_metrics *m);

/** The metrics as one JSON object (NaN as null), newline-terminated. */
void sitl_metrics_write_json(const struct sitl_metrics *m, FILE *fp);

#ifdef __cplusplus
}
#endif

#endif /* SITL_METRICS_H */
