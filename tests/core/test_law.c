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
 * @file tests/core/test_law.c
 * @brief The three single-axis laws (CONTROL_SPEC 4.1-4.3) and the model
 *        inversion (section 4) against the closed forms evaluated in double.
 */

#include <float.h>
#include <math.h>

#include "smc_surface.h"
#include "smc_inversion.h"
#include "smc_ref.h"
#include "test_main.h"

/* float rounding allowance relative to the magnitude of the terms (a few
 * tens of float ulps: powf/tanhf are within ~1-2 ulp, a law is ~15 ops) */
#define LAW_RTOL 1e-5

static const struct smc_axis_gains k_gain_sets[] = {
  {11, 13, 0.5f, 6.0f, 5.0f, 30.0f, 0.02f, 200.0f}, /* the paper's */
  {5, 7, 0.4f, 8.0f, 3.0f, 30.0f, 0.02f, 200.0f},
  {7, 9, 1.0f, 10.0f, 8.0f, 30.0f, 0.02f, 200.0f},
  {3, 5, 0.3f, 4.0f, 3.0f, 30.0f, 0.02f, 200.0f},
  {9, 17, 2.0f, 0.5f, 0.7f, 30.0f, 0.02f, 200.0f},
};
#define N_GAINS (sizeof(k_gain_sets) / sizeof(k_gain_sets[0]))

/* e, edot, xddot_d, f, fdot: hand-picked, both signs, away from edot = 0
 * except where listed, with f/fdot consistent with some f0 (fdot has the
 * sign of 1 - f) */
static const float k_states[][5] = {
  {0.1745f, 0.0f, 0.0f, 10.0f, -9.0f},    /* step from rest, f0 = f_max */
  {-0.1745f, 0.0f, 0.0f, 10.0f, -9.0f},
  {0.3f, -0.8f, 0.0f, 1.0f, 0.0f},
  {-0.3f, 0.8f, 1.5f, 0.4f, 0.6f},
  {0.05f, 2.0f, -3.0f, 2.5f, -1.2f},
  {-1.2f, -4.0f, 20.0f, 0.1f, 0.9f},
  {2.0f, 0.01f, 0.0f, 6.0f, -0.5f},
  {-0.01f, -0.02f, -0.5f, 1.3f, -0.1f},
  {1e-4f, 3e-3f, 0.0f, 0.7f, 0.05f},
  {3.0f, -40.0f, 100.0f, 1.0f, 0.0f},
  {-0.7f, 12.0f, -7.0f, 9.0f, -1e-3f},
};
#define N_STATES (sizeof(k_states) / sizeof(k_states[0]))

static const enum smc_law k_laws[] = {SMC_LAW_SMC, SMC_LAW_NTSMC, SMC_LAW_SVNTSMC, SMC_LAW_SVNTSMC_FA};
#define N_LAWS (sizeof(k_laws) / sizeof(k_laws[0]))
static const enum smc_switch k_sws[] = {SMC_SWITCH_SIGN, SMC_SWITCH_TANH};

START_TEST(test_coeffs)
{
  for (size_t g = 0; g < N_GAINS; g++) {
    struct smc_axis_coeffs c;
    smc_axis_coeffs_from_gains(&k_gain_sets[g], &c);
    struct ref_axis a = ref_axis_from_gains(&k_gain_sets[g]);
    CK_CLOSE(c.xi, a.xi, 0.0);
    CK_CLOSE(c.mu, a.mu, 0.0);
    CK_CLOSE(c.lambda, a.lambda, 0.0);
    CK_CLOSE(c.r, a.r, 2e-7 * a.r);
    /* 2 - r inherits the absolute rounding of r (up to 1 ulp of 2) */
    CK_CLOSE(c.two_minus_r, 2.0 - a.r, 2.4e-7 + 4e-7 * (2.0 - a.r));
    /* k = alpha / (xi beta) = 1 / (xi r) */
    CK_CLOSE(c.k, a.k, 4e-7 * a.k);
  }
}
END_TEST

