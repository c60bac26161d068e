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
 * @file tests/core/test_controller.c
 * @brief The whole tick smc_step() against an independent double-precision
 *        evaluation of CONTROL_SPEC sections 1, 4 and 6: setpoint clamping,
 *        Euler kinematics, yaw wrapping, each law with both switching
 *        functions, model inversion (m c^2, m g c sin, Jr Omr), torque
 *        clamp, arming (entry, setpoint steps, wrapped yaw steps, gains and
 *        law changes), the slope function in ticks, bumpless law switching.
 */

#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "smc_controller.h"
#include "smc_ref.h"
#include "test_main.h"

#define DEG (REF_PI / 180.0)
#define ARMED_ALL (SMC_STATUS_ARMED(0) | SMC_STATUS_ARMED(1) | SMC_STATUS_ARMED(2))
#define RTOL 1e-5

/** Slope function values the tick must use, with tolerances (from f0's). */
struct ref_f {
  double f[3], fdot[3], f_tol[3], fdot_tol[3];
};

/** The paper's f = 1, fdot = 0 (SMC, NTSMC, or an SVNTSMC axis at f0 = 1 exactly). */
static const struct ref_f k_f_one = {{1, 1, 1}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};

/** Eq. 32 at tick n after arming, carrying f0's tolerance (f depends on f0 with weight 1 - tanh). */
static void ref_f_at(struct ref_f *o, int i, double f0, double f0_tol, double n, double dt,
                     double tau)
{
  ref_slope(f0, n * dt, tau, &o->f[i], &o->fdot[i]);
  double th = tanh(n * dt / tau);
  o->f_tol[i] = f0_tol * (1.0 - th) + 4e-6 * fmax(f0, 1.0);
  o->fdot_tol[i] = f0_tol * (1.0 - th * th) / tau + 4e-6 * fabs(1.0 - f0) / tau + 1e-9;
}

/** What the spec says one tick must output, with tolerances. */
struct ref_tick {
  double sp[3], spd[3], spdd[3];
  bool clamped[3];
  double xdot[3], e[3], edot[3], e_tol[3], edot_tol[3];
  double sigma[3], sigma_tol[3], v[3], v_tol[3];
  double u[3], u_tol[3];
};

/** Reference law value plus the worst change over the float-rounding box of its inputs. */
static void ref_law_box(const struct smc_config *cfg, int i, double e, double de, double edot,
                        double dedot, double spdd, double f, double df, double fdot, double dfd,
                        struct ref_tick *o)
{
  struct ref_axis a = ref_axis_from_gains(&cfg->gains.axis[i]);
  double phi = (double)cfg->gains.phi_bl;
  struct ref_law c = ref_law_axis(cfg->law, cfg->sw, phi, &a, e, edot, spdd, f, fdot);
  double dv = 0.0, ds = 0.0;
  for (int k = 0; k < 16; k++) {
    double ee = e + ((k & 1) ? de : -de);
    double ed = edot + ((k & 2) ? dedot : -dedot);
    double ff = f + ((k & 4) ? df : -df);
    double fd = fdot + ((k & 8) ? dfd : -dfd);
    struct ref_law p = ref_law_axis(cfg->law, cfg->sw, phi, &a, ee, ed, spdd, ff, fd);
    dv = fmax(dv, fabs(p.v - c.v));
    ds = fmax(ds, fabs(p.sigma - c.sigma));
  }
  /* sign(sigma) with sigma inside its rounding box (a state armed onto its
   * surface): either sign is right, so v may sit up to the whole jump of
   * the switching term (2 x its gain) away. The corners above do not always
   * span it: moving e and edot to the side where sigma changes sign also
   * moves the law's continuous terms, against the jump. */
  if (cfg->sw == SMC_SWITCH_SIGN && fabs(c.sigma) <= ds) {
    dv = fmax(dv, 2.0 * ref_switch_gain(cfg->law, &a, f) * (1.0 + RTOL));
  }
  o->sigma[i] = c.sigma;
  o->sigma_tol[i] = RTOL * c.sigma_mag + ds + 1e-30;
  o->v[i] = c.v;
  o->v_tol[i] = RTOL * c.v_mag + dv + 1e-30;
}

/**
 * One tick per the spec and the lead's stated semantics: clamp roll/pitch
 * setpoints (zero derivatives when clamped), Euler rates (section 1),
 * e = x - x_d with yaw wrapped, law per axis with the given f/fdot, model
 * inversion, torque clamp.
 */
