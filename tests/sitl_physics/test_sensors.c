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
 * @file tests/sitl_physics/test_sensors.c
 * @brief Sensor model and faults: exact delay, noise and bias statistics,
 *        and each fault doing what it says (gyro step, stale samples,
 *        spikes, estimator NaN, rotor efficiency drop).
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"

#include "sitl_physics.h"
#include "sitl_sensors.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define DEG (M_PI / 180.0)

static const double DT = 0.002;

/** Truth at tick n: distinct, smooth values per channel. */
static void truth(long n, double eul[3], double pqr[3])
{
  for (int i = 0; i < 3; i++) {
    eul[i] = 1e-3 * (double)n + 0.1 * (double)i;
    pqr[i] = -2e-3 * (double)n + 0.5 * (double)i;
  }
}

static void init_sensors(struct sitl_sensors *s, const struct sitl_sensors_config *c, const struct sitl_faults *f)
{
  char err[128];
  ck_assert_msg(sitl_sensors_init(s, c, f, DT, 99u, err, sizeof(err)) == 0, "%s", err);
}

/* Off by default: the output is the truth, bit for bit. */
START_TEST(test_default_transparent)
{
  struct sitl_sensors_config c;
  struct sitl_faults f;
  sitl_sensors_config_default(&c);
  sitl_faults_default(&f);
  ck_assert(sitl_sensors_is_ideal(&c, &f));
  struct sitl_sensors s;
  init_sensors(&s, &c, &f);
  for (long n = 0; n < 100; n++) {
    double e[3], p[3];
    truth(n, e, p);
    struct sitl_measurement m;
    sitl_sensors_sample(&s, e, p, &m);
    ck_assert(memcmp(m.eul, e, sizeof(e)) == 0 && memcmp(m.pqr, p, sizeof(p)) == 0);
    ck_assert_uint_eq(m.flags, 0u);
  }
}
END_TEST

/* Delay of N ticks: output n = truth max(0, n - N), exactly, for N up to 64. */
START_TEST(test_delay_exact)
{
  const int delays[5] = { 0, 1, 3, 17, SITL_SENSORS_MAX_DELAY };
  for (int k = 0; k < 5; k++) {
    struct sitl_sensors_config c;
    struct sitl_faults f;
    sitl_sensors_config_default(&c);
    sitl_faults_default(&f);
    c.delay = delays[k];
    struct sitl_sensors s;
    init_sensors(&s, &c, &f);
    for (long n = 0; n < 300; n++) {
      double e[3], p[3], ed[3], pd[3];
      truth(n, e, p);
      truth((n >= c.delay) ? n - c.delay : 0, ed, pd);
      struct sitl_measurement m;
      sitl_sensors_sample(&s, e, p, &m);
      ck_assert_msg(memcmp(m.eul, ed, sizeof(ed)) == 0 && memcmp(m.pqr, pd, sizeof(pd)) == 0,
                    "delay %d tick %ld", c.delay, n);
    }
  }
  /* out of range is refused with the key */
  struct sitl_sensors_config c;
  sitl_sensors_config_default(&c);
  c.delay = SITL_SENSORS_MAX_DELAY + 1;
  char err[128];
  ck_assert_int_eq(sitl_sensors_config_validate(&c, err, sizeof(err)), -1);
  ck_assert_ptr_nonnull(strstr(err, "sensors.delay"));
}
END_TEST

/* Noise std and bias, in deg/s and deg, over 40000 ticks (std error 0.35 %). */
START_TEST(test_noise_bias)
{
  struct sitl_sensors_config c;
  struct sitl_faults f;
  sitl_sensors_config_default(&c);
  sitl_faults_default(&f);
  c.gyro_noise = 0.5;
  c.gyro_bias[0] = 1.0;
  c.gyro_bias[1] = -2.0;
  c.gyro_bias[2] = 0.25;
  c.att_noise = 0.2;
  struct sitl_sensors s;
  init_sensors(&s, &c, &f);
  const long N = 40000;
  double sg[3] = { 0 }, sg2[3] = { 0 }, sa[3] = { 0 }, sa2[3] = { 0 };
  for (long n = 0; n < N; n++) {
    double e[3], p[3];
    truth(n, e, p);
    struct sitl_measurement m;
    sitl_sensors_sample(&s, e, p, &m);
    for (int i = 0; i < 3; i++) {
      const double dg = (m.pqr[i] - p[i]) / DEG, da = (m.eul[i] - e[i]) / DEG;
      sg[i] += dg;
      sg2[i] += dg * dg;
      sa[i] += da;
      sa2[i] += da * da;
    }
  }
  for (int i = 0; i < 3; i++) {
    const double mg = sg[i] / N, vg = sg2[i] / N - mg * mg;
    const double ma = sa[i] / N, va = sa2[i] / N - ma * ma;
    ck_assert_double_eq_tol(mg, c.gyro_bias[i], 0.02);
    ck_assert_double_eq_tol(sqrt(vg), 0.5, 0.5 * 0.02);
    ck_assert_double_eq_tol(ma, 0.0, 0.01);
    ck_assert_double_eq_tol(sqrt(va), 0.2, 0.2 * 0.02);
  }
}
END_TEST

