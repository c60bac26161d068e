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
 * @file sitl/physics/sitl_sensors.c
 * @brief Gyro and attitude-estimate model with delay, and the fault injector.
 */

#include "sitl_sensors.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "smc_units.h"

void sitl_sensors_config_default(struct sitl_sensors_config *c)
{
  memset(c, 0, sizeof(*c));
}

void sitl_faults_default(struct sitl_faults *f)
{
  memset(f, 0, sizeof(*f));
  f->rotor = 0;
  f->rotor_eff = 0.7;
  f->lag_scale = 1.0;
}

static int bad(char *err, size_t n, const char *key, const char *rule)
{
  if (err != NULL && n > 0) {
    snprintf(err, n, "%s %s", key, rule);
  }
  return -1;
}

int sitl_sensors_config_validate(const struct sitl_sensors_config *c, char *err, size_t n)
{
  if (!isfinite(c->gyro_noise) || c->gyro_noise < 0.0) {
    return bad(err, n, "sensors.gyro_noise", "must be finite and >= 0 (deg/s)");
  }
  for (int i = 0; i < 3; i++) {
    if (!isfinite(c->gyro_bias[i])) {
      return bad(err, n, "sensors.gyro_bias", "must be finite (deg/s)");
    }
  }
  if (!isfinite(c->att_noise) || c->att_noise < 0.0) {
    return bad(err, n, "sensors.att_noise", "must be finite and >= 0 (deg)");
  }
  if (c->delay < 0 || c->delay > SITL_SENSORS_MAX_DELAY) {
    return bad(err, n, "sensors.delay", "must be in 0..64 ticks");
  }
  if (!isfinite(c->vib_amp) || c->vib_amp < 0.0) {
    return bad(err, n, "sensors.vib_amp", "must be finite and >= 0 (deg/s)");
  }
  if (!isfinite(c->vib_hz) || c->vib_hz < 0.0) {
    return bad(err, n, "sensors.vib_hz", "must be finite and >= 0 (Hz)");
  }
  if (!isfinite(c->vib_phase)) {
    return bad(err, n, "sensors.vib_phase", "must be finite (deg)");
  }
  return 0;
}

int sitl_faults_validate(const struct sitl_faults *f, char *err, size_t n)
{
  if (f->rotor < 0 || f->rotor > 4) {
    return bad(err, n, "fault.rotor", "must be 0 (none) or 1..4");
  }
  if (!isfinite(f->rotor_eff) || f->rotor_eff < 0.0 || f->rotor_eff > 1.0) {
    return bad(err, n, "fault.rotor_eff", "must be in [0, 1]");
  }
  for (int i = 0; i < 3; i++) {
    if (!isfinite(f->gyro_step[i])) {
      return bad(err, n, "fault.gyro_step", "must be finite (deg/s)");
    }
  }
  if (!isfinite(f->spike_amp)) {
    return bad(err, n, "fault.spike_amp", "must be finite (deg/s)");
  }
  const struct { const char *key; double v; } times[] = {
    { "fault.rotor_t", f->rotor_t }, { "fault.gyro_step_t", f->gyro_step_t },
    { "fault.stale_t", f->stale_t }, { "fault.spike_t", f->spike_t },
    { "fault.spike_period", f->spike_period }, { "fault.nan_t", f->nan_t },
  };
  for (size_t i = 0; i < sizeof(times) / sizeof(times[0]); i++) {
    if (!isfinite(times[i].v) || times[i].v < 0.0) {
      return bad(err, n, times[i].key, "must be finite and >= 0 (s)");
    }
  }
  if (f->stale_ticks < 0) {
    return bad(err, n, "fault.stale_ticks", "must be >= 0");
  }
  if (f->nan_ticks < 0) {
    return bad(err, n, "fault.nan_ticks", "must be >= 0");
  }
  if (!isfinite(f->lag_scale) || !(f->lag_scale > 0.0) || f->lag_scale > 100.0) {
    return bad(err, n, "fault.lag_scale", "must be in (0, 100]");
  }
  return 0;
}