static void ref_step(const struct smc_config *cfg, const struct smc_input *in,
                     const struct ref_f *rf, struct ref_tick *o)
{
  const double lo[2] = {(double)cfg->limits.phi_min, (double)cfg->limits.theta_min};
  const double hi[2] = {(double)cfg->limits.phi_max, (double)cfg->limits.theta_max};
  for (int i = 0; i < 3; i++) {
    o->sp[i] = (double)in->sp[i];
    o->spd[i] = (double)in->sp_dot[i];
    o->spdd[i] = (double)in->sp_ddot[i];
    o->clamped[i] = false;
    if (i < 2 && (o->sp[i] < lo[i] || o->sp[i] > hi[i])) {
      o->sp[i] = (o->sp[i] < lo[i]) ? lo[i] : hi[i];
      o->spd[i] = 0.0;
      o->spdd[i] = 0.0;
      o->clamped[i] = true;
    }
  }
  double att[3], pqr[3];
  for (int i = 0; i < 3; i++) {
    att[i] = (double)in->att[i];
    pqr[i] = (double)in->rates[i];
  }
  ref_euler_rates(att, pqr, o->xdot);
  /* float rounding of the Euler rates: relative to their terms, amplified by tan near 90 deg */
  double qr = fabs(pqr[1]) + fabs(pqr[2]);
  double cond = 1.0 + tan(att[1]) * tan(att[1]);
  double xmag[3] = {fabs(pqr[0]) + qr * fabs(tan(att[1])), qr, qr / cos(att[1])};
  double v_mag[3];
  for (int i = 0; i < 3; i++) {
    o->e[i] = att[i] - o->sp[i];
    if (i == 2) {
      o->e[i] = ref_wrap(o->e[i]);
    }
    /* a float difference is exact to half an ulp of the result (so e = 0
     * stays exactly 0); a wrap of |x| > pi adds the float 2 pi's error */
    bool wrapped = (i == 2) && (fabs(att[i]) > REF_PI || fabs(o->sp[i]) > REF_PI ||
                                fabs(att[i] - o->sp[i]) > REF_PI);
    o->e_tol[i] = wrapped ? 4e-7 * (fabs(att[i]) + fabs(o->sp[i])) : 1.2e-7 * fabs(o->e[i]);
    o->edot[i] = o->xdot[i] - o->spd[i];
    o->edot_tol[i] = 2e-6 * cond * xmag[i] + 1.2e-7 * (fabs(o->edot[i]) + fabs(o->spd[i]));
    ref_law_box(cfg, i, o->e[i], o->e_tol[i], o->edot[i], o->edot_tol[i], o->spdd[i], rf->f[i],
                rf->f_tol[i], rf->fdot[i], rf->fdot_tol[i], o);
    v_mag[i] = o->v_tol[i] / RTOL; /* carries the input-rounding box into the torque tolerance */
  }
  double umag[3];
  ref_torques(&cfg->model, att, o->xdot, (double)in->omr, o->v, v_mag, o->u, umag);
  for (int i = 0; i < 3; i++) {
    o->u_tol[i] = RTOL * umag[i] + 1e-9;
  }
}

static void check_finite_out(const struct smc_output *out, const char *ctx)
{
  for (int i = 0; i < 3; i++) {
    CK_REQUIRE(isfinite(out->u[i]) && isfinite(out->sigma[i]) && isfinite(out->f[i]) &&
                    isfinite(out->fdot[i]) && isfinite(out->e[i]) && isfinite(out->edot[i]) &&
                    isfinite(out->sp[i]),
                  "[%s] non-finite output on axis %d", ctx, i);
  }
}