/* Gyro bias step: 0 before t0, exactly +step after (all axes). */
START_TEST(test_fault_gyro_step)
{
  struct sitl_sensors_config c;
  struct sitl_faults f;
  sitl_sensors_config_default(&c);
  sitl_faults_default(&f);
  f.gyro_step[0] = f.gyro_step[1] = f.gyro_step[2] = 5.0;
  f.gyro_step_t = 0.1; /* tick 50 */
  struct sitl_sensors s;
  init_sensors(&s, &c, &f);
  for (long n = 0; n < 100; n++) {
    double e[3], p[3];
    truth(n, e, p);
    struct sitl_measurement m;
    sitl_sensors_sample(&s, e, p, &m);
    for (int i = 0; i < 3; i++) {
      const double want = p[i] + ((n >= 50) ? 5.0 * DEG : 0.0);
      ck_assert_msg(fabs(m.pqr[i] - want) < 1e-15, "tick %ld axis %d", n, i);
    }
    ck_assert(((m.flags & SITL_MEAS_GYRO_STEP) != 0) == (n >= 50));
  }
}
END_TEST

/* Stale IMU: for k ticks from t0 the output repeats the tick before t0. */
START_TEST(test_fault_stale)
{
  struct sitl_sensors_config c;
  struct sitl_faults f;
  sitl_sensors_config_default(&c);
  sitl_faults_default(&f);
  f.stale_ticks = 7;
  f.stale_t = 0.04; /* tick 20 */
  struct sitl_sensors s;
  init_sensors(&s, &c, &f);
  double e19[3], p19[3];
  truth(19, e19, p19);
  for (long n = 0; n < 60; n++) {
    double e[3], p[3];
    truth(n, e, p);
    struct sitl_measurement m;
    sitl_sensors_sample(&s, e, p, &m);
    const bool stale = n >= 20 && n < 27;
    ck_assert(((m.flags & SITL_MEAS_STALE) != 0) == stale);
    if (stale) {
      ck_assert(memcmp(m.eul, e19, sizeof(e19)) == 0 && memcmp(m.pqr, p19, sizeof(p19)) == 0);
    } else {
      ck_assert(memcmp(m.eul, e, sizeof(e)) == 0 && memcmp(m.pqr, p, sizeof(p)) == 0);
    }
  }
}
END_TEST

/* Spikes: one tick of +A at t0, repeated every period. */
START_TEST(test_fault_spike)
{
  struct sitl_sensors_config c;
  struct sitl_faults f;
  sitl_sensors_config_default(&c);
  sitl_faults_default(&f);
  f.spike_amp = 200.0;
  f.spike_t = 0.02;      /* tick 10 */
  f.spike_period = 0.1;  /* every 50 ticks */
  struct sitl_sensors s;
  init_sensors(&s, &c, &f);
  int count = 0;
  for (long n = 0; n < 200; n++) {
    double e[3], p[3];
    truth(n, e, p);
    struct sitl_measurement m;
    sitl_sensors_sample(&s, e, p, &m);
    const bool spike = n >= 10 && (n - 10) % 50 == 0;
    count += spike;
    for (int i = 0; i < 3; i++) {
      ck_assert(fabs(m.pqr[i] - p[i] - (spike ? 200.0 * DEG : 0.0)) < 1e-12);
      ck_assert(m.eul[i] == e[i]);
    }
  }
  ck_assert_int_eq(count, 4); /* ticks 10, 60, 110, 160 */
  /* once: period 0 */
  f.spike_period = 0.0;
  init_sensors(&s, &c, &f);
  count = 0;
  for (long n = 0; n < 200; n++) {
    double e[3], p[3];
    truth(n, e, p);
    struct sitl_measurement m;
    sitl_sensors_sample(&s, e, p, &m);
    count += (m.flags & SITL_MEAS_SPIKE) != 0;
  }
  ck_assert_int_eq(count, 1);
}
END_TEST

