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
 * @file tests/sitl/test_controller_registry.c
 * @brief The registry of SITL controllers (sitl_controller.h, sitl_controllers.def):
 *        one row per law and baseline, names resolving both ways, each core
 *        row flying its own core law, and INDI's actuator model fed only by
 *        the feedback op.
 */

#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sitl_controller.h"
#include "sitl_scenario.h"
#include "test_main.h"

/* The run.law values of docs/SITL.md, spelled out independently of sitl_controllers.def. */
static const struct {
  enum sitl_law law;
  const char *name;
  int core;           ///< enum smc_law flown, -1 for a baseline
} expected[] = {
  { SITL_LAW_SMC, "smc", SMC_LAW_SMC },
  { SITL_LAW_NTSMC, "ntsmc", SMC_LAW_NTSMC },
  { SITL_LAW_SVNTSMC, "svntsmc", SMC_LAW_SVNTSMC },
  { SITL_LAW_SVNTSMC_FA, "svntsmc_fa", SMC_LAW_SVNTSMC_FA },
  { SITL_LAW_NTSMC_DOB, "ntsmc_dob", SMC_LAW_NTSMC_DOB },
  { SITL_LAW_SVNTSMC_DOB, "svntsmc_dob", SMC_LAW_SVNTSMC_DOB },
  { SITL_LAW_SMC_DOB, "smc_dob", SMC_LAW_SMC_DOB },
  { SITL_LAW_PID, "pid", -1 },
  { SITL_LAW_INDI, "indi", -1 },
  { SITL_LAW_ISMC, "ismc", SMC_LAW_ISMC },
  { SITL_LAW_INTSMC, "intsmc", SMC_LAW_INTSMC },
};
#define N_EXPECTED (sizeof expected / sizeof expected[0])
#define TICKS 200

START_TEST(t_one_row_per_law)
{
  ck_assert_int_eq(SITL_LAW_COUNT, N_EXPECTED);
  ck_assert_uint_eq(sitl_controller_count(), N_EXPECTED);
  for (size_t k = 0; k < N_EXPECTED; k++) {
    const struct sitl_controller *row = sitl_controller_at((size_t)expected[k].law);
    ck_assert_ptr_nonnull(row);
    ck_assert_int_eq(row->law, expected[k].law);
    ck_assert_str_eq(row->name, expected[k].name);
    ck_assert_ptr_nonnull(row->ops);
    ck_assert_ptr_nonnull(row->ops->create);
    ck_assert_ptr_nonnull(row->ops->enter);
    ck_assert_ptr_nonnull(row->ops->step);
    ck_assert_ptr_nonnull(row->ops->destroy);
    for (size_t j = 0; j < k; j++) {
      const struct sitl_controller *other = sitl_controller_at((size_t)expected[j].law);
      CK_REQUIRE(other->ops != row->ops, "%s and %s share ops", row->name, other->name);
      CK_REQUIRE(strcmp(other->name, row->name) != 0, "name %s twice", row->name);
    }
  }
  ck_assert_ptr_null(sitl_controller_at(N_EXPECTED));
}
END_TEST

START_TEST(t_names_resolve_both_ways)
{
  for (size_t k = 0; k < N_EXPECTED; k++) {
    enum sitl_law law = SITL_LAW_COUNT;
    ck_assert(sitl_law_find(expected[k].name, &law));
    ck_assert_int_eq(law, expected[k].law);
    ck_assert_str_eq(sitl_law_name(law), expected[k].name);
    const struct sitl_controller *row = sitl_controller_find(expected[k].name);
    ck_assert_ptr_eq(row, sitl_controller_at((size_t)expected[k].law));
    ck_assert_ptr_eq(sitl_controller_find(sitl_law_name(row->law)), row);
  }
  const char *bad[] = { "", "SMC", "smc ", " smc", "ntsmc_", "pi", "svntsmc_fa2", "?" };
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
    enum sitl_law law = SITL_LAW_INDI;
    CK_REQUIRE(sitl_controller_find(bad[k]) == NULL, "'%s' found", bad[k]);
    CK_REQUIRE(!sitl_law_find(bad[k], &law) && law == SITL_LAW_INDI, "'%s' resolved", bad[k]);
  }
  ck_assert_ptr_null(sitl_controller_find(NULL));
  ck_assert(!sitl_law_find(NULL, NULL));
  ck_assert_str_eq(sitl_law_name(SITL_LAW_COUNT), "?");
}
END_TEST

