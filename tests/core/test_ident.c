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
 * @file tests/core/test_ident.c
 * @brief The identification manoeuvre (smc_ident.h): configuration checks,
 *        the PRBS's closed-form properties (period 127, balance, two-valued
 *        autocorrelation), the schedule's tick counts, determinism, and the
 *        aborts to plain hold.
 */

#include <stdint.h>

#include "smc_ident.h"
#include "test_main.h"

static struct smc_ident_config cfg_default(void)
{
  struct smc_ident_config c = {{0.02f, 0.03f, 0.01f}, 5u, 127u, 50u, 0.35f, 3.0f};
  return c;
}

static const float ZERO3[3] = {0.0f, 0.0f, 0.0f};

/* Every out-of-range field is refused, and a refused manoeuvre never excites. */
START_TEST(test_config_refused)
{
  struct smc_ident_config bad[9];
  for (int i = 0; i < 9; i++) {
    bad[i] = cfg_default();
  }
  bad[0].amp[1] = -0.01f;
  bad[1].amp[2] = NAN;
  bad[2].amp[0] = 1.5f;
  bad[3].bit_ticks = 0u;
  bad[4].n_bits = 0u;
  bad[5].n_bits = 4u * 127u + 1u;
  bad[6].angle_max = 0.0f;
  bad[7].rate_max = INFINITY;
  bad[8].rest_ticks = 10001u;
  for (int i = 0; i < 9; i++) {
    struct smc_ident s;
    CK_REQUIRE(smc_ident_init(&s, &bad[i]) == -1, "case %d accepted", i);
    smc_ident_start(&s, 0.0f);
    float exc[3];
    for (int n = 0; n < 2000; n++) {
      CK_REQUIRE(smc_ident_step(&s, ZERO3, ZERO3, exc) == SMC_IDENT_IDLE, "case %d runs", i);
      CK_REQUIRE(exc[0] == 0.0f && exc[1] == 0.0f && exc[2] == 0.0f, "case %d excites", i);
    }
  }
  struct smc_ident s;
  ck_assert_int_eq(smc_ident_init(&s, NULL), -1);
  struct smc_ident_config ok = cfg_default();
  ck_assert_int_eq(smc_ident_init(&s, &ok), 0);
}
END_TEST

/* Sign sequence of one axis with one tick per bit. */
static void prbs_signs(int n_bits, int *out)
{
  struct smc_ident_config c = {{0.5f, 0.0f, 0.0f}, 1u, (uint16_t)n_bits, 0u, 1.0f, 10.0f};
  struct smc_ident s;
  ck_assert_int_eq(smc_ident_init(&s, &c), 0);
  smc_ident_start(&s, 0.0f);
  float exc[3];
  for (int n = 0; n < n_bits; n++) {
    CK_REQUIRE(smc_ident_step(&s, ZERO3, ZERO3, exc) == (n + 1 < n_bits ? SMC_IDENT_RUNNING : SMC_IDENT_DONE),
               "phase at bit %d", n);
    CK_REQUIRE(exc[0] == 0.5f || exc[0] == -0.5f, "bit %d: exc %g", n, (double)exc[0]);
    out[n] = exc[0] > 0.0f ? 1 : -1;
  }
}

/* Maximal-length sequence of degree 7: period exactly 127, 64 ones and 63
 * zeros, and a periodic autocorrelation of -1 at every lag 1..126. */
START_TEST(test_prbs_maximal_length)
{
  int s[254];
  prbs_signs(254, s);
  int sum = 0;
  for (int i = 0; i < 127; i++) {
    CK_REQUIRE(s[i] == s[i + 127], "period: bit %d differs from bit %d", i, i + 127);
    sum += s[i];
  }
  ck_assert_int_eq(sum, 1); /* 64 - 63 */
  for (int lag = 1; lag < 127; lag++) {
    int r = 0;
    for (int i = 0; i < 127; i++) {
      r += s[i] * s[(i + lag) % 127];
    }
    CK_REQUIRE(r == -1, "autocorrelation at lag %d = %d, want -1", lag, r);
  }
}
END_TEST

