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
 * @file tests/paparazzi/test_glue_ident.c
 * @brief The identification manoeuvre's Paparazzi glue (stabilization_smc_ident)
 *        in the SMC glue's loop on the paper plant: the excitation is the
 *        generator's (an independent smc_ident instance fed the same
 *        measurements), it is added to the torques the glue commands, each
 *        SMC_IDENT record pairs a tick with the torques the mixer realised
 *        from it, it aborts on the angle bound and stops when the laws are
 *        held, and its settings are validated.
 */

#include "test_main.h"

#include "generated/airframe.h"
#include "state.h"
#include "autopilot.h"
#include "modules/datalink/telemetry.h"
#include "modules/stabilization/stabilization_attitude_smc.h"
#include "modules/stabilization/stabilization_smc_ident.h"
#include "modules/actuators/smc_motor_mixing.h"
#include "smc_ident.h"
#include "sitl_plant.h"

#include <string.h>

static const double DT = 0.002;

struct loop {
  struct sitl_plant pl;
  struct smc_ident ref;  /* the independent generator */
  float att[3], pqr[3];
};

static void loop_start(struct loop *L)
{
  struct sitl_plant_config pp;
  char err[128];
  sitl_plant_config_default(&pp);
  ck_assert_int_eq(sitl_plant_init(&L->pl, &pp, err, sizeof(err)), 0);
  const double e0[3] = {0.0, 0.0, 0.0}, r0[3] = {0.0, 0.0, 0.0};
  sitl_plant_set_attitude(&L->pl, e0, r0);
  stabilization_attitude_init();
  smc_motor_mixing_init();
  stabilization_smc_ident_init();
  ck_assert_int_eq(stabilization_smc_ident.init_err, 0);
  L->ref = stabilization_smc_ident.id; /* same configuration, idle */
  shim_set_motors_on(true);
  shim_state_set(0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f);
  stabilization_attitude_enter();
}

static void measure(struct loop *L)
{
  double w[3];
  sitl_plant_body_rates(&L->pl, &L->pl.x, w);
  for (int i = 0; i < 3; i++) {
    L->att[i] = (float)L->pl.x.eul[i];
    L->pqr[i] = (float)w[i];
  }
  shim_state_set(L->att[0], L->att[1], L->att[2], L->pqr[0], L->pqr[1], L->pqr[2]);
}

/* One tick of glue + mixer + plant; returns the reference generator's excitation. */
static void tick(struct loop *L, bool in_flight, float exc_ref[3])
{
  measure(L);
  (void)smc_ident_step(&L->ref, L->att, L->pqr, exc_ref);
  struct FloatEulers e = {0.0f, 0.0f, 0.0f};
  struct StabilizationSetpoint sp = stab_sp_from_eulers_f(&e);
  struct ThrustSetpoint th = th_sp_from_thrust_i(0, THRUST_AXIS_Z);
  int32_t cmd[COMMANDS_NB] = {0};
  stabilization_attitude_run(in_flight, &sp, &th, cmd);
  pprz_t values[COMMANDS_NB];
  for (int k = 0; k < COMMANDS_NB; k++) {
    values[k] = (pprz_t)cmd[k];
  }
  smc_motor_mixing_run(autopilot_get_motors_on(), values);
  struct sitl_plant_input in;
  sitl_plant_input_init(&in);
  for (int i = 0; i < 4; i++) {
    in.T_cmd[i] = (double)smc_motor_mixing.out.T[i];
  }
  ck_assert_int_eq(sitl_plant_tick(&L->pl, &in, DT, 4), 0);
}

/* The whole manoeuvre from the flight-plan call: the generator's sequence,
 * added to the commanded torques, recorded with the realised ones. */
START_TEST(test_manoeuvre_in_loop)
{
  static struct loop L;
  loop_start(&L);
  float exc[3];
  tick(&L, true, exc);
  ck_assert_int_eq(stabilization_smc_ident.id.phase, SMC_IDENT_IDLE);
  stabilization_smc_ident_start();
  measure(&L);
  smc_ident_start(&L.ref, L.att[2]);
  const uint32_t total = smc_ident_total_ticks(&L.ref.cfg);
  float prev_u[3] = {0.0f, 0.0f, 0.0f}, prev_exc[3] = {0.0f, 0.0f, 0.0f};
  uint32_t excited = 0u;
  float prev_mix[3] = {0.0f, 0.0f, 0.0f};
  for (uint32_t n = 0; n < total + 10u; n++) {
    for (int i = 0; i < 3; i++) {
      prev_mix[i] = smc_motor_mixing.out.u[i + 1]; /* what the mixer realised from last tick */
    }
    tick(&L, true, exc);
    const struct SmcIdentRecord *cur = &stabilization_smc_ident.cur, *rec = &stabilization_smc_ident.rec;
    for (int i = 0; i < 3; i++) {
      CK_REQUIRE(cur->exc[i] == exc[i], "tick %u axis %d: exc %g, generator %g", n, i, (double)cur->exc[i],
                 (double)exc[i]);
      CK_REQUIRE(cur->u[i] == stabilization_smc.out.u[i], "tick %u: the commanded torque includes exc", n);
      if (n > 0) {
        /* last tick's record: its torques and what the mixer realised from them */
        CK_REQUIRE(rec->exc[i] == prev_exc[i] && rec->u[i] == prev_u[i], "tick %u: record misaligned", n);
      }
      prev_u[i] = cur->u[i];
      prev_exc[i] = cur->exc[i];
    }
    for (int i = 0; i < 3; i++) {
      CK_REQUIRE(stabilization_smc_ident.rec.u_real[i] == prev_mix[i], "tick %u: realised torque %g, mixer %g",
                 n, (double)stabilization_smc_ident.rec.u_real[i], (double)prev_mix[i]);
    }
    excited += (exc[0] != 0.0f || exc[1] != 0.0f || exc[2] != 0.0f) ? 1u : 0u;
  }
  ck_assert_uint_eq(excited, 3u * 127u * 5u);
  ck_assert_int_eq(stabilization_smc_ident.id.phase, SMC_IDENT_DONE);
  ck_assert_int_eq(stabilization_smc_ident.run, 0);
  CK_REQUIRE(fabsf(L.att[0]) < 0.1f && fabsf(L.att[1]) < 0.1f, "attitude held: %g %g", (double)L.att[0],
             (double)L.att[1]);
  ck_assert_int_eq(shim_telemetry_send(PPRZ_MSG_ID_SMC_IDENT), 1);
  CK_EXACT(shim_smc_ident_f[3], stabilization_smc_ident.rec.u[0]);
  CK_EXACT(shim_smc_ident_f[14], stabilization_smc_ident.rec.att[2]);
  ck_assert_int_eq(shim_smc_ident_phase, SMC_IDENT_DONE);
  CK_EXACT(shim_smc_ident_time, (float)stabilization_smc_ident.rec.tick / (float)(PERIODIC_FREQUENCY));
  ck_assert_uint_eq(stabilization_smc_ident.rec.tick + 1u, stabilization_smc_ident.ticks);
}
END_TEST