/* Every law, both switches, every gain set, every state: sigma and v. */
START_TEST(test_law_reference)
{
  for (size_t g = 0; g < N_GAINS; g++) {
    struct smc_axis_coeffs c;
    smc_axis_coeffs_from_gains(&k_gain_sets[g], &c);
    struct ref_axis a = ref_axis_from_gains(&k_gain_sets[g]);
    for (size_t l = 0; l < N_LAWS; l++) {
      for (size_t w = 0; w < 2; w++) {
        for (int pb = 0; pb < 3; pb++) {
          float phi_bl = (pb == 0) ? 1.0f : ((pb == 1) ? 0.2f : 5.0f);
          for (size_t i = 0; i < N_STATES; i++) {
            const float *st = k_states[i];
            float sigma = NAN;
            float f = ref_has_slope(k_laws[l]) ? st[3] : 1.0f;
            float fdot = ref_has_slope(k_laws[l]) ? st[4] : 0.0f;
            float v = smc_law_axis(k_laws[l], k_sws[w], phi_bl, &c, st[0], st[1], st[2], f, fdot,
                                   &sigma);
            struct ref_law o = ref_law_axis(k_laws[l], k_sws[w], (double)phi_bl, &a, (double)st[0],
                                            (double)st[1], (double)st[2], (double)f, (double)fdot);
            char ctx[128];
            snprintf(ctx, sizeof ctx, "gains %zu law %d sw %d Phi %g state %zu", g,
                     (int)k_laws[l], (int)k_sws[w], (double)phi_bl, i);
            CK_CLOSE_CTX(sigma, o.sigma, LAW_RTOL * o.sigma_mag + 1e-30, ctx);
            /* sign(sigma) is discontinuous: only states whose sigma is clearly
             * away from 0 compare v for the sign switch */
            if (k_sws[w] == SMC_SWITCH_SIGN && fabs(o.sigma) <= 1e-4 * o.sigma_mag) {
              continue;
            }
            CK_CLOSE_CTX(v, o.v, LAW_RTOL * o.v_mag + 1e-30, ctx);
          }
        }
      }
    }
  }
}
END_TEST

/* States built so that sigma is exactly 0 in float: sign(0) = 0 must drop the switching term. */
START_TEST(test_law_on_surface)
{
  struct smc_axis_gains gg = {11, 13, 0.5f, 6.0f, 5.0f, 30.0f, 0.02f, 200.0f};
  struct smc_axis_coeffs c;
  smc_axis_coeffs_from_gains(&gg, &c);
  double k = 11.0 / (0.5 * 13.0);
  for (size_t l = 0; l < N_LAWS; l++) {
    for (size_t w = 0; w < 2; w++) {
      float sigma = NAN;
      /* origin: sigma = 0, v = xddot_d exactly, every law */
      float v = smc_law_axis(k_laws[l], k_sws[w], 1.0f, &c, 0.0f, 0.0f, 2.5f, 1.0f, 0.0f, &sigma);
      CK_REQUIRE(sigma == 0.0f && v == 2.5f, "law %d sw %d at origin: sigma %g v %g",
                    (int)k_laws[l], (int)k_sws[w], (double)sigma, (double)v);
      v = smc_law_axis(k_laws[l], k_sws[w], 1.0f, &c, -0.0f, -0.0f, 0.0f, 1.0f, 0.0f, &sigma);
      ck_assert(sigma == 0.0f && v == 0.0f);
    }
  }
  /* NTSMC: e = 0.5, edot = -1: sigma = 0.5 + 0.5 sig(-1)^r = 0 exactly;
   * v = xddot_d - k (sig(-1)^(2-r) + mu sign(0)) = xddot_d + k */
  for (size_t w = 0; w < 2; w++) {
    float sigma = NAN;
    float v = smc_law_axis(SMC_LAW_NTSMC, k_sws[w], 1.0f, &c, 0.5f, -1.0f, 0.25f, 1.0f, 0.0f,
                           &sigma);
    CK_REQUIRE(sigma == 0.0f, "sigma = %g", (double)sigma);
    CK_CLOSE(v, 0.25 + k, 1e-6 * k);
    /* SVNTSMC, e = 1, edot = -1, f = 2, fdot = -1: sigma = 1 + 2 0.5 (-1) = 0 exactly */
    v = smc_law_axis(SMC_LAW_SVNTSMC, k_sws[w], 1.0f, &c, 1.0f, -1.0f, 0.0f, 2.0f, -1.0f, &sigma);
    CK_REQUIRE(sigma == 0.0f, "sigma = %g", (double)sigma);
    /* v = -(k/2) [ -1 + 0.5 (-1)(-1) + 0 ] = k/4 */
    CK_CLOSE(v, k / 4.0, 1e-6 * k);
  }
  /* SMC: e = 0.25, edot = -1.25 (lambda 5): sigma = 0 exactly, v = xddot_d + 5 * 1.25 */
  for (size_t w = 0; w < 2; w++) {
    float sigma = NAN;
    float v = smc_law_axis(SMC_LAW_SMC, k_sws[w], 1.0f, &c, 0.25f, -1.25f, 0.5f, 1.0f, 0.0f, &sigma);
    CK_REQUIRE(sigma == 0.0f, "sigma = %g", (double)sigma);
    CK_CLOSE(v, 0.5 + 5.0 * 1.25, 1e-6 * 7.0);
  }
}
END_TEST

