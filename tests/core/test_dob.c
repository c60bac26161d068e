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
 * @file tests/core/test_dob.c
 * @brief The disturbance observer of the *_dob laws (smc_dob.h,
 *        docs/CONTROL.md "Disturbance-observer laws") and the laws built on it.
 *
 * Every expected value is derived here from the observer's equations, not
 * from the core's code:
 *  - constant d, zero-order-held plant xdot_n = xdot_{n-1} + dt (a_{n-1} + d):
 *    the raw error obeys d - dhat_n = (1 - L dt)^n d exactly (the discrete
 *    form of 1 - exp(-L t)), the filtered one the cascade closed form
 *    eps_n = q^n d + beta d p (p^n - q^n) / (p - q), p = 1 - L dt, q = 1 - beta;
 *  - varying d: e_n = p e_{n-1} + (d_n - d_{n-1}) gives the ISS bound
 *    |e_n| <= B_n = |p| B_{n-1} + |d_n - d_{n-1}| (-> sup|d'| / L), and the
 *    filter eps_n = q (eps_{n-1} + Delta d_n) + beta e_n its own;
 *  - closed loop on the core's own model (c = 0, Jr = 0, equal inertias:
 *    Eq. 8 is then xddot = u / J exactly) with a disturbance: the raw
 *    estimate follows the closed form, the error converges to 0 where the
 *    base law keeps its standing error (closed form: NTSMC
 *    e = Phi atanh(d / (k mu)), SMC e = atanh(d / mu) / lambda), and
 *    sigma sigmadot <= 0 wherever k mu |s(sigma)| exceeds the ISS bound;
 *  - rotor saturation: with the realised torque fed back the estimate stays
 *    within the constant-d closed form, without it it winds up;
 *  - hold (frozen, resumed), SAFE (reset to 0), clamp with anti-windup,
 *    bumpless switching in, out (fade q^n to an exact 0) and between
 *    observer laws.
 * Float tolerances: the observer integrates z with |z| ~ L |xdot|, so its
 * rounding is a few float eps of L |xdot| + |a| + |d| per tick, damped by
 * the error recursion with rate min(L dt, 2 - L dt).
 */

#include <float.h>
#include <math.h>
#include <string.h>

#include "smc_controller.h"
#include "smc_dob.h"
#include "smc_ref.h"
#include "test_main.h"

#define DT 0.002
#define DTF 0.002f

static void dob_gains(float L, float tau, float dmax, struct smc_axis_gains *g)
{
  struct smc_gains all;
  smc_gains_default(&all);
  *g = all.axis[0];
  g->dob_L = L;
  g->dob_tau = tau;
  g->dob_max = dmax;
}

/** One observer under test, with its discrete constants computed here. */
struct dob_case {
  struct smc_dob_coeffs c;
  struct smc_dob s;
  double Ldt;  ///< L dt
  double beta; ///< dt / (tau + dt)
};

static void dob_case_init(float L, float tau, float dmax, struct dob_case *k)
{
  struct smc_axis_gains g;
  dob_gains(L, tau, dmax, &g);
  smc_dob_coeffs_from_gains(&g, DTF, &k->c);
  k->Ldt = (double)L * (double)DTF;
  k->beta = (double)DTF / ((double)tau + (double)DTF);
}

/** filtered error of the cascade, constant d, both estimates from 0 */
static double cascade_eps(double d, double p, double q, double beta, int n)
{
  double pn = pow(p, n), qn = pow(q, n);
  if (fabs(p - q) < 1e-12) {
    return qn * d + beta * d * n * pn;
  }
  return qn * d + beta * d * p * (pn - qn) / (p - q);
}

/* ---------------- the observer alone ---------------- */

