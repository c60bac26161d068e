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
 * @file sitl/physics/sitl_kin.h
 * @brief Exact ZYX Euler kinematics of the simulated plant (double precision):
 *        the sin/cos of a state's angles, their stage-to-stage advance, Euler
 *        rates <-> body rates and the body -> NED rotation (CONTROL_SPEC section 1).
 *
 * Its own unit below the plant and the aerodynamic torque, which both use it
 * (docs/SITL_MODEL.md section 1); the small pieces a derivative evaluation
 * calls at every RK4 stage are inline. The stage-to-stage advance of the
 * sines and cosines, sitl_kin_trig_advance(), is the plant integrator's
 * (sitl_plant.h), next to the stages that call it (PAPER); the attitude
 * quaternion of the FULL plant's integrator and its Euler angles are here.
 */

#ifndef SITL_KIN_H
#define SITL_KIN_H

#ifdef __cplusplus
extern "C" {
#endif

#include <math.h>

/**
 * sin and cos of the three Euler angles of a state, shared by the
 * kinematics, gravity and the aerodynamic disturbance of a derivative
 * evaluation. For PAPER sitl_plant_tick() calls libm for them once a tick
 * and then advances them stage by stage (sitl_kin_trig_advance(),
 * sitl_plant.h); FULL takes them from its quaternion once a tick.
 */
struct sitl_kin_trig {
  double sf, cf; ///< sin(phi), cos(phi)
  double st, ct; ///< sin(theta), cos(theta)
  double ss, cs; ///< sin(psi), cos(psi)
};

/** sin/cos of eul[0], eul[1], eul[2] (libm; inline: the plant calls it once a tick). */
static inline void sitl_kin_trig_of(const double eul[3], struct sitl_kin_trig *k)
{
  k->sf = sin(eul[0]);
  k->cf = cos(eul[0]);
  k->st = sin(eul[1]);
  k->ct = cos(eul[1]);
  k->ss = sin(eul[2]);
  k->cs = cos(eul[2]);
}

/** Exact kinematics (CONTROL_SPEC section 1): Euler rates from body rates. */
void sitl_kin_euler_rates(const double eul[3], const double pqr[3], double eul_rates[3]);

/** Exact kinematics: body rates omega = M(x) xdot (paper Eq. 1). */
void sitl_kin_body_rates(const double eul[3], const double eul_rates[3], double pqr[3]);

/** Rotation matrix body -> NED of ZYX Euler angles, row-major R[3][3] (v_ned = R v_body). */
void sitl_kin_dcm(const double eul[3], double R[3][3]);

/** sitl_kin_dcm() from the sin/cos k of the three angles (inline: the aerodynamic
 *  torque of every RK4 stage calls it). */
static inline void sitl_kin_dcm_trig(const struct sitl_kin_trig *k, double R[3][3])
{
  const double sf = k->sf, cf = k->cf, st = k->st, ct = k->ct;
  const double ss = k->ss, cs = k->cs;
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

/* Euler rates from body rates, given sin/cos of phi and theta
 * (tan(theta) = sin(theta) / cos(theta): no third transcendental). */
static inline void sitl_kin_euler_rates_trig(const struct sitl_kin_trig *k, const double pqr[3], double xd[3])
{
  const double a = pqr[1] * k->sf + pqr[2] * k->cf;
  xd[0] = pqr[0] + a * (k->st / k->ct);
  xd[1] = pqr[1] * k->cf - pqr[2] * k->sf;
  xd[2] = a / k->ct;
}

/* omega = M(x) xdot, the inverse of the map above:
 * p = phidot - psidot sin(theta)
 * q = thetadot cos(phi) + psidot sin(phi) cos(theta)
 * r = -thetadot sin(phi) + psidot cos(phi) cos(theta) */
static inline void sitl_kin_body_rates_trig(const struct sitl_kin_trig *k, const double xd[3], double pqr[3])
{
  pqr[0] = xd[0] - xd[2] * k->st;
  pqr[1] = xd[1] * k->cf + xd[2] * k->sf * k->ct;
  pqr[2] = -xd[1] * k->sf + xd[2] * k->cf * k->ct;
}

/*
 * ---- Attitude quaternion (the FULL plant's integrator, docs/SITL_MODEL.md section 1) ----
 * q = (w, x, y, z), Hamilton convention, rotating body to NED
 * (v_ned = q v_body q*), the rotation of the ZYX Euler angles:
 * q = qz(psi) qy(theta) qx(phi), R(q) = sitl_kin_dcm() of the same angles.
 */

/** Unit quaternion of ZYX Euler angles (libm sin/cos of the half angles). */
void sitl_kin_quat_of_euler(const double eul[3], double q[4]);

/**
 * Body -> NED rotation of a quaternion, row-major (v_ned = R v_body), by
 * the unit-quaternion formula R = I + 2 w [v]x + 2 [v]x^2 (v = (x, y, z)):
 * the rotation of q for |q| = 1 (the plant keeps |q| = 1 to round-off).
 */
static inline void sitl_kin_quat_dcm(const double q[4], double R[3][3])
{
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double x2 = x + x, y2 = y + y, z2 = z + z;
  R[0][0] = 1.0 - (y * y2 + z * z2);
  R[0][1] = x * y2 - w * z2;
  R[0][2] = x * z2 + w * y2;
  R[1][0] = x * y2 + w * z2;
  R[1][1] = 1.0 - (x * x2 + z * z2);
  R[1][2] = y * z2 - w * x2;
  R[2][0] = x * z2 - w * y2;
  R[2][1] = y * z2 + w * x2;
  R[2][2] = 1.0 - (x * x2 + y * y2);
}

/** Quaternion rate qdot = 1/2 q (x) (0, pqr) for body rates pqr, rad/s. */
static inline void sitl_kin_quat_rate(const double q[4], const double pqr[3], double qd[4])
{
  const double hp = 0.5 * pqr[0], hq = 0.5 * pqr[1], hr = 0.5 * pqr[2];
  qd[0] = -(q[1] * hp + q[2] * hq + q[3] * hr);
  qd[1] = q[0] * hp + q[2] * hr - q[3] * hq;
  qd[2] = q[0] * hq + q[3] * hp - q[1] * hr;
  qd[3] = q[0] * hr + q[1] * hq - q[2] * hp;
}

/**
 * ZYX Euler angles of a unit quaternion and their sines and cosines:
 * theta = atan2(-R20, sqrt(R21^2 + R22^2)) in [-pi/2, pi/2], phi = atan2(R21, R22) and
 * psi = atan2(R10, R00) each taken within pi of ref[] (so an angle that
 * integrates past +-pi stays continuous, as the Euler state did), and k
 * from R itself (sin(phi) = R21 / sqrt(R21^2 + R22^2), ...: within an ulp
 * or two of libm's sin/cos of the returned angles; libm at theta = +-pi/2).
 * ref may be NULL (angles in (-pi, pi]).
 */
void sitl_kin_euler_of_quat(const double q[4], const double ref[3], double eul[3], struct sitl_kin_trig *k);

#ifdef __cplusplus
}
#endif

#endif /* SITL_KIN_H */