/* Schedule: rest, axis bits, rest, ... final rest; the counts of the closed
 * form smc_ident_total_ticks; one axis at a time, |exc| = amp while excited;
 * an axis with amplitude 0 is skipped. */
START_TEST(test_schedule_counts)
{
  struct smc_ident_config c = cfg_default();
  c.amp[1] = 0.0f;
  const uint32_t total = smc_ident_total_ticks(&c);
  ck_assert_uint_eq(total, 2u * (50u + 127u * 5u) + 50u);
  struct smc_ident s;
  ck_assert_int_eq(smc_ident_init(&s, &c), 0);
  smc_ident_start(&s, 0.0f);
  uint32_t n_exc[3] = {0u, 0u, 0u}, n_run = 0u, first_exc[3] = {0u, 0u, 0u};
  float exc[3];
  for (uint32_t n = 0; n < total + 100u; n++) {
    const uint8_t ph = smc_ident_step(&s, ZERO3, ZERO3, exc);
    int nz = 0;
    for (int i = 0; i < 3; i++) {
      if (exc[i] != 0.0f) {
        CK_REQUIRE(fabsf(exc[i]) == c.amp[i], "tick %u axis %d: exc %g", n, i, (double)exc[i]);
        first_exc[i] = n_exc[i]++ ? first_exc[i] : n;
        nz++;
      }
    }
    CK_REQUIRE(nz <= 1, "tick %u: %d axes excited at once", n, nz);
    n_run += (ph == SMC_IDENT_RUNNING) ? 1u : 0u;
  }
  ck_assert_uint_eq(n_run, total - 1u); /* the last tick already reports DONE */
  ck_assert_uint_eq(n_exc[0], 127u * 5u);
  ck_assert_uint_eq(n_exc[1], 0u);
  ck_assert_uint_eq(n_exc[2], 127u * 5u);
  ck_assert_uint_eq(first_exc[0], 50u);
  ck_assert_uint_eq(first_exc[2], 50u + 127u * 5u + 50u);
  ck_assert_int_eq(s.phase, SMC_IDENT_DONE);
}
END_TEST

/* Same configuration, same sequence bit for bit; a restart repeats it. */
START_TEST(test_deterministic)
{
  struct smc_ident_config c = cfg_default();
  struct smc_ident a, b;
  ck_assert_int_eq(smc_ident_init(&a, &c), 0);
  ck_assert_int_eq(smc_ident_init(&b, &c), 0);
  smc_ident_start(&a, 0.2f);
  smc_ident_start(&b, 0.2f);
  const uint32_t total = smc_ident_total_ticks(&c);
  float ea[3], eb[3];
  for (uint32_t n = 0; n < 300u; n++) {
    (void)smc_ident_step(&a, ZERO3, ZERO3, ea);
  }
  smc_ident_start(&a, 0.2f); /* restart midway */
  for (uint32_t n = 0; n < total; n++) {
    const float att[3] = {0.0f, 0.0f, 0.2f};
    ck_assert_int_eq(smc_ident_step(&a, att, ZERO3, ea), smc_ident_step(&b, att, ZERO3, eb));
    CK_REQUIRE(ea[0] == eb[0] && ea[1] == eb[1] && ea[2] == eb[2], "tick %u differs", n);
  }
}
END_TEST

/* Run until tick k, then feed att/rates; it must abort with why, and stay at
 * zero excitation. */
