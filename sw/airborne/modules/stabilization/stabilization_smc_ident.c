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
 * @file modules/stabilization/stabilization_smc_ident.c
 * @brief Paparazzi glue of the identification manoeuvre (stabilization_smc_ident.h).
 */

#include "generated/airframe.h"

#include "modules/stabilization/stabilization_smc_ident.h"
#include "modules/stabilization/smc_nps_ident_rec.h"

#include <math.h>
#include <string.h>

/* Airframe section STABILIZATION_SMC_IDENT (conf/modules/stabilization_smc_ident.xml). */
#ifndef STABILIZATION_SMC_IDENT_AMP_PHI
#define STABILIZATION_SMC_IDENT_AMP_PHI 0.01 ///< PRBS torque, roll, N m (0 skips the axis)
#endif
#ifndef STABILIZATION_SMC_IDENT_AMP_THETA
#define STABILIZATION_SMC_IDENT_AMP_THETA 0.01 ///< PRBS torque, pitch, N m
#endif
#ifndef STABILIZATION_SMC_IDENT_AMP_PSI
#define STABILIZATION_SMC_IDENT_AMP_PSI 0.01 ///< PRBS torque, yaw, N m
#endif
#ifndef STABILIZATION_SMC_IDENT_BIT_TICKS
#define STABILIZATION_SMC_IDENT_BIT_TICKS 5 ///< control ticks per PRBS bit
#endif
#ifndef STABILIZATION_SMC_IDENT_BITS
#define STABILIZATION_SMC_IDENT_BITS 127 ///< bits per axis (one period)
#endif
#ifndef STABILIZATION_SMC_IDENT_REST_TICKS
#define STABILIZATION_SMC_IDENT_REST_TICKS 250 ///< plain hold before each axis and after the last, ticks
#endif
#ifndef STABILIZATION_SMC_IDENT_ANGLE_MAX
#define STABILIZATION_SMC_IDENT_ANGLE_MAX 0.35 ///< abort bound on |phi|, |theta|, |psi - psi0|, rad
#endif
#ifndef STABILIZATION_SMC_IDENT_RATE_MAX
#define STABILIZATION_SMC_IDENT_RATE_MAX 3.5 ///< abort bound on |p|, |q|, |r|, rad/s
#endif

struct StabilizationSmcIdent stabilization_smc_ident;

/* NPS only (smc_nps_ident_rec.c, the module's nps makefile): the record at
 * the control rate; null on the real aircraft, which logs SMC_IDENT */
#pragma weak smc_nps_ident_record

#if defined(PERIODIC_TELEMETRY) && PERIODIC_TELEMETRY
#include "modules/datalink/telemetry.h"

/* SMC_IDENT (conf/messages/smc_messages.xml): the last complete tick */
static void send_smc_ident(struct transport_tx *trans, struct link_device *dev)
{
  struct SmcIdentRecord *r = &stabilization_smc_ident.rec;
  float t = (float)r->tick / (float)(PERIODIC_FREQUENCY);
  pprz_msg_send_SMC_IDENT(trans, dev, AC_ID, &t, &r->phase, &r->axis, &r->exc[0], &r->exc[1], &r->exc[2],
                          &r->u[0], &r->u[1], &r->u[2], &r->u_real[0], &r->u_real[1], &r->u_real[2],
                          &r->rates[0], &r->rates[1], &r->rates[2], &r->att[0], &r->att[1], &r->att[2]);
}
#endif

/** The configuration of the airframe with the amplitudes amp (N m). */
static struct smc_ident_config airframe_config(const float amp[3])
{
  const struct smc_ident_config c = {
    {amp[0], amp[1], amp[2]},
    (uint16_t)(STABILIZATION_SMC_IDENT_BIT_TICKS), (uint16_t)(STABILIZATION_SMC_IDENT_BITS),
    (uint16_t)(STABILIZATION_SMC_IDENT_REST_TICKS),
    (float)(STABILIZATION_SMC_IDENT_ANGLE_MAX), (float)(STABILIZATION_SMC_IDENT_RATE_MAX),
  };
  return c;
}

