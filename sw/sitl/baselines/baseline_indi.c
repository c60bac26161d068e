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
 * @file sw/sitl/baselines/baseline_indi.c
 * @brief INDI attitude baseline after Smeur, de Croon and Chu (2016); see
 *        baseline_indi.h for the algorithm and its references.
 */

#include "baseline_indi.h"
#include "smc_math.h"
#include "smc_units.h"
#include "smc_config.h" /* the gains' defaults (smc_params.def) */
#include "smc_defaults.h"

#include <math.h>
#include <string.h>

/* Input sanity bounds: beyond these the sample is treated as bad input
 * (same spirit as CONTROL_SPEC section 6 for the SMC core). */
#define INDI_ANGLE_MAX 3.5f       /* |phi|, |psi_d| etc., rad (a little over pi) */
#define INDI_THETA_MAX 1.55f      /* |theta| < pi/2: the Euler map is singular at pi/2 */
#define INDI_HEADING_MAX 1000.0f  /* |psi|, |psi_d|: wrapped inside, rad */
#define INDI_RATE_MAX 100.0f      /* |p|,|q|,|r|, |xdot_d|, rad/s */
#define INDI_ACCEL_MAX 10000.0f   /* |xddot_d|, rad/s^2 */
#define INDI_TORQUE_MAX 1.0e4f    /* |u_applied|, N m */

const char *baseline_indi_err_str(enum baseline_indi_err err)
{
  switch (err) {
    case BASELINE_INDI_OK: return "ok";
    case BASELINE_INDI_ERR_NULL: return "NULL pointer";
    case BASELINE_INDI_ERR_J: return "INDI inertia (G^-1) must be finite and > 0";
    case BASELINE_INDI_ERR_GAIN: return "INDI kp, kd must be finite and >= 0";
    case BASELINE_INDI_ERR_FILTER: return "INDI filter wn, zeta must be finite and > 0";
    case BASELINE_INDI_ERR_ACT: return "INDI actuator time constant must be finite and >= 0";
    case BASELINE_INDI_ERR_RATE_LP: return "INDI rate low-pass time constant must be finite and >= 0";
    case BASELINE_INDI_ERR_DT: return "INDI dt must be finite and > 0";
    case BASELINE_INDI_ERR_U_MAX: return "INDI u_max must be finite and > 0";
    default: return "unknown INDI error";
  }
}

void baseline_indi_config_default(struct baseline_indi_config *p)
{
  /* Paper test bed (CONTROL_SPEC section 2, smc_params_setup.def): Jx' = Jxx + m c^2. */
  const float m = smc_setup_params[SMC_SETUP_m].def, c = smc_setup_params[SMC_SETUP_c].def;
  const float lambda = smc_params[SMC_PARAM_lambda].def, mu = smc_params[SMC_PARAM_mu].def;
  const float phi_bl = smc_params[SMC_PARAM_phi_bl].def;
  p->J[0] = smc_setup_params[SMC_SETUP_Jxx].def + m * c * c;
  p->J[1] = smc_setup_params[SMC_SETUP_Jyy].def + m * c * c;
  p->J[2] = smc_setup_params[SMC_SETUP_Jzz].def;
  for (int i = 0; i < 3; i++) {
    /* SMC (spec 4.1) inside the boundary layer: v = -(lambda + mu/Phi) edot
     * - (lambda mu / Phi) e = -11 edot - 30 e with the paper's gains (exact
     * in float). */
    p->kp[i] = lambda * mu / phi_bl;
    p->kd[i] = lambda + mu / phi_bl;
    p->u_max[i] = SMC_DEFAULT_F(SMC_DEFAULT_U_MAX);
    p->filt_wn[i] = 2.0f * SMC_PI * 8.0f; /* 8 Hz, Paparazzi's INDI default cutoff */
    p->filt_zeta[i] = 0.70710678f;        /* second-order Butterworth */
    p->act_tau[i] = 0.02f;
    p->rate_lp_tau[i] = 0.0f;             /* Paparazzi: no rate filter unless FILT_CUTOFF_P/Q/R */
  }
  p->dt = SMC_PERIOD_S;
}

static bool fin_pos(float x)
{
  return isfinite(x) && x > 0.0f;
}

