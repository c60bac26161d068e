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
 * @file tests/golden/golden_hashes.h
 * @brief The golden vectors as committed hashes (tests/golden/golden_hashes.txt):
 *        one FNV-1a 64 per law and output field, so that a change names the
 *        law and the field that moved; the input hash; and the SHA-256 of the
 *        whole golden file, which golden_gen writes at build time.
 *
 * golden_gen OUT.bin --hashes FILE writes the table from the host's outputs
 * (golden_regen.cmake then appends the file's SHA-256);
 * test_golden (host, ASan, Cortex-A8 under qemu) recomputes every case and
 * compares its hashes with the committed ones: bit-identical or failed.
 */

#ifndef GOLDEN_HASHES_H
#define GOLDEN_HASHES_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "golden_cases.h"

/** Output fields of struct golden_rec (golden_fields[]). */
#define GOLDEN_FIELDS 17u

/** One group: the cases of one law. */
struct golden_group {
  uint32_t cases;                 ///< how many cases fly the law
  uint64_t field[GOLDEN_FIELDS];  ///< FNV-1a 64 of the field's words (little-endian), in case order
};

/** Every law's group, and the input hash. */
struct golden_table {
  uint32_t n_cases, words, input_hash;
  struct golden_group law[SMC_LAW_COUNT];
  char file_sha256[65]; ///< of the golden file ("" when not read from a table)
};

/** Name of core law law ("smc", ... as the SITL registry calls it). */
const char *golden_law_name(enum smc_law law);

/** The table of the records recs[0..GOLDEN_CASES-1] and their input hash. */
void golden_table_of(const struct golden_rec *recs, uint32_t input_hash, struct golden_table *t);

/** Write t as the committed text (all but the file line). @return 0, or -1 on a write error. */
int golden_table_write(const struct golden_table *t, FILE *fp);

/**
 * Read a committed table. @return 0, or -1 with a one-line reason in err
 * naming the file and the line.
 */
int golden_table_read(const char *path, struct golden_table *t, char *err, size_t errlen);

/**
 * Compare got with the committed want: the case count, record layout and
 * input hash, then every law's fields. Prints one line per difference to
 * out ("golden: law ntsmc_dob moved: dhat, u (2000 cases)").
 * @return the number of differences (0: bit-identical).
 */
unsigned golden_table_compare(const struct golden_table *want, const struct golden_table *got, FILE *out);

#endif /* GOLDEN_HASHES_H */
