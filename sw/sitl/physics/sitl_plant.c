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
#include "sitl_aero.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The plant's default of a shared parameter whose SITL key defaults to the
 * plant's (SCEN PLANT of smc_params_setup.def: the model m ... g): the row's
 * N(token) as a double, the one definition the controller's model uses too. */
#define PLANT_DEFAULT_N(x) (x)
#define PLANT_DEFAULT_PLANT(name, def) p->name = PLANT_DEFAULT_##def;
#define PLANT_DEFAULT_DEF(name, def)
#define PLANT_DEFAULT_OWN(name, def)
#define PLANT_DEFAULT_NO(name, def)

void sitl_plant_config_default(struct sitl_plant_config *p)
{
  p->model = SITL_PLANT_PAPER;
  /* the paper's test bed (CONTROL_SPEC section 2): m, L, Jxx, Jyy, Jzz, Jr, kT, kM, c, g */
#define SMC_SETUP(name, af, type, unit, def, lo, hi, bounds, err, cfg, mix, scen, ...) PLANT_DEFAULT_##scen(name, def)
#include "smc_params_setup.def"
#undef SMC_SETUP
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

/* The cached sin/cos of the current state (struct sitl_plant.trig). */
/* ---- the sines and cosines of the stages (CONTROL_SPEC section 1) ---- */

/*
 * sin and cos of a + d from those of a by the angle-addition formulas,
 * sin(a + d) = s + (s (cos d - 1) + c sin d), cos(a + d) = c + (c (cos d - 1) - s sin d),
 * with sin d and cos d - 1 by their Taylor series: for |d| <= SITL_TRIG_STEP_MAX
 * the first omitted terms (d^9 / 9!, d^10 / 10!) are below 5e-17, under half
 * an ulp of 1, and the correction is added last, so the result is within an
 * ulp or two of libm's. A larger step (a run that spins up) calls libm on a + d.
 */
static void trig_step(double *s, double *c, double a_new, double d)
{
  if (!(fabs(d) <= SITL_TRIG_STEP_MAX)) {
    *s = sin(a_new);
    *c = cos(a_new);
    return;
  }
  const double d2 = d * d;
  const double sd = d + d * d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0 + d2 * (-1.0 / 5040.0)));
  const double cm1 = d2 * (-0.5 + d2 * (1.0 / 24.0 + d2 * (-1.0 / 720.0 + d2 * (1.0 / 40320.0))));
  const double s0 = *s, c0 = *c;
  *s = s0 + (s0 * cm1 + c0 * sd);
  *c = c0 + (c0 * cm1 - s0 * sd);
}

void sitl_kin_trig_advance(const struct sitl_kin_trig *k0, const double eul0[3], const double eul1[3],
                           struct sitl_kin_trig *k1)
{
  const double d[3] = { eul1[0] - eul0[0], eul1[1] - eul0[1], eul1[2] - eul0[2] };
  if (!(fabs(d[0]) <= SITL_TRIG_STEP_MAX && fabs(d[1]) <= SITL_TRIG_STEP_MAX && fabs(d[2]) <= SITL_TRIG_STEP_MAX)) {
    *k1 = *k0;
    trig_step(&k1->sf, &k1->cf, eul1[0], d[0]);
    trig_step(&k1->st, &k1->ct, eul1[1], d[1]);
    trig_step(&k1->ss, &k1->cs, eul1[2], d[2]);
    return;
  }
  /* the common case: the three angles side by side (trig_step's series and
   * sums in the same order, one loop the compiler runs on vector lanes) */
  const double s0[3] = { k0->sf, k0->st, k0->ss }, c0[3] = { k0->cf, k0->ct, k0->cs };
  double s1[3], c1[3];
  for (int i = 0; i < 3; i++) {
    const double d2 = d[i] * d[i];
    const double sd = d[i] + d[i] * d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0 + d2 * (-1.0 / 5040.0)));
    const double cm1 = d2 * (-0.5 + d2 * (1.0 / 24.0 + d2 * (-1.0 / 720.0 + d2 * (1.0 / 40320.0))));
    s1[i] = s0[i] + (s0[i] * cm1 + c0[i] * sd);
    c1[i] = c0[i] + (c0[i] * cm1 - s0[i] * sd);
  }
  k1->sf = s1[0];
  k1->cf = c1[0];
  k1->st = s1[1];
  k1->ct = c1[1];
  k1->ss = s1[2];
  k1->cs = c1[2];
}

