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
 * @file tests/paparazzi/test_glue_loop.c
 * @brief Closed loop of the Paparazzi glue + SMC mixer module on the SITL's
 *        `paper` plant against the core alone (smc_step + smc_mixer_run) with
 *        the same inputs, reference model bypassed (built with
 *        STABILIZATION_SMC_USE_REF=0).
 *
 * The only thing the glue adds on the way to the plant is the integer
 * command: u -> round(u / u_max * 9600) -> u' = cmd / 9600 * u_max in the
 * mixer. So:
 *  - the core alone with that same quantization applied between smc_step
 *    and smc_mixer_run must give the glue's trajectory exactly (bit for bit:
 *    same float operations), for every law;
 *  - the core alone without it stays within a small bound of it.
 */

#include "test_main.h"

#include "generated/airframe.h"
#include "state.h"
#include "autopilot.h"
#include "modules/stabilization/stabilization_attitude_smc.h"
#include "modules/actuators/smc_motor_mixing.h"
#include "smc_controller.h"
#include "smc_mixer.h"
#include "sitl_plant.h"

#include <string.h>

#define N_TICKS 1500 /* 3 s at 500 Hz */
static const double DT = 0.002;
#include "modules/stabilization/smc_units.h"

#define DEG SMC_DEG2RAD_D

struct traj {
  double eul[N_TICKS][3];
  double rate[N_TICKS][3];
  float u[N_TICKS][3];
};

static struct traj glue_traj, core_traj;

static void plant_start(struct sitl_plant *pl)
{
  struct sitl_plant_config pp;
  char err[128];
  sitl_plant_config_default(&pp); /* paper plant, Eq. 8, T_max inf, no lag */
  ck_assert_int_eq(sitl_plant_init(pl, &pp, err, sizeof(err)), 0);
  const double e0[3] = { 0.0, 0.0, 0.0 }, r0[3] = { 0.0, 0.0, 0.0 };
  sitl_plant_set_attitude(pl, e0, r0);
}

static void plant_read(const struct sitl_plant *pl, float att[3], float pqr[3])
{
  double w[3];
  sitl_plant_body_rates(pl, &pl->x, w);
  for (int i = 0; i < 3; i++) {
    att[i] = (float)pl->x.eul[i];
    pqr[i] = (float)w[i];
  }
}

static void plant_advance(struct sitl_plant *pl, const float T[4])
{
  struct sitl_plant_input in;
  sitl_plant_input_init(&in);
  for (int i = 0; i < 4; i++) {
    in.T_cmd[i] = (double)T[i];
  }
  ck_assert_int_eq(sitl_plant_tick(pl, &in, DT, 4), 0);
}

static void record(struct traj *tr, int n, const struct sitl_plant *pl, const float u[3])
{
  double er[3];
  sitl_plant_euler_rates(pl, &pl->x, er);
  for (int i = 0; i < 3; i++) {
    tr->eul[n][i] = pl->x.eul[i];
    tr->rate[n][i] = er[i];
    tr->u[n][i] = u[i];
  }
}

static const float SP[3] = { (float)(10.0 * DEG), (float)(5.0 * DEG), (float)(20.0 * DEG) };

/** The glue in its Paparazzi setting: run(), then the command_laws mixer call. */
static void run_glue(enum smc_law law)
{
  struct sitl_plant pl;
  plant_start(&pl);
  stabilization_attitude_init();
  smc_motor_mixing_init();
  stabilization_attitude_smc_set_law((float)law);
  ck_assert_int_eq(stabilization_smc.ctrl.cfg.law, law);
  shim_set_motors_on(true);

  float att[3], pqr[3];
  plant_read(&pl, att, pqr);
  shim_state_set(att[0], att[1], att[2], pqr[0], pqr[1], pqr[2]);
  stabilization_attitude_enter();

  struct FloatEulers e = { SP[0], SP[1], SP[2] };
  for (int n = 0; n < N_TICKS; n++) {
    plant_read(&pl, att, pqr);
    shim_state_set(att[0], att[1], att[2], pqr[0], pqr[1], pqr[2]);
    struct StabilizationSetpoint sp = stab_sp_from_eulers_f(&e);
    struct ThrustSetpoint th = th_sp_from_thrust_i(0, THRUST_AXIS_Z);
    int32_t cmd[COMMANDS_NB] = { 0 };
    stabilization_attitude_run(true, &sp, &th, cmd);
    pprz_t values[COMMANDS_NB];
    for (int k = 0; k < COMMANDS_NB; k++) {
      values[k] = (pprz_t)cmd[k];
    }
    smc_motor_mixing_run(autopilot_get_motors_on(), values);
    record(&glue_traj, n, &pl, stabilization_smc.out.u);
    plant_advance(&pl, smc_motor_mixing.out.T);
  }
}

