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
 * @file tests/core/test_units.c
 * @brief smc_units.h: every float constant is its double rounded to float,
 *        the values against libm and their definitions (pi = 4 atan 1,
 *        500 Hz x 0.002 s = 1), and the double wrap to (-pi, pi]: range,
 *        congruence modulo 2 pi, atan2(sin, cos), the -pi -> +pi convention
 *        of the float smc_wrap_pi, non-finite input.
 */

#include <float.h>
#include <string.h>

#include "smc_math.h"
#include "smc_units.h"
#include "test_main.h"

START_TEST(constants)
{
  const double pi = 4.0 * atan(1.0);
  ck_assert(SMC_PI_D == pi);
  ck_assert(SMC_PI == (float)pi);
  CK_CLOSE(SMC_DEG2RAD_D * 180.0, pi, 2.0 * DBL_EPSILON * pi);
  ck_assert(SMC_DEG2RAD == (float)SMC_DEG2RAD_D);
  CK_CLOSE(SMC_RAD2DEG_D * SMC_DEG2RAD_D, 1.0, 2.0 * DBL_EPSILON);
  ck_assert(SMC_PERIOD_S_D * (double)SMC_RATE_HZ == 1.0);
  ck_assert(SMC_PERIOD_S == (float)SMC_PERIOD_S_D);
  ck_assert(SMC_PERIOD_S * (float)SMC_RATE_HZ == 1.0f);
}
END_TEST

/* Range, congruence and agreement with atan2(sin a, cos a) over a grid
 * that crosses many odd multiples of pi, densely around them. */
START_TEST(wrap_d_range_and_value)
{
  for (int k = -40; k <= 40; k++) {
    for (int j = -200; j <= 200; j++) {
      const double a = (2.0 * k + 1.0) * SMC_PI_D + (double)j * 1e-3 * (1.0 + 1e-6 * k);
      const double w = smc_wrap_pi_d(a);
      char ctx[80];
      snprintf(ctx, sizeof ctx, "wrap_d(%.17g) = %.17g", a, w);
      CK_REQUIRE(w > -SMC_PI_D && w <= SMC_PI_D, "[%s] out of (-pi, pi]", ctx);
      const double turns = (a - w) / (2.0 * SMC_PI_D);
      CK_CLOSE_CTX(turns, nearbyint(turns), 1e-12, ctx);
      double ref = atan2(sin(a), cos(a)); /* independent, [-pi, pi] */
      if (ref - w > SMC_PI_D) {
        ref -= 2.0 * SMC_PI_D;
      } else if (w - ref > SMC_PI_D) {
        ref += 2.0 * SMC_PI_D;
      }
      CK_CLOSE_CTX(w, ref, 1e-12, ctx);
    }
  }
  const double huge[] = { 1e9, -1e9, 1e15, -1e15, DBL_MAX, -DBL_MAX };
  for (size_t i = 0; i < sizeof(huge) / sizeof(huge[0]); i++) {
    const double w = smc_wrap_pi_d(huge[i]);
    CK_REQUIRE(isfinite(w) && w > -SMC_PI_D && w <= SMC_PI_D, "wrap_d(%g) = %g", huge[i], w);
  }
}
END_TEST

/* smc_wrap_pi_d()'s fast path (no fmod when a + pi is in (0, 2 pi)) gives
 * the fmod formula's double bit for bit: a dense sweep of [-20, 20] rad, the
 * values next to the fast path's bounds (a + pi at 0 and at 2 pi), signed
 * zeros, tiny and huge values, infinities and NaN, against that formula
 * written out here. */
static double wrap_d_fmod_formula(double a)
{
  if (!isfinite(a)) {
    return a;
  }
  double w = fmod(a + SMC_PI_D, 2.0 * SMC_PI_D);
  if (w <= 0.0) {
    w += 2.0 * SMC_PI_D;
  }
  return w - SMC_PI_D;
}