/** Compare one tick's output with the reference. */
static void check_tick(const struct smc_config *cfg, const struct smc_input *in,
                       const struct smc_output *out, const struct ref_f *rf, const char *ctx)
{
  struct ref_tick r;
  ref_step(cfg, in, rf, &r);
  check_finite_out(out, ctx);
  CK_REQUIRE((out->status & (SMC_STATUS_BAD_STATE | SMC_STATUS_BAD_SETPOINT | SMC_STATUS_HOLD |
                                SMC_STATUS_SAFE | SMC_STATUS_NUMERIC)) == 0,
                "[%s] unexpected status 0x%x", ctx, out->status);
  for (int i = 0; i < 3; i++) {
    char c2[160];
    snprintf(c2, sizeof c2, "%s axis %d", ctx, i);
    CK_REQUIRE(((out->status & SMC_STATUS_CLAMPED(i)) != 0) == r.clamped[i],
                  "[%s] CLAMPED bit %d, want %d", c2, (out->status & SMC_STATUS_CLAMPED(i)) != 0,
                  r.clamped[i]);
    if (i < 2) {
      CK_CLOSE_CTX(out->sp[i], r.sp[i], 0.0, c2);
    } else {
      CK_CLOSE_CTX(ref_wrap((double)out->sp[i] - r.sp[i]), 0.0, 1e-6 + 1e-7 * fabs(r.sp[i]), c2);
    }
    CK_CLOSE_CTX(out->e[i], r.e[i], r.e_tol[i] + 1e-7 * fabs(r.sp[i]), c2);
    CK_CLOSE_CTX(out->edot[i], r.edot[i], r.edot_tol[i], c2);
    if (ref_has_slope(cfg->law)) {
      CK_CLOSE_CTX(out->f[i], rf->f[i], rf->f_tol[i], c2);
      CK_CLOSE_CTX(out->fdot[i], rf->fdot[i], rf->fdot_tol[i], c2);
    } else {
      CK_REQUIRE(out->f[i] == 1.0f && out->fdot[i] == 0.0f, "[%s] f %g fdot %g for law %d", c2,
                    (double)out->f[i], (double)out->fdot[i], (int)cfg->law);
    }
    CK_CLOSE_CTX(out->sigma[i], r.sigma[i], r.sigma_tol[i], c2);
    if (getenv("SMC_TEST_VERBOSE") != NULL) { /* to audit how tight the tolerances are */
      printf("%s: u %.6g tol %.2g sigma %.6g tol %.2g f %.6g tol %.2g\n", c2, r.u[i], r.u_tol[i],
             r.sigma[i], r.sigma_tol[i], rf->f[i], rf->f_tol[i]);
    }
    double umax = (double)cfg->u_max[i];
    if (fabs(r.u[i]) > umax + r.u_tol[i]) {
      CK_REQUIRE(out->u[i] == (r.u[i] > 0.0 ? cfg->u_max[i] : -cfg->u_max[i]),
                    "[%s] u = %g, want clamp at %g (unclamped %g)", c2, (double)out->u[i],
                    r.u[i] > 0.0 ? umax : -umax, r.u[i]);
      CK_REQUIRE(out->status & SMC_STATUS_TORQUE_LIMIT, "[%s] TORQUE_LIMIT not set", c2);
    } else {
      CK_CLOSE_CTX(out->u[i], r.u[i], r.u_tol[i], c2);
    }
    CK_REQUIRE(fabsf(out->u[i]) <= cfg->u_max[i], "[%s] |u| > u_max", c2);
  }
  bool any_sat = false, all_clear = true;
  for (int i = 0; i < 3; i++) {
    any_sat |= fabs(r.u[i]) > (double)cfg->u_max[i] + r.u_tol[i];
    all_clear &= fabs(r.u[i]) < (double)cfg->u_max[i] - r.u_tol[i];
  }
  if (all_clear) {
    CK_REQUIRE(!(out->status & SMC_STATUS_TORQUE_LIMIT), "[%s] TORQUE_LIMIT without saturation",
                  ctx);
  }
  (void)any_sat;
}

/** f0 per the table from the reference e/edot of this tick's input, and
 * its spread over the float-rounding box of e/edot. */
static void ref_arm(const struct smc_config *cfg, const struct smc_input *in, double f0[3],
                    double f0_tol[3])
{
  struct ref_tick r;
  ref_step(cfg, in, &k_f_one, &r);
  for (int i = 0; i < 3; i++) {
    struct ref_axis a = ref_axis_from_gains(&cfg->gains.axis[i]);
    double fmn = (double)cfg->gains.f_min, fmx = (double)cfg->gains.f_max;
    f0[i] = ref_f0(r.e[i], r.edot[i], a.xi, a.r, fmn, fmx);
    double d = 0.0;
    if (r.e[i] != 0.0 && r.edot[i] != 0.0) { /* exact zeros stay exact in float */
      for (int k = 0; k < 4; k++) {
        double ee = r.e[i] + ((k & 1) ? r.e_tol[i] : -r.e_tol[i]);
        double ed = r.edot[i] + ((k & 2) ? r.edot_tol[i] : -r.edot_tol[i]);
        d = fmax(d, fabs(ref_f0(ee, ed, a.xi, a.r, fmn, fmx) - f0[i]));
      }
    }
    f0_tol[i] = d + 2e-6 * f0[i];
  }
}

