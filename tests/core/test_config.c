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
 * @file tests/core/test_config.c
 * @brief Defaults (CONTROL_SPEC section 2) and validation (section 6):
 *        every gain rule gives its own error code, an invalid set is
 *        refused whole and the previous gains, model and limits stay in
 *        force (checked on the configuration and on the behaviour).
 */

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "smc_config.h"
#include "smc_controller.h"
#include "smc_ref.h"
#include "test_main.h"

#define DEG (REF_PI / 180.0)

START_TEST(test_defaults)
{
  struct smc_config c;
  memset(&c, 0xA5, sizeof c);
  smc_config_default(&c);
  /* model: the paper's test bed (spec section 2) */
  CK_CLOSE(c.model.m, 0.42, 1e-7 * 0.42);
  CK_CLOSE(c.model.L, 0.18, 1e-7 * 0.18);
  CK_CLOSE(c.model.Jxx, 1.8e-3, 1e-7 * 1.8e-3);
  CK_CLOSE(c.model.Jyy, 1.8e-3, 1e-7 * 1.8e-3);
  CK_CLOSE(c.model.Jzz, 4.7e-3, 1e-7 * 4.7e-3);
  CK_CLOSE(c.model.Jr, 1.85e-5, 1e-7 * 1.85e-5);
  CK_CLOSE(c.model.kT, 5.7e-6, 1e-7 * 5.7e-6);
  CK_CLOSE(c.model.kM, 1.7e-7, 1e-7 * 1.7e-7);
  CK_CLOSE(c.model.c, 3e-2, 1e-7 * 3e-2);
  CK_CLOSE(c.model.g, 9.81, 1e-7 * 9.81);
  for (int i = 0; i < SMC_AXES; i++) {
    ck_assert_int_eq(c.gains.axis[i].alpha, 11);
    ck_assert_int_eq(c.gains.axis[i].beta, 13);
    ck_assert(c.gains.axis[i].xi == 0.5f);
    ck_assert(c.gains.axis[i].mu == 6.0f);
    ck_assert(c.gains.axis[i].lambda == 5.0f);
    ck_assert(c.gains.axis[i].dob_L == 30.0f);   /* docs/CONTROL.md "Disturbance-observer laws": 1/L = 33 ms */
    ck_assert(c.gains.axis[i].dob_tau == 0.02f);
    ck_assert(c.gains.axis[i].dob_max == 200.0f);
    ck_assert(c.u_max[i] == 1.0f);
  }
  ck_assert(c.gains.phi_bl == 1.0f);
  ck_assert(c.gains.tau_f == 1.0f);
  ck_assert(c.gains.f_min == 0.1f);
  ck_assert(c.gains.f_max == 10.0f);
  ck_assert_int_eq(c.law, SMC_LAW_NTSMC);
  ck_assert_int_eq(c.sw, SMC_SWITCH_TANH);
  ck_assert(c.dt == 0.002f);
  CK_CLOSE(c.arm_threshold, 1.0 * DEG, 1e-8);
  ck_assert_uint_eq(c.hold_ticks, 10);
  /* limits: the paper's asymmetric roll range, sanity bounds */
  CK_CLOSE(c.limits.phi_min, -REF_PI / 3.0, 1e-7);
  CK_CLOSE(c.limits.phi_max, 5.0 * REF_PI / 12.0, 1e-7);
  CK_CLOSE(c.limits.theta_min, -REF_PI / 3.0, 1e-7);
  CK_CLOSE(c.limits.theta_max, REF_PI / 3.0, 1e-7);
  CK_CLOSE(c.limits.angle_max, REF_PI, 1e-6);
  CK_CLOSE(c.limits.theta_state_max, 89.0 * DEG, 1e-6);
  CK_CLOSE(c.limits.heading_max, 1000.0, 1e-4);
  CK_CLOSE(c.limits.sp_angle_max, 2.0 * REF_PI, 1e-6);
  CK_CLOSE(c.limits.rate_max, 50.0, 1e-6);
  CK_CLOSE(c.limits.accel_max, 1e4, 1e-3);
  CK_CLOSE(c.limits.omr_max, 1e4, 1e-3);
  ck_assert_int_eq(smc_config_validate(&c), SMC_OK);
  ck_assert_int_eq(smc_gains_validate(&c.gains), SMC_OK);
  ck_assert_int_eq(smc_model_validate(&c.model), SMC_OK);
  ck_assert_int_eq(smc_limits_validate(&c.limits), SMC_OK);
  /* the parts agree with the whole */
  struct smc_model m;
  struct smc_gains g;
  struct smc_limits l;
  smc_model_default(&m);
  smc_gains_default(&g);
  smc_limits_default(&l);
  ck_assert(memcmp(&m, &c.model, sizeof m) == 0);
  ck_assert(memcmp(&g, &c.gains, sizeof g) == 0);
  ck_assert(memcmp(&l, &c.limits, sizeof l) == 0);
}
END_TEST

