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
 * @file tests/core/test_slope.c
 * @brief SVNTSMC slope function (CONTROL_SPEC 4.3, paper Eq. 32): every row
 *        of the f0 table with its boundaries, f(t)/fdot(t) against the
 *        closed form, monotonicity, bounds, limit 1, fdot against finite
 *        differences, tick saturation.
 */

#include <float.h>
#include <math.h>
#include <stdint.h>

#include "smc_slope.h"
#include "smc_ref.h"
#include "test_main.h"

static const float R_PAPER = 13.0f / 11.0f;

/* Row 1: e(0) = 0 -> 1, whatever edot (including edot = 0, the 0/0 case). */
START_TEST(test_f0_row_e_zero)
{
  const float edots[] = {0.0f, -0.0f, 1.0f, -3.0f, 1e-40f, 50.0f};
  for (size_t i = 0; i < sizeof(edots) / sizeof(edots[0]); i++) {
    ck_assert(smc_slope_f0(0.0f, edots[i], 0.5f, R_PAPER, 0.1f, 10.0f) == 1.0f);
    ck_assert(smc_slope_f0(-0.0f, edots[i], 0.5f, R_PAPER, 0.1f, 10.0f) == 1.0f);
  }
}
END_TEST

/* Row 2: f0_raw not finite -> f_max: a step from rest (edot = 0, e != 0), either sign. */
START_TEST(test_f0_row_not_finite)
{
  const float es[] = {0.1745f, -0.1745f, 1e-30f, -2.0f, 1e-40f};
  for (size_t i = 0; i < sizeof(es) / sizeof(es[0]); i++) {
    CK_REQUIRE(smc_slope_f0(es[i], 0.0f, 0.5f, R_PAPER, 0.1f, 10.0f) == 10.0f, "e %g",
                  (double)es[i]);
    ck_assert(smc_slope_f0(es[i], -0.0f, 0.5f, R_PAPER, 0.1f, 10.0f) == 10.0f);
    ck_assert(smc_slope_f0(es[i], 0.0f, 0.5f, R_PAPER, 0.2f, 3.5f) == 3.5f);
  }
  /* shrinking error with an edot so small that sig(edot)^r underflows:
   * f0_raw = +inf (or a huge positive number) -> f_max either way */
  ck_assert(smc_slope_f0(1.0f, -1e-38f, 0.5f, R_PAPER, 0.1f, 10.0f) == 10.0f);
  ck_assert(smc_slope_f0(-1.0f, 1.4e-45f, 0.5f, R_PAPER, 0.1f, 10.0f) == 10.0f);
}
END_TEST

/* Row 3: f0_raw <= 0 (error growing: e and edot of the same sign) -> 1. */
START_TEST(test_f0_row_growing)
{
  const float cases[][2] = {{0.1f, 0.5f}, {-0.1f, -0.5f}, {2.0f, 1e-3f}, {-1e-6f, -40.0f},
                            {3.0f, 30.0f}, {1e-30f, 1.0f}};
  for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
    CK_REQUIRE(smc_slope_f0(cases[i][0], cases[i][1], 0.5f, R_PAPER, 0.1f, 10.0f) == 1.0f,
                  "e %g edot %g", (double)cases[i][0], (double)cases[i][1]);
  }
}
END_TEST

/* Row 4: clamp(f0_raw, f_min, f_max), with the boundaries hit exactly.
 * With xi = 1 and |edot| = 1, sig(edot)^r = +-1 exactly, so f0_raw = |e|
 * exactly in float whatever the implementation's operation order. */
