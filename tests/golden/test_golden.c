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
 *        compare every output field with the committed host outputs.
 *
 * Prints, per field, how many values differ and the largest absolute,
 * relative and ulp difference. Asserts:
 *  - the inputs are bit-identical (hash stored in the file);
 *  - every output is finite (CONTROL_SPEC 6);
 *  - on the host: every word equal (same code, same glibc, same ISA);
 *  - on the target: status and mixer flags identical; every float within
 *    GOLDEN_TARGET_ULP (2) ulp of the host value, or within 2^-23 times the
 *    field's largest magnitude (one rounding of the largest value: a 1-ulp
 *    change of a libm result before a cancellation); commands
 *    within one count. Why any difference at all: the x86-64 glibc picks
 *    FMA variants of powf/sinf/cosf/sincosf at run time (ifunc), the armhf
 *    glibc has no FMA; both are the same double-precision algorithms, so a
 *    float result can only differ when the exact value lies next to a
 *    rounding boundary (see docs/PERFORMANCE.md for what was measured).
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"

#include "golden_cases.h"

#ifndef GOLDEN_FILE
#error "GOLDEN_FILE must name the committed golden file"
#endif
#ifndef GOLDEN_ON_TARGET
#define GOLDEN_ON_TARGET 0
#endif

/** Target bounds (see the file comment and docs/PERFORMANCE.md). */
#define GOLDEN_TARGET_ULP 2
#define GOLDEN_TARGET_ABS_FLOOR 0x1p-23f /* times the field's largest magnitude: one rounding of it */

static uint32_t rd_u32(const unsigned char *b)
{
  return (uint32_t)b[0] | ((uint32_t)b[1] << 8) | ((uint32_t)b[2] << 16) | ((uint32_t)b[3] << 24);
}

/** Distance in units in the last place between two finite floats. */
static uint32_t golden_ulp(float a, float b)
{
  int32_t ia, ib;
  memcpy(&ia, &a, 4);
  memcpy(&ib, &b, 4);
  /* map sign-magnitude to a monotonic integer line */
  if (ia < 0) {
    ia = (int32_t)(0x80000000u - (uint32_t)ia);
  }
  if (ib < 0) {
    ib = (int32_t)(0x80000000u - (uint32_t)ib);
  }
  const int64_t d = (int64_t)ia - (int64_t)ib;
  return (uint32_t)(d < 0 ? -d : d);
}

struct golden_stats {
  uint32_t n, differ, beyond;
  double max_abs, max_rel, scale;
  uint32_t max_ulp;
  uint32_t worst_case;
};