START_TEST(test_err_str)
{
  for (int e = 0; e <= SMC_ERR_COUNT; e++) {
    const char *s = smc_err_str((enum smc_err)e);
    CK_REQUIRE(s != NULL && s[0] != '\0', "no text for error %d", e);
  }
  ck_assert_ptr_nonnull(smc_err_str((enum smc_err)999));
  ck_assert_ptr_nonnull(smc_err_str((enum smc_err)-1));
  /* distinct reasons for the gain rules */
  for (int a = SMC_ERR_ALPHA; a < SMC_ERR_COUNT; a++) {
    for (int b = a + 1; b < SMC_ERR_COUNT; b++) {
      ck_assert_str_ne(smc_err_str((enum smc_err)a), smc_err_str((enum smc_err)b));
    }
  }
}
END_TEST

/* One broken rule per case; each expects its own code. */
struct gain_case {
  const char *what;
  int axis;          /* -1: global field */
  int field;         /* see apply_gain_case */
  double value;
  enum smc_err want;
};

enum { GF_ALPHA, GF_BETA, GF_XI, GF_MU, GF_LAMBDA, GF_PHI_BL, GF_TAU_F, GF_F_MIN, GF_F_MAX,
       GF_DOB_L, GF_DOB_TAU, GF_DOB_MAX };

static void apply_gain_case(struct smc_gains *g, const struct gain_case *c)
{
  int a = (c->axis < 0) ? 0 : c->axis;
  switch (c->field) {
    case GF_ALPHA: g->axis[a].alpha = (int32_t)c->value; break;
    case GF_BETA: g->axis[a].beta = (int32_t)c->value; break;
    case GF_XI: g->axis[a].xi = (float)c->value; break;
    case GF_MU: g->axis[a].mu = (float)c->value; break;
    case GF_LAMBDA: g->axis[a].lambda = (float)c->value; break;
    case GF_PHI_BL: g->phi_bl = (float)c->value; break;
    case GF_TAU_F: g->tau_f = (float)c->value; break;
    case GF_F_MIN: g->f_min = (float)c->value; break;
    case GF_F_MAX: g->f_max = (float)c->value; break;
    case GF_DOB_L: g->axis[a].dob_L = (float)c->value; break;
    case GF_DOB_TAU: g->axis[a].dob_tau = (float)c->value; break;
    case GF_DOB_MAX: g->axis[a].dob_max = (float)c->value; break;
    default: break;
  }
}