/* Estimator NaN: attitude NaN for k ticks from t0, gyro valid, then recovery. */
START_TEST(test_fault_nan)
{
  struct sitl_sensors_config c;
  struct sitl_faults f;
  sitl_sensors_config_default(&c);
  sitl_faults_default(&f);
  f.nan_ticks = 5;
  f.nan_t = 0.1; /* tick 50 */
  struct sitl_sensors s;
  init_sensors(&s, &c, &f);
  for (long n = 0; n < 80; n++) {
    double e[3], p[3];
    truth(n, e, p);
    struct sitl_measurement m;
    sitl_sensors_sample(&s, e, p, &m);
    const bool bad = n >= 50 && n < 55;
    for (int i = 0; i < 3; i++) {
      ck_assert(bad ? isnan(m.eul[i]) : m.eul[i] == e[i]);
      ck_assert(m.pqr[i] == p[i]);
    }
    ck_assert(((m.flags & SITL_MEAS_NAN) != 0) == bad);
  }
}
END_TEST

/* Rotor efficiency drop: rotor i's thrust and drag torque scaled from t0 on. */
START_TEST(test_fault_rotor)
{
  struct sitl_physics_config c;
  sitl_physics_config_default(&c);
  c.faults.rotor = 3;
  c.faults.rotor_t = 0.01; /* tick 5 */
  ck_assert(!sitl_physics_is_ideal(&c));
  struct sitl_physics w;
  char err[128];
  const double z[3] = { 0.0, 0.0, 0.0 };
  ck_assert_int_eq(sitl_physics_init(&w, &c, z, z, err, sizeof(err)), 0);
  const double T[4] = { 1.0, 1.0, 1.0, 1.0 };
  for (int n = 0; n < 10; n++) {
    ck_assert_int_eq(sitl_physics_step(&w, T, NULL), 0);
    struct sitl_truth tr;
    sitl_physics_truth(&w, &tr);
    /* the efficiency applied during tick n is the one at t = n dt */
    const double e3 = (n >= 5) ? 0.7 : 1.0;
    ck_assert_double_eq_tol(tr.T[2], e3 * 1.0, 1e-12);
    ck_assert_double_eq_tol(tr.T[0], 1.0, 1e-12);
  }
  /* the lost thrust shows up as torques: rotor 3 weaker -> roll +, pitch -, yaw - */
  ck_assert(w.plant.x.eul[0] > 0.0);
  ck_assert(w.plant.x.eul[1] < 0.0);
  ck_assert(w.plant.x.eul[2] < 0.0);
  /* validation */
  struct sitl_faults f;
  sitl_faults_default(&f);
  f.rotor = 5;
  ck_assert_int_eq(sitl_faults_validate(&f, err, sizeof(err)), -1);
  ck_assert_ptr_nonnull(strstr(err, "fault.rotor"));
  sitl_faults_default(&f);
  f.rotor_eff = 1.5;
  ck_assert_int_eq(sitl_faults_validate(&f, err, sizeof(err)), -1);
  ck_assert_ptr_nonnull(strstr(err, "fault.rotor_eff"));
  sitl_faults_default(&f);
  f.nan_ticks = -1;
  ck_assert_int_eq(sitl_faults_validate(&f, err, sizeof(err)), -1);
  ck_assert_ptr_nonnull(strstr(err, "fault.nan_ticks"));
}
END_TEST

/*
 * Issue 23: gyro vibration. Output = truth (of the delayed tick) +
 * vib_amp sin(2 pi vib_hz n dt + vib_phase + k 2 pi/3) on axis k, the
 * vibration at the sample time (a delay does not shift it); the attitude is
 * untouched; off at vib_amp = 0; negative values refused by name.
 */
START_TEST(test_gyro_vibration)
{
  struct sitl_sensors_config c;
  struct sitl_faults f;
  sitl_sensors_config_default(&c);
  sitl_faults_default(&f);
  c.vib_amp = 5.0;
  c.vib_hz = 68.0;
  c.vib_phase = 30.0;
  c.delay = 2;
  ck_assert(!sitl_sensors_is_ideal(&c, &f));
  struct sitl_sensors s;
  init_sensors(&s, &c, &f);
  for (long n = 0; n < 200; n++) {
    double eul[3], pqr[3], e0[3], p0[3];
    truth(n, eul, pqr);
    truth(n >= 2 ? n - 2 : 0, e0, p0);
    struct sitl_measurement m;
    sitl_sensors_sample(&s, eul, pqr, &m);
    for (int k = 0; k < 3; k++) {
      const double vib = 5.0 * DEG * sin(2.0 * M_PI * 68.0 * (double)n * DT + 30.0 * DEG + (double)k * 2.0 * M_PI / 3.0);
      ck_assert_double_eq_tol(m.pqr[k], p0[k] + vib, 1e-12);
      ck_assert(m.eul[k] == e0[k]);
    }
  }
  char err[128];
  c.vib_hz = -1.0;
  ck_assert_int_eq(sitl_sensors_config_validate(&c, err, sizeof(err)), -1);
  ck_assert_ptr_nonnull(strstr(err, "sensors.vib_hz"));
  c.vib_hz = 68.0;
  c.vib_amp = NAN;
  ck_assert_int_eq(sitl_sensors_config_validate(&c, err, sizeof(err)), -1);
  ck_assert_ptr_nonnull(strstr(err, "sensors.vib_amp"));
}
END_TEST

