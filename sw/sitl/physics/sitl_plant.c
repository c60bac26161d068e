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
#include "sitl_hot.h"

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

static inline void trig_advance(const struct sitl_kin_trig *k0, const double eul0[3], const double eul1[3],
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

void sitl_kin_trig_advance(const struct sitl_kin_trig *k0, const double eul0[3], const double eul1[3],
                           struct sitl_kin_trig *k1)
{
  trig_advance(k0, eul0, eul1, k1);
}

static void plant_trig_keep(struct sitl_plant *pl)
{
  sitl_kin_trig_of(pl->x.eul, &pl->trig);
  memcpy(pl->trig_eul, pl->x.eul, sizeof(pl->trig_eul));
  if (pl->p.model == SITL_PLANT_FULL) {
    sitl_kin_quat_of_euler(pl->x.eul, pl->q);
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
  pl->arm = sqrt(2.0) / 2.0 * p->L;
  pl->kMkT = p->kM / p->kT;
  pl->mgc = p->m * p->g * p->c;
  pl->iJ[0] = 1.0 / pl->Jxp;
  pl->iJ[1] = 1.0 / pl->Jyp;
  pl->iJ[2] = 1.0 / p->Jzz;
  pl->dJ[0] = pl->Jyp - p->Jzz;
  pl->dJ[1] = p->Jzz - pl->Jxp;
  pl->dJ[2] = pl->Jxp - pl->Jyp;
  pl->lag_h = (double)NAN;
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
  in->air_const = false;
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
  c->arm = pl->arm;
  c->kMkT = pl->kMkT;
  c->mgc = pl->mgc;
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

static inline void state_rk4(struct sitl_plant_state *x, double h, const struct sitl_plant_state k[4])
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
    trig_advance(&kx, x.eul, y.eul, &ky);
    plant_deriv_k(c, t + 0.5 * h, aero ? in->air[1] : NULL, &y, &ky, &k[1], fast, full);
    state_axpy(&x, 0.5 * h, &k[1], &y);
    trig_advance(&kx, x.eul, y.eul, &ky);
    plant_deriv_k(c, t + 0.5 * h, aero ? in->air[1] : NULL, &y, &ky, &k[2], fast, full);
    state_axpy(&x, h, &k[2], &y);
    trig_advance(&kx, x.eul, y.eul, &ky);
    plant_deriv_k(c, t + h, aero ? in->air[2] : NULL, &y, &ky, &k[3], fast, full);
    y = x;
    state_rk4(&x, h, k);
    if (s + 1 < substeps) {
      trig_advance(&kx, y.eul, x.eul, &kx);
    }
  }
  *xp = x;
}

/*
 * ---- FULL: RK4 on the attitude quaternion and the body rates ----
 *
 * The same rigid body as deriv_full(), integrated in the coordinates
 * (q, omega) instead of (Euler angles, omega): q' = 1/2 q (x) (0, omega)
 * needs no trigonometry, so a stage costs a rotation matrix from q instead
 * of the sines and cosines of three angles, and the Euler angles (for the
 * sensors, the log and the next tick's callers) are derived once a tick
 * (sitl_kin_euler_of_quat()). The rotor lag is linear with the command held
 * over the tick, so its RK4 stages are closed-form: with z = Omega -
 * Omega_cmd at the substep's start and a = h / motor_tau, the stages see
 * Omega_cmd + c_s z (c = 1, 1 - a/2, 1 - a/2 c2, 1 - a c3) and the substep
 * ends on Omega_cmd + (1 - a/6 (1 + 2 c2 + 2 c3 + c4)) z: RK4 itself, not
 * the exponential. In the aerodynamic torque the airspeed |v| is that of
 * the NED air velocity (a rotation keeps it) and the drag, flapping and
 * rotor-drag moments are one coefficient times the in-plane body airspeed
 * (sitl_aero_torque(): tau_x = A v_y, tau_y = -A v_x, tau_z = 0 with
 * A = (k_flap - z_hub k_rd) Tsum - cp_z 1/2 rho CdA |v|).
 */
/*
 * Pairs of doubles (GCC's vector extension, SSE2 on x86-64): each lane
 * does the IEEE operation its scalar would, so a pair gives the same bits
 * as the two scalar expressions it holds, written in the same order.
 */
typedef double v2d __attribute__((vector_size(16)));

struct full_x {
  v2d q01, q23; ///< attitude quaternion (w, x), (y, z)
  v2d w01;      ///< body rates p, q
  double w2;    ///< body rate r
};

/** What a tick of FULL keeps constant besides tick_ctx. */
struct full_ctx {
  double cst[4];    ///< the rotor stages' factors c1..c4 of z
  double cend;      ///< the substep's factor of z
  double iJ[3];     ///< 1 / Jx', 1 / Jy', 1 / Jzz
  double dJ[3];     ///< Jy' - Jzz, Jzz - Jx', Jx' - Jy'
  double kflap;     ///< k_flap - z_hub k_rd
  double kdrag;     ///< cp_z 1/2 rho CdA
  double c2[4];     ///< cst[s]^2
  /**
   * The rotors' part of a stage as polynomials in its factor c: with
   * T_i(c) = eff_i kT (Omega_cmd,i + c z_i)^2, Eq. 7's u2, u3, u4 and
   * (k_flap - z_hub k_rd) Tsum are P0[j] + c P1[j] + c^2 P2[j] (j = 0..3),
   * Jr Omr is R0 + c R1; P1 and R1 scale with z (cend a substep), P2 with
   * z^2 (cend^2).
   */
  double P0[4], P1[4], P2[4];
  double R0, R1;
  v2d P0a, P0b, P1a, P1b, P2a, P2b; ///< P0..P2 as pairs (0, 1), (2, 3)
  v2d iJ01, dJ01;                   ///< iJ[0..1], dJ[0..1] as pairs
};

/* Eq. 7 (u2, u3, u4) and kflap Tsum of the four per-rotor values t[]. */
static inline void rotor_outputs(const struct tick_ctx *c, double kflap, const double t[SITL_ROTORS], double o[4])
{
  double tau[3];
  torques_eq7(c->arm, c->kMkT, t, tau);
  o[0] = tau[0];
  o[1] = tau[1];
  o[2] = tau[2];
  o[3] = kflap * (t[0] + t[1] + t[2] + t[3]);
}

/* The polynomials of full_ctx for the rotor offsets z (full_ctx_init's constants set). */
static void full_rotor_polys(struct full_ctx *f, const struct tick_ctx *c, const double z[SITL_ROTORS])
{
  double a[SITL_ROTORS] = { 0.0, 0.0, 0.0, 0.0 }, b[SITL_ROTORS] = { 0.0, 0.0, 0.0, 0.0 };
  double g[SITL_ROTORS] = { 0.0, 0.0, 0.0, 0.0 };
  if (c->thrusts) {
    for (int i = 0; i < SITL_ROTORS; i++) {
      a[i] = c->kTe[i] * c->Om_cmd[i] * c->Om_cmd[i];
      b[i] = 2.0 * c->kTe[i] * c->Om_cmd[i] * z[i];
      g[i] = c->kTe[i] * z[i] * z[i];
    }
  }
  rotor_outputs(c, f->kflap, a, f->P0);
  rotor_outputs(c, f->kflap, b, f->P1);
  rotor_outputs(c, f->kflap, g, f->P2);
  const double Jr = c->pl->p.Jr;
  f->R0 = Jr * (c->Om_cmd[0] - c->Om_cmd[1] + c->Om_cmd[2] - c->Om_cmd[3]);
  f->R1 = Jr * (z[0] - z[1] + z[2] - z[3]);
  f->P0a = (v2d){ f->P0[0], f->P0[1] };
  f->P0b = (v2d){ f->P0[2], f->P0[3] };
  f->P1a = (v2d){ f->P1[0], f->P1[1] };
  f->P1b = (v2d){ f->P1[2], f->P1[3] };
  f->P2a = (v2d){ f->P2[0], f->P2[1] };
  f->P2b = (v2d){ f->P2[2], f->P2[3] };
  f->iJ01 = (v2d){ f->iJ[0], f->iJ[1] };
  f->dJ01 = (v2d){ f->dJ[0], f->dJ[1] };
}

/* The rotor lag's RK4 factors of step h (plant.motor_tau > 0), kept in the
 * plant for the next ticks of the same h. */
static void lag_factors(struct sitl_plant *pl, double h)
{
  const double a = h / pl->p.motor_tau;
  double *cst = pl->lag_c;
  cst[0] = 1.0;
  cst[1] = 1.0 - 0.5 * a;
  cst[2] = 1.0 - 0.5 * a * cst[1];
  cst[3] = 1.0 - a * cst[2];
  pl->lag_cend = 1.0 - a / 6.0 * (cst[0] + 2.0 * cst[1] + 2.0 * cst[2] + cst[3]);
  for (int i = 0; i < 4; i++) {
    pl->lag_c2[i] = cst[i] * cst[i];
  }
  pl->lag_h = h;
}

static void full_ctx_init(struct full_ctx *f, const struct tick_ctx *c, struct sitl_plant *pl, double h)
{
  if (c->lag) {
    if (!(h == pl->lag_h)) {
      lag_factors(pl, h);
    }
    for (int i = 0; i < 4; i++) {
      f->cst[i] = pl->lag_c[i];
      f->c2[i] = pl->lag_c2[i];
    }
    f->cend = pl->lag_cend;
  } else {
    /* instant rotors: Omega = Omega_cmd from the tick's start, z = 0 */
    for (int i = 0; i < 4; i++) {
      f->cst[i] = 1.0;
      f->c2[i] = 1.0;
    }
    f->cend = 1.0;
  }
  for (int i = 0; i < 3; i++) {
    f->iJ[i] = pl->iJ[i];
    f->dJ[i] = pl->dJ[i];
  }
  const struct sitl_aero_config *ae = c->in->aero;
  if (ae != NULL) {
    f->kflap = ae->k_flap - ae->z_hub * ae->k_rd;
    f->kdrag = ae->cp_z * (0.5 * ae->rho * ae->cd_area);
  } else {
    f->kflap = f->kdrag = 0.0;
  }
}

/* The stage's plant state and Euler sines and cosines, for a dist callback. */
static void full_stage_state(const struct full_x *x, const double Om[SITL_ROTORS], const double ref[3],
                             struct sitl_plant_state *xs, struct sitl_kin_trig *k)
{
  const double q[4] = { x->q01[0], x->q01[1], x->q23[0], x->q23[1] };
  double qn[4];
  const double n = 1.0 / sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int i = 0; i < 4; i++) {
    qn[i] = q[i] * n;
  }
  sitl_kin_euler_of_quat(qn, ref, xs->eul, k);
  xs->rate[0] = x->w01[0];
  xs->rate[1] = x->w01[1];
  xs->rate[2] = x->w2;
  for (int i = 0; i < SITL_ROTORS; i++) {
    xs->Omega[i] = Om[i];
  }
}

