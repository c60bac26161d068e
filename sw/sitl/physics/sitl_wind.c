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
 * @file sitl/physics/sitl_wind.c
 * @brief Steady wind, Dryden turbulence (exact discretisation) and 1-cosine gust.
 */

#include "sitl_wind.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "smc_units.h"

/** Feet per metre conversion of the MIL-HDBK-1797 formulas. */
#define FT_PER_M (1.0 / 0.3048)

void sitl_wind_config_default(struct sitl_wind_config *c)
{
  c->speed = 0.0;
  c->direction = 270.0;
  c->turb_sigma = -1.0;
  c->turb_L = -1.0;
  c->turb_alt = 10.0;
  c->gust_amp = 0.0;
  c->gust_start = 1.0;
  c->gust_duration = 2.0;
}

static int bad(char *err, size_t n, const char *key, const char *rule)
{
  if (err != NULL && n > 0) {
    snprintf(err, n, "%s %s", key, rule);
  }
  return -1;
}

int sitl_wind_config_validate(const struct sitl_wind_config *c, char *err, size_t n)
{
  if (!isfinite(c->speed) || c->speed < 0.0) {
    return bad(err, n, "wind.speed", "must be finite and >= 0");
  }
  if (!isfinite(c->direction)) {
    return bad(err, n, "wind.direction", "must be finite (deg)");
  }
  if (!isfinite(c->turb_sigma) || !(c->turb_sigma >= 0.0 || c->turb_sigma == -1.0)) {
    return bad(err, n, "wind.turb_sigma", "must be -1 (MIL-HDBK default) or >= 0");
  }
  if (!isfinite(c->turb_L) || !(c->turb_L > 0.0 || c->turb_L == -1.0)) {
    return bad(err, n, "wind.turb_L", "must be -1 (MIL-HDBK default) or > 0");
  }
  if (!isfinite(c->turb_alt) || !(c->turb_alt > 0.0) || c->turb_alt > 304.8) {
    return bad(err, n, "wind.turb_alt", "must be in (0, 304.8] m (MIL-HDBK low altitude)");
  }
  if (!isfinite(c->gust_amp)) {
    return bad(err, n, "wind.gust_amp", "must be finite");
  }
  if (!isfinite(c->gust_start) || c->gust_start < 0.0) {
    return bad(err, n, "wind.gust_start", "must be finite and >= 0");
  }
  if (!isfinite(c->gust_duration) || !(c->gust_duration > 0.0)) {
    return bad(err, n, "wind.gust_duration", "must be finite and > 0");
  }
  return 0;
}

/**
 * f_k(b) = int_0^1 u^k e^{-b u} du, k = 0, 1, 2, without cancellation:
 * series for small b, closed form otherwise. I_k(h) = h^(k+1) f_k(2 a h).
 */
static double fk(int k, double b)
{
  if (b < 0.5) {
    double term = 1.0, sum = 0.0;
    for (int n = 0; n < 20; n++) {
      sum += term / (double)(n + k + 1);
      term *= -b / (double)(n + 1);
    }
    return sum;
  }
  const double E = exp(-b);
  switch (k) {
    case 0: return (1.0 - E) / b;
    case 1: return (1.0 - E * (1.0 + b)) / (b * b);
    default: return (2.0 - E * (2.0 + 2.0 * b + b * b)) / (b * b * b);
  }
}

/**
 * Channel realisations (docs/SITL_MODEL.md section 2):
 * order 1: x' = -a x + sigma sqrt(2a) xi, y = x;
 * order 2: x1' = -a x1 + q xi, x2' = x1 - a x2, y = sqrt3 a x1 - (sqrt3 - 1) a^2 x2,
 *          q = sigma / sqrt(a), which is (1 + sqrt3 T s)/(1 + T s)^2 with a = 1/T
 *          and has the stationary variance q^2 a = sigma^2.
 */
static void channel_coeffs(struct sitl_dryden_channel *ch, double h)
{
  const double a = 1.0 / ch->T;
  const double e = exp(-a * h);
  memset(ch->Phi, 0, sizeof(ch->Phi));
  memset(ch->Lq, 0, sizeof(ch->Lq));
  if (ch->order == 1) {
    ch->Phi[0][0] = e;
    /* Qd = sigma^2 (1 - e^{-2ah}); -expm1 keeps it accurate for small a h */
    ch->Lq[0][0] = ch->sigma * sqrt(-expm1(-2.0 * a * h));
  } else {
    ch->Phi[0][0] = e;
    ch->Phi[1][0] = h * e;
    ch->Phi[1][1] = e;
    const double q2 = ch->sigma * ch->sigma / a;
    const double b = 2.0 * a * h;
    const double Q11 = q2 * h * fk(0, b);
    const double Q12 = q2 * h * h * fk(1, b);
    const double Q22 = q2 * h * h * h * fk(2, b);
    const double l11 = sqrt(Q11);
    const double l21 = (l11 > 0.0) ? Q12 / l11 : 0.0;
    const double r = Q22 - l21 * l21;
    ch->Lq[0][0] = l11;
    ch->Lq[1][0] = l21;
    ch->Lq[1][1] = (r > 0.0) ? sqrt(r) : 0.0;
  }
  ch->h = h;
}

static double channel_output(const struct sitl_dryden_channel *ch)
{
  if (ch->order == 1) {
    return ch->x[0];
  }
  /* sqrt3 a x1 - (sqrt3 - 1) a^2 x2, left to right with the factors of
   * channel_init: the same doubles as computing them here every substep */
  return ch->y0 * ch->x[0] - ch->y1 * ch->x[1];
}

