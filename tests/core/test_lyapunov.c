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
 * @file tests/core/test_lyapunov.c
 * @brief Lyapunov property and convergence of each law on the per-axis
 *        double integrator eddot = v (v from smc_law_axis, tanh and sign;
 *        for SVNTSMC f, fdot from the real slope functions, armed with the
 *        real f0 rule) from a grid and from seeded random initial states.
 *
 * Continuous time (spec 4.1-4.3): sigmadot = -mu s(sigma) (SMC) or
 * -mu |edot|^(r-1) s(sigma) (NTSMC, SVNTSMC), so sigma sigmadot <= 0.
 *
 * Checked at every sample n, with the plant integrated exactly in double
 * (v held over the step, zero-order hold at dt = 2 ms):
 *
 * 1. Instantaneous: sigmadot computed from the closed-form derivative of
 *    sigma with the core's float v equals -mu |edot|^(r-1) s(sigma), and
 *    sigma sigmadot <= tol_i. tol_i is the float rounding of v only:
 *    |sigma| * dsigma/dv * (1e-5 |v terms| + rounding of s(sigma)); with
 *    sign, where sigma is within rounding of 0, also the jump 2 k mu / f.
 * 2. Sampled: sigma_n (sigma_{n+1} - sigma_n) <= |sigma_n| B_n, where B_n
 *    bounds what a finite step adds to dt * sigmadot (derived in
 *    step_bound() below: the v dt^2/2 of the hold, the Hoelder bound
 *    ||a|^p - |b|^p| <= |a - b|^p of |edot|^(r-1), 0 < r - 1 < 1, the
 *    curvature of f) plus dt times the rounding allowance of (1).
 * 3. Convergence: from |e| <= 1.5 rad, |edot| <= 8 rad/s, every law on
 *    every gain set reaches |e| <= 1e-3 rad and |edot| <= 1e-2 rad/s by
 *    T_CONV = 8 s and stays there until 10 s (tanh; with sign(sigma), the
 *    sampled chattering band |e| <= 1e-2, |edot| <= 0.1, see below). (A double-precision reference
 *    of the same laws needs at most 6.3 s on these sets; the margin is for
 *    float and for the slow tail inside the tanh boundary layer, where the
 *    NTSMC reaching rate mu |edot|^(r-1) vanishes with edot.)
 */

#include <float.h>
#include <math.h>

#include "smc_surface.h"
#include "smc_slope.h"
#include "smc_ref.h"
#include "test_main.h"

#define DT 0.002
#define N_TICKS 5000     /* 10 s */
#define T_CONV 8.0
#define E_CONV 1e-3
#define EDOT_CONV 1e-2
/* sign(sigma) chatters at the sample rate (edot jumps by about 2 k mu dt per
 * tick), so its box is the chattering band with a 3x margin: measured over
 * the last second, |e| <= 2.7e-3 rad and |edot| <= 2.9e-2 rad/s */
#define E_CONV_SIGN 1e-2
#define EDOT_CONV_SIGN 1e-1
#define V_RTOL 1e-5

/* grid half-width (states per axis of the grid = 2 n + 1) and random states
 * per law and gain set; argv can lower them (qemu runs double math slowly) */
static int g_grid = 5;
static int g_random = 60;

static const struct smc_axis_gains k_sets[] = {
  {11, 13, 0.5f, 6.0f, 5.0f, 30.0f, 0.02f, 200.0f}, /* the paper's, roll/pitch/yaw defaults */
  {5, 7, 0.4f, 8.0f, 3.0f, 30.0f, 0.02f, 200.0f},
  {7, 9, 1.0f, 10.0f, 8.0f, 30.0f, 0.02f, 200.0f},
};
#define N_SETS (sizeof(k_sets) / sizeof(k_sets[0]))

struct lyap_stats {
  long samples;
  double worst_inst;   /* max of sigma sigmadot / tol_i (<= 1 passes) */
  double worst_step;   /* max of sigma dsigma / (|sigma| B) where positive */
  double worst_t_conv; /* s */
  double band_e, band_edot; /* max |e|, |edot| over the last second */
};

