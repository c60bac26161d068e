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
 * @file sitl/physics/sitl_plant.c
 * @brief PAPER (CONTROL_SPEC Eq. 8) and FULL (rigid body about the pivot)
 *        attitude plants, rotor lag, fixed-step RK4.
 */

#include "sitl_plant.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "smc_defaults.h" /* the paper's test bed (CONTROL_SPEC section 2) */

void sitl_plant_config_default(struct sitl_plant_config *p)
{
  p->model = SITL_PLANT_PAPER;
  /* the paper's test bed, the one definition the controller's model uses too */
  p->m = SMC_DEFAULT_MASS;
  p->L = SMC_DEFAULT_ARM;
  p->Jxx = SMC_DEFAULT_JXX;
  p->Jyy = SMC_DEFAULT_JYY;
  p->Jzz = SMC_DEFAULT_JZZ;
  p->Jr = SMC_DEFAULT_JR;
  p->kT = SMC_DEFAULT_KT;
  p->kM = SMC_DEFAULT_KM;
  p->c = SMC_DEFAULT_COM;
  p->g = SMC_DEFAULT_GRAVITY;
  p->motor_tau = 0.0;
  p->T_max = (double)INFINITY;
}

static int bad(char *err, size_t n, const char *key, const char *rule)
{
  if (err != NULL && n > 0) {
    snprintf(err, n, "%s %s", key, rule);
  }
  return -1;
}

int sitl_plant_config_validate(const struct sitl_plant_config *p, char *err, size_t n)
{
  if (p->model != SITL_PLANT_PAPER && p->model != SITL_PLANT_FULL) {
    return bad(err, n, "plant.model", "must be paper or full");
  }
  const struct { const char *key; double v; int strict; } pos[] = {
    { "plant.m", p->m, 1 }, { "plant.L", p->L, 1 }, { "plant.Jxx", p->Jxx, 1 },
    { "plant.Jyy", p->Jyy, 1 }, { "plant.Jzz", p->Jzz, 1 }, { "plant.kT", p->kT, 1 },
    { "plant.Jr", p->Jr, 0 }, { "plant.kM", p->kM, 0 }, { "plant.g", p->g, 0 },
    { "plant.motor_tau", p->motor_tau, 0 },
  };
  for (size_t i = 0; i < sizeof(pos) / sizeof(pos[0]); i++) {
    if (!isfinite(pos[i].v) || (pos[i].strict ? !(pos[i].v > 0.0) : !(pos[i].v >= 0.0))) {
      return bad(err, n, pos[i].key, pos[i].strict ? "must be finite and > 0" : "must be finite and >= 0");
    }
  }
  if (!isfinite(p->c)) {
    return bad(err, n, "plant.c", "must be finite");
  }
  if (isnan(p->T_max) || !(p->T_max > 0.0)) {
    return bad(err, n, "plant.T_max", "must be > 0 (or inf)");
  }
  return 0;
}

int sitl_plant_init(struct sitl_plant *pl, const struct sitl_plant_config *p, char *err, size_t n)
{
  if (sitl_plant_config_validate(p, err, n) != 0) {
    return -1;
  }
  memset(pl, 0, sizeof(*pl));
  pl->p = *p;
  pl->Jxp = p->Jxx + p->m * p->c * p->c;
  pl->Jyp = p->Jyy + p->m * p->c * p->c;
  pl->k_yz_x = (pl->Jyp - p->Jzz) / pl->Jxp;
  pl->k_zx_y = (p->Jzz - pl->Jxp) / pl->Jyp;
  pl->k_xy_z = (p->Jxx - p->Jyy) / p->Jzz;
  for (int i = 0; i < SITL_ROTORS; i++) {
    pl->eff[i] = 1.0;
  }
  return 0;
}

