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
 * @file tests/robustness/test_indi.c
 * @brief Unit tests of the INDI baseline: exact filter discretisation
 *        against the closed-form step response, the increment formula,
 *        the closed loop against the PD closed form, rejection of an
 *        unknown torque (which a PD alone cannot), and bad input.
 */

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"

#include "baseline_indi.h"

static const float Z3[3] = { 0.0f, 0.0f, 0.0f };
#define TEST_PI 3.14159265358979323846

/* Second-order low-pass step response, underdamped closed form. */
static double lpf2_step_response(double wn, double z, double t, double *deriv)
{
  double wd = wn * sqrt(1.0 - z * z);
  double ex = exp(-z * wn * t);
  double y = 1.0 - ex * (cos(wd * t) + z / sqrt(1.0 - z * z) * sin(wd * t));
  *deriv = ex * wn / sqrt(1.0 - z * z) * sin(wd * t);
  return y;
}

START_TEST(test_filter_matches_closed_form)
{
  /* Drive the gyro filter with a unit step on p (the first sample, at 0,
   * initialises it at rest; from tick 1 on the input is 1). With the state
   * pinned to 0 attitude error, the ZOH discretisation is exact for a step. */
  struct baseline_indi_config p;
  baseline_indi_config_default(&p);
  struct baseline_indi indi;
  ck_assert_int_eq(baseline_indi_init(&indi, &p), BASELINE_INDI_OK);
  float u[3];
  const float rates0[3] = { 0.0f, 0.0f, 0.0f };
  ck_assert(baseline_indi_step(&indi, Z3, rates0, Z3, Z3, Z3, Z3, u));
  const float rates1[3] = { 1.0f, 0.0f, 0.0f };
  double max_err_y = 0.0, max_err_yd = 0.0;
  for (int n = 1; n <= 500; n++) {
    ck_assert(baseline_indi_step(&indi, Z3, rates1, Z3, Z3, Z3, Z3, u));
    /* After n updates the held input has acted for n dt. */
    double yd_ref;
    double y_ref = lpf2_step_response((double)p.filt_wn[0], (double)p.filt_zeta[0], n * (double)p.dt, &yd_ref);
    max_err_y = fmax(max_err_y, fabs((double)indi.gyro.y[0] - y_ref));
    max_err_yd = fmax(max_err_yd, fabs((double)indi.gyro.yd[0] - yd_ref));
  }
  ck_assert_msg(max_err_y < 2e-5, "filter y error %g", max_err_y);
  /* The derivative peaks at about wn e^-... ~ 27 1/s: relative 1e-5. */
  ck_assert_msg(max_err_yd < 5e-4, "filter yd error %g", max_err_yd);
}
END_TEST

START_TEST(test_increment_formula)
{
  /* Settle the filters on constant inputs, then one step must give
   * u = u_f + J (nu - omegadot_f) with u_f = u0, omegadot_f = 0 and
   * nu = -kp e (rates 0, reference at rest). */
  struct baseline_indi_config p;
  baseline_indi_config_default(&p);
  struct baseline_indi indi;
  ck_assert_int_eq(baseline_indi_init(&indi, &p), BASELINE_INDI_OK);
  const float att[3] = { 0.1f, -0.05f, 0.2f };
  const float u0[3] = { 0.01f, -0.02f, 0.003f };
  float u[3];
  for (int n = 0; n < 3000; n++) {
    ck_assert(baseline_indi_step(&indi, att, Z3, Z3, Z3, Z3, u0, u));
  }
  /* nu_body from v = -kp e through M(x) with xdot = 0: p = v0 - v2 sth, ... */
  double sphi = sin(0.1), cphi = cos(0.1), sth = sin(-0.05), cth = cos(-0.05);
  double v0 = -30.0 * 0.1, v1 = -30.0 * -0.05, v2 = -30.0 * 0.2;
  double nu[3] = { v0 - v2 * sth, v1 * cphi + v2 * sphi * cth, -v1 * sphi + v2 * cphi * cth };
  for (int i = 0; i < 3; i++) {
    double ref = (double)u0[i] + (double)p.J[i] * nu[i];
    ck_assert_msg(fabs((double)u[i] - ref) < 1e-6 + 1e-5 * fabs(ref), "axis %d: u %g ref %g", i,
                  (double)u[i], ref);
  }
}
END_TEST

/*
 * Single-axis roll closed loop: Jx pdot = tau_a + d, where tau_a follows
 * the command through a first-order lag (the rotor), integrated with 20
 * Euler substeps per tick. Returns the roll at every tick in phi_log.
 */