static void set_input(struct smc_input *in, const float att[3], const float rates[3],
                      const float sp[3], const float spd[3], const float spdd[3], float omr)
{
  for (int i = 0; i < 3; i++) {
    in->att[i] = att[i];
    in->rates[i] = rates[i];
    in->sp[i] = sp[i];
    in->sp_dot[i] = spd[i];
    in->sp_ddot[i] = spdd[i];
  }
  in->omr = omr;
}

/* Hand-picked ticks: nonzero phi/theta (kinematics), yaw wrap, Omr, feedforward,
 * clamped setpoints, torque saturation, near 89 deg pitch. */
struct scenario {
  const char *name;
  float att[3], rates[3], sp[3], spd[3], spdd[3], omr;
};

static const struct scenario k_scen[] = {
  {"general", {0.3f, -0.4f, 1.0f}, {0.5f, -0.7f, 0.9f}, {0.35f, -0.2f, 0.8f}, {0.2f, -0.1f, 0.3f},
   {1.0f, -2.0f, 0.5f}, 850.0f},
  {"yaw wrap", {-0.6f, 0.5f, -2.9f}, {-1.5f, 2.0f, -1.0f}, {-0.5f, 0.45f, 3.0f}, {0, 0, 0},
   {0, 0, 0}, -1200.0f},
  {"paper step", {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {0.17453293f, 0.0f, 0.0f}, {0, 0, 0},
   {0, 0, 0}, 0.0f},
  {"small", {0.05f, -0.03f, 0.2f}, {0.3f, -0.2f, 0.1f}, {0.1745f, 0.05f, 0.0f}, {0, 0, 0},
   {0, 0, 0}, 150.0f},
  {"clamped", {0.9f, -0.8f, 0.1f}, {0.4f, 0.6f, -0.8f}, {2.0f, -1.3f, 0.4f}, {1.0f, 1.0f, 1.0f},
   {5.0f, 5.0f, 5.0f}, 400.0f},
  {"saturate", {0.1f, 0.2f, 0.3f}, {1.0f, 1.0f, 1.0f}, {0.0f, 0.0f, 0.0f}, {0, 0, 0},
   {5000.0f, -5000.0f, 3000.0f}, 0.0f},
  {"pitch 86 deg", {0.2f, 1.5f, 0.0f}, {0.1f, 0.2f, 0.3f}, {0.1f, 1.0f, 0.5f}, {0, 0, 0},
   {0, 0, 0}, 600.0f},
  {"big heading", {0.1f, -0.1f, 0.1f}, {-0.3f, 0.2f, 2.0f}, {-0.2f, 0.3f, 500.0f},
   {0.5f, -0.5f, 1.0f}, {0, 0, 0}, -300.0f},
  {"fast", {1.0f, -0.7f, -1.5f}, {25.0f, -30.0f, 40.0f}, {0.5f, 0.5f, 0.5f}, {3.0f, -3.0f, 3.0f},
   {50.0f, -80.0f, 20.0f}, 9000.0f},
};
#define N_SCEN (sizeof(k_scen) / sizeof(k_scen[0]))

START_TEST(test_step_reference)
{
  const enum smc_law laws[] = {SMC_LAW_SMC, SMC_LAW_NTSMC, SMC_LAW_SVNTSMC, SMC_LAW_SVNTSMC_FA};
  const enum smc_switch sws[] = {SMC_SWITCH_SIGN, SMC_SWITCH_TANH};
  for (size_t s = 0; s < N_SCEN; s++) {
    for (int l = 0; l < 4; l++) {
      for (int w = 0; w < 2; w++) {
        for (int gs = 0; gs < 2; gs++) {
          struct smc_config cfg;
          smc_config_default(&cfg);
          cfg.law = laws[l];
          cfg.sw = sws[w];
          if (gs == 1) { /* per-axis gains really are per axis */
            cfg.gains.axis[0] = (struct smc_axis_gains){5, 7, 0.4f, 8.0f, 3.0f, SMC_DOB_L_DEFAULT, SMC_DOB_TAU_DEFAULT, SMC_DOB_MAX_DEFAULT};
            cfg.gains.axis[1] = (struct smc_axis_gains){7, 9, 1.0f, 10.0f, 8.0f, SMC_DOB_L_DEFAULT, SMC_DOB_TAU_DEFAULT, SMC_DOB_MAX_DEFAULT};
            cfg.gains.axis[2] = (struct smc_axis_gains){3, 5, 0.3f, 4.0f, 2.0f, SMC_DOB_L_DEFAULT, SMC_DOB_TAU_DEFAULT, SMC_DOB_MAX_DEFAULT};
            cfg.gains.phi_bl = 0.5f;
            cfg.gains.tau_f = 0.4f;
            cfg.gains.f_min = 0.2f;
            cfg.gains.f_max = 5.0f;
            cfg.u_max[0] = 0.05f;
            cfg.u_max[1] = 2.0f;
            cfg.u_max[2] = 0.5f;
          }
          struct smc_ctrl ctrl;
          ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
          struct smc_input in;
          const struct scenario *sc = &k_scen[s];
          set_input(&in, sc->att, sc->rates, sc->sp, sc->spd, sc->spdd, sc->omr);
          double f0[3] = {1.0, 1.0, 1.0}, f0_tol[3] = {0, 0, 0};
          if (ref_has_slope(cfg.law)) {
            ref_arm(&cfg, &in, f0, f0_tol);
          }
          /* constant input: armed at tick 0, then t = n dt on every axis */
          int n_ticks = (ref_has_slope(cfg.law)) ? 120 : 3;
          for (int n = 0; n < n_ticks; n++) {
            struct smc_output out;
            smc_step(&ctrl, &in, &out);
            struct ref_f rf = k_f_one;
            for (int i = 0; i < 3 && ref_has_slope(cfg.law); i++) {
              ref_f_at(&rf, i, f0[i], f0_tol[i], (double)n, (double)cfg.dt,
                       (double)cfg.gains.tau_f);
            }
            char ctx[128];
            snprintf(ctx, sizeof ctx, "%s law %d sw %d gains %d tick %d", sc->name, (int)laws[l],
                     (int)sws[w], gs, n);
            check_tick(&cfg, &in, &out, &rf, ctx);
            CK_REQUIRE((out.status & ARMED_ALL) == (n == 0 ? ARMED_ALL : 0u),
                          "[%s] armed bits 0x%x", ctx, out.status & ARMED_ALL);
            ck_assert_uint_eq(out.bad_input_count, 0);
          }
        }
      }
    }
  }
}
END_TEST

/* The torque clamp is per axis and exact. */
START_TEST(test_torque_clamp)
{
  struct smc_config cfg;
  smc_config_default(&cfg);
  cfg.u_max[0] = 0.01f;
  cfg.u_max[1] = 0.02f;
  cfg.u_max[2] = 0.03f;
  struct smc_ctrl ctrl;
  ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
  struct smc_input in;
  memset(&in, 0, sizeof in);
  for (int sg = -1; sg <= 1; sg += 2) {
    for (int i = 0; i < 3; i++) {
      in.sp_ddot[i] = (float)sg * 1000.0f;
    }
    struct smc_output out;
    smc_step(&ctrl, &in, &out);
    for (int i = 0; i < 3; i++) {
      ck_assert(out.u[i] == (float)sg * cfg.u_max[i]);
    }
    ck_assert(out.status & SMC_STATUS_TORQUE_LIMIT);
  }
  memset(&in, 0, sizeof in);
  struct smc_output out;
  smc_step(&ctrl, &in, &out);
  ck_assert(!(out.status & SMC_STATUS_TORQUE_LIMIT));
  for (int i = 0; i < 3; i++) {
    ck_assert(out.u[i] == 0.0f); /* at rest on the setpoint: no torque at all */
  }
}
END_TEST

/* Clamped setpoints: the limits, zero derivatives, the CLAMPED bit; yaw never clamped. */
START_TEST(test_setpoint_clamp)
{
  struct smc_config cfg;
  smc_config_default(&cfg);
  struct smc_ctrl ctrl;
  ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
  const float sps[][3] = {{2.0f, 0.0f, 0.0f},   {-1.5f, 0.0f, 0.0f}, {0.0f, 1.2f, 0.0f},
                          {0.0f, -6.0f, 0.0f},  {1.30f, -1.04f, 0.0f}, {6.2f, 6.2f, 900.0f},
                          {-6.2f, -6.2f, -900.0f}};
  for (size_t k = 0; k < sizeof(sps) / sizeof(sps[0]); k++) {
    struct smc_input in;
    memset(&in, 0, sizeof in);
    in.att[0] = 0.1f;
    in.rates[0] = 0.2f;
    in.rates[1] = -0.3f;
    for (int i = 0; i < 3; i++) {
      in.sp[i] = sps[k][i];
      in.sp_dot[i] = 2.0f;
      in.sp_ddot[i] = 30.0f;
    }
    struct smc_output out;
    smc_step(&ctrl, &in, &out);
    char ctx[48];
    snprintf(ctx, sizeof ctx, "setpoint %zu", k);
    check_tick(&cfg, &in, &out, &k_f_one, ctx);
    /* direct statements, independent of the reference helper */
    if ((double)sps[k][0] > 5.0 * REF_PI / 12.0) {
      ck_assert(out.sp[0] == cfg.limits.phi_max && (out.status & SMC_STATUS_CLAMPED(0)));
      CK_CLOSE(out.edot[0], 0.2, 1e-6); /* xdot_d taken as 0 */
    }
    if ((double)sps[k][0] < -REF_PI / 3.0) {
      ck_assert(out.sp[0] == cfg.limits.phi_min && (out.status & SMC_STATUS_CLAMPED(0)));
    }
    ck_assert(!(out.status & SMC_STATUS_CLAMPED(2)));
  }
}
END_TEST

/* A setpoint exactly at a limit is inside: not clamped, its derivatives kept. */
START_TEST(test_setpoint_at_limit)
{
  struct smc_config cfg;
  smc_config_default(&cfg);
  struct smc_ctrl ctrl;
  ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
  const float at[4][2] = {{cfg.limits.phi_max, 0.0f},
                          {cfg.limits.phi_min, 0.0f},
                          {0.0f, cfg.limits.theta_max},
                          {0.0f, cfg.limits.theta_min}};
  for (int k = 0; k < 4; k++) {
    struct smc_input in;
    memset(&in, 0, sizeof in);
    in.sp[0] = at[k][0];
    in.sp[1] = at[k][1];
    for (int i = 0; i < 3; i++) {
      in.sp_dot[i] = 0.5f;
      in.sp_ddot[i] = 4.0f;
    }
    struct smc_output out;
    smc_step(&ctrl, &in, &out);
    char ctx[32];
    snprintf(ctx, sizeof ctx, "at limit %d", k);
    check_tick(&cfg, &in, &out, &k_f_one, ctx);
    ck_assert_uint_eq(out.status & (SMC_STATUS_CLAMPED(0) | SMC_STATUS_CLAMPED(1)), 0);
    CK_CLOSE(out.edot[0], -0.5, 1e-7); /* xdot_d kept */
    CK_CLOSE(out.edot[1], -0.5, 1e-7);
  }
}
END_TEST

/* Arming of an NTSMC controller: status bits only (f = 1 regardless). */
START_TEST(test_arming_rules)
{
  struct smc_config cfg;
  smc_config_default(&cfg);
  struct smc_ctrl ctrl;
  ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
  struct smc_input in;
  memset(&in, 0, sizeof in);
  struct smc_output out;
  float step = (float)(1.5 * DEG), small = (float)(0.5 * DEG);
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & ARMED_ALL, ARMED_ALL); /* first tick after init */
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & ARMED_ALL, 0);
  in.sp[0] += small;
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & ARMED_ALL, 0);
  in.sp[0] += step;
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & ARMED_ALL, SMC_STATUS_ARMED(0));
  in.sp[1] -= step;
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & ARMED_ALL, SMC_STATUS_ARMED(1));
  in.sp[2] += step;
  in.sp[0] -= step;
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & ARMED_ALL, SMC_STATUS_ARMED(0) | SMC_STATUS_ARMED(2));
  /* a ramp of 0.9 deg per tick never arms: the step is per tick */
  for (int n = 0; n < 30; n++) {
    in.sp[0] += (float)(0.9 * DEG);
    smc_step(&ctrl, &in, &out);
    CK_REQUIRE((out.status & ARMED_ALL) == 0, "ramp armed at tick %d", n);
  }
  /* yaw: wrapped difference. 3.1 -> -3.1 is a 4.8 deg step */
  in.sp[2] = 3.1f;
  smc_step(&ctrl, &in, &out);
  in.sp[2] = -3.1f;
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & ARMED_ALL, SMC_STATUS_ARMED(2));
  /* pi - 0.001 -> -pi + 0.001 is a 0.11 deg step: not armed */
  in.sp[2] = SMC_PI - 0.001f;
  smc_step(&ctrl, &in, &out);
  in.sp[2] = -SMC_PI + 0.001f;
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & ARMED_ALL, 0);
  /* 0 -> 2 pi is no step at all */
  in.sp[2] = 0.0f;
  smc_step(&ctrl, &in, &out);
  in.sp[2] = 2.0f * SMC_PI;
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & ARMED_ALL, 0);
  /* the clamped setpoint decides: 2.0 -> 2.5 rad roll both clamp to 75 deg */
  in.sp[0] = 2.0f;
  smc_step(&ctrl, &in, &out);
  in.sp[0] = 2.5f;
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & ARMED_ALL, 0);
  in.sp[0] = 0.0f;
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & ARMED_ALL, SMC_STATUS_ARMED(0));
  /* smc_enter, smc_set_law, smc_set_gains: every axis at the next tick */
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & ARMED_ALL, 0);
  smc_enter(&ctrl);
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & ARMED_ALL, ARMED_ALL);
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & ARMED_ALL, 0);
  ck_assert_int_eq(smc_set_law(&ctrl, SMC_LAW_SMC, SMC_SWITCH_TANH), SMC_OK);
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & ARMED_ALL, ARMED_ALL);
  struct smc_gains g = cfg.gains;
  ck_assert_int_eq(smc_set_gains(&ctrl, &g), SMC_OK);
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & ARMED_ALL, ARMED_ALL);
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & ARMED_ALL, 0);
}
END_TEST

