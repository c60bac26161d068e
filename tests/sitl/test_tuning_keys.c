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
 * @file tests/sitl/test_tuning_keys.c
 * @brief Keys the tuner needs (docs/TUNING.md): per-axis baseline gains
 *        (pid.p1_phi ..., indi.kp_phi ...) and law-scoped [law.NAME]
 *        sections (sitl_law_sections.h).
 *
 * The baselines' per-axis gains are checked on the first control tick from
 * rest, where both have a closed form: the PID gives u = J' (a2 e + a3 e dt)
 * (a2, a3 the pole polynomial's coefficients, J' = Jxx + m c^2 the nominal
 * inertia about the pivot), and the INDI's first increment from rest is
 * u = J' kp e (no filtered acceleration, no previous torque).
 */

#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"

#include "sitl_controller.h"
#include "sitl_law_sections.h"
#include "sitl_scenario.h"
#include "sitl_sim.h"
#include "sitl_config.h"
#include "baseline_pid.h"

#define E0F 0.1f          /* rad: the same error on every axis */
#define E0 ((double)E0F)

static void scen(struct sitl_scenario *sc, const char *text)
{
  char err[512];
  sitl_scenario_defaults(sc);
  ck_assert_msg(sitl_scenario_load_string(sc, text, err, sizeof err) == 0, "load: %s", err);
  sitl_scenario_resolve(sc);
}

/* First tick of law on the scenario: error E0 on every axis, at rest. */
static void first_tick(const struct sitl_scenario *sc, const char *law, double u[3])
{
  char err[512];
  const struct sitl_controller *row = sitl_controller_find(law);
  ck_assert_ptr_nonnull(row);
  const struct sitl_controller_ops *ops = row->ops;
  struct smc_config core; /* as sitl_setup_build converts it, once */
  sitl_scenario_smc_config(sc, SMC_LAW_NTSMC, &core);
  void *c = ops->create(sc, &core, err, sizeof err);
  ck_assert_msg(c != NULL, "%s: %s", law, err);
  ops->enter(c);
  struct smc_input in;
  memset(&in, 0, sizeof in);
  for (int i = 0; i < 3; i++) {
    in.sp[i] = E0F;
  }
  struct sitl_ctrl_out out;
  memset(&out, 0, sizeof out);
  ops->step(c, &in, &out);
  for (int i = 0; i < 3; i++) {
    u[i] = (double)out.u[i];
  }
  ops->destroy(c);
}

/* J' of axis i of the scenario's nominal model. */
static double jprime(const struct sitl_scenario *sc, int i)
{
  const double mc2 = sc->ctrl.m * sc->ctrl.c * sc->ctrl.c;
  return (i == 0) ? sc->ctrl.Jxx + mc2 : (i == 1) ? sc->ctrl.Jyy + mc2 : sc->ctrl.Jzz;
}

static double pid_closed_form(double J, double p1, double p2, double p3)
{
  const double a2 = p1 * p2 + p1 * p3 + p2 * p3, a3 = p1 * p2 * p3;
  return J * (a2 * E0 + a3 * E0 * SITL_DT);
}

START_TEST(t_pid_per_axis)
{
  struct sitl_scenario sc;
  double u0[3], u1[3], u2[3];
  scen(&sc, "");
  first_tick(&sc, "pid", u0);
  for (int i = 0; i < 3; i++) {
    const double ref = pid_closed_form(jprime(&sc, i), 5, 6, 5);
    ck_assert_msg(fabs(u0[i] - ref) <= 1e-5 * fabs(ref), "axis %d: %g vs %g", i, u0[i], ref);
  }
  /* Roll's poles changed alone: roll follows the closed form, pitch and yaw
   * are bit-identical to the defaults. */
  scen(&sc, "[pid]\np1_phi = 9\np3_phi = 2\np2_psi = 7\n");
  first_tick(&sc, "pid", u1);
  const double r0 = pid_closed_form(jprime(&sc, 0), 9, 6, 2);
  ck_assert_msg(fabs(u1[0] - r0) <= 1e-5 * fabs(r0), "roll %g vs %g", u1[0], r0);
  ck_assert(u1[1] == u0[1]);
  const double r2 = pid_closed_form(jprime(&sc, 2), 5, 7, 5);
  ck_assert_msg(fabs(u1[2] - r2) <= 1e-5 * fabs(r2), "yaw %g vs %g", u1[2], r2);
  /* An override equal to the all-axes key is the all-axes key, bit for bit. */
  scen(&sc, "[pid]\np1 = 9\np1_phi = 9\np1_theta = 9\np1_psi = 9\n");
  first_tick(&sc, "pid", u2);
  scen(&sc, "[pid]\np1 = 9\n");
  first_tick(&sc, "pid", u1);
  for (int i = 0; i < 3; i++) {
    ck_assert(u1[i] == u2[i]);
  }
}
END_TEST