static const struct gain_case k_gain_cases[] = {
  {"alpha even", 0, GF_ALPHA, 12, SMC_ERR_ALPHA},
  {"alpha zero", 1, GF_ALPHA, 0, SMC_ERR_ALPHA},
  {"alpha negative odd", 2, GF_ALPHA, -11, SMC_ERR_ALPHA},
  {"alpha -1", 0, GF_ALPHA, -1, SMC_ERR_ALPHA},
  {"beta even", 0, GF_BETA, 14, SMC_ERR_BETA},
  {"beta zero", 2, GF_BETA, 0, SMC_ERR_BETA},
  {"beta negative odd", 1, GF_BETA, -13, SMC_ERR_BETA},
  {"beta == alpha", 1, GF_BETA, 11, SMC_ERR_ALPHA_BETA_ORDER},
  {"beta < alpha", 0, GF_BETA, 9, SMC_ERR_ALPHA_BETA_ORDER},
  {"beta > 2 alpha", 2, GF_BETA, 23, SMC_ERR_ALPHA_BETA_ORDER},
  {"beta = 1", 0, GF_BETA, 1, SMC_ERR_ALPHA_BETA_ORDER},
  {"xi zero", 0, GF_XI, 0.0, SMC_ERR_XI},
  {"xi negative", 1, GF_XI, -0.5, SMC_ERR_XI},
  {"xi NaN", 2, GF_XI, (double)NAN, SMC_ERR_XI},
  {"xi inf", 0, GF_XI, (double)INFINITY, SMC_ERR_XI},
  {"mu zero", 0, GF_MU, 0.0, SMC_ERR_MU},
  {"mu negative", 2, GF_MU, -6.0, SMC_ERR_MU},
  {"mu NaN", 1, GF_MU, (double)NAN, SMC_ERR_MU},
  {"mu inf", 1, GF_MU, (double)INFINITY, SMC_ERR_MU},
  {"lambda zero", 0, GF_LAMBDA, 0.0, SMC_ERR_LAMBDA},
  {"lambda negative", 1, GF_LAMBDA, -5.0, SMC_ERR_LAMBDA},
  {"lambda NaN", 2, GF_LAMBDA, (double)NAN, SMC_ERR_LAMBDA},
  {"lambda -inf", 2, GF_LAMBDA, -(double)INFINITY, SMC_ERR_LAMBDA},
  {"phi_bl zero", -1, GF_PHI_BL, 0.0, SMC_ERR_PHI_BL},
  {"phi_bl negative", -1, GF_PHI_BL, -1.0, SMC_ERR_PHI_BL},
  {"phi_bl NaN", -1, GF_PHI_BL, (double)NAN, SMC_ERR_PHI_BL},
  {"phi_bl inf", -1, GF_PHI_BL, (double)INFINITY, SMC_ERR_PHI_BL},
  {"tau_f zero", -1, GF_TAU_F, 0.0, SMC_ERR_TAU_F},
  {"tau_f negative", -1, GF_TAU_F, -1.0, SMC_ERR_TAU_F},
  {"tau_f NaN", -1, GF_TAU_F, (double)NAN, SMC_ERR_TAU_F},
  {"tau_f inf", -1, GF_TAU_F, (double)INFINITY, SMC_ERR_TAU_F},
  {"f_min zero", -1, GF_F_MIN, 0.0, SMC_ERR_F_MIN},
  {"f_min negative", -1, GF_F_MIN, -0.1, SMC_ERR_F_MIN},
  {"f_min > 1", -1, GF_F_MIN, 1.5, SMC_ERR_F_MIN},
  {"f_min NaN", -1, GF_F_MIN, (double)NAN, SMC_ERR_F_MIN},
  {"f_max < 1", -1, GF_F_MAX, 0.9, SMC_ERR_F_MAX},
  {"f_max inf", -1, GF_F_MAX, (double)INFINITY, SMC_ERR_F_MAX},
  {"f_max NaN", -1, GF_F_MAX, (double)NAN, SMC_ERR_F_MAX},
  {"f_max zero", -1, GF_F_MAX, 0.0, SMC_ERR_F_MAX},
  {"dob_L zero", 0, GF_DOB_L, 0.0, SMC_ERR_DOB_L},
  {"dob_L negative", 1, GF_DOB_L, -30.0, SMC_ERR_DOB_L},
  {"dob_L NaN", 2, GF_DOB_L, (double)NAN, SMC_ERR_DOB_L},
  {"dob_L inf", 0, GF_DOB_L, (double)INFINITY, SMC_ERR_DOB_L},
  {"dob_tau negative", 1, GF_DOB_TAU, -0.01, SMC_ERR_DOB_TAU},
  {"dob_tau NaN", 2, GF_DOB_TAU, (double)NAN, SMC_ERR_DOB_TAU},
  {"dob_tau inf", 0, GF_DOB_TAU, (double)INFINITY, SMC_ERR_DOB_TAU},
  {"dob_max zero", 2, GF_DOB_MAX, 0.0, SMC_ERR_DOB_MAX},
  {"dob_max negative", 0, GF_DOB_MAX, -200.0, SMC_ERR_DOB_MAX},
  {"dob_max NaN", 1, GF_DOB_MAX, (double)NAN, SMC_ERR_DOB_MAX},
  {"dob_max inf", 2, GF_DOB_MAX, (double)INFINITY, SMC_ERR_DOB_MAX},
};
#define N_GAIN_CASES (sizeof(k_gain_cases) / sizeof(k_gain_cases[0]))

