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
 * @file sw/sitl/mc/mc_draw.c
 * @brief The random variant of run i (docs/ROBUSTNESS.md): it depends only
 *        on the campaign seed S, the run index and the [mc] spreads, so
 *        every law, thread count and shard sees the same draw.
 */

#include "mc.h"

static uint64_t splitmix64(uint64_t *s)
{
  uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/** Uniform in [0, 1) with 53 random bits. */
static double mc_unit(uint64_t *s)
{
  return (double)(splitmix64(s) >> 11) * (1.0 / 9007199254740992.0);
}

/** nominal x U[1 - spread, 1 + spread]. */
static double mc_rel(uint64_t *s, double nominal, double spread)
{
  return nominal * (1.0 + spread * (2.0 * mc_unit(s) - 1.0));
}

/**
 * Each parameter consumes one number of the stream in a fixed order, also
 * when its spread is 0, so that changing one spread does not reshuffle the
 * others.
 */
void mc_make_draw(const struct sitl_scenario *base, uint64_t S, long i, struct mc_draw *d)
{
  uint64_t s = S ^ (0xD1B54A32D192ED03ull * (uint64_t)(i + 1));
  (void)splitmix64(&s); /* decorrelate neighbouring seeds */
  const struct sitl_mc_config *mc = &base->mc;
  const struct sitl_plant_config *p = &base->plant;
  d->seed = splitmix64(&s) >> 1; /* keep it positive as a signed 64-bit key value */
  d->Jxx = mc_rel(&s, p->Jxx, mc->J_spread);
  d->Jyy = mc_rel(&s, p->Jyy, mc->J_spread);
  d->Jzz = mc_rel(&s, p->Jzz, mc->J_spread);
  d->c = mc_rel(&s, p->c, mc->c_spread);
  d->kT = mc_rel(&s, p->kT, mc->kT_spread);
  d->kM = mc_rel(&s, p->kM, mc->kM_spread);
  d->motor_tau = mc_rel(&s, p->motor_tau, mc->tau_spread);
  const double uw = mc_unit(&s);
  if (mc->wind_max > 0.0) {
    const double lo = (mc->wind_min < mc->wind_max) ? mc->wind_min : mc->wind_max;
    d->wind_speed = lo + (mc->wind_max - lo) * uw;
  } else {
    d->wind_speed = base->wind.speed;
  }
  /* The gust keeps its ratio to the mean wind of the scenario. */
  d->gust_amp = (base->wind.speed > 0.0) ? base->wind.gust_amp * d->wind_speed / base->wind.speed
                                         : base->wind.gust_amp;
  const double un = mc_unit(&s);
  d->noise_scale = (mc->sensor_noise > 0.0) ? mc->sensor_noise * un : 1.0;
}

/** The scenario of run i: the nominal one with the drawn plant and environment. */
void mc_apply_draw(const struct sitl_scenario *base, const struct mc_draw *d, struct sitl_scenario *sc)
{
  *sc = *base; /* base is resolved: ctrl.* keeps the nominal model */
  sc->run.seed = d->seed;
  sc->plant.Jxx = d->Jxx;
  sc->plant.Jyy = d->Jyy;
  sc->plant.Jzz = d->Jzz;
  sc->plant.c = d->c;
  sc->plant.kT = d->kT;
  sc->plant.kM = d->kM;
  sc->plant.motor_tau = d->motor_tau;
  sc->wind.speed = d->wind_speed;
  sc->wind.gust_amp = d->gust_amp;
  sc->sensors.gyro_noise *= d->noise_scale;
  sc->sensors.att_noise *= d->noise_scale;
}
