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
 * @file tests/sitl/test_mc_csv.c
 * @brief smc_mc's runs CSV: header and rows from one column table
 *        (sw/sitl/mc/mc_csv.c), the same mechanism as the tick log.
 */

#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mc.h"

static size_t fields_of(const char *line)
{
  size_t n = 1;
  for (const char *p = line; *p != '\0' && *p != '\n'; p++) {
    n += (*p == ',');
  }
  return n;
}

/* The k-th (0-based) field of line into buf. */
static void field(const char *line, size_t k, char *buf, size_t len)
{
  for (size_t i = 0; i < k && line != NULL; i++) {
    line = strchr(line, ',');
    line = (line != NULL) ? line + 1 : NULL;
  }
  ck_assert_ptr_nonnull(line);
  size_t n = strcspn(line, ",\n");
  ck_assert_uint_lt(n, len);
  memcpy(buf, line, n);
  buf[n] = '\0';
}

START_TEST(t_header_and_rows_agree)
{
  size_t n = 0;
  const struct sitl_col *cols = mc_csv_columns(&n);
  const char *hdr = mc_csv_header();
  char row[MC_ROW_LEN], f[64];
  struct mc_draw d = { 42u, 0.01, 0.02, 0.03, -0.001, 1e-5, 2e-7, 0.05, 3.0, 1.5, 1.0 };
  struct sitl_metrics m;
  memset(&m, 0, sizeof m);
  m.axis[0].settling_time_s = NAN;
  m.chattering = INFINITY;
  m.bad_input_ticks = 7u;
  m.bad_input_events = 2u;
  ck_assert_ptr_nonnull(cols);
  ck_assert_uint_eq(n, 29);
  ck_assert_uint_eq(fields_of(hdr), n);
  ck_assert(hdr[strlen(hdr) - 1] == '\n');
  for (int rc = SITL_RUN_OK; rc <= SITL_RUN_CONFIG; rc++) {
    ck_assert_int_eq(mc_csv_row(row, sizeof row, "ntsmc", 12, &d, rc, &m), 0);
    ck_assert_uint_eq(fields_of(row), n);
    ck_assert(row[strlen(row) - 1] == '\n');
    /* the key reader finds the column the table calls "diverged" */
    char law[32];
    long run = -1;
    int div = -1;
    ck_assert_int_eq(mc_csv_row_key(row, law, sizeof law, &run, &div), 0);
    ck_assert_str_eq(law, "ntsmc");
    ck_assert_int_eq(run, 12);
    ck_assert_int_eq(div, rc == SITL_RUN_DIVERGED);
    for (size_t k = 0; k < n; k++) {
      field(hdr, k, f, sizeof f);
      ck_assert_str_eq(f, cols[k].name);
      if (strcmp(cols[k].name, "diverged") == 0) {
        field(row, k, f, sizeof f);
        ck_assert_int_eq(atoi(f), div);
      }
    }
  }
  /* NaN and inf are empty fields; a refused configuration has no metrics. */
  ck_assert_int_eq(mc_csv_row(row, sizeof row, "smc", 0, &d, SITL_RUN_OK, &m), 0);
  ck_assert(strstr(row, ",ok,0,0,0,0,0,0,0,0,,0,0,,0,7,2\n") != NULL);
  ck_assert_int_eq(mc_csv_row(row, sizeof row, "smc", 0, &d, SITL_RUN_CONFIG, &m), 0);
  ck_assert(strstr(row, ",config,0,,,,,,,,,,,,,,\n") != NULL);
  ck_assert_int_eq(mc_csv_row(row, 20, "smc", 0, &d, SITL_RUN_OK, &m), -1);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("mc_csv");
  TCase *tc = tcase_create("columns");
  tcase_add_test(tc, t_header_and_rows_agree);
  suite_add_tcase(s, tc);
  SRunner *sr = srunner_create(s);
  srunner_run_all(sr, CK_NORMAL);
  const int failed = srunner_ntests_failed(sr);
  srunner_free(sr);
  return failed == 0 ? 0 : 1;
}
