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
 * @file sitl/sitl_log.h
 * @brief The per-tick log, a sink of the tick loop: its one column table
 *        (docs/spec/SITL_INTERFACE.md section 4: the fixed 24, then the 26
 *        of section 4.1) gives the header and every row.
 */

#ifndef SITL_LOG_H
#define SITL_LOG_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stddef.h>
#include <stdio.h>

#include "sitl_columns.h"
#include "sitl_controller.h"
#include "sitl_physics.h"
#include "smc_ident.h"
#include "smc_mixer.h"

/** Columns fixed by the interface (section 4); the others follow them. */
#define SITL_LOG_BASE_COLUMNS 24

/** What row n of the log shows: the state sampled at tick n and the command computed from it. */
struct sitl_log_row {
  double t;                             ///< n dt, s
  const struct sitl_truth *tr;          ///< true state at t
  const struct sitl_measurement *meas;  ///< what the controller was given
  const double *xd;                     ///< reference at t, rad (3)
  const struct smc_mixer_output *mix;   ///< the mixer's output (held on a missed tick)
  const struct sitl_ctrl_out *co;       ///< the controller's output (held on a missed tick)
  float omr_in;                         ///< Omr estimate given to the controller, rad/s
  int missed;                           ///< 1 on a missed tick
  const struct smc_ident *ident;        ///< the identification manoeuvre, NULL when not configured
};

/** The log's column table and its length. */
const struct sitl_col *sitl_log_columns(size_t *n);

/** The header line. @return 0, or -1 on a write error. */
int sitl_log_write_header(FILE *fp);

/** One row. @return 0, or -1 on a write error. */
int sitl_log_write_row(FILE *fp, const struct sitl_log_row *row);

#ifdef __cplusplus
}
#endif

#endif /* SITL_LOG_H */