START_TEST(t_names_list)
{
  char buf[256], small[12];
  sitl_controller_names(buf, sizeof buf);
  ck_assert_str_eq(buf, "smc, ntsmc, svntsmc, svntsmc_fa, ntsmc_dob, svntsmc_dob, smc_dob, pid, indi, ismc, intsmc");
  /* Too small: the list's beginning, terminated. */
  memset(small, 'x', sizeof small);
  sitl_controller_names(small, sizeof small);
  ck_assert_uint_eq(strlen(small), sizeof small - 1);
  ck_assert(strncmp(small, buf, sizeof small - 1) == 0);
}
END_TEST

/* Tick n's input: a decaying roll/pitch/yaw error with a moving setpoint. */
static void input_at(int n, struct smc_input *in)
{
  const float t = 0.002f * (float)n;
  memset(in, 0, sizeof *in);
  for (int i = 0; i < 3; i++) {
    in->att[i] = (0.05f + 0.02f * (float)i) * expf(-t);
    in->rates[i] = -(0.05f + 0.02f * (float)i) * expf(-t);
    in->sp[i] = 0.1f * sinf(3.0f * t + (float)i);
    in->sp_dot[i] = 0.3f * cosf(3.0f * t + (float)i);
    in->sp_ddot[i] = -0.9f * sinf(3.0f * t + (float)i);
  }
  in->omr = 0.0f;
}

/* TICKS ticks of a row, fed back 80 % of its command (a saturating mixer); u per tick. */
static void fly_row(const struct sitl_controller *row, const struct sitl_scenario *sc, float u[TICKS][3])
{
  char err[256];
  struct smc_config core; /* as sitl_setup_build converts it, once */
  sitl_scenario_smc_config(sc, SMC_LAW_NTSMC, &core);
  void *c = row->ops->create(sc, &core, err, sizeof err);
  CK_REQUIRE(c != NULL, "%s: %s", row->name, err);
  row->ops->enter(c);
  for (int n = 0; n < TICKS; n++) {
    struct smc_input in;
    struct sitl_ctrl_out out;
    input_at(n, &in);
    row->ops->step(c, &in, &out);
    const float real[3] = { 0.8f * out.u[0], 0.8f * out.u[1], 0.8f * out.u[2] };
    if (row->ops->feedback != NULL) {
      row->ops->feedback(c, real);
    }
    memcpy(u[n], out.u, sizeof u[n]);
  }
  row->ops->destroy(c);
}

/* The same TICKS ticks through the core directly, configured for law. */
static void fly_core(enum smc_law law, const struct sitl_scenario *sc, float u[TICKS][3])
{
  struct smc_config cfg;
  struct smc_ctrl core;
  sitl_scenario_smc_config(sc, law, &cfg);
  ck_assert_int_eq(smc_init(&core, &cfg), SMC_OK);
  smc_enter(&core);
  for (int n = 0; n < TICKS; n++) {
    struct smc_input in;
    struct smc_output out;
    input_at(n, &in);
    smc_step(&core, &in, &out);
    const float real[3] = { 0.8f * out.u[0], 0.8f * out.u[1], 0.8f * out.u[2] };
    (void)smc_feedback(&core, real);
    memcpy(u[n], out.u, sizeof u[n]);
  }
}

