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

#include <math.h>
#include <stdio.h>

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

/** lo + (hi - lo) U[0, 1). */
static double mc_range(uint64_t *s, double lo, double hi)
{
  return lo + (hi - lo) * mc_unit(s);
}

int mc_draws_faults(const struct sitl_mc_config *mc)
{
  return mc->rotor_loss_max > 0.0 || mc->lag_scale_min != 1.0 || mc->lag_scale_max != 1.0 ||
         mc->gyro_bias > 0.0 || mc->vib_amp_max > 0.0 || mc->delay_max > 0.0;
}

int mc_check_fault_ranges(const struct sitl_scenario *sc, const struct sitl_sources *src, char *err,
                          size_t errlen)
{
  const struct sitl_mc_config *mc = &sc->mc;
  const struct { const char *lo_key, *hi_key; double lo, hi; } r[] = {
    { "mc.rotor_loss_min", "mc.rotor_loss_max", mc->rotor_loss_min, mc->rotor_loss_max },
    { "mc.rotor_t_min", "mc.rotor_t_max", mc->rotor_t_min, mc->rotor_t_max },
    { "mc.lag_scale_min", "mc.lag_scale_max", mc->lag_scale_min, mc->lag_scale_max },
    { "mc.vib_amp_min", "mc.vib_amp_max", mc->vib_amp_min, mc->vib_amp_max },
    { "mc.vib_hz_min", "mc.vib_hz_max", mc->vib_hz_min, mc->vib_hz_max },
    { "mc.delay_min", "mc.delay_max", mc->delay_min, mc->delay_max },
  };
  char a[256], b[256];
  for (size_t k = 0; k < sizeof r / sizeof r[0]; k++) {
    const int bad_delay = (k == 5) && (r[k].lo != floor(r[k].lo) || r[k].hi != floor(r[k].hi));
    if (r[k].lo > r[k].hi || bad_delay) {
      sitl_scenario_describe(sc, src, r[k].lo_key, a, sizeof a);
      sitl_scenario_describe(sc, src, r[k].hi_key, b, sizeof b);
      snprintf(err, errlen, "%s, %s: %s", a, b,
               bad_delay ? "delays are whole ticks" : "a draw range needs min <= max");
      return 1;
    }
  }
  return 0;
}

/*
 * The faults of run i (issue 23), from their own stream so that the plant
 * and environment draws of a campaign without fault keys stay what they
 * were. Always the same draws in the same order, whichever keys are on, so
 * turning one fault on does not move another's draw. A fault whose keys are
 * off keeps the scenario's value.
 */
static void mc_make_fault_draw(const struct sitl_scenario *base, uint64_t S, long i, struct mc_draw *d)
{
  uint64_t s = S ^ (0x8CB92BA72F3D8DD7ull * (uint64_t)(i + 1)) ^ 0x5FA1u;
  (void)splitmix64(&s);
  const struct sitl_mc_config *mc = &base->mc;
  const int rotor = 1 + (int)(mc_unit(&s) * 4.0);
  const double loss = mc_range(&s, mc->rotor_loss_min, mc->rotor_loss_max);
  const double onset = mc_range(&s, mc->rotor_t_min, mc->rotor_t_max);
  const double lag = mc_range(&s, mc->lag_scale_min, mc->lag_scale_max);
  double bias[3];
  for (int k = 0; k < 3; k++) {
    bias[k] = mc->gyro_bias * (2.0 * mc_unit(&s) - 1.0);
  }
  const double amp = mc_range(&s, mc->vib_amp_min, mc->vib_amp_max);
  const double hz = mc_range(&s, mc->vib_hz_min, mc->vib_hz_max);
  const double phase = 360.0 * mc_unit(&s);
  const double delay = floor(mc->delay_min + (mc->delay_max - mc->delay_min + 1.0) * mc_unit(&s));
  const int rotor_on = mc->rotor_loss_max > 0.0;
  d->rotor = rotor_on ? (rotor > 4 ? 4 : rotor) : base->fault.rotor;
  d->rotor_eff = rotor_on ? 1.0 - loss : base->fault.rotor_eff;
  d->rotor_t = rotor_on ? onset : base->fault.rotor_t;
  d->lag_scale = (mc->lag_scale_min != 1.0 || mc->lag_scale_max != 1.0) ? lag : base->fault.lag_scale;
  for (int k = 0; k < 3; k++) {
    d->gyro_bias[k] = base->sensors.gyro_bias[k] + bias[k];
  }
  const int vib_on = mc->vib_amp_max > 0.0;
  d->vib_amp = vib_on ? amp : base->sensors.vib_amp;
  d->vib_hz = vib_on ? hz : base->sensors.vib_hz;
  d->vib_phase = vib_on ? phase : base->sensors.vib_phase;
  d->delay = (mc->delay_max > 0.0) ? (int)(delay > mc->delay_max ? mc->delay_max : delay) : base->sensors.delay;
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
  d->fault_cols = mc_draws_faults(mc);
  if (d->fault_cols) {
    mc_make_fault_draw(base, S, i, d);
  }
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
  if (d->fault_cols) {
    sc->fault.rotor = d->rotor;
    sc->fault.rotor_eff = d->rotor_eff;
    sc->fault.rotor_t = d->rotor_t;
    sc->fault.lag_scale = d->lag_scale;
    for (int k = 0; k < 3; k++) {
      sc->sensors.gyro_bias[k] = d->gyro_bias[k];
    }
    sc->sensors.vib_amp = d->vib_amp;
    sc->sensors.vib_hz = d->vib_hz;
    sc->sensors.vib_phase = d->vib_phase;
    sc->sensors.delay = d->delay;
  }
}