START_TEST(test_f0_row_clamp)
{
  const float f_min = 0.1f, f_max = 10.0f;
  struct {
    float e, edot, want;
  } cases[] = {
    {0.1f, -1.0f, 0.1f},     /* f0_raw = f_min exactly */
    {-0.1f, 1.0f, 0.1f},
    {10.0f, -1.0f, 10.0f},   /* f0_raw = f_max exactly */
    {-10.0f, 1.0f, 10.0f},
    {0.05f, -1.0f, 0.1f},    /* below f_min -> f_min */
    {1e-20f, -1.0f, 0.1f},
    {12.0f, -1.0f, 10.0f},   /* above f_max -> f_max */
    {1e20f, -1.0f, 10.0f},
    {0.5f, -1.0f, 0.5f},     /* interior: f0 = f0_raw (state on the surface) */
    {3.25f, -1.0f, 3.25f},
    {1.0f, -1.0f, 1.0f},
  };
  for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
    float got = smc_slope_f0(cases[i].e, cases[i].edot, 1.0f, R_PAPER, f_min, f_max);
    CK_REQUIRE(got == cases[i].want, "e %g edot %g: f0 %.9g want %.9g", (double)cases[i].e,
                  (double)cases[i].edot, (double)got, (double)cases[i].want);
  }
  /* general interior values against the double closed form */
  const float es[] = {0.01f, 0.1745f, 0.5f, 1.3f};
  const float eds[] = {0.02f, 0.3f, 1.7f, 6.0f, 45.0f};
  const float xis[] = {0.2f, 0.5f, 2.0f};
  const float rs[] = {13.0f / 11.0f, 7.0f / 5.0f, 5.0f / 3.0f};
  for (size_t a = 0; a < 4; a++) {
    for (size_t b = 0; b < 5; b++) {
      for (size_t x = 0; x < 3; x++) {
        for (size_t r = 0; r < 3; r++) {
          for (int sg = -1; sg <= 1; sg += 2) {
            float e = (float)sg * es[a], ed = -(float)sg * eds[b];
            float got = smc_slope_f0(e, ed, xis[x], rs[r], f_min, f_max);
            double ref = ref_f0((double)e, (double)ed, (double)xis[x], (double)rs[r],
                                (double)f_min, (double)f_max);
            CK_CLOSE(got, ref, 2e-6 * ref);
            ck_assert(got >= f_min && got <= f_max);
          }
        }
      }
    }
  }
}
END_TEST

/* Any finite input gives a finite f0 in [f_min, f_max] (or 1). */
START_TEST(test_f0_always_valid)
{
  const float vals[] = {0.0f, -0.0f, 1.4e-45f, -1e-40f, 1e-38f, -1e-7f, 0.3f, -2.0f, 1e10f,
                        -1e30f, FLT_MAX, -FLT_MAX};
  const size_t n = sizeof(vals) / sizeof(vals[0]);
  for (size_t i = 0; i < n; i++) {
    for (size_t j = 0; j < n; j++) {
      float got = smc_slope_f0(vals[i], vals[j], 0.5f, R_PAPER, 0.1f, 10.0f);
      CK_REQUIRE(isfinite(got) && got >= 0.1f && got <= 10.0f, "e %g edot %g: f0 %g",
                    (double)vals[i], (double)vals[j], (double)got);
    }
  }
}
END_TEST

/* f(t), fdot(t) from arming, against Eq. 32 in double; monotone; bounded; -> 1. */
START_TEST(test_slope_trajectory)
{
  const float f0s[] = {0.1f, 0.37f, 1.0f, 2.0f, 10.0f};
  const float taus[] = {1.0f, 0.3f, 2.5f};
  const float dts[] = {0.002f, 0.01f};
  for (size_t a = 0; a < 5; a++) {
    for (size_t b = 0; b < 3; b++) {
      for (size_t c = 0; c < 2; c++) {
        float f0 = f0s[a], tau = taus[b], dt = dts[c];
        struct smc_slope s;
        smc_slope_arm(&s, f0);
        float f, fdot, f_prev = f0;
        smc_slope_eval(&s, dt, tau, &f, &fdot);
        /* the arming tick: f = f0 exactly, fdot = (1 - f0) / tau_f */
        CK_REQUIRE(f == f0, "f at arming %.9g != f0 %.9g", (double)f, (double)f0);
        CK_CLOSE(fdot, (1.0 - (double)f0) / (double)tau, 1e-6 * fabs(1.0 - (double)f0) / (double)tau);
        /* 12 time constants: tanh(12) = 1 - 7.6e-11, f is 1 to float precision */
        uint32_t n_end = (uint32_t)(12.0f * tau / dt);
        double lo = fmin((double)f0, 1.0), hi = fmax((double)f0, 1.0);
        for (uint32_t n = 1; n <= n_end; n++) {
          smc_slope_advance(&s, dt, tau);
          smc_slope_eval(&s, dt, tau, &f, &fdot);
          double fr, fdr;
          ref_slope((double)f0, (double)n * (double)dt, (double)tau, &fr, &fdr);
          char ctx[80];
          snprintf(ctx, sizeof ctx, "f0 %g tau %g dt %g tick %u", (double)f0, (double)tau,
                   (double)dt, n);
          CK_CLOSE_CTX(f, fr, 2e-6 * hi, ctx);
          CK_CLOSE_CTX(fdot, fdr, 2e-6 * fabs(1.0 - (double)f0) / (double)tau + 1e-9, ctx);
          CK_REQUIRE(f > 0.0f && (double)f >= lo - 1e-6 * hi && (double)f <= hi + 1e-6 * hi,
                        "[%s] f = %g outside [%g, %g]", ctx, (double)f, lo, hi);
          /* monotone from f0 towards 1 (non-strict: float plateaus near 1) */
          if (f0 < 1.0f) {
            CK_REQUIRE(f >= f_prev, "[%s] f decreased %g -> %g", ctx, (double)f_prev, (double)f);
            ck_assert(fdot >= 0.0f);
          } else {
            CK_REQUIRE(f <= f_prev, "[%s] f increased %g -> %g", ctx, (double)f_prev, (double)f);
            ck_assert(fdot <= 0.0f);
          }
          f_prev = f;
        }
        /* tends to 1 */
        CK_CLOSE(f, 1.0, 2e-6 * hi);
        CK_CLOSE(fdot, 0.0, 1e-8 * fabs(1.0 - (double)f0) / (double)tau + 1e-9);
      }
    }
  }
}
END_TEST