static void check_abort(const float att[3], const float rates[3], uint8_t why, float psi0)
{
  struct smc_ident_config c = cfg_default();
  struct smc_ident s;
  ck_assert_int_eq(smc_ident_init(&s, &c), 0);
  smc_ident_start(&s, psi0);
  const float hold[3] = {0.0f, 0.0f, psi0};
  float exc[3];
  for (int n = 0; n < 60; n++) {
    ck_assert_int_eq(smc_ident_step(&s, hold, ZERO3, exc), SMC_IDENT_RUNNING);
  }
  ck_assert(exc[0] != 0.0f);
  ck_assert_int_eq(smc_ident_step(&s, att, rates, exc), SMC_IDENT_ABORTED);
  ck_assert_int_eq(s.abort, why);
  for (int n = 0; n < 3000; n++) {
    ck_assert_int_eq(smc_ident_step(&s, hold, ZERO3, exc), SMC_IDENT_ABORTED);
    CK_REQUIRE(exc[0] == 0.0f && exc[1] == 0.0f && exc[2] == 0.0f, "excites after abort");
  }
}

START_TEST(test_abort_conditions)
{
  const float r0[3] = {0.0f, 0.0f, 0.0f};
  const float a_roll[3] = {0.36f, 0.0f, 0.0f}, a_pitch[3] = {0.0f, -0.36f, 0.0f};
  const float a_nan[3] = {0.0f, NAN, 0.0f}, a_yaw[3] = {0.0f, 0.0f, 1.0f + 0.36f};
  const float r_fast[3] = {0.0f, 0.0f, -3.01f}, r_inf[3] = {INFINITY, 0.0f, 0.0f};
  check_abort(a_roll, r0, SMC_IDENT_ABORT_ANGLE, 0.0f);
  check_abort(a_pitch, r0, SMC_IDENT_ABORT_ANGLE, 0.0f);
  check_abort(a_yaw, r0, SMC_IDENT_ABORT_ANGLE, 1.0f);
  check_abort(a_nan, r0, SMC_IDENT_ABORT_INPUT, 0.0f);
  const float a0[3] = {0.0f, 0.0f, 0.0f};
  check_abort(a0, r_fast, SMC_IDENT_ABORT_RATE, 0.0f);
  check_abort(a0, r_inf, SMC_IDENT_ABORT_INPUT, 0.0f);
}
END_TEST

/* Inside the bounds it does not abort: just under angle_max and rate_max,
 * and a yaw that wraps across +-pi from psi0 = 3.1 rad by 0.2 rad. */
START_TEST(test_no_abort_inside_bounds)
{
  struct smc_ident_config c = cfg_default();
  struct smc_ident s;
  ck_assert_int_eq(smc_ident_init(&s, &c), 0);
  smc_ident_start(&s, 3.1f);
  const float att[3] = {0.349f, -0.349f, -3.083185f}; /* 3.1 + 0.1 rad, wrapped */
  const float rates[3] = {2.99f, -2.99f, 2.99f};
  float exc[3];
  const uint32_t total = smc_ident_total_ticks(&c);
  for (uint32_t n = 0; n + 1u < total; n++) {
    CK_REQUIRE(smc_ident_step(&s, att, rates, exc) == SMC_IDENT_RUNNING, "tick %u: abort %d", n, s.abort);
  }
  ck_assert_int_eq(smc_ident_step(&s, att, rates, exc), SMC_IDENT_DONE);
  smc_ident_stop(&s);
  ck_assert_int_eq(smc_ident_step(&s, att, rates, exc), SMC_IDENT_IDLE);
}
END_TEST

static Suite *ident_suite(void)
{
  Suite *s = suite_create("smc_ident");
  TCase *tc = tcase_create("ident");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_config_refused);
  tcase_add_test(tc, test_prbs_maximal_length);
  tcase_add_test(tc, test_schedule_counts);
  tcase_add_test(tc, test_deterministic);
  tcase_add_test(tc, test_abort_conditions);
  tcase_add_test(tc, test_no_abort_inside_bounds);
  suite_add_tcase(s, tc);
  return s;
}

int main(void)
{
  return test_run_suite(ident_suite());
}
