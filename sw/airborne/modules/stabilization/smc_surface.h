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
  const float *f;       ///< slope function (1 without)
  const float *fdot;    ///< its derivative (0 without)
};

/** smc_law_axis() of the three axes in one call (the controller's tick:
 *  one call, the kernels inline, instead of three). */
/** smc_law_axis() of a base law (inline into the three-axis loop). */
static inline float smc_law_eval(enum smc_law law, enum smc_switch sw, float phi_bl,
                                 const struct smc_axis_coeffs *c, float e, float edot, float xddot_d,
                                 float f, float fdot, float *sigma)
{
  /* The surface of each law first, then its switching term once: one copy
   * of the switching kernel in the step instead of one per law (the same
   * operations on the same values, so the same bits). */
  float sig_r = 0.0f;
  float sig_2r = 0.0f;
  float s;
  if (law == SMC_LAW_SMC) {
    s = edot + c->lambda * e; /* spec 4.1, paper Eqs. 9-19 */
  } else {
    smc_sig_pow_pair_k(&c->pow_r, &c->pow_2r, edot, &sig_r, &sig_2r);
    /* NTSMC sigma = e + xi sig(edot)^r; the SVNTSMC laws with the slope f */
    s = (law == SMC_LAW_NTSMC) ? e + c->xi * sig_r : e + f * c->xi * sig_r;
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
    v[i] = smc_law_eval(base, sw, phi_bl, &c[i], in->e[i], in->edot[i], in->xddot_d[i], in->f[i], in->fdot[i],
                        &sigma[i]);
  }
}


#ifdef __cplusplus
}
#endif

#endif /* SMC_SURFACE_H */
