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
 * @file tests/golden/test_golden.c
 * @brief Host/target agreement of the core: recompute the golden cases and
 *        compare their hashes, per law and output field, with the committed
 *        table (golden_hashes.txt, written from the x86-64 host's outputs).
 *
 * Asserts:
 *  - every output is finite (CONTROL_SPEC 6);
 *  - the inputs are bit-identical (their hash in the table);
 *  - every law's every output field is bit-identical to the host's: on the
 *    host, under ASan+UBSan (-O0) and on the Cortex-A8 under qemu alike. A
 *    failure names the law and the fields that moved; golden_gen OUT.bin
 *    (built in every build) writes the records themselves for a comparison.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"

#include "golden_cases.h"
#include "golden_hashes.h"

#ifndef GOLDEN_TABLE
#error "GOLDEN_TABLE must name the committed hash table"
#endif
#ifndef GOLDEN_ON_TARGET
#define GOLDEN_ON_TARGET 0
#endif

START_TEST(test_golden_vectors)
{
  static struct golden_rec got[GOLDEN_CASES];
  static struct golden_table want, have;
  char err[300];
  ck_assert_msg(golden_table_read(GOLDEN_TABLE, &want, err, sizeof err) == 0, "%s", err);

  uint32_t hash = GOLDEN_HASH_INIT;
  for (uint32_t k = 0; k < GOLDEN_CASES; k++) {
    golden_run_case(k, &got[k], &hash);
  }
  /* The outputs are sane: finite everywhere. */
  for (uint32_t k = 0; k < GOLDEN_CASES; k++) {
    const float *rf = (const float *)(const void *)&got[k];
    for (size_t fi = 0; fi < golden_field_count; fi++) {
      for (size_t j = 0; j < golden_fields[fi].count && golden_fields[fi].kind == GOLDEN_FLOAT; j++) {
        CK_REQUIRE(isfinite(rf[golden_fields[fi].offset + j]), "case %u: non-finite %s", k,
                   golden_fields[fi].name);
      }
    }
  }
  golden_table_of(got, hash, &have);
  const unsigned diff = golden_table_compare(&want, &have, stdout);
  printf("golden: %u cases (%u laws x %u fields) on the %s: %s\n", GOLDEN_CASES, (unsigned)SMC_LAW_COUNT,
         GOLDEN_FIELDS, GOLDEN_ON_TARGET ? "target" : "host", diff == 0 ? "bit-identical to the table" : "DIFFER");
  fflush(stdout);
  ck_assert_msg(diff == 0, "%u law/field hashes differ from %s (see above)", diff, GOLDEN_TABLE);
}
END_TEST

/* The table is not a test that cannot fail: one flipped bit of one output moves its law's hash. */
START_TEST(test_golden_detects_one_bit)
{
  static struct golden_rec got[GOLDEN_CASES]; /* all zero: the table's grouping, not the core, is tested */
  static struct golden_table a, b;
  const uint32_t hash = GOLDEN_HASH_INIT;
  golden_table_of(got, hash, &a);
  const uint32_t k = GOLDEN_CASES - 1u; /* an incremental-law case */
  uint32_t w;
  memcpy(&w, &got[k].dhat[2], 4);
  w ^= 1u;
  memcpy(&got[k].dhat[2], &w, 4);
  golden_table_of(got, hash, &b);
  FILE *devnull = fopen("/dev/null", "w");
  ck_assert_ptr_nonnull(devnull);
  ck_assert_uint_eq(golden_table_compare(&a, &b, devnull), 1u);
  fclose(devnull);
  for (unsigned l = 0; l < SMC_LAW_COUNT; l++) {
    for (unsigned f = 0; f < GOLDEN_FIELDS; f++) {
      const int moved = a.law[l].field[f] != b.law[l].field[f];
      CK_REQUIRE(moved == (l == (unsigned)golden_case_law(k) && strcmp(golden_fields[f].name, "dhat") == 0),
                 "law %s field %s: moved %d", golden_law_name((enum smc_law)l), golden_fields[f].name, moved);
    }
  }
}
END_TEST

static Suite *golden_suite(void)
{
  Suite *s = suite_create("golden");
  TCase *tc = tcase_create("vectors");
  tcase_set_timeout(tc, 600);
  tcase_add_test(tc, test_golden_vectors);
  tcase_add_test(tc, test_golden_detects_one_bit);
  suite_add_tcase(s, tc);
  return s;
}

int main(void)
{
  return test_run_suite(golden_suite());
}
