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
 * @file sitl/physics/sitl_rng.h
 * @brief Seeded, platform-independent random numbers for the SITL.
 *
 * xoshiro256** (Blackman and Vigna, 2018) seeded through splitmix64, with
 * independent streams derived from one run seed: each random source
 * (turbulence u, v, w, gyro noise, attitude noise, ...) owns a stream, so
 * switching one source on or off never changes another one's sequence.
 * The integer sequence is identical on every platform (pure 64-bit integer
 * arithmetic). Gaussians use the Marsaglia polar method (only log and sqrt:
 * sqrt is exactly rounded by IEEE 754, log is the C library's; with the
 * same libm the doubles are bit-identical).
 */

#ifndef SITL_RNG_H
#define SITL_RNG_H

#ifdef __cplusplus
extern "C" {
#endif

#include <math.h>
#include <stdbool.h>
#include <stdint.h>

/** Stream numbers of the random sources (never renumber: logs depend on them). */
enum sitl_rng_stream {
  SITL_RNG_TURB_U = 1,   ///< Dryden longitudinal turbulence
  SITL_RNG_TURB_V = 2,   ///< Dryden lateral turbulence
  SITL_RNG_TURB_W = 3,   ///< Dryden vertical turbulence
  SITL_RNG_GYRO = 4,     ///< gyro white noise
  SITL_RNG_ATT = 5,      ///< attitude-estimate noise
  SITL_RNG_USER = 16     ///< first stream free for other users (Monte Carlo draws, ...)
};

/** Generator state (xoshiro256**) plus the spare polar-method gaussian. */
struct sitl_rng {
  uint64_t s[4];     ///< xoshiro256** state, never all zero
  double spare;      ///< second gaussian of the last polar pair
  bool has_spare;    ///< spare holds the second normal of the last pair
};

/**
 * Seed one stream: state = splitmix64 sequence started at
 * seed ^ (stream * 0x9E3779B97F4A7C15). Distinct (seed, stream) pairs give
 * unrelated sequences.
 */
void sitl_rng_seed(struct sitl_rng *r, uint64_t seed, uint64_t stream);

/* Inline (as the three below): the turbulence draws five gaussians every
 * RK4 substep, the sensors two a tick. */
static inline uint64_t sitl_rng_rotl(uint64_t x, int k)
{
  return (x << k) | (x >> (64 - k));
}

/** Next 64-bit output of xoshiro256**. */
static inline uint64_t sitl_rng_next(struct sitl_rng *r)
{
  uint64_t *s = r->s;
  const uint64_t result = sitl_rng_rotl(s[1] * 5u, 7) * 9u;
  const uint64_t t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = sitl_rng_rotl(s[3], 45);
  return result;
}

/** Uniform double in [0, 1) with 53 random bits. */
static inline double sitl_rng_uniform(struct sitl_rng *r)
{
  return (double)(sitl_rng_next(r) >> 11) * 0x1.0p-53;
}

/** Standard normal N(0, 1) (Marsaglia polar method). */
static inline double sitl_rng_gauss(struct sitl_rng *r)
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

#ifdef __cplusplus
}
#endif

#endif /* SITL_RNG_H */
