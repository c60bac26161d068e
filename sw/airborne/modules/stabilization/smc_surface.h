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
 * @file modules/stabilization/smc_surface.h
 * @brief The sliding surfaces and their switching terms, one axis at a time
 *        (CONTROL_SPEC 4.1-4.3): sliding variable sigma and desired Euler
 *        acceleration v of each base law. The model inversion v -> torques
 *        is smc_inversion.h.
 */

#ifndef SMC_SURFACE_H
#define SMC_SURFACE_H

#ifdef __cplusplus
extern "C" {
#endif

#include "smc_config.h"
#include "smc_fmath.h"
#include "smc_slope.h"

#include <stddef.h>

/** Per-axis coefficients derived once from validated gains. */
struct smc_axis_coeffs {
  float xi;          ///< surface gain
  float mu;          ///< switching gain
  float lambda;      ///< SMC slope
  float r;           ///< beta / alpha
  float two_minus_r; ///< 2 - r
  float k;           ///< alpha / (xi beta) = 1 / (xi r)
  struct smc_fixed_pow pow_r;  ///< |z|^r kernel, r = beta / alpha (smc_fmath.h)
  struct smc_fixed_pow pow_2r; ///< |z|^(2-r) kernel, 2 - r = (2 alpha - beta) / alpha
};

/** Derive the coefficients of one axis (gains assumed validated). */
void smc_axis_coeffs_from_gains(const struct smc_axis_gains *g, struct smc_axis_coeffs *c);


/** Per-axis inputs of smc_law_axes_inline() (arrays of SMC_AXES, not copied). */
struct smc_law_in {
  const float *e;       ///< x - x_d (yaw wrapped)
  const float *edot;    ///< xdot - xdot_d
  const float *xddot_d; ///< reference accelerations
  float *f;             ///< slope function (1 without); +0 marks an axis armed this tick (SVNTSMC laws)
  float *fdot;          ///< its derivative (0 without)
  struct smc_slope *slope;       ///< the slopes of the SVNTSMC laws: f0 written on the armed axes
  const struct smc_gains *gains; ///< f_min, f_max of the f0 table
};

/**
 * smc_law_axis() of a base law (inline into the three-axis loop), and the
 * slope's arming of the SVNTSMC laws (CONTROL_SPEC 4.3). The controller arms
 * an axis with f0 = +0 and its tick count 0 (smc_arm); the slope function at
 * that tick (tanh = +0) is then f = +0 + 1 (+0) = +0, a value f never takes
 * otherwise (f0 >= f_min > 0), and fdot = 1 q = q, the tick's
 * (1 - tanh^2) / tau_f. On such an axis the law takes f0 from the f0 table
 * with its own sig(edot)^r and writes f0 to *f0_out, f = f0 to *f_io and
 * fdot = (1 - f0) q to *fdot_io before the surface uses them: the bits
 * smc_slope_eval_q() gives with that f0 (f0 + (1 - f0) (+0) is f0 for a
 * finite f0 > 0). The f0 is smc_slope_f0_sig() on smc_sig_pow_k()'s power,
 * bit for bit: the pair's sig(edot)^r differs from it only in the sign of a
 * zero, where the table gives f_max either way (e0 != 0) or 1 (e0 = 0). One
 * power fewer per armed axis than a separate arming (issue 21). Other axes
 * read f, fdot as they are. can_arm false (smc_law_eval()): no arming.
 */
static inline float smc_law_eval_arm(enum smc_law law, enum smc_switch sw, float phi_bl,
                                     const struct smc_axis_coeffs *c, float e, float edot, float xddot_d,
                                     float *f_io, float *fdot_io, bool can_arm, const struct smc_gains *g,
                                     float *f0_out, float *sigma)
{
  /* The surface of each law first, then its switching term once: one copy
   * of the switching kernel in the step instead of one per law (the same
   * operations on the same values, so the same bits). */
  float sig_r = 0.0f;
  float sig_2r = 0.0f;
  float s;
  float f = *f_io;
  float fdot = *fdot_io;
  if (law == SMC_LAW_SMC) {
    s = edot + c->lambda * e; /* spec 4.1, paper Eqs. 9-19 */
  } else {
    smc_sig_pow_pair_k(&c->pow_r, &c->pow_2r, edot, &sig_r, &sig_2r);
    if (can_arm && smc_f2u(f) == 0u) { /* an SVNTSMC law's axis armed this tick: f0 from this power */
      f = smc_slope_f0_sig(e, sig_r, c->xi, g->f_min, g->f_max);
      fdot = (1.0f - f) * fdot;
      *f0_out = f;
      *f_io = f;
      *fdot_io = fdot;
    }
    /* the SVNTSMC laws sigma = e + f xi sig(edot)^r; NTSMC's e + xi sig(edot)^r
     * is the same with f = 1 (1 xi is xi exactly) */
    s = e + f * c->xi * sig_r;
  }
  *sigma = s;
  const float sws = smc_switchf(sw, s, phi_bl);
  if (law == SMC_LAW_SMC) {
    return xddot_d - c->lambda * edot - c->mu * sws;
  }
  if (law == SMC_LAW_NTSMC) {
    /* spec 4.2, paper Eqs. 20-29; xddot_d enters unscaled (the paper's
     * k xddot_d is a typo, see CONTROL_SPEC 4.2). */
    return xddot_d - c->k * (sig_2r + c->mu * sws);
  }
  if (law == SMC_LAW_SVNTSMC_FA) {
    /* The variant spec 4.3 invites: the same surface, the switching term
     * k mu s(sigma) outside the 1/f factor, so the disturbance authority
     * stays k mu while f0 > 1. sigmadot = -f mu |edot|^(r-1) s(sigma), still
     * sigma sigmadot <= 0 since f > 0 (docs/CONTROL.md). */
    return xddot_d - (c->k / f) * (sig_2r + c->xi * fdot * edot) - c->k * c->mu * sws;
  }
  /* SVNTSMC, spec 4.3, paper Eqs. 30-35: sigma = e + f xi sig(edot)^r,
   * v = xddot_d - (k/f) [sig(edot)^(2-r) + xi fdot edot + mu s(sigma)] */
  const float bracket = sig_2r + c->xi * fdot * edot + c->mu * sws;
  return xddot_d - (c->k / f) * bracket;
}

/** smc_law_eval_arm() of an axis not armed here, given its f and fdot. */
static inline float smc_law_eval(enum smc_law law, enum smc_switch sw, float phi_bl,
                                 const struct smc_axis_coeffs *c, float e, float edot, float xddot_d,
                                 float f, float fdot, float *sigma)
{
  float f1 = (law == SMC_LAW_NTSMC) ? 1.0f : f; /* NTSMC: f = 1 whatever the caller passes */
  return smc_law_eval_arm(law, sw, phi_bl, c, e, edot, xddot_d, &f1, &fdot, false, NULL, NULL, sigma);
}

/**
 * One axis of one law.
 * @param law     SMC, NTSMC, SVNTSMC or SVNTSMC_FA; an observer law gives
 *                its base law's v (smc_law_base(); the controller subtracts
 *                the disturbance estimate)
 * @param sw      switching function
 * @param phi_bl  boundary layer of tanh
 * @param c       coefficients of this axis
 * @param e       x - x_d (yaw already wrapped)
 * @param edot    xdot - xdot_d
 * @param xddot_d reference acceleration
 * @param f,fdot  slope function (SVNTSMC only; pass 1, 0 otherwise)
 * @param[out] sigma sliding variable
 * @return desired Euler acceleration v
 *
 * SMC:     sigma = edot + lambda e,             v = xddot_d - lambda edot - mu s(sigma)
 * NTSMC:   sigma = e + xi sig(edot)^r,          v = xddot_d - k [sig(edot)^(2-r) + mu s(sigma)]
 * SVNTSMC: sigma = e + f xi sig(edot)^r,        v = xddot_d - (k/f) [sig(edot)^(2-r) + xi fdot edot + mu s(sigma)]
 *
 * Inline (as the step's law loop, smc_law_axes_inline()): the tests and tools
 * call it, the flight code does not, so it adds nothing to the flight objects.
 */
static inline float smc_law_axis(enum smc_law law, enum smc_switch sw, float phi_bl,
                                 const struct smc_axis_coeffs *c, float e, float edot, float xddot_d,
                                 float f, float fdot, float *sigma)
{
  /* an observer law: its base law's v (the estimate is the controller's) */
  return smc_law_eval(smc_law_base(law), sw, phi_bl, c, e, edot, xddot_d, f, fdot, sigma);
}

/** The three axes' laws of a base law (smc_law_base), inline: the controller's
 *  tick calls it once, so the law code sits in the step (no call, no
 *  argument block; issue 11). */
static inline void smc_law_axes_inline(enum smc_law base, enum smc_switch sw, float phi_bl,
                                       const struct smc_axis_coeffs c[SMC_AXES], const struct smc_law_in *in,
                                       float sigma[SMC_AXES], float v[SMC_AXES])
{
  SMC_LOOP(SMC_UNROLL_LAW)
  for (int i = 0; i < SMC_AXES; i++) {
    v[i] = smc_law_eval_arm(base, sw, phi_bl, &c[i], in->e[i], in->edot[i], in->xddot_d[i], &in->f[i],
                            &in->fdot[i], true, in->gains, &in->slope[i].f0, &sigma[i]);
  }
}


#ifdef __cplusplus
}
#endif

#endif /* SMC_SURFACE_H */
