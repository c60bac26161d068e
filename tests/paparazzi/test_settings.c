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
 * @file tests/paparazzi/test_settings.c
 * @brief The dl_settings handlers: every invalid value is refused with the
 *        right error code and the whole gain set stays in force; the value
 *        the generated DlSetting() reads back (`_value = var`) is the kept
 *        one; valid values take effect in the core (derived coefficients).
 */

#include "test_main.h"

#include "modules/stabilization/stabilization_attitude_smc.h"

#include <string.h>

/* What Paparazzi's generated settings.h does for a setting with a handler:
 *   case i: module_handler(_value); _value = var; break;
 * and DL_VALUE then reports _value to the GCS. */
#define DL_SETTING(handler, var, value, reported) \
  do { float _value = (value); handler(_value); _value = (float)(var); (reported) = _value; } while (0)

#define G (stabilization_smc.ctrl.cfg.gains)

struct refusal {
  const char *name;
  void (*handler)(float);
  float value;
  enum smc_err err;
};

START_TEST(invalid_values_refused_and_kept)
{
  stabilization_attitude_init();
  const struct refusal cases[] = {
    { "xi_phi -1", stabilization_attitude_smc_set_xi_phi, -1.0f, SMC_ERR_XI },
    { "xi_theta 0", stabilization_attitude_smc_set_xi_theta, 0.0f, SMC_ERR_XI },
    { "xi_psi NaN", stabilization_attitude_smc_set_xi_psi, NAN, SMC_ERR_XI },
    { "mu_phi 0", stabilization_attitude_smc_set_mu_phi, 0.0f, SMC_ERR_MU },
    { "mu_theta -6", stabilization_attitude_smc_set_mu_theta, -6.0f, SMC_ERR_MU },
    { "mu_psi inf", stabilization_attitude_smc_set_mu_psi, INFINITY, SMC_ERR_MU },
    { "lambda_phi -5", stabilization_attitude_smc_set_lambda_phi, -5.0f, SMC_ERR_LAMBDA },
    { "lambda_theta 0", stabilization_attitude_smc_set_lambda_theta, 0.0f, SMC_ERR_LAMBDA },
    { "lambda_psi NaN", stabilization_attitude_smc_set_lambda_psi, NAN, SMC_ERR_LAMBDA },
    { "alpha_phi 12 (even)", stabilization_attitude_smc_set_alpha_phi, 12.0f, SMC_ERR_ALPHA },
    { "alpha_theta 11.5", stabilization_attitude_smc_set_alpha_theta, 11.5f, SMC_ERR_ALPHA },
    { "alpha_psi -11", stabilization_attitude_smc_set_alpha_psi, -11.0f, SMC_ERR_ALPHA },
    { "alpha_phi 13 = beta", stabilization_attitude_smc_set_alpha_phi, 13.0f, SMC_ERR_ALPHA_BETA_ORDER },
    { "beta_phi 14 (even)", stabilization_attitude_smc_set_beta_phi, 14.0f, SMC_ERR_BETA },
    { "beta_theta 23 >= 2 alpha", stabilization_attitude_smc_set_beta_theta, 23.0f, SMC_ERR_ALPHA_BETA_ORDER },
    { "beta_psi 9 < alpha", stabilization_attitude_smc_set_beta_psi, 9.0f, SMC_ERR_ALPHA_BETA_ORDER },
    { "beta_psi NaN", stabilization_attitude_smc_set_beta_psi, NAN, SMC_ERR_BETA },
    { "phi_bl 0", stabilization_attitude_smc_set_phi_bl, 0.0f, SMC_ERR_PHI_BL },
    { "tau_f -1", stabilization_attitude_smc_set_tau_f, -1.0f, SMC_ERR_TAU_F },
    { "f_min 0", stabilization_attitude_smc_set_f_min, 0.0f, SMC_ERR_F_MIN },
    { "f_min 1.5", stabilization_attitude_smc_set_f_min, 1.5f, SMC_ERR_F_MIN },
    { "f_max 0.5", stabilization_attitude_smc_set_f_max, 0.5f, SMC_ERR_F_MAX },
    { "f_max inf", stabilization_attitude_smc_set_f_max, INFINITY, SMC_ERR_F_MAX },
    { "law 9 (SMC_LAW_COUNT)", stabilization_attitude_smc_set_law, 9.0f, SMC_ERR_LAW },
    { "incr_wn 0", stabilization_attitude_smc_set_incr_wn, 0.0f, SMC_ERR_INCR_WN },
    { "incr_wn NaN", stabilization_attitude_smc_set_incr_wn, NAN, SMC_ERR_INCR_WN },
    { "incr_wn 1600 (wn dt > pi)", stabilization_attitude_smc_set_incr_wn, 1600.0f, SMC_ERR_INCR_WN_DT },
    { "incr_zeta 0", stabilization_attitude_smc_set_incr_zeta, 0.0f, SMC_ERR_INCR_ZETA },
    { "incr_zeta 11", stabilization_attitude_smc_set_incr_zeta, 11.0f, SMC_ERR_INCR_ZETA },
    { "incr_act_tau -0.01", stabilization_attitude_smc_set_incr_act_tau, -0.01f, SMC_ERR_INCR_ACT_TAU },
    { "incr_act_tau inf", stabilization_attitude_smc_set_incr_act_tau, INFINITY, SMC_ERR_INCR_ACT_TAU },
    { "dob_L_phi 0", stabilization_attitude_smc_set_dob_L_phi, 0.0f, SMC_ERR_DOB_L },
    { "dob_L_theta NaN", stabilization_attitude_smc_set_dob_L_theta, NAN, SMC_ERR_DOB_L },
    { "dob_L_psi 1000 (L dt = 2)", stabilization_attitude_smc_set_dob_L_psi, 1000.0f, SMC_ERR_DOB_L_DT },
    { "dob_tau_phi -0.01", stabilization_attitude_smc_set_dob_tau_phi, -0.01f, SMC_ERR_DOB_TAU },
    { "dob_tau_theta inf", stabilization_attitude_smc_set_dob_tau_theta, INFINITY, SMC_ERR_DOB_TAU },
    { "dob_tau_psi NaN", stabilization_attitude_smc_set_dob_tau_psi, NAN, SMC_ERR_DOB_TAU },
    { "dob_max_phi 0", stabilization_attitude_smc_set_dob_max_phi, 0.0f, SMC_ERR_DOB_MAX },
    { "dob_max_theta -1", stabilization_attitude_smc_set_dob_max_theta, -1.0f, SMC_ERR_DOB_MAX },
    { "dob_max_psi inf", stabilization_attitude_smc_set_dob_max_psi, INFINITY, SMC_ERR_DOB_MAX },
    { "law 1.5", stabilization_attitude_smc_set_law, 1.5f, SMC_ERR_LAW },
    { "law -1", stabilization_attitude_smc_set_law, -1.0f, SMC_ERR_LAW },
    { "switch 2", stabilization_attitude_smc_set_switch, 2.0f, SMC_ERR_SWITCH },
    { "switch NaN", stabilization_attitude_smc_set_switch, NAN, SMC_ERR_SWITCH },
  };
  const int n = (int)(sizeof(cases) / sizeof(cases[0]));
  for (int i = 0; i < n; i++) {
    const struct smc_config before = stabilization_smc.ctrl.cfg;
    const struct smc_axis_coeffs c0 = stabilization_smc.ctrl.coeffs[0];
    cases[i].handler(cases[i].value);
    ck_assert_msg(memcmp(&before, &stabilization_smc.ctrl.cfg, sizeof(before)) == 0,
                  "%s: configuration changed", cases[i].name);
    ck_assert_msg(memcmp(&c0, &stabilization_smc.ctrl.coeffs[0], sizeof(c0)) == 0,
                  "%s: coefficients changed", cases[i].name);
    ck_assert_msg(stabilization_smc.last_setting_err == (int32_t)cases[i].err,
                  "%s: error %d, expected %d", cases[i].name, stabilization_smc.last_setting_err,
                  (int)cases[i].err);
    ck_assert_uint_eq(stabilization_smc.settings_refused, (uint32_t)(i + 1));
  }
  /* the paper gains are still in force */
  ck_assert(G.axis[0].xi == 0.5f && G.axis[2].mu == 6.0f && G.axis[1].alpha == 11 && G.axis[1].beta == 13);
  ck_assert(G.phi_bl == 1.0f && G.tau_f == 1.0f && G.f_min == 0.1f && G.f_max == 10.0f);
  ck_assert_int_eq(stabilization_smc.ctrl.cfg.law, SMC_LAW_NTSMC);
}
END_TEST