START_TEST(wrap_d_fast_path_same_bits)
{
  double edge[] = { 0.0, -0.0, SMC_PI_D, -SMC_PI_D, 3.0 * SMC_PI_D, -3.0 * SMC_PI_D, 1e-300, -1e-300,
                    5e-324, 1e300, -1e300, INFINITY, -INFINITY, NAN, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
  const size_t n_fixed = 14;
  const double b[4] = { SMC_PI_D, -SMC_PI_D, 3.0 * SMC_PI_D, -3.0 * SMC_PI_D };
  for (int i = 0; i < 4; i++) {
    edge[n_fixed + 2 * (size_t)i] = nextafter(b[i], INFINITY);
    edge[n_fixed + 2 * (size_t)i + 1] = nextafter(b[i], -INFINITY);
  }
  long fast = 0, differ = 0;
  double bad_a = 0.0, bad_w0 = 0.0, bad_w1 = 0.0;
  /* one assertion after the sweep (check's per-assertion bookkeeping would
   * dominate 4 million of them): every value, the first difference named */
  for (long k = -2000000; k <= 2000000 + (long)(sizeof edge / sizeof edge[0]); k++) {
    const double a = (k <= 2000000) ? 1e-5 * (double)k : edge[k - 2000001];
    const double w0 = wrap_d_fmod_formula(a), w1 = smc_wrap_pi_d(a);
    if (memcmp(&w0, &w1, sizeof w0) != 0 && differ++ == 0) {
      bad_a = a;
      bad_w0 = w0;
      bad_w1 = w1;
    }
    fast += (fabs(a) < SMC_PI_D);
  }
  ck_assert_msg(differ == 0, "%ld values differ, first wrap_d(%.17g): %.17g, the formula %.17g", differ, bad_a,
                bad_w1, bad_w0);
  ck_assert_int_gt(fast, 600000); /* the sweep covers the fast path, not only the fmod one */
}
END_TEST

/* The convention of the float smc_wrap_pi: -pi and +pi both map to +pi,
 * values inside come back (to rounding), non-finite values stay. */
START_TEST(wrap_d_convention)
{
  ck_assert(smc_wrap_pi_d(-SMC_PI_D) == SMC_PI_D);
  ck_assert(smc_wrap_pi_d(SMC_PI_D) == SMC_PI_D);
  ck_assert(smc_wrap_pi_d(3.0 * SMC_PI_D) > 3.0);
  ck_assert(smc_wrap_pi_d(-3.0 * SMC_PI_D) > 3.0);
  ck_assert(smc_wrap_pi(-SMC_PI) > 3.0f && smc_wrap_pi(SMC_PI) > 3.0f);
  for (int j = -300; j <= 300; j++) {
    const float x = (float)j * 0.01f;
    const double w = smc_wrap_pi_d((double)x);
    CK_CLOSE(w, (double)x, 4.0 * DBL_EPSILON);
    ck_assert(smc_wrap_pi(x) == x);
  }
  ck_assert(smc_wrap_pi_d(0.0) == 0.0);
  ck_assert(isnan(smc_wrap_pi_d(NAN)));
  ck_assert(smc_wrap_pi_d(HUGE_VAL) == HUGE_VAL);
  ck_assert(smc_wrap_pi_d(-HUGE_VAL) == -HUGE_VAL);
}
END_TEST

static Suite *units_suite(void)
{
  Suite *s = suite_create("units");
  TCase *tc = tcase_create("units");
  tcase_add_test(tc, constants);
  tcase_add_test(tc, wrap_d_range_and_value);
  tcase_add_test(tc, wrap_d_convention);
  tcase_add_test(tc, wrap_d_fast_path_same_bits);
  tcase_set_timeout(tc, 60); /* the 4-million-value sweep, under qemu and the sanitizers too */
  suite_add_tcase(s, tc);
  return s;
}

int main(void)
{
  return test_run_suite(units_suite());
}
