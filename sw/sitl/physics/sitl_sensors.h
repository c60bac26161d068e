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
 * @file sitl/physics/sitl_sensors.h
 * @brief What the flight computer measures: gyro and attitude estimate with
 *        noise, bias and delay, plus the injected faults (issue 6).
 *
 * Per control tick n (t = n dt) the run loop calls sitl_sensors_sample()
 * once, in order, with the true attitude and body rates at t. Pipeline
 * (docs/SITL_MODEL.md section 4):
 *  1. delay: the truth of tick max(0, n - delay) is used (ring buffer of
 *     SITL_SENSORS_MAX_DELAY + 1 samples);
 *  2. gyro: + N(0, gyro_noise^2) + gyro_bias (+ vibration
 *     vib_amp sin(2 pi vib_hz t + vib_phase + k 2 pi/3) on axis k = 0, 1, 2,
 *     t = n dt: a rotor-harmonic vibration sampled at the control rate, so
 *     a frequency above the Nyquist rate aliases as on a real gyro)
 *     (+ fault gyro step for t >= gyro_step_t) (+ fault spike of spike_amp
 *     on all three axes at the spike ticks); attitude: + N(0, att_noise^2)
 *     per angle;
 *  3. stale fault: for stale_ticks ticks from the first tick with
 *     t >= stale_t the whole output (gyro and attitude) repeats the output
 *     of the tick before that window (the IMU stopped updating);
 *  4. NaN fault: for nan_ticks ticks from the first tick with t >= nan_t
 *     the attitude estimate is NaN (all three angles; the gyro is valid).
 * The random draws are made every tick whatever the faults, from their own
 * streams (SITL_RNG_GYRO, SITL_RNG_ATT), so a fault or a zero noise level
 * never shifts another sequence. Every effect is off by default.
 * Event times are quantised to the first tick n with n dt >= t0 (1e-9 s slack).
 * The rotor-efficiency fault is applied to the plant
 * (sitl_faults_apply_plant()); missed control ticks are the run loop's job.
 */

#ifndef SITL_SENSORS_H
#define SITL_SENSORS_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "sitl_rng.h"
#include "sitl_plant.h"

/** Largest measurement delay, ticks. */
#define SITL_SENSORS_MAX_DELAY 64

/** Sensor configuration (scenario keys sensors.*), units as the keys. */
struct sitl_sensors_config {
  double gyro_noise;    ///< sensors.gyro_noise: white-noise std per axis, deg/s (0)
  double gyro_bias[3];  ///< sensors.gyro_bias sets all three (sensors.gyro_bias_p/_q/_r one), deg/s (0)
  double att_noise;     ///< sensors.att_noise: attitude-estimate noise std per angle, deg (0)
  int delay;            ///< sensors.delay: measurement delay, ticks, 0..SITL_SENSORS_MAX_DELAY (0)
  /* issue 23: gyro vibration at a rotor harmonic (off when vib_amp = 0) */
  double vib_amp;       ///< sensors.vib_amp: vibration amplitude per axis, deg/s, >= 0 (0)
  double vib_hz;        ///< sensors.vib_hz: vibration frequency, Hz, >= 0 (0)
  double vib_phase;     ///< sensors.vib_phase: phase of the p axis at t = 0, deg (0)
};

/** Fault configuration (scenario keys fault.*), units as the keys; all off by default. */
struct sitl_faults {
  int rotor;              ///< fault.rotor: 1..4, 0 = none (0)
  double rotor_eff;       ///< fault.rotor_eff: efficiency after the fault, 0..1 (0.7)
  double rotor_t;         ///< fault.rotor_t: s (0)
  double gyro_step[3];    ///< fault.gyro_step sets all three (fault.gyro_step_p/_q/_r one), deg/s (0)
  double gyro_step_t;     ///< fault.gyro_step_t: s (0)
  int stale_ticks;        ///< fault.stale_ticks: ticks, >= 0 (0 = none)
  double stale_t;         ///< fault.stale_t: s (0)
  double spike_amp;       ///< fault.spike_amp: deg/s added to p, q, r for one tick (0 = none)
  double spike_t;         ///< fault.spike_t: s (0)
  double spike_period;    ///< fault.spike_period: s, 0 = once (0)
  int nan_ticks;          ///< fault.nan_ticks: ticks, >= 0 (0 = none)
  double nan_t;           ///< fault.nan_t: s (0)
  /* issue 23: rotor lag slower than every controller's model */
  double lag_scale;       ///< fault.lag_scale: the plant's rotor lag is lag_scale x plant.motor_tau, > 0 (1)
};