START_TEST(t_core_rows_fly_their_law)
{
  static float got[N_EXPECTED][TICKS][3], ref[TICKS][3];
  struct sitl_scenario sc;
  sitl_scenario_defaults(&sc);
  sitl_scenario_resolve(&sc);
  for (size_t k = 0; k < N_EXPECTED; k++) {
    if (expected[k].core < 0) {
      continue; /* a baseline */
    }
    const struct sitl_controller *row = sitl_controller_at((size_t)expected[k].law);
    fly_row(row, &sc, got[k]);
    fly_core((enum smc_law)expected[k].core, &sc, ref);
    CK_REQUIRE(memcmp(got[k], ref, sizeof ref) == 0, "%s: not the core's law %d", row->name, expected[k].core);
  }
  /* The input tells the laws apart, so a row wired to another law would fail above. */
  for (size_t k = 0; k < N_EXPECTED; k++) {
    for (size_t j = 0; j < k; j++) {
      if (expected[k].core < 0 || expected[j].core < 0) {
        continue;
      }
      CK_REQUIRE(memcmp(got[k], got[j], sizeof got[k]) != 0, "%s and %s fly the same torques",
                 expected[k].name, expected[j].name);
    }
  }
}
END_TEST

/* Two INDI ticks: the second's torque after feeding back real (NULL: nothing). */
static void indi_second_tick(const float *real, float u[3])
{
  char err[256];
  struct sitl_scenario sc;
  sitl_scenario_defaults(&sc);
  sitl_scenario_resolve(&sc);
  const struct sitl_controller *row = sitl_controller_find("indi");
  ck_assert_ptr_nonnull(row->ops->feedback);
  struct smc_config core; /* as sitl_setup_build converts it, once */
  sitl_scenario_smc_config(&sc, SMC_LAW_NTSMC, &core);
  void *c = row->ops->create(&sc, &core, err, sizeof err);
  CK_REQUIRE(c != NULL, "indi: %s", err);
  row->ops->enter(c);
  struct smc_input in;
  struct sitl_ctrl_out out;
  input_at(0, &in);
  row->ops->step(c, &in, &out);
  if (real != NULL) {
    row->ops->feedback(c, real);
  }
  input_at(1, &in);
  row->ops->step(c, &in, &out);
  memcpy(u, out.u, 3 * sizeof u[0]);
  row->ops->destroy(c);
}

START_TEST(t_indi_uses_the_realised_torques)
{
  const float r1[3] = { 0.01f, -0.02f, 0.005f }, r2[3] = { 0.02f, -0.02f, 0.005f };
  const float zero[3] = { 0.0f, 0.0f, 0.0f }, nan3[3] = { NAN, NAN, NAN };
  float a[3], b[3], c[3], d[3], e[3];
  indi_second_tick(r1, a);
  indi_second_tick(r2, b);
  indi_second_tick(r1, c);
  indi_second_tick(zero, d);
  indi_second_tick(nan3, e);
  ck_assert(memcmp(a, c, sizeof a) == 0);   /* deterministic */
  ck_assert(a[0] != b[0]);                  /* roll's realised torque moved roll's command */
  ck_assert(a[1] == b[1] && a[2] == b[2]);  /* and nothing else (diagonal G) */
  ck_assert(memcmp(d, e, sizeof d) == 0);   /* a non-finite report counts as nothing realised */
  for (int i = 0; i < 3; i++) {
    CK_FINITE(a[i]);
    CK_FINITE(e[i]);
  }
}
END_TEST

int main(void)
{
  Suite *s = suite_create("controller_registry");
  TCase *tc = tcase_create("all");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, t_one_row_per_law);
  tcase_add_test(tc, t_names_resolve_both_ways);
  tcase_add_test(tc, t_names_list);
  tcase_add_test(tc, t_core_rows_fly_their_law);
  tcase_add_test(tc, t_indi_uses_the_realised_torques);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