/* SVNTSMC: a setpoint step re-arms only its axis; f restarts there from the new f0. */
START_TEST(test_svntsmc_rearm_on_step)
{
  struct smc_config cfg;
  smc_config_default(&cfg);
  cfg.law = SMC_LAW_SVNTSMC;
  struct smc_ctrl ctrl;
  ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
  /* moving state: edot != 0 on every axis so f0 comes from the table's clamp row */
  const float att[3] = {0.05f, -0.04f, 0.3f}, rates[3] = {-0.2f, 0.15f, -0.4f};
  const float sp[3] = {0.0f, 0.0f, 0.0f}, z[3] = {0, 0, 0};
  struct smc_input in;
  set_input(&in, att, rates, sp, z, z, 0.0f);
  double f0[3], f0_tol[3], t_arm[3] = {0, 0, 0};
  ref_arm(&cfg, &in, f0, f0_tol);
  struct smc_output out;
  for (int n = 0; n < 300; n++) {
    if (n == 100) { /* roll step of 10 deg */
      in.sp[0] = 0.17453293f;
      double nf0[3], nt[3];
      ref_arm(&cfg, &in, nf0, nt);
      f0[0] = nf0[0];
      f0_tol[0] = nt[0];
      t_arm[0] = 100;
    }
    if (n == 200) { /* yaw step of 5 deg */
      in.sp[2] = -0.0873f;
      double nf0[3], nt[3];
      ref_arm(&cfg, &in, nf0, nt);
      f0[2] = nf0[2];
      f0_tol[2] = nt[2];
      t_arm[2] = 200;
    }
    smc_step(&ctrl, &in, &out);
    struct ref_f rf;
    for (int i = 0; i < 3; i++) {
      ref_f_at(&rf, i, f0[i], f0_tol[i], (double)n - t_arm[i], (double)cfg.dt, 1.0);
    }
    char ctx[48];
    snprintf(ctx, sizeof ctx, "tick %d", n);
    check_tick(&cfg, &in, &out, &rf, ctx);
    uint32_t want = (n == 0) ? ARMED_ALL
                    : (n == 100) ? SMC_STATUS_ARMED(0)
                    : (n == 200) ? SMC_STATUS_ARMED(2) : 0u;
    CK_REQUIRE((out.status & ARMED_ALL) == want, "[%s] armed 0x%x want 0x%x", ctx,
                  out.status & ARMED_ALL, want);
  }
  /* the arming tick puts f exactly at f0 */
  ck_assert(f0[0] > 0.1 && f0[0] < 10.0);
}
END_TEST

