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
 * @file tests/core/test_closed_loop.c
 * @brief smc_step in closed loop with the paper plant of CONTROL_SPEC
 *        section 3 (Eq. 8, with the CoM offset, gravity and the corrected
 *        gyroscopic term, Omr != 0), integrated in double with RK4 under a
 *        zero-order hold of the torques.
 *
 * Section 4's torques are the exact inverse of Eq. 8, so along the loop the
 * Euler accelerations the plant produces must equal the law's v (checked
 * every tick against the double reference of the law), and the tracking
 * error must converge like the double integrator of test_lyapunov.c:
 * |e| <= 1e-3 rad and |edot| <= 1e-2 rad/s from T_CONV = 8 s to the end of
 * the 10 s run. The input side goes through the body rates (paper Eq. 1,
 * computed here from the plant's Euler rates) so the kinematics round trip
 * is part of the loop.
 */

#include <float.h>
#include <math.h>
#include <string.h>

#include "smc_controller.h"
#include "smc_ref.h"
#include "test_main.h"

#define DEG (REF_PI / 180.0)
#define T_CONV 8.0
#define T_END 10.0

/* Eq. 8 (the paper plant), Euler accelerations from state and torques. */
static void eq8(const struct smc_model *md, const double x[3], const double xd[3], double omr,
                const double u[3], double xdd[3])
{
  double m = (double)md->m, c = (double)md->c, g = (double)md->g;
  double Jxx = (double)md->Jxx, Jyy = (double)md->Jyy, Jzz = (double)md->Jzz, Jr = (double)md->Jr;
  double Jxp = Jxx + m * c * c, Jyp = Jyy + m * c * c;
  xdd[0] = (Jyp - Jzz) / Jxp * xd[1] * xd[2] + Jr * omr / Jxp * xd[1] + u[0] / Jxp -
           m * g * c * sin(x[0]) / Jxp;
  xdd[1] = (Jzz - Jxp) / Jyp * xd[0] * xd[2] - Jr * omr / Jyp * xd[0] + u[1] / Jyp -
           m * g * c * sin(x[1]) / Jyp;
  xdd[2] = (Jxx - Jyy) / Jzz * xd[0] * xd[1] + u[2] / Jzz;
}

/* One RK4 step of (x, xd) under constant u over dt. */
static void rk4(const struct smc_model *md, double x[3], double xd[3], double omr, const double u[3],
                double dt)
{
  double k1x[3], k1v[3], k2x[3], k2v[3], k3x[3], k3v[3], k4x[3], k4v[3], xt[3], vt[3];
  eq8(md, x, xd, omr, u, k1v);
  for (int i = 0; i < 3; i++) {
    k1x[i] = xd[i];
    xt[i] = x[i] + 0.5 * dt * k1x[i];
    vt[i] = xd[i] + 0.5 * dt * k1v[i];
  }
  eq8(md, xt, vt, omr, u, k2v);
  for (int i = 0; i < 3; i++) {
    k2x[i] = vt[i];
    xt[i] = x[i] + 0.5 * dt * k2x[i];
    vt[i] = xd[i] + 0.5 * dt * k2v[i];
  }
  eq8(md, xt, vt, omr, u, k3v);
  for (int i = 0; i < 3; i++) {
    k3x[i] = vt[i];
    xt[i] = x[i] + dt * k3x[i];
    vt[i] = xd[i] + dt * k3v[i];
  }
  eq8(md, xt, vt, omr, u, k4v);
  for (int i = 0; i < 3; i++) {
    k4x[i] = vt[i];
    x[i] += dt / 6.0 * (k1x[i] + 2.0 * k2x[i] + 2.0 * k3x[i] + k4x[i]);
    xd[i] += dt / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
  }
}

struct loop_case {
  const char *name;
  double x0[3], xd0[3], sp[3];
  double omr;
};

static const struct loop_case k_cases[] = {
  {"paper 10 deg roll step", {0, 0, 0}, {0, 0, 0}, {10 * DEG, 0, 0}, 0.0},
  {"all axes, moving, Omr 400", {0.1, -0.05, 0.3}, {0.5, -0.3, 0.2},
   {20 * DEG, -15 * DEG, 30 * DEG}, 400.0},
  {"yaw across +-pi, Omr -600", {-0.2, 0.15, 3.0}, {0, 0, -0.5}, {5 * DEG, -5 * DEG, -3.0}, -600.0},
  {"roll limit 75 deg", {0.0, 0.0, 0.0}, {0, 0, 0}, {75 * DEG, 0, 0}, 200.0},
};

static void run_loop(enum smc_law law, const struct loop_case *lc)
{
  struct smc_config cfg;
  smc_config_default(&cfg);
  cfg.law = law;
  struct smc_ctrl ctrl;
  ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
  double x[3], xd[3];
  memcpy(x, lc->x0, sizeof x);
  memcpy(xd, lc->xd0, sizeof xd);
  struct ref_axis ax[3];
  for (int i = 0; i < 3; i++) {
    ax[i] = ref_axis_from_gains(&cfg.gains.axis[i]);
  }
  double f0[3] = {1, 1, 1};
  const int n_end = (int)(T_END / (double)cfg.dt + 0.5);
  double worst_acc = 0.0;
  for (int n = 0; n < n_end; n++) {
    double pqr[3];
    ref_body_rates(x, xd, pqr);
    struct smc_input in;
    memset(&in, 0, sizeof in);
    for (int i = 0; i < 3; i++) {
      in.att[i] = (float)x[i];
      in.rates[i] = (float)pqr[i];
      in.sp[i] = (float)lc->sp[i];
    }
    in.omr = (float)lc->omr;
    struct smc_output out;
    smc_step(&ctrl, &in, &out);
    char ctx[96];
    snprintf(ctx, sizeof ctx, "%s, law %d, tick %d", lc->name, (int)law, n);
    CK_REQUIRE((out.status & (SMC_STATUS_BAD_STATE | SMC_STATUS_BAD_SETPOINT | SMC_STATUS_SAFE |
                              SMC_STATUS_HOLD | SMC_STATUS_TORQUE_LIMIT)) == 0,
               "[%s] status 0x%x", ctx, out.status);
    /* the plant's accelerations under the core's torques = the law's v */
    double u[3] = {(double)out.u[0], (double)out.u[1], (double)out.u[2]};
    double xdd[3];
    eq8(&cfg.model, x, xd, (double)in.omr, u, xdd);
    for (int i = 0; i < 3; i++) {
      double e = x[i] - (double)in.sp[i];
      if (i == 2) {
        e = ref_wrap(e);
      }
      char c2[112];
      snprintf(c2, sizeof c2, "%s axis %d", ctx, i);
      /* what the controller sees is the plant state to float precision ... */
      CK_CLOSE_CTX(out.e[i], e, 1e-6 * (1.0 + fabs(x[i])), c2);
      CK_CLOSE_CTX(out.edot[i], xd[i], 1e-6 * (1.0 + fabs(xd[0]) + fabs(xd[1]) + fabs(xd[2])), c2);
      /* ... but the law (and the f0 table, discontinuous at edot = 0: a step
       * from a tilted rest gives an edot of pure rounding noise whose sign
       * picks f0 = 1 or f_max) is evaluated at exactly what it sees */
      double ec = (double)out.e[i], edc = (double)out.edot[i];
      if (n == 0 && ref_has_slope(law)) {
        f0[i] = ref_f0(ec, edc, ax[i].xi, ax[i].r, (double)cfg.gains.f_min,
                       (double)cfg.gains.f_max);
      }
      double f = 1.0, fdot = 0.0;
      if (ref_has_slope(law)) {
        ref_slope(f0[i], n * (double)cfg.dt, (double)cfg.gains.tau_f, &f, &fdot);
      }
      struct ref_law r = ref_law_axis(law, cfg.sw, (double)cfg.gains.phi_bl, &ax[i], ec, edc, 0.0,
                                      f, fdot);
      /* float torques: 1e-5 of the law's terms plus float rounding of the
       * gravity and Coriolis terms seen through 1/J (~1e-6 rad/s^2) */
      double tol = 2e-5 * r.v_mag + 1e-5;
      CK_CLOSE_CTX(xdd[i], r.v, tol, c2);
      worst_acc = fmax(worst_acc, fabs(xdd[i] - r.v) / tol);
    }
    rk4(&cfg.model, x, xd, (double)in.omr, u, (double)cfg.dt);
    double t = (n + 1) * (double)cfg.dt;
    if (t >= T_CONV) {
      for (int i = 0; i < 3; i++) {
        double e = x[i] - lc->sp[i];
        if (i == 2) {
          e = ref_wrap(e);
        }
        CK_REQUIRE(fabs(e) <= 1e-3 && fabs(xd[i]) <= 1e-2,
                   "[%s] t = %.3f s axis %d: e = %g, edot = %g", ctx, t, i, e, xd[i]);
      }
    }
  }
  printf("%s, law %d: f0 %g %g %g, max |xddot - v| / tol = %.3g; final e = %.2g %.2g %.2g rad\n",
         lc->name, (int)law, f0[0], f0[1], f0[2], worst_acc, x[0] - lc->sp[0], x[1] - lc->sp[1],
         ref_wrap(x[2] - lc->sp[2]));
}

START_TEST(test_closed_loop)
{
  const enum smc_law laws[] = {SMC_LAW_SMC, SMC_LAW_NTSMC, SMC_LAW_SVNTSMC, SMC_LAW_SVNTSMC_FA};
  for (size_t c = 0; c < sizeof(k_cases) / sizeof(k_cases[0]); c++) {
    for (int l = 0; l < 4; l++) {
      run_loop(laws[l], &k_cases[c]);
    }
  }
}
END_TEST

int main(void)
{
  Suite *s = suite_create("smc_closed_loop");
  TCase *tc = tcase_create("closed_loop");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_closed_loop);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
