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
 *        sections (sitl_law_sets.h).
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
#include "sitl_law_sets.h"
#include "sitl_scenario.h"
#include "sitl_sim.h"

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
  void *c = ops->create(sc, err, sizeof err);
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
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