START_TEST(t_indi_per_axis)
{
  struct sitl_scenario sc;
  double u0[3], u1[3];
  scen(&sc, "");
  first_tick(&sc, "indi", u0);
  for (int i = 0; i < 3; i++) {
    const double ref = jprime(&sc, i) * 30.0 * E0;
    ck_assert_msg(fabs(u0[i] - ref) <= 1e-5 * fabs(ref), "axis %d: %g vs %g", i, u0[i], ref);
  }
  scen(&sc, "[indi]\nkp_theta = 80\nkd_theta = 3\n");
  first_tick(&sc, "indi", u1);
  const double ref = jprime(&sc, 1) * 80.0 * E0;
  ck_assert_msg(fabs(u1[1] - ref) <= 1e-5 * fabs(ref), "pitch %g vs %g", u1[1], ref);
  ck_assert(u1[0] == u0[0] && u1[2] == u0[2]);
}
END_TEST

START_TEST(t_per_axis_refused)
{
  struct sitl_scenario sc;
  char err[512];
  sitl_scenario_defaults(&sc);
  ck_assert(sitl_scenario_load_string(&sc, "[pid]\np1_phi = -1\n", err, sizeof err) != 0);
  ck_assert_msg(strstr(err, "pid.p1_phi") != NULL && strstr(err, "-1") != NULL, "%s", err);
  ck_assert(sitl_scenario_load_string(&sc, "[indi]\nkd_psi = nan\n", err, sizeof err) != 0);
  ck_assert_msg(strstr(err, "indi.kd_psi") != NULL, "%s", err);
}
END_TEST

/* Metrics of a 2 s paper-scenario run of law (ideal sensors, no wind). */
static struct sitl_metrics run2s(const char *text, const char *law)
{
  struct sitl_scenario sc;
  char err[512];
  sitl_scenario_defaults(&sc);
  ck_assert_msg(sitl_scenario_load_string(&sc, text, err, sizeof err) == 0, "load: %s", err);
  snprintf(sc.run.law, sizeof sc.run.law, "%s", law);
  sc.run.duration = 2.0;
  sc.ref[0].kind = SITL_REF_STEP;
  sc.ref[0].amp_deg = 10.0;
  struct sitl_metrics m;
  ck_assert_msg(sitl_run_ex(&sc, NULL, &m, err, sizeof err) == SITL_RUN_OK, "%s: %s", law, err);
  return m;
}