/* fdot is the derivative of f: central differences of the ticks, where the
 * tolerance is float rounding of f (8 ulp of max(f0,1) over 2 dt) plus the
 * truncation f''' dt^2 / 6 (|f'''| <= 2 |1 - f0| / tau^3). */
START_TEST(test_slope_fdot_finite_difference)
{
  const float f0s[] = {0.1f, 0.5f, 3.0f, 10.0f};
  const float dt = 0.002f, tau = 1.0f;
  for (size_t a = 0; a < 4; a++) {
    struct smc_slope s;
    smc_slope_arm(&s, f0s[a]);
    float f_hist[3], fd_hist[3];
    double hi = fmax((double)f0s[a], 1.0);
    double tol = 8.0 * (double)FLT_EPSILON * hi / (2.0 * (double)dt) +
                 2.0 * fabs(1.0 - (double)f0s[a]) * (double)dt * (double)dt / 6.0;
    for (uint32_t n = 0; n < 3000; n++) {
      float f, fdot;
      smc_slope_eval(&s, dt, tau, &f, &fdot);
      f_hist[n % 3] = f;
      fd_hist[n % 3] = fdot;
      if (n >= 2) {
        double cd = ((double)f_hist[n % 3] - (double)f_hist[(n + 1) % 3]) / (2.0 * (double)dt);
        CK_CLOSE(fd_hist[(n + 2) % 3], cd, tol);
      }
      smc_slope_advance(&s, dt, tau);
    }
  }
}
END_TEST

/* The tick counter saturates: no wrap back to f0 after 2^32 ticks. */
START_TEST(test_slope_no_wrap)
{
  struct smc_slope s;
  smc_slope_arm(&s, 10.0f);
  s.ticks = UINT32_MAX - 2u;
  for (int i = 0; i < 6; i++) {
    smc_slope_advance(&s, 0.002f, 1.0f);
    CK_REQUIRE(s.ticks >= UINT32_MAX - 2u, "ticks wrapped to %u", s.ticks);
    float f, fdot;
    smc_slope_eval(&s, 0.002f, 1.0f, &f, &fdot);
    CK_CLOSE(f, 1.0, 1e-5);
    CK_CLOSE(fdot, 0.0, 1e-6);
  }
  /* a long run from arming also ends at f = 1 */
  smc_slope_arm(&s, 0.1f);
  for (uint32_t n = 0; n < 200000; n++) {
    smc_slope_advance(&s, 0.002f, 1.0f);
  }
  float f, fdot;
  smc_slope_eval(&s, 0.002f, 1.0f, &f, &fdot);
  CK_CLOSE(f, 1.0, 1e-6);
  CK_CLOSE(fdot, 0.0, 1e-9);
  /* re-arming restarts the clock */
  smc_slope_arm(&s, 4.0f);
  smc_slope_eval(&s, 0.002f, 1.0f, &f, &fdot);
  ck_assert(f == 4.0f);
  CK_CLOSE(fdot, -3.0, 1e-6);
}
END_TEST

static Suite *slope_suite(void)
{
  Suite *s = suite_create("smc_slope");
  TCase *tc = tcase_create("slope");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_f0_row_e_zero);
  tcase_add_test(tc, test_f0_row_not_finite);
  tcase_add_test(tc, test_f0_row_growing);
  tcase_add_test(tc, test_f0_row_clamp);
  tcase_add_test(tc, test_f0_always_valid);
  tcase_add_test(tc, test_slope_trajectory);
  tcase_add_test(tc, test_slope_fdot_finite_difference);
  tcase_add_test(tc, test_slope_no_wrap);
  suite_add_tcase(s, tc);
  return s;
}

int main(void)
{
  return test_run_suite(slope_suite());
}