/** u_max as the airframe defaults compute it (same float expression). */
static void u_max_default(float u_max[3])
{
  u_max[0] = 0.70710678f * 0.18f * 2.0f * (2.5f - 0.096f);
  u_max[1] = u_max[0];
  u_max[2] = 1.7e-7f / 5.7e-6f * 2.0f * (2.5f - 0.096f);
}

/** The core alone; quantize: apply the glue's command round trip to u. */
static void run_core(enum smc_law law, bool quantize)
{
  struct sitl_plant pl;
  plant_start(&pl);
  struct smc_config cfg;
  smc_config_default(&cfg); /* the paper values = the airframe defaults */
  cfg.law = law;
  float u_max[3];
  u_max_default(u_max);
  for (int i = 0; i < 3; i++) {
    cfg.u_max[i] = u_max[i];
  }
  struct smc_ctrl ctrl;
  ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
  struct smc_mixer_config mix;
  smc_mixer_config_default(&mix);
  smc_enter(&ctrl);

  float omr = 0.0f;
  for (int n = 0; n < N_TICKS; n++) {
    struct smc_input in;
    memset(&in, 0, sizeof(in));
    plant_read(&pl, in.att, in.rates);
    for (int i = 0; i < 3; i++) {
      in.sp[i] = SP[i];
    }
    in.omr = omr;
    struct smc_output out;
    smc_step(&ctrl, &in, &out);
    float tau[3];
    for (int i = 0; i < 3; i++) {
      tau[i] = out.u[i];
      if (quantize) {
        float c = tau[i] / u_max[i] * 9600.0f;
        c = c > 9600.0f ? 9600.0f : (c < -9600.0f ? -9600.0f : c);
        int32_t q = (int32_t)(c >= 0.0f ? c + 0.5f : c - 0.5f);
        tau[i] = (float)q / 9600.0f * u_max[i];
      }
    }
    struct smc_mixer_output mo;
    smc_mixer_run(&mix, 0.0f, tau, (out.status & SMC_STATUS_SAFE) != 0u, &mo);
    omr = mo.omr;
    record(&core_traj, n, &pl, out.u);
    plant_advance(&pl, mo.T);
  }
}

static double max_diff(double *max_rate)
{
  double m = 0.0, mr = 0.0;
  for (int n = 0; n < N_TICKS; n++) {
    for (int i = 0; i < 3; i++) {
      m = fmax(m, fabs(glue_traj.eul[n][i] - core_traj.eul[n][i]));
      mr = fmax(mr, fabs(glue_traj.rate[n][i] - core_traj.rate[n][i]));
    }
  }
  *max_rate = mr;
  return m;
}

static void check_law(enum smc_law law)
{
  run_glue(law);
  /* the loop did something: roll settled near its 10 deg command */
  CK_CLOSE(glue_traj.eul[N_TICKS - 1][0], SP[0], 0.5 * DEG);
  CK_CLOSE(glue_traj.eul[N_TICKS - 1][1], SP[1], 0.5 * DEG);
  CK_CLOSE(glue_traj.eul[N_TICKS - 1][2], SP[2], 0.5 * DEG);

  double dr = 0.0;
  run_core(law, true);
  double d = max_diff(&dr);
  printf("law %d: glue vs core+quantization: max |d angle| %.3g rad, max |d rate| %.3g rad/s\n", (int)law, d, dr);
  fflush(stdout);
  ck_assert_msg(d == 0.0 && dr == 0.0, "glue differs from the core with the same command quantization");
  for (int n = 0; n < N_TICKS; n++) {
    for (int i = 0; i < 3; i++) {
      ck_assert_msg(glue_traj.u[n][i] == core_traj.u[n][i], "torque differs at tick %d axis %d", n, i);
    }
  }

  run_core(law, false);
  d = max_diff(&dr);
  printf("law %d: glue vs core alone (no quantization): max |d angle| %.3g rad, max |d rate| %.3g rad/s\n",
         (int)law, d, dr);
  /* 9600 steps of u_max: half a step is 3.2e-5 N m on roll (yaw 7.5e-6),
   * an acceleration error of at most 0.015 rad/s^2 that the loop rejects;
   * measured: 0.07 to 0.41 mrad and 0.5 to 1.7 mrad/s over the three laws
   * (0.2 % of the 10 deg step) */
  fflush(stdout);
  ck_assert_msg(d < 1e-3 && dr < 5e-3, "glue drifts from the core alone: %g rad, %g rad/s", d, dr);
}

START_TEST(loop_smc) { check_law(SMC_LAW_SMC); }
END_TEST
START_TEST(loop_ntsmc) { check_law(SMC_LAW_NTSMC); }
END_TEST
START_TEST(loop_svntsmc) { check_law(SMC_LAW_SVNTSMC); }
END_TEST

int main(void)
{
  Suite *s = suite_create("pprz_glue_loop");
  TCase *tc = tcase_create("closed_loop");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, loop_smc);
  tcase_add_test(tc, loop_ntsmc);
  tcase_add_test(tc, loop_svntsmc);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