/* Bumpless: switching NTSMC -> SVNTSMC mid-run arms from the current state;
 * with f0 = f0_raw the state starts on the new surface (sigma = 0). */
START_TEST(test_law_switch_bumpless)
{
  struct smc_config cfg;
  smc_config_default(&cfg);
  struct smc_ctrl ctrl;
  ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
  struct smc_input in;
  memset(&in, 0, sizeof in);
  in.sp[0] = 0.17453293f;
  struct smc_output out;
  /* NTSMC run with an evolving state (attitude moving towards the setpoint) */
  for (int n = 0; n < 50; n++) {
    in.att[0] = 0.002f * (float)n;
    in.rates[0] = 1.0f;
    in.att[1] = -0.001f * (float)n;
    in.rates[1] = -0.5f;
    smc_step(&ctrl, &in, &out);
    ck_assert(out.f[0] == 1.0f && out.fdot[0] == 0.0f);
  }
  /* now: roll e = 0.098 - 0.1745 < 0, edot = 1 > 0: f0_raw = -e / (xi edot^r) = 0.153 */
  in.att[0] = 0.1f;
  in.att[1] = -0.05f;
  ck_assert_int_eq(smc_set_law(&ctrl, SMC_LAW_SVNTSMC, SMC_SWITCH_TANH), SMC_OK);
  cfg.law = SMC_LAW_SVNTSMC;
  double f0[3], f0_tol[3];
  ref_arm(&cfg, &in, f0, f0_tol);
  for (int n = 0; n < 100; n++) {
    smc_step(&ctrl, &in, &out);
    struct ref_f rf;
    for (int i = 0; i < 3; i++) {
      ref_f_at(&rf, i, f0[i], f0_tol[i], (double)n, (double)cfg.dt, 1.0);
    }
    char ctx[48];
    snprintf(ctx, sizeof ctx, "after switch tick %d", n);
    check_tick(&cfg, &in, &out, &rf, ctx);
    if (n == 0) {
      ck_assert_uint_eq(out.status & ARMED_ALL, ARMED_ALL);
      /* roll: interior f0 -> on the surface; pitch: e = -0.05, edot = -0.5
       * (growing) -> f0 = 1; yaw: e = 0 -> f0 = 1 */
      ck_assert(f0[0] > 0.1 && f0[0] < 10.0);
      CK_CLOSE(out.sigma[0], 0.0, 1e-6);
      ck_assert(out.f[1] == 1.0f && out.f[2] == 1.0f);
    }
  }
  /* and back to NTSMC: f = 1, fdot = 0 at once */
  ck_assert_int_eq(smc_set_law(&ctrl, SMC_LAW_NTSMC, SMC_SWITCH_TANH), SMC_OK);
  smc_step(&ctrl, &in, &out);
  for (int i = 0; i < 3; i++) {
    ck_assert(out.f[i] == 1.0f && out.fdot[i] == 0.0f);
  }
  ck_assert_uint_eq(out.status & ARMED_ALL, ARMED_ALL);
}
END_TEST

