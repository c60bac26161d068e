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
 * @file tests/golden/golden_cases.h
 * @brief Golden vectors of the airborne core: a fixed, seeded set of cases
 *        (configuration, controller history, input, mixer request) run
 *        through smc_step and smc_mixer_run. Shared by the generator
 *        (golden_gen, host) and the test (test_golden, host and target).
 *
 * Every input is drawn from an integer PRNG and turned into floats with
 * exact operations (24-bit integers scaled by powers of two, one rounding
 * per affine map, no contraction), so the inputs are bit-identical on
 * every IEEE-754 machine; an FNV-1a hash of all inputs is stored in the
 * golden file and checked by the test before any output is compared.
 */

#ifndef GOLDEN_CASES_H
#define GOLDEN_CASES_H

#include <stddef.h>
#include <stdint.h>

#include "smc_controller.h"
#include "smc_mixer.h"

#define GOLDEN_MAGIC "SMCGOLD1"
#define GOLDEN_VERSION 3u
/** Cases 0 .. GOLDEN_CASES_PAPER - 1: the paper's laws and SVNTSMC_FA (the
 *  set of version 1; their outputs were regenerated once with the float
 *  kernels of issue 11, smc_fmath.h); the rest: the observer laws. */
#define GOLDEN_CASES_PAPER 10000u
/** Cases GOLDEN_CASES_PAPER .. GOLDEN_CASES_DOB_END - 1: the observer laws
 *  (version 2); GOLDEN_CASES_DOB_END .. GOLDEN_CASES - 1: the incremental
 *  laws ismc and intsmc (version 3; the cases before them, their inputs and
 *  their outputs are those of version 2, word for word). */
#define GOLDEN_CASES_DOB_END 12000u
#define GOLDEN_CASES 13000u
#define GOLDEN_SEED 0x51d3c0deu

/** Outputs of one case, all 32-bit words (floats stored by bit pattern). */
struct golden_rec {
  /* smc_step */
  float u[3], sigma[3], f[3], fdot[3], e[3], edot[3];
  uint32_t status;
  /* smc_mixer_run */
  float ubar[4], T[4], omega[4];
  int32_t cmd[4];
  float mu[4];
  float omr, yaw_scale, rp_scale;
  uint32_t flags;
  /* smc_step again (version 2): the observer laws' estimate */
  float dhat[3];
};

#define GOLDEN_WORDS ((uint32_t)(sizeof(struct golden_rec) / 4u))

/** Kinds of word in a record. */
enum golden_kind { GOLDEN_FLOAT, GOLDEN_INT, GOLDEN_BITS };

/** One output field of struct golden_rec. */
struct golden_field {
  const char *name;
  size_t offset; ///< in words
  size_t count;
  enum golden_kind kind;
};

extern const struct golden_field golden_fields[];
extern const size_t golden_field_count;

/** Case scenarios (recorded tick). */
enum golden_scenario {
  GOLDEN_ARM_TICK = 0, ///< first tick after smc_enter: every axis arms
  GOLDEN_AGED_TICK,    ///< ordinary tick, slope armed a random number of ticks ago
  GOLDEN_REARM_TICK,   ///< a setpoint step re-arms some axes
  GOLDEN_BAD_TICK,     ///< bad input after a valid tick: hold
  GOLDEN_SCENARIOS
};

/** The law case k flies (a function of k alone: cases 0.. cycle through the
 *  paper's laws, then the observer laws, then the incremental laws). */
enum smc_law golden_case_law(uint32_t k);

/** Run case k and fill its record; *input_hash is updated with every input used. */
void golden_run_case(uint32_t k, struct golden_rec *rec, uint32_t *input_hash);

/** FNV-1a offset basis. */
#define GOLDEN_HASH_INIT 2166136261u

/** Serialise a record to little-endian bytes (GOLDEN_WORDS * 4). */
void golden_rec_to_bytes(const struct golden_rec *rec, unsigned char *bytes);
/** Parse a record from little-endian bytes. */
void golden_rec_from_bytes(const unsigned char *bytes, struct golden_rec *rec);

#endif /* GOLDEN_CASES_H */
