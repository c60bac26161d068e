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
 * @file modules/stabilization/smc_inversion.h
 * @brief The model inversion (CONTROL_SPEC 4, paper Eq. 8): desired Euler
 *        accelerations v -> body torques u2..u4.
 */

#ifndef SMC_INVERSION_H
#define SMC_INVERSION_H

#ifdef __cplusplus
extern "C" {
#endif

#include "smc_config.h"

/** Model constants of the inversion (Eq. 8), derived once per model
 *  (smc_model_coeffs_from_model) so that the tick does not recompute them. */
struct smc_model_coeffs {
  float j[3];   ///< Jx' = Jxx + m c^2, Jy' = Jyy + m c^2, Jzz
  float cor[3]; ///< Coriolis factors Jzz - Jyy - m c^2, Jxx + m c^2 - Jzz, Jyy - Jxx
  float jr;     ///< rotor inertia Jr
  float mgc;    ///< m g c (pendulum offset)
};

void smc_model_coeffs_from_model(const struct smc_model *m, struct smc_model_coeffs *mc);

/** The inversion of Eq. 8 with the prepared constants, inline (the controller's tick). */
static inline void smc_model_torques_inline(const struct smc_model_coeffs *mc, const struct smc_trig *t,
                                            const float xdot[3], float omr, const float v[3], float u[3])
{
  const float jr_omr = mc->jr * omr;
  /* Inverse of Eq. 8 with the physically consistent gyroscopic sign (spec 3). */
  u[0] = mc->j[0] * v[0] + mc->cor[0] * xdot[1] * xdot[2] - jr_omr * xdot[1] + mc->mgc * t->sphi;
  u[1] = mc->j[1] * v[1] + mc->cor[1] * xdot[0] * xdot[2] + jr_omr * xdot[0] + mc->mgc * t->stheta;
  u[2] = mc->j[2] * v[2] + mc->cor[2] * xdot[0] * xdot[1];
}

/**
 * Model inversion (CONTROL_SPEC section 4, paper Eqs. 14-16 structure):
 *   u2 = Jx' v1 + (Jzz - Jyy - m c^2) thetadot psidot - Jr Omr thetadot + m g c sin(phi)
 *   u3 = Jy' v2 + (Jxx + m c^2 - Jzz) phidot psidot  + Jr Omr phidot   + m g c sin(theta)
 *   u4 = Jzz v3 + (Jyy - Jxx) phidot thetadot
 * @param[in]  att  phi, theta, psi
 * @param[in]  xdot Euler rates
 * @param[in]  omr  estimate of Omega1 - Omega2 + Omega3 - Omega4
 * @param[in]  v    desired Euler accelerations
 * @param[out] u    u2, u3, u4 (N m)
 * Inline, for the tests and tools (the step inverts with smc_model_torques_inline()).
 */
static inline void smc_model_torques(const struct smc_model *m, const float att[3], const float xdot[3],
                                     float omr, const float v[3], float u[3])
{
  struct smc_trig t;
  struct smc_model_coeffs mc;
  smc_trig_from_att(att, &t);
  smc_model_coeffs_from_model(m, &mc);
  smc_model_torques_inline(&mc, &t, xdot, omr, v, u);
}

#ifdef __cplusplus
}
#endif

#endif /* SMC_INVERSION_H */