/* Roll after 50 ticks of a rotor-thrust step with lag tau x scale. */
static void lag_run(double tau, double scale, double out[4])
{
  struct sitl_physics_config c;
  sitl_physics_config_default(&c);
  c.plant.motor_tau = tau;
  c.faults.lag_scale = scale;
  struct sitl_physics w;
  char err[128];
  const double z[3] = { 0.0, 0.0, 0.0 };
  ck_assert_msg(sitl_physics_init(&w, &c, z, z, err, sizeof(err)) == 0, "%s", err);
  const double T[4] = { 1.2, 0.8, 1.0, 1.0 };
  for (int n = 0; n < 50; n++) {
    ck_assert_int_eq(sitl_physics_step(&w, T, NULL), 0);
  }
  struct sitl_truth tr;
  sitl_physics_truth(&w, &tr);
  for (int i = 0; i < 4; i++) {
    out[i] = tr.T[i];
  }
}

/*
 * Issue 23: fault.lag_scale multiplies the plant's rotor lag only: 20 ms x 2
 * flies exactly as a 40 ms rotor (2 x 0.02 is 0.04 in binary too), and the
 * thrust follows the first-order closed form of the slower lag. Refused
 * outside (0, 100].
 */
START_TEST(test_lag_scale)
{
  double a[4], b[4], c1[4];
  lag_run(0.02, 2.0, a);
  lag_run(0.04, 1.0, b);
  lag_run(0.02, 1.0, c1);
  for (int i = 0; i < 4; i++) {
    ck_assert(a[i] == b[i]);
  }
  ck_assert(a[0] != c1[0]);
  /* The thrust of rotor 1 after 50 ticks: Omega = Omega_c (1 - e^(-t/tau)) from rest. */
  const double r = 1.0 - exp(-50.0 * DT / 0.04);
  ck_assert_msg(fabs(a[0] - 1.2 * r * r) < 2e-3, "thrust %g vs %g", a[0], 1.2 * r * r);
  struct sitl_faults f;
  char err[128];
  sitl_faults_default(&f);
  ck_assert(f.lag_scale == 1.0);
  f.lag_scale = 0.0;
  ck_assert_int_eq(sitl_faults_validate(&f, err, sizeof(err)), -1);
  ck_assert_ptr_nonnull(strstr(err, "fault.lag_scale"));
  f.lag_scale = 101.0;
  ck_assert_int_eq(sitl_faults_validate(&f, err, sizeof(err)), -1);
}
END_TEST

/* The same seed gives the same noise; sensor streams do not depend on faults. */
START_TEST(test_sensor_determinism)
{
  struct sitl_sensors_config c;
  struct sitl_faults f, g;
  sitl_sensors_config_default(&c);
  sitl_faults_default(&f);
  sitl_faults_default(&g);
  c.gyro_noise = 1.0;
  g.stale_ticks = 3;
  g.stale_t = 0.01;
  struct sitl_sensors a, b;
  init_sensors(&a, &c, &f);
  init_sensors(&b, &c, &g);
  for (long n = 0; n < 100; n++) {
    double e[3], p[3];
    truth(n, e, p);
    struct sitl_measurement ma, mb;
    sitl_sensors_sample(&a, e, p, &ma);
    sitl_sensors_sample(&b, e, p, &mb);
    if (n < 5 || n >= 8) {
      ck_assert(memcmp(ma.pqr, mb.pqr, sizeof(ma.pqr)) == 0);
    }
  }
}
END_TEST

int main(void)
{
  Suite *s = suite_create("sitl_physics_sensors");
  TCase *tc = tcase_create("sensors");
  tcase_add_test(tc, test_default_transparent);
  tcase_add_test(tc, test_delay_exact);
  tcase_add_test(tc, test_noise_bias);
  tcase_add_test(tc, test_fault_gyro_step);
  tcase_add_test(tc, test_fault_stale);
  tcase_add_test(tc, test_fault_spike);
  tcase_add_test(tc, test_fault_nan);
  tcase_add_test(tc, test_fault_rotor);
  tcase_add_test(tc, test_sensor_determinism);
  tcase_add_test(tc, test_gyro_vibration);
  tcase_add_test(tc, test_lag_scale);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
