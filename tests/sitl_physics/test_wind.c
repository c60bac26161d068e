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
 * @file tests/sitl_physics/test_wind.c
 * @brief Wind tests: Dryden intensity at several plant steps, correlation
 *        times, MIL-HDBK defaults, determinism, 1-cosine gust, directions.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"

#include "sitl_physics.h"
#include "sitl_wind.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/** Sampled turbulence series, every `every` plant steps of h. */
struct series {
  double *x[3];
  long n;
  double dt; /* sample spacing */
};

static void gen_series(struct series *s, double sigma, double L, double V, double h, double duration,
                       double sample_dt, uint64_t seed)
{
  struct sitl_wind_config c;
  sitl_wind_config_default(&c);
  c.speed = V;
  c.turb_sigma = sigma;
  c.turb_L = L;
  struct sitl_wind w;
  char err[128];
  ck_assert_int_eq(sitl_wind_init(&w, &c, seed, err, sizeof(err)), 0);
  const long every = (long)floor(sample_dt / h + 0.5);
  const long steps = (long)floor(duration / h + 0.5);
  s->n = steps / every;
  s->dt = (double)every * h;
  for (int i = 0; i < 3; i++) {
    s->x[i] = malloc(sizeof(double) * (size_t)s->n);
    ck_assert_ptr_nonnull(s->x[i]);
  }
  long k = 0;
  for (long n = 0; n < steps && k < s->n; n++) {
    sitl_wind_step(&w, h);
    if ((n + 1) % every == 0) {
      double uvw[3];
      sitl_wind_turbulence(&w, uvw);
      for (int i = 0; i < 3; i++) {
        s->x[i][k] = uvw[i];
      }
      k++;
    }
  }
}

static void free_series(struct series *s)
{
  for (int i = 0; i < 3; i++) {
    free(s->x[i]);
  }
}

static double stddev(const double *x, long n)
{
  double m = 0.0, q = 0.0;
  for (long i = 0; i < n; i++) {
    m += x[i];
  }
  m /= (double)n;
  for (long i = 0; i < n; i++) {
    q += (x[i] - m) * (x[i] - m);
  }
  return sqrt(q / (double)n);
}

/** Normalised autocorrelation at lag k samples. */
static double autocorr(const double *x, long n, long k)
{
  double m = 0.0;
  for (long i = 0; i < n; i++) {
    m += x[i];
  }
  m /= (double)n;
  double num = 0.0, den = 0.0;
  for (long i = 0; i < n; i++) {
    den += (x[i] - m) * (x[i] - m);
    if (i + k < n) {
      num += (x[i] - m) * (x[i + k] - m);
    }
  }
  return num / den * (double)n / (double)(n - k);
}

/** First lag (s, linearly interpolated) where the autocorrelation falls below level. */
static double crossing_time(const double *x, long n, double dt, double level)
{
  double prev = 1.0;
  for (long k = 1; k < n / 2; k++) {
    const double r = autocorr(x, n, k);
    if (r < level) {
      return dt * ((double)(k - 1) + (prev - level) / (prev - r));
    }
    prev = r;
  }
  return (double)INFINITY;
}

