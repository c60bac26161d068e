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
 * @file sitl/physics/sitl_aero.h
 * @brief Aerodynamic disturbance torque of the wind on the test bed.
 *
 * The rig rotates about a fixed pivot and does not translate, so the
 * relative air velocity is the wind itself, in body axes:
 * v = R(eul)^T v_wind,ned. Two moments about the pivot (docs/SITL_MODEL.md
 * section 3, with the sources of the coefficients):
 * - frame drag: F = 0.5 rho CdA |v| v (along the air velocity), acting at
 *   the centre of pressure r_cp = [0, 0, cp_z] (body, from the pivot):
 *   tau_drag = r_cp x F;
 * - rotor drag / blade flapping, lumped: each rotor's disc tilts toward the
 *   downwind side in proportion to its in-plane airspeed, giving a moment
 *   proportional to its thrust and to that airspeed which tilts the top of
 *   the vehicle downwind: tau_flap = k_flap (sum_i T_i) (v x e_z), with
 *   v x e_z = [v_y, -v_x, 0] (only the in-plane airspeed enters), plus an
 *   optional in-plane rotor-drag force k_rd T_i v_h at the rotor hubs,
 *   height z_hub (body z of the rotor plane from the pivot):
 *   tau_rd = [0, 0, z_hub] x (k_rd sum_i T_i v_h).
 * All coefficients >= 0 except the offsets (any sign).
 */

#ifndef SITL_AERO_H
#define SITL_AERO_H

#ifdef __cplusplus
extern "C" {
#endif

#include <math.h>
#include <stddef.h>

#include "sitl_kin.h" /* struct sitl_kin_trig, sitl_kin_dcm_trig() */

/** Aerodynamic parameters (scenario keys aero.*), SI. */
struct sitl_aero_config {
  double rho;      ///< aero.rho: air density, kg/m^3 (1.225, ISA sea level)
  double cd_area;  ///< aero.cd_area: frame drag area Cd A, m^2 (0.025)
  double cp_z;     ///< aero.cp_z: centre of pressure along +z body from the pivot, m (0.03)
  double k_flap;   ///< aero.k_flap: flapping moment per N thrust per m/s in-plane airspeed, N m/(N m/s) = s (1.0e-3)
  double k_rd;     ///< aero.k_rd: rotor-drag force per N thrust per m/s in-plane airspeed, 1/(m/s) (0: lumped in k_flap)
  double z_hub;    ///< aero.z_hub: rotor-plane offset along +z body from the pivot, m (0)
};

/** Defaults of docs/SITL_MODEL.md section 3. */
void sitl_aero_config_default(struct sitl_aero_config *c);

/** @return 0, or -1 with a message naming the key (rho, cd_area, k_flap, k_rd >= 0, all finite). */
int sitl_aero_config_validate(const struct sitl_aero_config *c, char *err, size_t n);

/**
 * Disturbance torque about the pivot, body axes, N m.
 * @param c       parameters
 * @param v       relative air velocity in body axes, m/s
 * @param T       actual rotor thrusts, N (only their sum enters)
 * @param tau     out: torque, N m
 * Inline: every RK4 stage of a windy run calls it.
 */
static inline void sitl_aero_torque(const struct sitl_aero_config *c, const double v[3], const double T[4], double tau[3])
{
  /* frame drag F = 0.5 rho CdA |v| v at r_cp = [0, 0, cp_z]:
   * r_cp x F = cp_z [-F_y, F_x, 0] */
  const double speed = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  const double kd = 0.5 * c->rho * c->cd_area * speed;
  const double F[3] = { kd * v[0], kd * v[1], kd * v[2] };
  tau[0] = -c->cp_z * F[1];
  tau[1] = c->cp_z * F[0];
  tau[2] = 0.0;

  double Tsum = 0.0;
  for (int i = 0; i < 4; i++) {
    Tsum += T[i];
  }
  /* blade flapping: k_flap Tsum (v x e_z) = k_flap Tsum [v_y, -v_x, 0],
   * tilting the top of the vehicle downwind */
  tau[0] += c->k_flap * Tsum * v[1];
  tau[1] -= c->k_flap * Tsum * v[0];
  /* in-plane rotor drag force k_rd Tsum v_h at [0, 0, z_hub] */
  const double Fr[2] = { c->k_rd * Tsum * v[0], c->k_rd * Tsum * v[1] };
  tau[0] += -c->z_hub * Fr[1];
  tau[1] += c->z_hub * Fr[0];
}

/** v_body = R^T v_ned for a body -> NED rotation R (sitl_kin_dcm()); inline, as above. */
static inline void sitl_aero_rotate_to_body(const double R[3][3], const double v_ned[3], double v_body[3])
{
  for (int i = 0; i < 3; i++) {
    v_body[i] = R[0][i] * v_ned[0] + R[1][i] * v_ned[1] + R[2][i] * v_ned[2];
  }
}

/**
 * The torque of sitl_aero_torque() in the air velocity v_ned (NED) at the
 * attitude whose sines and cosines are k: v = R^T v_ned first (inline: the
 * plant's every RK4 stage and the truth of every tick call it).
 */
static inline void sitl_aero_torque_trig(const struct sitl_aero_config *c, const double v_ned[3],
                                         const struct sitl_kin_trig *k, const double T[4], double tau[3])
{
  double v_b[3], R[3][3];
  sitl_kin_dcm_trig(k, R);
  sitl_aero_rotate_to_body(R, v_ned, v_b);
  sitl_aero_torque(c, v_b, T, tau);
}

/** v_body = R(eul)^T v_ned (ZYX Euler angles, rad). */
void sitl_aero_ned_to_body(const double eul[3], const double v_ned[3], double v_body[3]);


#ifdef __cplusplus
}
#endif

#endif /* SITL_AERO_H */
