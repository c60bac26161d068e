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
 * @file sitl/physics/sitl_plant.h
 * @brief Attitude plant of the 3-DOF test bed (double precision, RK4).
 *
 * Two presets (docs/SITL_MODEL.md section 1):
 * - SITL_PLANT_PAPER: CONTROL_SPEC Eq. 8 exactly (with its corrected
 *   gyroscopic sign), state = Euler angles and Euler rates, plus
 *   tau_d / J' on each axis (Jx', Jy', Jzz);
 * - SITL_PLANT_FULL: rigid body about the pivot,
 *   Jp omegadot = tau + tau_g + tau_d - omega x (Jp omega) - omega x h,
 *   h = [0, 0, -Jr Omr], tau_g = [-m g c sin(phi) cos(theta), -m g c sin(theta), 0],
 *   Jp = diag(Jx', Jy', Jzz), exact ZYX kinematics (CONTROL_SPEC section 1);
 *   state = Euler angles and body rates p, q, r; the tick integrates the
 *   attitude quaternion (struct sitl_plant.q) instead of the Euler angles
 *   and derives the angles from it once a tick (docs/SITL_MODEL.md section 1).
 *
 * Both presets share the rotor model: Omega_cmd,i = sqrt(min(max(T_cmd,i, 0), T_max) / kT),
 * first-order lag dOmega_i/dt = (Omega_cmd,i - Omega_i) / motor_tau
 * (motor_tau = 0: Omega_i = Omega_cmd,i at once), actual thrust
 * T_i = eff_i kT Omega_i^2 and drag torque M_i = eff_i kM Omega_i^2
 * (eff_i = rotor efficiency, 1 nominal, the rotor-fault hook), torques
 * u2..u4 from the actual thrusts with CONTROL_SPEC Eq. 7 and
 * Omr = Omega1 - Omega2 + Omega3 - Omega4 from the actual rotor speeds.
 *
 * Inputs are held over a control tick (zero-order hold). The tick is
 * integrated by `substeps` classical RK4 steps of h = dt / substeps (FULL:
 * on the quaternion and the body rates, the rotor lag's stages in closed
 * form, sitl_plant.c). The
 * disturbance torque is the constant `tau_d` of the input plus an optional
 * callback evaluated at every RK4 stage (so an aerodynamic torque can
 * follow the attitude and the rotor thrusts inside the tick); a second
 * optional callback is called once at the start of every substep (the
 * wind uses it, while a gust acts, to write the air velocity at the
 * substep's stage times).
 *
 * No globals: all state is in struct sitl_plant.
 */

#ifndef SITL_PLANT_H
#define SITL_PLANT_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stdbool.h>
#include <stddef.h>

#include <string.h>

#include "sitl_kin.h" /* struct sitl_kin_trig */

/** Number of rotors. */
#define SITL_ROTORS 4

/** Plant preset (scenario key plant.model). */
enum sitl_plant_model {
  SITL_PLANT_PAPER = 0, ///< "paper": CONTROL_SPEC Eq. 8 exactly
  SITL_PLANT_FULL = 1   ///< "full": rigid body about the pivot, exact kinematics
};

/** Plant parameters, SI (scenario keys plant.*; defaults CONTROL_SPEC section 2). */
struct sitl_plant_config {
  enum sitl_plant_model model; ///< plant.model: paper | full (default paper)
  double m;          ///< plant.m, kg (0.42)
  double L;          ///< plant.L, rotor arm, m (0.18)
  double Jxx;        ///< plant.Jxx, kg m^2 (1.8e-3)
  double Jyy;        ///< plant.Jyy, kg m^2 (1.8e-3)
  double Jzz;        ///< plant.Jzz, kg m^2 (4.7e-3)
  double Jr;         ///< plant.Jr, rotor inertia, kg m^2 (1.85e-5), >= 0
  double kT;         ///< plant.kT, N s^2 (5.7e-6)
  double kM;         ///< plant.kM, N m s^2 (1.7e-7)
  double c;          ///< plant.c, pivot to CoM along +z body, m (3e-2); any sign
  double g;          ///< plant.g, m/s^2 (9.81), >= 0
  double motor_tau;  ///< plant.motor_tau, rotor-speed lag, s (0 = none), >= 0
  double T_max;      ///< plant.T_max, per-rotor thrust limit, N (INFINITY = none), > 0
};

/**
 * Plant state. `rate` holds the Euler rates for PAPER and the body rates
 * for FULL; use sitl_plant_euler_rates() / sitl_plant_body_rates() to get
 * either for any preset.
 */
struct sitl_plant_state {
  double eul[3];              ///< phi, theta, psi (ZYX), rad
  double rate[3];             ///< PAPER: phidot, thetadot, psidot; FULL: p, q, r (rad/s)
  double Omega[SITL_ROTORS];  ///< rotor speeds, rad/s (lag states; >= 0)
};

struct sitl_plant;

/**
 * Largest angle increment, rad, that sitl_kin_trig_advance() takes by the
 * addition formulas (a stage of h = 0.5 ms moves the angles by about 1e-3
 * rad at 2 rad/s); larger increments call libm.
 */
#define SITL_TRIG_STEP_MAX 0.0625

/**
 * k1 = sin/cos of eul1 from k0 = sin/cos of eul0 by the angle-addition
 * formulas with series for the increments eul1 - eul0 (|increment| <=
 * SITL_TRIG_STEP_MAX; libm on eul1 otherwise): within an ulp or two of
 * sitl_kin_trig_of(eul1) when k0 is (docs/SITL_MODEL.md section 1).
 * k1 may be k0.
 */
void sitl_kin_trig_advance(const struct sitl_kin_trig *k0, const double eul0[3], const double eul1[3],
                           struct sitl_kin_trig *k1);


/**
 * Disturbance-torque callback, evaluated at every RK4 stage.
 * @param ctx    user pointer (sitl_plant_input.dist_ctx)
 * @param t      stage time, s
 * @param pl     the plant (parameters, efficiencies; its state is the tick's start)
 * @param x      the stage state
 * @param k      sin/cos of x's three Euler angles (never NULL)
 * @param T      actual rotor thrusts at the stage, N (eff_i kT Omega_i^2)
 * @param tau_d  out: body-axis torque, N m, added to the input's tau_d
 */
typedef void (*sitl_dist_fn)(void *ctx, double t, const struct sitl_plant *pl,
                             const struct sitl_plant_state *x, const struct sitl_kin_trig *k,
                             const double T[SITL_ROTORS], double tau_d[3]);

/**
 * Substep callback: called once at the start of every RK4 substep, before
 * its first stage (the wind advances its turbulence here).
 * @param ctx user pointer, @param t substep start time, @param h substep length.
 */
typedef void (*sitl_substep_fn)(void *ctx, double t, double h);

struct sitl_aero_config;

/** Inputs held over one control tick (zero-order hold). Init with sitl_plant_input_init(). */
struct sitl_plant_input {
  double T_cmd[SITL_ROTORS]; ///< commanded rotor thrusts from the mixer, N
  /**
   * Torque override (the ideal-case contract of docs/spec/SITL_INTERFACE.md): when
   * true, the torques reaching the rigid body are exactly tau[] (plus the
   * disturbance) instead of Eq. 7 of the actual thrusts; the rotor states
   * still follow T_cmd (for Omr and for the log).
   */
  bool torque_override;
  double tau[3];             ///< override torques u2, u3, u4, N m (used when torque_override)
  /**
   * Omr used by the gyroscopic terms over the tick when finite (rad/s);
   * NAN (the default) = computed from the actual rotor speeds at each stage.
   */
  double Omr;
  double tau_d[3];           ///< constant disturbance torque over the tick, body axes, N m
  sitl_dist_fn dist;         ///< optional stage-wise disturbance (NULL = none)
  void *dist_ctx;            ///< user pointer of dist
  sitl_substep_fn substep;   ///< optional per-substep hook (NULL = none)
  void *substep_ctx;         ///< user pointer of substep
  /**
   * Optional aerodynamic torque (NULL = none): at every stage,
   * sitl_aero_torque_trig() of the air velocity air[] and the stage's
   * attitude and thrusts is added to tau_d before dist (inline in the
   * stage, where a dist callback costs a call and the wind a test a stage).
   */
  const struct sitl_aero_config *aero;
  /**
   * With aero: the air velocity, NED, m/s, at the current substep's start
   * (air[0], stage 1), middle (air[1], stages 2 and 3) and end (air[2],
   * stage 4); the substep hook writes it before the substep's first stage.
   */
  const double (*air)[3];
  /**
   * With aero and no substep hook: air[0], air[1] and air[2] hold the same
   * three doubles for the whole tick (the wind without a gust), so the
   * frame drag's |v| is taken once a tick instead of three times a substep
   * (the same square root of the same doubles). false (the default) when
   * they may differ.
   */
  bool air_const;
};

/** The plant: parameters, state, time and rotor efficiencies. */
struct sitl_plant {
  struct sitl_plant_config p; ///< parameters (validated)
  struct sitl_plant_state x;  ///< state at time t
  double t;                   ///< plant time, s
  double eff[SITL_ROTORS];    ///< rotor efficiency factors, >= 0 (1 nominal)
  double Jxp;                 ///< Jx' = Jxx + m c^2 (derived)
  double Jyp;                 ///< Jy' = Jyy + m c^2 (derived)
  double k_yz_x;              ///< (Jy' - Jzz) / Jx' of Eq. 8 (derived)
  double k_zx_y;              ///< (Jzz - Jx') / Jy' of Eq. 8 (derived)
  double k_xy_z;              ///< (Jxx - Jyy) / Jzz of Eq. 8 (derived)
  /**
   * sin/cos of trig_eul, kept by sitl_plant_tick() for the state it ends on,
   * so the next tick, the sensors and the truth share one set a tick;
   * sitl_plant_trig() uses it only for bitwise the same angles. PAPER: libm's;
   * FULL: from the rotation matrix of q (sitl_kin_euler_of_quat(), within an
   * ulp or two of libm's on the same angles).
   */
  struct sitl_kin_trig trig;
  double trig_eul[3];         ///< the angles of trig
  /**
   * FULL: the attitude quaternion (sitl_kin.h) the last tick ended on, of
   * which x.eul are the Euler angles; the next tick integrates on from it
   * when x.eul still holds bitwise trig_eul (else from sitl_kin_quat_of_euler(x.eul)).
   */
  double q[4];
  /* Constants of the tick computed once (sitl_plant_init(); the tick's
   * RK4 step h on its first tick and when h changes): the same doubles as
   * the expressions computed them at every tick. */
  double arm;                 ///< sqrt(2) / 2 L of Eq. 7 (derived)
  double kMkT;                ///< kM / kT (derived)
  double mgc;                 ///< m g c (derived)
  double iJ[3];               ///< 1 / Jx', 1 / Jy', 1 / Jzz (derived)
  double dJ[3];               ///< Jy' - Jzz, Jzz - Jx', Jx' - Jy' (derived)
  double lag_h;               ///< the RK4 step of lag_c (NAN: none yet)
  double lag_c[4];            ///< FULL's rotor-lag stage factors c1..c4 at lag_h
  double lag_c2[4];           ///< their squares
  double lag_cend;            ///< the substep's factor at lag_h
};

/** CONTROL_SPEC section 2 defaults, model PAPER, motor_tau 0, T_max INFINITY. */
void sitl_plant_config_default(struct sitl_plant_config *p);

/**
 * Validate parameters. @return 0 when valid; -1 otherwise with a message
 * naming the key (e.g. "plant.Jxx must be finite and > 0") in err[0..n).
 * Rules: m, L, Jxx, Jyy, Jzz, kT > 0; Jr, kM, g, motor_tau >= 0; c finite;
 * T_max > 0 (may be +inf); all finite except T_max; model PAPER or FULL.
 */
int sitl_plant_config_validate(const struct sitl_plant_config *p, char *err, size_t n);

/**
 * Initialise: validate, copy parameters, zero state and time, eff = 1.
 * @return 0, or -1 with err filled (see sitl_plant_config_validate()).
 */
int sitl_plant_init(struct sitl_plant *pl, const struct sitl_plant_config *p, char *err, size_t n);

/** Zero every field, T_cmd = 0, Omr = NAN, no override, no callbacks. */
void sitl_plant_input_init(struct sitl_plant_input *in);

/**
 * Set the attitude and the Euler rates (scenario init.*, converted to rad);
 * FULL stores the body rates omega = M(x) xdot. Rotor speeds untouched.
 */
void sitl_plant_set_attitude(struct sitl_plant *pl, const double eul[3], const double eul_rates[3]);

/**
 * Set the rotor speeds to the steady state of commanded thrusts
 * (Omega_i = sqrt(min(max(T_i,0), T_max)/kT)), e.g. the first mixer output
 * so a lagged rotor does not start from rest. Default after init: 0.
 */
void sitl_plant_set_rotor_thrusts(struct sitl_plant *pl, const double T[SITL_ROTORS]);

/** Set the efficiency of rotor i (0-based, 0..3); values < 0 are taken as 0. */
void sitl_plant_set_efficiency(struct sitl_plant *pl, int i, double eff);

/**
 * sin/cos of x's Euler angles: the plant's cached set when x holds bitwise
 * the angles of the state the last tick ended on, libm otherwise (PAPER: the
 * same doubles either way; FULL: within an ulp or two).
 */
static inline void sitl_plant_trig(const struct sitl_plant *pl, const struct sitl_plant_state *x, struct sitl_kin_trig *k)
{
  /* bitwise, so that -0.0 does not take +0.0's sines */
  if (memcmp(x->eul, pl->trig_eul, sizeof(pl->trig_eul)) == 0) {
    *k = pl->trig;
  } else {
    sitl_kin_trig_of(x->eul, k);
  }
}

/** Euler rates of state x for the plant's preset, rad/s. */
static inline void sitl_plant_euler_rates(const struct sitl_plant *pl, const struct sitl_plant_state *x, double xd[3])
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

/** Body rates p, q, r of state x for the plant's preset, rad/s. */
static inline void sitl_plant_body_rates(const struct sitl_plant *pl, const struct sitl_plant_state *x, double pqr[3])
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

/** Actual rotor thrusts of state x: T_i = eff_i kT Omega_i^2, N. */
static inline void sitl_plant_rotor_thrusts(const struct sitl_plant *pl, const struct sitl_plant_state *x, double T[SITL_ROTORS])
{
  for (int i = 0; i < SITL_ROTORS; i++) {
    T[i] = pl->eff[i] * pl->p.kT * x->Omega[i] * x->Omega[i];
  }
}

/** Omr = Omega1 - Omega2 + Omega3 - Omega4 of state x, rad/s. */
static inline double sitl_plant_omr(const struct sitl_plant_state *x)
{
  return x->Omega[0] - x->Omega[1] + x->Omega[2] - x->Omega[3];
}

/**
 * Torques u2, u3, u4 of CONTROL_SPEC Eq. 7 from actual rotor thrusts T
 * (the drag torques are (kM/kT) T_i, so an efficiency factor already in T
 * scales both thrust and drag torque).
 */
void sitl_plant_torques(const struct sitl_plant_config *p, const double T[SITL_ROTORS], double tau[3]);

/** Rotor speed a thrust command settles to: sqrt(min(max(T,0), T_max)/kT); NaN -> 0. */
double sitl_plant_omega_cmd(const struct sitl_plant_config *p, double T_cmd);

/**
 * State derivative at (t, x) with input in (for tests and for the RK4).
 * The rotor part is (Omega_cmd - Omega)/motor_tau, or 0 when motor_tau = 0
 * (then the rotor speeds are algebraic: set to Omega_cmd at each substep).
 * With motor_tau = 0 this function evaluates the torques at x.Omega as given,
 * so pass a state whose Omega equals Omega_cmd to get the plant's behaviour.
 */
void sitl_plant_deriv(const struct sitl_plant *pl, double t, const struct sitl_plant_state *x,
                      const struct sitl_plant_input *in, struct sitl_plant_state *dx);

/**
 * Advance one control tick of length dt with `substeps` RK4 steps (>= 1;
 * values < 1 are taken as 1). With motor_tau = 0 the rotor speeds are set to
 * Omega_cmd at the start of the tick (instant rotors). pl->t advances by dt.
 * @return 0, or -1 when the state became non-finite (the state is kept as
 *         computed so the caller can log it).
 */
int sitl_plant_tick(struct sitl_plant *pl, const struct sitl_plant_input *in, double dt, int substeps);


#ifdef __cplusplus
}
#endif

#endif /* SITL_PLANT_H */