START_TEST(test_dob_constant_closed_form)
{
  const float Ls[] = { 30.0f, 30.0f, 500.0f, 800.0f, 5.0f, 120.0f };
  const float taus[] = { 0.02f, 0.0f, 0.0f, 0.01f, 0.1f, 0.005f };
  for (size_t k = 0; k < sizeof Ls / sizeof Ls[0]; k++) {
    struct dob_case o;
    dob_case_init(Ls[k], taus[k], 1e4f, &o);
    const struct smc_dob_coeffs c = o.c;
    struct smc_dob s;
    const double Ldt = o.Ldt, beta = o.beta;
    const double p = 1.0 - Ldt, q = 1.0 - beta;
    const double d = 7.3;
    double xdot = 0.4, xdot_max = 0.4;
    smc_dob_anchor(&c, &s, 0.0f, (float)xdot);
    ck_assert(s.raw == 0.0f && s.est == 0.0f);
    const double scale_rate = fmin(Ldt, 2.0 - Ldt);
    for (int n = 1; n <= 600; n++) {
      /* any realised acceleration: the observer must not depend on it */
      const float a = (float)(3.0 * sin(0.05 * n) - 1.0);
      xdot += DT * ((double)a + d);
      xdot_max = fmax(xdot_max, fabs(xdot));
      const float est = smc_dob_update(&c, &s, (float)xdot, a);
      const double tol = 16.0 * (double)FLT_EPSILON * ((double)Ls[k] * xdot_max + 4.0 + d) / scale_rate;
      CK_CLOSE(s.raw, d - d * pow(p, n), tol);
      CK_CLOSE(est, d - cascade_eps(d, p, q, beta, n), tol);
      ck_assert(est == s.est);
    }
    if (Ls[k] == 500.0f) {
      /* L dt = 1: dead-beat, exact after one tick (checked above at n = 1) */
      CK_CLOSE(s.raw, d, 1e-3);
    }
  }
}
END_TEST

START_TEST(test_dob_iss_bound)
{
  const float Ls[] = { 30.0f, 80.0f, 700.0f };
  const float taus[] = { 0.0f, 0.02f, 0.005f };
  for (size_t k = 0; k < sizeof Ls / sizeof Ls[0]; k++) {
    struct dob_case o;
    dob_case_init(Ls[k], taus[k], 1e4f, &o);
    const struct smc_dob_coeffs c = o.c;
    struct smc_dob s;
    const double beta = o.beta;
    const double p = fabs(1.0 - o.Ldt), q = 1.0 - beta;
    uint64_t seed = 77u + k;
    double xdot = 0.0, d_prev = 0.0, walk = 0.0;
    smc_dob_anchor(&c, &s, 0.0f, 0.0f);
    double B = 0.0, Be = 0.0, worst_tail = 0.0, sup_dd = 0.0;
    for (int n = 1; n <= 3000; n++) {
      const double t = n * DT;
      walk += ref_rand_range(&seed, -0.02, 0.02);
      const double d = 6.0 * sin(2.0 * t) + 2.0 * sin(11.0 * t) + walk; /* held over tick n */
      const float a = (float)ref_rand_range(&seed, -5.0, 5.0);
      /* plant over [t_{n-1}, t_n] under d_{n-1}; the estimate at n is of d_{n-1} ... */
      xdot += DT * ((double)a + d_prev);
      smc_dob_update(&c, &s, (float)xdot, a);
      /* ... and is used against d_n: e_n = p e_{n-1} + (d_n - d_{n-1}) */
      const double dd = fabs(d - d_prev);
      sup_dd = fmax(sup_dd, dd);
      const double round = 16.0 * (double)FLT_EPSILON * ((double)Ls[k] * fabs(xdot) + 20.0);
      B = p * B + dd + round;
      Be = q * (Be + dd) + beta * B + round;
      const double e = d - (double)s.raw, eps = d - (double)s.est;
      CK_REQUIRE(fabs(e) <= B, "L %g: |d - dhat| = %g > ISS bound %g at tick %d", (double)Ls[k], fabs(e),
                 B, n);
      CK_REQUIRE(fabs(eps) <= Be, "L %g: |d - dhat_f| = %g > bound %g at tick %d", (double)Ls[k],
                 fabs(eps), Be, n);
      if (n > 1500) {
        worst_tail = fmax(worst_tail, fabs(e));
      }
      d_prev = d;
    }
    /* the bound is the textbook one, sup|Delta d| / (1 - |p|) = sup|d'| / L for L dt <= 1 */
    CK_REQUIRE(worst_tail <= 1.001 * sup_dd / (1.0 - p) + 1e-3, "tail %g", worst_tail);
  }
}
END_TEST

/* Gyro noise: white n (std sigma) on xdot, no disturbance. The raw estimate
 * is L n filtered by (1 - z^-1) / (1 - p z^-1), whose impulse response
 * L, -L^2 dt p^(k-1) has energy L^2 2 / (2 - L dt); the low-pass (white
 * gain beta / (2 - beta)) can only attenuate this high-pass noise more
 * (Chebyshev's integral inequality), so std(dhat_f) <= std(dhat) sqrt(beta / (2 - beta)). */