/* The paper's typo corrected (spec 4.2): xddot_d enters v unscaled by k. */
START_TEST(test_law_feedforward_unscaled)
{
  for (size_t g = 0; g < N_GAINS; g++) {
    struct smc_axis_coeffs c;
    smc_axis_coeffs_from_gains(&k_gain_sets[g], &c);
    for (size_t l = 0; l < N_LAWS; l++) {
      for (size_t i = 0; i < N_STATES; i++) {
        const float *st = k_states[i];
        float s0, s1;
        float v0 = smc_law_axis(k_laws[l], SMC_SWITCH_TANH, 1.0f, &c, st[0], st[1], 0.0f, st[3],
                                st[4], &s0);
        float v1 = smc_law_axis(k_laws[l], SMC_SWITCH_TANH, 1.0f, &c, st[0], st[1], 3.0f, st[3],
                                st[4], &s1);
        ck_assert(s0 == s1); /* sigma does not depend on the feedforward */
        CK_CLOSE(v1 - v0, 3.0, 1e-5 * (fabs((double)v0) + 3.0));
      }
    }
  }
}
END_TEST

/* Odd symmetry: (e, edot, xddot_d) -> -(...) flips sigma and v. */
START_TEST(test_law_odd)
{
  for (size_t g = 0; g < N_GAINS; g++) {
    struct smc_axis_coeffs c;
    smc_axis_coeffs_from_gains(&k_gain_sets[g], &c);
    for (size_t l = 0; l < N_LAWS; l++) {
      for (size_t w = 0; w < 2; w++) {
        for (size_t i = 0; i < N_STATES; i++) {
          const float *st = k_states[i];
          float sp, sn;
          float vp = smc_law_axis(k_laws[l], k_sws[w], 1.0f, &c, st[0], st[1], st[2], st[3], st[4],
                                  &sp);
          float vn = smc_law_axis(k_laws[l], k_sws[w], 1.0f, &c, -st[0], -st[1], -st[2], st[3],
                                  st[4], &sn);
          CK_CLOSE(sn, -sp, 1e-6 * fabs((double)sp) + 1e-30);
          CK_CLOSE(vn, -vp, 1e-6 * fabs((double)vp) + 1e-30);
        }
      }
    }
  }
}
END_TEST