START_TEST(t_law_sections)
{
  /* [law.smc] changes SMC only; the same keys at top level change SMC the same way. */
  const char *scoped = "[ctrl]\nmu = 6\n[law.smc]\nctrl.mu_phi = 14\nctrl.lambda = 3\n[law.pid]\npid.p1 = 8\n";
  struct sitl_metrics a = run2s(scoped, "smc");
  struct sitl_metrics b = run2s("[ctrl]\nmu_phi = 14\nlambda = 3\n", "smc");
  struct sitl_metrics d = run2s("", "smc");
  ck_assert(a.axis[0].rms_err_deg == b.axis[0].rms_err_deg && a.control_effort == b.control_effort);
  ck_assert(a.axis[0].rms_err_deg != d.axis[0].rms_err_deg);
  /* NTSMC sees none of it. */
  struct sitl_metrics n1 = run2s(scoped, "ntsmc"), n0 = run2s("", "ntsmc");
  ck_assert(n1.axis[0].rms_err_deg == n0.axis[0].rms_err_deg && n1.control_effort == n0.control_effort);
  struct sitl_metrics p1 = run2s(scoped, "pid"), p0 = run2s("[pid]\np1 = 8\n", "pid");
  ck_assert(p1.axis[0].rms_err_deg == p0.axis[0].rms_err_deg);
  /* A law section wins over a later top-level key (it is applied last). */
  struct sitl_metrics w = run2s("[law.smc]\nctrl.mu_phi = 14\nctrl.lambda = 3\n[ctrl]\nmu_phi = 2\n", "smc");
  ck_assert(w.axis[0].rms_err_deg == b.axis[0].rms_err_deg);
}
END_TEST

START_TEST(t_law_sections_refused)
{
  struct sitl_scenario sc;
  char err[512];
  const char *bad[][3] = {
    { "[law.nosuch]\nctrl.mu = 3\n", "law.nosuch", "unknown law" },
    { "[law.smc]\nmu = 3\n", "law.smc", "SECTION.KEY" },
    { "[law.smc]\nplant.c = 0.01\n", "plant.c", "shared by every law" },
    { "[law.ntsmc]\nmc.c_spread = 0\n", "mc.c_spread", "shared" },
    { "[law.smc]\nident.amp = 0.05\n", "ident.amp", "shared by every law" },
    { "[law.ntsmc]\nctrl.mu_phi = x\n", "ctrl.mu_phi", "'x'" },
    { "[law.ntsmc]\nctrl.nokey = 1\n", "ctrl.nokey", "unknown key" },
    { "[law.pid]\npid.p1_phi = -2\n", "pid.p1_phi", "out of range" },
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    sitl_scenario_defaults(&sc);
    ck_assert_msg(sitl_scenario_load_string(&sc, bad[i][0], err, sizeof err) != 0, "accepted %s", bad[i][0]);
    ck_assert_msg(strstr(err, "<string>:2:") != NULL, "%s", err);
    ck_assert_msg(strstr(err, bad[i][1]) != NULL && strstr(err, bad[i][2]) != NULL, "%s", err);
  }
}
END_TEST

START_TEST(t_law_sections_roundtrip)
{
  struct sitl_scenario a, b;
  char err[512];
  char *s1 = NULL, *s2 = NULL;
  size_t n1 = 0, n2 = 0;
  sitl_scenario_defaults(&a);
  ck_assert(sitl_scenario_load_string(&a, "[law.ntsmc]\nctrl.mu_phi = 12.5\n[law.indi]\nindi.kp = 40\n"
                                          "[law.ntsmc]\nctrl.xi = 0.3\n", err, sizeof err) == 0);
  ck_assert_uint_eq(a.law_sets.n, 3);
  FILE *fp = open_memstream(&s1, &n1);
  sitl_scenario_write_ini(&a, fp);
  fclose(fp);
  ck_assert_msg(strstr(s1, "[law.ntsmc]\nctrl.mu_phi = 12.5\nctrl.xi = 0.3\n") != NULL, "%s", s1);
  sitl_scenario_defaults(&b);
  ck_assert_msg(sitl_scenario_load_string(&b, s1, err, sizeof err) == 0, "%s", err);
  fp = open_memstream(&s2, &n2);
  sitl_scenario_write_ini(&b, fp);
  fclose(fp);
  ck_assert_str_eq(s1, s2);
  free(s1);
  free(s2);
}
END_TEST

/* NT ticks of law on the scenario with a moving input (attitude, rates and
 * setpoint all change, so every gain and filter acts); torques in u[NT][3]. */
