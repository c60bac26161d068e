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
 * @file tests/paparazzi/test_mixer_module.c
 * @brief The SMC motor-mixing module in test-bed mode: motors off gives
 *        stop commands; commands are turned back into the glue's torques
 *        and reach the rotors exactly (Eq. 7 of the thrusts, checked in
 *        double), with the least collective (Eq. 38); motor commands follow
 *        the Omega map; saturation flags and counter; Omr getter; the
 *        safe request pushed in by smc_motor_mixing_set_safe(). Linked
 *        without the stabilization glue (pprz_mod_mixer): the mixer must
 *        not read the stabilization, data flows one way.
 */

#include "test_main.h"

#include "generated/airframe.h"
#include "modules/actuators/smc_motor_mixing.h"
#include "modules/actuators/actuators.h"

#include <string.h>

static const double L = 0.18, KT = 5.7e-6, KM = 1.7e-7, TMIN = 0.096, TMAX = 2.5;

static void setup(void)
{
  smc_motor_mixing_init(); /* not safe: the mixer runs normally */
}

static void run(bool on, int roll, int pitch, int yaw, int thrust)
{
  pprz_t v[COMMANDS_NB];
  v[COMMAND_ROLL] = (pprz_t)roll;
  v[COMMAND_PITCH] = (pprz_t)pitch;
  v[COMMAND_YAW] = (pprz_t)yaw;
  v[COMMAND_THRUST] = (pprz_t)thrust;
  smc_motor_mixing_run(on, v);
}

static void torques_of(const float T[4], double u[3])
{
  const double k = sqrt(2.0) / 2.0 * L;
  const double t0 = T[0], t1 = T[1], t2 = T[2], t3 = T[3];
  u[0] = k * (t0 - t1 - t2 + t3);
  u[1] = k * (-t0 - t1 + t2 + t3);
  u[2] = KM / KT * (t0 - t1 + t2 - t3);
}

START_TEST(motors_off_stop)
{
  setup();
  run(false, 3000, -2000, 1000, 5000);
  for (int i = 0; i < 4; i++) {
    ck_assert_int_eq(smc_motor_mixing.commands[i], -MAX_PPRZ);
  }
  ck_assert(smc_motor_mixing_get_omr() == 0.0f);
  run(true, 3000, -2000, 1000, 5000);
  for (int i = 0; i < 4; i++) {
    ck_assert(smc_motor_mixing.commands[i] >= 0 && smc_motor_mixing.commands[i] <= MAX_PPRZ);
  }
  ck_assert(smc_motor_mixing_get_omr() != 0.0f);
  run(false, 3000, -2000, 1000, 5000);
  for (int i = 0; i < 4; i++) {
    ck_assert_int_eq(smc_motor_mixing.commands[i], -MAX_PPRZ);
  }
  ck_assert(smc_motor_mixing_get_omr() == 0.0f);
  ck_assert(!smc_motor_mixing.motors_on);
}
END_TEST