/* sigma in double for the law (f = 1 for SMC, NTSMC) */
static double sigma_of(enum smc_law law, const struct ref_axis *a, double e, double edot, double f)
{
  if (law == SMC_LAW_SMC) {
    return edot + a->lambda * e;
  }
  return e + f * a->xi * ref_sig(edot, a->r);
}

/* d sigma / dt along eddot = v, and d sigma / d v */
static double sigmadot_of(enum smc_law law, const struct ref_axis *a, double edot, double v,
                          double f, double fdot, double *dsdv)
{
  if (law == SMC_LAW_SMC) {
    *dsdv = 1.0;
    return v + a->lambda * edot;
  }
  *dsdv = f * a->xi * a->r * pow(fabs(edot), a->r - 1.0);
  return edot + fdot * a->xi * ref_sig(edot, a->r) + *dsdv * v;
}

/* Finite-step remainder bound B of sigma_{n+1} - sigma_n - dt sigmadot_n. */
static double step_bound(enum smc_law law, const struct ref_axis *a, double edot0, double edot1,
                         double v, double f0, double f1, double fdot0, double fddot_max)
{
  if (law == SMC_LAW_SMC) {
    return a->lambda * fabs(v) * DT * DT / 2.0; /* Delta e = edot dt + v dt^2 / 2 */
  }
  double p0 = ref_sig(edot0, a->r), p1 = ref_sig(edot1, a->r);
  double b = fabs(v) * DT * DT / 2.0;
  /* P1 - P0 = r |zeta|^(r-1) v dt, and ||zeta|^(r-1) - |edot0|^(r-1)| <= |v dt|^(r-1) */
  b += f0 * a->xi * a->r * pow(fabs(v) * DT, a->r) ;
  /* (f1 - f0) P1 - fdot0 dt P0 = (f1 - f0 - fdot0 dt) P1 + fdot0 dt (P1 - P0);
   * |f1 - f0 - fdot0 dt| <= fddot_max dt^2 / 2 + float rounding of f (8 ulp) */
  b += a->xi * fabs(p1) * (fddot_max * DT * DT / 2.0 + 8.0 * (double)FLT_EPSILON * fmax(f0, f1));
  b += a->xi * fabs(fdot0) * DT * fabs(p1 - p0);
  return b;
}

