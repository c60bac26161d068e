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
 * @file modules/stabilization/smc_incr.h
 * @brief The sensor-based increment of the incremental sliding-mode laws
 *        ismc and intsmc (CONTROL_SPEC 4.7), after Wang, van Kampen and Chu,
 *        "Quadrotor fault-tolerant incremental nonsingular terminal sliding
 *        mode control", Aerospace Science and Technology, 2019.
 *
 * The law's desired Euler acceleration v (the SMC or NTSMC surface and
 * reaching law, smc_surface.h) is mapped to a body angular acceleration nu and
 * realised incrementally from the measured state instead of the model:
 *
 *   nu = M(x) v + Mdot(x, xdot) xdot            (omega = M(x) xdot, paper Eq. 1)
 *   u  = u_f + J (nu - omegadot_f)              (spec 4.7, Eq. I1)
 *
 * omegadot_f: the derivative state of the gyro through the second-order
 * low-pass H(s) = wn^2 / (s^2 + 2 zeta wn s + wn^2); u_f: the torque the
 * mixer realised on the previous tick (smc_feedback(), else the core's own
 * clamped output) through a first-order actuator model (act_tau) and the
 * SAME filter, so both carry the same delay. Both filters are discretised
 * exactly (zero-order hold), as the SITL INDI baseline does. J = (Jx', Jy',
 * Jzz), the controller model's inertia (the torque-to-acceleration
 * effectiveness). Gravity, gyroscopic and disturbance torques are not
 * modelled: the increment measures their sum.
 */

#ifndef SMC_INCR_H
#define SMC_INCR_H