bool sitl_sensors_is_ideal(const struct sitl_sensors_config *c, const struct sitl_faults *f)
{
  bool ideal = c->gyro_noise == 0.0 && c->att_noise == 0.0 && c->delay == 0 && c->vib_amp == 0.0;
  for (int i = 0; i < 3; i++) {
    ideal = ideal && c->gyro_bias[i] == 0.0 && f->gyro_step[i] == 0.0;
  }
  ideal = ideal && (f->rotor == 0 || f->rotor_eff == 1.0);
  ideal = ideal && f->stale_ticks == 0 && f->spike_amp == 0.0 && f->nan_ticks == 0;
  return ideal;
}

long sitl_time_to_tick(double t0, double dt)
{
  if (!(t0 > 0.0) || !(dt > 0.0)) {
    return 0;
  }
  return (long)ceil((t0 - 1e-9) / dt);
}

int sitl_sensors_init(struct sitl_sensors *s, const struct sitl_sensors_config *c,
                      const struct sitl_faults *f, double dt, uint64_t seed, char *err, size_t n)
{
  if (!isfinite(dt) || !(dt > 0.0)) {
    return bad(err, n, "dt", "must be finite and > 0");
  }
  if (sitl_sensors_config_validate(c, err, n) != 0 || sitl_faults_validate(f, err, n) != 0) {
    return -1;
  }
  memset(s, 0, sizeof(*s));
  s->c = *c;
  s->f = *f;
  s->dt = dt;
  s->n = 0;
  s->slot = 0;
  s->n_stale = (f->stale_ticks > 0) ? sitl_time_to_tick(f->stale_t, dt) : -1;
  s->n_nan = (f->nan_ticks > 0) ? sitl_time_to_tick(f->nan_t, dt) : -1;
  s->n_spike = (f->spike_amp != 0.0) ? sitl_time_to_tick(f->spike_t, dt) : -1;
  s->spike_every = (f->spike_period > 0.0) ? (long)floor(f->spike_period / dt + 0.5) : 0;
  if (f->spike_period > 0.0 && s->spike_every < 1) {
    s->spike_every = 1;
  }
  bool any_step = false;
  for (int i = 0; i < 3; i++) {
    any_step = any_step || f->gyro_step[i] != 0.0;
  }
  s->n_step = any_step ? sitl_time_to_tick(f->gyro_step_t, dt) : -1;
  sitl_rng_seed(&s->rng_gyro, seed, SITL_RNG_GYRO);
  sitl_rng_seed(&s->rng_att, seed, SITL_RNG_ATT);
  return 0;
}

static bool in_window(long n, long n0, int k)
{
  return n0 >= 0 && n >= n0 && n < n0 + (long)k;
}

/* Gyro vibration of tick n (SITL_MODEL.md section 4): vib_amp sin(2 pi
 * vib_hz n dt + vib_phase + k 2 pi / 3) on axis k, in double, evaluated at
 * the sample time (no state: a delay or a stale window does not shift it). */
static void sensors_add_vibration(const struct sitl_sensors *s, long n, double pqr[3])
{
  const double w = 2.0 * SMC_PI_D * s->c.vib_hz;
  const double ph0 = s->c.vib_phase * SMC_DEG2RAD_D + w * ((double)n * s->dt);
  for (int k = 0; k < 3; k++) {
    pqr[k] += s->c.vib_amp * SMC_DEG2RAD_D * sin(ph0 + (double)k * (2.0 * SMC_PI_D / 3.0));
  }
}

