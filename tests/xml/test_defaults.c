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
 * @file tests/xml/test_defaults.c
 * @brief One definition per parameter default, checked by VALUE across its
 *        four readers: the core's default functions (smc_config_default,
 *        smc_mixer_config_default), the airframe defaults of the Paparazzi
 *        modules (smc_airframe_defaults.h), the SITL scenario's defaults
 *        (sitl_scenario_defaults) and the defaults the module XML documents
 *        (conf/modules/stabilization_smc.xml, smc_motor_mixing.xml), plus the
 *        dl_settings: each setting's default must be one its slider reaches.
 *
 * Every <define> the XML documents must have a row here, be a gain of
 * smc_params.def (test_params.c compares those with their rows) or be named
 * in xml_exempt, so a new airframe define cannot be documented with a value
 * nobody compares. Values compare as the float the flight code uses (the
 * airframe generator writes double literals, the glue converts with
 * SMC_AF_F); the XML's derived torque scales are documented to 4 digits.
 *   test_defaults REPO_ROOT
 */

#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "smc_airframe_defaults.h"
#include "smc_config.h"
#include "smc_mixer.h"
#include "sitl_scenario.h"
#include "test_main.h"
#include "xml_scan.h"

static const char *repo_root = ".";

/** One default: its airframe define, and the value each reader holds (NaN: that reader has none). */
struct default_row {
  const char *section; ///< airframe section: STABILIZATION_SMC or SMC_MOTOR_MIXING
  const char *name;    ///< define without the section prefix
  double af;           ///< the airframe default, as the glue reads it (SMC_AF_F)
  double core;         ///< smc_config_default / smc_mixer_config_default
  double mixer;        ///< smc_mixer_config_default, where the mixer has it too
  double scen;         ///< the scenario's default as the SITL hands it to the core (float)
  double xml_tol;      ///< 0: the XML value is exact; else its documented relative rounding
};

#define ROWS_MAX 96
#define D(x) ((double)(x))
#define AF(x) ((double)SMC_AF_F(x))
#define NONE ((double)NAN)

static struct smc_config core;
static struct smc_mixer_config mix;
static struct sitl_scenario sc;
static struct default_row rows[ROWS_MAX];
static int nrows;

static void row(const char *section, const char *name, double af, double c, double m, double s, double tol)
{
  ck_assert_int_lt(nrows, ROWS_MAX);
  rows[nrows++] = (struct default_row){ section, name, af, c, m, s, tol };
}

#define SC(x) D((float)(x)) /* a scenario double as the SITL gives it to the core */
#define S_ "STABILIZATION_SMC"
#define M_ "SMC_MOTOR_MIXING"