/* SVNTSMC with f = 1, fdot = 0 is NTSMC; NTSMC ignores f and fdot. */
START_TEST(test_law_sv_reduces_to_nt)
{
  for (size_t g = 0; g < N_GAINS; g++) {
    struct smc_axis_coeffs c;
    smc_axis_coeffs_from_gains(&k_gain_sets[g], &c);
    for (size_t i = 0; i < N_STATES; i++) {
      const float *st = k_states[i];
      float s1, s2, s3;
      float v1 = smc_law_axis(SMC_LAW_NTSMC, SMC_SWITCH_TANH, 1.0f, &c, st[0], st[1], st[2], 1.0f,
                              0.0f, &s1);
      float v2 = smc_law_axis(SMC_LAW_SVNTSMC, SMC_SWITCH_TANH, 1.0f, &c, st[0], st[1], st[2],
                              1.0f, 0.0f, &s2);
      float v3 = smc_law_axis(SMC_LAW_NTSMC, SMC_SWITCH_TANH, 1.0f, &c, st[0], st[1], st[2], 7.0f,
                              -3.0f, &s3);
      CK_CLOSE(s2, s1, 1e-6 * fabs((double)s1) + 1e-30);
      CK_CLOSE(v2, v1, 1e-6 * fabs((double)v1) + 1e-30);
      CK_REQUIRE(s3 == s1 && v3 == v1, "NTSMC used f/fdot: %g %g vs %g %g", (double)s3,
                    (double)v3, (double)s1, (double)v1);
    }
  }
}
END_TEST

/* The full-authority variant: the paper's SVNTSMC with the switching term
 * multiplied by f, i.e. v_fa - v_sv = -k mu s(sigma) (1 - 1/f) exactly in
 * real arithmetic; the same sigma; with f = 1, fdot = 0 it is NTSMC. */
START_TEST(test_law_svntsmc_fa)
{
  for (size_t g = 0; g < N_GAINS; g++) {
    struct smc_axis_coeffs c;
    smc_axis_coeffs_from_gains(&k_gain_sets[g], &c);
    struct ref_axis a = ref_axis_from_gains(&k_gain_sets[g]);
    for (size_t i = 0; i < N_STATES; i++) {
      const float *st = k_states[i];
      float s_sv, s_fa, s_nt, s_fa1;
      float v_sv = smc_law_axis(SMC_LAW_SVNTSMC, SMC_SWITCH_TANH, 1.0f, &c, st[0], st[1], st[2], st[3],
                                st[4], &s_sv);
      float v_fa = smc_law_axis(SMC_LAW_SVNTSMC_FA, SMC_SWITCH_TANH, 1.0f, &c, st[0], st[1], st[2], st[3],
                                st[4], &s_fa);
      ck_assert(s_fa == s_sv);
      const double sw = tanh((double)s_sv);
      const double expect = -a.k * a.mu * sw * (1.0 - 1.0 / (double)st[3]);
      CK_CLOSE((double)v_fa - (double)v_sv, expect,
               2e-6 * (fabs((double)v_fa) + fabs((double)v_sv) + a.k * a.mu) + 1e-30);
      float v_nt = smc_law_axis(SMC_LAW_NTSMC, SMC_SWITCH_TANH, 1.0f, &c, st[0], st[1], st[2], 1.0f, 0.0f,
                                &s_nt);
      float v_fa1 = smc_law_axis(SMC_LAW_SVNTSMC_FA, SMC_SWITCH_TANH, 1.0f, &c, st[0], st[1], st[2], 1.0f,
                                 0.0f, &s_fa1);
      CK_CLOSE(s_fa1, s_nt, 1e-6 * fabs((double)s_nt) + 1e-30);
      /* the two evaluate k (p + mu s) in a different order: rounding of the terms */
      const double terms = fabs((double)st[2]) + a.k * (pow(fabs((double)st[1]), 2.0 - a.r) + a.mu);
      CK_CLOSE(v_fa1, v_nt, 1e-6 * terms + 1e-30);
    }
  }
}
END_TEST

