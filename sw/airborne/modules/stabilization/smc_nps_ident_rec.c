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
 * @file modules/stabilization/smc_nps_ident_rec.c
 * @brief NPS only: every control tick of the identification manoeuvre into
 *        the file SMC_NPS_IDENT_RECORD names (docs/PAPARAZZI.md section 7.1).
 *
 * The telemetry link of NPS drops SMC_IDENT messages sent at every tick (a
 * third of them at 512 Hz), and interpolating over them corrupts the
 * differentiated rates the identification fits. The simulator writes the
 * record itself instead, as smc_nps_run.c writes the campaign's: one line
 * per tick in the .data format, so tools/smc_identify.py reads it as a
 * Paparazzi log. Two messages:
 *  - SMC_IDENT: the fields of the telemetry message, of the last complete tick;
 *  - SMC_NPS_IDENT_TRUTH: time of the tick just run, JSBSim's true body
 *    rates and attitude at it, and the four rotor commands (0..1) JSBSim
 *    flew during the interval before it (the SMC_IDENT tick's commands):
 *    the simulator's side, to check what the measured side gives.
 * Compiled for the nps target only (it reads the environment and writes a
 * file); the file is flushed and closed by exit() (SMC_NPS_STOP_S of
 * smc_nps_run).
 */

#include "modules/stabilization/smc_nps_ident_rec.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "generated/airframe.h"
#include "nps_fdm.h"
#include "nps_autopilot.h"

/** The record file, opened at the first tick. */
struct SmcNpsIdentRec {
  FILE *f;       ///< NULL: no record asked for (or not yet opened)
  bool checked;  ///< SMC_NPS_IDENT_RECORD read
};

static struct SmcNpsIdentRec smc_nps_ident_rec;

/** Open the record SMC_NPS_IDENT_RECORD names; exit 2 naming it when it cannot. */
static void smc_nps_ident_open(struct SmcNpsIdentRec *r)
{
  r->checked = true;
  const char *path = getenv("SMC_NPS_IDENT_RECORD");
  if (path == NULL || path[0] == '\0') {
    return;
  }
  r->f = fopen(path, "w");
  if (r->f == NULL) {
    fprintf(stderr, "smc_nps_ident_rec: SMC_NPS_IDENT_RECORD='%s': %s\n", path, strerror(errno));
    exit(2);
  }
}

void smc_nps_ident_record(const struct SmcIdentRecord *rec, uint32_t now)
{
  struct SmcNpsIdentRec *r = &smc_nps_ident_rec;
  if (!r->checked) {
    smc_nps_ident_open(r);
  }
  if (r->f == NULL || rec->tick == 0u) {
    return;
  }
  const double hz = (double)(PERIODIC_FREQUENCY);
  const double t = (double)rec->tick / hz, tn = (double)now / hz;
  fprintf(r->f, "%.6f 1 SMC_IDENT %.6f %u %d %.7g %.7g %.7g %.7g %.7g %.7g %.7g %.7g %.7g"
          " %.7g %.7g %.7g %.7g %.7g %.7g\n", t, t, (unsigned)rec->phase, (int)rec->axis,
          (double)rec->exc[0], (double)rec->exc[1], (double)rec->exc[2],
          (double)rec->u[0], (double)rec->u[1], (double)rec->u[2],
          (double)rec->u_real[0], (double)rec->u_real[1], (double)rec->u_real[2],
          (double)rec->rates[0], (double)rec->rates[1], (double)rec->rates[2],
          (double)rec->att[0], (double)rec->att[1], (double)rec->att[2]);
  double cmd[4] = {0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < 4 && i < NPS_COMMANDS_NB; i++) {
    cmd[i] = nps_autopilot.commands[i];
  }
  fprintf(r->f, "%.6f 1 SMC_NPS_IDENT_TRUTH %.6f %.7g %.7g %.7g %.7g %.7g %.7g %.6f %.6f %.6f %.6f\n",
          tn, tn, fdm.body_ecef_rotvel.p, fdm.body_ecef_rotvel.q, fdm.body_ecef_rotvel.r,
          fdm.ltp_to_body_eulers.phi, fdm.ltp_to_body_eulers.theta, fdm.ltp_to_body_eulers.psi,
          cmd[0], cmd[1], cmd[2], cmd[3]);
}
