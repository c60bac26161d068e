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
 * @file tests/core/test_math.c
 * @brief smc_math: signed powers (negative, zero, denormal, huge bases; odd
 *        symmetry; never NaN), sign/tanh switching, angle wrapping,
 *        finiteness check and the Euler kinematics of CONTROL_SPEC section 1.
 */

#include <float.h>
#include <math.h>

#include "smc_math.h"
#include "smc_ref.h"
#include "test_main.h"

/* Bases covering every regime of powf: zero, denormal, FLT_MIN-ish, normal, huge. */
static const float k_bases[] = {
  0.0f, 1.4e-45f, 1e-44f, 1e-40f, 1e-38f, 1.17549435e-38f, 1e-30f, 1e-20f, 1e-7f, 1e-3f,
  0.1f, 0.5f, 0.999f, 1.0f, 1.001f, 2.0f, 3.7f, 10.0f, 1e3f, 1e10f, 1e20f, 1e30f,
};

/* Exponents of the laws: r = beta/alpha, 2 - r, for the paper's 11/13 and others. */
static const float k_exps[] = {
  13.0f / 11.0f, 9.0f / 11.0f, 5.0f / 3.0f, 1.0f / 3.0f, 7.0f / 5.0f, 3.0f / 5.0f,
  9.0f / 7.0f, 5.0f / 7.0f, 1.0f, 2.0f, 0.5f,
};

START_TEST(test_sign)
{
  ck_assert(smc_signf(2.5f) == 1.0f);
  ck_assert(smc_signf(-1e-30f) == -1.0f);
  ck_assert(smc_signf(1.4e-45f) == 1.0f);   /* smallest denormal is positive */
  ck_assert(smc_signf(-1.4e-45f) == -1.0f);
  ck_assert(smc_signf(0.0f) == 0.0f);       /* sign(0) = 0, spec section 1 */
  ck_assert(smc_signf(-0.0f) == 0.0f);
  ck_assert(smc_signf(INFINITY) == 1.0f);
  ck_assert(smc_signf(-INFINITY) == -1.0f);
}
END_TEST

START_TEST(test_sig_pow_reference)
{
  for (size_t i = 0; i < sizeof(k_bases) / sizeof(k_bases[0]); i++) {
    for (size_t j = 0; j < sizeof(k_exps) / sizeof(k_exps[0]); j++) {
      for (int sgn = -1; sgn <= 1; sgn += 2) {
        float z = (float)sgn * k_bases[i];
        float a = k_exps[j];
        float got = smc_sig_powf(z, a);
        double ref = ref_sig((double)z, (double)a);
        char ctx[96];
        snprintf(ctx, sizeof ctx, "sig(%g)^%g", (double)z, (double)a);
        CK_REQUIRE(!isnan(got), "[%s] is NaN", ctx);
        if (fabs(ref) < 0.5 * (double)FLT_MAX) {
          CK_REQUIRE(isfinite(got), "[%s] = %g not finite", ctx, (double)got);
          /* powf, or expf(a logf|z|), loses about |a ln|z|| ulps; two denormal
           * units allow for the rounding of a result that underflows. */
          double lz = (z != 0.0f) ? fabs((double)a * log(fabs((double)z))) : 0.0;
          double tol = (4.0 + lz) * (double)FLT_EPSILON * fabs(ref) + 2.0 * 1.4012984643e-45;
          CK_CLOSE_CTX(got, ref, tol, ctx);
        }
        /* sign agreement, and a result that is a normal float must not vanish */
        CK_REQUIRE((double)got * (double)z >= 0.0, "[%s] = %g has the wrong sign", ctx,
                      (double)got);
        if (fabs(ref) >= (double)FLT_MIN) {
          CK_REQUIRE(got != 0.0f, "[%s] = 0, expected %g", ctx, ref);
        }
      }
    }
  }
}
END_TEST

