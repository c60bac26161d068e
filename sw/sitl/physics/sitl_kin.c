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
 * @file sitl/physics/sitl_kin.c
 * @brief The kinematics of sitl_kin.h that are not inline: the rate maps and the rotation of an attitude.
 */

#include "sitl_kin.h"

#include <stddef.h>

void sitl_kin_euler_rates(const double eul[3], const double pqr[3], double xd[3])
{
  struct sitl_kin_trig k;
  sitl_kin_trig_of(eul, &k);
  sitl_kin_euler_rates_trig(&k, pqr, xd);
}

void sitl_kin_body_rates(const double eul[3], const double xd[3], double pqr[3])
{
  struct sitl_kin_trig k;
  sitl_kin_trig_of(eul, &k);
  sitl_kin_body_rates_trig(&k, xd, pqr);
}

void sitl_kin_dcm(const double eul[3], double R[3][3])
{
  struct sitl_kin_trig k;
  sitl_kin_trig_of(eul, &k);
  sitl_kin_dcm_trig(&k, R);
}

void sitl_kin_quat_of_euler(const double eul[3], double q[4])
{
  const double sf = sin(0.5 * eul[0]), cf = cos(0.5 * eul[0]);
  const double st = sin(0.5 * eul[1]), ct = cos(0.5 * eul[1]);
  const double ss = sin(0.5 * eul[2]), cs = cos(0.5 * eul[2]);
  q[0] = cf * ct * cs + sf * st * ss;
  q[1] = sf * ct * cs - cf * st * ss;
  q[2] = cf * st * cs + sf * ct * ss;
  q[3] = cf * ct * ss - sf * st * cs;
}

/* a + 2 pi n nearest ref (a itself when already within pi of it). */
static double angle_near(double a, double ref)
{
  const double two_pi = 6.283185307179586476925;
  if (!(fabs(a - ref) <= 0.5 * two_pi) && isfinite(ref)) {
    a += two_pi * nearbyint((ref - a) / two_pi);
  }
  return a;
}

void sitl_kin_euler_of_quat(const double q[4], const double ref[3], double eul[3], struct sitl_kin_trig *k)
{
  double R[3][3];
  sitl_kin_quat_dcm(q, R);
  const double st = -R[2][0];
  const double nf = sqrt(R[2][1] * R[2][1] + R[2][2] * R[2][2]);
  const double ns = sqrt(R[0][0] * R[0][0] + R[1][0] * R[1][0]);
  eul[0] = atan2(R[2][1], R[2][2]);
  eul[1] = atan2(st, nf); /* not asin(st): accurate near +-pi/2 too */
  eul[2] = atan2(R[1][0], R[0][0]);
  if (ref != NULL) {
    eul[0] = angle_near(eul[0], ref[0]);
    eul[2] = angle_near(eul[2], ref[2]);
  }
  if (nf > 0.0 && ns > 0.0) {
    k->sf = R[2][1] / nf;
    k->cf = R[2][2] / nf;
    k->st = st;
    k->ct = nf;
    k->ss = R[1][0] / ns;
    k->cs = R[0][0] / ns;
  } else {
    sitl_kin_trig_of(eul, k);
  }
}
