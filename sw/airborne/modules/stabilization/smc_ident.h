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
 * @file modules/stabilization/smc_ident.h
 * @brief Identification manoeuvre (docs/TUNING.md section 1):
 *        a per-axis pseudo-random binary torque sequence added to the
 *        attitude-hold torques, bounded in angle and rate, aborting to plain
 *        hold on any bound or bad input.
 *
 * Why a PRBS: its spectrum is flat from 1 / (127 bit) up to about
 * 0.44 / bit, so one 2.5 s sequence with 20 ms bits excites the band where
 * the inertia dominates (above the attitude loop) and the rotor lag's corner
 * (1 / (2 pi motor_tau), 3 to 16 Hz for 10 to 50 ms) at once, with the
 * smallest peak torque for its energy (crest factor 1); a doublet puts its
 * energy at one frequency, a chirp needs a longer run for the same band.
 * The sequence is a 7-bit maximal-length LFSR (x^7 + x^6 + 1), restarted at
 * every axis, so the manoeuvre is the same bit for bit on every flight.
 *
 * C99 float, no Paparazzi header, no heap, all state in the struct.
 */

#ifndef SMC_IDENT_H
#define SMC_IDENT_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stdint.h>

/** Period of the maximal-length 7-bit sequence. */
#define SMC_IDENT_PRBS_PERIOD 127u

/** Phase of the manoeuvre. */
enum smc_ident_phase {
  SMC_IDENT_IDLE = 0,     ///< not started: no excitation
  SMC_IDENT_RUNNING = 1,  ///< exciting axis smc_ident.axis (or resting before it)
  SMC_IDENT_DONE = 2,     ///< every axis done: no excitation
  SMC_IDENT_ABORTED = 3   ///< a bound or a bad input stopped it: no excitation
};

/** Why it aborted (smc_ident.abort). */
enum smc_ident_abort {
  SMC_IDENT_ABORT_NONE = 0,
  SMC_IDENT_ABORT_INPUT = 1,  ///< a non-finite attitude or rate
  SMC_IDENT_ABORT_ANGLE = 2,  ///< |phi|, |theta| or |psi - psi_start| over angle_max
  SMC_IDENT_ABORT_RATE = 3    ///< |p|, |q| or |r| over rate_max
};

/** The manoeuvre's parameters (checked by smc_ident_init). */
struct smc_ident_config {
  float amp[3];         ///< excitation torque per axis, N m, in [0, 1]; 0 skips the axis
  uint16_t bit_ticks;   ///< ticks per PRBS bit, 1..1000
  uint16_t n_bits;      ///< bits per axis, 1..4 * 127
  uint16_t rest_ticks;  ///< plain hold before each axis and after the last, 0..10000
  float angle_max;      ///< abort bound on |phi|, |theta|, |psi - psi at start|, rad, (0, 1.2]
  float rate_max;       ///< abort bound on |p|, |q|, |r|, rad/s, (0, 20]
};

/** The manoeuvre's state. */
struct smc_ident {
  struct smc_ident_config cfg;
  uint8_t phase;     ///< enum smc_ident_phase
  uint8_t abort;     ///< enum smc_ident_abort
  int8_t axis;       ///< axis being excited (0 roll, 1 pitch, 2 yaw), -1 = final rest
  uint8_t lfsr;      ///< PRBS register (never 0)
  uint16_t bit;      ///< bits done on this axis
  uint16_t tick;     ///< ticks into the current bit or rest
  uint8_t resting;   ///< 1 while in the rest before an axis (or the final one)
  float psi0;        ///< yaw at the start (the yaw bound is relative to it)
  float exc[3];      ///< this tick's excitation torque, N m
};

/** Check cfg and set s idle. @return 0, or -1 (s idle with no axis: never excites). */
int smc_ident_init(struct smc_ident *s, const struct smc_ident_config *cfg);

/** Start (or restart) the manoeuvre; ignored when no axis has an amplitude. */
void smc_ident_start(struct smc_ident *s, float psi);

/** Stop: plain hold from the next tick (phase back to idle). */
void smc_ident_stop(struct smc_ident *s);

/**
 * One control tick: checks the bounds on the measured attitude (rad) and
 * body rates (rad/s), then writes this tick's excitation torque to exc
 * (zero unless running) and advances the sequence.
 * @return the phase after this tick.
 */
uint8_t smc_ident_step(struct smc_ident *s, const float att[3], const float rates[3], float exc[3]);

/** Ticks of the whole manoeuvre for cfg (0 when no axis has an amplitude). */
uint32_t smc_ident_total_ticks(const struct smc_ident_config *cfg);

#ifdef __cplusplus
}
#endif

#endif /* SMC_IDENT_H */
