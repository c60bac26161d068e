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
 * @file sitl/physics/sitl_rng.c
 * @brief xoshiro256** + splitmix64 seeding + Marsaglia polar gaussians.
 */

#include "sitl_rng.h"

#include <math.h>

/** splitmix64 step (Vigna): used only to expand a seed into a state. */
static uint64_t splitmix64(uint64_t *x)
{
  uint64_t z = (*x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

void sitl_rng_seed(struct sitl_rng *r, uint64_t seed, uint64_t stream)
{
  /* Mix the stream number in with a different odd constant, then run it
   * through splitmix64 once more so that neighbouring seeds and streams
   * land far apart in the state space. */
  uint64_t x = seed ^ (stream * 0xD1B54A32D192ED03ull);
  (void)splitmix64(&x);
  for (int i = 0; i < 4; i++) {
    r->s[i] = splitmix64(&x);
  }
  if ((r->s[0] | r->s[1] | r->s[2] | r->s[3]) == 0u) {
    r->s[0] = 1u; /* the all-zero state is the one fixed point */
  }
  r->spare = 0.0;
  r->has_spare = false;
}
