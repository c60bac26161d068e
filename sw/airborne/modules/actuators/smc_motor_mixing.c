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
 * @file modules/actuators/smc_motor_mixing.c
 * @brief Paparazzi motor-mixing replacement running the paper's mixer
 *        (CONTROL_SPEC section 5); see smc_motor_mixing.h.
 */

#include "modules/actuators/smc_motor_mixing.h"
#include "modules/stabilization/smc_airframe_defaults.h"

#include <math.h>
#include <string.h>

#if defined(ACTUATORS_NB) && ACTUATORS_NB
#include "modules/actuators/actuators.h"

/* the rotor -> servo map must name distinct servos of the airframe */
#if (SMC_MOTOR_MIXING_SERVO_REAR_LEFT < 0) || (SMC_MOTOR_MIXING_SERVO_REAR_LEFT >= ACTUATORS_NB) || \
    (SMC_MOTOR_MIXING_SERVO_REAR_RIGHT < 0) || (SMC_MOTOR_MIXING_SERVO_REAR_RIGHT >= ACTUATORS_NB) || \
    (SMC_MOTOR_MIXING_SERVO_FRONT_RIGHT < 0) || (SMC_MOTOR_MIXING_SERVO_FRONT_RIGHT >= ACTUATORS_NB) || \
    (SMC_MOTOR_MIXING_SERVO_FRONT_LEFT < 0) || (SMC_MOTOR_MIXING_SERVO_FRONT_LEFT >= ACTUATORS_NB)
#error "SMC_MOTOR_MIXING_SERVO_*: every rotor's servo index must be in [0, ACTUATORS_NB)"
#endif
#if (SMC_MOTOR_MIXING_SERVO_REAR_LEFT == SMC_MOTOR_MIXING_SERVO_REAR_RIGHT) || \
    (SMC_MOTOR_MIXING_SERVO_REAR_LEFT == SMC_MOTOR_MIXING_SERVO_FRONT_RIGHT) || \
    (SMC_MOTOR_MIXING_SERVO_REAR_LEFT == SMC_MOTOR_MIXING_SERVO_FRONT_LEFT) || \
    (SMC_MOTOR_MIXING_SERVO_REAR_RIGHT == SMC_MOTOR_MIXING_SERVO_FRONT_RIGHT) || \
    (SMC_MOTOR_MIXING_SERVO_REAR_RIGHT == SMC_MOTOR_MIXING_SERVO_FRONT_LEFT) || \
    (SMC_MOTOR_MIXING_SERVO_FRONT_RIGHT == SMC_MOTOR_MIXING_SERVO_FRONT_LEFT)
#error "SMC_MOTOR_MIXING_SERVO_*: two rotors are mapped to the same servo"
#endif

/** Servo index of each rotor (index = rotor number - 1). */
static const uint8_t smc_servo_of_rotor[SMC_MOTOR_MIXING_NB_MOTOR] = {
  SMC_MOTOR_MIXING_SERVO_REAR_LEFT, SMC_MOTOR_MIXING_SERVO_REAR_RIGHT,
  SMC_MOTOR_MIXING_SERVO_FRONT_RIGHT, SMC_MOTOR_MIXING_SERVO_FRONT_LEFT
};

/** Hand the motor commands to Paparazzi the way it expects a controller
 *  that computes per-actuator commands to do it (actuators.h): in
 *  actuators_pprz[], servo order. The command_laws set the servos from it
 *  and NPS (NPS_NO_MOTOR_MIXING) feeds it to the flight dynamics. */
static void publish_commands(void)
{
  for (int i = 0; i < SMC_MOTOR_MIXING_NB_MOTOR; i++) {
    actuators_pprz[smc_servo_of_rotor[i]] = (int16_t)smc_motor_mixing.commands[i];
  }
}
#else
static void publish_commands(void) {}
#endif

struct SmcMotorMixing smc_motor_mixing;

#if defined(PERIODIC_TELEMETRY) && PERIODIC_TELEMETRY
#include "modules/datalink/telemetry.h"

/* MOTOR_MIXING: the per-motor commands, as the stock mixer sends them */
static void send_motor_mixing(struct transport_tx *trans, struct link_device *dev)
{
  int16_t motors[SMC_MOTOR_MIXING_NB_MOTOR];
  for (int i = 0; i < SMC_MOTOR_MIXING_NB_MOTOR; i++) {
    motors[i] = (int16_t)smc_motor_mixing.commands[i];
  }
  pprz_msg_send_MOTOR_MIXING(trans, dev, AC_ID, SMC_MOTOR_MIXING_NB_MOTOR, motors);
}

/* SMC_MIXER (conf/messages/smc_messages.xml): the mixer's own message */
static void send_smc_mixer(struct transport_tx *trans, struct link_device *dev)
{
  struct SmcMotorMixing *m = &smc_motor_mixing;
  uint8_t flags = (uint8_t)m->out.flags;
  uint8_t on = m->motors_on ? 1u : 0u;
  int16_t motors[SMC_MOTOR_MIXING_NB_MOTOR];
  for (int i = 0; i < SMC_MOTOR_MIXING_NB_MOTOR; i++) {
    motors[i] = (int16_t)m->commands[i];
  }
  pprz_msg_send_SMC_MIXER(trans, dev, AC_ID, &flags, &on, m->out.T, m->out.u, &m->out.omr, motors,
                          &m->nb_saturation, &m->nb_safe);
}
#endif