START_TEST(test_sig_pow_zero_and_symmetry)
{
  for (size_t j = 0; j < sizeof(k_exps) / sizeof(k_exps[0]); j++) {
    float a = k_exps[j];
    CK_REQUIRE(smc_sig_powf(0.0f, a) == 0.0f, "sig(0)^%g != 0", (double)a);
    CK_REQUIRE(smc_sig_powf(-0.0f, a) == 0.0f, "sig(-0)^%g != 0", (double)a);
    /* |sig(1)^a| = 1 exactly: powf(1, a) is exact */
    ck_assert(smc_sig_powf(1.0f, a) == 1.0f);
    ck_assert(smc_sig_powf(-1.0f, a) == -1.0f);
    for (size_t i = 0; i < sizeof(k_bases) / sizeof(k_bases[0]); i++) {
      float z = k_bases[i];
      float p = smc_sig_powf(z, a), n = smc_sig_powf(-z, a);
      /* odd symmetry holds exactly: the magnitude is computed from |z| */
      CK_REQUIRE(n == -p, "sig(-%g)^%g = %g but sig(%g)^%g = %g", (double)z, (double)a,
                    (double)n, (double)z, (double)a, (double)p);
    }
  }
  /* monotone in z (a > 0): a sweep through denormals to huge values */
  for (size_t j = 0; j < sizeof(k_exps) / sizeof(k_exps[0]); j++) {
    float prev = smc_sig_powf(-1e30f, k_exps[j]);
    for (float z = -1e30f; z < 1e30f;) {
      float next_z = (z < 0.0f) ? ((z < -1e-40f) ? z * 0.5f : 0.0f) : ((z == 0.0f) ? 1e-40f : z * 2.0f);
      float v = smc_sig_powf(next_z, k_exps[j]);
      CK_REQUIRE(v >= prev, "sig^%g not monotone at %g", (double)k_exps[j], (double)next_z);
      prev = v;
      z = next_z;
    }
  }
}
END_TEST

START_TEST(test_switch)
{
  const float phis[] = {0.01f, 0.1f, 1.0f, 10.0f};
  const float sigmas[] = {0.0f, 1e-40f, 1e-6f, 0.05f, 0.3f, 1.0f, 2.5f, 20.0f, 1e30f};
  for (size_t i = 0; i < sizeof(sigmas) / sizeof(sigmas[0]); i++) {
    for (int sgn = -1; sgn <= 1; sgn += 2) {
      float s = (float)sgn * sigmas[i];
      float want_sign = (s > 0.0f) ? 1.0f : ((s < 0.0f) ? -1.0f : 0.0f);
      ck_assert(smc_switchf(SMC_SWITCH_SIGN, s, 1.0f) == want_sign);
      for (size_t j = 0; j < sizeof(phis) / sizeof(phis[0]); j++) {
        float got = smc_switchf(SMC_SWITCH_TANH, s, phis[j]);
        double ref = tanh((double)s / (double)phis[j]);
        CK_CLOSE(got, ref, 4.0 * (double)FLT_EPSILON * fabs(ref) + 1e-45);
        ck_assert(fabsf(got) <= 1.0f);
        ck_assert(smc_switchf(SMC_SWITCH_TANH, -s, phis[j]) == -got);
      }
    }
  }
  /* the boundary layer really is Phi: tanh(0.5 / 0.5) = tanh(1) */
  CK_CLOSE(smc_switchf(SMC_SWITCH_TANH, 0.5f, 0.5f), tanh(1.0), 1e-6);
}
END_TEST

START_TEST(test_wrap)
{
  const float vals[] = {0.0f, 0.5f, -0.5f, 3.0f, -3.0f, 3.2f, -3.2f, 6.0f, -6.0f, 7.0f, -7.0f,
                        9.5f, -9.5f, 100.0f, -100.0f, 999.9f, -999.9f, 12345.6f, -12345.6f,
                        SMC_PI, -SMC_PI, 2.0f * SMC_PI, -2.0f * SMC_PI};
  for (size_t i = 0; i < sizeof(vals) / sizeof(vals[0]); i++) {
    float x = vals[i];
    float w = smc_wrap_pi(x);
    char ctx[64];
    snprintf(ctx, sizeof ctx, "wrap(%.9g) = %.9g", (double)x, (double)w);
    CK_REQUIRE(w > -SMC_PI && w <= SMC_PI, "[%s] out of (-pi, pi]", ctx);
    /* same angle modulo 2 pi; a float 2 pi is off by ~1.7e-7, hence |x| in the tolerance */
    CK_CLOSE_CTX(ref_wrap((double)w - (double)x), 0.0, 1e-6 + 1e-7 * fabs((double)x), ctx);
  }
  /* the interval is half-open: -pi maps to +pi */
  ck_assert(smc_wrap_pi(-SMC_PI) > 3.0f);
  ck_assert(smc_wrap_pi(SMC_PI) > 3.0f);
  /* bounded work and a valid answer for any finite input */
  const float huge[] = {1e7f, -1e7f, 1e20f, -1e30f, FLT_MAX, -FLT_MAX, 1e-40f, -1e-40f};
  for (size_t i = 0; i < sizeof(huge) / sizeof(huge[0]); i++) {
    float w = smc_wrap_pi(huge[i]);
    CK_REQUIRE(isfinite(w) && w > -SMC_PI && w <= SMC_PI, "wrap(%g) = %g", (double)huge[i],
                  (double)w);
  }
  /* wrapping is the identity on (-pi, pi]: small yaw errors keep their
   * precision (a wrap via x + pi - pi would quantise them to ulp(pi)) */
  const float inside[] = {1e-40f, -1e-30f, 1e-7f, -2e-4f, 0.5f, -3.1f, 3.14159f};
  for (size_t i = 0; i < sizeof(inside) / sizeof(inside[0]); i++) {
    CK_CLOSE(smc_wrap_pi(inside[i]), inside[i], 2.0 * (double)FLT_EPSILON * fabs((double)inside[i]));
  }
}
END_TEST

