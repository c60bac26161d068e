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
 * @file tests/core/test_incr.c
 * @brief The incremental sliding-mode laws ismc and intsmc (smc_incr.h,
 *        CONTROL_SPEC 4.7).
 *
 * Every expected value is derived here, in double, from the spec's
 * equations, not from the core's code:
 *  - the filter coefficients against exp(A dt) by a scaled Taylor series
 *    (an independent method from the core's closed form), and the filter's
 *    step response against the continuous one at the sample times (exact
 *    for a zero-order-held input);
 *  - one tick by hand (anchor: u = u_real + J nu) and a second tick with the
 *    filters advanced by hand;
 *  - the equivalent INDI gains of 4.7.5: with the switch in its linear
 *    region ismc's torque is INDI's formula with kp = lambda mu / Phi,
 *    kd = lambda + mu / Phi (float rounding);
 *  - the sliding condition s sdot <= 0 outside the boundary layer on a
 *    one-axis plant with a bounded disturbance and the actuator lag the
 *    model assumes, and the reaching time bound of 4.7.6;
 *  - bad input (hold: re-anchor at the held command; SAFE: at zero), law
 *    switches (into: anchored at the last command; ismc <-> intsmc: the
 *    filters run on), gain changes (filters kept), the validation codes, and
 *    the old laws untouched by the new gains.
 */

#include <float.h>
#include <math.h>
#include <string.h>

#include "smc_controller.h"
#include "smc_incr.h"
#include "smc_ref.h"
#include "test_main.h"

#define DT 0.002
#define DTF 0.002f

/** exp(A T) of the filter by scaling and squaring a 30-term Taylor series, in double. */
static void ref_expm(double wn, double zeta, double T, double phi[2][2])
{
  int sq = 0;
  double h = T;
  while ((wn * wn + 2.0 * zeta * wn + 1.0) * h > 0.25) {
    h *= 0.5;
    sq++;
  }
  const double A[2][2] = { { 0.0, h }, { -wn * wn * h, -2.0 * zeta * wn * h } };
  double E[2][2] = { { 1, 0 }, { 0, 1 } };
  double P[2][2] = { { 1, 0 }, { 0, 1 } };
  for (int k = 1; k <= 30; k++) {
    double N[2][2];
    for (int i = 0; i < 2; i++) {
      for (int j = 0; j < 2; j++) {
        N[i][j] = (P[i][0] * A[0][j] + P[i][1] * A[1][j]) / k;
      }
    }
    memcpy(P, N, sizeof P);
    for (int i = 0; i < 2; i++) {
      for (int j = 0; j < 2; j++) {
        E[i][j] += P[i][j];
      }
    }
  }
  for (int s = 0; s < sq; s++) {
    double N[2][2];
    for (int i = 0; i < 2; i++) {
      for (int j = 0; j < 2; j++) {
        N[i][j] = E[i][0] * E[0][j] + E[i][1] * E[1][j];
      }
    }
    memcpy(E, N, sizeof E);
  }
  memcpy(phi, E, sizeof E);
}

static void incr_gains(float wn, float zeta, float act_tau, struct smc_gains *g)
{
  smc_gains_default(g);
  g->incr_wn = wn;
  g->incr_zeta = zeta;
  g->incr_act_tau = act_tau;
}

START_TEST(test_incr_discretisation_exact)
{
  /* under-, critically and over-damped, both sides of the series switch,
   * the largest damping and a filter next to Nyquist */
  static const float cases[][3] = {
    { 50.265482f, 0.70710678f, 0.02f }, { 50.0f, 1.0f, 0.0f }, { 80.0f, 0.999f, 0.01f },
    { 80.0f, 1.001f, 0.05f }, { 30.0f, 1.5f, 0.2f }, { 20.0f, 10.0f, 1e-4f },
    { 1500.0f, 0.3f, 0.002f }, { 5.0f, 0.05f, 3.0f }, { 300.0f, 1.2f, 0.02f },
  };
  for (size_t n = 0; n < sizeof cases / sizeof cases[0]; n++) {
    struct smc_gains g;
    incr_gains(cases[n][0], cases[n][1], cases[n][2], &g);
    struct smc_incr_coeffs c;
    smc_incr_coeffs_init(&g, DTF, &c);
    double phi[2][2];
    ref_expm((double)g.incr_wn, (double)g.incr_zeta, DT, phi);
    /* |exp(A dt)| entries reach wn^2 dt: relative to each row's scale */
    const double row[2] = { fabs(phi[0][0]) + fabs(phi[0][1]) * (double)g.incr_wn,
                            fabs(phi[1][0]) / (double)g.incr_wn + fabs(phi[1][1]) };
    char ctx[64];
    snprintf(ctx, sizeof ctx, "wn %g zeta %g", (double)g.incr_wn, (double)g.incr_zeta);
    const double tol = 2e-6;
    CK_CLOSE_CTX(c.fa[0][0], phi[0][0], tol * row[0], ctx);
    CK_CLOSE_CTX(c.fa[0][1], phi[0][1], tol * row[0] / (double)g.incr_wn, ctx);
    CK_CLOSE_CTX(c.fa[1][0], phi[1][0], tol * row[1] * (double)g.incr_wn, ctx);
    CK_CLOSE_CTX(c.fa[1][1], phi[1][1], tol * row[1], ctx);
    CK_CLOSE_CTX(c.fb[0], 1.0 - phi[0][0], tol * row[0], ctx);
    CK_CLOSE_CTX(c.fb[1], -phi[1][0], tol * row[1] * (double)g.incr_wn, ctx);
    const double act = (g.incr_act_tau > 0.0f) ? 1.0 - exp(-DT / (double)g.incr_act_tau) : 1.0;
    CK_CLOSE_CTX(c.act_k, act, 8.0 * (double)FLT_EPSILON * act, ctx);
  }
}
END_TEST

/* The filter's response to a unit step (zero-order held: exact at the
 * samples) against the continuous one, y = 1 - e^-at (cos wd t + a/wd sin wd t),
 * yd = (wn^2 / wd) e^-at sin wd t, over 0.5 s. */
START_TEST(test_incr_filter_step_response)
{
  struct smc_gains g;
  incr_gains(50.265482f, 0.70710678f, 0.0f, &g);
  struct smc_incr_coeffs c;
  smc_incr_coeffs_init(&g, DTF, &c);
  struct smc_incr s;
  const float zero[3] = { 0.0f, 0.0f, 0.0f };
  smc_incr_anchor(&s, zero, zero);
  const float rates[3] = { 1.0f, -2.0f, 0.5f };
  const double wn = (double)g.incr_wn, z = (double)g.incr_zeta;
  const double a = z * wn, wd = wn * sqrt(1.0 - z * z);
  for (int n = 1; n <= 250; n++) {
    smc_incr_filter(&c, &s, &s, rates, rates); /* act_tau = 0: the actuator model is its input */
    const double t = n * DT;
    const double y = 1.0 - exp(-a * t) * (cos(wd * t) + a / wd * sin(wd * t));
    const double yd = wn * wn / wd * exp(-a * t) * sin(wd * t);
    for (int i = 0; i < 3; i++) {
      CK_CLOSE(s.rate_f[i], (double)rates[i] * y, 1e-5 * fabs((double)rates[i]));
      CK_CLOSE(s.accel_f[i], (double)rates[i] * yd, 1e-5 * fabs((double)rates[i]) * wn);
      CK_EXACT(s.u_f[i], s.rate_f[i]); /* the SAME filter on the actuator model */
      CK_EXACT(s.u_fd[i], s.accel_f[i]);
    }
  }
}
END_TEST

/** A controller on an incremental law with the given gains (paper model). */
static void incr_ctrl(struct smc_ctrl *ctrl, enum smc_law law, const struct smc_gains *g)
{
  struct smc_config cfg;
  smc_config_default(&cfg);
  cfg.law = law;
  cfg.sw = SMC_SWITCH_TANH;
  cfg.gains = *g;
  ck_assert_int_eq(smc_init(ctrl, &cfg), SMC_OK);
  smc_enter(ctrl);
}

/** nu = M v + Mdot xdot (spec 4.7, Eq. I3) in double. */
static void ref_body_accel(const double att[3], const double xdot[3], const double v[3], double nu[3])
{
  const double sp = sin(att[0]), cp = cos(att[0]), st = sin(att[1]), ct = cos(att[1]);
  const double pd = xdot[0], td = xdot[1], yd = xdot[2];
  nu[0] = v[0] - v[2] * st - yd * td * ct;
  nu[1] = v[1] * cp + v[2] * sp * ct - td * pd * sp + yd * pd * cp * ct - yd * td * sp * st;
  nu[2] = -v[1] * sp + v[2] * cp * ct - td * pd * cp - yd * pd * sp * ct - yd * td * cp * st;
}

/** Jx', Jy', Jzz of the paper model in double. */
static void ref_j(const struct smc_model *m, double j[3])
{
  const double mc2 = (double)m->m * (double)m->c * (double)m->c;
  j[0] = (double)m->Jxx + mc2;
  j[1] = (double)m->Jyy + mc2;
  j[2] = (double)m->Jzz;
}

/** The reference torque of an incremental law: u_f + J (nu(v) - omegadot_f). */
static void ref_incr_u(const struct smc_ctrl *ctrl, const struct smc_input *in, const double uf[3],
                       const double accf[3], double u[3], double mag[3])
{
  const struct smc_config *cfg = &ctrl->cfg;
  const enum smc_law base = (cfg->law == SMC_LAW_ISMC) ? SMC_LAW_SMC : SMC_LAW_NTSMC;
  double att[3], pqr[3], xdot[3], v[3], nu[3], j[3];
  for (int i = 0; i < 3; i++) {
    att[i] = (double)in->att[i];
    pqr[i] = (double)in->rates[i];
  }
  ref_euler_rates(att, pqr, xdot);
  for (int i = 0; i < 3; i++) {
    const struct ref_axis a = ref_axis_from_gains(&cfg->gains.axis[i]);
    const double e = (i == 2) ? ref_wrap(att[2] - (double)in->sp[2]) : att[i] - (double)in->sp[i];
    const struct ref_law l = ref_law_axis(base, cfg->sw, (double)cfg->gains.phi_bl, &a, e,
                                          xdot[i] - (double)in->sp_dot[i], (double)in->sp_ddot[i], 1.0, 0.0);
    v[i] = l.v;
    mag[i] = l.v_mag;
  }
  ref_body_accel(att, xdot, v, nu);
  ref_j(&cfg->model, j);
  for (int i = 0; i < 3; i++) {
    u[i] = uf[i] + j[i] * (nu[i] - accf[i]);
    mag[i] = fabs(uf[i]) + j[i] * (mag[0] + mag[1] + mag[2] + fabs(accf[i]) + 10.0 * (fabs(xdot[0]) + fabs(xdot[1]) + fabs(xdot[2])) * (fabs(xdot[0]) + fabs(xdot[1]) + fabs(xdot[2])));
  }
}

static void test_input(struct smc_input *in)
{
  memset(in, 0, sizeof *in);
  in->att[0] = 0.2f;
  in->att[1] = -0.15f;
  in->att[2] = 0.4f;
  in->rates[0] = 0.3f;
  in->rates[1] = -0.5f;
  in->rates[2] = 0.8f;
  in->sp[0] = 0.1f;
  in->sp[1] = 0.05f;
  in->sp[2] = -0.2f;
  in->sp_dot[0] = 0.1f;
  in->sp_ddot[2] = 2.0f;
  in->omr = 100.0f; /* not read by the incremental laws: gyroscopic torques are measured */
}

/* Tick 1 after entry: anchored at zero torque, u = J nu; tick 2 with the
 * mixer's report: filters advanced by hand, u = u_f + J (nu - omegadot_f). */
START_TEST(test_incr_two_ticks_by_hand)
{
  for (int law = SMC_LAW_ISMC; law <= SMC_LAW_INTSMC; law++) {
    struct smc_gains g;
    incr_gains(50.265482f, 0.70710678f, 0.02f, &g);
    static struct smc_ctrl ctrl;
    incr_ctrl(&ctrl, (enum smc_law)law, &g);
    struct smc_input in;
    test_input(&in);
    struct smc_output out;
    smc_step(&ctrl, &in, &out);
    const double zero[3] = { 0.0, 0.0, 0.0 };
    double u[3], mag[3];
    ref_incr_u(&ctrl, &in, zero, zero, u, mag);
    for (int i = 0; i < 3; i++) {
      CK_CLOSE(out.u[i], u[i], 1e-5 * mag[i]);
      CK_EXACT(out.f[i], 1.0f);
      CK_EXACT(out.dhat[i], 0.0f);
    }
    ck_assert_uint_eq(out.status & SMC_STATUS_SAFE, 0u);
    /* the mixer realised 80 % of it */
    const float fb[3] = { 0.8f * out.u[0], 0.8f * out.u[1], 0.8f * out.u[2] };
    ck_assert(smc_feedback(&ctrl, fb));
    struct smc_input in2 = in;
    in2.rates[0] += 0.05f;
    in2.rates[1] -= 0.02f;
    in2.att[0] += 0.001f;
    smc_step(&ctrl, &in2, &out);
    double phi[2][2];
    ref_expm((double)g.incr_wn, (double)g.incr_zeta, DT, phi);
    const double k = 1.0 - exp(-DT / (double)g.incr_act_tau);
    double uf[3], accf[3];
    for (int i = 0; i < 3; i++) {
      /* anchored at rest at tick 1: rate_f = rates, accel_f = 0, act = u_f = 0 */
      const double x = (double)in.rates[i];
      const double xin = (double)in2.rates[i];
      accf[i] = phi[1][0] * x + 0.0 + (-phi[1][0]) * xin;
      const double act = k * (double)fb[i];
      uf[i] = phi[0][0] * 0.0 + (1.0 - phi[0][0]) * act;
    }
    ref_incr_u(&ctrl, &in2, uf, accf, u, mag);
    for (int i = 0; i < 3; i++) {
      CK_CLOSE(out.u[i], u[i], 1e-5 * mag[i]);
      CK_CLOSE(ctrl.incr.accel_f[i], accf[i], 1e-5 * fabs(phi[1][0]) * 0.1 + 1e-9);
      /* fb0 = 1 - fa00 is exact to one ulp of 1 (smc_incr.c): 1e-5 relative at wn dt = 0.1 */
      CK_CLOSE(ctrl.incr.u_f[i], uf[i], 3e-5 * fabs(uf[i]) + 1e-12);
    }
  }
}
END_TEST

/* Spec 4.7.5: inside the boundary layer (tanh linear to float rounding,
 * |sigma| / Phi < 1e-4) ismc is INDI with kp = lambda mu / Phi and
 * kd = lambda + mu / Phi per axis: v = xddot_d - kp e - kd edot, the same
 * filters, the same increment. Checked on a trajectory of states inside the
 * layer, with the core's filter state (the INDI formula is then evaluated
 * on the same u_f and omegadot_f). */
START_TEST(test_incr_equivalent_indi_gains)
{
  struct smc_gains g;
  incr_gains(50.0f, 0.8f, 0.03f, &g);
  const float lambda[3] = { 11.0f, 6.6f, 4.3f };
  const float mu[3] = { 22.0f, 30.8f, 18.0f };
  g.phi_bl = 1.5f;
  for (int i = 0; i < 3; i++) {
    g.axis[i].lambda = lambda[i];
    g.axis[i].mu = mu[i];
  }
  static struct smc_ctrl ctrl;
  incr_ctrl(&ctrl, SMC_LAW_ISMC, &g);
  double j[3];
  ref_j(&ctrl.cfg.model, j);
  for (int n = 0; n < 200; n++) {
    struct smc_input in;
    memset(&in, 0, sizeof in);
    const double t = n * DT;
    /* e and edot of each axis on the line sigma = edot + lambda e ~ 1e-5 */
    double e[3], xdot_ref[3];
    for (int i = 0; i < 3; i++) {
      e[i] = 0.05 * sin(3.0 * t + i);
      xdot_ref[i] = -(double)lambda[i] * e[i];
    }
    in.att[0] = (float)(0.1 + e[0]);
    in.att[1] = (float)(-0.05 + e[1]);
    in.att[2] = (float)(0.3 + e[2]);
    in.sp[0] = 0.1f;
    in.sp[1] = -0.05f;
    in.sp[2] = 0.3f;
    double att[3] = { (double)in.att[0], (double)in.att[1], (double)in.att[2] };
    double pqr[3];
    ref_body_rates(att, xdot_ref, pqr);
    for (int i = 0; i < 3; i++) {
      in.rates[i] = (float)pqr[i];
    }
    in.sp_ddot[0] = 1.0f;
    const float fb[3] = { 0.01f * (float)sin(t), -0.02f, 0.003f };
    (void)smc_feedback(&ctrl, fb);
    struct smc_output out;
    smc_step(&ctrl, &in, &out);
    double xdot[3], v[3], nu[3];
    for (int i = 0; i < 3; i++) {
      pqr[i] = (double)in.rates[i];
    }
    ref_euler_rates(att, pqr, xdot);
    for (int i = 0; i < 3; i++) {
      const double kp = (double)lambda[i] * (double)mu[i] / (double)g.phi_bl;
      const double kd = (double)lambda[i] + (double)mu[i] / (double)g.phi_bl;
      const double ee = att[i] - (double)in.sp[i];
      CK_REQUIRE(fabs((double)out.sigma[i]) < 1e-4 * (double)g.phi_bl, "sigma %g outside the linear region",
                 (double)out.sigma[i]);
      v[i] = (double)in.sp_ddot[i] - kp * ee - kd * xdot[i];
    }
    ref_body_accel(att, xdot, v, nu);
    for (int i = 0; i < 3; i++) {
      const double u = (double)ctrl.incr.u_f[i] + j[i] * (nu[i] - (double)ctrl.incr.accel_f[i]);
      /* float rounding of terms of size J (kp |e| + kd |edot| + |omegadot_f|) */
      const double scale = fabs((double)ctrl.incr.u_f[i]) +
                           j[i] * (300.0 * 0.06 + 40.0 * 0.6 + fabs((double)ctrl.incr.accel_f[i]) + 2.0);
      CK_CLOSE(out.u[i], u, 2e-6 * scale);
    }
  }
}
END_TEST

/**
 * One-axis roll plant (level, pitch and yaw at rest: M = I, Mdot = 0):
 * J phi'' = u_a + d(t, phi), tau u_a' = u_cmd - u_a (zero-order-held u_cmd),
 * RK4 with 20 substeps. d: the pendulum torque of the paper model plus a
 * bounded, slowly varying disturbance. Returns max over the run of
 * s sdot where |s| >= Phi after t_skip, and the first time |s| < Phi.
 */
struct roll_run {
  double worst;    ///< max of s sdot / |s| outside the layer (<= -eta wanted)
  double t_reach;  ///< first time |sigma| <= Phi
  double s_end;    ///< |sigma| at the end
};

static void roll_deriv(double J, double tau, double ucmd, double t, const double x[3], double dx[3])
{
  const double d = -0.42 * 9.81 * 0.03 * sin(x[0]) + 0.02 * sin(2.0 * t) + 0.01;
  dx[0] = x[1];
  dx[1] = (x[2] + d) / J;
  dx[2] = (tau > 0.0) ? (ucmd - x[2]) / tau : 0.0;
}

static struct roll_run roll_run(enum smc_law law, float mu, float phi_bl, double plant_tau, double t_end)
{
  struct smc_gains g;
  incr_gains(50.0f, 0.70710678f, 0.02f, &g);
  g.phi_bl = phi_bl;
  for (int i = 0; i < 3; i++) {
    g.axis[i].mu = mu;
  }
  static struct smc_ctrl ctrl;
  incr_ctrl(&ctrl, law, &g);
  double J[3];
  ref_j(&ctrl.cfg.model, J);
  double x[3] = { 0.5, 0.0, 0.0 }; /* phi, p, u_a */
  struct roll_run r = { -INFINITY, -1.0, 0.0 };
  double s_prev = NAN;
  double s_prev2 = NAN;
  const int n_end = (int)(t_end / DT);
  for (int n = 0; n < n_end; n++) {
    struct smc_input in;
    memset(&in, 0, sizeof in);
    in.att[0] = (float)x[0];
    in.rates[0] = (float)x[1];
    struct smc_output out;
    smc_step(&ctrl, &in, &out);
    const double s = (double)out.sigma[0];
    if (r.t_reach < 0.0 && fabs(s) <= (double)phi_bl) {
      r.t_reach = n * DT;
    }
    if (n >= 2 && n * DT > 0.1 && fabs(s_prev) >= (double)phi_bl) {
      const double sdot = (s - s_prev2) / (2.0 * DT); /* central difference at tick n - 1 */
      const double v = s_prev * sdot / fabs(s_prev);
      r.worst = (v > r.worst) ? v : r.worst;
    }
    s_prev2 = s_prev;
    s_prev = s;
    r.s_end = fabs(s);
    /* the mixer realises the command exactly (no saturation here) */
    (void)smc_feedback(&ctrl, out.u);
    const int sub = 20;
    const double h = DT / sub;
    for (int k = 0; k < sub; k++) {
      const double t = n * DT + k * h;
      double k1[3], k2[3], k3[3], k4[3], y[3];
      roll_deriv(J[0], plant_tau, (double)out.u[0], t, x, k1);
      for (int i = 0; i < 3; i++) y[i] = x[i] + 0.5 * h * k1[i];
      roll_deriv(J[0], plant_tau, (double)out.u[0], t + 0.5 * h, y, k2);
      for (int i = 0; i < 3; i++) y[i] = x[i] + 0.5 * h * k2[i];
      roll_deriv(J[0], plant_tau, (double)out.u[0], t + 0.5 * h, y, k3);
      for (int i = 0; i < 3; i++) y[i] = x[i] + h * k3[i];
      roll_deriv(J[0], plant_tau, (double)out.u[0], t + h, y, k4);
      for (int i = 0; i < 3; i++) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
  }
  return r;
}

/* Spec 4.7.6: with the actuator model right (plant lag = act_tau) and the
 * increment residual delta (filter delay times the change of the lumped
 * torque, well under mu tanh(1) here), sigma sigmadot <= -eta |sigma|
 * outside the boundary layer, eta = mu tanh(1) - delta > 0; so the layer is
 * reached by |sigma_0| / eta plus the filter's start-up (0.1 s). */
START_TEST(test_incr_sliding_condition)
{
  for (int law = SMC_LAW_ISMC; law <= SMC_LAW_INTSMC; law++) {
    /* SMC surface: sigma_0 = lambda e_0 = 2.5; NTSMC: e_0 = 0.5 */
    const float mu = 10.0f;
    const float phi_bl = 0.1f;
    const struct roll_run r = roll_run((enum smc_law)law, mu, phi_bl, 0.02, 3.0);
    /* the reaching rate in sigma: mu for SMC, k mu |edot|^(r-1) for NTSMC
     * (which only says sigma sigmadot < 0): the bound applies to ismc */
    const double eta = (law == SMC_LAW_ISMC) ? 0.5 * (double)mu * tanh(1.0) : 0.0;
    CK_REQUIRE(r.worst <= -eta, "law %d: s sdot / |s| = %g > -eta = %g outside the layer", law, r.worst, -eta);
    const double s0 = (law == SMC_LAW_ISMC) ? 5.0 * 0.5 : 0.5;
    if (law == SMC_LAW_ISMC) {
      CK_REQUIRE(r.t_reach >= 0.0 && r.t_reach <= 0.1 + s0 / eta, "law %d: layer reached at %g s, bound %g s", law,
                 r.t_reach, 0.1 + s0 / eta);
    } else {
      CK_REQUIRE(r.t_reach >= 0.0 && r.t_reach <= 3.0, "law %d: layer not reached", law);
    }
    CK_REQUIRE(r.s_end <= (double)phi_bl, "law %d: |sigma| = %g left the layer", law, r.s_end);
  }
}
END_TEST

/* With the rotors 2x slower than the model (plant lag 0.04 s, act_tau
 * 0.02 s) the residual grows but the bounded switching term still holds the
 * surface: the layer is reached and kept (spec 4.7.6, "model wrong"). */
START_TEST(test_incr_slow_rotors_still_slide)
{
  const struct roll_run r = roll_run(SMC_LAW_ISMC, 10.0f, 0.1f, 0.04, 3.0);
  CK_REQUIRE(r.t_reach >= 0.0 && r.t_reach <= 1.0, "layer reached at %g s", r.t_reach);
  CK_REQUIRE(r.s_end <= 0.1, "|sigma| = %g at the end", r.s_end);
}
END_TEST

/* Hold: the torque is held, the filters frozen; on recovery they re-anchor
 * at the held command (u_f = held u, omegadot_f = 0). SAFE: at zero. */
START_TEST(test_incr_hold_and_safe)
{
  struct smc_gains g;
  incr_gains(50.0f, 0.7f, 0.02f, &g);
  static struct smc_ctrl ctrl;
  incr_ctrl(&ctrl, SMC_LAW_ISMC, &g);
  ctrl.cfg.hold_ticks = 3;
  struct smc_input in;
  test_input(&in);
  struct smc_output out;
  for (int n = 0; n < 20; n++) {
    smc_step(&ctrl, &in, &out);
  }
  const struct smc_output good = out;
  struct smc_input bad = in;
  bad.rates[1] = NAN;
  smc_step(&ctrl, &bad, &out);
  ck_assert_uint_ne(out.status & SMC_STATUS_HOLD, 0u);
  for (int i = 0; i < 3; i++) {
    CK_EXACT(out.u[i], good.u[i]);
  }
  smc_step(&ctrl, &in, &out); /* recovery, no report: anchored at the held command */
  ck_assert_uint_eq(out.status & (SMC_STATUS_HOLD | SMC_STATUS_SAFE), 0u);
  double u[3], mag[3], uf[3], accf[3];
  for (int i = 0; i < 3; i++) {
    CK_EXACT(ctrl.incr.u_f[i], good.u[i]);
    CK_EXACT(ctrl.incr.act[i], good.u[i]);
    CK_EXACT(ctrl.incr.accel_f[i], 0.0f);
    CK_EXACT(ctrl.incr.rate_f[i], in.rates[i]);
    uf[i] = (double)good.u[i];
    accf[i] = 0.0;
  }
  ref_incr_u(&ctrl, &in, uf, accf, u, mag);
  for (int i = 0; i < 3; i++) {
    CK_CLOSE(out.u[i], u[i], 1e-5 * mag[i]);
  }
  for (int n = 0; n < 4; n++) {
    smc_step(&ctrl, &bad, &out); /* 3 held, then SAFE */
  }
  ck_assert_uint_ne(out.status & SMC_STATUS_SAFE, 0u);
  smc_step(&ctrl, &in, &out); /* after SAFE, no report: anchored at zero torque */
  for (int i = 0; i < 3; i++) {
    CK_EXACT(ctrl.incr.u_f[i], 0.0f);
    uf[i] = 0.0;
  }
  ref_incr_u(&ctrl, &in, uf, accf, u, mag);
  for (int i = 0; i < 3; i++) {
    CK_FINITE(out.u[i]);
    CK_CLOSE(out.u[i], u[i], 1e-5 * mag[i]);
  }
  /* a non-finite report is refused: the core's own command is taken */
  const float nan3[3] = { NAN, 0.0f, 0.0f };
  ck_assert(!smc_feedback(&ctrl, nan3));
  const struct smc_output prev = out;
  smc_step(&ctrl, &in, &out);
  for (int i = 0; i < 3; i++) {
    CK_FINITE(out.u[i]);
  }
  (void)prev;
}
END_TEST

/* Law switches: into an incremental law the filters anchor at the last
 * command (the trim torque is kept, no filter transient); ismc <-> intsmc
 * keeps them running (their state is the law-independent measurement);
 * out of one, the model-inversion law is itself. Gain changes keep the
 * filter state and take the new coefficients from the next tick. */
START_TEST(test_incr_switching_and_gains)
{
  struct smc_gains g;
  incr_gains(50.0f, 0.7f, 0.02f, &g);
  static struct smc_ctrl a;
  static struct smc_ctrl b;
  struct smc_config cfg;
  smc_config_default(&cfg);
  cfg.gains = g;
  cfg.law = SMC_LAW_SMC;
  ck_assert_int_eq(smc_init(&a, &cfg), SMC_OK);
  smc_enter(&a);
  struct smc_input in;
  test_input(&in);
  struct smc_output out;
  for (int n = 0; n < 10; n++) {
    smc_step(&a, &in, &out);
  }
  const struct smc_output last = out;
  ck_assert_int_eq(smc_set_law(&a, SMC_LAW_ISMC, SMC_SWITCH_TANH), SMC_OK);
  smc_step(&a, &in, &out);
  for (int i = 0; i < 3; i++) {
    CK_EXACT(a.incr.u_f[i], last.u[i]);
    CK_EXACT(a.incr.accel_f[i], 0.0f);
  }
  /* twin b: the same history on ismc all along from this state */
  b = a;
  for (int n = 0; n < 5; n++) {
    in.rates[0] += 0.01f;
    smc_step(&a, &in, &out);
    smc_step(&b, &in, &out);
  }
  ck_assert_int_eq(smc_set_law(&a, SMC_LAW_INTSMC, SMC_SWITCH_TANH), SMC_OK);
  in.rates[0] += 0.01f;
  smc_step(&a, &in, &out);
  smc_step(&b, &in, &out);
  ck_assert(memcmp(&a.incr, &b.incr, sizeof a.incr) == 0); /* not re-anchored */
  /* gains: new filter, state kept: the tick advances the old state with the new coefficients */
  struct smc_gains g2 = a.cfg.gains;
  g2.incr_wn = 80.0f;
  g2.incr_act_tau = 0.0f;
  const struct smc_incr before = a.incr;
  ck_assert_int_eq(smc_set_gains(&a, &g2), SMC_OK);
  struct smc_incr_coeffs c2;
  smc_incr_coeffs_init(&g2, DTF, &c2);
  ck_assert(memcmp(&c2, &a.incr_c, sizeof c2) == 0);
  struct smc_incr expect;
  const float *u_real = last.u; /* placeholder, replaced below */
  (void)u_real;
  smc_incr_filter(&c2, &before, &expect, in.rates, a.last.u); /* no report: the core's own last command */
  smc_step(&a, &in, &out);
  ck_assert(memcmp(&expect, &a.incr, sizeof expect) == 0);
  /* out of the incremental laws: the plain law, bit for bit its twin's */
  static struct smc_ctrl c;
  cfg.law = SMC_LAW_SMC;
  cfg.gains = g2;
  ck_assert_int_eq(smc_init(&c, &cfg), SMC_OK);
  ck_assert_int_eq(smc_set_law(&a, SMC_LAW_SMC, SMC_SWITCH_TANH), SMC_OK);
  struct smc_output oa, oc;
  smc_step(&a, &in, &oa);
  smc_step(&c, &in, &oc);
  for (int i = 0; i < 3; i++) {
    CK_EXACT(oa.u[i], oc.u[i]);
  }
}
END_TEST

/* The new gains are not read by the other laws: any valid values leave
 * their outputs bit-identical. */
START_TEST(test_incr_gains_do_not_touch_old_laws)
{
  for (int law = 0; law < SMC_LAW_ISMC; law++) {
    struct smc_config c1, c2;
    smc_config_default(&c1);
    c1.law = (enum smc_law)law;
    c2 = c1;
    c2.gains.incr_wn = 700.0f;
    c2.gains.incr_zeta = 3.0f;
    c2.gains.incr_act_tau = 0.5f;
    static struct smc_ctrl a, b;
    ck_assert_int_eq(smc_init(&a, &c1), SMC_OK);
    ck_assert_int_eq(smc_init(&b, &c2), SMC_OK);
    struct smc_input in;
    test_input(&in);
    for (int n = 0; n < 30; n++) {
      struct smc_output oa, ob;
      in.rates[0] += 0.003f;
      smc_step(&a, &in, &oa);
      smc_step(&b, &in, &ob);
      ck_assert(memcmp(oa.u, ob.u, sizeof oa.u) == 0);
      ck_assert(memcmp(oa.sigma, ob.sigma, sizeof oa.sigma) == 0);
    }
  }
}
END_TEST

/* Validation (spec 4.7.3): each rule its code, in order; refused sets keep the gains in force. */
START_TEST(test_incr_validation)
{
  static const struct {
    float wn, zeta, act_tau;
    enum smc_err err;
  } cases[] = {
    { 0.0f, 0.7f, 0.02f, SMC_ERR_INCR_WN },       { NAN, 0.7f, 0.02f, SMC_ERR_INCR_WN },
    { -5.0f, 0.7f, 0.02f, SMC_ERR_INCR_WN },      { INFINITY, 0.7f, 0.02f, SMC_ERR_INCR_WN },
    { 50.0f, 0.0f, 0.02f, SMC_ERR_INCR_ZETA },    { 50.0f, 10.001f, 0.02f, SMC_ERR_INCR_ZETA },
    { 50.0f, NAN, 0.02f, SMC_ERR_INCR_ZETA },     { 50.0f, 0.7f, -0.001f, SMC_ERR_INCR_ACT_TAU },
    { 50.0f, 0.7f, INFINITY, SMC_ERR_INCR_ACT_TAU }, { 50.0f, 0.7f, NAN, SMC_ERR_INCR_ACT_TAU },
    { 0.0f, 0.0f, -1.0f, SMC_ERR_INCR_WN },       { 50.0f, 0.0f, -1.0f, SMC_ERR_INCR_ZETA },
    { 1571.0f, 0.7f, 0.02f, SMC_ERR_INCR_WN_DT }, /* pi / 0.002 = 1570.8 */
    { 1570.0f, 10.0f, 0.0f, SMC_OK },             { 1e-3f, 1e-3f, 100.0f, SMC_OK },
  };
  static struct smc_ctrl ctrl;
  struct smc_gains g0;
  incr_gains(50.0f, 0.7f, 0.02f, &g0);
  incr_ctrl(&ctrl, SMC_LAW_ISMC, &g0);
  for (size_t n = 0; n < sizeof cases / sizeof cases[0]; n++) {
    struct smc_gains g = g0;
    g.incr_wn = cases[n].wn;
    g.incr_zeta = cases[n].zeta;
    g.incr_act_tau = cases[n].act_tau;
    enum smc_err e = smc_gains_validate(&g);
    if (e == SMC_OK) {
      e = smc_gains_validate_dt(&g, DTF);
    }
    ck_assert_msg(e == cases[n].err, "case %zu: %d (%s), want %d", n, (int)e, smc_err_str(e), (int)cases[n].err);
    struct smc_config cfg = ctrl.cfg;
    cfg.gains = g;
    ck_assert_int_eq(smc_config_validate(&cfg), cases[n].err);
    const struct smc_config before = ctrl.cfg;
    ck_assert_int_eq(smc_set_gains(&ctrl, &g), cases[n].err);
    if (cases[n].err != SMC_OK) {
      ck_assert(memcmp(&before, &ctrl.cfg, sizeof before) == 0);
      ck_assert(strstr(smc_err_str(e), "incr") != NULL);
    }
    ck_assert_int_eq(smc_set_gains(&ctrl, &g0), SMC_OK);
  }
  /* the incremental rules come after every older gain rule */
  struct smc_gains g = g0;
  g.incr_wn = NAN;
  g.axis[2].dob_max = 0.0f;
  ck_assert_int_eq(smc_gains_validate(&g), SMC_ERR_DOB_MAX);
  ck_assert_int_eq(smc_law_base(SMC_LAW_ISMC), SMC_LAW_SMC);
  ck_assert_int_eq(smc_law_base(SMC_LAW_INTSMC), SMC_LAW_NTSMC);
  ck_assert(!smc_law_has_dob(SMC_LAW_ISMC) && !smc_law_has_slope(SMC_LAW_INTSMC));
  ck_assert_int_eq(SMC_ERR_INCR_WN, 31);
  ck_assert_int_eq(SMC_LAW_ISMC, 7);
}
END_TEST

/* Bad input never reaches the filters, and no input makes a NaN. */
START_TEST(test_incr_never_nan)
{
  struct smc_gains g;
  incr_gains(1500.0f, 10.0f, 0.0f, &g); /* the extreme corner */
  static struct smc_ctrl ctrl;
  incr_ctrl(&ctrl, SMC_LAW_INTSMC, &g);
  uint64_t seed = 23;
  for (int n = 0; n < 20000; n++) {
    struct smc_input in;
    test_input(&in);
    float *w = (float *)&in;
    for (int k = 0; k < SMC_INPUT_FLOATS; k++) {
      w[k] += (float)ref_rand_range(&seed, -1.0, 1.0);
    }
    if (n % 97 == 0) {
      w[n % SMC_INPUT_FLOATS] = (n % 2) ? NAN : 1e30f;
    }
    const float fb[3] = { (float)ref_rand_range(&seed, -2.0, 2.0), 0.0f, (n % 50 == 0) ? INFINITY : 0.1f };
    (void)smc_feedback(&ctrl, fb);
    struct smc_output out;
    smc_step(&ctrl, &in, &out);
    for (int i = 0; i < 3; i++) {
      CK_FINITE(out.u[i]);
      CK_REQUIRE(fabsf(out.u[i]) <= ctrl.cfg.u_max[i], "u beyond u_max");
      CK_FINITE(ctrl.incr.u_f[i]);
      CK_FINITE(ctrl.incr.accel_f[i]);
    }
  }
}
END_TEST

static Suite *incr_suite(void)
{
  Suite *s = suite_create("smc_incr");
  TCase *tc = tcase_create("incr");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_incr_discretisation_exact);
  tcase_add_test(tc, test_incr_filter_step_response);
  tcase_add_test(tc, test_incr_two_ticks_by_hand);
  tcase_add_test(tc, test_incr_equivalent_indi_gains);
  tcase_add_test(tc, test_incr_sliding_condition);
  tcase_add_test(tc, test_incr_slow_rotors_still_slide);
  tcase_add_test(tc, test_incr_hold_and_safe);
  tcase_add_test(tc, test_incr_switching_and_gains);
  tcase_add_test(tc, test_incr_gains_do_not_touch_old_laws);
  tcase_add_test(tc, test_incr_validation);
  tcase_add_test(tc, test_incr_never_nan);
  suite_add_tcase(s, tc);
  return s;
}

int main(void)
{
  return test_run_suite(incr_suite());
}