/** Flags of struct sitl_measurement.flags: which fault touched this sample. */
#define SITL_MEAS_STALE (1u << 0) ///< frozen output (stale fault)
#define SITL_MEAS_SPIKE (1u << 1) ///< gyro spike added
#define SITL_MEAS_NAN   (1u << 2) ///< attitude is NaN (estimator fault)
#define SITL_MEAS_GYRO_STEP (1u << 3) ///< gyro bias step active

/** One tick's measurement, SI (rad, rad/s). */
struct sitl_measurement {
  double eul[3];    ///< attitude estimate phi, theta, psi, rad (NaN under the NaN fault)
  double pqr[3];    ///< gyro p, q, r, rad/s
  unsigned flags;   ///< SITL_MEAS_* bits
};

/** Sensor model state. */
struct sitl_sensors {
  struct sitl_sensors_config c;  ///< configuration
  struct sitl_faults f;          ///< faults
  double dt;                     ///< control period, s
  long n;                        ///< index of the next tick to sample
  int slot;                      ///< n % (SITL_SENSORS_MAX_DELAY + 1), the ring buffer's slot of tick n
  long n_stale, n_nan, n_spike, n_step; ///< first ticks of the fault windows (-1 = none)
  long spike_every;              ///< spike period in ticks (0 = once)
  double buf_eul[SITL_SENSORS_MAX_DELAY + 1][3]; ///< ring buffer of true attitudes
  double buf_pqr[SITL_SENSORS_MAX_DELAY + 1][3]; ///< ring buffer of true body rates
  struct sitl_measurement last;  ///< last output (held by the stale fault)
  struct sitl_measurement frozen; ///< output held during the stale window
  struct sitl_rng rng_gyro;      ///< gyro noise stream
  struct sitl_rng rng_att;       ///< attitude noise stream
};

/** All off (zero noise, bias, delay). */
void sitl_sensors_config_default(struct sitl_sensors_config *c);

/** No fault; rotor_eff 0.7 so that setting fault.rotor alone gives the 70 %; lag_scale 1. */
void sitl_faults_default(struct sitl_faults *f);

/** @return 0, or -1 with a message naming the key (noise >= 0, 0 <= delay <= 64, vib_amp >= 0, vib_hz >= 0, finite). */
int sitl_sensors_config_validate(const struct sitl_sensors_config *c, char *err, size_t n);

/** @return 0, or -1 with a message naming the key (rotor 0..4, 0 <= rotor_eff <= 1, times >= 0, ticks >= 0, period >= 0, 0 < lag_scale <= 100). */
int sitl_faults_validate(const struct sitl_faults *f, char *err, size_t n);

/** true when no sensor effect and no fault is configured (part of the ideal-case test). */
bool sitl_sensors_is_ideal(const struct sitl_sensors_config *c, const struct sitl_faults *f);

/**
 * Initialise with the control period dt > 0 and the run seed.
 * @return 0, or -1 with err filled.
 */
int sitl_sensors_init(struct sitl_sensors *s, const struct sitl_sensors_config *c,
                      const struct sitl_faults *f, double dt, uint64_t seed, char *err, size_t n);

/**
 * Measure tick s->n (then s->n advances): truth in, measurement out.
 * @param eul  true attitude at t = n dt, rad
 * @param pqr  true body rates at t, rad/s
 */
void sitl_sensors_sample(struct sitl_sensors *s, const double eul[3], const double pqr[3],
                         struct sitl_measurement *out);

/** Efficiency of rotor i (0-based) at time t under the faults (1 when unaffected). */
double sitl_faults_rotor_eff(const struct sitl_faults *f, double t, int i);

/** Set the plant's rotor efficiencies for time t (call at the start of every tick). */
void sitl_faults_apply_plant(const struct sitl_faults *f, double t, struct sitl_plant *pl);

/** First tick index n with n dt >= t0 - 1e-9 (t0 >= 0, dt > 0). */
long sitl_time_to_tick(double t0, double dt);

#ifdef __cplusplus
}
#endif

#endif /* SITL_SENSORS_H */