static void roll_loop(const struct baseline_indi_config *p, double plant_tau, double d, double phi_d,
                      int ticks, double *phi_log)
{
  struct baseline_indi indi;
  ck_assert_int_eq(baseline_indi_init(&indi, p), BASELINE_INDI_OK);
  double phi = 0.0, pr = 0.0, tau_a = 0.0;
  const double Jx = (double)p->J[0];
  const float sp[3] = { (float)phi_d, 0.0f, 0.0f };
  float cmd_prev[3] = { 0.0f, 0.0f, 0.0f };
  for (int n = 0; n < ticks; n++) {
    const float att[3] = { (float)phi, 0.0f, 0.0f };
    const float rates[3] = { (float)pr, 0.0f, 0.0f };
    float u[3];
    ck_assert(baseline_indi_step(&indi, att, rates, sp, Z3, Z3, cmd_prev, u));
    phi_log[n] = phi;
    const int sub = 20;
    const double h = (double)p->dt / sub;
    for (int s = 0; s < sub; s++) {
      if (plant_tau > 0.0) {
        tau_a += h / plant_tau * ((double)u[0] - tau_a);
      } else {
        tau_a = (double)u[0];
      }
      double acc = (tau_a + d) / Jx;
      phi += h * pr;
      pr += h * acc;
    }
    for (int i = 0; i < 3; i++) {
      cmd_prev[i] = u[i];
    }
  }
}

START_TEST(test_closed_loop_matches_pd_closed_form)
{
  /* Without disturbance, INDI with fast filters makes e'' + kd e' + kp e = 0:
   * e(0) = -phi_d, e'(0) = 0, poles -5 and -6: e = e0 (6 e^-5t - 5 e^-6t). */
  struct baseline_indi_config p;
  baseline_indi_config_default(&p);
  const int ticks = 1500;
  double *log = malloc(sizeof(double) * ticks);
  const double phi_d = 0.1745;
  roll_loop(&p, 0.02, 0.0, phi_d, ticks, log);
  double worst = 0.0;
  for (int n = 0; n < ticks; n++) {
    double t = n * (double)p.dt;
    double e_ref = -phi_d * (6.0 * exp(-5.0 * t) - 5.0 * exp(-6.0 * t));
    worst = fmax(worst, fabs((log[n] - phi_d) - e_ref));
  }
  /* The filter (8 Hz) and rotor (20 ms) delays are small against the 1 Hz
   * closed loop: the response stays within 5 % of the step of the ideal. */
  ck_assert_msg(worst < 0.05 * phi_d, "worst deviation %g rad", worst);
  free(log);
}
END_TEST

START_TEST(test_rejects_unknown_torque)
{
  /* A constant unknown torque d: a PD with the same gains would settle at
   * e = d / (Jx kp) = 0.306 rad; INDI measures d through omegadot_f and
   * settles at zero error, also with a rotor lag 50 % off its model. */
  struct baseline_indi_config p;
  baseline_indi_config_default(&p);
  const double d = 0.02;
  const int ticks = 2500;
  double *log = malloc(sizeof(double) * ticks);
  const double plant_taus[2] = { 0.02, 0.03 };
  for (int k = 0; k < 2; k++) {
    roll_loop(&p, plant_taus[k], d, 0.0, ticks, log);
    double pd_ss = d / ((double)p.J[0] * (double)p.kp[0]);
    ck_assert(pd_ss > 0.3);
    double late = 0.0;
    for (int n = ticks - 500; n < ticks; n++) {
      late = fmax(late, fabs(log[n]));
    }
    ck_assert_msg(late < 1e-3, "tau %g: residual error %g rad", plant_taus[k], late);
  }
  free(log);
}
END_TEST

START_TEST(test_bad_input_holds_and_counts)
{
  struct baseline_indi_config p;
  baseline_indi_config_default(&p);
  struct baseline_indi indi;
  ck_assert_int_eq(baseline_indi_init(&indi, &p), BASELINE_INDI_OK);
  const float att[3] = { 0.1f, 0.0f, 0.0f };
  float u[3], u_nan[3];
  ck_assert(baseline_indi_step(&indi, att, Z3, Z3, Z3, Z3, NULL, u));
  const float bad_rates[3] = { NAN, 0.0f, 0.0f };
  ck_assert(!baseline_indi_step(&indi, att, bad_rates, Z3, Z3, Z3, NULL, u_nan));
  ck_assert_uint_eq(indi.bad_input_count, 1);
  for (int i = 0; i < 3; i++) {
    ck_assert(u_nan[i] == u[i]);
  }
  const float bad_att[3] = { 0.0f, 1.6f, 0.0f }; /* beyond the Euler singularity guard */
  ck_assert(!baseline_indi_step(&indi, bad_att, Z3, Z3, Z3, Z3, NULL, u_nan));
  const float bad_u[3] = { INFINITY, 0.0f, 0.0f };
  ck_assert(!baseline_indi_step(&indi, att, Z3, Z3, Z3, Z3, bad_u, u_nan));
  ck_assert_uint_eq(indi.bad_input_count, 3);
  /* Random bounded garbage: always finite, always within u_max. */
  srand(7);
  for (int n = 0; n < 20000; n++) {
    float a[3], r[3], s[3];
    for (int i = 0; i < 3; i++) {
      a[i] = ((float)rand() / (float)RAND_MAX - 0.5f) * 3.0f;
      r[i] = ((float)rand() / (float)RAND_MAX - 0.5f) * 190.0f;
      s[i] = ((float)rand() / (float)RAND_MAX - 0.5f) * 6.0f;
    }
    baseline_indi_step(&indi, a, r, s, Z3, Z3, NULL, u);
    for (int i = 0; i < 3; i++) {
      ck_assert(isfinite(u[i]) && fabsf(u[i]) <= p.u_max[i]);
    }
  }
}
END_TEST

