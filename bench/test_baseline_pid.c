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
 * @file bench/test_baseline_pid.c
 * @brief Unit tests of the Paparazzi-style Euler PID baseline
 *        (sw/sitl/baselines/baseline_pid.h): pole placement closed forms,
 *        one tick against a double-precision evaluation of its equations,
 *        integrator bound, clamp, bad input, reset and refused gains.
 */

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"

#include "baseline_pid.h"

static const double jx_nom = 1.8e-3 + 0.42 * 0.03 * 0.03; /* Jxx + m c^2 of the paper */

static double rel_err(double got, double want)
{
  return fabs(got - want) / fmax(fabs(want), 1e-30);
}

static void input_zero(struct smc_input *in)
{
  memset(in, 0, sizeof(*in));
}

START_TEST(test_place_closed_form)
{
  struct baseline_pid_gains g;
  baseline_pid_gains_default(&g);
  /* (s + 5)(s + 6)(s + 5) = s^3 + 16 s^2 + 85 s + 150 */
  const double J[3] = { jx_nom, jx_nom, 4.7e-3 };
  for (int i = 0; i < 3; i++) {
    ck_assert_double_le(rel_err((double)g.kd[i], 16.0 * J[i]), 1e-6);
    ck_assert_double_le(rel_err((double)g.kp[i], 85.0 * J[i]), 1e-6);
    ck_assert_double_le(rel_err((double)g.ki[i], 150.0 * J[i]), 1e-6);
    ck_assert_double_le(rel_err((double)g.kff[i], J[i]), 1e-6);
    CK_EXACT(g.i_max[i], 0.4f);
    CK_EXACT(g.u_max[i], 1.0f);
  }
  /* other poles: a double integrator with one pole 0 has no integral gain */
  struct smc_model m;
  smc_model_default(&m);
  baseline_pid_gains_place(&m, 2.0f, 3.0f, 0.0f, 0.1f, 0.5f, &g);
  ck_assert_double_le(rel_err((double)g.kd[2], 5.0 * 4.7e-3), 1e-6);
  ck_assert_double_le(rel_err((double)g.kp[2], 6.0 * 4.7e-3), 1e-6);
  CK_EXACT(g.ki[2], 0.0f);
}
END_TEST

START_TEST(test_one_tick_matches_equations)
{
  struct baseline_pid_gains g;
  baseline_pid_gains_default(&g);
  struct baseline_pid pid;
  ck_assert_int_eq(baseline_pid_init(&pid, &g, 0.002f), BASELINE_PID_OK);
  struct smc_input in;
  input_zero(&in);
  const float att[3] = { 0.1f, -0.2f, 3.0f }, sp[3] = { 0.2f, 0.1f, -3.0f };
  const float rates[3] = { 0.5f, -0.25f, 1.0f }, sp_dot[3] = { 0.1f, 0.0f, -0.2f };
  const float sp_ddot[3] = { 2.0f, -1.0f, 0.5f };
  memcpy(in.att, att, sizeof(att));
  memcpy(in.sp, sp, sizeof(sp));
  memcpy(in.rates, rates, sizeof(rates));
  memcpy(in.sp_dot, sp_dot, sizeof(sp_dot));
  memcpy(in.sp_ddot, sp_ddot, sizeof(sp_ddot));
  float u[3];
  ck_assert(baseline_pid_step(&pid, &in, u));
  for (int i = 0; i < 3; i++) {
    double err = (double)sp[i] - (double)att[i];
    if (i == 2) {
      err += (double)(2.0f * SMC_PI); /* -6 rad wraps to -6 + 2 pi = 0.283 rad (float 2 pi) */
    }
    const double want = (double)g.kff[i] * (double)sp_ddot[i] + (double)g.kp[i] * err +
                        (double)g.kd[i] * ((double)sp_dot[i] - (double)rates[i]) +
                        (double)g.ki[i] * err * 0.002;
    ck_assert_msg(rel_err((double)u[i], want) < 2e-6, "axis %d: u %.9g want %.9g", i, (double)u[i], want);
  }
  ck_assert_uint_eq(pid.bad_input_count, 0u);
}
END_TEST

START_TEST(test_integrator_bound_and_reset)
{
  struct baseline_pid_gains g;
  memset(&g, 0, sizeof(g));
  for (int i = 0; i < 3; i++) {
    g.ki[i] = 2.0f;
    g.i_max[i] = 0.4f;
    g.u_max[i] = 10.0f;
  }
  struct baseline_pid pid;
  ck_assert_int_eq(baseline_pid_init(&pid, &g, 0.002f), BASELINE_PID_OK);
  struct smc_input in;
  input_zero(&in);
  in.sp[0] = 1.0f;   /* 1 rad error on roll */
  in.sp[1] = -0.5f;  /* -0.5 rad on pitch */
  float u[3];
  for (int k = 0; k < 100; k++) {
    ck_assert(baseline_pid_step(&pid, &in, u));
  }
  /* 100 ticks of 1 rad x 2 ms = 0.2 rad s, not yet bounded */
  ck_assert_double_le(fabs((double)pid.integ[0] - 0.2), 1e-5);
  ck_assert_double_le(fabs((double)u[0] - 0.4), 2e-5);
  for (int k = 0; k < 1000; k++) {
    ck_assert(baseline_pid_step(&pid, &in, u));
  }
  CK_EXACT(pid.integ[0], 0.4f);
  CK_EXACT(pid.integ[1], -0.4f);
  CK_EXACT(u[0], 0.8f);  /* ki * i_max */
  CK_EXACT(u[1], -0.8f);
  CK_EXACT(u[2], 0.0f);
  baseline_pid_reset(&pid);
  for (int i = 0; i < 3; i++) {
    CK_EXACT(pid.integ[i], 0.0f);
  }
}
END_TEST