static void default_input(struct smc_input *in)
{
  memset(in, 0, sizeof *in);
  in->att[0] = 0.05f;
  in->att[1] = -0.03f;
  in->att[2] = 0.2f;
  in->rates[0] = 0.3f;
  in->rates[1] = -0.2f;
  in->rates[2] = 0.1f;
  in->sp[0] = 0.1745f;
  in->sp[1] = 0.05f;
  in->sp[2] = 0.0f;
  in->omr = 150.0f;
}

START_TEST(test_gain_rules)
{
  for (size_t i = 0; i < N_GAIN_CASES; i++) {
    const struct gain_case *gc = &k_gain_cases[i];
    struct smc_gains g;
    smc_gains_default(&g);
    apply_gain_case(&g, gc);
    enum smc_err got = smc_gains_validate(&g);
    CK_REQUIRE(got == gc->want, "%s: validate gave %d (%s), want %d (%s)", gc->what, (int)got,
                  smc_err_str(got), (int)gc->want, smc_err_str(gc->want));

    /* at run time: refused whole, old gains in force, behaviour unchanged */
    struct smc_config cfg;
    smc_config_default(&cfg);
    /* every other case on an observer law, whose state must not move either */
    cfg.law = (i % 2u == 0u) ? SMC_LAW_SVNTSMC : SMC_LAW_SVNTSMC_DOB;
    /* distinct old gains so "old values stay" is not "defaults stay" */
    cfg.gains.axis[1].mu = 7.5f;
    cfg.gains.axis[2].alpha = 5;
    cfg.gains.axis[2].beta = 7;
    cfg.gains.tau_f = 0.7f;
    struct smc_ctrl a, b;
    ck_assert_int_eq(smc_init(&a, &cfg), SMC_OK);
    ck_assert_int_eq(smc_init(&b, &cfg), SMC_OK);
    struct smc_input in;
    default_input(&in);
    struct smc_output oa, ob;
    for (int t = 0; t < 5; t++) {
      smc_step(&a, &in, &oa);
      smc_step(&b, &in, &ob);
    }
    struct smc_gains g_bad = cfg.gains;
    apply_gain_case(&g_bad, gc);
    got = smc_set_gains(&a, &g_bad);
    CK_REQUIRE(got == gc->want, "%s: smc_set_gains gave %d, want %d", gc->what, (int)got,
                  (int)gc->want);
    CK_REQUIRE(memcmp(&a.cfg.gains, &cfg.gains, sizeof cfg.gains) == 0,
                  "%s: refused gains changed cfg", gc->what);
    for (int t = 0; t < 5; t++) {
      in.att[0] += 0.001f;
      smc_step(&a, &in, &oa);
      smc_step(&b, &in, &ob);
      CK_REQUIRE(memcmp(&oa, &ob, sizeof oa) == 0, "%s: refused gains changed the output",
                    gc->what);
    }
  }
}
END_TEST

/* Valid corner cases of the rules are accepted. */
START_TEST(test_gain_rules_valid_edges)
{
  struct smc_gains g;
  smc_gains_default(&g);
  g.f_min = 1.0f; /* 0 < f_min <= 1 */
  g.f_max = 1.0f; /* 1 <= f_max */
  ck_assert_int_eq(smc_gains_validate(&g), SMC_OK);
  smc_gains_default(&g);
  g.axis[0].alpha = 3;
  g.axis[0].beta = 5; /* 3 < 5 < 6 */
  g.axis[1].alpha = 1001;
  g.axis[1].beta = 2001; /* largest odd below 2 alpha */
  g.axis[2].alpha = 5;
  g.axis[2].beta = 7;
  g.f_min = 1e-6f;
  g.f_max = 1e6f;
  g.phi_bl = 1e-4f;
  ck_assert_int_eq(smc_gains_validate(&g), SMC_OK);
  ck_assert_int_eq(smc_gains_validate(NULL), SMC_ERR_NULL);
}
END_TEST