/*
 * The derivative of (q, omega) at stage st of a substep (rotor speeds
 * Omega_cmd + c z, c = cst[st]), in the air velocity v (with aero; drag
 * coefficient kd = kdrag |v|). Inlined with fast as a constant, as
 * plant_deriv_k(); the rotors' torques come from full_ctx's polynomials
 * (the thrusts themselves only for a dist callback).
 */
static SITL_ALWAYS_INLINE void full_deriv(const struct tick_ctx *c, const struct full_ctx *f, double t,
                                          const double *v, double kd, const struct full_x *x, const double z[4],
                                          int st, const double ref[3], struct full_x *dx, const bool fast)
{
  const struct sitl_plant_input *in = c->in;
  const double cz = f->cst[st], cz2 = f->c2[st];
  /* the rotors: u2, u3 and u4, kflap Tsum (scalar: P0[j] + (cz P1[j] + cz2 P2[j])) */
  const v2d ro01 = f->P0a + (cz * f->P1a + cz2 * f->P2a);
  const v2d ro23 = f->P0b + (cz * f->P1b + cz2 * f->P2b);
  v2d tau01 = ro01;
  double tau2 = ro23[0];
  if (!fast && in->torque_override) {
    tau01 = (v2d){ in->tau[0], in->tau[1] };
    tau2 = in->tau[2];
  }
  const double qw = x->q01[0], qx = x->q01[1], qy = x->q23[0], qz = x->q23[1];
  /* R = I + 2 / |q|^2 (w [v]x + [v]x^2): the rotation of q / |q| (a stage's q
   * is off the unit sphere by O(h^2)), its first two columns:
   * R00 = 1 - (qy y2 + qz z2), R11 = 1 - (qx x2 + qz z2), R10 = qx y2 + qw z2,
   * R01 = qx y2 - qw z2, R20 = qx z2 - qw y2, R21 = qy z2 + qw x2 */
  const double s2 = 2.0 / (qw * qw + qx * qx + qy * qy + qz * qz);
  const double x2 = qx * s2, y2 = qy * s2, z2 = qz * s2;
  const v2d one = { 1.0, 1.0 }, pm = { 1.0, -1.0 };
  const v2d R00_11 = one - ((v2d){ qy, qx } * (v2d){ y2, x2 } + (v2d){ qz, qz } * (v2d){ z2, z2 });
  const double a = qx * y2, b = qw * z2;
  const v2d R10_01 = (v2d){ a, a } + (v2d){ b, b } * pm;
  const v2d R20_21 = (v2d){ qx, qy } * (v2d){ z2, z2 } + (v2d){ qw, qw } * (v2d){ -y2, x2 };
  /* gravity -m g c [sin(phi) cos(theta), sin(theta), 0] = -m g c [R21, -R20, 0] */
  const v2d mgc = { c->mgc, c->mgc };
  v2d td01 = (v2d){ in->tau_d[0], in->tau_d[1] } + mgc * (v2d){ -R20_21[1], R20_21[0] };
  double td2 = in->tau_d[2];
  if (fast || in->aero != NULL) {
    /* (vb0, vb1) = (R00 v0 + R10 v1) + R20 v2, (R01 v0 + R11 v1) + R21 v2 */
    const v2d c0 = { R00_11[0], R10_01[1] }, c1 = { R10_01[0], R00_11[1] };
    const v2d vb = (c0 * (v2d){ v[0], v[0] } + c1 * (v2d){ v[1], v[1] }) + R20_21 * (v2d){ v[2], v[2] };
    const double A = ro23[1] - kd;
    td01 = td01 + (v2d){ A, A } * (v2d){ vb[1], -vb[0] };
  }
  if (!fast && in->dist != NULL) {
    double Om[SITL_ROTORS], T[SITL_ROTORS] = { 0.0, 0.0, 0.0, 0.0 };
    for (int i = 0; i < SITL_ROTORS; i++) {
      Om[i] = c->Om_cmd[i] + cz * z[i];
      if (c->thrusts) {
        T[i] = c->kTe[i] * Om[i] * Om[i];
      }
    }
    struct sitl_plant_state xs;
    struct sitl_kin_trig k;
    full_stage_state(x, Om, ref, &xs, &k);
    double extra[3] = { 0.0, 0.0, 0.0 };
    in->dist(in->dist_ctx, t, c->pl, &xs, &k, T, extra);
    td01 = td01 + (v2d){ extra[0], extra[1] };
    td2 += extra[2];
  }
  const double Jr_Omr = (!fast && isfinite(c->Omr)) ? c->pl->p.Jr * c->Omr : f->R0 + cz * f->R1;
  const double p = x->w01[0], q = x->w01[1], r = x->w2;
  /* Jp omegadot = tau + tau_g + tau_d - omega x (Jp omega) - omega x [0, 0, -Jr Omr]:
   * ((tau0 + td0) + q (r dJ0 + Jr Omr)) / Jx', ((tau1 + td1) + p (r dJ1 - Jr Omr)) / Jy' */
  const v2d rr = { r, r };
  dx->w01 = ((tau01 + td01) + (v2d){ q, p } * (rr * f->dJ01 + (v2d){ Jr_Omr, -Jr_Omr })) * f->iJ01;
  dx->w2 = (tau2 + td2 + p * q * f->dJ[2]) * f->iJ[2];
  /* qdot = 1/2 q (x) (0, omega) as sitl_kin_quat_rate():
   * -((q1 hp + q2 hq) + q3 hr), (q0 hp + q2 hr) - q3 hq, (q0 hq + q3 hp) - q1 hr, (q0 hr + q1 hq) - q2 hp */
  const double hp = 0.5 * p, hq = 0.5 * q, hr = 0.5 * r;
  dx->q01 = ((v2d){ qx, qw } * (v2d){ hp, hp } + (v2d){ qy, qy } * (v2d){ hq, hr } + (v2d){ qz, qz } * (v2d){ hr, -hq }) *
            (v2d){ -1.0, 1.0 };
  dx->q23 = (v2d){ qw, qw } * (v2d){ hq, hr } + (v2d){ qz, qx } * (v2d){ hp, hq } + (v2d){ qx, qy } * (v2d){ -hr, -hp };
}

