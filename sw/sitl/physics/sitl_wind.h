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
 * @file sitl/physics/sitl_wind.h
 * @brief Wind at the test bed: steady wind, Dryden turbulence
 *        (MIL-HDBK-1797 low-altitude forms) and a discrete 1-cosine gust.
 *
 * Conventions (docs/SITL_MODEL.md section 2):
 * - Output: the air velocity vector in NED, m/s (where the air goes).
 * - wind.direction is the direction the wind blows FROM, degrees clockwise
 *   from north (meteorological). Unit vector of the mean wind (where it
 *   goes): d = -[cos(dir), sin(dir), 0]. Default 270 deg (from the west,
 *   blowing toward +y east = the body y axis at psi = 0), so the paper's
 *   roll axis is the one disturbed.
 * - Turbulence components in wind axes: u along d, v horizontal to the
 *   right of d (d rotated +90 deg about NED down), w along NED down.
 * - Dryden shaping filters, with V = max(wind.speed, SITL_WIND_V_MIN):
 *     H_u(s) = sigma_u sqrt(2 T_u) / (1 + T_u s),                  T_u = L_u / V
 *     H_v(s) = sigma_v sqrt(T_v) (1 + sqrt3 T_v s) / (1 + T_v s)^2, T_v = L_v / V
 *     H_w(s) = sigma_w sqrt(T_w) (1 + sqrt3 T_w s) / (1 + T_w s)^2, T_w = L_w / V
 *   driven by unit white noise; each output's stationary variance is sigma^2.
 *   (MIL-HDBK-1797 writes the lateral forms with its half scale L_v' = L_v/2:
 *   (1 + 2 sqrt3 L_v' s/V)/(1 + 2 L_v' s/V)^2, the same filter.)
 *   Autocorrelations: R_u = sigma^2 exp(-tau/T_u);
 *   R_v = sigma^2 exp(-tau/T_v) (1 - tau/(2 T_v)) (zero crossing at 2 T_v).
 * - Discretisation: exact (zero-order-hold-free) discretisation of the
 *   linear SDEs at the step h of sitl_wind_step() (sitl_physics: the control
 *   tick dt, once a tick): x+ = Phi(h) x + w, w ~ N(0, Qd(h)), Qd the exact
 *   integral; the stationary variance is independent of h. The filter
 *   state starts from its stationary distribution.
 * - Intensity and scale: wind.turb_sigma > 0 sets sigma_u = sigma_v = sigma_w;
 *   -1 = MIL-HDBK-1797 low-altitude rule at altitude wind.turb_alt with
 *   W20 = wind.speed: sigma_w = 0.1 W20,
 *   sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h_ft)^0.4; 0 = off.
 *   wind.turb_L > 0 sets L_u = L_v = L_w = L; -1 = MIL-HDBK-1797 rule
 *   (low altitude, h < 1000 ft): L_u = L_v = h_ft / (0.177 + 0.000823 h_ft)^1.2 ft,
 *   L_w = h (in the 8785C notation used here, L_v = L_u).
 * - Gust: v_g(t) = A/2 (1 - cos(2 pi (t - t0)/d)) for t0 <= t <= t0 + d,
 *   0 otherwise, along d (amplitude may be negative).
 */

#ifndef SITL_WIND_H
#define SITL_WIND_H