START_TEST(test_params_refused)
{
  struct baseline_indi_config p;
  struct baseline_indi indi;
  baseline_indi_config_default(&p);
  p.J[1] = 0.0f;
  ck_assert_int_eq(baseline_indi_init(&indi, &p), BASELINE_INDI_ERR_J);
  baseline_indi_config_default(&p);
  p.kd[2] = -1.0f;
  ck_assert_int_eq(baseline_indi_init(&indi, &p), BASELINE_INDI_ERR_GAIN);
  baseline_indi_config_default(&p);
  p.filt_zeta[2] = NAN;
  ck_assert_int_eq(baseline_indi_init(&indi, &p), BASELINE_INDI_ERR_FILTER);
  baseline_indi_config_default(&p);
  p.filt_wn[1] = 0.0f;
  ck_assert_int_eq(baseline_indi_init(&indi, &p), BASELINE_INDI_ERR_FILTER);
  baseline_indi_config_default(&p);
  p.act_tau[1] = -0.1f;
  ck_assert_int_eq(baseline_indi_init(&indi, &p), BASELINE_INDI_ERR_ACT);
  baseline_indi_config_default(&p);
  p.rate_lp_tau[2] = -1e-3f;
  ck_assert_int_eq(baseline_indi_init(&indi, &p), BASELINE_INDI_ERR_RATE_LP);
  ck_assert_str_ne(baseline_indi_err_str(BASELINE_INDI_ERR_RATE_LP), "unknown INDI error");
  baseline_indi_config_default(&p);
  p.dt = 0.0f;
  ck_assert_int_eq(baseline_indi_init(&indi, &p), BASELINE_INDI_ERR_DT);
  baseline_indi_config_default(&p);
  p.u_max[0] = INFINITY;
  ck_assert_int_eq(baseline_indi_init(&indi, &p), BASELINE_INDI_ERR_U_MAX);
  ck_assert_int_eq(baseline_indi_init(NULL, &p), BASELINE_INDI_ERR_NULL);
  ck_assert_str_ne(baseline_indi_err_str(BASELINE_INDI_ERR_U_MAX), "");
}
END_TEST

/*
 * Issue 23: per-axis filter. The ZOH discretisation of the filter has the
 * discrete poles z = exp(s dt) of the continuous ones s = wn (-zeta +- sqrt(
 * zeta^2 - 1)): trace(fa) = z1 + z2, det(fa) = z1 z2 = exp(-2 zeta wn dt),
 * and unit DC gain, fb = (I - fa) [1; 0]. Checked per axis for an
 * underdamped, a Butterworth and an overdamped filter.
 */