#define NT 300
static void run_ticks(const struct sitl_scenario *sc, const char *law, float u[NT][3])
{
  char err[512];
  const struct sitl_controller_ops *ops = sitl_controller_find(law)->ops;
  struct smc_config core; /* as sitl_setup_build converts it, once */
  sitl_scenario_smc_config(sc, SMC_LAW_NTSMC, &core);
  void *c = ops->create(sc, &core, err, sizeof err);
  ck_assert_msg(c != NULL, "%s: %s", law, err);
  ops->enter(c);
  for (int n = 0; n < NT; n++) {
    struct smc_input in;
    memset(&in, 0, sizeof in);
    const float t = (float)n * 0.002f;
    for (int i = 0; i < 3; i++) {
      in.att[i] = 0.05f * sinf(3.0f * t + (float)i);
      in.rates[i] = 0.15f * cosf(3.0f * t + (float)i) + 0.01f * sinf(90.0f * t);
      in.sp[i] = E0F;
    }
    struct sitl_ctrl_out out;
    memset(&out, 0, sizeof out);
    ops->step(c, &in, &out);
    if (ops->feedback != NULL) {
      ops->feedback(c, out.u);
    }
    memcpy(u[n], out.u, sizeof u[n]);
  }
  ops->destroy(c);
}

/* Axis a of two runs: identical bit for bit (1) or not (0) on every tick. */
static int same_axis(float a[NT][3], float b[NT][3], int axis)
{
  for (int n = 0; n < NT; n++) {
    if (memcmp(&a[n][axis], &b[n][axis], sizeof(float)) != 0) {
      return 0;
    }
  }
  return 1;
}

/* Issue 23: a PID given explicit gains equal to the placed ones is the
 * placed PID, bit for bit; an explicit gain acts alone on its axis. */
START_TEST(t_pid_free_gains)
{
  static float u0[NT][3], u1[NT][3];
  struct sitl_scenario sc;
  scen(&sc, "");
  run_ticks(&sc, "pid", u0);
  struct smc_config cfg;
  sitl_scenario_smc_config(&sc, SMC_LAW_SMC, &cfg);
  struct baseline_pid_gains g;
  baseline_pid_gains_place(&cfg.model, 5.0f, 6.0f, 5.0f, 0.4f, 1.0f, &g);
  char text[2048];
  int k = snprintf(text, sizeof text, "[pid]\n");
  const char *ax[3] = { "phi", "theta", "psi" };
  for (int i = 0; i < 3; i++) {
    k += snprintf(text + k, sizeof text - (size_t)k, "kp_%s = %.9g\nki_%s = %.9g\nkd_%s = %.9g\nkff_%s = %.9g\n",
                  ax[i], (double)g.kp[i], ax[i], (double)g.ki[i], ax[i], (double)g.kd[i], ax[i], (double)g.kff[i]);
  }
  scen(&sc, text);
  run_ticks(&sc, "pid", u1);
  for (int i = 0; i < 3; i++) {
    ck_assert_msg(same_axis(u0, u1, i), "axis %d differs", i);
  }
  /* Free roll gains, an underdamped pair no real-pole placement reaches:
   * first tick from rest u = kp e exactly (no rate, integral e dt ki = 0). */
  double u[3];
  scen(&sc, "[pid]\nkp_phi = 0.5\nkd_phi = 0.004\nki_phi = 0\n");
  first_tick(&sc, "pid", u);
  ck_assert(u[0] == (double)(0.5f * E0F));
  run_ticks(&sc, "pid", u1);
  ck_assert(!same_axis(u0, u1, 0) && same_axis(u0, u1, 1) && same_axis(u0, u1, 2));
  /* pid.kd for every axis changes every axis. */
  scen(&sc, "[pid]\nkd = 0.01\n");
  run_ticks(&sc, "pid", u1);
  ck_assert(!same_axis(u0, u1, 0) && !same_axis(u0, u1, 1) && !same_axis(u0, u1, 2));
}
END_TEST

/* Issue 23: G1 scale 2 halves the INDI increment (first tick from rest:
 * u = (J'/G1) kp e, exactly half in floating point); per-axis filter,
 * actuator and rate low-pass keys act on their axis only; keys equal to
 * the defaults are the defaults bit for bit. */