#ifdef __cplusplus
extern "C" {
#endif

#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "sitl_rng.h"

/** Floor of the mean wind speed used as V by the turbulence filters, m/s. */
#define SITL_WIND_V_MIN 1.0

/** Wind configuration (scenario keys wind.*), units as the keys. */
struct sitl_wind_config {
  double speed;          ///< wind.speed: mean wind speed, m/s, >= 0 (default 0)
  double direction;      ///< wind.direction: blows FROM, deg clockwise from north (default 270)
  double turb_sigma;     ///< wind.turb_sigma: m/s; -1 = MIL-HDBK rule from speed (default), 0 = off
  double turb_L;         ///< wind.turb_L: L_u = L_v = L_w, m; -1 = MIL-HDBK rule from turb_alt (default)
  double turb_alt;       ///< wind.turb_alt: altitude of the MIL-HDBK rules, m (default 10, 0 < h <= 304.8)
  double gust_amp;       ///< wind.gust_amp: 1-cosine gust peak, m/s (default 0 = none)
  double gust_start;     ///< wind.gust_start: s (default 1)
  double gust_duration;  ///< wind.gust_duration: s, > 0 (default 2)
};

/** One second-order (or first-order) Dryden channel, exact discretisation. */
struct sitl_dryden_channel {
  int order;          ///< 1 (longitudinal) or 2 (lateral, vertical)
  double sigma;       ///< intensity, m/s
  double T;           ///< time constant L/V, s
  double x[2];        ///< filter state
  double h;           ///< step the coefficients below were computed for (0 = none)
  double Phi[2][2];   ///< state transition over h
  double Lq[2][2];    ///< lower Cholesky factor of the process-noise covariance Qd(h)
  double y0;          ///< order 2: sqrt3 a of the output y = y0 x1 - y1 x2 (a = 1/T)
  double y1;          ///< order 2: (sqrt3 - 1) a^2, as (sqrt3 - 1) a a
  struct sitl_rng rng; ///< this channel's own stream
};

/** Wind state. */
struct sitl_wind {
  struct sitl_wind_config c;       ///< configuration as given
  double V;                        ///< mean speed used by the filters, max(speed, SITL_WIND_V_MIN)
  double sigma[3];                 ///< resolved sigma_u, sigma_v, sigma_w, m/s
  double L[3];                     ///< resolved L_u, L_v, L_w, m
  double d[3];                     ///< unit vector of the mean wind (where it goes), NED
  double e_v[3];                   ///< unit lateral turbulence axis, NED
  struct sitl_dryden_channel ch[3]; ///< u, v, w channels
  double t;                        ///< time of the turbulence state, s
  double uvw[3];                   ///< turbulence output of the current state, m/s (cached: it is
                                   ///< read at every RK4 stage and changes only at sitl_wind_step())
};

/** Defaults: no wind, from 270 deg, turbulence and scale by the MIL rules at 10 m, no gust. */
void sitl_wind_config_default(struct sitl_wind_config *c);

/** @return 0, or -1 with a message naming the key (speed >= 0, turb_L > 0 or -1, ...). */
int sitl_wind_config_validate(const struct sitl_wind_config *c, char *err, size_t n);

/**
 * Initialise from a configuration and the run seed (streams
 * SITL_RNG_TURB_U/V/W), draw the turbulence state from its stationary law.
 * @return 0, or -1 with err filled.
 */
int sitl_wind_init(struct sitl_wind *w, const struct sitl_wind_config *c, uint64_t seed, char *err, size_t n);

/** Advance the turbulence by h > 0 seconds (exact discretisation; coefficients cached per h). */
void sitl_wind_step(struct sitl_wind *w, double h);

/** Current turbulence in wind axes (u, v, w), m/s. */
void sitl_wind_turbulence(const struct sitl_wind *w, double uvw[3]);

/** 1-cosine gust speed at time t, m/s (along the mean wind). */
double sitl_wind_gust(const struct sitl_wind_config *c, double t);

/**
 * True when sitl_wind_gust() is exactly 0 at every time of [t0, t1] (with a
 * margin of the interval's length on each side, so that stage times computed
 * by rounding near the ends are covered): the wind velocity is then the same
 * at every RK4 stage of a substep.
 */
static inline bool sitl_wind_gust_off(const struct sitl_wind_config *c, double t0, double t1)
{
  if (c->gust_amp == 0.0 || !(c->gust_duration > 0.0)) {
    return true;
  }
  const double m = fabs(t1 - t0);
  /* the gust is 0 for s = t - gust_start < 0 and s > gust_duration */
  return t1 + m < c->gust_start || t0 - m > c->gust_start + c->gust_duration;
}

/**
 * Air velocity in NED at time t: speed d + gust(t) d + current turbulence
 * rotated to NED (the turbulence is the one of the last sitl_wind_step).
 */
void sitl_wind_velocity(const struct sitl_wind *w, double t, double v_ned[3]);

#ifdef __cplusplus
}
#endif

#endif /* SITL_WIND_H */