START_TEST(test_all_finite)
{
  float v[6] = {0.0f, -1.0f, 1e30f, 1e-40f, -FLT_MAX, 3.0f};
  ck_assert(smc_all_finite(v, 6));
  ck_assert(smc_all_finite(v, 0));
  const float bad[] = {NAN, INFINITY, -INFINITY};
  for (int k = 0; k < 3; k++) {
    for (int i = 0; i < 6; i++) {
      float w[6];
      for (int j = 0; j < 6; j++) {
        w[j] = v[j];
      }
      w[i] = bad[k];
      CK_REQUIRE(!smc_all_finite(w, 6), "bad value %d at %d accepted", k, i);
      ck_assert(smc_all_finite(w, i)); /* only the first n are checked */
    }
  }
}
END_TEST

START_TEST(test_euler_kinematics)
{
  const float atts[][3] = {
    {0.0f, 0.0f, 0.0f},     {0.3f, -0.4f, 1.0f},  {-1.0f, 0.7f, -2.5f},
    {2.5f, 1.2f, 3.0f},     {-3.0f, -1.4f, 0.2f}, {0.1f, 1.5533f, 0.0f}, /* 89 deg */
  };
  const float rates[][3] = {
    {0.0f, 0.0f, 0.0f}, {0.5f, -0.7f, 0.9f}, {-2.0f, 1.5f, -0.3f}, {10.0f, -20.0f, 30.0f},
  };
  for (size_t i = 0; i < sizeof(atts) / sizeof(atts[0]); i++) {
    for (size_t j = 0; j < sizeof(rates) / sizeof(rates[0]); j++) {
      double att[3], pqr[3], ref[3], back[3];
      for (int k = 0; k < 3; k++) {
        att[k] = (double)atts[i][k];
        pqr[k] = (double)rates[j][k];
      }
      float xdot[3], pqr_back[3];
      smc_euler_rates_from_body(atts[i], rates[j], xdot);
      ref_euler_rates(att, pqr, ref);
      /* magnitude of the terms: p, (|q|+|r|) tan, (|q|+|r|)/cos */
      double qr = fabs(pqr[1]) + fabs(pqr[2]);
      double mag[3] = {fabs(pqr[0]) + qr * fabs(tan(att[1])), qr, qr / cos(att[1])};
      for (int k = 0; k < 3; k++) {
        char ctx[64];
        snprintf(ctx, sizeof ctx, "att %zu rates %zu xdot[%d]", i, j, k);
        /* tan/cos near 89 deg amplify the float error of theta itself */
        double cond = 1.0 + fabs(tan(att[1])) * fabs(tan(att[1]));
        CK_CLOSE_CTX(xdot[k], ref[k], 1e-6 * cond * mag[k] + 1e-12, ctx);
      }
      /* and back: omega = M(x) xdot reproduces the body rates */
      smc_body_rates_from_euler(atts[i], xdot, pqr_back);
      double xd[3] = {(double)xdot[0], (double)xdot[1], (double)xdot[2]};
      ref_body_rates(att, xd, back);
      for (int k = 0; k < 3; k++) {
        double m2 = fabs(xd[0]) + fabs(xd[1]) + fabs(xd[2]);
        CK_CLOSE(pqr_back[k], back[k], 1e-6 * m2 + 1e-12);
        CK_CLOSE(pqr_back[k], pqr[k], 1e-5 * (m2 + mag[0]) + 1e-12);
      }
    }
  }
}
END_TEST

static Suite *math_suite(void)
{
  Suite *s = suite_create("smc_math");
  TCase *tc = tcase_create("math");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_sign);
  tcase_add_test(tc, test_sig_pow_reference);
  tcase_add_test(tc, test_sig_pow_zero_and_symmetry);
  tcase_add_test(tc, test_switch);
  tcase_add_test(tc, test_wrap);
  tcase_add_test(tc, test_all_finite);
  tcase_add_test(tc, test_euler_kinematics);
  suite_add_tcase(s, tc);
  return s;
}

int main(void)
{
  return test_run_suite(math_suite());
}