START_TEST(test_dob_noise_gain)
{
  const float Ls[] = { 30.0f, 200.0f, 30.0f };
  const float taus[] = { 0.0f, 0.0f, 0.02f };
  for (size_t k = 0; k < 3; k++) {
    struct dob_case o;
    dob_case_init(Ls[k], taus[k], 1e4f, &o);
    const struct smc_dob_coeffs c = o.c;
    struct smc_dob s;
    smc_dob_anchor(&c, &s, 0.0f, 0.0f);
    uint64_t seed = 99u;
    const double sigma = 0.2 * REF_PI / 180.0; /* 0.2 deg/s, the campaigns' gyro */
    double s2r = 0.0, s2f = 0.0;
    const int n_ticks = 200000;
    for (int n = 0; n < n_ticks; n++) {
      const double u1 = ref_rand01(&seed) + 1e-300, u2 = ref_rand01(&seed);
      const double noise = sigma * sqrt(-2.0 * log(u1)) * cos(2.0 * REF_PI * u2);
      smc_dob_update(&c, &s, (float)noise, 0.0f);
      if (n >= 1000) {
        s2r += (double)s.raw * (double)s.raw;
        s2f += (double)s.est * (double)s.est;
      }
    }
    const double std_raw = sqrt(s2r / (n_ticks - 1000)), std_f = sqrt(s2f / (n_ticks - 1000));
    const double Ldt = o.Ldt, beta = o.beta;
    const double want = (double)Ls[k] * sigma * sqrt(2.0 / (2.0 - Ldt));
    CK_CLOSE(std_raw, want, 0.03 * want);
    if (taus[k] > 0.0f) {
      CK_REQUIRE(std_f <= std_raw * sqrt(beta / (2.0 - beta)), "filtered noise %g above the bound %g", std_f,
                 std_raw * sqrt(beta / (2.0 - beta)));
      CK_REQUIRE(std_f < 0.3 * std_raw, "the low-pass did not cut the noise (%g vs %g)", std_f, std_raw);
    } else {
      CK_CLOSE(std_f, std_raw, 1e-5 * std_raw); /* beta = 1: est = raw up to rounding */
    }
  }
}
END_TEST

START_TEST(test_dob_clamp_antiwindup)
{
  struct smc_axis_gains g;
  struct smc_dob_coeffs c;
  struct smc_dob s;
  dob_gains(30.0f, 0.0f, 200.0f, &g);
  smc_dob_coeffs_from_gains(&g, DTF, &c);
  double xdot = 0.0;
  smc_dob_anchor(&c, &s, 0.0f, 0.0f);
  for (int n = 0; n < 300; n++) { /* d = 1000 beyond the clamp for 0.6 s */
    xdot += DT * 1000.0;
    smc_dob_update(&c, &s, (float)xdot, 0.0f);
    CK_REQUIRE(fabsf(s.raw) <= 200.0f && fabsf(s.est) <= 200.0f, "estimate beyond dob_max");
  }
  ck_assert(s.raw == 200.0f && s.est == 200.0f);
  /* d falls to 0: the estimate leaves the bound at once, 200 (1 - L dt)^n, no unwinding */
  for (int n = 1; n <= 50; n++) {
    smc_dob_update(&c, &s, (float)xdot, 0.0f);
    /* rounding of z = dhat - L xdot with L xdot = 18000 here */
    CK_CLOSE(s.raw, 200.0 * pow(1.0 - 30.0 * (double)DTF, n), 16.0 * (double)FLT_EPSILON * (30.0 * xdot + 200.0));
  }
  /* anchor clamps too, and the fade goes to exactly 0 as q^n */
  dob_gains(30.0f, 0.02f, 50.0f, &g);
  smc_dob_coeffs_from_gains(&g, DTF, &c);
  smc_dob_anchor(&c, &s, -80.0f, 3.0f);
  ck_assert(s.est == -50.0f && s.raw == -50.0f);
  CK_CLOSE(s.z, -50.0 - 90.0, 1e-4);
  const double q = 1.0 - (double)DTF / (0.02 + (double)DTF);
  int n = 0;
  while (s.est != 0.0f && n < 10000) {
    n++;
    smc_dob_fade(&c, &s);
    if (s.est != 0.0f) {
      CK_CLOSE(s.est, -50.0 * pow(q, n), 1e-5 * 50.0 * pow(q, n) + 1e-9);
    }
  }
  /* flushed when below SMC_DOB_FLUSH: n = ceil(ln(flush / 50) / ln q) */
  ck_assert_int_eq(n, (int)ceil(log(1e-6 / 50.0) / log(q)));
  ck_assert(s.raw == 0.0f);
}
END_TEST

/* ---------------- the laws: their base law's surface and reaching law ---------------- */