void sitl_plant_input_init(struct sitl_plant_input *in)
{
  memset(in, 0, sizeof(*in));
  in->torque_override = false;
  in->Omr = (double)NAN;
  in->dist = NULL;
  in->dist_ctx = NULL;
  in->substep = NULL;
  in->substep_ctx = NULL;
}

/* ---- kinematics (CONTROL_SPEC section 1) ---- */

void sitl_kin_trig_of(const double eul[3], struct sitl_kin_trig *k)
{
  k->sf = sin(eul[0]);
  k->cf = cos(eul[0]);
  k->st = sin(eul[1]);
  k->ct = cos(eul[1]);
}

/* Euler rates from body rates, given sin/cos of phi and theta and tan(theta). */
static void kin_euler_rates_trig(const struct sitl_kin_trig *k, double tt, const double pqr[3], double xd[3])
{
  const double a = pqr[1] * k->sf + pqr[2] * k->cf;
  xd[0] = pqr[0] + a * tt;
  xd[1] = pqr[1] * k->cf - pqr[2] * k->sf;
  xd[2] = a / k->ct;
}

void sitl_kin_euler_rates(const double eul[3], const double pqr[3], double xd[3])
{
  struct sitl_kin_trig k;
  sitl_kin_trig_of(eul, &k);
  kin_euler_rates_trig(&k, tan(eul[1]), pqr, xd);
}

void sitl_kin_body_rates(const double eul[3], const double xd[3], double pqr[3])
{
  /* omega = M(x) xdot, the inverse of the map above:
   * p = phidot - psidot sin(theta)
   * q = thetadot cos(phi) + psidot sin(phi) cos(theta)
   * r = -thetadot sin(phi) + psidot cos(phi) cos(theta) */
  const double sp = sin(eul[0]), cp = cos(eul[0]);
  const double st = sin(eul[1]), ct = cos(eul[1]);
  pqr[0] = xd[0] - xd[2] * st;
  pqr[1] = xd[1] * cp + xd[2] * sp * ct;
  pqr[2] = -xd[1] * sp + xd[2] * cp * ct;
}

void sitl_kin_dcm_trig(const struct sitl_kin_trig *k, double psi, double R[3][3])
{
  const double sf = k->sf, cf = k->cf, st = k->st, ct = k->ct;
  const double ss = sin(psi), cs = cos(psi);
  /* R = Rz(psi) Ry(theta) Rx(phi), body -> NED */
  R[0][0] = ct * cs;
  R[0][1] = sf * st * cs - cf * ss;
  R[0][2] = cf * st * cs + sf * ss;
  R[1][0] = ct * ss;
  R[1][1] = sf * st * ss + cf * cs;
  R[1][2] = cf * st * ss - sf * cs;
  R[2][0] = -st;
  R[2][1] = sf * ct;
  R[2][2] = cf * ct;
}

void sitl_kin_dcm(const double eul[3], double R[3][3])
{
  struct sitl_kin_trig k;
  sitl_kin_trig_of(eul, &k);
  sitl_kin_dcm_trig(&k, eul[2], R);
}

void sitl_plant_set_attitude(struct sitl_plant *pl, const double eul[3], const double eul_rates[3])
{
  for (int i = 0; i < 3; i++) {
    pl->x.eul[i] = eul[i];
  }
  if (pl->p.model == SITL_PLANT_FULL) {
    sitl_kin_body_rates(eul, eul_rates, pl->x.rate);
  } else {
    for (int i = 0; i < 3; i++) {
      pl->x.rate[i] = eul_rates[i];
    }
  }
}

double sitl_plant_omega_cmd(const struct sitl_plant_config *p, double T_cmd)
{
  /* fmax(NaN, 0) = 0 in C99, so a NaN command stops the rotor instead of
   * poisoning the state. */
  double T = fmax(T_cmd, 0.0);
  T = fmin(T, p->T_max);
  return sqrt(T / p->kT);
}