#ifdef __cplusplus
extern "C" {
#endif

#include "smc_config.h"

/** Filter and actuator-model coefficients, derived once from the gains and dt. */
struct smc_incr_coeffs {
  float fa[2][2]; ///< state transition exp(A dt) of [y; yd]
  float fb[2];    ///< input column (I - exp(A dt)) [1; 0]
  float act_k;    ///< 1 - exp(-dt / act_tau) (1 when act_tau = 0: no lag)
};

/** Filter state of the three axes (body axes p, q, r). */
struct smc_incr {
  float rate_f[SMC_AXES];  ///< filtered gyro, rad/s
  float accel_f[SMC_AXES]; ///< omegadot_f, the filter's derivative state, rad/s^2
  float act[SMC_AXES];     ///< first-order actuator model of the realised torque, N m
  float u_f[SMC_AXES];     ///< the actuator model through the same filter, N m
  float u_fd[SMC_AXES];    ///< its derivative state, N m/s
};

/** incr_sync: run the filters. */
#define SMC_INCR_SYNC_RUN 0u
/** incr_sync: re-anchor at the last command (law switch, bad-input hold). */
#define SMC_INCR_SYNC_LAST 1u
/** incr_sync: re-anchor at zero torque (init, enter, after SAFE). */
#define SMC_INCR_SYNC_ZERO 2u

/** Coefficients from incr_wn, incr_zeta, incr_act_tau and dt (validated). */
void smc_incr_coeffs_init(const struct smc_gains *g, float dt, struct smc_incr_coeffs *c);

/**
 * Re-anchor at rest (spec 4.7.4): filtered gyro = rates, omegadot_f = 0,
 * actuator model and u_f = u_real, u_fd = 0. The first torque after it is
 * u_real + J nu: no filter transient, the trim torque kept.
 */
void smc_incr_anchor(struct smc_incr *s, const float rates[SMC_AXES], const float u_real[SMC_AXES]);

/** One exact-ZOH step of the second-order filter: [y; yd] <- fa [y; yd] + fb x. */
static inline void smc_incr_lpf2(const struct smc_incr_coeffs *c, float *y, float *yd, float x)
{
  const float y0 = *y;
  const float yd0 = *yd;
  *y = c->fa[0][0] * y0 + c->fa[0][1] * yd0 + c->fb[0] * x;
  *yd = c->fa[1][0] * y0 + c->fa[1][1] * yd0 + c->fb[1] * x;
}

/** One filter tick from prev into next (prev == next allowed): the actuator
 *  model takes u_real, then both filters step (spec 4.7, Eq. I2). */
static inline void smc_incr_filter(const struct smc_incr_coeffs *c, const struct smc_incr *prev,
                                   struct smc_incr *next, const float rates[SMC_AXES],
                                   const float u_real[SMC_AXES])
{
  for (int i = 0; i < SMC_AXES; i++) {
    float y = prev->rate_f[i];
    float yd = prev->accel_f[i];
    smc_incr_lpf2(c, &y, &yd, rates[i]);
    next->rate_f[i] = y;
    next->accel_f[i] = yd;
    const float act = prev->act[i] + c->act_k * (u_real[i] - prev->act[i]);
    float uf = prev->u_f[i];
    float ufd = prev->u_fd[i];
    smc_incr_lpf2(c, &uf, &ufd, act);
    next->act[i] = act;
    next->u_f[i] = uf;
    next->u_fd[i] = ufd;
  }
}

/**
 * Body angular acceleration of an Euler acceleration v (spec 4.7, Eq. I3):
 * omega = M(x) xdot (paper Eq. 1) gives omegadot = M v + Mdot xdot,
 *   p = phid - psid sth,  q = thd cphi + psid sphi cth,  r = -thd sphi + psid cphi cth.
 */
static inline void smc_incr_body_accel(const struct smc_trig *t, const float xdot[SMC_AXES],
                                       const float v[SMC_AXES], float nu[SMC_AXES])
{
  const float phid = xdot[0];
  const float thd = xdot[1];
  const float psid = xdot[2];
  const float scth = t->sphi * t->ctheta;
  const float ccth = t->cphi * t->ctheta;
  nu[0] = v[0] - v[2] * t->stheta - psid * thd * t->ctheta;
  nu[1] = v[1] * t->cphi + v[2] * scth - thd * phid * t->sphi + psid * phid * ccth - psid * thd * t->sphi * t->stheta;
  nu[2] = -v[1] * t->sphi + v[2] * ccth - thd * phid * t->cphi - psid * phid * scth - psid * thd * t->cphi * t->stheta;
}

/** The increment (spec 4.7, Eq. I1): u = u_f + J (nu - omegadot_f). */
static inline void smc_incr_torques(const float j[SMC_AXES], const struct smc_incr *s, const float nu[SMC_AXES],
                                    float u[SMC_AXES])
{
  for (int i = 0; i < SMC_AXES; i++) {
    u[i] = s->u_f[i] + j[i] * (nu[i] - s->accel_f[i]);
  }
}

/** What one tick of an incremental law reads. Only the step's inputs and
 *  a copy of v: were the addresses of the step's own trigonometry and Euler
 *  rates passed, the step would keep them in memory for every law (measured:
 *  20 more Cortex-A8 instructions a step for the other laws); the tick
 *  recomputes them instead (smc_incr_step). */
struct smc_incr_in {
  const float *rates;       ///< measured body rates p, q, r (the input)
  const float *u_real;      ///< torque realised on the last tick (spec 4.7.2)
  const float *j;           ///< Jx', Jy', Jzz
  const float *v;           ///< the law's desired Euler accelerations
  struct smc_trig t;        ///< sines and cosines of roll and pitch
  float xdot[SMC_AXES];     ///< Euler rates
  bool anchor;              ///< re-anchor at rest instead of a filter step (spec 4.7.4)
};

/**
 * One tick of an incremental law (spec 4.7, Eqs. I1-I3), in place on s:
 * re-anchor (smc_incr_anchor) or advance the filters with the rates and
 * the torque realised on the last tick, then map the law's Euler
 * acceleration v to nu and return the torques u (before the u_max clamp).
 * Not inline, its inputs by one pointer: the other laws' step stays as it was.
 */
void smc_incr_step(const struct smc_incr_coeffs *c, struct smc_incr *s, const struct smc_incr_in *in,
                   float u[SMC_AXES]);

#ifdef __cplusplus
}
#endif

#endif /* SMC_INCR_H */