static void plant_trig_keep(struct sitl_plant *pl)
{
  sitl_kin_trig_of(pl->x.eul, &pl->trig);
  memcpy(pl->trig_eul, pl->x.eul, sizeof(pl->trig_eul));
}

void sitl_plant_trig(const struct sitl_plant *pl, const struct sitl_plant_state *x, struct sitl_kin_trig *k)
{
  /* bitwise, so that -0.0 does not take +0.0's sines */
  if (memcmp(x->eul, pl->trig_eul, sizeof(pl->trig_eul)) == 0) {
    *k = pl->trig;
  } else {
    sitl_kin_trig_of(x->eul, k);
  }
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
  plant_trig_keep(pl);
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
  in->aero = NULL;
  in->air = NULL;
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
  plant_trig_keep(pl);
}

double sitl_plant_omega_cmd(const struct sitl_plant_config *p, double T_cmd)
{
  /* max(T_cmd, 0) with NaN -> 0 (fmax's C99 rule), so a NaN command stops
   * the rotor instead of poisoning the state; then min(T, T_max) (T_max > 0,
   * validated). Comparisons, not libm's fmax/fmin calls (four rotors a
   * tick): the same doubles, -0.0 included (+0.0, as glibc's fmax gives). */
  double T = (T_cmd > 0.0) ? T_cmd : 0.0;
  T = (T < p->T_max) ? T : p->T_max;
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
    struct sitl_kin_trig k;
    sitl_plant_trig(pl, x, &k);
    sitl_kin_euler_rates_trig(&k, x->rate, xd);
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
    struct sitl_kin_trig k;
    sitl_plant_trig(pl, x, &k);
    sitl_kin_body_rates_trig(&k, x->rate, pqr);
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

/* Inlined with constant arguments where the tick calls it (the stage and
 * the substeps specialised for the campaigns' case, plant_deriv_k). */
#if defined(__GNUC__)
#define SITL_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define SITL_ALWAYS_INLINE inline
#endif

/* CONTROL_SPEC Eq. 7 with a = sqrt(2) / 2 L and kMkT = kM / kT given. */
static inline void torques_eq7(double a, double kMkT, const double T[SITL_ROTORS], double tau[3])
{
  tau[0] = a * (T[0] - T[1] - T[2] + T[3]);
  tau[1] = a * (-T[0] - T[1] + T[2] + T[3]);
  tau[2] = kMkT * (T[0] - T[1] + T[2] - T[3]);
}

void sitl_plant_torques(const struct sitl_plant_config *p, const double T[SITL_ROTORS], double tau[3])
{
  torques_eq7(sqrt(2.0) / 2.0 * p->L, p->kM / p->kT, T, tau);
}

/* Eq. 8 of CONTROL_SPEC, exactly, plus tau_d / J' per axis. The constant
 * factors (J' differences over J') are the plant's precomputed ones: the
 * expression is evaluated left to right, so (a / b) * c * d is the same
 * double whether a / b is computed here or at init. */
static SITL_ALWAYS_INLINE void deriv_paper(const struct sitl_plant *pl, double mgc, const struct sitl_plant_state *x,
                        const struct sitl_kin_trig *k, double Omr, const double tau[3], const double td[3],
                        struct sitl_plant_state *dx)
{
  const struct sitl_plant_config *p = &pl->p;
  const double Jxp = pl->Jxp, Jyp = pl->Jyp, Jzz = p->Jzz;
  const double fd = x->rate[0], td_ = x->rate[1], sd = x->rate[2];
  for (int i = 0; i < 3; i++) {
    dx->eul[i] = x->rate[i];
  }
  dx->rate[0] = pl->k_yz_x * td_ * sd + p->Jr * Omr / Jxp * td_ + tau[0] / Jxp
                - mgc * k->sf / Jxp + td[0] / Jxp;
  dx->rate[1] = pl->k_zx_y * fd * sd - p->Jr * Omr / Jyp * fd + tau[1] / Jyp
                - mgc * k->st / Jyp + td[1] / Jyp;
  dx->rate[2] = pl->k_xy_z * fd * td_ + tau[2] / Jzz + td[2] / Jzz;
}

/* Jp omegadot = tau + tau_g + tau_d - omega x (Jp omega) - omega x h,
 * h = [0, 0, -Jr Omr]; Euler rates by the exact kinematics. */
static SITL_ALWAYS_INLINE void deriv_full(const struct sitl_plant *pl, double mgc, const struct sitl_plant_state *x,
                       const struct sitl_kin_trig *k, double Omr, const double tau[3], const double td[3],
                       struct sitl_plant_state *dx)
{
  const struct sitl_plant_config *p = &pl->p;
  const double Jxp = pl->Jxp, Jyp = pl->Jyp, Jzz = p->Jzz;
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
  sitl_kin_euler_rates_trig(k, w, dx->eul);
}

/*
 * What stays constant over a tick, computed once by tick_ctx_init(): the
 * commanded rotor speeds, the products and ratios of parameters the
 * derivative uses (each the same double as when the expression computed it
 * left to right at every stage), and which terms are on.
 */
struct tick_ctx {
  const struct sitl_plant *pl;
  const struct sitl_plant_input *in;
  double Om_cmd[SITL_ROTORS]; ///< Omega_cmd,i of the tick's T_cmd
  double kTe[SITL_ROTORS];    ///< eff_i kT: T_i = (eff_i kT) Omega_i Omega_i
  double arm;                 ///< sqrt(2) / 2 L of Eq. 7
  double kMkT;                ///< kM / kT of Eq. 7
  double mgc;                 ///< m g c
  double Omr;                 ///< the input's Omr, NAN = from the rotor speeds
  bool thrusts;               ///< the actual thrusts are needed (Eq. 7 or the disturbance)
  bool full;                  ///< model FULL
  bool lag;                   ///< motor_tau > 0
  /** the campaigns' case: Eq. 7 of the lagged rotors' thrusts, the
   *  aerodynamic torque and no other disturbance, Omr from the rotors */
  bool fast;
};

static void omega_cmds(const struct sitl_plant_config *p, const struct sitl_plant_input *in,
                       double Om_cmd[SITL_ROTORS]);

static void tick_ctx_init(struct tick_ctx *c, const struct sitl_plant *pl, const struct sitl_plant_input *in)
{
  const struct sitl_plant_config *p = &pl->p;
  c->pl = pl;
  c->in = in;
  omega_cmds(p, in, c->Om_cmd);
  for (int i = 0; i < SITL_ROTORS; i++) {
    c->kTe[i] = pl->eff[i] * p->kT;
  }
  c->arm = sqrt(2.0) / 2.0 * p->L;
  c->kMkT = p->kM / p->kT;
  c->mgc = p->m * p->g * p->c;
  c->Omr = in->Omr;
  c->thrusts = !in->torque_override || in->dist != NULL || in->aero != NULL;
  c->full = (p->model != SITL_PLANT_PAPER);
  c->lag = p->motor_tau > 0.0;
  c->fast = c->lag && in->aero != NULL && !in->torque_override && in->dist == NULL && !isfinite(in->Omr);
}

/*
 * The derivative at a stage x whose attitude sines and cosines are k
 * (advanced from stage to stage by sitl_kin_trig_advance(), no libm call in
 * the common case), in the air velocity v_air (with in->aero). Inlined into
 * the tick with fast (tick_ctx.fast) and full as constants, so the
 * campaigns' case runs without the tests of the other cases; the same
 * operations in the same order either way, so the same bits.
 */
static SITL_ALWAYS_INLINE void plant_deriv_k(const struct tick_ctx *c, double t, const double *v_air,
                                             const struct sitl_plant_state *x, const struct sitl_kin_trig *k,
                                             struct sitl_plant_state *dx, const bool fast, const bool full)
{
  const struct sitl_plant *pl = c->pl;
  const struct sitl_plant_input *in = c->in;
  double T[SITL_ROTORS] = { 0.0, 0.0, 0.0, 0.0 };
  if (fast || c->thrusts) {
    for (int i = 0; i < SITL_ROTORS; i++) {
      T[i] = c->kTe[i] * x->Omega[i] * x->Omega[i];
    }
  }

  double tau[3];
  if (!fast && in->torque_override) {
    for (int i = 0; i < 3; i++) {
      tau[i] = in->tau[i];
    }
  } else {
    torques_eq7(c->arm, c->kMkT, T, tau);
  }

  double td[3] = { in->tau_d[0], in->tau_d[1], in->tau_d[2] };
  if (fast || in->aero != NULL) {
    double extra[3];
    sitl_aero_torque_trig(in->aero, v_air, k, T, extra);
    for (int i = 0; i < 3; i++) {
      td[i] += extra[i];
    }
  }
  if (!fast && in->dist != NULL) {
    double extra[3] = { 0.0, 0.0, 0.0 };
    in->dist(in->dist_ctx, t, pl, x, k, T, extra);
    for (int i = 0; i < 3; i++) {
      td[i] += extra[i];
    }
  }

  const double Omr = (!fast && isfinite(c->Omr)) ? c->Omr : sitl_plant_omr(x);
  if (full) {
    deriv_full(pl, c->mgc, x, k, Omr, tau, td, dx);
  } else {
    deriv_paper(pl, c->mgc, x, k, Omr, tau, td, dx);
  }

  for (int i = 0; i < SITL_ROTORS; i++) {
    /* algebraic without lag: held at Omega_cmd by sitl_plant_tick() */
    dx->Omega[i] = (fast || c->lag) ? (c->Om_cmd[i] - x->Omega[i]) / pl->p.motor_tau : 0.0;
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
  struct tick_ctx c;
  tick_ctx_init(&c, pl, in);
  struct sitl_kin_trig k;
  sitl_kin_trig_of(x->eul, &k);
  /* the air velocity of the substep's start, as the tick's first stage */
  plant_deriv_k(&c, t, (in->aero != NULL) ? in->air[0] : NULL, x, &k, dx, false, c.full);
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

/* The tick's RK4 substeps from x, with the sines and cosines kx of x
 * (inlined with fast and full as constants, plant_deriv_k). */
static SITL_ALWAYS_INLINE void plant_substeps(const struct tick_ctx *c, double t0, double h, int substeps,
                                              struct sitl_plant_state *xp, const bool fast, const bool full)
{
  const struct sitl_plant_input *in = c->in;
  const bool aero = fast || in->aero != NULL;
  struct sitl_plant_state x = *xp, y, k[4];
  /* libm's sines and cosines once a tick; each stage and substep advances
   * them by its own angle increment (sitl_kin_trig_advance) */
  struct sitl_kin_trig kx, ky;
  sitl_plant_trig(c->pl, &x, &kx);
  for (int s = 0; s < substeps; s++) {
    const double t = t0 + (double)s * h;
    if (in->substep != NULL) {
      in->substep(in->substep_ctx, t, h);
    }
    plant_deriv_k(c, t, aero ? in->air[0] : NULL, &x, &kx, &k[0], fast, full);
    state_axpy(&x, 0.5 * h, &k[0], &y);
    sitl_kin_trig_advance(&kx, x.eul, y.eul, &ky);
    plant_deriv_k(c, t + 0.5 * h, aero ? in->air[1] : NULL, &y, &ky, &k[1], fast, full);
    state_axpy(&x, 0.5 * h, &k[1], &y);
    sitl_kin_trig_advance(&kx, x.eul, y.eul, &ky);
    plant_deriv_k(c, t + 0.5 * h, aero ? in->air[1] : NULL, &y, &ky, &k[2], fast, full);
    state_axpy(&x, h, &k[2], &y);
    sitl_kin_trig_advance(&kx, x.eul, y.eul, &ky);
    plant_deriv_k(c, t + h, aero ? in->air[2] : NULL, &y, &ky, &k[3], fast, full);
    y = x;
    state_rk4(&x, h, k);
    if (s + 1 < substeps) {
      sitl_kin_trig_advance(&kx, y.eul, x.eul, &kx);
    }
  }
  *xp = x;
}

int sitl_plant_tick(struct sitl_plant *pl, const struct sitl_plant_input *in, double dt, int substeps)
{
  if (substeps < 1) {
    substeps = 1;
  }
  struct tick_ctx c;
  tick_ctx_init(&c, pl, in);
  if (!c.lag) {
    for (int i = 0; i < SITL_ROTORS; i++) {
      pl->x.Omega[i] = c.Om_cmd[i];
    }
  }
  const double h = dt / (double)substeps;
  const double t0 = pl->t;
  struct sitl_plant_state x = pl->x;
  if (c.fast && c.full) {
    plant_substeps(&c, t0, h, substeps, &x, true, true);
  } else if (c.fast) {
    plant_substeps(&c, t0, h, substeps, &x, true, false);
  } else {
    plant_substeps(&c, t0, h, substeps, &x, false, c.full);
  }
  pl->x = x;
  pl->t = t0 + dt;
  plant_trig_keep(pl);
  return state_finite(&x) ? 0 : -1;
}