/** x where exp(-x) (1 - x/2) = 0.5: the half-correlation lag of the lateral form, in units of T. */
static double lateral_half_lag(void)
{
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; i++) {
    const double mid = 0.5 * (lo + hi);
    if (exp(-mid) * (1.0 - 0.5 * mid) > 0.5) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

/*
 * Intensity independent of the plant step: sigma = 2 m/s, L = 10 m,
 * V = 18 m/s (T = 0.556 s), 1200 s of turbulence (about 2200 correlation
 * times: the standard error of the estimated std is about 2.5 %), at plant
 * steps 0.5 ms, 2 ms and 10 ms. Each component within 10 % of sigma.
 */
START_TEST(test_turbulence_sigma_steps)
{
  const double steps[3] = { 0.0005, 0.002, 0.01 };
  for (int k = 0; k < 3; k++) {
    struct series s;
    gen_series(&s, 2.0, 10.0, 18.0, steps[k], 1200.0, 0.01, 7u);
    for (int i = 0; i < 3; i++) {
      const double sd = stddev(s.x[i], s.n);
      printf("turbulence h = %.4f s, component %c: std %.4f m/s (sigma 2)\n", steps[k], "uvw"[i], sd);
      ck_assert_msg(fabs(sd / 2.0 - 1.0) < 0.10, "h %g comp %d std %g", steps[k], i, sd);
    }
    free_series(&s);
  }
}
END_TEST

/*
 * Correlation times: longitudinal R_u = exp(-tau/T_u), so R_u(T_u) = 1/e with
 * T_u = L/V; lateral and vertical R = exp(-tau/T)(1 - tau/(2T)), half at
 * 0.443 T. Each within 20 %, at three steps. 6000 s of turbulence
 * (about 10800 T): the lateral R(3 T) / sigma^2 = -e^-3 / 2 = -0.025 has a
 * standard error of about sqrt(0.625 T / 6000 s) = 0.0076 (0.625 T = twice
 * the integral of R^2 / sigma^4), so its sign is asserted at 3.3 standard
 * errors (over 1200 s it was 1.5, a check that a change of the random
 * stream could fail by chance).
 */
START_TEST(test_turbulence_correlation)
{
  const double L = 10.0, V = 18.0, T = L / V;
  const double xh = lateral_half_lag();
  ck_assert_double_eq_tol(exp(-xh) * (1.0 - 0.5 * xh), 0.5, 1e-12);
  /* the tick (2 ms) is the step the simulator uses (sitl_physics) */
  const double steps[3] = { 0.0005, 0.002, 0.004 };
  for (int k = 0; k < 3; k++) {
    struct series s;
    gen_series(&s, 1.5, L, V, steps[k], 6000.0, 0.02, 11u);
    const double tu = crossing_time(s.x[0], s.n, s.dt, exp(-1.0));
    const double tv = crossing_time(s.x[1], s.n, s.dt, 0.5) / xh;
    const double tw = crossing_time(s.x[2], s.n, s.dt, 0.5) / xh;
    printf("correlation h = %.4f s: T_u %.3f, T_v %.3f, T_w %.3f s (L/V = %.3f s)\n", steps[k], tu, tv, tw, T);
    ck_assert_msg(fabs(tu / T - 1.0) < 0.2, "T_u %g vs %g", tu, T);
    ck_assert_msg(fabs(tv / T - 1.0) < 0.2, "T_v %g vs %g", tv, T);
    ck_assert_msg(fabs(tw / T - 1.0) < 0.2, "T_w %g vs %g", tw, T);
    /* lateral form: the correlation goes negative past 2 T, the first-order one never */
    const double r3v = autocorr(s.x[1], s.n, (long)(3.0 * T / s.dt));
    const double r3u = autocorr(s.x[0], s.n, (long)(3.0 * T / s.dt));
    printf("correlation h = %.4f s at 3 T: lateral %.4f (closed form %.4f), longitudinal %.4f (%.4f)\n", steps[k],
           r3v, -0.5 * exp(-3.0), r3u, exp(-3.0));
    ck_assert(r3v < 0.0);
    ck_assert(r3u > 0.0);
    free_series(&s);
  }
}
END_TEST

/* MIL-HDBK-1797 low-altitude defaults at 10 m for an 18 m/s mean wind. */
START_TEST(test_mil_defaults)
{
  struct sitl_wind_config c;
  sitl_wind_config_default(&c);
  c.speed = 18.0;
  struct sitl_wind w;
  char err[128];
  ck_assert_int_eq(sitl_wind_init(&w, &c, 1u, err, sizeof(err)), 0);
  const double h_ft = 10.0 / 0.3048;
  const double den = 0.177 + 0.000823 * h_ft;
  ck_assert_double_eq_tol(w.sigma[2], 1.8, 1e-12);
  ck_assert_double_eq_tol(w.sigma[0], 1.8 / pow(den, 0.4), 1e-12);
  ck_assert_double_eq_tol(w.sigma[1], w.sigma[0], 1e-15);
  ck_assert_double_eq_tol(w.L[0], h_ft / pow(den, 1.2) * 0.3048, 1e-9);
  ck_assert_double_eq_tol(w.L[2], 10.0, 1e-12);
  printf("MIL-HDBK defaults at 10 m, 18 m/s: sigma_u = sigma_v = %.3f, sigma_w = %.3f m/s, L_u = L_v = %.2f, L_w = %.2f m\n",
         w.sigma[0], w.sigma[2], w.L[0], w.L[2]);
  /* zero wind: no turbulence by default, and V floored for explicit sigma */
  c.speed = 0.0;
  ck_assert_int_eq(sitl_wind_init(&w, &c, 1u, err, sizeof(err)), 0);
  ck_assert_double_eq(w.sigma[0], 0.0);
  c.turb_sigma = 1.0;
  c.turb_L = 5.0;
  ck_assert_int_eq(sitl_wind_init(&w, &c, 1u, err, sizeof(err)), 0);
  ck_assert_double_eq(w.V, SITL_WIND_V_MIN);
  ck_assert_double_eq_tol(w.ch[0].T, 5.0 / SITL_WIND_V_MIN, 1e-15);
  for (int k = 0; k < 100; k++) {
    sitl_wind_step(&w, 0.002);
  }
  double uvw[3];
  sitl_wind_turbulence(&w, uvw);
  for (int i = 0; i < 3; i++) {
    ck_assert(isfinite(uvw[i]) && uvw[i] != 0.0);
  }
  /* bad keys are named */
  sitl_wind_config_default(&c);
  c.turb_L = 0.0;
  ck_assert_int_eq(sitl_wind_config_validate(&c, err, sizeof(err)), -1);
  ck_assert_ptr_nonnull(strstr(err, "wind.turb_L"));
  sitl_wind_config_default(&c);
  c.speed = -1.0;
  ck_assert_int_eq(sitl_wind_config_validate(&c, err, sizeof(err)), -1);
  ck_assert_ptr_nonnull(strstr(err, "wind.speed"));
  sitl_wind_config_default(&c);
  c.turb_sigma = -0.5;
  ck_assert_int_eq(sitl_wind_config_validate(&c, err, sizeof(err)), -1);
  ck_assert_ptr_nonnull(strstr(err, "wind.turb_sigma"));
  sitl_wind_config_default(&c);
  c.gust_duration = 0.0;
  ck_assert_int_eq(sitl_wind_config_validate(&c, err, sizeof(err)), -1);
  ck_assert_ptr_nonnull(strstr(err, "wind.gust_duration"));
}
END_TEST

/* Same seed: identical sequence; another seed: a different one. */
START_TEST(test_determinism)
{
  struct series a, b, c;
  gen_series(&a, 2.0, 10.0, 18.0, 0.0005, 20.0, 0.002, 42u);
  gen_series(&b, 2.0, 10.0, 18.0, 0.0005, 20.0, 0.002, 42u);
  gen_series(&c, 2.0, 10.0, 18.0, 0.0005, 20.0, 0.002, 43u);
  for (int i = 0; i < 3; i++) {
    ck_assert(memcmp(a.x[i], b.x[i], sizeof(double) * (size_t)a.n) == 0);
    long same = 0;
    for (long k = 0; k < a.n; k++) {
      same += (a.x[i][k] == c.x[i][k]);
    }
    ck_assert_int_eq(same, 0);
  }
  /* a fixed value: the stream is platform independent (integer xoshiro) */
  struct sitl_rng r;
  sitl_rng_seed(&r, 1u, 0u);
  const uint64_t first = sitl_rng_next(&r);
  sitl_rng_seed(&r, 1u, 0u);
  ck_assert(sitl_rng_next(&r) == first);
  free_series(&a);
  free_series(&b);
  free_series(&c);
}
END_TEST

/* The turbulence does not depend on whether sensor noise is on. */
START_TEST(test_streams_independent)
{
  struct sitl_physics_config c;
  sitl_physics_config_default(&c);
  c.wind.speed = 18.0;
  c.seed = 5u;
  struct sitl_physics_config d = c;
  d.sensors.gyro_noise = 0.5;
  d.sensors.att_noise = 0.2;
  struct sitl_physics a, b;
  char err[128];
  const double z[3] = { 0.0, 0.0, 0.0 };
  ck_assert_int_eq(sitl_physics_init(&a, &c, z, z, err, sizeof(err)), 0);
  ck_assert_int_eq(sitl_physics_init(&b, &d, z, z, err, sizeof(err)), 0);
  const double T[4] = { 0.3, 0.3, 0.3, 0.3 };
  for (int k = 0; k < 500; k++) {
    struct sitl_measurement m;
    sitl_physics_measure(&a, &m);
    sitl_physics_measure(&b, &m);
    ck_assert_int_eq(sitl_physics_step(&a, T, NULL), 0);
    ck_assert_int_eq(sitl_physics_step(&b, T, NULL), 0);
    struct sitl_truth ta, tb;
    sitl_physics_truth(&a, &ta);
    sitl_physics_truth(&b, &tb);
    ck_assert(memcmp(ta.v_air_ned, tb.v_air_ned, sizeof(ta.v_air_ned)) == 0);
  }
}
END_TEST

/* sitl_wind_gust_off (the stage cache of the aerodynamic torque): true only
 * where the gust is exactly 0 at every substep time, false over its window
 * and across either edge; always true without a gust. */
START_TEST(test_gust_off)
{
  struct sitl_wind_config c;
  sitl_wind_config_default(&c);
  c.gust_amp = 6.0;
  c.gust_start = 1.5;
  c.gust_duration = 2.0;
  const double h = 0.0005;
  int off = 0, on = 0;
  for (int n = 0; n < 8000; n++) {
    const double t = (double)n * h;
    if (sitl_wind_gust_off(&c, t, t + h)) {
      off++;
      ck_assert(sitl_wind_gust(&c, t) == 0.0);
      ck_assert(sitl_wind_gust(&c, t + 0.5 * h) == 0.0);
      ck_assert(sitl_wind_gust(&c, t + h) == 0.0);
    } else {
      on++;
    }
  }
  /* the 2 s window is 4000 substeps, plus the margins at each edge */
  ck_assert_int_ge(on, 4000);
  ck_assert_int_le(on, 4006);
  ck_assert_int_eq(off + on, 8000);
  ck_assert(!sitl_wind_gust_off(&c, 1.4999, 1.5004));
  ck_assert(!sitl_wind_gust_off(&c, 3.4999, 3.5004));
  ck_assert(!sitl_wind_gust_off(&c, 2.5, 2.5005));
  c.gust_amp = 0.0;
  ck_assert(sitl_wind_gust_off(&c, 2.5, 2.5005));
}
END_TEST

/* 1-cosine gust: 0 at start and end, A at mid, A/2 at the quarter points. */
START_TEST(test_gust_shape)
{
  struct sitl_wind_config c;
  sitl_wind_config_default(&c);
  c.gust_amp = 6.0;
  c.gust_start = 1.5;
  c.gust_duration = 2.0;
  ck_assert_double_eq(sitl_wind_gust(&c, 1.499), 0.0);
  ck_assert_double_eq_tol(sitl_wind_gust(&c, 1.5), 0.0, 1e-15);
  ck_assert_double_eq_tol(sitl_wind_gust(&c, 2.0), 3.0, 1e-12);
  ck_assert_double_eq_tol(sitl_wind_gust(&c, 2.5), 6.0, 1e-15);
  ck_assert_double_eq_tol(sitl_wind_gust(&c, 3.0), 3.0, 1e-12);
  ck_assert_double_eq_tol(sitl_wind_gust(&c, 3.5), 0.0, 1e-15);
  ck_assert_double_eq(sitl_wind_gust(&c, 3.6), 0.0);
  /* along the mean wind: from 270 deg (west) the air goes east (+y) */
  c.speed = 10.0;
  c.turb_sigma = 0.0;
  struct sitl_wind w;
  char err[128];
  ck_assert_int_eq(sitl_wind_init(&w, &c, 1u, err, sizeof(err)), 0);
  double v[3];
  sitl_wind_velocity(&w, 2.5, v);
  ck_assert_double_eq_tol(v[0], 0.0, 1e-12);
  ck_assert_double_eq_tol(v[1], 16.0, 1e-12);
  ck_assert_double_eq_tol(v[2], 0.0, 1e-15);
  /* from north (0 deg): the air goes south (-x) */
  c.direction = 0.0;
  ck_assert_int_eq(sitl_wind_init(&w, &c, 1u, err, sizeof(err)), 0);
  sitl_wind_velocity(&w, 0.0, v);
  ck_assert_double_eq_tol(v[0], -10.0, 1e-12);
  ck_assert_double_eq_tol(v[1], 0.0, 1e-12);
}
END_TEST

/* The stages' air velocities through a gust: those of sitl_wind_velocity()
 * at the last substep's start, middle and end, to the bit (the physics
 * computes them inline and reuses a substep's end as the next one's start
 * when the times are the same double), and the same before and after it. */
START_TEST(test_physics_air_in_gust)
{
  struct sitl_physics_config c;
  sitl_physics_config_default(&c);
  c.plant.model = SITL_PLANT_FULL;
  c.plant.motor_tau = 0.02;
  c.wind.speed = 18.0;
  c.wind.gust_amp = 6.0;
  c.wind.gust_start = 0.1;
  c.wind.gust_duration = 0.3;
  c.seed = 3u;
  struct sitl_physics w;
  char err[128];
  const double z[3] = { 0.0, 0.0, 0.0 };
  ck_assert_int_eq(sitl_physics_init(&w, &c, z, z, err, sizeof(err)), 0);
  const double T[4] = { 0.3, 0.3, 0.3, 0.3 };
  const double h = c.dt / (double)c.substeps;
  int in_gust = 0;
  for (int n = 0; n < 250; n++) {
    const double t0 = sitl_physics_time(&w);
    ck_assert_int_eq(sitl_physics_step(&w, T, NULL), 0);
    const double ts = t0 + (double)(c.substeps - 1) * h;
    double v[3][3];
    sitl_wind_velocity(&w.wind, ts, v[0]);
    sitl_wind_velocity(&w.wind, ts + 0.5 * h, v[1]);
    sitl_wind_velocity(&w.wind, ts + h, v[2]);
    ck_assert_msg(memcmp(v, w.air, sizeof v) == 0, "tick %d: the stages' air velocity differs", n);
    in_gust += sitl_wind_gust(&c.wind, ts + 0.5 * h) > 0.0;
  }
  ck_assert_int_ge(in_gust, 140);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("sitl_physics_wind");
  TCase *tc = tcase_create("wind");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_turbulence_sigma_steps);
  tcase_add_test(tc, test_turbulence_correlation);
  tcase_add_test(tc, test_mil_defaults);
  tcase_add_test(tc, test_determinism);
  tcase_add_test(tc, test_streams_independent);
  tcase_add_test(tc, test_gust_shape);
  tcase_add_test(tc, test_gust_off);
  tcase_add_test(tc, test_physics_air_in_gust);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