/* Through the generated DlSetting pattern: the GCS reads back the kept value. */
START_TEST(gcs_reads_back_kept_value)
{
  stabilization_attitude_init();
  float reported = 0.0f;
  DL_SETTING(stabilization_attitude_smc_set_xi_phi, G.axis[0].xi, -3.0f, reported);
  ck_assert(reported == 0.5f);
  DL_SETTING(stabilization_attitude_smc_set_alpha_theta, G.axis[1].alpha, 12.0f, reported);
  ck_assert(reported == 11.0f);
  DL_SETTING(stabilization_attitude_smc_set_law, stabilization_smc.ctrl.cfg.law, 9.0f, reported);
  ck_assert(reported == (float)SMC_LAW_NTSMC);
  DL_SETTING(stabilization_attitude_smc_set_xi_phi, G.axis[0].xi, 0.8f, reported);
  ck_assert(reported == 0.8f);
  DL_SETTING(stabilization_attitude_smc_set_law, stabilization_smc.ctrl.cfg.law, 2.0f, reported);
  ck_assert(reported == (float)SMC_LAW_SVNTSMC);
}
END_TEST

/* Valid values take effect per axis, nothing else moves, k = alpha/(xi beta). */
START_TEST(valid_values_take_effect)
{
  stabilization_attitude_init();
  stabilization_attitude_smc_set_xi_phi(0.8f);
  ck_assert(G.axis[0].xi == 0.8f && G.axis[1].xi == 0.5f && G.axis[2].xi == 0.5f);
  CK_CLOSE(stabilization_smc.ctrl.coeffs[0].k, 11.0 / (0.8 * 13.0), 1e-6);
  CK_CLOSE(stabilization_smc.ctrl.coeffs[1].k, 11.0 / (0.5 * 13.0), 1e-6);
  /* alpha 13 needs beta > 13 first: beta 19, then alpha 13 (13 < 19 < 26) */
  stabilization_attitude_smc_set_beta_psi(19.0f);
  stabilization_attitude_smc_set_alpha_psi(13.0f);
  ck_assert(G.axis[2].alpha == 13 && G.axis[2].beta == 19);
  CK_CLOSE(stabilization_smc.ctrl.coeffs[2].r, 19.0 / 13.0, 1e-6);
  stabilization_attitude_smc_set_mu_theta(8.0f);
  stabilization_attitude_smc_set_lambda_psi(3.0f);
  stabilization_attitude_smc_set_phi_bl(0.2f);
  stabilization_attitude_smc_set_tau_f(0.5f);
  stabilization_attitude_smc_set_f_min(0.2f);
  stabilization_attitude_smc_set_f_max(4.0f);
  stabilization_attitude_smc_set_dob_L_theta(60.0f);
  stabilization_attitude_smc_set_dob_tau_psi(0.0f); /* no low-pass: valid */
  stabilization_attitude_smc_set_dob_max_phi(50.0f);
  ck_assert(G.axis[1].dob_L == 60.0f && G.axis[0].dob_L == 30.0f && G.axis[2].dob_L == 30.0f);
  ck_assert(G.axis[2].dob_tau == 0.0f && G.axis[0].dob_tau == 0.02f);
  ck_assert(G.axis[0].dob_max == 50.0f && G.axis[1].dob_max == 200.0f);
  CK_CLOSE(stabilization_smc.ctrl.dob_c[1].Ldt, 60.0 / 500.0, 1e-6);
  CK_CLOSE(stabilization_smc.ctrl.dob_c[2].beta, 1.0, 0.0);
  stabilization_attitude_smc_set_incr_wn(80.0f);
  stabilization_attitude_smc_set_incr_zeta(1.0f);
  stabilization_attitude_smc_set_incr_act_tau(0.0f); /* no actuator lag: valid */
  ck_assert(G.incr_wn == 80.0f && G.incr_zeta == 1.0f && G.incr_act_tau == 0.0f);
  CK_CLOSE(stabilization_smc.ctrl.incr_c.act_k, 1.0, 0.0);
  /* critically damped: exp(A dt)_01 = dt e^(-wn dt) */
  CK_CLOSE(stabilization_smc.ctrl.incr_c.fa[0][1], 0.002 * exp(-80.0 * 0.002), 1e-8);
  stabilization_attitude_smc_set_law(8.0f);
  ck_assert_int_eq(stabilization_smc.ctrl.cfg.law, SMC_LAW_INTSMC);
  stabilization_attitude_smc_set_law(5.0f);
  ck_assert_int_eq(stabilization_smc.ctrl.cfg.law, SMC_LAW_SVNTSMC_DOB);
  stabilization_attitude_smc_set_switch(0.0f);
  stabilization_attitude_smc_set_law(0.0f);
  ck_assert(G.axis[1].mu == 8.0f && G.axis[2].lambda == 3.0f && G.phi_bl == 0.2f);
  ck_assert(G.tau_f == 0.5f && G.f_min == 0.2f && G.f_max == 4.0f);
  ck_assert_int_eq(stabilization_smc.ctrl.cfg.sw, SMC_SWITCH_SIGN);
  ck_assert_int_eq(stabilization_smc.ctrl.cfg.law, SMC_LAW_SMC);
  ck_assert_uint_eq(stabilization_smc.settings_refused, 0u);
  /* the reference-model switch */
  stabilization_attitude_smc_set_use_ref(0.0f);
  ck_assert_uint_eq(stabilization_smc.use_ref, 0u);
  stabilization_attitude_smc_set_use_ref(0.5f);
  ck_assert_uint_eq(stabilization_smc.use_ref, 0u);
  ck_assert_uint_eq(stabilization_smc.settings_refused, 1u);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("pprz_settings");
  TCase *tc = tcase_create("settings");
  tcase_add_test(tc, invalid_values_refused_and_kept);
  tcase_add_test(tc, gcs_reads_back_kept_value);
  tcase_add_test(tc, valid_values_take_effect);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
