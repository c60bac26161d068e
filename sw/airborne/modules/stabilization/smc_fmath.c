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
 * @file modules/stabilization/smc_fmath.c
 * @brief Float-only tanh, sine/cosine and fixed-exponent power kernels
 *        (smc_fmath.h). Polynomials: near-minimax (Lawson-weighted least
 *        squares, relative error), coefficients rounded to float; their own
 *        approximation error is given at each; the bounds of smc_fmath.h are
 *        measured exhaustively (bench/smc_fmath_check).
 */

#include "smc_fmath.h"


void smc_pow_k_init(struct smc_fixed_pow *k, int32_t num, int32_t den)
{
  k->r = (float)num / (float)den;
  k->r_hi = smc_u2f(smc_f2u(k->r) & 0xFFFFF000u); /* e r_hi exact for |e| < 2^11 */
  k->r_lo = k->r - k->r_hi;
}

