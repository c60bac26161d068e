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
 * @file tests/paparazzi/shim/pprz_shim.c
 * @brief Implementation of the test shim: setpoint conversions (same
 *        semantics as Paparazzi master's stabilization.c), state and
 *        autopilot stand-ins, and a recording telemetry.
 */

#include "firmwares/rotorcraft/stabilization.h"
#include "state.h"
#include "autopilot.h"
#include "paparazzi.h"
#include "modules/datalink/telemetry.h"
#include "modules/actuators/actuators.h"

#include <math.h>
#include <string.h>

/* ---- setpoints ---- */

/** ZYX Euler angles of a unit quaternion (body to NED). */
static struct FloatEulers eulers_of_quat(const struct FloatQuat *q)
{
  struct FloatEulers e;
  const float s_phi = 2.0f * (q->qi * q->qx + q->qy * q->qz);
  const float c_phi = 1.0f - 2.0f * (q->qx * q->qx + q->qy * q->qy);
  float s_theta = 2.0f * (q->qi * q->qy - q->qz * q->qx);
  const float s_psi = 2.0f * (q->qi * q->qz + q->qx * q->qy);
  const float c_psi = 1.0f - 2.0f * (q->qy * q->qy + q->qz * q->qz);
  s_theta = (s_theta > 1.0f) ? 1.0f : ((s_theta < -1.0f) ? -1.0f : s_theta);
  e.phi = atan2f(s_phi, c_phi);
  e.theta = asinf(s_theta);
  e.psi = atan2f(s_psi, c_psi);
  return e;
}

struct FloatEulers stab_sp_to_eulers_f(struct StabilizationSetpoint *sp)
{
  struct FloatEulers e = { 0.0f, 0.0f, 0.0f };
  const float angle_scale = 1.0f / (float)(1 << INT32_ANGLE_FRAC);
  const float quat_scale = 1.0f / (float)(1 << INT32_QUAT_FRAC);
  if (sp->type == STAB_SP_EULERS) {
    if (sp->format == STAB_SP_FLOAT) {
      e = sp->sp.eulers_f;
    } else {
      e.phi = (float)sp->sp.eulers_i.phi * angle_scale;
      e.theta = (float)sp->sp.eulers_i.theta * angle_scale;
      e.psi = (float)sp->sp.eulers_i.psi * angle_scale;
    }
  } else if (sp->type == STAB_SP_QUAT || sp->type == STAB_SP_QUAT_FF_RATE) {
    struct FloatQuat q = sp->sp.quat_f;
    if (sp->format == STAB_SP_INT) {
      q.qi = (float)sp->sp.quat_i.qi * quat_scale;
      q.qx = (float)sp->sp.quat_i.qx * quat_scale;
      q.qy = (float)sp->sp.quat_i.qy * quat_scale;
      q.qz = (float)sp->sp.quat_i.qz * quat_scale;
    }
    e = eulers_of_quat(&q);
  }
  /* LTP and RATES setpoints are not used by the SMC tests */
  return e;
}

int32_t th_sp_to_thrust_i(struct ThrustSetpoint *th, int32_t thrust, uint8_t axis)
{
  if (th->type == THRUST_SP) {
    return (th->format == THRUST_SP_INT) ? th->sp.thrust_i[axis] : (int32_t)(th->sp.thrust_f[axis] * MAX_PPRZ);
  }
  return thrust + ((th->format == THRUST_SP_INT) ? th->sp.th_incr_i[axis] :
                   (int32_t)(th->sp.th_incr_f[axis] * MAX_PPRZ));
}

struct StabilizationSetpoint stab_sp_from_eulers_f(struct FloatEulers *eulers)
{
  struct StabilizationSetpoint sp;
  memset(&sp, 0, sizeof(sp));
  sp.type = STAB_SP_EULERS;
  sp.format = STAB_SP_FLOAT;
  sp.sp.eulers_f = *eulers;
  return sp;
}

struct StabilizationSetpoint stab_sp_from_quat_f(struct FloatQuat *quat)
{
  struct StabilizationSetpoint sp;
  memset(&sp, 0, sizeof(sp));
  sp.type = STAB_SP_QUAT;
  sp.format = STAB_SP_FLOAT;
  sp.sp.quat_f = *quat;
  return sp;
}

struct ThrustSetpoint th_sp_from_thrust_i(int32_t thrust, uint8_t axis)
{
  struct ThrustSetpoint th;
  memset(&th, 0, sizeof(th));
  th.type = THRUST_SP;
  th.format = THRUST_SP_INT;
  th.sp.thrust_i[axis] = thrust;
  return th;
}

/* ---- state and autopilot ---- */

static struct FloatEulers shim_eulers;
static struct FloatRates shim_rates;
static bool shim_motors_on;

struct FloatEulers *stateGetNedToBodyEulers_f(void) { return &shim_eulers; }
struct FloatRates *stateGetBodyRates_f(void) { return &shim_rates; }

void shim_state_set(float phi, float theta, float psi, float p, float q, float r)
{
  shim_eulers.phi = phi;
  shim_eulers.theta = theta;
  shim_eulers.psi = psi;
  shim_rates.p = p;
  shim_rates.q = q;
  shim_rates.r = r;
}

bool autopilot_get_motors_on(void) { return shim_motors_on; }
void shim_set_motors_on(bool on) { shim_motors_on = on; }

/* ---- telemetry ---- */

struct periodic_telemetry pprz_telemetry;
static struct { uint8_t id; telemetry_cb cb; } shim_cbs[SHIM_MAX_CBS];
static int shim_nb_cbs;

/* Paparazzi's actuators.c: the PPRZ command of each actuator, servo order */
int16_t actuators_pprz[ACTUATORS_NB];

float shim_smc_att_time;
float shim_smc_att_f[24];
uint32_t shim_smc_att_u[4];
int32_t shim_smc_att_cmd[4];
float shim_smc_att_dhat[3];
float shim_smc_mix_f[9];
uint32_t shim_smc_mix_u[4];
int16_t shim_smc_mix_cmd[4];
int16_t shim_motor_mixing[8];
int shim_motor_mixing_nb;

int8_t register_periodic_telemetry(struct periodic_telemetry *_pt, uint8_t _id, telemetry_cb _cb)
{
  (void)_pt;
  if (shim_nb_cbs >= SHIM_MAX_CBS) {
    return -1;
  }
  shim_cbs[shim_nb_cbs].id = _id;
  shim_cbs[shim_nb_cbs].cb = _cb;
  return (int8_t)shim_nb_cbs++;
}

int shim_telemetry_send(uint8_t id)
{
  struct transport_tx tr = { 0 };
  struct link_device dev = { 0 };
  int n = 0;
  for (int i = 0; i < shim_nb_cbs; i++) {
    if (shim_cbs[i].id == id) {
      shim_cbs[i].cb(&tr, &dev);
      n++;
    }
  }
  return n;
}

void pprz_msg_send_SMC_ATTITUDE(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id, float *time, uint8_t *law, uint8_t *active, uint16_t *status, uint32_t *bad_input, float *att_cmd, float *att_ref, float *att, float *rates, float *err, float *sigma, float *slope, float *u, int32_t *cmd, float *dhat)
{
  (void)trans;
  (void)dev;
  (void)ac_id;
  const float *arr[8] = { att_cmd, att_ref, att, rates, err, sigma, slope, u };
  shim_smc_att_time = *time;
  for (int k = 0; k < 8; k++) {
    for (int i = 0; i < 3; i++) {
      shim_smc_att_f[3 * k + i] = arr[k][i];
    }
  }
  shim_smc_att_u[0] = *law;
  shim_smc_att_u[1] = *active;
  shim_smc_att_u[2] = *status;
  shim_smc_att_u[3] = *bad_input;
  for (int i = 0; i < 4; i++) {
    shim_smc_att_cmd[i] = cmd[i];
  }
  for (int i = 0; i < 3; i++) {
    shim_smc_att_dhat[i] = dhat[i];
  }
}

void pprz_msg_send_SMC_MIXER(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id, uint8_t *flags, uint8_t *motors_on, float *thrust, float *u, float *omr, int16_t *motor_cmd, uint32_t *nb_saturation, uint32_t *nb_safe)
{
  (void)trans;
  (void)dev;
  (void)ac_id;
  for (int i = 0; i < 4; i++) {
    shim_smc_mix_f[i] = thrust[i];
    shim_smc_mix_f[4 + i] = u[i];
    shim_smc_mix_cmd[i] = motor_cmd[i];
  }
  shim_smc_mix_f[8] = *omr;
  shim_smc_mix_u[0] = *flags;
  shim_smc_mix_u[1] = *motors_on;
  shim_smc_mix_u[2] = *nb_saturation;
  shim_smc_mix_u[3] = *nb_safe;
}

float shim_smc_ident_f[15];
int shim_smc_ident_phase, shim_smc_ident_axis;
float shim_smc_ident_time;

void pprz_msg_send_SMC_IDENT(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id, float *time, uint8_t *phase, int8_t *axis, float *exc_x, float *exc_y, float *exc_z, float *u_x, float *u_y, float *u_z, float *ua_x, float *ua_y, float *ua_z, float *p, float *q, float *r, float *phi, float *theta, float *psi)
{
  (void)trans;
  (void)dev;
  (void)ac_id;
  const float *v[15] = {exc_x, exc_y, exc_z, u_x, u_y, u_z, ua_x, ua_y, ua_z, p, q, r, phi, theta, psi};
  for (int i = 0; i < 15; i++) {
    shim_smc_ident_f[i] = *v[i];
  }
  shim_smc_ident_time = *time;
  shim_smc_ident_phase = *phase;
  shim_smc_ident_axis = *axis;
}

uint8_t shim_stab_att_nb[9];
float shim_stab_att[9][3];

void pprz_msg_send_STAB_ATTITUDE(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id, uint8_t nb_att_des, float *att_des, uint8_t nb_att, float *att, uint8_t nb_att_ref, float *att_ref, uint8_t nb_angular_rate, float *angular_rate, uint8_t nb_angular_rate_ref, float *angular_rate_ref, uint8_t nb_angular_accel, float *angular_accel, uint8_t nb_angular_accel_ref, float *angular_accel_ref, uint8_t nb_angular_jerk_ref, float *angular_jerk_ref, uint8_t nb_u, float *u)
{
  (void)trans;
  (void)dev;
  (void)ac_id;
  const uint8_t nb[9] = { nb_att_des, nb_att, nb_att_ref, nb_angular_rate, nb_angular_rate_ref,
                          nb_angular_accel, nb_angular_accel_ref, nb_angular_jerk_ref, nb_u };
  const float *v[9] = { att_des, att, att_ref, angular_rate, angular_rate_ref, angular_accel,
                        angular_accel_ref, angular_jerk_ref, u };
  for (int k = 0; k < 9; k++) {
    shim_stab_att_nb[k] = nb[k];
    for (int i = 0; i < 3; i++) {
      shim_stab_att[k][i] = (i < nb[k]) ? v[k][i] : 0.0f;
    }
  }
}

void pprz_msg_send_MOTOR_MIXING(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id,
                                uint8_t nb_values, int16_t *values)
{
  (void)trans;
  (void)dev;
  (void)ac_id;
  int n = nb_values > 8 ? 8 : nb_values;
  for (int i = 0; i < n; i++) {
    shim_motor_mixing[i] = values[i];
  }
  shim_motor_mixing_nb = nb_values;
}
