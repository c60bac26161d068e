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
 * @file modules/stabilization/smc_slope.c
 * @brief SVNTSMC slope function (CONTROL_SPEC 4.3, paper Eqs. 31-32).
 */

#include "smc_slope.h"
#include "smc_math.h"

#include <math.h>
#include <stdint.h>

float smc_slope_f0_sig(float e0, float sig_r, float xi, float f_min, float f_max)
{
  /* Rows of the spec 4.3 table, tried top-down. */
  if (e0 == 0.0f) {
    return 1.0f; /* already on the ordinary NTSMC surface */
  }
  /* Eq. 31: f0 puts the state on the surface e + f0 xi sig(edot)^r = 0.
   * Singular at edot = 0 (a step from rest): the quotient is +-inf. */
  const float f0_raw = -e0 / (xi * sig_r);
  if (!isfinite(f0_raw)) {
    return f_max;
  }
  if (f0_raw <= 0.0f) {
    return 1.0f; /* error growing: no slope variation this arming */
  }
  return smc_clampf(f0_raw, f_min, f_max);
}

void smc_slope_arm(struct smc_slope *s, float f0)
{
  s->f0 = f0;
  s->ticks = 0u;
}