static inline void full_axpy(const struct full_x *x, double a, const struct full_x *k, struct full_x *y)
{
  const v2d aa = { a, a };
  y->q01 = x->q01 + aa * k->q01;
  y->q23 = x->q23 + aa * k->q23;
  y->w01 = x->w01 + aa * k->w01;
  y->w2 = x->w2 + a * k->w2;
}

/* |v| of the air velocity times kdrag (the frame drag's coefficient). */
static inline double full_kd(const struct full_ctx *f, const double *v)
{
  return (v != NULL) ? f->kdrag * sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) : 0.0;
}

static SITL_ALWAYS_INLINE void full_substeps(const struct tick_ctx *c, double t0, double h, int substeps,
                                             struct sitl_plant *pl, const bool fast)
{
  const struct sitl_plant_input *in = c->in;
  const bool aero = fast || in->aero != NULL;
  struct full_ctx f;
  full_ctx_init(&f, c, pl, h);
  struct full_x x, y, k;
  double q0[4];
  if (memcmp(pl->x.eul, pl->trig_eul, sizeof(pl->trig_eul)) == 0) {
    memcpy(q0, pl->q, sizeof q0);
  } else {
    sitl_kin_quat_of_euler(pl->x.eul, q0);
  }
  x.q01 = (v2d){ q0[0], q0[1] };
  x.q23 = (v2d){ q0[2], q0[3] };
  x.w01 = (v2d){ pl->x.rate[0], pl->x.rate[1] };
  x.w2 = pl->x.rate[2];
  double z[SITL_ROTORS];
  for (int i = 0; i < SITL_ROTORS; i++) {
    z[i] = pl->x.Omega[i] - c->Om_cmd[i];
  }
  const double *ref = pl->x.eul;
  full_rotor_polys(&f, c, z);
  const double cend2 = f.cend * f.cend;
  /* the air the same at every stage of the tick: one |v| (sitl_plant_input.air_const) */
  const bool air_const = aero && in->air_const && in->substep == NULL;
  double kd0 = 0.0, kd1 = 0.0, kd2 = 0.0;
  if (air_const) {
    kd0 = kd1 = kd2 = full_kd(&f, in->air[0]);
  }
  for (int s = 0; s < substeps; s++) {
    const double t = t0 + (double)s * h;
    if (in->substep != NULL) {
      in->substep(in->substep_ctx, t, h);
    }
    const double *v0 = aero ? in->air[0] : NULL, *v1 = aero ? in->air[1] : NULL, *v2 = aero ? in->air[2] : NULL;
    if (aero && !air_const) {
      kd0 = full_kd(&f, v0);
      kd1 = full_kd(&f, v1);
      kd2 = full_kd(&f, v2);
    }
    /* x + h/6 (k1 + 2 k2 + 2 k3 + k4), the sum accumulated stage by stage in
     * that order (so only one stage derivative is live at a time) */
    struct full_x acc;
    full_deriv(c, &f, t, v0, kd0, &x, z, 0, ref, &k, fast);
    acc = k;
    full_axpy(&x, 0.5 * h, &k, &y);
    full_deriv(c, &f, t + 0.5 * h, v1, kd1, &y, z, 1, ref, &k, fast);
    full_axpy(&acc, 2.0, &k, &acc);
    full_axpy(&x, 0.5 * h, &k, &y);
    full_deriv(c, &f, t + 0.5 * h, v1, kd1, &y, z, 2, ref, &k, fast);
    full_axpy(&acc, 2.0, &k, &acc);
    full_axpy(&x, h, &k, &y);
    full_deriv(c, &f, t + h, v2, kd2, &y, z, 3, ref, &k, fast);
    full_axpy(&acc, 1.0, &k, &acc);
    full_axpy(&x, h / 6.0, &acc, &x);
    for (int i = 0; i < SITL_ROTORS; i++) {
      z[i] *= f.cend;
    }
    f.P1a = f.P1a * (v2d){ f.cend, f.cend };
    f.P1b = f.P1b * (v2d){ f.cend, f.cend };
    f.P2a = f.P2a * (v2d){ cend2, cend2 };
    f.P2b = f.P2b * (v2d){ cend2, cend2 };
    f.R1 *= f.cend;
  }
  /* back on the unit sphere once a tick (RK4 leaves |q| - 1 of order (h |omega|)^5) */
  const double q1[4] = { x.q01[0], x.q01[1], x.q23[0], x.q23[1] };
  const double n = 1.0 / sqrt(q1[0] * q1[0] + q1[1] * q1[1] + q1[2] * q1[2] + q1[3] * q1[3]);
  for (int i = 0; i < 4; i++) {
    pl->q[i] = q1[i] * n;
  }
  double eul[3];
  sitl_kin_euler_of_quat(pl->q, pl->x.eul, eul, &pl->trig);
  for (int i = 0; i < 3; i++) {
    pl->x.eul[i] = eul[i];
  }
  pl->x.rate[0] = x.w01[0];
  pl->x.rate[1] = x.w01[1];
  pl->x.rate[2] = x.w2;
  memcpy(pl->trig_eul, eul, sizeof(pl->trig_eul));
  for (int i = 0; i < SITL_ROTORS; i++) {
    pl->x.Omega[i] = c->Om_cmd[i] + z[i];
  }
}

SITL_HOT int sitl_plant_tick(struct sitl_plant *pl, const struct sitl_plant_input *in, double dt, int substeps)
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
  if (c.full) {
    if (c.fast) {
      full_substeps(&c, t0, h, substeps, pl, true);
    } else {
      full_substeps(&c, t0, h, substeps, pl, false);
    }
    pl->t = t0 + dt;
    return (state_finite(&pl->x) && isfinite(pl->q[0])) ? 0 : -1;
  }
  struct sitl_plant_state x = pl->x;
  if (c.fast) {
    plant_substeps(&c, t0, h, substeps, &x, true, false);
  } else {
    plant_substeps(&c, t0, h, substeps, &x, false, c.full);
  }
  pl->x = x;
  pl->t = t0 + dt;
  plant_trig_keep(pl);
  return state_finite(&x) ? 0 : -1;
}