START_TEST(test_golden_vectors)
{
  FILE *f = fopen(GOLDEN_FILE, "rb");
  ck_assert_msg(f != NULL, "cannot open %s", GOLDEN_FILE);
  unsigned char head[24];
  ck_assert_uint_eq(fread(head, 1, sizeof(head), f), sizeof(head));
  ck_assert_msg(memcmp(head, GOLDEN_MAGIC, 8) == 0, "%s is not a golden file", GOLDEN_FILE);
  ck_assert_uint_eq(rd_u32(head + 8), GOLDEN_VERSION);
  const uint32_t n_cases = rd_u32(head + 12);
  ck_assert_uint_eq(n_cases, GOLDEN_CASES);
  ck_assert_msg(rd_u32(head + 16) == GOLDEN_WORDS,
                "record layout changed (%u words in file, %u now): regenerate with golden_gen",
                rd_u32(head + 16), GOLDEN_WORDS);
  const uint32_t file_hash = rd_u32(head + 20);

  static struct golden_rec ref[GOLDEN_CASES], got[GOLDEN_CASES];
  static unsigned char buf[GOLDEN_WORDS * 4u];
  for (uint32_t k = 0; k < n_cases; k++) {
    ck_assert_uint_eq(fread(buf, 1, sizeof(buf), f), sizeof(buf));
    golden_rec_from_bytes(buf, &ref[k]);
  }
  fclose(f);

  uint32_t hash = GOLDEN_HASH_INIT;
  for (uint32_t k = 0; k < n_cases; k++) {
    golden_run_case(k, &got[k], &hash);
  }
  ck_assert_msg(hash == file_hash,
                "inputs differ from the ones the golden file was made from (hash %08x, file %08x): "
                "the generator is not bit-reproducible here, or it changed (regenerate)",
                hash, file_hash);

  int failures = 0;
  printf("golden: %u cases, %s, bounds: %s\n", n_cases, GOLDEN_ON_TARGET ? "target" : "host",
         GOLDEN_ON_TARGET ? "floats <= 2 ulp or <= 2^-23 x field scale, cmd <= 1, bits equal"
                          : "every word equal");
  for (size_t fi = 0; fi < golden_field_count; fi++) {
    const struct golden_field *fd = &golden_fields[fi];
    struct golden_stats st;
    memset(&st, 0, sizeof(st));
    /* field scale: largest host magnitude, for the absolute floor */
    for (uint32_t k = 0; k < n_cases; k++) {
      const float *rf = (const float *)(const void *)&ref[k] + fd->offset;
      for (size_t j = 0; j < fd->count && fd->kind == GOLDEN_FLOAT; j++) {
        if ((double)fabsf(rf[j]) > st.scale) {
          st.scale = (double)fabsf(rf[j]);
        }
      }
    }
    for (uint32_t k = 0; k < n_cases; k++) {
      const uint32_t *rw = (const uint32_t *)(const void *)&ref[k] + fd->offset;
      const uint32_t *gw = (const uint32_t *)(const void *)&got[k] + fd->offset;
      for (size_t j = 0; j < fd->count; j++) {
        st.n++;
        if (rw[j] == gw[j]) {
          continue;
        }
        st.differ++;
        bool ok;
        if (fd->kind == GOLDEN_FLOAT) {
          float a, b;
          memcpy(&a, &rw[j], 4);
          memcpy(&b, &gw[j], 4);
          ck_assert_msg(isfinite(a) && isfinite(b), "case %u %s[%zu]: non-finite output %g / %g",
                        k, fd->name, j, (double)a, (double)b);
          const double ad = fabs((double)a - (double)b);
          const double mag = fmax(fabs((double)a), fabs((double)b));
          const double rel = (mag > 0.0) ? ad / mag : 0.0;
          const uint32_t ulp = golden_ulp(a, b);
          if (ad > st.max_abs) {
            st.max_abs = ad;
            st.worst_case = k;
          }
          st.max_rel = fmax(st.max_rel, rel);
          st.max_ulp = ulp > st.max_ulp ? ulp : st.max_ulp;
          ok = GOLDEN_ON_TARGET &&
               (ulp <= GOLDEN_TARGET_ULP || ad <= (double)GOLDEN_TARGET_ABS_FLOOR * st.scale);
        } else if (fd->kind == GOLDEN_INT) {
          const double ad = fabs((double)(int32_t)rw[j] - (double)(int32_t)gw[j]);
          st.max_abs = fmax(st.max_abs, ad);
          ok = GOLDEN_ON_TARGET && ad <= 1.0;
        } else {
          ok = false; /* status bits and flags: decisions must agree */
        }
        if (!ok) {
          st.beyond++;
          if (st.beyond <= 3u) {
            printf("golden:   beyond bound: case %u %s[%zu] host %08x got %08x\n", k, fd->name, j,
                   rw[j], gw[j]);
          }
        }
      }
    }
    printf("golden field=%-9s n=%5u differ=%4u max_abs=%.3g max_rel=%.3g max_ulp=%u beyond=%u\n",
           fd->name, st.n, st.differ, st.max_abs, st.max_rel, st.max_ulp, st.beyond);
    failures += (int)st.beyond;
  }
  /* The host outputs themselves are sane: finite everywhere. */
  for (uint32_t k = 0; k < n_cases; k++) {
    const float *rf = (const float *)(const void *)&ref[k];
    for (size_t fi = 0; fi < golden_field_count; fi++) {
      for (size_t j = 0; j < golden_fields[fi].count && golden_fields[fi].kind == GOLDEN_FLOAT; j++) {
        ck_assert_msg(isfinite(rf[golden_fields[fi].offset + j]), "case %u: non-finite %s", k,
                      golden_fields[fi].name);
      }
    }
  }
  fflush(stdout);
  ck_assert_msg(failures == 0, "%d output values beyond their bounds (see the table above)", failures);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("golden");
  TCase *tc = tcase_create("vectors");
  tcase_set_timeout(tc, 600);
  tcase_add_test(tc, test_golden_vectors);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