START_TEST(t_indi_freedom)
{
  static float u0[NT][3], u1[NT][3];
  struct sitl_scenario sc;
  double a[3], b[3];
  scen(&sc, "[plant]\nmotor_tau = 0.02\n");
  first_tick(&sc, "indi", a);
  run_ticks(&sc, "indi", u0);
  scen(&sc, "[plant]\nmotor_tau = 0.02\n[indi]\ng1_scale = 2\n");
  first_tick(&sc, "indi", b);
  for (int i = 0; i < 3; i++) {
    ck_assert_msg(b[i] == 0.5 * a[i], "axis %d: %.9g vs %.9g", i, b[i], a[i]);
  }
  scen(&sc, "[plant]\nmotor_tau = 0.02\n[indi]\ng1_scale_theta = 4\n");
  first_tick(&sc, "indi", b);
  ck_assert(b[0] == a[0] && b[1] == 0.25 * a[1] && b[2] == a[2]);
  /* (The rate low-pass changes the Euler rates, which couple the axes
   * through M(x): it is checked on its own axis only.) */
  const char *one_axis[] = { "[indi]\nfilt_hz_psi = 4\n", "[indi]\nfilt_zeta_psi = 1.2\n",
                             "[indi]\nact_tau_psi = 0.05\n", "[indi]\nrate_lp_hz_psi = 15\n" };
  char text[256];
  for (size_t k = 0; k < sizeof one_axis / sizeof one_axis[0]; k++) {
    snprintf(text, sizeof text, "[plant]\nmotor_tau = 0.02\n%s", one_axis[k]);
    scen(&sc, text);
    run_ticks(&sc, "indi", u1);
    const int others = (k == 3) || (same_axis(u0, u1, 0) && same_axis(u0, u1, 1));
    ck_assert_msg(others && !same_axis(u0, u1, 2), "%s", one_axis[k]);
  }
  scen(&sc, "[plant]\nmotor_tau = 0.02\n[indi]\nfilt_hz_phi = 8\nfilt_zeta_theta = 0.70710678\nact_tau_psi = -1\n"
            "act_tau_phi = 0.02\ng1_scale_phi = 1\nrate_lp_hz = 0\n");
  run_ticks(&sc, "indi", u1);
  for (int i = 0; i < 3; i++) {
    ck_assert(same_axis(u0, u1, i));
  }
}
END_TEST

START_TEST(t_freedom_refused)
{
  struct sitl_scenario sc;
  char err[512];
  const char *bad[][2] = {
    { "[indi]\nfilt_hz_psi = 0\n", "indi.filt_hz_psi" }, { "[indi]\ng1_scale = 0\n", "indi.g1_scale" },
    { "[indi]\nrate_lp_hz_phi = 300\n", "indi.rate_lp_hz_phi" }, { "[indi]\nact_tau_theta = -2\n", "indi.act_tau_theta" },
    { "[pid]\nkp = -1\n", "pid.kp" }, { "[pid]\nkd_psi = inf\n", "pid.kd_psi" }, { "[pid]\nki_theta = x\n", "pid.ki_theta" },
  };
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
    sitl_scenario_defaults(&sc);
    ck_assert(sitl_scenario_load_string(&sc, bad[k][0], err, sizeof err) != 0);
    ck_assert_msg(strstr(err, bad[k][1]) != NULL && strstr(err, "<string>:2") != NULL, "%s", err);
  }
}
END_TEST

int main(void)
{
  Suite *s = suite_create("tuning_keys");
  TCase *tc = tcase_create("all");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, t_pid_per_axis);
  tcase_add_test(tc, t_indi_per_axis);
  tcase_add_test(tc, t_per_axis_refused);
  tcase_add_test(tc, t_law_sections);
  tcase_add_test(tc, t_law_sections_refused);
  tcase_add_test(tc, t_law_sections_roundtrip);
  tcase_add_test(tc, t_pid_free_gains);
  tcase_add_test(tc, t_indi_freedom);
  tcase_add_test(tc, t_freedom_refused);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