void sitl_sensors_sample(struct sitl_sensors *s, const double eul[3], const double pqr[3],
                         struct sitl_measurement *out)
{
  const long n = s->n;
  const int size = SITL_SENSORS_MAX_DELAY + 1;
  const int slot = s->slot; /* n % size, kept without the division */
  for (int i = 0; i < 3; i++) {
    s->buf_eul[slot][i] = eul[i];
    s->buf_pqr[slot][i] = pqr[i];
  }
  /* 1. delay: tick max(0, n - delay), still in the buffer since delay < size;
   * its slot (n - delay) % size is slot - delay, + size when negative */
  int ds = 0;
  if (n >= s->c.delay) {
    ds = slot - s->c.delay;
    if (ds < 0) {
      ds += size;
    }
  }

  struct sitl_measurement m;
  m.flags = 0u;
  /* 2. noise (drawn every tick, so the stream of a run is fixed by its seed;
   * a zero noise draws nothing: its stream feeds nothing else), bias, faults */
  for (int i = 0; i < 3; i++) {
    const double ng = (s->c.gyro_noise != 0.0) ? sitl_rng_gauss(&s->rng_gyro) : 0.0;
    const double na = (s->c.att_noise != 0.0) ? sitl_rng_gauss(&s->rng_att) : 0.0;
    m.pqr[i] = s->buf_pqr[ds][i] + (s->c.gyro_noise * ng + s->c.gyro_bias[i]) * SMC_DEG2RAD_D;
    m.eul[i] = s->buf_eul[ds][i] + s->c.att_noise * na * SMC_DEG2RAD_D;
  }
  if (s->c.vib_amp != 0.0) {
    sensors_add_vibration(s, n, m.pqr);
  }
  if (s->n_step >= 0 && n >= s->n_step) {
    for (int i = 0; i < 3; i++) {
      m.pqr[i] += s->f.gyro_step[i] * SMC_DEG2RAD_D;
    }
    m.flags |= SITL_MEAS_GYRO_STEP;
  }
  if (s->n_spike >= 0 && n >= s->n_spike &&
      (n == s->n_spike || (s->spike_every > 0 && (n - s->n_spike) % s->spike_every == 0))) {
    for (int i = 0; i < 3; i++) {
      m.pqr[i] += s->f.spike_amp * SMC_DEG2RAD_D;
    }
    m.flags |= SITL_MEAS_SPIKE;
  }
  /* 3. stale: repeat the output of the tick before the window */
  if (in_window(n, s->n_stale, s->f.stale_ticks)) {
    if (n == s->n_stale) {
      s->frozen = (n > 0) ? s->last : m;
    }
    const unsigned keep = m.flags & SITL_MEAS_GYRO_STEP;
    m = s->frozen;
    m.flags = (m.flags & ~SITL_MEAS_SPIKE) | SITL_MEAS_STALE | keep;
  }
  s->last = m;
  /* 4. NaN from the estimator: attitude only */
  if (in_window(n, s->n_nan, s->f.nan_ticks)) {
    for (int i = 0; i < 3; i++) {
      m.eul[i] = (double)NAN;
    }
    m.flags |= SITL_MEAS_NAN;
  }
  *out = m;
  s->n = n + 1;
  s->slot = (slot + 1 < size) ? slot + 1 : 0;
}

double sitl_faults_rotor_eff(const struct sitl_faults *f, double t, int i)
{
  if (f->rotor >= 1 && f->rotor <= 4 && i == f->rotor - 1 && t >= f->rotor_t - 1e-9) {
    return f->rotor_eff;
  }
  return 1.0;
}

void sitl_faults_apply_plant(const struct sitl_faults *f, double t, struct sitl_plant *pl)
{
  if (f->rotor < 1 || f->rotor > 4) {
    /* no rotor fault: every efficiency is 1 (what the loop below sets) */
    for (int i = 0; i < SITL_ROTORS; i++) {
      pl->eff[i] = 1.0;
    }
    return;
  }
  for (int i = 0; i < SITL_ROTORS; i++) {
    sitl_plant_set_efficiency(pl, i, sitl_faults_rotor_eff(f, t, i));
  }
}
