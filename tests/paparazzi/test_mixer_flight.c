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
 * @file tests/paparazzi/test_mixer_flight.c
 * @brief The SMC motor-mixing module in flight mode (built with
 *        STABILIZATION_SMC_TESTBED=0, SMC_MOTOR_MIXING_FAILSAFE_THRUST=4):
 *        the collective follows COMMAND_THRUST (full scale 4 T_max), the
 *        torques are kept, the safe command is failsafe/4 per rotor, motors
 *        off stops.
 */

#include "test_main.h"

#include "generated/airframe.h"
#include "state.h"
#include "modules/actuators/smc_motor_mixing.h"
#include "modules/stabilization/stabilization_attitude_smc.h"

static void run(bool on, int roll, int pitch, int yaw, int thrust)
{
  pprz_t v[COMMANDS_NB];
  v[COMMAND_ROLL] = (pprz_t)roll;
  v[COMMAND_PITCH] = (pprz_t)pitch;
  v[COMMAND_YAW] = (pprz_t)yaw;
  v[COMMAND_THRUST] = (pprz_t)thrust;
  smc_motor_mixing_run(on, v);
}

START_TEST(collective_from_thrust)
{
  stabilization_attitude_init();
  smc_motor_mixing_init();
  ck_assert_int_eq(smc_motor_mixing.cfg.mode, SMC_MIXER_FLIGHT);
  ck_assert_uint_eq(stabilization_smc.testbed, 0u);
  run(true, 1500, -800, 400, 4800); /* half scale: u1 = 0.5 * 4 * 2.5 = 5 N */
  const float *T = smc_motor_mixing.out.T;
  const double t0 = T[0], t1 = T[1], t2 = T[2], t3 = T[3];
  CK_CLOSE(t0 + t1 + t2 + t3, 5.0, 1e-5);
  const double k = sqrt(2.0) / 2.0 * 0.18, umax = k * 2.0 * (2.5 - 0.096);
  CK_CLOSE(k * (t0 - t1 - t2 + t3), 1500.0 / 9600.0 * umax, 1e-6);
  CK_CLOSE(k * (-t0 - t1 + t2 + t3), -800.0 / 9600.0 * umax, 1e-6);
  ck_assert_uint_eq(smc_motor_mixing.out.flags, 0u);
  /* a collective too low for the torques is moved up, and flagged */
  run(true, 1500, -800, 400, 0);
  ck_assert(smc_motor_mixing.out.flags & SMC_MIX_COLLECTIVE_MOVED);
}
END_TEST

START_TEST(safe_and_stop)
{
  stabilization_attitude_init();
  smc_motor_mixing_init();
  /* drive the glue to its safe command with a bad state */
  shim_state_set(NAN, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f);
  struct FloatEulers e = { 0.0f, 0.0f, 0.0f };
  struct StabilizationSetpoint sp = stab_sp_from_eulers_f(&e);
  struct ThrustSetpoint th = th_sp_from_thrust_i(6000, THRUST_AXIS_Z);
  int32_t cmd[COMMANDS_NB];
  for (int n = 0; n < 20; n++) {
    stabilization_attitude_run(true, &sp, &th, cmd);
  }
  ck_assert(stabilization_attitude_smc_safe());
  run(true, cmd[COMMAND_ROLL], cmd[COMMAND_PITCH], cmd[COMMAND_YAW], cmd[COMMAND_THRUST]);
  ck_assert(smc_motor_mixing.out.flags & SMC_MIX_SAFE);
  for (int i = 0; i < 4; i++) {
    CK_CLOSE(smc_motor_mixing.out.T[i], 1.0, 1e-6); /* failsafe 4 N / 4 */
  }
  ck_assert_uint_eq(smc_motor_mixing.nb_safe, 1u);
  run(false, 0, 0, 0, 6000);
  for (int i = 0; i < 4; i++) {
    ck_assert_int_eq(smc_motor_mixing.commands[i], -MAX_PPRZ);
  }
}
END_TEST

int main(void)
{
  Suite *s = suite_create("pprz_mixer_flight");
  TCase *tc = tcase_create("mixer_flight");
  tcase_add_test(tc, collective_from_thrust);
  tcase_add_test(tc, safe_and_stop);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