static void run_one(enum smc_law law, enum smc_switch swf, const struct smc_axis_gains *g,
                    double e, double edot, struct lyap_stats *st, const char *tag)
{
  const double e_conv = (swf == SMC_SWITCH_TANH) ? E_CONV : E_CONV_SIGN;
  const double edot_conv = (swf == SMC_SWITCH_TANH) ? EDOT_CONV : EDOT_CONV_SIGN;
  struct smc_axis_coeffs c;
  smc_axis_coeffs_from_gains(g, &c);
  struct ref_axis a = ref_axis_from_gains(g);
  const float phi_bl = 1.0f, tau_f = 1.0f, f_min = 0.1f, f_max = 10.0f;
  struct smc_slope sl;
  float f = 1.0f, fdot = 0.0f;
  double fddot_max = 0.0;
  if (ref_has_slope(law)) {
    float f0 = smc_slope_f0((float)e, (float)edot, g->xi, c.r, f_min, f_max);
    smc_slope_arm(&sl, f0);
    /* |f''| = |1 - f0| 2 tanh (1 - tanh^2) / tau^2 <= |1 - f0| 4 / (3 sqrt 3) / tau^2 */
    fddot_max = fabs(1.0 - (double)f0) * 4.0 / (3.0 * sqrt(3.0)) / ((double)tau_f * (double)tau_f);
    smc_slope_eval(&sl, (float)DT, tau_f, &f, &fdot);
  }
  double t_in = -1.0; /* time since which the state is inside the convergence box */
  for (int n = 0; n < N_TICKS; n++) {
    float sigma_f;
    float vf = smc_law_axis(law, swf, phi_bl, &c, (float)e, (float)edot, 0.0f, f, fdot,
                            &sigma_f);
    double v = (double)vf;
    CK_REQUIRE(isfinite(vf), "[%s] v not finite at tick %d", tag, n);
    /* the law's own value is right (reference at the float-rounded inputs) */
    struct ref_law r = ref_law_axis(law, swf, (double)phi_bl, &a, (double)(float)e,
                                    (double)(float)edot, 0.0, (double)f, (double)fdot);
    /* sign(sigma) of a sigma within rounding of 0 may go either way: v may
     * jump by twice the switching term there (never with tanh) */
    double sg = sigma_of(law, &a, e, edot, (double)f);
    double amb = 0.0;
    if (swf == SMC_SWITCH_SIGN && fabs(sg) <= 1e-5 * r.sigma_mag) {
      amb = 2.0 * ref_switch_gain(law, &a, (double)f);
    }
    double v_tol = V_RTOL * r.v_mag + amb + 1e-37;
    CK_CLOSE_CTX(v, r.v, v_tol, tag);
    /* (1) instantaneous */
    double dsdv;
    double sd = sigmadot_of(law, &a, edot, v, (double)f, (double)fdot, &dsdv);
    double sw = ref_switch(swf, sg, (double)phi_bl);
    /* spec 4.1-4.3: -mu s; -mu |edot|^(r-1) s; the full-authority variant
     * keeps k mu, so its sigmadot is f times the paper's */
    double ideal = (law == SMC_LAW_SMC) ? -a.mu * sw : -a.mu * pow(fabs(edot), a.r - 1.0) * sw;
    if (law == SMC_LAW_SVNTSMC_FA) {
      ideal *= (double)f;
    }
    /* v's rounding; v_mag also covers the float rounding of the inputs e, edot
     * (relative 6e-8, seen by the powers and, via sigma_mag, by tanh) */
    double tol_sd = dsdv * v_tol;
    CK_CLOSE_CTX(sd, ideal, tol_sd + 1e-300, tag);
    double tol_i = fabs(sg) * tol_sd;
    if (sg * sd > 0.0) {
      CK_REQUIRE(sg * sd <= tol_i, "[%s] tick %d: sigma sigmadot = %g > %g", tag, n, sg * sd,
                    tol_i);
      st->worst_inst = fmax(st->worst_inst, sg * sd / tol_i);
    }
    /* step the plant exactly: e += edot dt + v dt^2/2, edot += v dt */
    double e1 = e + edot * DT + 0.5 * v * DT * DT;
    double edot1 = edot + v * DT;
    float f1 = 1.0f, fdot1 = 0.0f;
    if (ref_has_slope(law)) {
      smc_slope_advance(&sl, (float)DT, tau_f);
      smc_slope_eval(&sl, (float)DT, tau_f, &f1, &fdot1);
    }
    /* (2) sampled */
    double sg1 = sigma_of(law, &a, e1, edot1, (double)f1);
    double B = step_bound(law, &a, edot, edot1, v, (double)f, (double)f1, (double)fdot, fddot_max) +
               DT * tol_sd;
    double lhs = sg * (sg1 - sg);
    if (lhs > 0.0) {
      CK_REQUIRE(lhs <= fabs(sg) * B, "[%s] tick %d: sigma dsigma = %g > |sigma| B = %g", tag,
                    n, lhs, fabs(sg) * B);
      st->worst_step = fmax(st->worst_step, lhs / (fabs(sg) * B));
    }
    st->samples++;
    e = e1;
    edot = edot1;
    f = f1;
    fdot = fdot1;
    /* (3) convergence */
    bool inside = fabs(e) <= e_conv && fabs(edot) <= edot_conv;
    if (n >= N_TICKS - 500) { /* chattering band over the last second */
      st->band_e = fmax(st->band_e, fabs(e));
      st->band_edot = fmax(st->band_edot, fabs(edot));
    }
    if (inside && t_in < 0.0) {
      t_in = (n + 1) * DT;
    } else if (!inside) {
      t_in = -1.0;
      CK_REQUIRE((n + 1) * DT < T_CONV, "[%s] t = %.3f s: e = %g, edot = %g outside the box",
                    tag, (n + 1) * DT, e, edot);
    }
  }
  CK_REQUIRE(t_in >= 0.0, "[%s] did not converge", tag);
  st->worst_t_conv = fmax(st->worst_t_conv, t_in);
}

