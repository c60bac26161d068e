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
 * @file tests/paparazzi/test_bad_ref.c
 * @brief Invalid reference-model airframe values (built with
 *        STABILIZATION_SMC_REF_OMEGA_P=0, STABILIZATION_SMC_REF_ZETA_R=-1
 *        and the valid STABILIZATION_SMC_REF_MAX_QDOT=40): the glue reads
 *        each define into its own axis and member, refuses the set with
 *        SMC_ERR_LIMITS (the core's configuration is valid) and runs the
 *        reference model on the rows' defaults per axis
 *        (smc_params_ref.def: roll and pitch 10, 0.9, 5, 50; yaw 5, 0.9,
 *        3, 20).
 */

#include "test_main.h"

#include "generated/airframe.h"
#include "state.h"
#include "autopilot.h"
#include "modules/stabilization/stabilization_attitude_smc.h"

START_TEST(airframe_read_per_axis)
{
  struct smc_config cfg;
  struct smc_ref_config ref;
  float u_max[SMC_AXES];
  stabilization_attitude_smc_airframe_config(&cfg, &ref, u_max);
  /* the overridden ones, each on its axis and member */
  ck_assert(ref.axis[0].omega == 0.0f && ref.axis[2].zeta == -1.0f && ref.axis[1].max_accel == 40.0f);
  /* the others are the module's defaults */
  ck_assert(ref.axis[1].omega == 10.0f && ref.axis[2].omega == 5.0f);
  ck_assert(ref.axis[0].zeta == 0.9f && ref.axis[1].zeta == 0.9f);
  ck_assert(ref.axis[0].max_rate == 5.0f && ref.axis[1].max_rate == 5.0f && ref.axis[2].max_rate == 3.0f);
  ck_assert(ref.axis[0].max_accel == 50.0f && ref.axis[2].max_accel == 20.0f);
  ck_assert(!smc_ref_config_valid(&ref));
}
END_TEST

START_TEST(refused_fallback_is_the_rows)
{
  static const float want[SMC_REF_AXES][4] = { { 10.0f, 0.9f, 5.0f, 50.0f }, { 10.0f, 0.9f, 5.0f, 50.0f },
                                               { 5.0f, 0.9f, 3.0f, 20.0f } };
  shim_state_set(0.05f, -0.02f, 0.1f, 0.0f, 0.0f, 0.0f);
  stabilization_attitude_init();
  ck_assert_int_eq(stabilization_smc.init_err, SMC_ERR_LIMITS);
  for (int i = 0; i < SMC_REF_AXES; i++) {
    const struct smc_ref_axis_config *a = &stabilization_smc.ref.p.axis[i];
    CK_REQUIRE(a->omega == want[i][0] && a->zeta == want[i][1] && a->max_rate == want[i][2] &&
                   a->max_accel == want[i][3],
               "axis %d: fallback %g %g %g %g", i, (double)a->omega, (double)a->zeta, (double)a->max_rate,
               (double)a->max_accel);
  }
}
END_TEST

int main(void)
{
  Suite *s = suite_create("pprz_bad_ref");
  TCase *tc = tcase_create("bad_ref");
  tcase_add_test(tc, airframe_read_per_axis);
  tcase_add_test(tc, refused_fallback_is_the_rows);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
