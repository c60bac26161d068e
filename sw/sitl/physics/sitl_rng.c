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
 * @brief xoshiro256** + splitmix64 seeding + the ziggurat's slow path.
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
}

/* u in (0, 1] from the top 53 bits of a draw, for log() */
static double uniform_open0(uint64_t b)
{
  return (double)((b >> 11) + 1u) * 0x1.0p-53;
}

double sitl_rng_gauss_slow(struct sitl_rng *r, uint64_t b)
{
  for (;;) {
    const unsigned i = (unsigned)(b & (SITL_ZIG_N - 1u));
    const bool neg = (b & 0x100u) != 0u;
    const double x = (double)(b >> 11) * 0x1.0p-53 * sitl_zig_x[i];
    if (x < sitl_zig_x[i + 1u]) {
      return neg ? -x : x;
    }
    if (i == 0u) {
      /* the tail x > r (Marsaglia 1964): r + e1 / r, e1, e2 exponential,
       * accepted when 2 e2 >= (e1 / r)^2; the density of r + t is then
       * proportional to exp(-(r + t)^2 / 2) */
      double t, e2;
      do {
        t = -log(uniform_open0(sitl_rng_next(r))) / sitl_zig_r;
        e2 = -log(uniform_open0(sitl_rng_next(r)));
      } while (e2 + e2 < t * t);
      return neg ? -(sitl_zig_r + t) : sitl_zig_r + t;
    }
    /* the wedge: (x, y) uniform over the strip's rectangle, y between
     * f(x[i]) and f(x[i + 1]); kept when y is under the density */
    const double y = sitl_zig_f[i] + sitl_rng_uniform(r) * (sitl_zig_f[i + 1u] - sitl_zig_f[i]);
    if (y < exp(-0.5 * x * x)) {
      return neg ? -x : x;
    }
    b = sitl_rng_next(r);
  }
}