/* The per-axis rows of one gain: GAIN_PHI, GAIN_THETA, GAIN_PSI. */
#define GAIN_ROWS(NAME, field, scen_all)                                                               \
  row(S_, #NAME "_PHI", AF(STABILIZATION_SMC_##NAME##_PHI), D(core.gains.axis[0].field), NONE, SC(scen_all), 0); \
  row(S_, #NAME "_THETA", AF(STABILIZATION_SMC_##NAME##_THETA), D(core.gains.axis[1].field), NONE, SC(scen_all), 0); \
  row(S_, #NAME "_PSI", AF(STABILIZATION_SMC_##NAME##_PSI), D(core.gains.axis[2].field), NONE, SC(scen_all), 0)

static void model_and_gain_rows(const struct sitl_scenario *r)
{
  row(S_, "MASS", AF(STABILIZATION_SMC_MASS), D(core.model.m), NONE, SC(r->ctrl.m), 0);
  row(S_, "ARM", AF(STABILIZATION_SMC_ARM), D(core.model.L), D(mix.L), SC(r->ctrl.L), 0);
  row(S_, "JXX", AF(STABILIZATION_SMC_JXX), D(core.model.Jxx), NONE, SC(r->ctrl.Jxx), 0);
  row(S_, "JYY", AF(STABILIZATION_SMC_JYY), D(core.model.Jyy), NONE, SC(r->ctrl.Jyy), 0);
  row(S_, "JZZ", AF(STABILIZATION_SMC_JZZ), D(core.model.Jzz), NONE, SC(r->ctrl.Jzz), 0);
  row(S_, "JR", AF(STABILIZATION_SMC_JR), D(core.model.Jr), NONE, SC(r->ctrl.Jr), 0);
  row(S_, "KT", AF(STABILIZATION_SMC_KT), D(core.model.kT), D(mix.kT), SC(r->ctrl.kT), 0);
  row(S_, "KM", AF(STABILIZATION_SMC_KM), D(core.model.kM), D(mix.kM), SC(r->ctrl.kM), 0);
  row(S_, "COM_OFFSET", AF(STABILIZATION_SMC_COM_OFFSET), D(core.model.c), NONE, SC(r->ctrl.c), 0);
  row(S_, "GRAVITY", AF(STABILIZATION_SMC_GRAVITY), D(core.model.g), NONE, SC(r->ctrl.g), 0);
  GAIN_ROWS(XI, xi, r->ctrl.xi.all);
  GAIN_ROWS(MU, mu, r->ctrl.mu.all);
  GAIN_ROWS(LAMBDA, lambda, r->ctrl.lambda.all);
  GAIN_ROWS(ALPHA, alpha, r->ctrl.alpha.all);
  GAIN_ROWS(BETA, beta, r->ctrl.beta.all);
  GAIN_ROWS(DOB_L, dob_L, r->ctrl.dob_L.all);
  GAIN_ROWS(DOB_TAU, dob_tau, r->ctrl.dob_tau.all);
  GAIN_ROWS(DOB_MAX, dob_max, r->ctrl.dob_max.all);
  row(S_, "PHI_BL", AF(STABILIZATION_SMC_PHI_BL), D(core.gains.phi_bl), NONE, SC(r->ctrl.phi_bl), 0);
  row(S_, "TAU_F", AF(STABILIZATION_SMC_TAU_F), D(core.gains.tau_f), NONE, SC(r->ctrl.tau_f), 0);
  row(S_, "F_MIN", AF(STABILIZATION_SMC_F_MIN), D(core.gains.f_min), NONE, SC(r->ctrl.f_min), 0);
  row(S_, "F_MAX", AF(STABILIZATION_SMC_F_MAX), D(core.gains.f_max), NONE, SC(r->ctrl.f_max), 0);
  row(S_, "INCR_WN", AF(STABILIZATION_SMC_INCR_WN), D(core.gains.incr_wn), NONE, SC(r->ctrl.incr_wn), 0);
  row(S_, "INCR_ZETA", AF(STABILIZATION_SMC_INCR_ZETA), D(core.gains.incr_zeta), NONE, SC(r->ctrl.incr_zeta), 0);
  /* the SITL's ctrl.incr_act_tau is the plant's nominal rotor lag (as indi.act_tau): no scenario default */
  row(S_, "INCR_ACT_TAU", AF(STABILIZATION_SMC_INCR_ACT_TAU), D(core.gains.incr_act_tau), NONE, NONE, 0);
}

static void limit_and_mode_rows(const struct sitl_scenario *r)
{
  /* the SITL maps ctrl.arm_threshold (deg) to rad in double, then to float */
  row(S_, "ARM_THRESHOLD", AF(STABILIZATION_SMC_ARM_THRESHOLD), D(core.arm_threshold), NONE,
      SC(r->ctrl.arm_threshold * (3.14159265358979323846 / 180.0)), 0);
  row(S_, "PHI_MIN", AF(STABILIZATION_SMC_PHI_MIN), D(core.limits.phi_min), NONE, NONE, 0);
  row(S_, "PHI_MAX", AF(STABILIZATION_SMC_PHI_MAX), D(core.limits.phi_max), NONE, NONE, 0);
  row(S_, "THETA_MIN", AF(STABILIZATION_SMC_THETA_MIN), D(core.limits.theta_min), NONE, NONE, 0);
  row(S_, "THETA_MAX", AF(STABILIZATION_SMC_THETA_MAX), D(core.limits.theta_max), NONE, NONE, 0);
  row(S_, "HOLD_TICKS", D(STABILIZATION_SMC_HOLD_TICKS), D(core.hold_ticks), NONE, D(r->ctrl.hold_ticks), 0);
  row(S_, "LAW", D(STABILIZATION_SMC_LAW), D(core.law), NONE, NONE, 0); /* run.law: test law_name */
  row(S_, "SWITCH", D(STABILIZATION_SMC_SWITCH), D(core.sw), NONE, D(r->run.sw), 0);
  row(S_, "TESTBED", D(STABILIZATION_SMC_TESTBED), NONE, D(mix.mode == SMC_MIXER_TESTBED),
      D(r->ctrl.mixer == SMC_MIXER_TESTBED), 0);
  row(S_, "T_MIN", AF(STABILIZATION_SMC_T_MIN), NONE, D(mix.T_min), SC(r->ctrl.T_min), 0);
  /* the scenario's ctrl.T_max is the plant's (no limit) by design: no scenario value */
  row(S_, "T_MAX", AF(STABILIZATION_SMC_T_MAX), NONE, D(mix.T_max), NONE, 0);
  row(S_, "IN_FLIGHT_THRUST", AF(STABILIZATION_SMC_IN_FLIGHT_THRUST), NONE, NONE, NONE, 0);
  row(S_, "U_MAX_ROLL", AF(STABILIZATION_SMC_U_MAX_ROLL), NONE, NONE, NONE, 5e-4);
  row(S_, "U_MAX_PITCH", AF(STABILIZATION_SMC_U_MAX_PITCH), NONE, NONE, NONE, 5e-4);
  row(S_, "U_MAX_YAW", AF(STABILIZATION_SMC_U_MAX_YAW), NONE, NONE, NONE, 5e-4);
}

/* The airframe's own defines (reference model, mixer module): the airframe
 * header and the XML only. */
static void module_rows(void)
{
  row(S_, "USE_REF", D(STABILIZATION_SMC_USE_REF), NONE, NONE, NONE, 0);
  row(S_, "REF_OMEGA_P", AF(STABILIZATION_SMC_REF_OMEGA_P), NONE, NONE, NONE, 0);
  row(S_, "REF_OMEGA_Q", AF(STABILIZATION_SMC_REF_OMEGA_Q), NONE, NONE, NONE, 0);
  row(S_, "REF_OMEGA_R", AF(STABILIZATION_SMC_REF_OMEGA_R), NONE, NONE, NONE, 0);
  row(S_, "REF_ZETA_P", AF(STABILIZATION_SMC_REF_ZETA_P), NONE, NONE, NONE, 0);
  row(S_, "REF_ZETA_Q", AF(STABILIZATION_SMC_REF_ZETA_Q), NONE, NONE, NONE, 0);
  row(S_, "REF_ZETA_R", AF(STABILIZATION_SMC_REF_ZETA_R), NONE, NONE, NONE, 0);
  row(S_, "REF_MAX_P", AF(STABILIZATION_SMC_REF_MAX_P), NONE, NONE, NONE, 0);
  row(S_, "REF_MAX_Q", AF(STABILIZATION_SMC_REF_MAX_Q), NONE, NONE, NONE, 0);
  row(S_, "REF_MAX_R", AF(STABILIZATION_SMC_REF_MAX_R), NONE, NONE, NONE, 0);
  row(S_, "REF_MAX_PDOT", AF(STABILIZATION_SMC_REF_MAX_PDOT), NONE, NONE, NONE, 0);
  row(S_, "REF_MAX_QDOT", AF(STABILIZATION_SMC_REF_MAX_QDOT), NONE, NONE, NONE, 0);
  row(S_, "REF_MAX_RDOT", AF(STABILIZATION_SMC_REF_MAX_RDOT), NONE, NONE, NONE, 0);
  row(M_, "MAP_THRUST", D(SMC_MOTOR_MIXING_MAP_THRUST), NONE, D(mix.map == SMC_MAP_THRUST), NONE, 0);
  row(M_, "T_FULL", AF(SMC_MOTOR_MIXING_T_FULL), NONE, D(mix.T_full), NONE, 0);
  row(M_, "THRUST_FULL", AF(SMC_MOTOR_MIXING_THRUST_FULL), NONE, NONE, NONE, 0);
  row(M_, "FAILSAFE_THRUST", AF(SMC_MOTOR_MIXING_FAILSAFE_THRUST), NONE, D(mix.failsafe_u1), NONE, 0);
  row(M_, "SERVO_REAR_LEFT", D(SMC_MOTOR_MIXING_SERVO_REAR_LEFT), NONE, NONE, NONE, 0);
  row(M_, "SERVO_REAR_RIGHT", D(SMC_MOTOR_MIXING_SERVO_REAR_RIGHT), NONE, NONE, NONE, 0);
  row(M_, "SERVO_FRONT_RIGHT", D(SMC_MOTOR_MIXING_SERVO_FRONT_RIGHT), NONE, NONE, NONE, 0);
  row(M_, "SERVO_FRONT_LEFT", D(SMC_MOTOR_MIXING_SERVO_FRONT_LEFT), NONE, NONE, NONE, 0);
}

/* XML defines whose default is not a number (STOP_MOTOR = -MAX_PPRZ). */
static const char *const xml_exempt[] = { "STOP_MOTOR" };

static void setup(void)
{
  struct sitl_scenario r;
  smc_config_default(&core);
  smc_mixer_config_default(&mix);
  sitl_scenario_defaults(&sc);
  r = sc;
  sitl_scenario_resolve(&r); /* the controller's model copy: the plant's values */
  nrows = 0;
  model_and_gain_rows(&r);
  limit_and_mode_rows(&r);
  module_rows();
}

/** True when STABILIZATION_SMC_<name> is a gain's define (a row of smc_params.def, per axis or not). */
static int is_param_define(const char *section, const char *name)
{
  static const char *const af[] = {
#define SMC_PARAM(nm, a, ...) #a,
#include "smc_params.def"
#undef SMC_PARAM
  };
  if (strcmp(section, S_) != 0) {
    return 0;
  }
  for (size_t i = 0; i < sizeof af / sizeof af[0]; i++) {
    const size_t n = strlen(af[i]);
    if (strncmp(name, af[i], n) == 0 && (name[n] == '\0' || strcmp(name + n, "_PHI") == 0 ||
                                         strcmp(name + n, "_THETA") == 0 || strcmp(name + n, "_PSI") == 0)) {
      return 1;
    }
  }
  return 0;
}

static const struct default_row *find_row(const char *section, const char *name)
{
  for (int i = 0; i < nrows; i++) {
    if (strcmp(rows[i].section, section) == 0 && strcmp(rows[i].name, name) == 0) {
      return &rows[i];
    }
  }
  return NULL;
}

/** The floats two defaults are compared as (0 tol) or their relative distance (tol > 0). */
static int same_default(double got, double want, double tol)
{
  if (tol > 0.0) {
    return fabs(got - want) <= tol * fabs(want);
  }
  return (float)got == (float)want;
}

/** Check every <define> of every <section> in one module XML; returns the count. */
static int check_xml_defines(const char *rel)
{
  char *xml = xml_slurp(repo_root, rel);
  int n = 0;
  for (const char *sec = strstr(xml, "<section "); sec != NULL; sec = strstr(sec + 1, "<section ")) {
    char sname[64], name[64], value[64];
    const char *send = strstr(sec, "</section>");
    ck_assert_ptr_nonnull(send);
    ck_assert_int_eq(xml_attr(sec, "name", sname, sizeof sname), 0);
    for (const char *d = strstr(sec, "<define "); d != NULL && d < send; d = strstr(d + 1, "<define ")) {
      ck_assert_int_eq(xml_attr(d, "name", name, sizeof name), 0);
      ck_assert_int_eq(xml_attr(d, "value", value, sizeof value), 0);
      int exempt = 0;
      for (size_t e = 0; e < sizeof xml_exempt / sizeof xml_exempt[0]; e++) {
        exempt |= strcmp(name, xml_exempt[e]) == 0;
      }
      if (exempt) {
        continue;
      }
      const struct default_row *r = find_row(sname, name);
      if (r == NULL && is_param_define(sname, name)) {
        continue; /* a gain: test_params.c compares it with its row */
      }
      CK_REQUIRE(r != NULL, "%s: %s_%s is documented but has no row in test_defaults.c", rel, sname, name);
      char *end = NULL;
      double v = strtod(value, &end);
      CK_REQUIRE(end != value && *end == '\0', "%s: %s_%s value '%s' is not a number", rel, sname, name, value);
      CK_REQUIRE(same_default(v, r->af, r->xml_tol), "%s: %s_%s documented as %s, the airframe default is %.9g",
                 rel, sname, name, value, r->af);
      n++;
    }
  }
  free(xml);
  return n;
}

START_TEST(test_readers_agree)
{
  setup();
  for (int i = 0; i < nrows; i++) {
    const struct default_row *r = &rows[i];
    const double readers[3] = { r->core, r->mixer, r->scen };
    const char *const who[3] = { "core default", "mixer default", "scenario default" };
    for (int k = 0; k < 3; k++) {
      if (!isnan(readers[k])) {
        CK_REQUIRE((float)readers[k] == (float)r->af, "%s_%s: airframe default %.9g, %s %.9g", r->section,
                   r->name, r->af, who[k], readers[k]);
      }
    }
  }
  /* the paper's values themselves (CONTROL_SPEC section 2), so that the
   * single definition is not only consistent but right */
  ck_assert(core.model.m == 0.42f && core.model.kT == 5.7e-6f && core.gains.axis[0].xi == 0.5f);
  ck_assert(core.gains.axis[2].alpha == 11 && core.gains.axis[2].beta == 13 && mix.T_min == 0.096f);
  ck_assert(core.gains.axis[1].mu == 6.0f && core.gains.f_max == 10.0f && core.hold_ticks == 10u);
}
END_TEST

START_TEST(test_xml_documents_the_defaults)
{
  setup();
  int n = check_xml_defines("conf/modules/stabilization_smc.xml");
  int m = check_xml_defines("conf/modules/smc_motor_mixing.xml");
  ck_assert_int_ge(n, 60);
  ck_assert_int_ge(m, 15);
}
END_TEST

/* Each dl_setting's default (its param's airframe default) is on its slider. */
START_TEST(test_settings_reach_the_defaults)
{
  setup();
  char *xml = xml_slurp(repo_root, "conf/modules/stabilization_smc.xml");
  int n = 0;
  for (const char *s = strstr(xml, "<dl_setting "); s != NULL; s = strstr(s + 1, "<dl_setting ")) {
    char param[80], lo[32], hi[32], step[32];
    ck_assert_int_eq(xml_attr(s, "param", param, sizeof param), 0);
    ck_assert_int_eq(xml_attr(s, "min", lo, sizeof lo) | xml_attr(s, "max", hi, sizeof hi) |
                     xml_attr(s, "step", step, sizeof step), 0);
    ck_assert(strncmp(param, "STABILIZATION_SMC_", 18) == 0);
    const struct default_row *r = find_row(S_, param + 18);
    if (r == NULL && is_param_define(S_, param + 18)) {
      continue; /* a gain: test_params.c checks its slider against its row */
    }
    CK_REQUIRE(r != NULL, "setting of %s: no such default", param);
    const double v = (double)(float)r->af, a = strtod(lo, NULL), b = strtod(hi, NULL), st = strtod(step, NULL);
    const double k = (v - a) / st;
    CK_REQUIRE(v >= a && v <= b, "%s default %g outside the setting's [%s, %s]", param, v, lo, hi);
    CK_REQUIRE(fabs(k - round(k)) < 1e-4, "%s default %g not on the setting's grid %s + k %s", param, v, lo, step);
    n++;
  }
  free(xml);
  ck_assert_int_ge(n, 30);
}
END_TEST

/* The scenario's run.law and run.switch words are the names the law and
 * switch settings give the core's default enum values. */
START_TEST(test_law_and_switch_names)
{
  char *xml = xml_slurp(repo_root, "conf/modules/stabilization_smc.xml");
  char law[64], sw[64], values[160];
  sitl_scenario_defaults(&sc);
  ck_assert_int_eq(sitl_scenario_value(&sc, "run.law", law, sizeof law), 0);
  ck_assert_int_eq(sitl_scenario_value(&sc, "run.switch", sw, sizeof sw), 0);
  const char *const which[2][2] = { { "handler=\"set_law\"", law }, { "handler=\"set_switch\"", sw } };
  const int want[2] = { (int)SMC_DEFAULT_LAW, (int)SMC_DEFAULT_SWITCH };
  for (int i = 0; i < 2; i++) {
    const char *h = strstr(xml, which[i][0]);
    ck_assert_ptr_nonnull(h);
    while (h > xml && strncmp(h, "<dl_setting ", 12) != 0) {
      h--;
    }
    ck_assert_int_eq(xml_attr(h, "values", values, sizeof values), 0);
    int idx = 0, found = -1;
    for (char *tok = strtok(values, "|"); tok != NULL; tok = strtok(NULL, "|"), idx++) {
      char lower[32];
      size_t j = 0;
      for (; tok[j] != '\0' && j + 1 < sizeof lower; j++) {
        lower[j] = (char)(tok[j] >= 'A' && tok[j] <= 'Z' ? tok[j] - 'A' + 'a' : tok[j]);
      }
      lower[j] = '\0';
      if (strcmp(lower, which[i][1]) == 0) {
        found = idx;
      }
    }
    CK_REQUIRE(found == want[i], "scenario default '%s' is setting value %d, the core's default is %d",
               which[i][1], found, want[i]);
  }
  free(xml);
}
END_TEST

int main(int argc, char **argv)
{
  if (argc > 1) {
    repo_root = argv[1];
  }
  Suite *s = suite_create("defaults");
  TCase *tc = tcase_create("one_definition");
  tcase_add_test(tc, test_readers_agree);
  tcase_add_test(tc, test_xml_documents_the_defaults);
  tcase_add_test(tc, test_settings_reach_the_defaults);
  tcase_add_test(tc, test_law_and_switch_names);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