/* The base of each observer law, stated here (CONTROL.md "Disturbance-observer laws"), not taken from the core. */
static const enum smc_law k_dob_laws[] = { SMC_LAW_NTSMC_DOB, SMC_LAW_SVNTSMC_DOB, SMC_LAW_SMC_DOB };
static const enum smc_law k_base_laws[] = { SMC_LAW_NTSMC, SMC_LAW_SVNTSMC, SMC_LAW_SMC };

START_TEST(test_dob_laws_are_their_base)
{
  struct smc_gains gs;
  smc_gains_default(&gs);
  gs.axis[0].lambda = 3.0f; /* SMC and NTSMC differ clearly */
  struct smc_axis_coeffs c;
  smc_axis_coeffs_from_gains(&gs.axis[0], &c);
  const struct ref_axis a = ref_axis_from_gains(&gs.axis[0]);
  uint64_t seed = 5u;
  for (int l = 0; l < 3; l++) {
    for (int n = 0; n < 200; n++) {
      const double e = ref_rand_range(&seed, -1.0, 1.0), edot = ref_rand_range(&seed, -4.0, 4.0);
      const double xdd = ref_rand_range(&seed, -5.0, 5.0), f = ref_rand_range(&seed, 0.2, 5.0);
      const double fdot = ref_rand_range(&seed, -2.0, 2.0);
      float sg;
      const float v = smc_law_axis(k_dob_laws[l], SMC_SWITCH_TANH, 1.0f, &c, (float)e, (float)edot, (float)xdd,
                                   (float)f, (float)fdot, &sg);
      const struct ref_law r = ref_law_axis(k_base_laws[l], SMC_SWITCH_TANH, 1.0, &a, (double)(float)e,
                                            (double)(float)edot, (double)(float)xdd, (double)(float)f,
                                            (double)(float)fdot);
      CK_CLOSE(sg, r.sigma, 1e-5 * r.sigma_mag + 1e-30);
      CK_CLOSE(v, r.v, 1e-5 * r.v_mag + 1e-30);
    }
  }
  /* through smc_step: the first tick (estimate 0) is the base law's, bit for bit */
  for (int l = 0; l < 3; l++) {
    struct smc_config cfg;
    smc_config_default(&cfg);
    static struct smc_ctrl x, y;
    struct smc_output ox, oy;
    struct smc_input in;
    memset(&in, 0, sizeof in);
    in.att[0] = 0.2f;
    in.att[1] = -0.1f;
    in.rates[0] = 1.5f;
    in.rates[2] = -0.7f;
    in.sp[0] = 0.5f;
    in.omr = 50.0f;
    cfg.law = k_dob_laws[l];
    ck_assert_int_eq(smc_init(&x, &cfg), SMC_OK);
    cfg.law = k_base_laws[l];
    ck_assert_int_eq(smc_init(&y, &cfg), SMC_OK);
    smc_step(&x, &in, &ox);
    smc_step(&y, &in, &oy);
    ck_assert(memcmp(ox.u, oy.u, sizeof ox.u) == 0 && memcmp(ox.sigma, oy.sigma, sizeof ox.sigma) == 0);
    ck_assert(memcmp(ox.f, oy.f, sizeof ox.f) == 0 && memcmp(ox.fdot, oy.fdot, sizeof ox.fdot) == 0);
  }
}
END_TEST

/* ---------------- closed loop through smc_step ---------------- */

#define RIG_J 2e-3f

struct rig {
  struct smc_ctrl ctrl;
  double x[3], xd[3];
  double u_sat;   ///< plant torque limit
  bool feedback;  ///< report the applied torques with smc_feedback()
  double u_app[3];
};

static void rig_config(struct smc_config *c, enum smc_law law)
{
  smc_config_default(c);
  c->law = law;
  c->model.c = 0.0f;
  c->model.Jr = 0.0f;
  c->model.Jxx = RIG_J;
  c->model.Jyy = RIG_J;
  c->model.Jzz = RIG_J;
}

static void rig_init(struct rig *r, const struct smc_config *c)
{
  memset(r, 0, sizeof *r);
  ck_assert_int_eq(smc_init(&r->ctrl, c), SMC_OK);
  smc_enter(&r->ctrl);
  r->u_sat = INFINITY;
  r->feedback = true;
}

static void rig_input(const struct rig *r, struct smc_input *in)
{
  double pqr[3];
  memset(in, 0, sizeof *in);
  ref_body_rates(r->x, r->xd, pqr);
  for (int i = 0; i < 3; i++) {
    in->att[i] = (float)r->x[i];
    in->rates[i] = (float)pqr[i];
  }
}

/* One tick: the controller on the plant's state, then the plant over dt
 * under the held (and possibly saturated) torque plus the disturbance d. */