static void channel_init(struct sitl_dryden_channel *ch, int order, double sigma, double T,
                         uint64_t seed, uint64_t stream)
{
  memset(ch, 0, sizeof(*ch));
  ch->order = order;
  ch->sigma = sigma;
  ch->T = T;
  const double inv_T = 1.0 / T;
  ch->y0 = sqrt(3.0) * inv_T;
  ch->y1 = (sqrt(3.0) - 1.0) * inv_T * inv_T;
  sitl_rng_seed(&ch->rng, seed, stream);
  if (!(sigma > 0.0)) {
    return;
  }
  /* Start from the stationary law so statistics hold from t = 0. */
  const double n1 = sitl_rng_gauss(&ch->rng);
  const double n2 = sitl_rng_gauss(&ch->rng);
  if (order == 1) {
    ch->x[0] = sigma * n1;
  } else {
    /* P = q^2 [[1/(2a), 1/(4a^2)], [1/(4a^2), 1/(4a^3)]], Cholesky by hand */
    const double a = 1.0 / T;
    const double q = sigma / sqrt(a);
    const double l11 = q / sqrt(2.0 * a);
    const double l21 = q * sqrt(2.0 * a) / (4.0 * a * a);
    const double l22 = q / sqrt(8.0 * a * a * a);
    ch->x[0] = l11 * n1;
    ch->x[1] = l21 * n1 + l22 * n2;
  }
}

static void channel_step(struct sitl_dryden_channel *ch, double h)
{
  if (!(ch->sigma > 0.0)) {
    return;
  }
  if (ch->h != h) {
    channel_coeffs(ch, h);
  }
  const double n1 = sitl_rng_gauss(&ch->rng);
  if (ch->order == 1) {
    ch->x[0] = ch->Phi[0][0] * ch->x[0] + ch->Lq[0][0] * n1;
  } else {
    const double n2 = sitl_rng_gauss(&ch->rng);
    const double x0 = ch->Phi[0][0] * ch->x[0] + ch->Lq[0][0] * n1;
    const double x1 = ch->Phi[1][0] * ch->x[0] + ch->Phi[1][1] * ch->x[1] + ch->Lq[1][0] * n1 + ch->Lq[1][1] * n2;
    ch->x[0] = x0;
    ch->x[1] = x1;
  }
}

/* The turbulence output of the channels' current state. */
static void wind_output(struct sitl_wind *w)
{
  for (int i = 0; i < 3; i++) {
    w->uvw[i] = (w->ch[i].sigma > 0.0) ? channel_output(&w->ch[i]) : 0.0;
  }
}

int sitl_wind_init(struct sitl_wind *w, const struct sitl_wind_config *c, uint64_t seed, char *err, size_t n)
{
  if (sitl_wind_config_validate(c, err, n) != 0) {
    return -1;
  }
  memset(w, 0, sizeof(*w));
  w->c = *c;
  w->V = fmax(c->speed, SITL_WIND_V_MIN);
  const double h_ft = c->turb_alt * FT_PER_M;
  const double den = 0.177 + 0.000823 * h_ft;
  if (c->turb_sigma == -1.0) {
    /* MIL-HDBK-1797 low altitude, W20 = mean wind */
    w->sigma[2] = 0.1 * c->speed;
    w->sigma[0] = w->sigma[2] / pow(den, 0.4);
    w->sigma[1] = w->sigma[0];
  } else {
    w->sigma[0] = w->sigma[1] = w->sigma[2] = c->turb_sigma;
  }
  if (c->turb_L == -1.0) {
    w->L[0] = h_ft / pow(den, 1.2) / FT_PER_M;
    w->L[1] = w->L[0];
    w->L[2] = c->turb_alt;
  } else {
    w->L[0] = w->L[1] = w->L[2] = c->turb_L;
  }
  const double dir = c->direction * SMC_PI_D / 180.0;
  w->d[0] = -cos(dir);
  w->d[1] = -sin(dir);
  w->d[2] = 0.0;
  w->e_v[0] = -w->d[1];
  w->e_v[1] = w->d[0];
  w->e_v[2] = 0.0;
  static const uint64_t streams[3] = { SITL_RNG_TURB_U, SITL_RNG_TURB_V, SITL_RNG_TURB_W };
  for (int i = 0; i < 3; i++) {
    channel_init(&w->ch[i], (i == 0) ? 1 : 2, w->sigma[i], w->L[i] / w->V, seed, streams[i]);
  }
  w->t = 0.0;
  wind_output(w);
  return 0;
}

void sitl_wind_step(struct sitl_wind *w, double h)
{
  if (!(h > 0.0)) {
    return;
  }
  for (int i = 0; i < 3; i++) {
    channel_step(&w->ch[i], h);
  }
  w->t += h;
  wind_output(w);
}

void sitl_wind_turbulence(const struct sitl_wind *w, double uvw[3])
{
  for (int i = 0; i < 3; i++) {
    uvw[i] = w->uvw[i];
  }
}

double sitl_wind_gust(const struct sitl_wind_config *c, double t)
{
  if (c->gust_amp == 0.0 || !(c->gust_duration > 0.0)) {
    return 0.0;
  }
  const double s = t - c->gust_start;
  if (s < 0.0 || s > c->gust_duration) {
    return 0.0;
  }
  return 0.5 * c->gust_amp * (1.0 - cos(2.0 * SMC_PI_D * s / c->gust_duration));
}

void sitl_wind_velocity(const struct sitl_wind *w, double t, double v[3])
{
  double uvw[3];
  sitl_wind_turbulence(w, uvw);
  const double along = w->c.speed + sitl_wind_gust(&w->c, t) + uvw[0];
  for (int i = 0; i < 3; i++) {
    v[i] = along * w->d[i] + uvw[1] * w->e_v[i];
  }
  v[2] += uvw[2];
}
