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
 * @file modules/stabilization/smc_ident.c
 * @brief Identification manoeuvre: bounded PRBS torque per axis (smc_ident.h).
 */

#include "smc_ident.h"

#include <math.h>
#include <stddef.h>

#include "smc_units.h"

/** Seed of the LFSR at every axis (any non-zero 7-bit value). */
#define SMC_IDENT_SEED 0x7Fu

static int in_range(float x, float lo, float hi)
{
  return isfinite(x) && x >= lo && x <= hi;
}

static int config_ok(const struct smc_ident_config *c)
{
  for (int i = 0; i < 3; i++) {
    if (!in_range(c->amp[i], 0.0f, 1.0f)) {
      return 0;
    }
  }
  return c->bit_ticks >= 1u && c->bit_ticks <= 1000u && c->n_bits >= 1u &&
         c->n_bits <= 4u * SMC_IDENT_PRBS_PERIOD && c->rest_ticks <= 10000u &&
         in_range(c->angle_max, 1e-6f, 1.2f) && in_range(c->rate_max, 1e-6f, 20.0f);
}

int smc_ident_init(struct smc_ident *s, const struct smc_ident_config *cfg)
{
  const int ok = (cfg != NULL) && config_ok(cfg);
  s->cfg = ok ? *cfg : (struct smc_ident_config){{0.0f, 0.0f, 0.0f}, 1u, 1u, 0u, 0.1f, 1.0f};
  smc_ident_stop(s);
  return ok ? 0 : -1;
}

/* The first axis from a with an amplitude, or -1. */
static int8_t next_axis(const struct smc_ident *s, int a)
{
  for (; a < 3; a++) {
    if (s->cfg.amp[a] > 0.0f) {
      return (int8_t)a;
    }
  }
  return -1;
}

void smc_ident_start(struct smc_ident *s, float psi)
{
  smc_ident_stop(s);
  const int8_t a = next_axis(s, 0);
  if (a < 0 || !isfinite(psi)) {
    return;
  }
  s->phase = SMC_IDENT_RUNNING;
  s->axis = a;
  s->resting = 1u;
  s->psi0 = psi;
}

void smc_ident_stop(struct smc_ident *s)
{
  s->phase = SMC_IDENT_IDLE;
  s->abort = SMC_IDENT_ABORT_NONE;
  s->axis = -1;
  s->lfsr = SMC_IDENT_SEED;
  s->bit = 0u;
  s->tick = 0u;
  s->resting = 0u;
  s->psi0 = 0.0f;
  s->exc[0] = s->exc[1] = s->exc[2] = 0.0f;
}

/* Abort reason for this measurement, or NONE. */
static uint8_t check_bounds(const struct smc_ident *s, const float att[3], const float rates[3])
{
  for (int i = 0; i < 3; i++) {
    if (!isfinite(att[i]) || !isfinite(rates[i])) {
      return SMC_IDENT_ABORT_INPUT;
    }
  }
  const float a = s->cfg.angle_max;
  float dpsi = att[2] - s->psi0; /* wrapped to [-pi, pi]: psi itself wraps at +-pi */
  if (dpsi > SMC_PI) {
    dpsi -= 2.0f * SMC_PI;
  } else if (dpsi < -SMC_PI) {
    dpsi += 2.0f * SMC_PI;
  }
  if (fabsf(att[0]) > a || fabsf(att[1]) > a || fabsf(dpsi) > a) {
    return SMC_IDENT_ABORT_ANGLE;
  }
  for (int i = 0; i < 3; i++) {
    if (fabsf(rates[i]) > s->cfg.rate_max) {
      return SMC_IDENT_ABORT_RATE;
    }
  }
  return SMC_IDENT_ABORT_NONE;
}

/* Advance the 7-bit Fibonacci LFSR, taps 7 and 6 (maximal length 127). */
static uint8_t lfsr_next(uint8_t x)
{
  const uint8_t fb = (uint8_t)(((x >> 6) ^ (x >> 5)) & 1u);
  return (uint8_t)(((x << 1) | fb) & 0x7Fu);
}

/* Advance the sequence by one tick (after this tick's output was taken). */
static void advance(struct smc_ident *s)
{
  s->tick++;
  if (s->resting) {
    if (s->tick >= s->cfg.rest_ticks) {
      s->tick = 0u;
      s->resting = 0u;
      if (s->axis < 0) {
        s->phase = SMC_IDENT_DONE;
      }
    }
    return;
  }
  if (s->tick < s->cfg.bit_ticks) {
    return;
  }
  s->tick = 0u;
  s->lfsr = lfsr_next(s->lfsr);
  if (++s->bit >= s->cfg.n_bits) {
    s->bit = 0u;
    s->lfsr = SMC_IDENT_SEED;
    s->axis = next_axis(s, s->axis + 1);
    s->resting = 1u;
    if (s->axis < 0 && s->cfg.rest_ticks == 0u) {
      s->phase = SMC_IDENT_DONE;
    }
  }
}

uint8_t smc_ident_step(struct smc_ident *s, const float att[3], const float rates[3], float exc[3])
{
  s->exc[0] = s->exc[1] = s->exc[2] = 0.0f;
  if (s->phase == SMC_IDENT_RUNNING) {
    const uint8_t why = check_bounds(s, att, rates);
    if (why != SMC_IDENT_ABORT_NONE) {
      s->phase = SMC_IDENT_ABORTED;
      s->abort = why;
    } else if (s->resting && s->tick >= s->cfg.rest_ticks) {
      advance(s); /* rest_ticks = 0: no rest, straight to the bits */
    }
  }
  if (s->phase == SMC_IDENT_RUNNING && !s->resting && s->axis >= 0) {
    const float a = s->cfg.amp[s->axis];
    s->exc[s->axis] = (s->lfsr & 1u) ? a : -a;
  }
  if (s->phase == SMC_IDENT_RUNNING) {
    advance(s);
  }
  exc[0] = s->exc[0];
  exc[1] = s->exc[1];
  exc[2] = s->exc[2];
  return s->phase;
}

uint32_t smc_ident_total_ticks(const struct smc_ident_config *c)
{
  uint32_t n = 0u;
  uint32_t axes = 0u;
  for (int i = 0; i < 3; i++) {
    axes += (c->amp[i] > 0.0f) ? 1u : 0u;
  }
  if (axes > 0u) {
    n = axes * ((uint32_t)c->rest_ticks + (uint32_t)c->n_bits * c->bit_ticks) + c->rest_ticks;
  }
  return n;
}