/* Several rules broken in one axis: the first in enum order is named. */
START_TEST(test_gain_rules_order)
{
  struct smc_gains g;
  smc_gains_default(&g);
  g.axis[1].alpha = 4;
  g.axis[1].xi = -1.0f;
  g.axis[1].mu = 0.0f;
  ck_assert_int_eq(smc_gains_validate(&g), SMC_ERR_ALPHA);
  smc_gains_default(&g);
  g.axis[2].xi = NAN;
  g.axis[2].lambda = 0.0f;
  g.tau_f = -1.0f;
  ck_assert_int_eq(smc_gains_validate(&g), SMC_ERR_XI);
  smc_gains_default(&g);
  g.phi_bl = 0.0f;
  g.f_max = 0.5f;
  ck_assert_int_eq(smc_gains_validate(&g), SMC_ERR_PHI_BL);
  smc_gains_default(&g);
  g.f_min = 2.0f;
  g.f_max = 1.5f; /* f_min > 1 is reported before f_max */
  ck_assert_int_eq(smc_gains_validate(&g), SMC_ERR_F_MIN);
  smc_gains_default(&g);
  g.f_max = 0.5f;
  g.axis[0].dob_L = 0.0f; /* the observer rules come after the slope's */
  ck_assert_int_eq(smc_gains_validate(&g), SMC_ERR_F_MAX);
  smc_gains_default(&g);
  g.axis[2].dob_L = -1.0f;
  g.axis[0].dob_tau = -1.0f;
  g.axis[0].dob_max = 0.0f; /* rule-major: dob_L of axis 2 before dob_tau of axis 0 */
  ck_assert_int_eq(smc_gains_validate(&g), SMC_ERR_DOB_L);
  smc_gains_default(&g);
  g.axis[1].dob_tau = NAN;
  g.axis[0].dob_max = NAN;
  ck_assert_int_eq(smc_gains_validate(&g), SMC_ERR_DOB_TAU);
}
END_TEST

START_TEST(test_model_rules)
{
  struct {
    const char *what;
    size_t off;
    float value;
    enum smc_err want;
  } cases[] = {
    {"m zero", offsetof(struct smc_model, m), 0.0f, SMC_ERR_MODEL_MASS},
    {"m NaN", offsetof(struct smc_model, m), NAN, SMC_ERR_MODEL_MASS},
    {"m negative", offsetof(struct smc_model, m), -1.0f, SMC_ERR_MODEL_MASS},
    {"L zero", offsetof(struct smc_model, L), 0.0f, SMC_ERR_MODEL_ARM},
    {"L inf", offsetof(struct smc_model, L), INFINITY, SMC_ERR_MODEL_ARM},
    {"Jxx zero", offsetof(struct smc_model, Jxx), 0.0f, SMC_ERR_MODEL_INERTIA},
    {"Jyy negative", offsetof(struct smc_model, Jyy), -1e-3f, SMC_ERR_MODEL_INERTIA},
    {"Jzz NaN", offsetof(struct smc_model, Jzz), NAN, SMC_ERR_MODEL_INERTIA},
    {"Jr negative", offsetof(struct smc_model, Jr), -1e-6f, SMC_ERR_MODEL_INERTIA},
    {"Jr inf", offsetof(struct smc_model, Jr), INFINITY, SMC_ERR_MODEL_INERTIA},
    {"kT zero", offsetof(struct smc_model, kT), 0.0f, SMC_ERR_MODEL_ROTOR},
    {"kM negative", offsetof(struct smc_model, kM), -1.7e-7f, SMC_ERR_MODEL_ROTOR},
    {"kM NaN", offsetof(struct smc_model, kM), NAN, SMC_ERR_MODEL_ROTOR},
    {"c NaN", offsetof(struct smc_model, c), NAN, SMC_ERR_MODEL_COM},
    {"c inf", offsetof(struct smc_model, c), -INFINITY, SMC_ERR_MODEL_COM},
    {"g negative", offsetof(struct smc_model, g), -9.81f, SMC_ERR_MODEL_COM},
    {"g inf", offsetof(struct smc_model, g), INFINITY, SMC_ERR_MODEL_COM},
  };
  struct smc_config cfg;
  smc_config_default(&cfg);
  cfg.model.c = 0.05f; /* non-default old model */
  struct smc_ctrl ctrl;
  ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
  for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
    struct smc_model m = cfg.model;
    memcpy((char *)&m + cases[i].off, &cases[i].value, sizeof(float));
    enum smc_err got = smc_model_validate(&m);
    CK_REQUIRE(got == cases[i].want, "%s: %d want %d", cases[i].what, (int)got,
                  (int)cases[i].want);
    got = smc_set_model(&ctrl, &m);
    CK_REQUIRE(got == cases[i].want, "%s: set_model %d want %d", cases[i].what, (int)got,
                  (int)cases[i].want);
    CK_REQUIRE(memcmp(&ctrl.cfg.model, &cfg.model, sizeof m) == 0, "%s: model changed",
                  cases[i].what);
    struct smc_config bad = cfg;
    bad.model = m;
    struct smc_ctrl other;
    ck_assert_int_eq(smc_init(&other, &bad), cases[i].want);
  }
  /* valid edges: Jr = 0 (gyroscopic terms off), c < 0 (CoM above pivot), g = 0 */
  struct smc_model m = cfg.model;
  m.Jr = 0.0f;
  m.c = -0.05f;
  m.g = 0.0f;
  ck_assert_int_eq(smc_model_validate(&m), SMC_OK);
  ck_assert_int_eq(smc_set_model(&ctrl, &m), SMC_OK);
  ck_assert(memcmp(&ctrl.cfg.model, &m, sizeof m) == 0);
  ck_assert_int_eq(smc_set_model(&ctrl, NULL), SMC_ERR_NULL);
}
END_TEST