void sitl_plant_set_rotor_thrusts(struct sitl_plant *pl, const double T[SITL_ROTORS])
{
  for (int i = 0; i < SITL_ROTORS; i++) {
    pl->x.Omega[i] = sitl_plant_omega_cmd(&pl->p, T[i]);
  }
}

void sitl_plant_set_efficiency(struct sitl_plant *pl, int i, double eff)
{
  if (i < 0 || i >= SITL_ROTORS) {
    return;
  }
  pl->eff[i] = (eff > 0.0) ? eff : 0.0; /* also maps NaN to 0 */
}

void sitl_plant_euler_rates(const struct sitl_plant *pl, const struct sitl_plant_state *x, double xd[3])
{
  if (pl->p.model == SITL_PLANT_FULL) {
    sitl_kin_euler_rates(x->eul, x->rate, xd);
  } else {
    for (int i = 0; i < 3; i++) {
      xd[i] = x->rate[i];
    }
  }
}

void sitl_plant_body_rates(const struct sitl_plant *pl, const struct sitl_plant_state *x, double pqr[3])
{
  if (pl->p.model == SITL_PLANT_FULL) {
    for (int i = 0; i < 3; i++) {
      pqr[i] = x->rate[i];
    }
  } else {
    sitl_kin_body_rates(x->eul, x->rate, pqr);
  }
}

void sitl_plant_rotor_thrusts(const struct sitl_plant *pl, const struct sitl_plant_state *x, double T[SITL_ROTORS])
{
  for (int i = 0; i < SITL_ROTORS; i++) {
    T[i] = pl->eff[i] * pl->p.kT * x->Omega[i] * x->Omega[i];
  }
}

double sitl_plant_omr(const struct sitl_plant_state *x)
{
  return x->Omega[0] - x->Omega[1] + x->Omega[2] - x->Omega[3];
}

void sitl_plant_torques(const struct sitl_plant_config *p, const double T[SITL_ROTORS], double tau[3])
{
  /* CONTROL_SPEC Eq. 7 */
  const double a = sqrt(2.0) / 2.0 * p->L;
  tau[0] = a * (T[0] - T[1] - T[2] + T[3]);
  tau[1] = a * (-T[0] - T[1] + T[2] + T[3]);
  tau[2] = (p->kM / p->kT) * (T[0] - T[1] + T[2] - T[3]);
}

/* Eq. 8 of CONTROL_SPEC, exactly, plus tau_d / J' per axis. The constant
 * factors (J' differences over J') are the plant's precomputed ones: the
 * expression is evaluated left to right, so (a / b) * c * d is the same
 * double whether a / b is computed here or at init. */
static void deriv_paper(const struct sitl_plant *pl, const struct sitl_plant_state *x, double Omr,
                        const double tau[3], const double td[3], struct sitl_plant_state *dx)
{
  const struct sitl_plant_config *p = &pl->p;
  const double Jxp = pl->Jxp, Jyp = pl->Jyp, Jzz = p->Jzz;
  const double mgc = p->m * p->g * p->c;
  const double fd = x->rate[0], td_ = x->rate[1], sd = x->rate[2];
  for (int i = 0; i < 3; i++) {
    dx->eul[i] = x->rate[i];
  }
  dx->rate[0] = pl->k_yz_x * td_ * sd + p->Jr * Omr / Jxp * td_ + tau[0] / Jxp
                - mgc * sin(x->eul[0]) / Jxp + td[0] / Jxp;
  dx->rate[1] = pl->k_zx_y * fd * sd - p->Jr * Omr / Jyp * fd + tau[1] / Jyp
                - mgc * sin(x->eul[1]) / Jyp + td[1] / Jyp;
  dx->rate[2] = pl->k_xy_z * fd * td_ + tau[2] / Jzz + td[2] / Jzz;
}

/* Jp omegadot = tau + tau_g + tau_d - omega x (Jp omega) - omega x h,
 * h = [0, 0, -Jr Omr]; Euler rates by the exact kinematics. */