/* Tiny and denormal arguments: the law stays finite and odd. */
START_TEST(test_law_tiny)
{
  struct smc_axis_gains gg = {11, 13, 0.5f, 6.0f, 5.0f, 30.0f, 0.02f, 200.0f};
  struct smc_axis_coeffs c;
  smc_axis_coeffs_from_gains(&gg, &c);
  const float tiny[] = {1.4e-45f, 1e-40f, 1e-38f, 1e-30f, 1e-20f};
  for (size_t l = 0; l < N_LAWS; l++) {
    for (size_t w = 0; w < 2; w++) {
      for (size_t i = 0; i < 5; i++) {
        for (size_t j = 0; j < 5; j++) {
          for (int sg = -1; sg <= 1; sg += 2) {
            float sigma;
            float v = smc_law_axis(k_laws[l], k_sws[w], 1.0f, &c, (float)sg * tiny[i], tiny[j],
                                   0.0f, 1.0f, 0.0f, &sigma);
            CK_REQUIRE(isfinite(v) && isfinite(sigma), "law %d e %g edot %g: v %g sigma %g",
                          (int)k_laws[l], (double)((float)sg * tiny[i]), (double)tiny[j], (double)v,
                          (double)sigma);
            /* restoring: a positive edot with e >= 0 is pushed back */
            if (sg > 0) {
              CK_REQUIRE(v <= 0.0f, "law %d e %g edot %g: v %g not restoring", (int)k_laws[l],
                            (double)tiny[i], (double)tiny[j], (double)v);
            }
          }
        }
      }
    }
  }
}
END_TEST

static const struct smc_model *paper_model(void)
{
  static struct smc_model m;
  smc_model_default(&m);
  return &m;
}

/* Model inversion against the closed form, default and altered models. */
START_TEST(test_model_torques)
{
  struct smc_model models[4];
  models[0] = *paper_model();
  models[1] = models[0];
  models[1].Jr = 0.0f;
  models[1].c = -0.05f; /* CoM above the pivot */
  models[2] = models[0];
  models[2].Jr = 1e-4f;
  models[2].g = 0.0f;
  models[2].Jxx = 2.0e-3f;
  models[2].Jyy = 3.1e-3f;
  models[3] = models[0];
  models[3].c = 0.2f;
  models[3].m = 1.5f;
  const float atts[][3] = {{0.0f, 0.0f, 0.0f}, {0.3f, -0.4f, 1.0f}, {-1.0f, 0.9f, -2.5f},
                           {1.2f, -1.3f, 3.0f}};
  const float xdots[][3] = {{0.0f, 0.0f, 0.0f}, {0.5f, -0.7f, 0.9f}, {-3.0f, 2.0f, 4.0f},
                            {20.0f, -15.0f, 10.0f}};
  const float vs[][3] = {{0.0f, 0.0f, 0.0f}, {10.0f, -20.0f, 5.0f}, {-150.0f, 80.0f, -40.0f}};
  const float omrs[] = {0.0f, 850.0f, -1200.0f};
  for (size_t mi = 0; mi < 4; mi++) {
    for (size_t i = 0; i < 4; i++) {
      for (size_t j = 0; j < 4; j++) {
        for (size_t k = 0; k < 3; k++) {
          for (size_t o = 0; o < 3; o++) {
            float u[3];
            smc_model_torques(&models[mi], atts[i], xdots[j], omrs[o], vs[k], u);
            double att[3], xd[3], v[3], vm[3], ur[3], mag[3];
            for (int a = 0; a < 3; a++) {
              att[a] = (double)atts[i][a];
              xd[a] = (double)xdots[j][a];
              v[a] = (double)vs[k][a];
              vm[a] = fabs(v[a]);
            }
            ref_torques(&models[mi], att, xd, (double)omrs[o], v, vm, ur, mag);
            for (int a = 0; a < 3; a++) {
              char ctx[96];
              snprintf(ctx, sizeof ctx, "model %zu att %zu xdot %zu v %zu omr %zu u%d", mi, i, j, k,
                       o, a + 2);
              CK_CLOSE_CTX(u[a], ur[a], 1e-5 * mag[a] + 1e-12, ctx);
            }
          }
        }
      }
    }
  }
}
END_TEST

