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
 * @file tests/paparazzi/test_glue.c
 * @brief The stabilization glue with its reference model on (default
 *        airframe): torque scaling and command indices, thrust, ground
 *        hold, arming on commanded steps, bumpless enter, bad setpoint ->
 *        hold -> safe (and the mixer's safe thrust), quaternion setpoints,
 *        telemetry contents.
 */

#include "test_main.h"

#include "generated/airframe.h"
#include "state.h"
#include "autopilot.h"
#include "modules/datalink/telemetry.h"
#include "modules/stabilization/stabilization_attitude_smc.h"
#include "modules/actuators/smc_motor_mixing.h"

#include "sitl_plant.h"

#include <string.h>

#include "modules/stabilization/smc_units.h"

#define DEG SMC_DEG2RAD

static int32_t cmd[COMMANDS_NB];

static void setup(void)
{
  shim_state_set(0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f);
  stabilization_attitude_init();
  smc_motor_mixing_init();
  shim_set_motors_on(true);
  stabilization_attitude_enter();
}

static void tick(bool in_flight, float phi, float theta, float psi, int32_t thrust)
{
  struct FloatEulers e = { phi, theta, psi };
  struct StabilizationSetpoint sp = stab_sp_from_eulers_f(&e);
  struct ThrustSetpoint th = th_sp_from_thrust_i(thrust, THRUST_AXIS_Z);
  memset(cmd, 0x55, sizeof(cmd));
  stabilization_attitude_run(in_flight, &sp, &th, cmd);
  pprz_t values[COMMANDS_NB];
  for (int k = 0; k < COMMANDS_NB; k++) {
    values[k] = (pprz_t)cmd[k];
  }
  smc_motor_mixing_run(autopilot_get_motors_on(), values);
}

static int32_t expected_cmd(float u, float u_max)
{
  double c = (double)u / (double)u_max * 9600.0;
  c = c > 9600.0 ? 9600.0 : (c < -9600.0 ? -9600.0 : c);
  return (int32_t)lround(c);
}

/* Default maxima: (sqrt2/2) L 2 (T_max - T_min) and (kM/kT) 2 (T_max - T_min). */
START_TEST(torque_scaling_and_indices)
{
  setup();
  CK_CLOSE(stabilization_smc.u_max[0], sqrt(2.0) / 2.0 * 0.18 * 2.0 * (2.5 - 0.096), 1e-6);
  CK_CLOSE(stabilization_smc.u_max[1], sqrt(2.0) / 2.0 * 0.18 * 2.0 * (2.5 - 0.096), 1e-6);
  CK_CLOSE(stabilization_smc.u_max[2], 1.7e-7 / 5.7e-6 * 2.0 * (2.5 - 0.096), 1e-7);
  /* a tilted, rotating vehicle so that every torque is nonzero */
  shim_state_set(3.0f * DEG, -2.0f * DEG, 10.0f * DEG, 0.2f, -0.1f, 0.3f);
  for (int n = 0; n < 20; n++) {
    tick(true, 0.0f, 0.0f, 0.0f, 4000);
  }
  const float *u = stabilization_smc.out.u;
  ck_assert(u[0] != 0.0f && u[1] != 0.0f && u[2] != 0.0f);
  ck_assert_int_eq(cmd[COMMAND_ROLL], expected_cmd(u[0], stabilization_smc.u_max[0]));
  ck_assert_int_eq(cmd[COMMAND_PITCH], expected_cmd(u[1], stabilization_smc.u_max[1]));
  ck_assert_int_eq(cmd[COMMAND_YAW], expected_cmd(u[2], stabilization_smc.u_max[2]));
  ck_assert_int_eq(cmd[COMMAND_THRUST], 4000);
  /* yaw: heading and yaw rate positive, no gravity term -> negative torque
   * (roll is positive here: the test bed's pendulum term m g c sin(phi) wins) */
  ck_assert(cmd[COMMAND_YAW] < 0);

  /* saturation maps exactly to +-MAX_PPRZ */
  stabilization_attitude_smc_set_mu_phi(1e4f);
  ck_assert(stabilization_smc.ctrl.cfg.gains.axis[0].mu == 1e4f);
  tick(true, 0.0f, 0.0f, 0.0f, 4000);
  ck_assert_int_eq(cmd[COMMAND_ROLL], -MAX_PPRZ);
}
END_TEST

START_TEST(thrust_bounded)
{
  setup();
  tick(true, 0.0f, 0.0f, 0.0f, -300);
  ck_assert_int_eq(cmd[COMMAND_THRUST], 0);
  tick(true, 0.0f, 0.0f, 0.0f, 20000);
  ck_assert_int_eq(cmd[COMMAND_THRUST], MAX_PPRZ);
  struct FloatEulers e = { 0.0f, 0.0f, 0.0f };
  struct StabilizationSetpoint sp = stab_sp_from_eulers_f(&e);
  struct ThrustSetpoint th;
  memset(&th, 0, sizeof(th));
  th.type = THRUST_SP;
  th.format = THRUST_SP_FLOAT;
  th.sp.thrust_f[THRUST_AXIS_Z] = 0.5f;
  stabilization_attitude_run(true, &sp, &th, cmd);
  ck_assert_int_eq(cmd[COMMAND_THRUST], 4800);
}
END_TEST

/* Test-bed mode: the rig never takes off, so "on ground" is motors off
 * (in_flight is ignored). Held: laws re-armed every tick (f stays f0,
 * t = 0), reference at rest on the measured attitude. */
START_TEST(ground_holds_reset)
{
  setup();
  stabilization_attitude_smc_set_law((float)SMC_LAW_SVNTSMC);
  shim_set_motors_on(false);
  shim_state_set(2.0f * DEG, 0.0f, 0.0f, 0.05f, 0.0f, 0.0f);
  float f_first = 0.0f;
  for (int n = 0; n < 50; n++) {
    tick(true, 10.0f * DEG, 0.0f, 0.0f, 0);
    const uint32_t st = stabilization_smc.out.status;
    ck_assert(st & SMC_STATUS_ARMED(0));
    ck_assert(st & SMC_STATUS_ARMED(1));
    ck_assert(st & SMC_STATUS_ARMED(2));
    ck_assert_uint_eq(stabilization_smc.in_flight, 0u);
    CK_CLOSE(stabilization_smc.in.sp[0], 2.0f * DEG, 1e-7);
    ck_assert(stabilization_smc.in.sp_dot[0] == 0.0f && stabilization_smc.in.sp_ddot[0] == 0.0f);
    if (n == 0) {
      f_first = stabilization_smc.out.f[0];
    }
    ck_assert(stabilization_smc.out.f[0] == f_first);
    ck_assert_int_eq(smc_motor_mixing.commands[0], -MAX_PPRZ); /* and the mixer stops */
  }
  /* motors on (in_flight false, as the detector says on the rig): the laws
   * run, the reference leaves the measured attitude smoothly */
  shim_set_motors_on(true);
  tick(false, 10.0f * DEG, 0.0f, 0.0f, 0);
  ck_assert_uint_eq(stabilization_smc.in_flight, 1u);
  CK_CLOSE(stabilization_smc.in.sp[0], 2.0f * DEG, 1e-7);
  ck_assert(stabilization_smc.in.sp_ddot[0] > 0.0f);
  tick(false, 10.0f * DEG, 0.0f, 0.0f, 0);
  ck_assert((stabilization_smc.out.status & (SMC_STATUS_ARMED(0) | SMC_STATUS_ARMED(1) | SMC_STATUS_ARMED(2))) == 0u);
  ck_assert(stabilization_smc.in.sp[0] > 2.0f * DEG);
}
END_TEST

/* With the reference model, a commanded step re-arms exactly that axis; a
 * ramp below the threshold does not. */
START_TEST(command_steps_arm_their_axis)
{
  setup();
  stabilization_attitude_smc_set_law((float)SMC_LAW_SVNTSMC);
  tick(true, 0.0f, 0.0f, 0.0f, 0); /* entry tick arms every axis */
  ck_assert((stabilization_smc.out.status & SMC_STATUS_ARMED(0)) != 0u);
  for (int n = 0; n < 5; n++) {
    tick(true, 0.0f, 0.0f, 0.0f, 0);
    ck_assert((stabilization_smc.out.status & (7u << SMC_STATUS_ARM_SHIFT)) == 0u);
  }
  tick(true, 10.0f * DEG, 0.0f, 0.0f, 0);
  ck_assert_uint_eq(stabilization_smc.out.status & (7u << SMC_STATUS_ARM_SHIFT), SMC_STATUS_ARMED(0));
  ck_assert(fabsf(stabilization_smc.in.sp[0]) < 1e-6f); /* x_d continuous */
  for (int n = 0; n < 5; n++) {
    tick(true, 10.0f * DEG, 0.0f, 0.0f, 0);
    ck_assert((stabilization_smc.out.status & (7u << SMC_STATUS_ARM_SHIFT)) == 0u);
  }
  /* yaw step across +-pi is 2 deg: armed; pitch ramp of 0.5 deg/tick: never */
  tick(true, 10.0f * DEG, 0.0f, 179.0f * DEG, 0);
  ck_assert_uint_eq(stabilization_smc.out.status & (7u << SMC_STATUS_ARM_SHIFT), SMC_STATUS_ARMED(2));
  tick(true, 10.0f * DEG, 0.0f, -179.0f * DEG, 0);
  ck_assert_uint_eq(stabilization_smc.out.status & (7u << SMC_STATUS_ARM_SHIFT), SMC_STATUS_ARMED(2));
  for (int n = 1; n <= 20; n++) {
    tick(true, 10.0f * DEG, 0.5f * DEG * (float)n, -179.0f * DEG, 0);
    ck_assert((stabilization_smc.out.status & (7u << SMC_STATUS_ARM_SHIFT)) == 0u);
  }
  /* the arming computed f0 from the state: f0 != 1 for a moving error */
  ck_assert(stabilization_smc.out.f[0] > 0.0f);
}
END_TEST

/* enter: the reference restarts from the vehicle (bumpless). */
START_TEST(enter_is_bumpless)
{
  setup();
  shim_state_set(5.0f * DEG, -3.0f * DEG, 1.0f, 0.0f, 0.0f, 0.0f);
  stabilization_attitude_enter();
  tick(true, 0.0f, 0.0f, 0.0f, 0);
  CK_CLOSE(stabilization_smc.in.sp[0], 5.0f * DEG, 1e-7);
  CK_CLOSE(stabilization_smc.in.sp[1], -3.0f * DEG, 1e-7);
  CK_CLOSE(stabilization_smc.in.sp[2], 1.0f, 1e-6);
  CK_CLOSE(stabilization_smc.out.e[0], 0.0f, 1e-7);
}
END_TEST

/* NaN setpoint: held for hold_ticks, then safe; the mixer then puts every
 * rotor at T_min (test bed); counted; recovers. */
START_TEST(bad_setpoint_hold_then_safe)
{
  setup();
  shim_state_set(1.0f * DEG, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f);
  for (int n = 0; n < 10; n++) {
    tick(true, 5.0f * DEG, 0.0f, 0.0f, 3000);
  }
  const int32_t held = cmd[COMMAND_ROLL];
  for (int n = 1; n <= 30; n++) {
    tick(true, NAN, 0.0f, 0.0f, 3000);
    const uint32_t st = stabilization_smc.out.status;
    ck_assert(st & SMC_STATUS_BAD_SETPOINT);
    for (int k = 0; k < COMMANDS_NB; k++) {
      ck_assert(cmd[k] >= -MAX_PPRZ && cmd[k] <= MAX_PPRZ);
    }
    if (n <= 10) {
      ck_assert(st & SMC_STATUS_HOLD);
      ck_assert_int_eq(cmd[COMMAND_ROLL], held);
      ck_assert(!stabilization_attitude_smc_safe());
    } else {
      ck_assert(st & SMC_STATUS_SAFE);
      ck_assert(stabilization_attitude_smc_safe());
      ck_assert_int_eq(cmd[COMMAND_ROLL], 0);
      ck_assert(smc_motor_mixing.out.flags & SMC_MIX_SAFE);
      for (int i = 0; i < 4; i++) {
        CK_CLOSE(smc_motor_mixing.out.T[i], 0.096, 1e-7);
        ck_assert_int_eq(smc_motor_mixing.commands[i], smc_motor_mixing.commands[0]);
      }
    }
    ck_assert_uint_eq(stabilization_smc.out.bad_input_count, (uint32_t)n);
  }
  tick(true, 5.0f * DEG, 0.0f, 0.0f, 3000);
  ck_assert(!stabilization_attitude_smc_safe());
  ck_assert((stabilization_smc.out.status & SMC_STATUS_BAD_SETPOINT) == 0u);
}
END_TEST

/* On ground too, a bad setpoint reaches the core and is counted. */
START_TEST(bad_setpoint_on_ground_counted)
{
  setup();
  shim_set_motors_on(false);
  for (int n = 1; n <= 3; n++) {
    tick(true, 0.0f, INFINITY, 0.0f, 0);
    ck_assert(stabilization_smc.out.status & SMC_STATUS_BAD_SETPOINT);
    ck_assert_uint_eq(stabilization_smc.out.bad_input_count, (uint32_t)n);
  }
}
END_TEST

/* A quaternion setpoint (what guidance sends) gives the same command. */
START_TEST(quaternion_setpoint)
{
  setup();
  const float half = 0.5f * 10.0f * DEG;
  struct FloatQuat q = { cosf(half), sinf(half), 0.0f, 0.0f };
  struct StabilizationSetpoint sp = stab_sp_from_quat_f(&q);
  struct ThrustSetpoint th = th_sp_from_thrust_i(0, THRUST_AXIS_Z);
  stabilization_attitude_run(true, &sp, &th, cmd);
  CK_CLOSE(stabilization_smc.sp_cmd[0], 10.0f * DEG, 1e-6);
  CK_CLOSE(stabilization_smc.sp_cmd[1], 0.0f, 1e-6);
}
END_TEST

START_TEST(telemetry_fields)
{
  setup();
  shim_state_set(3.0f * DEG, -2.0f * DEG, 0.5f, 0.2f, -0.1f, 0.3f);
  for (int n = 0; n < 5; n++) {
    tick(true, 10.0f * DEG, 1.0f * DEG, 0.4f, 2000);
  }
  /* SMC_ATTITUDE: every field under its own name, in the order of
   * conf/messages/smc_messages.xml */
  ck_assert_int_eq(shim_telemetry_send(PPRZ_MSG_ID_SMC_ATTITUDE), 1);
  const struct StabilizationSmc *s = &stabilization_smc;
  ck_assert_uint_eq(s->ticks, 5u);
  CK_CLOSE(shim_smc_att_time, 5.0f / 500.0f, 1e-7);
  const float want[24] = { 10.0f * DEG, 1.0f * DEG, 0.4f,
                           s->out.sp[0], s->out.sp[1], s->out.sp[2],
                           3.0f * DEG, -2.0f * DEG, 0.5f, 0.2f, -0.1f, 0.3f,
                           s->out.e[0], s->out.e[1], s->out.e[2],
                           s->out.sigma[0], s->out.sigma[1], s->out.sigma[2],
                           s->out.f[0], s->out.f[1], s->out.f[2],
                           s->out.u[0], s->out.u[1], s->out.u[2] };
  for (int i = 0; i < 24; i++) {
    ck_assert_msg(shim_smc_att_f[i] == want[i], "SMC_ATTITUDE float %d: %g, expected %g", i,
                  (double)shim_smc_att_f[i], (double)want[i]);
  }
  ck_assert_uint_eq(shim_smc_att_u[0], SMC_LAW_NTSMC);
  ck_assert_uint_eq(shim_smc_att_u[1], 1u);
  ck_assert_uint_eq(shim_smc_att_u[2], s->out.status);
  ck_assert_uint_eq(shim_smc_att_u[3], s->out.bad_input_count);
  ck_assert_int_eq(shim_smc_att_cmd[0], cmd[COMMAND_ROLL]);
  ck_assert_int_eq(shim_smc_att_cmd[1], cmd[COMMAND_PITCH]);
  ck_assert_int_eq(shim_smc_att_cmd[2], cmd[COMMAND_YAW]);
  ck_assert_int_eq(shim_smc_att_cmd[3], 2000);

  for (int i = 0; i < 3; i++) {
    ck_assert_msg(shim_smc_att_dhat[i] == s->out.dhat[i], "SMC_ATTITUDE dhat %d", i);
  }

  /* STAB_ATTITUDE, the GCS attitude page's message: commanded, measured and
   * reference attitude, rates and torques of the same tick, in its order */
  ck_assert_int_eq(shim_telemetry_send(PPRZ_MSG_ID_STAB_ATTITUDE), 1);
  const uint8_t want_nb[9] = { 3, 3, 3, 3, 1, 1, 1, 1, 3 };
  const float *want_v[9] = { s->sp_cmd, s->in.att, s->out.sp, s->in.rates, NULL, NULL, NULL, NULL, s->out.u };
  for (int k = 0; k < 9; k++) {
    ck_assert_uint_eq(shim_stab_att_nb[k], want_nb[k]);
    for (int i = 0; i < 3; i++) {
      float w = (want_v[k] != NULL) ? want_v[k][i] : 0.0f;
      ck_assert_msg(shim_stab_att[k][i] == w, "STAB_ATTITUDE field %d [%d]", k, i);
    }
  }
  CK_CLOSE(shim_stab_att[0][0], 10.0f * DEG, 1e-7);   /* the commanded roll, not a copy of another field */
  CK_CLOSE(shim_stab_att[1][0], 3.0f * DEG, 1e-7);

  /* SMC_MIXER */
  ck_assert_int_eq(shim_telemetry_send(PPRZ_MSG_ID_SMC_MIXER), 1);
  const struct SmcMotorMixing *mm = &smc_motor_mixing;
  for (int i = 0; i < 4; i++) {
    ck_assert(shim_smc_mix_f[i] == mm->out.T[i] && shim_smc_mix_f[4 + i] == mm->out.u[i]);
    ck_assert_int_eq(shim_smc_mix_cmd[i], mm->commands[i]);
  }
  ck_assert(shim_smc_mix_f[8] == mm->out.omr);
  ck_assert_uint_eq(shim_smc_mix_u[0], mm->out.flags);
  ck_assert_uint_eq(shim_smc_mix_u[1], 1u);
  ck_assert_uint_eq(shim_smc_mix_u[2], mm->nb_saturation);
  ck_assert_uint_eq(shim_smc_mix_u[3], mm->nb_safe);
  /* the repurposed stock messages are gone */
  ck_assert_int_eq(shim_telemetry_send(237), 0);
  ck_assert_int_eq(shim_telemetry_send(130), 0);

  ck_assert_int_eq(shim_telemetry_send(PPRZ_MSG_ID_MOTOR_MIXING), 1);
  for (int i = 0; i < 4; i++) {
    ck_assert_int_eq(shim_motor_mixing[i], smc_motor_mixing.commands[i]);
  }
}
END_TEST

/* An observer law through the glue: the SMC mixer's realised torques of the
 * last tick reach the core (smc_feedback), the estimate is telemetered. */
START_TEST(observer_law_gets_mixer_feedback)
{
  setup();
  stabilization_attitude_smc_set_law((float)SMC_LAW_NTSMC_DOB);
  ck_assert_int_eq(stabilization_smc.ctrl.cfg.law, SMC_LAW_NTSMC_DOB);
  shim_state_set(3.0f * DEG, -2.0f * DEG, 0.5f, 0.2f, -0.1f, 0.3f);
  for (int n = 0; n < 5; n++) {
    tick(true, 10.0f * DEG, 1.0f * DEG, 0.4f, 2000);
  }
  const float u_mix[3] = { smc_motor_mixing.out.u[1], smc_motor_mixing.out.u[2], smc_motor_mixing.out.u[3] };
  tick(true, 10.0f * DEG, 1.0f * DEG, 0.4f, 2000);
  for (int i = 0; i < 3; i++) {
    ck_assert(stabilization_smc.ctrl.fb_u[i] == u_mix[i]); /* what the mixer realised, reported */
  }
  /* the rates do not change while the law commands torque: the observer
   * reads a disturbance cancelling it, so its estimate is nonzero */
  ck_assert(stabilization_smc.out.dhat[0] != 0.0f);
  /* motors off: nothing realised, nothing reported */
  shim_set_motors_on(false);
  tick(true, 10.0f * DEG, 1.0f * DEG, 0.4f, 2000);
  shim_set_motors_on(true);
  stabilization_smc.ctrl.fb_valid = false;
  stabilization_smc.ctrl.fb_u[0] = 123.0f;
  tick(true, 10.0f * DEG, 1.0f * DEG, 0.4f, 2000); /* the mixer ran with motors off last tick */
  ck_assert(stabilization_smc.ctrl.fb_u[0] == 123.0f);
}
END_TEST

/* Closed loop with the reference model on the SITL paper plant: a 10 deg
 * roll step is tracked through the smooth reference (the law follows x_d
 * closely, x_d respects the rate limit) and settles on the command. */
START_TEST(closed_loop_with_reference)
{
  struct sitl_plant pl;
  struct sitl_plant_config pp;
  char err[128];
  sitl_plant_config_default(&pp);
  ck_assert_int_eq(sitl_plant_init(&pl, &pp, err, sizeof(err)), 0);
  setup();
  stabilization_attitude_smc_set_law((float)SMC_LAW_SVNTSMC);
  double max_track = 0.0, max_ref_rate = 0.0;
  int arms_after_step = 0;
  for (int n = 0; n < 1500; n++) {
    double w[3];
    sitl_plant_body_rates(&pl, &pl.x, w);
    shim_state_set((float)pl.x.eul[0], (float)pl.x.eul[1], (float)pl.x.eul[2], (float)w[0], (float)w[1], (float)w[2]);
    const float phi_c = (n < 100) ? 0.0f : 10.0f * DEG;
    tick(true, phi_c, 0.0f, 0.0f, 0);
    if (n > 100 && (stabilization_smc.out.status & SMC_STATUS_ARMED(0))) {
      arms_after_step++;
    }
    if (n >= 100) {
      max_track = fmax(max_track, fabs(pl.x.eul[0] - (double)stabilization_smc.in.sp[0]));
      max_ref_rate = fmax(max_ref_rate, fabs((double)stabilization_smc.in.sp_dot[0]));
    }
    struct sitl_plant_input in;
    sitl_plant_input_init(&in);
    for (int i = 0; i < 4; i++) {
      in.T_cmd[i] = (double)smc_motor_mixing.out.T[i];
    }
    ck_assert_int_eq(sitl_plant_tick(&pl, &in, 0.002, 4), 0);
  }
  printf("reference on: max |phi - phi_d| %.3g rad, max |phidot_d| %.3g rad/s, final phi %.4f deg\n",
         max_track, max_ref_rate, pl.x.eul[0] / (double)DEG);
  fflush(stdout);
  ck_assert_int_eq(arms_after_step, 0); /* armed on the step tick only */
  ck_assert(max_ref_rate <= 5.0 + 1e-6);
  ck_assert_msg(max_track < 0.5 * (double)DEG, "tracking error %g rad", max_track);
  CK_CLOSE(pl.x.eul[0], 10.0 * (double)DEG, 0.05 * (double)DEG);
  CK_CLOSE(pl.x.eul[1], 0.0, 0.05 * (double)DEG);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("pprz_glue");
  TCase *tc = tcase_create("glue");
  tcase_add_test(tc, torque_scaling_and_indices);
  tcase_add_test(tc, thrust_bounded);
  tcase_add_test(tc, ground_holds_reset);
  tcase_add_test(tc, command_steps_arm_their_axis);
  tcase_add_test(tc, enter_is_bumpless);
  tcase_add_test(tc, observer_law_gets_mixer_feedback);
  tcase_add_test(tc, bad_setpoint_hold_then_safe);
  tcase_add_test(tc, bad_setpoint_on_ground_counted);
  tcase_add_test(tc, quaternion_setpoint);
  tcase_add_test(tc, telemetry_fields);
  tcase_add_test(tc, closed_loop_with_reference);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