/* The plant over one tick under the (possibly saturated) torque u plus d. */
static void rig_plant(struct rig *r, const float u_cmd[3], const double d[3], float uf[3])
{
  for (int i = 0; i < 3; i++) {
    const double u = fmax(-r->u_sat, fmin(r->u_sat, (double)u_cmd[i]));
    r->u_app[i] = u;
    uf[i] = (float)u;
    const double acc = u / (double)RIG_J + d[i];
    r->x[i] += r->xd[i] * DT + 0.5 * acc * DT * DT;
    r->xd[i] += acc * DT;
  }
}

static void rig_tick(struct rig *r, const double d[3], struct smc_output *o)
{
  struct smc_input in;
  rig_input(r, &in);
  smc_step(&r->ctrl, &in, o);
  float uf[3];
  rig_plant(r, o->u, d, uf);
  if (r->feedback) {
    ck_assert(smc_feedback(&r->ctrl, uf));
  }
}

START_TEST(test_dob_step_constant)
{
  const double d[3] = { 2.0, -1.5, 1.0 };
  for (int l = 0; l < 3; l++) {
    struct smc_config c;
    rig_config(&c, k_dob_laws[l]);
    static struct rig r, rb;
    rig_init(&r, &c);
    c.law = k_base_laws[l];
    rig_init(&rb, &c);
    const struct ref_axis a = ref_axis_from_gains(&c.gains.axis[0]);
    const double Ldt = 30.0 * (double)DTF, beta = (double)DTF / (0.02 + (double)DTF);
    const double p = 1.0 - Ldt, q = 1.0 - beta;
    struct smc_output o, ob;
    for (int n = 0; n < 10000; n++) {
      rig_tick(&r, d, &o);
      rig_tick(&rb, d, &ob);
      for (int i = 0; i < 3; i++) {
        /* tick 0 anchors at 0, each later tick is one update */
        CK_CLOSE(r.ctrl.dob[i].raw, d[i] - d[i] * pow(p, n), 2e-4);
        CK_CLOSE(o.dhat[i], d[i] - cascade_eps(d[i], p, q, beta, n), 2e-4);
        ck_assert(ob.dhat[i] == 0.0f); /* the base law has none */
        if (n * DT >= 8.0) {
          CK_REQUIRE(fabs(r.x[i]) <= 1e-3, "law %d axis %d: |e| = %g at %g s", l, i, fabs(r.x[i]), n * DT);
        }
      }
    }
    /* the base law keeps the standing error the boundary layer gives */
    for (int i = 0; i < 3; i++) {
      const double e_ss = (k_base_laws[l] == SMC_LAW_SMC) ? atanh(d[i] / a.mu) / a.lambda
                                                          : atanh(d[i] / (a.k * a.mu));
      CK_CLOSE(rb.x[i], e_ss, 0.02 * fabs(e_ss));
      CK_REQUIRE(fabs(rb.x[i]) > 30.0 * fabs(r.x[i]), "observer did not remove the standing error");
    }
  }
}
END_TEST

/* sigma sigmadot <= 0 outside the band K |tanh(sigma / Phi)| <= E, E the ISS
 * bound of the estimate and K the law's switching authority (mu; k mu;
 * k mu / f), under a disturbance larger than K: each observer law keeps the
 * reaching condition there, its base law loses it. */
static void sigma_of_law(enum smc_law base, const struct ref_axis *a, double e, double edot, double eddot,
                         double f, double fdot, double *sg, double *sd, double *K)
{
  if (base == SMC_LAW_SMC) {
    *sg = edot + a->lambda * e;
    *sd = eddot + a->lambda * edot;
    *K = a->mu;
    return;
  }
  *sg = e + f * a->xi * ref_sig(edot, a->r);
  *sd = edot + fdot * a->xi * ref_sig(edot, a->r) + f * a->xi * a->r * pow(fabs(edot), a->r - 1.0) * eddot;
  *K = a->k * a->mu / f;
}