START_TEST(commands_back_to_torques)
{
  setup();
  const int c[3] = { 2000, -1000, 500 };
  run(true, c[0], c[1], c[2], 7000);
  const double umax_rp = sqrt(2.0) / 2.0 * L * 2.0 * (TMAX - TMIN);
  const double umax_y = KM / KT * 2.0 * (TMAX - TMIN);
  const double want[3] = { c[0] / 9600.0 * umax_rp, c[1] / 9600.0 * umax_rp, c[2] / 9600.0 * umax_y };
  double u[3];
  torques_of(smc_motor_mixing.out.T, u);
  for (int i = 0; i < 3; i++) {
    CK_CLOSE(u[i], want[i], 1e-6 + 1e-5 * fabs(want[i]));
  }
  ck_assert_uint_eq(smc_motor_mixing.out.flags, 0u);
  /* Eq. 38: the least collective, one rotor exactly at T_min */
  double tmin = 1e9;
  for (int i = 0; i < 4; i++) {
    tmin = fmin(tmin, (double)smc_motor_mixing.out.T[i]);
  }
  CK_CLOSE(tmin, TMIN, 1e-6);
  /* the Omega map: cmd = 9600 sqrt(T / kT) / sqrt(T_full / kT), T_full = T_max */
  for (int i = 0; i < 4; i++) {
    double want_cmd = 9600.0 * sqrt((double)smc_motor_mixing.out.T[i] / TMAX);
    ck_assert(fabs(smc_motor_mixing.commands[i] - want_cmd) <= 1.0);
  }
  /* Omr of the rotor speeds */
  const float *w = smc_motor_mixing.out.omega;
  CK_CLOSE(smc_motor_mixing_get_omr(), (double)w[0] - (double)w[1] + (double)w[2] - (double)w[3], 1e-3);
  CK_CLOSE(w[0], sqrt((double)smc_motor_mixing.out.T[0] / KT), 1e-2);
  /* test bed: the thrust command is ignored */
  float T1[4];
  memcpy(T1, smc_motor_mixing.out.T, sizeof(T1));
  run(true, c[0], c[1], c[2], 100);
  ck_assert(memcmp(T1, smc_motor_mixing.out.T, sizeof(T1)) == 0);
}
END_TEST

/* Delivery: every motor command reaches actuators_pprz[] at the servo the
 * airframe maps its rotor to (here the ardrone2 map 1-4 -> servos 3, 2, 1, 0,
 * shim airframe.h), the order NPS feeds to JSBSim; motors off gives the stop
 * command there too. */
START_TEST(commands_delivered_in_servo_order)
{
  setup();
  const int servo[4] = { SERVO_BOTTOM_LEFT_IDX, SERVO_BOTTOM_RIGHT_IDX, SERVO_TOP_RIGHT_IDX, SERVO_TOP_LEFT_IDX };
  memset(actuators_pprz, 0, sizeof(actuators_pprz));
  run(true, 2000, -1000, 500, 7000);
  int distinct = 0;
  for (int i = 0; i < 4; i++) {
    ck_assert_int_eq(actuators_pprz[servo[i]], smc_motor_mixing.commands[i]);
    distinct += (i > 0 && smc_motor_mixing.commands[i] != smc_motor_mixing.commands[i - 1]) ? 1 : 0;
  }
  ck_assert_int_gt(distinct, 0); /* the commands differ, so the order is tested */
  ck_assert_int_ne(actuators_pprz[0], smc_motor_mixing.commands[0]);
  run(false, 2000, -1000, 500, 7000);
  for (int i = 0; i < 4; i++) {
    ck_assert_int_eq(actuators_pprz[i], -MAX_PPRZ);
  }
}
END_TEST

/* Rotor numbering: positive roll torque raises rotors 1 and 4 (the left
 * ones), positive pitch 3 and 4 (front), positive yaw 1 and 3. */
START_TEST(rotor_layout)
{
  setup();
  run(true, 1000, 0, 0, 0);
  const float *T = smc_motor_mixing.out.T;
  ck_assert(T[SMC_MOTOR_REAR_LEFT] > T[SMC_MOTOR_REAR_RIGHT] && T[SMC_MOTOR_FRONT_LEFT] > T[SMC_MOTOR_FRONT_RIGHT]);
  run(true, 0, 1000, 0, 0);
  ck_assert(T[SMC_MOTOR_FRONT_LEFT] > T[SMC_MOTOR_REAR_LEFT] && T[SMC_MOTOR_FRONT_RIGHT] > T[SMC_MOTOR_REAR_RIGHT]);
  run(true, 0, 0, 1000, 0);
  ck_assert(T[SMC_MOTOR_REAR_LEFT] > T[SMC_MOTOR_REAR_RIGHT] && T[SMC_MOTOR_FRONT_RIGHT] > T[SMC_MOTOR_FRONT_LEFT]);
}
END_TEST

