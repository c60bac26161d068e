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
 * @file modules/stabilization/smc_math.c
 * @brief Float helpers of the sliding-mode core (CONTROL_SPEC section 1).
 */

#include "smc_math.h"

#include <math.h>

float smc_signf(float z)
{
  return (z > 0.0f) ? 1.0f : ((z < 0.0f) ? -1.0f : 0.0f);
}

SMC_COLD float smc_wrap_pi_slow(float a)
{
  /* remainderf gives [-pi, pi] in one bounded step; move -pi to +pi so the
   * range is (-pi, pi] as the spec asks for the yaw error. */
  float w = remainderf(a, 2.0f * SMC_PI);
  if (w <= -SMC_PI) {
    w += 2.0f * SMC_PI;
  }
  if (w > SMC_PI) {
    w = SMC_PI;
  }
  return w;
}