START_TEST(test_dob_sliding_condition)
{
  for (int l = 0; l < 3; l++) {
    for (int with_dob = 1; with_dob >= 0; with_dob--) {
      struct smc_config c;
      rig_config(&c, with_dob ? k_dob_laws[l] : k_base_laws[l]);
      static struct rig r;
      rig_init(&r, &c);
      const struct ref_axis a = ref_axis_from_gains(&c.gains.axis[0]);
      const double Phi = (double)c.gains.phi_bl;
      const double Ldt = 30.0 * (double)DTF, beta = (double)DTF / (0.02 + (double)DTF);
      const double p = 1.0 - Ldt, q = 1.0 - beta;
      double B = 0.0, Be = 0.0, d_prev = 0.0;
      int checked = 0, violated = 0;
      struct smc_output o;
      for (int n = 0; n < 5000; n++) {
        const double d0 = 12.0 * sin(3.0 * n * DT); /* > mu = 6 and k mu = 10.15 */
        const double d[3] = { d0, 0.0, 0.0 };
        /* ISS bound of this tick's filtered estimate against d_n (test_dob_iss_bound) */
        const double dd = fabs(d0 - d_prev);
        B = (n == 0) ? fabs(d0) : p * B + dd + 1e-4;
        Be = (n == 0) ? fabs(d0) : q * (Be + dd) + beta * B + 1e-4;
        const double e = r.x[0], edot = r.xd[0];
        rig_tick(&r, d, &o);
        /* sigmadot at the sample, from the plant: eddot = u / J + d */
        double sg, sd, K;
        sigma_of_law(k_base_laws[l], &a, e, edot, r.u_app[0] / (double)RIG_J + d0, (double)o.f[0],
                     (double)o.fdot[0], &sg, &sd, &K);
        const double band = (Be < K) ? Phi * atanh(Be / K) : (double)INFINITY;
        if (fabs(sg) > band * 1.01 + 1e-4) {
          checked++;
          if (sg * sd > 1e-6 * fabs(sg)) {
            violated++;
          }
        }
        d_prev = d0;
      }
      if (with_dob) {
        CK_REQUIRE(checked > 0 && violated == 0, "law %d: %d of %d ticks outside the band violate", l,
                   violated, checked);
      } else {
        CK_REQUIRE(violated > 0, "base law %d never loses the reaching condition: the check cannot fail", l);
      }
    }
  }
}
END_TEST

START_TEST(test_dob_saturation_antiwindup)
{
  for (int fb = 1; fb >= 0; fb--) {
    struct smc_config c;
    rig_config(&c, SMC_LAW_NTSMC_DOB);
    for (int i = 0; i < 3; i++) {
      c.gains.axis[i].dob_tau = 0.0f;
    }
    static struct rig r;
    rig_init(&r, &c);
    r.feedback = (fb != 0);
    r.u_sat = 0.005; /* 2.5 rad/s^2 of authority against a law that asks for about 6 */
    r.x[0] = 0.5;
    const double d[3] = { 1.0, 0.0, 0.0 };
    const double p = 1.0 - 30.0 * (double)DTF;
    double worst = 0.0;
    int sat_ticks = 0;
    struct smc_output o;
    for (int n = 0; n < 1500; n++) {
      rig_tick(&r, d, &o);
      if (fabs((double)o.u[0]) > r.u_sat) {
        sat_ticks++;
      }
      const double err = fabs((double)r.ctrl.dob[0].raw - d[0]);
      worst = fmax(worst, err - fabs(d[0]) * pow(p, n));
    }
    ck_assert_int_gt(sat_ticks, 50);
    if (fb) {
      /* realised acceleration known: the constant-d closed form holds through saturation */
      CK_REQUIRE(worst <= 1e-3, "with feedback: estimate off its closed form by %g", worst);
    } else {
      /* the shortfall is mistaken for a disturbance */
      CK_REQUIRE(worst > 2.0, "without feedback: no windup seen (%g): the test cannot fail", worst);
    }
  }
  /* refused and clamped reports */
  struct smc_config c;
  static struct smc_ctrl ctrl;
  rig_config(&c, SMC_LAW_NTSMC_DOB);
  ck_assert_int_eq(smc_init(&ctrl, &c), SMC_OK);
  const float bad[3] = { 0.1f, NAN, 0.0f };
  ck_assert(!smc_feedback(&ctrl, bad));
  ck_assert(!ctrl.fb_valid);
  const float big[3] = { 5.0f, -5.0f, 0.5f };
  ck_assert(smc_feedback(&ctrl, big));
  ck_assert(ctrl.fb_u[0] == 1.0f && ctrl.fb_u[1] == -1.0f && ctrl.fb_u[2] == 0.5f);
}
END_TEST

