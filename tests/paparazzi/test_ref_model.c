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
 * @file tests/paparazzi/test_ref_model.c
 * @brief The attitude reference model: linear response against the closed
 *        form of the second-order system, exact per-tick consistency of
 *        x_d, xdot_d, xddot_d, rate and acceleration limits, yaw wrapping,
 *        bad input.
 */

#include "test_main.h"
#include "modules/stabilization/smc_ref_model.h"

#include <string.h>

static struct smc_ref_config params(float omega, float zeta, float max_rate, float max_accel)
{
  struct smc_ref_config p;
  for (int i = 0; i < SMC_REF_AXES; i++) {
    p.axis[i].omega = omega;
    p.axis[i].zeta = zeta;
    p.axis[i].max_rate = max_rate;
    p.axis[i].max_accel = max_accel;
  }
  return p;
}

/* Small step, no limit active: the discrete model follows the continuous
 * x(t) = c (1 - e^{-zeta w t} (cos(wd t) + zeta w / wd sin(wd t))), wd = w sqrt(1 - zeta^2),
 * to within the O(dt) error of the explicit scheme (about w dt = 2 % of the
 * transient amplitude at most). */
START_TEST(linear_step_matches_closed_form)
{
  struct smc_ref_model r;
  struct smc_ref_config p = params(10.0f, 0.7f, 100.0f, 1000.0f);
  ck_assert(smc_ref_model_init(&r, &p));
  const float c[3] = { 0.1f, -0.05f, 0.2f };
  const double dt = 0.002, w = 10.0, z = 0.7, wd = w * sqrt(1.0 - z * z);
  double max_err = 0.0;
  for (int n = 0; n < 1000; n++) {
    float x[3], v[3], a[3];
    ck_assert(smc_ref_model_step(&r, c, (float)dt, x, v, a));
    double t = n * dt;
    double s = 1.0 - exp(-z * w * t) * (cos(wd * t) + z * w / wd * sin(wd * t));
    for (int i = 0; i < 3; i++) {
      max_err = fmax(max_err, fabs((double)x[i] - (double)c[i] * s) / fabs((double)c[i]));
    }
  }
  printf("reference model vs closed form: max relative error %.3g\n", max_err);
  ck_assert_msg(max_err < 0.02, "max relative error %g", max_err);
  /* and it settles on the command */
  CK_CLOSE(r.x[0], c[0], 1e-5);
  CK_CLOSE(r.v[0], 0.0, 1e-4);
}
END_TEST

/* x(n+1) = x + v dt + a dt^2/2 and v(n+1) = v + a dt: the triple handed to
 * the law is exactly consistent, including while limited. */
START_TEST(triple_is_consistent_and_limited)
{
  struct smc_ref_model r;
  struct smc_ref_config p = params(20.0f, 0.9f, 2.0f, 30.0f);
  ck_assert(smc_ref_model_init(&r, &p));
  const float c[3] = { 1.2f, -1.0f, 3.0f };
  const float dt = 0.002f;
  float xp[3], vp[3], ap[3];
  ck_assert(smc_ref_model_step(&r, c, dt, xp, vp, ap));
  bool rate_hit = false, accel_hit = false;
  for (int n = 1; n < 2000; n++) {
    float x[3], v[3], a[3];
    ck_assert(smc_ref_model_step(&r, c, dt, x, v, a));
    for (int i = 0; i < 2; i++) {
      CK_CLOSE(x[i], xp[i] + vp[i] * dt + 0.5f * ap[i] * dt * dt, 1e-6);
      CK_CLOSE(v[i], vp[i] + ap[i] * dt, 1e-6);
    }
    for (int i = 0; i < 3; i++) {
      ck_assert(fabsf(v[i]) <= 2.0f + 1e-6f);
      ck_assert(fabsf(a[i]) <= 30.0f + 1e-4f);
      rate_hit |= fabsf(v[i]) > 1.999f;
      accel_hit |= fabsf(a[i]) > 29.99f;
      xp[i] = x[i];
      vp[i] = v[i];
      ap[i] = a[i];
    }
  }
  ck_assert(rate_hit && accel_hit);
  CK_CLOSE(r.x[0], 1.2, 1e-4);
  CK_CLOSE(r.x[1], -1.0, 1e-4);
}
END_TEST