START_TEST(test_filter_poles_per_axis)
{
  struct baseline_indi_config p;
  baseline_indi_config_default(&p);
  const double hz[3] = { 8.0, 20.0, 3.0 }, zeta[3] = { 0.3, 0.70710678, 1.5 };
  for (int i = 0; i < 3; i++) {
    p.filt_wn[i] = (float)(2.0 * TEST_PI * hz[i]);
    p.filt_zeta[i] = (float)zeta[i];
  }
  struct baseline_indi indi;
  ck_assert_int_eq(baseline_indi_init(&indi, &p), BASELINE_INDI_OK);
  const double dt = (double)p.dt;
  for (int i = 0; i < 3; i++) {
    const double wn = (double)p.filt_wn[i], z = (double)p.filt_zeta[i];
    const double decay = exp(-z * wn * dt);
    const double trace = (z < 1.0) ? 2.0 * decay * cos(wn * sqrt(1.0 - z * z) * dt)
                                   : 2.0 * decay * cosh(wn * sqrt(z * z - 1.0) * dt);
    const float (*fa)[2] = indi.fa[i];
    const double tr = (double)fa[0][0] + (double)fa[1][1];
    const double det = (double)fa[0][0] * (double)fa[1][1] - (double)fa[0][1] * (double)fa[1][0];
    ck_assert_msg(fabs(tr - trace) < 2e-6, "axis %d: trace %.9g vs %.9g", i, tr, trace);
    ck_assert_msg(fabs(det - decay * decay) < 2e-6, "axis %d: det %.9g vs %.9g", i, det, decay * decay);
    ck_assert_msg(fabs((double)indi.fb[i][0] - (1.0 - (double)fa[0][0])) < 1e-6, "axis %d: DC gain", i);
    ck_assert_msg(fabs((double)indi.fb[i][1] + (double)fa[1][0]) < 1e-4 * fabs((double)fa[1][0]), "axis %d", i);
  }
  /* The axes are independent: the same cutoff on two axes gives the same coefficients. */
  p.filt_wn[2] = p.filt_wn[0];
  p.filt_zeta[2] = p.filt_zeta[0];
  ck_assert_int_eq(baseline_indi_init(&indi, &p), BASELINE_INDI_OK);
  ck_assert(memcmp(indi.fa[2], indi.fa[0], sizeof indi.fa[0]) == 0);
  ck_assert(memcmp(indi.fb[2], indi.fb[0], sizeof indi.fb[0]) == 0);
}
END_TEST

/* Per-axis actuator model: act_k = 1 - exp(-dt / act_tau), 1 without lag. */
START_TEST(test_act_per_axis)
{
  struct baseline_indi_config p;
  baseline_indi_config_default(&p);
  p.act_tau[0] = 0.02f;
  p.act_tau[1] = 0.04f;
  p.act_tau[2] = 0.0f;
  struct baseline_indi indi;
  ck_assert_int_eq(baseline_indi_init(&indi, &p), BASELINE_INDI_OK);
  ck_assert(fabs((double)indi.act_k[0] - (1.0 - exp(-0.002 / 0.02))) < 1e-7);
  ck_assert(fabs((double)indi.act_k[1] - (1.0 - exp(-0.002 / 0.04))) < 1e-7);
  ck_assert(indi.act_k[2] == 1.0f);
}
END_TEST

/*
 * Rate low-pass (Paparazzi's first-order Tustin filter): with K = 2 tau / dt
 * and a step of the rate from 0 to 1 at tick 1 (the filter starts at the
 * first sample, 0), y_n = 1 - K/(K + 1) a^(n-1), a = (K - 1)/(K + 1).
 * Off (tau = 0) the PD sees the measured rate itself.
 */
START_TEST(test_rate_lowpass_closed_form)
{
  struct baseline_indi_config p;
  baseline_indi_config_default(&p);
  const double tau = 1.0 / (2.0 * TEST_PI * 20.0);
  p.rate_lp_tau[0] = (float)tau;
  struct baseline_indi indi;
  ck_assert_int_eq(baseline_indi_init(&indi, &p), BASELINE_INDI_OK);
  const double K = (double)indi.rate_lp_K[0];
  ck_assert(fabs(K - 2.0 * tau / 0.002) < 1e-5 * K);
  float u[3];
  const float r1[3] = { 1.0f, 1.0f, 1.0f };
  ck_assert(baseline_indi_step(&indi, Z3, Z3, Z3, Z3, Z3, Z3, u));
  const double a = (K - 1.0) / (K + 1.0);
  for (int n = 1; n <= 100; n++) {
    ck_assert(baseline_indi_step(&indi, Z3, r1, Z3, Z3, Z3, Z3, u));
    const double ref = 1.0 - K / (K + 1.0) * pow(a, n - 1);
    ck_assert_msg(fabs((double)indi.rate_lp_y[0] - ref) < 1e-6, "n %d: %.9g vs %.9g", n,
                  (double)indi.rate_lp_y[0], ref);
  }
  /* Axes without the filter keep no state. */
  ck_assert(indi.rate_lp_K[1] == 0.0f && indi.rate_lp_y[1] == 0.0f);
}
END_TEST

static Suite *indi_suite(void)
{
  Suite *s = suite_create("baseline_indi");
  TCase *tc = tcase_create("indi");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_filter_matches_closed_form);
  tcase_add_test(tc, test_increment_formula);
  tcase_add_test(tc, test_closed_loop_matches_pd_closed_form);
  tcase_add_test(tc, test_rejects_unknown_torque);
  tcase_add_test(tc, test_bad_input_holds_and_counts);
  tcase_add_test(tc, test_params_refused);
  tcase_add_test(tc, test_filter_poles_per_axis);
  tcase_add_test(tc, test_act_per_axis);
  tcase_add_test(tc, test_rate_lowpass_closed_form);
  suite_add_tcase(s, tc);
  return s;
}

int main(void)
{
  return test_run_suite(indi_suite());
}