/* Single terms in isolation, so a sign error cannot hide in a sum. */
START_TEST(test_model_torque_terms)
{
  const struct smc_model *m = paper_model();
  double mc2 = (double)m->m * (double)m->c * (double)m->c;
  float u[3];
  const float zero[3] = {0.0f, 0.0f, 0.0f};
  /* pure v: Jx' = Jxx + m c^2 (CoM offset adds to the roll/pitch inertia) */
  const float v1[3] = {1.0f, 1.0f, 1.0f};
  smc_model_torques(m, zero, zero, 0.0f, v1, u);
  CK_CLOSE(u[0], (double)m->Jxx + mc2, 1e-6 * (double)m->Jxx);
  CK_CLOSE(u[1], (double)m->Jyy + mc2, 1e-6 * (double)m->Jyy);
  CK_CLOSE(u[2], (double)m->Jzz, 1e-6 * (double)m->Jzz);
  /* gravity: + m g c sin(phi), + m g c sin(theta) (CoM below the pivot) */
  const float att[3] = {0.4f, -0.6f, 2.0f};
  smc_model_torques(m, att, zero, 0.0f, zero, u);
  double mgc = (double)m->m * (double)m->g * (double)m->c;
  CK_CLOSE(u[0], mgc * sin(0.4), 1e-6 * mgc);
  CK_CLOSE(u[1], mgc * sin(-0.6), 1e-6 * mgc);
  CK_CLOSE(u[2], 0.0, 1e-12);
  /* gyroscopic: - Jr Omr thetadot on roll, + Jr Omr phidot on pitch (sign correction, spec 3) */
  const float xd_q[3] = {0.0f, 2.0f, 0.0f};
  smc_model_torques(m, zero, xd_q, 1000.0f, zero, u);
  CK_CLOSE(u[0], -(double)m->Jr * 1000.0 * 2.0, 1e-6 * (double)m->Jr * 2000.0);
  CK_CLOSE(u[1], 0.0, 1e-12);
  const float xd_p[3] = {3.0f, 0.0f, 0.0f};
  smc_model_torques(m, zero, xd_p, 1000.0f, zero, u);
  CK_CLOSE(u[1], (double)m->Jr * 1000.0 * 3.0, 1e-6 * (double)m->Jr * 3000.0);
  CK_CLOSE(u[0], 0.0, 1e-12);
  /* Coriolis: (Jzz - Jyy - m c^2) thetadot psidot, (Jxx + m c^2 - Jzz) phidot psidot,
   * (Jyy - Jxx) phidot thetadot */
  const float xd_qr[3] = {0.0f, 2.0f, 5.0f};
  smc_model_torques(m, zero, xd_qr, 0.0f, zero, u);
  CK_CLOSE(u[0], ((double)m->Jzz - (double)m->Jyy - mc2) * 10.0, 1e-6 * (double)m->Jzz * 10.0);
  const float xd_pr[3] = {2.0f, 0.0f, 5.0f};
  smc_model_torques(m, zero, xd_pr, 0.0f, zero, u);
  CK_CLOSE(u[1], ((double)m->Jxx + mc2 - (double)m->Jzz) * 10.0, 1e-6 * (double)m->Jzz * 10.0);
  struct smc_model m2 = *m;
  m2.Jyy = 2.5e-3f;
  const float xd_pq[3] = {2.0f, 5.0f, 0.0f};
  smc_model_torques(&m2, zero, xd_pq, 0.0f, zero, u);
  CK_CLOSE(u[2], (2.5e-3 - (double)m->Jxx) * 10.0, 1e-6 * 2.5e-3 * 10.0);
}
END_TEST

static Suite *law_suite(void)
{
  Suite *s = suite_create("smc_law");
  TCase *tc = tcase_create("law");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_coeffs);
  tcase_add_test(tc, test_law_reference);
  tcase_add_test(tc, test_law_on_surface);
  tcase_add_test(tc, test_law_feedforward_unscaled);
  tcase_add_test(tc, test_law_odd);
  tcase_add_test(tc, test_law_sv_reduces_to_nt);
  tcase_add_test(tc, test_law_svntsmc_fa);
  tcase_add_test(tc, test_law_tiny);
  tcase_add_test(tc, test_model_torques);
  tcase_add_test(tc, test_model_torque_terms);
  suite_add_tcase(s, tc);
  return s;
}

int main(void)
{
  return test_run_suite(law_suite());
}