START_TEST(test_clamp_and_overflow)
{
  struct baseline_pid_gains g;
  baseline_pid_gains_default(&g);
  struct baseline_pid pid;
  ck_assert_int_eq(baseline_pid_init(&pid, &g, 0.002f), BASELINE_PID_OK);
  struct smc_input in;
  input_zero(&in);
  in.sp[0] = 100.0f; /* far beyond what 1 N m can follow */
  in.sp[1] = -100.0f;
  float u[3];
  ck_assert(baseline_pid_step(&pid, &in, u));
  CK_EXACT(u[0], 1.0f);
  CK_EXACT(u[1], -1.0f);
  /* finite inputs whose differences overflow: +inf - inf inside, never NaN out */
  in.sp[0] = 3e38f;
  in.att[0] = -3e38f;
  in.sp_dot[0] = -3e38f;
  in.rates[0] = 3e38f;
  ck_assert(baseline_pid_step(&pid, &in, u));
  for (int i = 0; i < 3; i++) {
    ck_assert(isfinite(u[i]));
    ck_assert(fabsf(u[i]) <= 1.0f);
  }
}
END_TEST

START_TEST(test_bad_input_holds)
{
  struct baseline_pid_gains g;
  baseline_pid_gains_default(&g);
  struct baseline_pid pid;
  ck_assert_int_eq(baseline_pid_init(&pid, &g, 0.002f), BASELINE_PID_OK);
  struct smc_input in;
  input_zero(&in);
  in.sp[0] = 0.1f;
  float u[3], held[3];
  ck_assert(baseline_pid_step(&pid, &in, held));
  const float integ0 = pid.integ[0];
  const float bad[] = { NAN, INFINITY, -INFINITY };
  for (int b = 0; b < 3; b++) {
    struct smc_input x = in;
    x.rates[1] = bad[b];
    ck_assert(!baseline_pid_step(&pid, &x, u));
    for (int i = 0; i < 3; i++) {
      CK_EXACT(u[i], held[i]);
    }
    CK_EXACT(pid.integ[0], integ0);
  }
  ck_assert_uint_eq(pid.bad_input_count, 3u);
  /* omr is not an input of the PID: a NaN there is ignored */
  in.omr = NAN;
  ck_assert(baseline_pid_step(&pid, &in, u));
}
END_TEST

START_TEST(test_refused_gains)
{
  struct baseline_pid pid;
  struct baseline_pid_gains g;
  baseline_pid_gains_default(&g);
  ck_assert_int_eq(baseline_pid_init(NULL, &g, 0.002f), BASELINE_PID_ERR_NULL);
  ck_assert_int_eq(baseline_pid_init(&pid, NULL, 0.002f), BASELINE_PID_ERR_NULL);
  ck_assert_int_eq(baseline_pid_init(&pid, &g, 0.0f), BASELINE_PID_ERR_DT);
  ck_assert_int_eq(baseline_pid_init(&pid, &g, NAN), BASELINE_PID_ERR_DT);
  struct baseline_pid_gains b = g;
  b.kd[1] = -1.0f;
  ck_assert_int_eq(baseline_pid_init(&pid, &b, 0.002f), BASELINE_PID_ERR_GAIN);
  CK_EXACT(pid.dt, 0.0f); /* zeroed on refusal */
  b = g;
  b.i_max[2] = INFINITY;
  ck_assert_int_eq(baseline_pid_init(&pid, &b, 0.002f), BASELINE_PID_ERR_GAIN);
  b = g;
  b.u_max[0] = 0.0f;
  ck_assert_int_eq(baseline_pid_init(&pid, &b, 0.002f), BASELINE_PID_ERR_U_MAX);
  ck_assert_str_eq(baseline_pid_err_str(BASELINE_PID_ERR_U_MAX), "u_max must be finite and > 0");
  ck_assert_str_eq(baseline_pid_err_str((enum baseline_pid_err)99), "unknown error");
}
END_TEST

int main(void)
{
  Suite *s = suite_create("baseline_pid");
  TCase *tc = tcase_create("pid");
  tcase_add_test(tc, test_place_closed_form);
  tcase_add_test(tc, test_one_tick_matches_equations);
  tcase_add_test(tc, test_integrator_bound_and_reset);
  tcase_add_test(tc, test_clamp_and_overflow);
  tcase_add_test(tc, test_bad_input_holds);
  tcase_add_test(tc, test_refused_gains);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
