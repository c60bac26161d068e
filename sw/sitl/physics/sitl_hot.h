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
 * @file sitl/physics/sitl_hot.h
 * @brief SITL_HOT: the simulator's hottest functions built twice on x86-64
 *        GCC, for AVX and for the baseline, the one to run chosen at load
 *        time (GCC's target_clones, glibc's ifunc).
 *
 * AVX's three-operand (VEX) encodings of the same scalar and SSE2 double
 * operations spare the register copies of the two-operand forms (about
 * 10 % of a tick's instructions, docs/SCALING.md section 1). AVX has no
 * fused multiply-add (that is FMA, not enabled here, and the physics is
 * built with -ffp-contract=off anyway), so both clones round every
 * operation alike: the same bits on every host, with or without AVX.
 */

#ifndef SITL_HOT_H
#define SITL_HOT_H

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define SITL_HOT __attribute__((target_clones("avx", "default")))
#else
#define SITL_HOT
#endif

#endif /* SITL_HOT_H */