START_TEST(test_limits_rules)
{
  struct {
    const char *what;
    size_t off;
    float value;
  } cases[] = {
    {"phi_min > phi_max", offsetof(struct smc_limits, phi_min), 1.5f},
    {"phi_max NaN", offsetof(struct smc_limits, phi_max), NAN},
    {"theta_max < theta_min", offsetof(struct smc_limits, theta_max), -1.2f},
    {"theta_min NaN", offsetof(struct smc_limits, theta_min), NAN},
    {"angle_max negative", offsetof(struct smc_limits, angle_max), -1.0f},
    {"theta_state_max >= pi/2", offsetof(struct smc_limits, theta_state_max), 1.6f},
    {"theta_state_max NaN", offsetof(struct smc_limits, theta_state_max), NAN},
    {"heading_max negative", offsetof(struct smc_limits, heading_max), -1.0f},
    {"sp_angle_max NaN", offsetof(struct smc_limits, sp_angle_max), NAN},
    {"rate_max negative", offsetof(struct smc_limits, rate_max), -50.0f},
    {"accel_max NaN", offsetof(struct smc_limits, accel_max), NAN},
    {"omr_max negative", offsetof(struct smc_limits, omr_max), -1.0f},
  };
  struct smc_config cfg;
  smc_config_default(&cfg);
  cfg.limits.phi_max = 1.0f; /* non-default old limits */
  struct smc_ctrl ctrl;
  ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
  for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
    struct smc_limits l = cfg.limits;
    memcpy((char *)&l + cases[i].off, &cases[i].value, sizeof(float));
    CK_REQUIRE(smc_limits_validate(&l) == SMC_ERR_LIMITS, "%s accepted", cases[i].what);
    CK_REQUIRE(smc_set_limits(&ctrl, &l) == SMC_ERR_LIMITS, "%s: set_limits accepted",
                  cases[i].what);
    CK_REQUIRE(memcmp(&ctrl.cfg.limits, &cfg.limits, sizeof l) == 0, "%s: limits changed",
                  cases[i].what);
  }
  struct smc_limits l = cfg.limits;
  l.phi_min = -0.5f;
  l.phi_max = 0.6f;
  ck_assert_int_eq(smc_set_limits(&ctrl, &l), SMC_OK);
  ck_assert(ctrl.cfg.limits.phi_max == 0.6f);
}
END_TEST