static void run_law(enum smc_law law, enum smc_switch swf)
{
  for (size_t gs = 0; gs < N_SETS; gs++) {
    struct lyap_stats st = {0, 0.0, 0.0, 0.0, 0.0, 0.0};
    /* grid: e in [-1, 1], edot in [-5, 5] (default 11 x 11, step 0.2 and 1; incl. rest and e = 0) */
    for (int i = -g_grid; i <= g_grid; i++) {
      for (int j = -g_grid; j <= g_grid; j++) {
        double e0 = (double)i / g_grid, ed0 = 5.0 * (double)j / g_grid;
        char tag[64];
        snprintf(tag, sizeof tag, "law %d sw %d set %zu grid e %g edot %g", (int)law, (int)swf, gs,
                 e0, ed0);
        run_one(law, swf, &k_sets[gs], e0, ed0, &st, tag);
      }
    }
    /* seeded random: |e| <= 1.5, |edot| <= 8 */
    uint64_t seed = 0x5EED0000u + (uint64_t)law * 16u + gs;
    for (int k = 0; k < g_random; k++) {
      double e = ref_rand_range(&seed, -1.5, 1.5), ed = ref_rand_range(&seed, -8.0, 8.0);
      char tag[80];
      snprintf(tag, sizeof tag, "law %d sw %d set %zu random %d e %.6g edot %.6g", (int)law,
               (int)swf, gs, k, e, ed);
      run_one(law, swf, &k_sets[gs], e, ed, &st, tag);
    }
    printf("law %d sw %d gains %zu: %ld samples, max sigma*sigmadot/tol %.3g, "
           "max sampled ratio %.3g, worst convergence %.3f s (bound %.1f s), "
           "last-second band |e| %.2g |edot| %.2g\n",
           (int)law, (int)swf, gs, st.samples, st.worst_inst, st.worst_step, st.worst_t_conv,
           T_CONV, st.band_e, st.band_edot);
  }
}

START_TEST(test_lyapunov_smc)
{
  run_law(SMC_LAW_SMC, SMC_SWITCH_TANH);
  run_law(SMC_LAW_SMC, SMC_SWITCH_SIGN);
}
END_TEST

START_TEST(test_lyapunov_ntsmc)
{
  run_law(SMC_LAW_NTSMC, SMC_SWITCH_TANH);
  run_law(SMC_LAW_NTSMC, SMC_SWITCH_SIGN);
}
END_TEST

START_TEST(test_lyapunov_svntsmc)
{
  run_law(SMC_LAW_SVNTSMC, SMC_SWITCH_TANH);
  run_law(SMC_LAW_SVNTSMC, SMC_SWITCH_SIGN);
}
END_TEST

START_TEST(test_lyapunov_svntsmc_fa)
{
  run_law(SMC_LAW_SVNTSMC_FA, SMC_SWITCH_TANH);
  run_law(SMC_LAW_SVNTSMC_FA, SMC_SWITCH_SIGN);
}
END_TEST

static Suite *lyap_suite(void)
{
  Suite *s = suite_create("smc_lyapunov");
  TCase *tc = tcase_create("lyapunov");
  tcase_set_timeout(tc, 300);
  tcase_add_test(tc, test_lyapunov_smc);
  tcase_add_test(tc, test_lyapunov_ntsmc);
  tcase_add_test(tc, test_lyapunov_svntsmc);
  tcase_add_test(tc, test_lyapunov_svntsmc_fa);
  suite_add_tcase(s, tc);
  return s;
}

/* Usage: test_core_lyapunov [grid_half_width [random_states]] (default 5 60). */
int main(int argc, char **argv)
{
  if (argc > 1) {
    g_grid = atoi(argv[1]);
  }
  if (argc > 2) {
    g_random = atoi(argv[2]);
  }
  if (g_grid < 1 || g_random < 0) {
    fprintf(stderr, "usage: %s [grid_half_width >= 1 [random_states >= 0]]\n", argv[0]);
    return EXIT_FAILURE;
  }
  return test_run_suite(lyap_suite());
}