/* Full roll and full yaw at once cannot fit the thrust band: yaw gives way
 * first, roll is kept; flagged and counted. */
START_TEST(saturation_gives_up_yaw_first)
{
  setup();
  run(true, MAX_PPRZ, 0, MAX_PPRZ, 0);
  ck_assert(smc_motor_mixing.out.flags & SMC_MIX_YAW_REDUCED);
  ck_assert((smc_motor_mixing.out.flags & SMC_MIX_RP_REDUCED) == 0u);
  ck_assert(smc_motor_mixing.out.yaw_scale < 1.0f);
  ck_assert_uint_eq(smc_motor_mixing.nb_saturation, 1u);
  double u[3];
  torques_of(smc_motor_mixing.out.T, u);
  CK_CLOSE(u[0], sqrt(2.0) / 2.0 * L * 2.0 * (TMAX - TMIN), 1e-5); /* full roll delivered */
  for (int i = 0; i < 4; i++) {
    ck_assert(smc_motor_mixing.out.T[i] >= (float)TMIN - 1e-6f && smc_motor_mixing.out.T[i] <= (float)TMAX + 1e-6f);
    ck_assert(smc_motor_mixing.commands[i] >= 0 && smc_motor_mixing.commands[i] <= MAX_PPRZ);
  }
}
END_TEST

/* The safe request is the stabilization's, pushed in: while set, every
 * rotor gets the test bed's safe thrust T_min whatever the commands, and the
 * tick is counted; cleared, the mixer mixes again; init clears it. */
START_TEST(safe_request_pushed_in)
{
  setup();
  ck_assert(!smc_motor_mixing.safe);
  smc_motor_mixing_set_safe(true);
  run(true, 3000, -2000, 1000, 5000);
  ck_assert(smc_motor_mixing.out.flags & SMC_MIX_SAFE);
  for (int i = 0; i < 4; i++) {
    CK_CLOSE(smc_motor_mixing.out.T[i], TMIN, 1e-7);
  }
  ck_assert_uint_eq(smc_motor_mixing.nb_safe, 1u);
  smc_motor_mixing_set_safe(false);
  run(true, 3000, -2000, 1000, 5000);
  ck_assert((smc_motor_mixing.out.flags & SMC_MIX_SAFE) == 0u);
  ck_assert(smc_motor_mixing.out.T[0] != smc_motor_mixing.out.T[1]);
  ck_assert_uint_eq(smc_motor_mixing.nb_safe, 1u);
  smc_motor_mixing_set_safe(true);
  smc_motor_mixing_init();
  ck_assert(!smc_motor_mixing.safe);
}
END_TEST

START_TEST(extreme_commands_stay_in_range)
{
  setup();
  const int vals[] = { -32768, -MAX_PPRZ, 0, MAX_PPRZ, 32767 };
  for (int a = 0; a < 5; a++) {
    for (int b = 0; b < 5; b++) {
      for (int y = 0; y < 5; y++) {
        run(true, vals[a], vals[b], vals[y], vals[(a + b + y) % 5]);
        for (int i = 0; i < 4; i++) {
          ck_assert(smc_motor_mixing.commands[i] >= 0 && smc_motor_mixing.commands[i] <= MAX_PPRZ);
          ck_assert(isfinite(smc_motor_mixing.out.T[i]));
        }
      }
    }
  }
}
END_TEST

int main(void)
{
  Suite *s = suite_create("pprz_mixer_testbed");
  TCase *tc = tcase_create("mixer");
  tcase_add_test(tc, motors_off_stop);
  tcase_add_test(tc, commands_back_to_torques);
  tcase_add_test(tc, rotor_layout);
  tcase_add_test(tc, commands_delivered_in_servo_order);
  tcase_add_test(tc, saturation_gives_up_yaw_first);
  tcase_add_test(tc, safe_request_pushed_in);
  tcase_add_test(tc, extreme_commands_stay_in_range);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