START_TEST(test_config_rules)
{
  struct smc_config c;
  struct smc_ctrl ctrl;
  smc_config_default(&c);
  c.law = SMC_LAW_COUNT;
  ck_assert_int_eq(smc_config_validate(&c), SMC_ERR_LAW);
  ck_assert_int_eq(smc_init(&ctrl, &c), SMC_ERR_LAW);
  smc_config_default(&c);
  c.sw = SMC_SWITCH_COUNT;
  ck_assert_int_eq(smc_config_validate(&c), SMC_ERR_SWITCH);
  smc_config_default(&c);
  c.dt = 0.0f;
  ck_assert_int_eq(smc_config_validate(&c), SMC_ERR_DT);
  c.dt = NAN;
  ck_assert_int_eq(smc_config_validate(&c), SMC_ERR_DT);
  c.dt = -0.002f;
  ck_assert_int_eq(smc_init(&ctrl, &c), SMC_ERR_DT);
  /* the codes of the telemetry stay what they were before the observer */
  ck_assert_int_eq(SMC_ERR_LIMITS, 20);
  ck_assert_int_eq(SMC_ERR_MIXER_SCALE, 26);
  ck_assert_int_eq(SMC_ERR_DOB_L, 27);
  /* discrete observer stability (smc_dob.h): dob_L dt < 2 on every axis */
  smc_config_default(&c);
  c.gains.axis[1].dob_L = 1000.0f; /* L dt = 2 at 500 Hz */
  ck_assert_int_eq(smc_gains_validate(&c.gains), SMC_OK); /* needs dt: a config rule */
  ck_assert_int_eq(smc_config_validate(&c), SMC_ERR_DOB_L_DT);
  ck_assert_int_eq(smc_init(&ctrl, &c), SMC_ERR_DOB_L_DT);
  c.gains.axis[1].dob_L = 990.0f; /* L dt = 1.98: stable */
  ck_assert_int_eq(smc_config_validate(&c), SMC_OK);
  c.dt = 0.004f; /* the same L at 250 Hz: 3.96 */
  ck_assert_int_eq(smc_config_validate(&c), SMC_ERR_DOB_L_DT);
  c.dt = 0.0f; /* a bad dt is named as such, not as an observer problem */
  ck_assert_int_eq(smc_config_validate(&c), SMC_ERR_DT);
  smc_config_default(&c);
  c.gains.axis[0].dob_tau = 0.0f; /* no low-pass: valid */
  ck_assert_int_eq(smc_config_validate(&c), SMC_OK);
  ck_assert_int_eq(smc_gains_validate_dt(NULL, 0.002f), SMC_ERR_NULL);
  smc_config_default(&c);
  c.arm_threshold = 0.0f;
  ck_assert_int_eq(smc_config_validate(&c), SMC_ERR_ARM_THRESHOLD);
  c.arm_threshold = INFINITY;
  ck_assert_int_eq(smc_config_validate(&c), SMC_ERR_ARM_THRESHOLD);
  smc_config_default(&c);
  c.u_max[2] = 0.0f;
  ck_assert_int_eq(smc_config_validate(&c), SMC_ERR_U_MAX);
  c.u_max[2] = NAN;
  ck_assert_int_eq(smc_config_validate(&c), SMC_ERR_U_MAX);
  smc_config_default(&c);
  c.gains.axis[1].beta = 12;
  ck_assert_int_eq(smc_config_validate(&c), SMC_ERR_BETA);
  ck_assert_int_eq(smc_init(&ctrl, &c), SMC_ERR_BETA);
  smc_config_default(&c);
  ck_assert_int_eq(smc_init(NULL, &c), SMC_ERR_NULL);
  ck_assert_int_eq(smc_init(&ctrl, NULL), SMC_ERR_NULL);
  ck_assert_int_eq(smc_config_validate(NULL), SMC_ERR_NULL);

  /* law changes: invalid ones refused, law kept */
  ck_assert_int_eq(smc_init(&ctrl, &c), SMC_OK);
  ck_assert_int_eq(smc_set_law(&ctrl, SMC_LAW_COUNT, SMC_SWITCH_TANH), SMC_ERR_LAW);
  ck_assert_int_eq(smc_set_law(&ctrl, SMC_LAW_SMC, SMC_SWITCH_COUNT), SMC_ERR_SWITCH);
  ck_assert_int_eq(ctrl.cfg.law, SMC_LAW_NTSMC);
  ck_assert_int_eq(ctrl.cfg.sw, SMC_SWITCH_TANH);
  ck_assert_int_eq(smc_set_law(&ctrl, SMC_LAW_SVNTSMC, SMC_SWITCH_SIGN), SMC_OK);
  ck_assert_int_eq(ctrl.cfg.law, SMC_LAW_SVNTSMC);
  ck_assert_int_eq(ctrl.cfg.sw, SMC_SWITCH_SIGN);
  ck_assert_int_eq(smc_set_gains(&ctrl, NULL), SMC_ERR_NULL);
  ck_assert_int_eq(smc_set_limits(&ctrl, NULL), SMC_ERR_NULL);
  /* at run time the observer's dt rule holds too: refused whole, gains kept */
  {
    struct smc_gains g = ctrl.cfg.gains, old = ctrl.cfg.gains;
    g.axis[2].dob_L = 1200.0f;
    ck_assert_int_eq(smc_set_gains(&ctrl, &g), SMC_ERR_DOB_L_DT);
    ck_assert(memcmp(&ctrl.cfg.gains, &old, sizeof old) == 0);
  }
  /* the observer laws are laws like the others */
  ck_assert_int_eq(smc_set_law(&ctrl, SMC_LAW_SMC_DOB, SMC_SWITCH_TANH), SMC_OK);
  ck_assert_int_eq(ctrl.cfg.law, SMC_LAW_SMC_DOB);
}
END_TEST

