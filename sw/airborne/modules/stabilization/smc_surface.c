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
 * @file modules/stabilization/smc_surface.c
 * @brief The per-axis coefficients of the sliding surfaces and switching
 *        terms (CONTROL_SPEC 4.1-4.3), derived once from validated gains.
 */

#include "smc_surface.h"

#include <math.h>

SMC_COLD void smc_axis_coeffs_from_gains(const struct smc_axis_gains *g, struct smc_axis_coeffs *c)
{
  c->xi = g->xi;
  c->mu = g->mu;
  c->lambda = g->lambda;
  c->r = (float)g->beta / (float)g->alpha;
  c->two_minus_r = 2.0f - c->r;
  /* k = alpha / (xi beta) = 1 / (xi r) */
  c->k = (float)g->alpha / (g->xi * (float)g->beta);
  smc_pow_k_init(&c->pow_r, g->beta, g->alpha);
  /* 2 alpha - beta > 0 (alpha < beta < 2 alpha), in 64 bits for a huge alpha */
  smc_pow_k_init(&c->pow_2r, (int32_t)(2 * (int64_t)g->alpha - g->beta), g->alpha);
}