/*
 * Exact zero-order-hold discretisation of the filter
 *   d/dt [y; yd] = [0 1; -wn^2 -2 zeta wn] [y; yd] + [0; wn^2] x
 * via exp of the augmented 3x3 matrix [[A, B], [0, 0]] dt (scaling and
 * squaring of a Taylor series, in double: done once at init). Exact
 * discretisation keeps the filter stable and its derivative state exact
 * for any wn dt, unlike forward Euler.
 */
static void indi_discretise(double wn, double zeta, double dt, float fa[2][2], float fb[2])
{
  double M[3][3] = {
    { 0.0, 1.0, 0.0 },
    { -wn * wn, -2.0 * zeta * wn, wn * wn },
    { 0.0, 0.0, 0.0 },
  };
  /* Scale so the norm is below 0.5. */
  double norm = 0.0;
  for (int i = 0; i < 3; i++) {
    double row = 0.0;
    for (int j = 0; j < 3; j++) {
      row += fabs(M[i][j] * dt);
    }
    norm = row > norm ? row : norm;
  }
  int sq = 0;
  while (norm > 0.5 && sq < 60) {
    norm *= 0.5;
    sq++;
  }
  double h = dt / ldexp(1.0, sq);
  double E[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  double T[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (int k = 1; k <= 20; k++) {
    double N[3][3];
    for (int i = 0; i < 3; i++) {
      for (int j = 0; j < 3; j++) {
        double s = 0.0;
        for (int l = 0; l < 3; l++) {
          s += T[i][l] * M[l][j] * h;
        }
        N[i][j] = s / k;
      }
    }
    memcpy(T, N, sizeof T);
    for (int i = 0; i < 3; i++) {
      for (int j = 0; j < 3; j++) {
        E[i][j] += T[i][j];
      }
    }
  }
  for (int s = 0; s < sq; s++) {
    double N[3][3];
    for (int i = 0; i < 3; i++) {
      for (int j = 0; j < 3; j++) {
        double acc = 0.0;
        for (int l = 0; l < 3; l++) {
          acc += E[i][l] * E[l][j];
        }
        N[i][j] = acc;
      }
    }
    memcpy(E, N, sizeof E);
  }
  fa[0][0] = (float)E[0][0];
  fa[0][1] = (float)E[0][1];
  fa[1][0] = (float)E[1][0];
  fa[1][1] = (float)E[1][1];
  fb[0] = (float)E[0][2];
  fb[1] = (float)E[1][2];
}

/* The first rule p breaks, BASELINE_INDI_OK if none. */
static enum baseline_indi_err indi_check(const struct baseline_indi_config *p)
{
  for (int i = 0; i < 3; i++) {
    if (!fin_pos(p->J[i])) {
      return BASELINE_INDI_ERR_J;
    }
  }
  for (int i = 0; i < 3; i++) {
    if (!isfinite(p->kp[i]) || !isfinite(p->kd[i]) || p->kp[i] < 0.0f || p->kd[i] < 0.0f) {
      return BASELINE_INDI_ERR_GAIN;
    }
  }
  for (int i = 0; i < 3; i++) {
    if (!fin_pos(p->filt_wn[i]) || !fin_pos(p->filt_zeta[i])) {
      return BASELINE_INDI_ERR_FILTER;
    }
  }
  for (int i = 0; i < 3; i++) {
    if (!isfinite(p->act_tau[i]) || p->act_tau[i] < 0.0f) {
      return BASELINE_INDI_ERR_ACT;
    }
    if (!isfinite(p->rate_lp_tau[i]) || p->rate_lp_tau[i] < 0.0f) {
      return BASELINE_INDI_ERR_RATE_LP;
    }
  }
  if (!fin_pos(p->dt)) {
    return BASELINE_INDI_ERR_DT;
  }
  for (int i = 0; i < 3; i++) {
    if (!fin_pos(p->u_max[i])) {
      return BASELINE_INDI_ERR_U_MAX;
    }
  }
  return BASELINE_INDI_OK;
}

enum baseline_indi_err baseline_indi_init(struct baseline_indi *indi,
                                          const struct baseline_indi_config *p)
{
  if (indi == NULL || p == NULL) {
    return BASELINE_INDI_ERR_NULL;
  }
  memset(indi, 0, sizeof *indi);
  const enum baseline_indi_err err = indi_check(p);
  if (err != BASELINE_INDI_OK) {
    return err;
  }
  indi->p = *p;
  for (int i = 0; i < 3; i++) {
    /* Exact discretisation of the first-order actuator lag, ZOH of the command. */
    indi->act_k[i] = (p->act_tau[i] > 0.0f) ? (float)(1.0 - exp(-(double)p->dt / (double)p->act_tau[i])) : 1.0f;
    indi_discretise((double)p->filt_wn[i], (double)p->filt_zeta[i], (double)p->dt, indi->fa[i], indi->fb[i]);
    indi->rate_lp_K[i] = 2.0f * p->rate_lp_tau[i] / p->dt;
  }
  baseline_indi_reset(indi);
  return BASELINE_INDI_OK;
}

void baseline_indi_reset(struct baseline_indi *indi)
{
  memset(&indi->gyro, 0, sizeof indi->gyro);
  memset(&indi->act, 0, sizeof indi->act);
  memset(indi->act_state, 0, sizeof indi->act_state);
  memset(indi->u_cmd, 0, sizeof indi->u_cmd);
  memset(indi->nu, 0, sizeof indi->nu);
  memset(indi->rate_lp_x, 0, sizeof indi->rate_lp_x);
  memset(indi->rate_lp_y, 0, sizeof indi->rate_lp_y);
  indi->started = false;
}

/* One step of the discretised second-order filter on all three axes (each its own). */
static void lpf2_step(const struct baseline_indi *indi, struct baseline_indi_lpf2 *f, const float x[3])
{
  for (int i = 0; i < 3; i++) {
    const float (*fa)[2] = indi->fa[i];
    const float *fb = indi->fb[i];
    float y = fa[0][0] * f->y[i] + fa[0][1] * f->yd[i] + fb[0] * x[i];
    float yd = fa[1][0] * f->y[i] + fa[1][1] * f->yd[i] + fb[1] * x[i];
    f->y[i] = y;
    f->yd[i] = yd;
  }
}

/* The PD's body rates: the measured ones, or per axis Paparazzi's Tustin
 * first-order low-pass of them (header, step 3) when rate_lp_tau > 0. */
static void rate_lp_step(struct baseline_indi *indi, const float rates[3], float out[3])
{
  for (int i = 0; i < 3; i++) {
    const float K = indi->rate_lp_K[i];
    if (K > 0.0f) {
      indi->rate_lp_y[i] = (rates[i] + indi->rate_lp_x[i] + (K - 1.0f) * indi->rate_lp_y[i]) / (K + 1.0f);
      indi->rate_lp_x[i] = rates[i];
      out[i] = indi->rate_lp_y[i];
    } else {
      out[i] = rates[i];
    }
  }
}

static bool all_bounded(const float *v, int n, float bound)
{
  for (int i = 0; i < n; i++) {
    if (!isfinite(v[i]) || fabsf(v[i]) > bound) {
      return false;
    }
  }
  return true;
}

static bool indi_input_ok(const float att[3], const float rates[3], const float sp[3],
                          const float sp_dot[3], const float sp_ddot[3], const float *u_applied)
{
  if (att == NULL || rates == NULL || sp == NULL || sp_dot == NULL || sp_ddot == NULL) {
    return false;
  }
  return all_bounded(att, 1, INDI_ANGLE_MAX) && all_bounded(att + 1, 1, INDI_THETA_MAX)
         && all_bounded(att + 2, 1, INDI_HEADING_MAX) && all_bounded(rates, 3, INDI_RATE_MAX)
         && all_bounded(sp, 2, INDI_ANGLE_MAX) && all_bounded(sp + 2, 1, INDI_HEADING_MAX)
         && all_bounded(sp_dot, 3, INDI_RATE_MAX) && all_bounded(sp_ddot, 3, INDI_ACCEL_MAX)
         && (u_applied == NULL || all_bounded(u_applied, 3, INDI_TORQUE_MAX));
}

/* Start the filters at rest on the first sample (no derivative kick). */
static void indi_start(struct baseline_indi *indi, const float rates[3], const float applied[3])
{
  for (int i = 0; i < 3; i++) {
    indi->gyro.y[i] = rates[i];
    indi->gyro.yd[i] = 0.0f;
    indi->act_state[i] = applied[i];
    indi->act.y[i] = applied[i];
    indi->act.yd[i] = 0.0f;
    indi->rate_lp_x[i] = rates[i]; /* Paparazzi starts its rate filter at the current rate */
    indi->rate_lp_y[i] = rates[i];
  }
  indi->started = true;
}

bool baseline_indi_step(struct baseline_indi *indi, const float att[3], const float rates[3],
                        const float sp[3], const float sp_dot[3], const float sp_ddot[3],
                        const float u_applied[3], float u[3])
{
  if (!indi_input_ok(att, rates, sp, sp_dot, sp_ddot, u_applied)) {
    indi->bad_input_count++;
    for (int i = 0; i < 3; i++) {
      u[i] = indi->u_cmd[i];
    }
    return false;
  }
  const struct baseline_indi_config *p = &indi->p;

  /* Applied torque of the previous tick: what drove the plant up to now. */
  float applied[3];
  for (int i = 0; i < 3; i++) {
    applied[i] = (u_applied != NULL) ? u_applied[i] : indi->u_cmd[i];
  }

  if (!indi->started) {
    indi_start(indi, rates, applied);
  } else {
    /* Actuator model: first-order lag of the applied torque (ZOH). */
    for (int i = 0; i < 3; i++) {
      indi->act_state[i] += indi->act_k[i] * (applied[i] - indi->act_state[i]);
    }
    lpf2_step(indi, &indi->gyro, rates);
    lpf2_step(indi, &indi->act, indi->act_state);
  }
  float w[3];
  rate_lp_step(indi, rates, w);

  /* Euler rates from body rates (CONTROL_SPEC section 1, inverse of Eq. 1). */
  const float sphi = sinf(att[0]), cphi = cosf(att[0]);
  const float sth = sinf(att[1]), cth = cosf(att[1]);
  const float tth = sth / cth;
  const float qs_rc = w[1] * sphi + w[2] * cphi;
  const float xdot[3] = { w[0] + qs_rc * tth, w[1] * cphi - w[2] * sphi, qs_rc / cth };

  /* Virtual control in Euler accelerations: PD + reference acceleration. */
  float e[3], v[3];
  e[0] = att[0] - sp[0];
  e[1] = att[1] - sp[1];
  e[2] = smc_wrap_pi(att[2] - sp[2]);
  for (int i = 0; i < 3; i++) {
    v[i] = sp_ddot[i] - p->kp[i] * e[i] - p->kd[i] * (xdot[i] - sp_dot[i]);
  }

  /* Map to body angular acceleration: omega = M(x) xdot, so
   * omegadot = M v + Mdot xdot, with
   *   p = phid - psid sth
   *   q = thd cphi + psid sphi cth
   *   r = -thd sphi + psid cphi cth                                          */
  const float phid = xdot[0], thd = xdot[1], psid = xdot[2];
  indi->nu[0] = v[0] - v[2] * sth - psid * thd * cth;
  indi->nu[1] = v[1] * cphi + v[2] * sphi * cth - thd * phid * sphi + psid * phid * cphi * cth
                - psid * thd * sphi * sth;
  indi->nu[2] = -v[1] * sphi + v[2] * cphi * cth - thd * phid * cphi - psid * phid * sphi * cth
                - psid * thd * cphi * sth;

  /* Increment (Smeur Eq. 8/10): u = u_f + G^-1 (nu - omegadot_f). */
  for (int i = 0; i < 3; i++) {
    float ui = indi->act.y[i] + p->J[i] * (indi->nu[i] - indi->gyro.yd[i]);
    if (!isfinite(ui)) {
      ui = indi->u_cmd[i]; /* cannot happen with bounded inputs; never emit NaN */
    }
    ui = (ui > p->u_max[i]) ? p->u_max[i] : ((ui < -p->u_max[i]) ? -p->u_max[i] : ui);
    indi->u_cmd[i] = ui;
    u[i] = ui;
  }
  return true;
}