void stabilization_smc_ident_init(void)
{
  struct StabilizationSmcIdent *s = &stabilization_smc_ident;
  memset(s, 0, sizeof(*s));
  s->amp[0] = (float)(STABILIZATION_SMC_IDENT_AMP_PHI);
  s->amp[1] = (float)(STABILIZATION_SMC_IDENT_AMP_THETA);
  s->amp[2] = (float)(STABILIZATION_SMC_IDENT_AMP_PSI);
  const struct smc_ident_config c = airframe_config(s->amp);
  s->init_err = (int32_t)smc_ident_init(&s->id, &c); /* refused: never excites */
  s->rec.axis = s->cur.axis = -1;
#if defined(PERIODIC_TELEMETRY) && PERIODIC_TELEMETRY
  register_periodic_telemetry(DefaultPeriodic, PPRZ_MSG_ID_SMC_IDENT, send_smc_ident);
#endif
}

void stabilization_smc_ident_start(void)
{
  stabilization_smc_ident.start_req = 1u;
  stabilization_smc_ident.run = 1u;
}

void stabilization_smc_ident_stop(void)
{
  stabilization_smc_ident.start_req = 0u;
  stabilization_smc_ident.run = 0u;
  smc_ident_stop(&stabilization_smc_ident.id);
}

/* Complete last tick's record with the torques the mixer realised from it. */
static void close_record(struct StabilizationSmcIdent *s, const float *u_real)
{
  for (int i = 0; i < 3; i++) {
    s->cur.u_real[i] = (u_real != NULL) ? u_real[i] : s->cur.u[i];
  }
  s->rec = s->cur;
}

void stabilization_smc_ident_run(const float att[3], const float rates[3], float u[3],
                                 const float *u_real, bool active)
{
  struct StabilizationSmcIdent *s = &stabilization_smc_ident;
  close_record(s, u_real);
  if (!active && s->id.phase == SMC_IDENT_RUNNING) {
    stabilization_smc_ident_stop(); /* a held law makes no torque: nothing to excite */
  }
  if (active && s->start_req) {
    smc_ident_start(&s->id, att[2]);
    s->start_req = 0u;
  }
  float exc[3];
  const uint8_t phase = smc_ident_step(&s->id, att, rates, exc);
  for (int i = 0; i < 3; i++) {
    u[i] += exc[i];
    s->cur.att[i] = att[i];
    s->cur.rates[i] = rates[i];
    s->cur.exc[i] = exc[i];
    s->cur.u[i] = u[i];
  }
  s->cur.phase = phase;
  s->cur.tick = ++s->ticks;
  s->cur.axis = s->id.axis;
  s->run = (phase == SMC_IDENT_RUNNING || s->start_req) ? 1u : 0u;
  if (smc_nps_ident_record != NULL) {
    smc_nps_ident_record(&s->rec, s->cur.tick);
  }
}

void stabilization_smc_ident_set_run(float v)
{
  if (v == 1.0f) {
    stabilization_smc_ident_start();
  } else if (v == 0.0f) {
    stabilization_smc_ident_stop();
  } else {
    stabilization_smc_ident.settings_refused++;
    stabilization_smc_ident.run = (stabilization_smc_ident.id.phase == SMC_IDENT_RUNNING) ? 1u : 0u;
  }
}

/* A new amplitude for axis i, checked by smc_ident_init; refused (the
 * amplitude in force kept and read back) while running or out of range. */
static void set_amp(int i, float v)
{
  struct StabilizationSmcIdent *s = &stabilization_smc_ident;
  float amp[3] = {s->id.cfg.amp[0], s->id.cfg.amp[1], s->id.cfg.amp[2]};
  amp[i] = v;
  const struct smc_ident_config c = airframe_config(amp);
  struct smc_ident trial;
  if (s->id.phase == SMC_IDENT_RUNNING || smc_ident_init(&trial, &c) != 0) {
    s->settings_refused++;
  } else {
    s->id = trial;
    s->init_err = 0;
  }
  for (int k = 0; k < 3; k++) {
    s->amp[k] = s->id.cfg.amp[k];
  }
}

void stabilization_smc_ident_set_amp_phi(float v) { set_amp(0, v); }
void stabilization_smc_ident_set_amp_theta(float v) { set_amp(1, v); }
void stabilization_smc_ident_set_amp_psi(float v) { set_amp(2, v); }
