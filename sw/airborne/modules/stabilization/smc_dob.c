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
 * @file modules/stabilization/smc_dob.c
 * @brief Per-axis nonlinear disturbance observer (see smc_dob.h,
 *        docs/CONTROL.md "Disturbance-observer laws").
 */

#include "smc_dob.h"

#include <math.h>

SMC_COLD void smc_dob_coeffs_from_gains(const struct smc_axis_gains *g, float dt, struct smc_dob_coeffs *c)
{
  c->L = g->dob_L;
  c->Ldt = g->dob_L * dt;
  c->beta = dt / (g->dob_tau + dt); /* tau = 0: 1, no filter */
  c->dmax = g->dob_max;
}

SMC_COLD void smc_dob_anchor(const struct smc_dob_coeffs *c, struct smc_dob *d, float est, float xdot)
{
  const float e = smc_clampf(est, -c->dmax, c->dmax);
  d->raw = e;
  d->est = e;
  d->z = e - c->L * xdot;
}

float smc_dob_fade(const struct smc_dob_coeffs *c, struct smc_dob *d)
{
  d->est -= c->beta * d->est;
  d->est = smc_clampf(d->est, -c->dmax, c->dmax); /* dob_max may have been lowered since */
  if (fabsf(d->est) < SMC_DOB_FLUSH) {
    d->est = 0.0f;
  }
  d->raw = d->est;
  return d->est;
}