/* A paper step from rest arms at f_max for the stepped axis. */
START_TEST(test_step_from_rest_f_max)
{
  struct smc_config cfg;
  smc_config_default(&cfg);
  cfg.law = SMC_LAW_SVNTSMC;
  struct smc_ctrl ctrl;
  ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
  struct smc_input in;
  memset(&in, 0, sizeof in);
  in.sp[0] = 0.17453293f;
  struct smc_output out;
  smc_step(&ctrl, &in, &out);
  ck_assert(out.f[0] == 10.0f); /* f0_raw not finite (edot = 0) -> f_max */
  CK_CLOSE(out.fdot[0], -9.0, 1e-5);
  ck_assert(out.f[1] == 1.0f && out.f[2] == 1.0f); /* e = 0 -> 1 */
  ck_assert(out.fdot[1] == 0.0f && out.fdot[2] == 0.0f);
  /* v = -(k/f)(mu tanh(e)) with e = -10 deg */
  double k = 11.0 / 6.5;
  double v = -(k / 10.0) * (6.0 * tanh(-0.17453293) + 0.5 * (-9.0) * 0.0);
  double mc2 = 0.42 * 0.03 * 0.03;
  CK_CLOSE(out.u[0], (1.8e-3 + mc2) * v, 1e-5 * fabs((1.8e-3 + mc2) * v));
}
END_TEST

static Suite *ctrl_suite(void)
{
  Suite *s = suite_create("smc_controller");
  TCase *tc = tcase_create("controller");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_step_reference);
  tcase_add_test(tc, test_torque_clamp);
  tcase_add_test(tc, test_setpoint_clamp);
  tcase_add_test(tc, test_setpoint_at_limit);
  tcase_add_test(tc, test_arming_rules);
  tcase_add_test(tc, test_svntsmc_rearm_on_step);
  tcase_add_test(tc, test_law_switch_bumpless);
  tcase_add_test(tc, test_step_from_rest_f_max);
  suite_add_tcase(s, tc);
  return s;
}

int main(void)
{
  return test_run_suite(ctrl_suite());
}
