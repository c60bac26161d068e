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
 * @file tests/paparazzi/test_bad_airframe.c
 * @brief Invalid airframe values (built with STABILIZATION_SMC_XI_PHI=-1
 *        and STABILIZATION_SMC_T_MAX=INFINITY): the stabilization refuses
 *        its configuration with the right code and outputs the core's
 *        safe command (zero torque, SMC_STATUS_UNCONFIGURED) every tick,
 *        with sane (paper default) fields kept; the infinite torque scale is replaced by the same
 *        fallback on both sides, so commands still map back to the torques;
 *        the mixer refuses its configuration (T_FULL infinite) and uses the
 *        paper's; nothing non-finite comes out.
 */

#include "test_main.h"

#include "generated/airframe.h"
#include "state.h"
#include "autopilot.h"
#include "modules/stabilization/stabilization_attitude_smc.h"
#include "modules/actuators/smc_motor_mixing.h"

START_TEST(refused_and_safe_defaults)
{
  shim_state_set(0.05f, -0.02f, 0.1f, 0.3f, 0.1f, -0.2f);
  stabilization_attitude_init();
  smc_motor_mixing_init();
  ck_assert_int_eq(stabilization_smc.init_err, SMC_ERR_XI);
  ck_assert(stabilization_smc.ctrl.cfg.gains.axis[0].xi == 0.5f);
  ck_assert_int_ne(smc_motor_mixing.init_err, SMC_OK);
  ck_assert(smc_motor_mixing.cfg.T_max == 2.5f && smc_motor_mixing.cfg.T_full == 2.5f);
  for (int i = 0; i < 3; i++) {
    ck_assert(stabilization_smc.u_max[i] == 1.0f);
    ck_assert(smc_motor_mixing.u_max[i] == 1.0f);
  }
  shim_set_motors_on(true);
  stabilization_attitude_enter();
  struct FloatEulers e = { 0.1f, 0.0f, 0.0f };
  struct StabilizationSetpoint sp = stab_sp_from_eulers_f(&e);
  struct ThrustSetpoint th = th_sp_from_thrust_i(0, THRUST_AXIS_Z);
  int32_t cmd[COMMANDS_NB];
  for (int n = 0; n < 10; n++) {
    stabilization_attitude_run(true, &sp, &th, cmd);
    pprz_t v[COMMANDS_NB];
    for (int k = 0; k < COMMANDS_NB; k++) {
      v[k] = (pprz_t)cmd[k];
    }
    smc_motor_mixing_run(autopilot_get_motors_on(), v);
    ck_assert(smc_motor_mixing.tau[0] == (float)cmd[COMMAND_ROLL] / 9600.0f);
    for (int i = 0; i < 4; i++) {
      ck_assert(isfinite(smc_motor_mixing.out.T[i]));
      ck_assert(smc_motor_mixing.commands[i] >= 0 && smc_motor_mixing.commands[i] <= MAX_PPRZ);
    }
  }
  CK_CLOSE(stabilization_smc.out.u[0], (float)cmd[COMMAND_ROLL] / 9600.0f, 0.5 / 9600.0);
  /* a refused configuration does not fly: the core's safe command every tick */
  ck_assert(stabilization_smc.out.status & SMC_STATUS_UNCONFIGURED);
  for (int i = 0; i < 3; i++) {
    ck_assert(stabilization_smc.out.u[i] == 0.0f);
  }
}
END_TEST

int main(void)
{
  Suite *s = suite_create("pprz_bad_airframe");
  TCase *tc = tcase_create("bad_airframe");
  tcase_add_test(tc, refused_and_safe_defaults);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