/* An attitude beyond ANGLE_MAX aborts to plain hold; held laws stop it. */
START_TEST(test_abort_and_hold)
{
  static struct loop L;
  loop_start(&L);
  float exc[3];
  stabilization_smc_ident_set_run(1.0f);
  for (int n = 0; n < 300; n++) {
    tick(&L, true, exc);
  }
  ck_assert_int_eq(stabilization_smc_ident.id.phase, SMC_IDENT_RUNNING);
  const double big[3] = {0.4, 0.0, 0.0}, r0[3] = {0.0, 0.0, 0.0}; /* > 0.35 rad */
  sitl_plant_set_attitude(&L.pl, big, r0);
  tick(&L, true, exc);
  ck_assert_int_eq(stabilization_smc_ident.id.phase, SMC_IDENT_ABORTED);
  ck_assert_int_eq(stabilization_smc_ident.id.abort, SMC_IDENT_ABORT_ANGLE);
  for (int i = 0; i < 3; i++) {
    CK_EXACT(stabilization_smc_ident.cur.exc[i], 0.0f);
  }
  /* restart, then the laws are held (motors off): it stops */
  sitl_plant_set_attitude(&L.pl, r0, r0);
  stabilization_smc_ident_start();
  tick(&L, true, exc);
  ck_assert_int_eq(stabilization_smc_ident.id.phase, SMC_IDENT_RUNNING);
  shim_set_motors_on(false);
  tick(&L, true, exc);
  ck_assert_int_eq(stabilization_smc_ident.id.phase, SMC_IDENT_IDLE);
  ck_assert_int_eq(stabilization_smc_ident.run, 0);
  for (int i = 0; i < 3; i++) {
    CK_EXACT(stabilization_smc_ident.cur.exc[i], 0.0f);
  }
}
END_TEST

/* Settings: out-of-range or mid-manoeuvre values are refused and read back. */
START_TEST(test_settings)
{
  static struct loop L;
  loop_start(&L);
  float exc[3];
  stabilization_smc_ident_set_amp_phi(1.5f);
  ck_assert_uint_eq(stabilization_smc_ident.settings_refused, 1u);
  CK_EXACT(stabilization_smc_ident.amp[0], 0.01f);
  stabilization_smc_ident_set_amp_theta(NAN);
  ck_assert_uint_eq(stabilization_smc_ident.settings_refused, 2u);
  stabilization_smc_ident_set_amp_psi(0.0f); /* skips yaw */
  CK_EXACT(stabilization_smc_ident.id.cfg.amp[2], 0.0f);
  stabilization_smc_ident_set_run(0.5f);
  ck_assert_uint_eq(stabilization_smc_ident.settings_refused, 3u);
  ck_assert_int_eq(stabilization_smc_ident.run, 0);
  stabilization_smc_ident_set_run(1.0f);
  tick(&L, true, exc);
  stabilization_smc_ident_set_amp_phi(0.02f); /* running: refused */
  ck_assert_uint_eq(stabilization_smc_ident.settings_refused, 4u);
  CK_EXACT(stabilization_smc_ident.amp[0], 0.01f);
  stabilization_smc_ident_set_run(0.0f);
  ck_assert_int_eq(stabilization_smc_ident.id.phase, SMC_IDENT_IDLE);
  stabilization_smc_ident_set_amp_phi(0.02f);
  CK_EXACT(stabilization_smc_ident.amp[0], 0.02f);
  ck_assert_uint_eq(stabilization_smc_ident.settings_refused, 4u);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("pprz_glue_ident");
  TCase *tc = tcase_create("ident");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_manoeuvre_in_loop);
  tcase_add_test(tc, test_abort_and_hold);
  tcase_add_test(tc, test_settings);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