/** Everything the outputs hold when the motors are stopped. */
static void set_stopped(void)
{
  struct SmcMotorMixing *m = &smc_motor_mixing;
  for (int i = 0; i < SMC_MOTOR_MIXING_NB_MOTOR; i++) {
    m->commands[i] = SMC_MOTOR_MIXING_STOP_MOTOR;
    m->out.ubar[i] = m->out.T[i] = m->out.omega[i] = 0.0f;
    m->out.cmd[i] = SMC_MOTOR_MIXING_STOP_MOTOR;
    m->out.u[i] = 0.0f;
  }
  m->out.omr = 0.0f;
  m->out.yaw_scale = 1.0f;
  m->out.rp_scale = 1.0f;
  m->out.flags = 0u;
}

void smc_motor_mixing_init(void)
{
  struct SmcMotorMixing *m = &smc_motor_mixing;
  memset(m, 0, sizeof(*m));

  struct smc_mixer_config c;
  smc_mixer_config_default(&c);
  c.mode = (STABILIZATION_SMC_TESTBED) ? SMC_MIXER_TESTBED : SMC_MIXER_FLIGHT;
  c.map = (SMC_MOTOR_MIXING_MAP_THRUST) ? SMC_MAP_THRUST : SMC_MAP_OMEGA;
  /* L, kT, kM, T_min, T_max: every shared row with a mixer member and an
   * airframe define (smc_params_setup.def, list generated in
   * smc_params_airframe.h); a row of another TYPE has no SMC_MM_AS_ and
   * does not compile until it gets one */
#define SMC_MM_AS_F32(x) SMC_AF_F(x)
#define SMC_MM_AS_F32INF(x) SMC_AF_F(x)
#define SMC_MM_AF_ROW(member, define, type) c.member = SMC_MM_AS_##type(define);
  SMC_PARAMS_AF_MIXER_ROWS(SMC_MM_AF_ROW)
#undef SMC_MM_AF_ROW
  c.T_full = SMC_AF_F(SMC_MOTOR_MIXING_T_FULL);
  c.failsafe_u1 = SMC_AF_F(SMC_MOTOR_MIXING_FAILSAFE_THRUST);
  c.cmd_min = 0;
  c.cmd_max = MAX_PPRZ;
  m->init_err = (int32_t)smc_mixer_config_validate(&c);
  if (m->init_err != SMC_OK) {
    /* invalid airframe values: refuse them, fly the paper's test bed */
    smc_mixer_config_default(&c);
  }
  m->cfg = c;

  /* the same maxima as the stabilization: the two scalings cancel */
  m->u_max[0] = smc_af_u_max(SMC_AF_F(STABILIZATION_SMC_U_MAX_ROLL));
  m->u_max[1] = smc_af_u_max(SMC_AF_F(STABILIZATION_SMC_U_MAX_PITCH));
  m->u_max[2] = smc_af_u_max(SMC_AF_F(STABILIZATION_SMC_U_MAX_YAW));
  m->thrust_full = SMC_AF_F(SMC_MOTOR_MIXING_THRUST_FULL);
  set_stopped();

#if defined(PERIODIC_TELEMETRY) && PERIODIC_TELEMETRY
  register_periodic_telemetry(DefaultPeriodic, PPRZ_MSG_ID_MOTOR_MIXING, send_motor_mixing);
  register_periodic_telemetry(DefaultPeriodic, PPRZ_MSG_ID_SMC_MIXER, send_smc_mixer);
#endif
}

void smc_motor_mixing_run(bool motors_on, pprz_t in_cmd[])
{
  struct SmcMotorMixing *m = &smc_motor_mixing;
  m->motors_on = motors_on;
  if (!motors_on || in_cmd == NULL) {
    set_stopped();
    publish_commands();
    return;
  }

  /* inverse of the stabilization's scaling: cmd / MAX_PPRZ * u_max */
  m->tau[0] = (float)in_cmd[COMMAND_ROLL] / (float)MAX_PPRZ * m->u_max[0];
  m->tau[1] = (float)in_cmd[COMMAND_PITCH] / (float)MAX_PPRZ * m->u_max[1];
  m->tau[2] = (float)in_cmd[COMMAND_YAW] / (float)MAX_PPRZ * m->u_max[2];
  int32_t th = in_cmd[COMMAND_THRUST];
  Bound(th, 0, MAX_PPRZ);
  m->u1_sp = (float)th / (float)MAX_PPRZ * m->thrust_full;

  smc_mixer_run(&m->cfg, m->u1_sp, m->tau, m->safe, &m->out);

  for (int i = 0; i < SMC_MOTOR_MIXING_NB_MOTOR; i++) {
    int32_t c = m->out.cmd[i];
    Bound(c, 0, MAX_PPRZ); /* the core already guarantees it; cheap belt and braces */
    m->commands[i] = c;
  }
  /* a collective raised to idle (requested below 4 T_min: motors on, no
   * thrust) gives nothing up; only a real compromise counts */
  const bool idle_floor = m->u1_sp < 4.0f * m->cfg.T_min;
  const uint32_t given_up = (idle_floor ? 0u : SMC_MIX_COLLECTIVE_MOVED) | SMC_MIX_YAW_REDUCED | SMC_MIX_RP_REDUCED;
  if (m->out.flags & given_up) {
    m->nb_saturation++;
  }
  publish_commands();
  if (m->out.flags & (SMC_MIX_SAFE | SMC_MIX_BAD_INPUT)) {
    m->nb_safe++;
  }
}

void smc_motor_mixing_set_safe(bool safe)
{
  smc_motor_mixing.safe = safe;
}

float smc_motor_mixing_get_omr(void)
{
  return isfinite(smc_motor_mixing.out.omr) ? smc_motor_mixing.out.omr : 0.0f;
}

bool smc_motor_mixing_get_torques(float u[3])
{
  for (int i = 0; i < 3; i++) {
    u[i] = smc_motor_mixing.out.u[i + 1];
  }
  return smc_motor_mixing.motors_on;
}
