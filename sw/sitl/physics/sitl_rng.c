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

static uint64_t rotl(uint64_t x, int k)
{
  return (x << k) | (x >> (64 - k));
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

uint64_t sitl_rng_next(struct sitl_rng *r)
{
  uint64_t *s = r->s;
  const uint64_t result = rotl(s[1] * 5u, 7) * 9u;
  const uint64_t t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 45);
  return result;
}

double sitl_rng_uniform(struct sitl_rng *r)
{
  return (double)(sitl_rng_next(r) >> 11) * 0x1.0p-53;
}

double sitl_rng_gauss(struct sitl_rng *r)
{
  if (r->has_spare) {
    r->has_spare = false;
    return r->spare;
  }
  double u, v, s;
  do {
    u = 2.0 * sitl_rng_uniform(r) - 1.0;
    v = 2.0 * sitl_rng_uniform(r) - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double k = sqrt(-2.0 * log(s) / s);
  r->spare = v * k;
  r->has_spare = true;
  return u * k;
}