static void deriv_full(const struct sitl_plant *pl, const struct sitl_plant_state *x, const struct sitl_kin_trig *k,
                       double Omr, const double tau[3], const double td[3], struct sitl_plant_state *dx)
{
  const struct sitl_plant_config *p = &pl->p;
  const double Jxp = pl->Jxp, Jyp = pl->Jyp, Jzz = p->Jzz;
  const double mgc = p->m * p->g * p->c;
  const double w[3] = { x->rate[0], x->rate[1], x->rate[2] };
  const double Jw[3] = { Jxp * w[0], Jyp * w[1], Jzz * w[2] };
  const double hz = -p->Jr * Omr;
  const double wxJw[3] = { w[1] * Jw[2] - w[2] * Jw[1], w[2] * Jw[0] - w[0] * Jw[2], w[0] * Jw[1] - w[1] * Jw[0] };
  const double wxh[3] = { w[1] * hz, -w[0] * hz, 0.0 };
  const double tg[3] = { -mgc * k->sf * k->ct, -mgc * k->st, 0.0 };
  const double Jd[3] = { Jxp, Jyp, Jzz };
  for (int i = 0; i < 3; i++) {
    dx->rate[i] = (tau[i] + tg[i] + td[i] - wxJw[i] - wxh[i]) / Jd[i];
  }
  kin_euler_rates_trig(k, tan(x->eul[1]), w, dx->eul);
}

/* The derivative with the commanded rotor speeds of the tick given
 * (they are constant over the tick: computed once by sitl_plant_tick()). */
static void plant_deriv(const struct sitl_plant *pl, double t, const struct sitl_plant_state *x,
                        const struct sitl_plant_input *in, const double Om_cmd[SITL_ROTORS],
                        struct sitl_plant_state *dx)
{
  const struct sitl_plant_config *p = &pl->p;
  double T[SITL_ROTORS] = { 0.0, 0.0, 0.0, 0.0 };
  if (!in->torque_override || in->dist != NULL) { /* the thrusts feed Eq. 7 or the disturbance */
    sitl_plant_rotor_thrusts(pl, x, T);
  }

  double tau[3];
  if (in->torque_override) {
    for (int i = 0; i < 3; i++) {
      tau[i] = in->tau[i];
    }
  } else {
    sitl_plant_torques(p, T, tau);
  }

  struct sitl_kin_trig k;
  const bool full = (p->model != SITL_PLANT_PAPER);
  if (full) {
    sitl_kin_trig_of(x->eul, &k);
  }
  double td[3] = { in->tau_d[0], in->tau_d[1], in->tau_d[2] };
  if (in->dist != NULL) {
    double extra[3] = { 0.0, 0.0, 0.0 };
    in->dist(in->dist_ctx, t, pl, x, full ? &k : NULL, T, extra);
    for (int i = 0; i < 3; i++) {
      td[i] += extra[i];
    }
  }

  const double Omr = isfinite(in->Omr) ? in->Omr : sitl_plant_omr(x);
  if (full) {
    deriv_full(pl, x, &k, Omr, tau, td, dx);
  } else {
    deriv_paper(pl, x, Omr, tau, td, dx);
  }

  for (int i = 0; i < SITL_ROTORS; i++) {
    if (p->motor_tau > 0.0) {
      dx->Omega[i] = (Om_cmd[i] - x->Omega[i]) / p->motor_tau;
    } else {
      dx->Omega[i] = 0.0; /* algebraic: held at Omega_cmd by sitl_plant_tick() */
    }
  }
}

static void omega_cmds(const struct sitl_plant_config *p, const struct sitl_plant_input *in,
                       double Om_cmd[SITL_ROTORS])
{
  for (int i = 0; i < SITL_ROTORS; i++) {
    Om_cmd[i] = sitl_plant_omega_cmd(p, in->T_cmd[i]);
  }
}

