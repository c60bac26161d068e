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
 * @file modules/stabilization/stabilization_smc_ident.h
 * @brief Paparazzi glue of the identification manoeuvre (smc_ident.h,
 *        docs/TUNING.md section 1): started from a flight plan
 *        (stabilization_smc_ident_start()) or the GCS setting "ident",
 *        its PRBS torque is added to the SMC law's torques by
 *        stabilization_attitude_smc.c, and the SMC_IDENT message carries
 *        what tools/smc_identify.py needs.
 *
 * Each SMC_IDENT message is one control tick n: its attitude, rates,
 * excitation and commanded torques, and the torques the SMC mixer realised
 * from that tick's commands (read at tick n + 1, so they are aligned). For
 * the rotor lag the log needs the control rate or close to it (the NPS
 * telemetry of conf/telemetry/smc_rotorcraft.xml, or an onboard logger).
 */

#ifndef STABILIZATION_SMC_IDENT_H
#define STABILIZATION_SMC_IDENT_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stdbool.h>
#include <stdint.h>

#include "modules/stabilization/smc_ident.h"

/** One control tick of the manoeuvre, as SMC_IDENT sends it. */
struct SmcIdentRecord {
  float att[3];     ///< measured phi, theta, psi, rad
  float rates[3];   ///< measured p, q, r, rad/s
  float exc[3];     ///< excitation torque, N m
  float u[3];       ///< commanded torques u2..u4 (law + excitation), N m
  float u_real[3];  ///< torques the mixer realised from them, N m
  uint8_t phase;    ///< enum smc_ident_phase after the tick
  int8_t axis;      ///< axis excited (-1: none)
  uint32_t tick;    ///< control ticks since init (SMC_IDENT time = tick / PERIODIC_FREQUENCY)
};

/** State of the manoeuvre's glue (one instance; the settings are its fields). */
struct StabilizationSmcIdent {
  struct smc_ident id;          ///< the manoeuvre (its cfg: the parameters in force)
  float amp[3];                 ///< settings: amplitudes, N m (applied by their handlers)
  uint8_t run;                  ///< setting "ident": 1 start, 0 stop; reads 1 while running
  uint8_t start_req;            ///< a start waiting for the next active tick
  int32_t init_err;             ///< -1: the airframe configuration was refused (never excites)
  uint32_t settings_refused;    ///< settings refused since init
  struct SmcIdentRecord rec;    ///< the last complete tick (SMC_IDENT)
  struct SmcIdentRecord cur;    ///< this tick, waiting for its realised torques
  uint32_t ticks;               ///< control ticks since init
};

extern struct StabilizationSmcIdent stabilization_smc_ident;

/** Module init: the airframe's STABILIZATION_SMC_IDENT_* values, telemetry. */
extern void stabilization_smc_ident_init(void);

/** Flight-plan call: start the manoeuvre at the next tick the laws run. */
extern void stabilization_smc_ident_start(void);

/** Stop it (plain hold from the next tick). */
extern void stabilization_smc_ident_stop(void);

/**
 * One control tick, called by the SMC glue after the law's step: adds the
 * excitation to u (N m, 3 axes) when running. active = the laws run this
 * tick (a held law stops the manoeuvre). u_real: the torques the mixer
 * realised last tick (NULL: none; the record then has the commanded ones).
 */
extern void stabilization_smc_ident_run(const float att[3], const float rates[3], float u[3],
                                        const float *u_real, bool active);

/* ---- dl_settings handlers (module="stabilization/stabilization_smc_ident") ---- */
extern void stabilization_smc_ident_set_run(float v);
extern void stabilization_smc_ident_set_amp_phi(float v);
extern void stabilization_smc_ident_set_amp_theta(float v);
extern void stabilization_smc_ident_set_amp_psi(float v);

#ifdef __cplusplus
}
#endif

#endif /* STABILIZATION_SMC_IDENT_H */
