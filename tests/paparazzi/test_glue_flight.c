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
 * @file tests/paparazzi/test_glue_flight.c
 * @brief The glue in flight mode (STABILIZATION_SMC_TESTBED=0): in_flight
 *        false holds the laws and the reference at rest even with the
 *        motors on; in_flight true runs them.
 */

#include "test_main.h"

#include "generated/airframe.h"
#include "state.h"
#include "autopilot.h"
#include "modules/stabilization/stabilization_attitude_smc.h"

#include "modules/stabilization/smc_units.h"

#define DEG SMC_DEG2RAD

static int32_t cmd[COMMANDS_NB];

static void tick_thrust(bool in_flight, float phi, int32_t thrust)
{
  struct FloatEulers e = { phi, 0.0f, 0.0f };
  struct StabilizationSetpoint sp = stab_sp_from_eulers_f(&e);
  struct ThrustSetpoint th = th_sp_from_thrust_i(thrust, THRUST_AXIS_Z);
  stabilization_attitude_run(in_flight, &sp, &th, cmd);
  ck_assert_int_eq(cmd[COMMAND_THRUST], thrust);
}

static void tick(bool in_flight, float phi)
{
  tick_thrust(in_flight, phi, 5000);
}

START_TEST(in_flight_false_holds)
{
  shim_state_set(1.0f * DEG, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f);
  stabilization_attitude_init();
  ck_assert_uint_eq(stabilization_smc.testbed, 0u);
  stabilization_attitude_smc_set_law((float)SMC_LAW_SVNTSMC);
  shim_set_motors_on(true);
  stabilization_attitude_enter();
  for (int n = 0; n < 20; n++) {
    tick(false, 10.0f * DEG);
    ck_assert_uint_eq(stabilization_smc.out.status & (7u << SMC_STATUS_ARM_SHIFT), 7u << SMC_STATUS_ARM_SHIFT);
    CK_CLOSE(stabilization_smc.in.sp[0], 1.0f * DEG, 1e-7);
    ck_assert(stabilization_smc.in.sp_ddot[0] == 0.0f);
    /* held laws make no torque (the mixer would raise the collective for it) */
    ck_assert(cmd[COMMAND_ROLL] == 0 && cmd[COMMAND_PITCH] == 0 && cmd[COMMAND_YAW] == 0);
  }
  tick(true, 10.0f * DEG);
  ck_assert(stabilization_smc.in.sp_ddot[0] > 0.0f);
  tick(true, 10.0f * DEG);
  ck_assert_uint_eq(stabilization_smc.out.status & (7u << SMC_STATUS_ARM_SHIFT), 0u);
}
END_TEST

/* in_flight with the collective at idle or below (motors spinning on the
 * ground, throttle cut) holds the laws too: IN_FLIGHT_THRUST defaults to
 * 4 T_MIN = 0.384 N, THRUST_FULL to 4 T_MAX = 10 N, so the boundary is
 * 0.384 / 10 * 9600 = 368.6 counts. */
START_TEST(idle_collective_holds)
{
  shim_state_set(1.0f * DEG, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f);
  stabilization_attitude_init();
  shim_set_motors_on(true);
  stabilization_attitude_enter();
  ck_assert(!stabilization_attitude_smc_laws_active(true, 368));
  ck_assert(stabilization_attitude_smc_laws_active(true, 369));
  ck_assert(!stabilization_attitude_smc_laws_active(false, 9600));
  for (int n = 0; n < 10; n++) {
    tick_thrust(true, 10.0f * DEG, 0);
    ck_assert_uint_eq(stabilization_smc.in_flight, 0u);
    ck_assert(cmd[COMMAND_ROLL] == 0 && cmd[COMMAND_PITCH] == 0 && cmd[COMMAND_YAW] == 0);
  }
  tick_thrust(true, 10.0f * DEG, 369);
  ck_assert_uint_eq(stabilization_smc.in_flight, 1u);
  ck_assert_int_ne(cmd[COMMAND_ROLL], 0); /* the reference leaves 1 deg for 10 deg: the law acts */
}
END_TEST

int main(void)
{
  Suite *s = suite_create("pprz_glue_flight");
  TCase *tc = tcase_create("glue_flight");
  tcase_add_test(tc, in_flight_false_holds);
  tcase_add_test(tc, idle_collective_holds);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