void sitl_plant_deriv(const struct sitl_plant *pl, double t, const struct sitl_plant_state *x,
                      const struct sitl_plant_input *in, struct sitl_plant_state *dx)
{
  double Om_cmd[SITL_ROTORS];
  omega_cmds(&pl->p, in, Om_cmd);
  plant_deriv(pl, t, x, in, Om_cmd, dx);
}

/* y = x + a k over the packed state (the RK4 stages). */
static void state_axpy(const struct sitl_plant_state *x, double a, const struct sitl_plant_state *k,
                       struct sitl_plant_state *y)
{
  for (int i = 0; i < 3; i++) {
    y->eul[i] = x->eul[i] + a * k->eul[i];
    y->rate[i] = x->rate[i] + a * k->rate[i];
  }
  for (int i = 0; i < SITL_ROTORS; i++) {
    y->Omega[i] = x->Omega[i] + a * k->Omega[i];
  }
}

/* x += h / 6 (k1 + 2 k2 + 2 k3 + k4), one element at a time as written. */
static double rk4_mix(double x, double h6, double k1, double k2, double k3, double k4)
{
  return x + h6 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

static void state_rk4(struct sitl_plant_state *x, double h, const struct sitl_plant_state k[4])
{
  const double h6 = h / 6.0;
  for (int i = 0; i < 3; i++) {
    x->eul[i] = rk4_mix(x->eul[i], h6, k[0].eul[i], k[1].eul[i], k[2].eul[i], k[3].eul[i]);
    x->rate[i] = rk4_mix(x->rate[i], h6, k[0].rate[i], k[1].rate[i], k[2].rate[i], k[3].rate[i]);
  }
  for (int i = 0; i < SITL_ROTORS; i++) {
    x->Omega[i] = rk4_mix(x->Omega[i], h6, k[0].Omega[i], k[1].Omega[i], k[2].Omega[i], k[3].Omega[i]);
  }
}

static bool state_finite(const struct sitl_plant_state *x)
{
  for (int i = 0; i < 3; i++) {
    if (!isfinite(x->eul[i]) || !isfinite(x->rate[i])) {
      return false;
    }
  }
  for (int i = 0; i < SITL_ROTORS; i++) {
    if (!isfinite(x->Omega[i])) {
      return false;
    }
  }
  return true;
}

int sitl_plant_tick(struct sitl_plant *pl, const struct sitl_plant_input *in, double dt, int substeps)
{
  if (substeps < 1) {
    substeps = 1;
  }
  double Om_cmd[SITL_ROTORS];
  omega_cmds(&pl->p, in, Om_cmd);
  if (!(pl->p.motor_tau > 0.0)) {
    for (int i = 0; i < SITL_ROTORS; i++) {
      pl->x.Omega[i] = Om_cmd[i];
    }
  }
  const double h = dt / (double)substeps;
  const double t0 = pl->t;
  struct sitl_plant_state x = pl->x, y, k[4];
  for (int s = 0; s < substeps; s++) {
    const double t = t0 + (double)s * h;
    if (in->substep != NULL) {
      in->substep(in->substep_ctx, t, h);
    }
    plant_deriv(pl, t, &x, in, Om_cmd, &k[0]);
    state_axpy(&x, 0.5 * h, &k[0], &y);
    plant_deriv(pl, t + 0.5 * h, &y, in, Om_cmd, &k[1]);
    state_axpy(&x, 0.5 * h, &k[1], &y);
    plant_deriv(pl, t + 0.5 * h, &y, in, Om_cmd, &k[2]);
    state_axpy(&x, h, &k[2], &y);
    plant_deriv(pl, t + h, &y, in, Om_cmd, &k[3]);
    state_rk4(&x, h, k);
  }
  pl->x = x;
  pl->t = t0 + dt;
  return state_finite(&x) ? 0 : -1;
}
