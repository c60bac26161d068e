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