/* A refused init leaves a controller that steps safely (zero torque, SAFE). */
START_TEST(test_failed_init_is_safe)
{
  struct smc_config c;
  smc_config_default(&c);
  c.gains.axis[0].alpha = 2;
  struct smc_ctrl ctrl;
  memset(&ctrl, 0x5A, sizeof ctrl);
  ck_assert_int_eq(smc_init(&ctrl, &c), SMC_ERR_ALPHA);
  struct smc_input in;
  default_input(&in);
  struct smc_output out;
  smc_step(&ctrl, &in, &out);
  for (int i = 0; i < SMC_AXES; i++) {
    CK_REQUIRE(out.u[i] == 0.0f, "u[%d] = %g after failed init", i, (double)out.u[i]);
  }
  ck_assert(out.status & SMC_STATUS_SAFE);
}
END_TEST

/* A valid set_gains takes effect and re-arms every axis. */
START_TEST(test_set_gains_valid)
{
  struct smc_config cfg;
  smc_config_default(&cfg);
  struct smc_ctrl ctrl;
  ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
  struct smc_input in;
  default_input(&in);
  struct smc_output out;
  smc_step(&ctrl, &in, &out);
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & (SMC_STATUS_ARMED(0) | SMC_STATUS_ARMED(1) | SMC_STATUS_ARMED(2)), 0);
  struct smc_gains g = cfg.gains;
  g.axis[0].xi = 0.8f;
  g.axis[2].alpha = 7;
  g.axis[2].beta = 9;
  ck_assert_int_eq(smc_set_gains(&ctrl, &g), SMC_OK);
  ck_assert(memcmp(&ctrl.cfg.gains, &g, sizeof g) == 0);
  CK_CLOSE(ctrl.coeffs[2].r, 9.0 / 7.0, 1e-6);
  CK_CLOSE(ctrl.coeffs[0].k, 11.0 / (0.8 * 13.0), 1e-6);
  smc_step(&ctrl, &in, &out);
  for (int i = 0; i < SMC_AXES; i++) {
    CK_REQUIRE(out.status & SMC_STATUS_ARMED(i), "axis %d not re-armed after set_gains", i);
  }
}
END_TEST

static Suite *config_suite(void)
{
  Suite *s = suite_create("smc_config");
  TCase *tc = tcase_create("config");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_defaults);
  tcase_add_test(tc, test_err_str);
  tcase_add_test(tc, test_gain_rules);
  tcase_add_test(tc, test_gain_rules_valid_edges);
  tcase_add_test(tc, test_gain_rules_order);
  tcase_add_test(tc, test_model_rules);
  tcase_add_test(tc, test_limits_rules);
  tcase_add_test(tc, test_config_rules);
  tcase_add_test(tc, test_failed_init_is_safe);
  tcase_add_test(tc, test_set_gains_valid);
  suite_add_tcase(s, tc);
  return s;
}

int main(void)
{
  return test_run_suite(config_suite());
}
