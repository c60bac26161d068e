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
 * @file modules/stabilization/smc_incr.c
 * @brief Configuration-time part of the incremental laws (smc_incr.h,
 *        CONTROL_SPEC 4.7): the exact discretisation of the filters, and
 *        the re-anchor.
 */

#include "smc_incr.h"
#include "smc_fmath.h"

#include <math.h>

/** |(zeta^2 - 1) (wn dt)^2| below which the series of cos/cosh and sin/sinh are used. */
#define SMC_INCR_SERIES 0.1f

/*
 * e^x from the float kernels of smc_fmath.h (configuration time; |x| <= 64
 * here): 2^(x log2 e), the same bits on every target, unlike libm's expf
 * (host and Cortex-A8 outputs stay bit-identical, golden vectors).
 */
SMC_COLD static float smc_incr_exp(float x)
{
  const float y = x * 1.442695041f;
  const float k = floorf(y + 0.5f);
  return smc_scale2(smc_exp2_frac(y - k), (int32_t)k);
}

/*
 * Exact zero-order-hold discretisation (spec 4.7, Eq. I4) of
 *   d/dt [y; yd] = A [y; yd] + [0; wn^2] x,   A = [0 1; -wn^2 -2 zeta wn]:
 * exp(A T) = e^(-a T) [C I + S (A + a I)] with a = zeta wn,
 * C = cos(wd T), S = sin(wd T) / wd, wd = wn sqrt(1 - zeta^2) (cosh, sinh
 * when zeta > 1; their common series in q = (zeta^2 - 1)(wn T)^2 near
 * zeta = 1, where the two forms meet). The steady state of a constant x is
 * [x; 0], so the input column is (I - exp(A T)) [1; 0]. Closed form in
 * float with the target-independent kernels: no matrix series, no libm.
 */
SMC_COLD static void smc_incr_discretise(float wn, float zeta, float T, struct smc_incr_coeffs *c)
{
  const float a = zeta * wn;
  const float ed = smc_incr_exp(-a * T);
  const float q = (zeta * zeta - 1.0f) * (wn * T) * (wn * T); /* +-(wd T)^2 */
  float cw;
  float sT; /* S / T */
  if (fabsf(q) < SMC_INCR_SERIES) {
    /* cos x, cosh x and sin x / x, sinh x / x in q = -+x^2, to q^5 (< 3e-12 at |q| = 0.1) */
    cw = 1.0f + q / 2.0f * (1.0f + q / 12.0f * (1.0f + q / 30.0f * (1.0f + q / 56.0f * (1.0f + q / 90.0f))));
    sT = 1.0f + q / 6.0f * (1.0f + q / 20.0f * (1.0f + q / 42.0f * (1.0f + q / 72.0f * (1.0f + q / 110.0f))));
  } else if (q < 0.0f) {
    const float x = sqrtf(-q); /* wd T <= wn T < pi (validated) */
    float sx;
    smc_sincos_k(x, &sx, &cw);
    sT = sx / x;
  } else {
    const float x = sqrtf(q); /* < 10 pi (zeta <= 10) */
    const float ep = smc_incr_exp(x);
    const float em = smc_incr_exp(-x);
    cw = 0.5f * (ep + em);
    sT = 0.5f * (ep - em) / x;
  }
  const float s = sT * T;
  c->fa[0][0] = ed * (cw + a * s);
  c->fa[0][1] = ed * s;
  c->fa[1][0] = -ed * wn * wn * s;
  c->fa[1][1] = ed * (cw - a * s);
  /* 1 - fa00 in float: unit DC gain to rounding (a constant input is a
   * fixed point), the pole pair then exact to one ulp of 1 in fa00 */
  c->fb[0] = 1.0f - c->fa[0][0];
  c->fb[1] = -c->fa[1][0];
}

/** 1 - e^-x for x > 0, the exact ZOH gain of a first-order lag, as
 *  2 t / (1 + t), t = tanh(x / 2): no cancellation for small x. */
SMC_COLD static float smc_incr_lag_gain(float x)
{
  const float t = smc_tanh_k_call(0.5f * x);
  return 2.0f * t / (1.0f + t);
}

SMC_COLD void smc_incr_coeffs_init(const struct smc_gains *g, float dt, struct smc_incr_coeffs *c)
{
  smc_incr_discretise(g->incr_wn, g->incr_zeta, dt, c);
  /* exact ZOH of the first-order lag; act_tau = 0: the model is the torque itself */
  c->act_k = (g->incr_act_tau > 0.0f) ? smc_incr_lag_gain(dt / g->incr_act_tau) : 1.0f;
}

void smc_incr_anchor(struct smc_incr *s, const float rates[SMC_AXES], const float u_real[SMC_AXES])
{
  for (int i = 0; i < SMC_AXES; i++) {
    s->rate_f[i] = rates[i];
    s->accel_f[i] = 0.0f;
    s->act[i] = u_real[i];
    s->u_f[i] = u_real[i];
    s->u_fd[i] = 0.0f;
  }
}

void smc_incr_step(const struct smc_incr_coeffs *c, struct smc_incr *s, const struct smc_incr_in *in,
                   float u[SMC_AXES])
{
  if (in->anchor) {
    smc_incr_anchor(s, in->rates, in->u_real);
  } else {
    smc_incr_filter(c, s, s, in->rates, in->u_real);
  }
  float nu[SMC_AXES];
  smc_incr_body_accel(&in->t, in->xdot, in->v, nu);
  smc_incr_torques(in->j, s, nu, u);
}