START_TEST(test_dob_hold_and_safe)
{
  struct smc_config c;
  rig_config(&c, SMC_LAW_SVNTSMC_DOB);
  c.hold_ticks = 10u;
  static struct rig r;
  rig_init(&r, &c);
  /* a moving disturbance, so that the estimate is moving when the input goes bad */
  double d[3] = { 3.0, -2.0, 1.0 };
  struct smc_output o;
  for (int n = 0; n < 400; n++) {
    d[0] = 3.0 + 2.0 * sin(8.0 * n * DT);
    rig_tick(&r, d, &o);
  }
  for (int run = 0; run < 2; run++) {
    const int bad_ticks = (run == 0) ? 3 : 15; /* within the hold, then beyond it (SAFE) */
    struct smc_dob frozen[3];
    memcpy(frozen, r.ctrl.dob, sizeof frozen);
    const struct smc_output last = o;
    for (int k = 0; k < bad_ticks; k++) {
      struct smc_input in;
      rig_input(&r, &in);
      in.att[0] = NAN;
      smc_step(&r.ctrl, &in, &o);
      float uf[3];
      rig_plant(&r, o.u, d, uf); /* the vehicle moves on under the held (or safe) command */
      CK_REQUIRE(memcmp(frozen, r.ctrl.dob, sizeof frozen) == 0, "estimate moved on bad input");
      if (k < 10) {
        ck_assert(o.status & SMC_STATUS_HOLD);
        ck_assert(memcmp(o.dhat, last.dhat, sizeof o.dhat) == 0);
      } else {
        ck_assert(o.status & SMC_STATUS_SAFE);
        ck_assert(o.dhat[0] == 0.0f && o.dhat[1] == 0.0f && o.dhat[2] == 0.0f);
      }
    }
    rig_tick(&r, d, &o); /* recovery */
    for (int i = 0; i < 3; i++) {
      if (run == 0) {
        ck_assert(o.dhat[i] == frozen[i].est); /* resumed where it was frozen */
      } else {
        ck_assert(o.dhat[i] == 0.0f); /* restarted */
      }
    }
    d[0] = 3.0;
    for (int n = 0; n < 400; n++) { /* and it converges again */
      rig_tick(&r, d, &o);
    }
    for (int i = 0; i < 3; i++) {
      CK_CLOSE(o.dhat[i], d[i], 1e-3);
    }
  }
}
END_TEST

START_TEST(test_dob_bumpless_switching)
{
  const double d[3] = { 2.5, 1.0, -0.5 };
  struct smc_config c;
  rig_config(&c, SMC_LAW_NTSMC);
  static struct rig r, twin;
  struct smc_output o, ot;
  /* (a) into: the first tick of the observer law is the base law's, bit for bit */
  rig_init(&r, &c);
  rig_init(&twin, &c);
  for (int n = 0; n < 300; n++) {
    rig_tick(&r, d, &o);
  }
  ck_assert_int_eq(smc_set_law(&r.ctrl, SMC_LAW_NTSMC_DOB, SMC_SWITCH_TANH), SMC_OK);
  {
    struct smc_input in;
    rig_input(&r, &in);
    twin.ctrl.sp_prev_valid = false;
    smc_step(&twin.ctrl, &in, &ot); /* NTSMC has no memory but sp_prev: same output */
  }
  rig_tick(&r, d, &o);
  ck_assert(memcmp(o.u, ot.u, sizeof o.u) == 0);
  ck_assert(o.dhat[0] == 0.0f);
  for (int n = 0; n < 600; n++) {
    rig_tick(&r, d, &o);
  }
  CK_CLOSE(o.dhat[0], d[0], 1e-3);
  /* (c) between observer laws: the estimate goes on as if nothing happened */
  {
    static struct smc_ctrl stay;
    stay = r.ctrl;
    struct smc_input in;
    rig_input(&r, &in);
    ck_assert_int_eq(smc_set_law(&r.ctrl, SMC_LAW_SVNTSMC_DOB, SMC_SWITCH_TANH), SMC_OK);
    smc_step(&stay, &in, &ot);
    smc_step(&r.ctrl, &in, &o);
    ck_assert(memcmp(o.dhat, ot.dhat, sizeof o.dhat) == 0);
    ck_assert(memcmp(r.ctrl.dob, stay.dob, sizeof stay.dob) == 0);
    smc_feedback(&r.ctrl, o.u);
  }
  /* (b) out: the estimate fades as q^n to an exact 0; then the base law, bit for bit */
  const float est0[3] = { o.dhat[0], o.dhat[1], o.dhat[2] };
  ck_assert_int_eq(smc_set_law(&r.ctrl, SMC_LAW_NTSMC, SMC_SWITCH_TANH), SMC_OK);
  const double q = 1.0 - (double)DTF / (0.02 + (double)DTF);
  int n = 0;
  while (o.dhat[0] != 0.0f || o.dhat[1] != 0.0f || o.dhat[2] != 0.0f) {
    n++;
    ck_assert_int_lt(n, 1000);
    rig_tick(&r, d, &o);
    for (int i = 0; i < 3; i++) {
      if (o.dhat[i] != 0.0f) {
        CK_CLOSE(o.dhat[i], (double)est0[i] * pow(q, n), 1e-5 * fabs((double)est0[i]));
      }
    }
  }
  ck_assert_int_gt(n, 100); /* faded, not dropped */
  struct smc_input in;
  rig_input(&r, &in);
  smc_step(&twin.ctrl, &in, &ot);
  smc_step(&r.ctrl, &in, &o);
  ck_assert(memcmp(o.u, ot.u, sizeof o.u) == 0);
}
END_TEST