/* A step makes xddot_d jump at once while x_d stays continuous. */
START_TEST(step_shows_in_acceleration_first)
{
  struct smc_ref_model r;
  struct smc_ref_config p = params(10.0f, 0.9f, 5.0f, 50.0f);
  ck_assert(smc_ref_model_init(&r, &p));
  const float c[3] = { 0.1745f, 0.0f, 0.0f };
  float x[3], v[3], a[3];
  ck_assert(smc_ref_model_step(&r, c, 0.002f, x, v, a));
  CK_CLOSE(x[0], 0.0, 0.0);
  CK_CLOSE(v[0], 0.0, 0.0);
  CK_CLOSE(a[0], 100.0f * 0.1745f > 50.0f ? 50.0f : 100.0f * 0.1745f, 1e-5); /* -w^2 (x - c), limited */
}
END_TEST

/* Yaw goes the short way round and stays in (-pi, pi]. */
START_TEST(yaw_wraps_short_way)
{
  struct smc_ref_model r;
  struct smc_ref_config p = params(10.0f, 0.9f, 5.0f, 50.0f);
  ck_assert(smc_ref_model_init(&r, &p));
  const float x0[3] = { 0.0f, 0.0f, 3.0f };
  smc_ref_model_reset(&r, x0);
  const float c[3] = { 0.0f, 0.0f, -3.0f }; /* 0.283 rad away through +pi */
  float x[3], v[3], a[3];
  ck_assert(smc_ref_model_step(&r, c, 0.002f, x, v, a));
  ck_assert(a[2] > 0.0f); /* accelerates towards +pi, not back through 0 */
  for (int n = 0; n < 3000; n++) {
    ck_assert(smc_ref_model_step(&r, c, 0.002f, x, v, a));
    ck_assert(x[2] > -3.14159266f && x[2] <= 3.14159266f);
  }
  CK_CLOSE(r.x[2], -3.0, 1e-4);
}
END_TEST

START_TEST(bad_input_refused)
{
  struct smc_ref_model r;
  struct smc_ref_config p = params(10.0f, 0.9f, 5.0f, 50.0f);
  ck_assert(smc_ref_model_init(&r, &p));
  struct smc_ref_config bad = p;
  bad.axis[1].zeta = 0.0f;
  ck_assert(!smc_ref_model_set_params(&r, &bad));
  bad = p;
  bad.axis[2].max_accel = NAN;
  ck_assert(!smc_ref_model_init(&r, &bad));
  ck_assert(!smc_ref_config_valid(NULL));
  ck_assert(r.p.axis[1].zeta == 0.9f); /* kept */

  const float c_ok[3] = { 0.1f, 0.0f, 0.0f };
  float x[3], v[3], a[3];
  for (int n = 0; n < 10; n++) {
    ck_assert(smc_ref_model_step(&r, c_ok, 0.002f, x, v, a));
  }
  struct smc_ref_model before = r;
  const float c_bad[3] = { NAN, 0.0f, 0.0f };
  ck_assert(!smc_ref_model_step(&r, c_bad, 0.002f, x, v, a));
  ck_assert(memcmp(&before, &r, sizeof(r)) == 0);
  ck_assert(a[0] == 0.0f && a[1] == 0.0f && x[0] == before.x[0] && v[0] == before.v[0]);
  ck_assert(!smc_ref_model_step(&r, c_ok, 0.0f, x, v, a));
  ck_assert(!smc_ref_model_step(&r, c_ok, INFINITY, x, v, a));
  const float x0[3] = { NAN, 0.2f, INFINITY };
  smc_ref_model_reset(&r, x0);
  ck_assert(r.x[0] == 0.0f && r.x[1] == 0.2f && r.x[2] == 0.0f && r.v[0] == 0.0f);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("pprz_ref_model");
  TCase *tc = tcase_create("ref_model");
  tcase_add_test(tc, linear_step_matches_closed_form);
  tcase_add_test(tc, triple_is_consistent_and_limited);
  tcase_add_test(tc, step_shows_in_acceleration_first);
  tcase_add_test(tc, yaw_wraps_short_way);
  tcase_add_test(tc, bad_input_refused);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