/* The realised acceleration a = v + (u_real - u_inv) / J' of one tick, seen
 * through the next update: z moves by -L dt a, so a torque shortfall delta
 * (mixer feedback, or the core's own u_max clamp) moves dhat by
 * +L dt delta / J', J' = Jxx + m c^2, Jyy + m c^2, Jzz (the inversion's). */
START_TEST(test_dob_feedback_closed_form)
{
  struct smc_config c;
  smc_config_default(&c); /* the paper's model: c != 0, Jxx != Jzz */
  c.law = SMC_LAW_NTSMC_DOB;
  for (int i = 0; i < 3; i++) {
    c.gains.axis[i].dob_tau = 0.0f;
  }
  const double mc2 = (double)c.model.m * (double)c.model.c * (double)c.model.c;
  const double J[3] = { (double)c.model.Jxx + mc2, (double)c.model.Jyy + mc2, (double)c.model.Jzz };
  const double Ldt = 30.0 * (double)DTF;
  struct smc_input in;
  memset(&in, 0, sizeof in);
  in.att[0] = 0.1f;
  in.att[1] = -0.05f;
  in.rates[0] = 0.4f;
  in.rates[1] = 0.2f;
  in.rates[2] = -0.3f;
  in.sp[0] = 0.3f;
  in.omr = 100.0f;
  static struct smc_ctrl a, b, k;
  struct smc_output oa, ob, ok;
  ck_assert_int_eq(smc_init(&a, &c), SMC_OK);
  ck_assert_int_eq(smc_init(&b, &c), SMC_OK);
  c.u_max[0] = 1e-3f; /* binds on roll */
  ck_assert_int_eq(smc_init(&k, &c), SMC_OK);
  smc_step(&a, &in, &oa);
  smc_step(&b, &in, &ob);
  smc_step(&k, &in, &ok);
  ck_assert(fabsf(oa.u[0]) > 2e-3f);
  ck_assert(ok.u[0] == copysignf(1e-3f, oa.u[0]));
  const double clamp_short = (double)oa.u[0] - (double)ok.u[0]; /* commanded - output */
  const float delta[3] = { 0.01f, -0.004f, 0.002f };
  float fb[3];
  for (int i = 0; i < 3; i++) {
    fb[i] = ob.u[i] - delta[i];
  }
  ck_assert(smc_feedback(&b, fb));
  smc_step(&a, &in, &oa);
  smc_step(&b, &in, &ob);
  smc_step(&k, &in, &ok);
  for (int i = 0; i < 3; i++) {
    const double want = Ldt * (double)delta[i] / J[i];
    CK_CLOSE((double)b.dob[i].raw - (double)a.dob[i].raw, want, 1e-4 * fabs(want) + 1e-5);
  }
  /* the clamp's shortfall, without any report */
  const double want_k = Ldt * clamp_short / J[0];
  CK_CLOSE((double)k.dob[0].raw - (double)a.dob[0].raw, want_k, 1e-4 * fabs(want_k));
  ck_assert(k.dob[1].raw == a.dob[1].raw && k.dob[2].raw == a.dob[2].raw);
}
END_TEST

static Suite *dob_suite(void)
{
  Suite *s = suite_create("smc_dob");
  TCase *tc = tcase_create("dob");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_dob_constant_closed_form);
  tcase_add_test(tc, test_dob_iss_bound);
  tcase_add_test(tc, test_dob_noise_gain);
  tcase_add_test(tc, test_dob_clamp_antiwindup);
  tcase_add_test(tc, test_dob_laws_are_their_base);
  tcase_add_test(tc, test_dob_step_constant);
  tcase_add_test(tc, test_dob_sliding_condition);
  tcase_add_test(tc, test_dob_saturation_antiwindup);
  tcase_add_test(tc, test_dob_feedback_closed_form);
  tcase_add_test(tc, test_dob_hold_and_safe);
  tcase_add_test(tc, test_dob_bumpless_switching);
  suite_add_tcase(s, tc);
  return s;
}

int main(void)
{
  return test_run_suite(dob_suite());
}
