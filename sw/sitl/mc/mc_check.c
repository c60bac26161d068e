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
 * @file sw/sitl/mc/mc_check.c
 * @brief A row read back by --resume or --merge, checked against what the
 *        campaign writes at its place (docs/SCALING.md section 2):
 *        - the field count is the header's and the line holds no NUL byte;
 *        - every column the run's draw fixes (law, run, seed, the drawn plant
 *          and environment, and whatever later columns depend only on them)
 *          is byte-equal to a fresh draw's, recomputed from (seed, run);
 *        - every column the result fills is a number, integer or word in the
 *          exact form the program writes (%.9g, %llu, the status words),
 *          consistent with the status (a refused configuration has no
 *          metrics, "diverged" agrees with the status);
 *        - the crc32 field is the CRC-32 of the bytes before it.
 *        Which columns are fixed is found from the column table itself: a
 *        column whose text is the same for very different results is fixed
 *        by the draw, so new columns are checked without a list here. The
 *        results (and, without a draw, the draws) tried are byte patterns:
 *        a column accessor must take any value of its inputs (no table
 *        indexed by a stored integer without a bounds check).
 */

#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "mc.h"

#define NVAR 6           /* 3 result patterns x (1 draw, or 2 draw patterns when the draw is unknown) */
#define CELL_LEN 128
#define FIELD_MAX 512    /* more fields than any table will have: the count is checked first */

/* The outcome of a run, every one the CSV can show. */
static const int run_kinds[] = { SITL_RUN_OK, SITL_RUN_DIVERGED, SITL_RUN_CONFIG };

static void g_cell(const void *r, int k, struct sitl_cell *c)
{
  (void)k;
  *c = *(const struct sitl_cell *)r;
}

/* A cell as the CSV writes it (no '\n'). */
static void cell_text(const struct sitl_cell *cell, char *buf, size_t len)
{
  const struct sitl_col col = { "", "", g_cell, 0 };
  if (sitl_cols_row(&col, 1u, cell, SITL_NONFINITE_EMPTY, buf, len) == 0) {
    buf[strcspn(buf, "\n")] = '\0';
  }
}

/* Results and draws far apart: a column equal for all of them does not depend on them. */
struct patterns {
  struct sitl_metrics m[3];
  struct mc_draw d[2];
};

static void patterns_init(struct patterns *p)
{
  struct sitl_metrics *m = p->m;
  struct mc_draw *d = p->d;
  memset(&m[0], 0, sizeof m[0]);
  memset(&m[1], 0x3f, sizeof m[1]); /* doubles ~ 4.8e-4, integers ~ 1.06e9 */
  memset(&m[2], 0xc1, sizeof m[2]); /* doubles ~ -5.6e6 */
  for (int k = 0; k < 3; k++) {
    m[k].law[0] = m[k].plant[0] = m[k].reason[0] = '\0';
  }
  memset(&d[0], 0, sizeof d[0]);
  memset(&d[1], 0x3f, sizeof d[1]);
}

static struct patterns pats;

static void pats_init(void)
{
  patterns_init(&pats);
}

/* f is the exact text a result cell of this kind can have. */
static int form_ok(const char *f, const struct sitl_cell *kind, char (*var)[CELL_LEN], int nvar)
{
  char buf[CELL_LEN], *end = NULL;
  struct sitl_cell c = *kind;
  errno = 0;
  if (kind->kind == SITL_CELL_TEXT) {
    for (int v = 0; v < nvar; v++) {
      if (strcmp(f, var[v]) == 0) {
        return 1;
      }
    }
    return 0;
  }
  if (kind->kind == SITL_CELL_NUM) {
    if (f[0] == '\0') {
      return 1; /* NaN and infinities are written empty */
    }
    c.num = strtod(f, &end);
    if (end == f || *end != '\0' || !isfinite(c.num)) {
      return 0;
    }
  } else {
    if (f[0] < '0' || f[0] > '9') {
      return 0;
    }
    c.u = strtoull(f, &end, 10);
    if (*end != '\0' || errno == ERANGE) {
      return 0;
    }
  }
  cell_text(&c, buf, sizeof buf);
  return strcmp(buf, f) == 0;
}

/*
 * What the full check found for (draw known?, run kind, column): 0 not yet
 * seen, 1 fixed by the draw, 2 filled by the result. A shortcut only: a
 * field that does not pass quick_ok gets the full check, so a class learnt
 * on another row can make a check faster, never refuse a good row. (Rows
 * are checked by the main thread alone: --resume and --merge.)
 */
static unsigned char col_class[2][3][FIELD_MAX];

/* 1 when field f of column i passes the check with one cell instead of six. */
static int quick_ok(size_t i, const char *f, const struct mc_row_want *w, size_t r, const struct patterns *p)
{
  const unsigned char cls = col_class[w->draw != NULL][r][i];
  struct sitl_cell cell;
  char t[CELL_LEN];
  if (cls == 0u) {
    return 0;
  }
  mc_csv_cell(i, w->law, w->run, w->draw != NULL ? w->draw : &p->d[0], run_kinds[r], &p->m[0], &cell);
  if (cls == 1u) {
    cell_text(&cell, t, sizeof t);
    return strcmp(f, t) == 0;
  }
  return cell.kind != SITL_CELL_TEXT && form_ok(f, &cell, NULL, 0);
}

/* Column i against the variants of run kind r; 0 or -1 with err set. */
static int check_col(size_t i, const char *f, const struct mc_row_want *w, size_t r, const struct patterns *p,
                     char *err, size_t errlen)
{
  const int rc = run_kinds[r];
  const struct sitl_metrics *m = p->m;
  const struct mc_draw *d = p->d;
  char var[NVAR][CELL_LEN];
  struct sitl_cell cell[NVAR];
  int nvar = 0, fixed = 1;
  size_t ncols = 0u;
  const struct sitl_col *cols = mc_csv_columns_for(w->fault_cols, &ncols);
  for (int dk = 0; dk < (w->draw != NULL ? 1 : 2); dk++) {
    for (int mk = 0; mk < 3; mk++, nvar++) {
      mc_csv_cell(i, w->law, w->run, w->draw != NULL ? w->draw : &d[dk], rc, &m[mk], &cell[nvar]);
      cell_text(&cell[nvar], var[nvar], sizeof var[nvar]);
      fixed &= (strcmp(var[nvar], var[0]) == 0);
    }
  }
  col_class[w->draw != NULL][r][i] = fixed ? 1u : 2u;
  if (fixed ? strcmp(f, var[0]) == 0 : form_ok(f, &cell[0], var, nvar)) {
    return 0;
  }
  if (fixed) {
    snprintf(err, errlen, "field %zu (%s): '%.40s' where %s run %ld has '%s'", i + 1u, cols[i].name, f, w->law,
             w->run, var[0]);
  } else {
    snprintf(err, errlen, "field %zu (%s): '%.40s' is not a value smc_mc writes there", i + 1u, cols[i].name, f);
  }
  return -1;
}

/* Split the line (copied into buf) at commas; @return the field count. */
static size_t split(const char *line, size_t n, char *buf, size_t len, char *f[FIELD_MAX])
{
  size_t k = 0u;
  if (n >= len) {
    return 0u;
  }
  memcpy(buf, line, n);
  buf[n] = '\0';
  buf[strcspn(buf, "\n")] = '\0';
  f[k++] = buf;
  for (char *p = strchr(buf, ','); p != NULL && k < FIELD_MAX; p = strchr(p + 1, ',')) {
    *p = '\0';
    f[k++] = p + 1;
  }
  return k;
}

/* The result columns under each run kind: the kind that fits, or the error of the one that fits longest. */
static int check_cols(char *f[], size_t ncols, const struct mc_row_want *w, int *diverged, char *err,
                      size_t errlen)
{
  static pthread_once_t once = PTHREAD_ONCE_INIT;
  size_t best = 0u;
  pthread_once(&once, pats_init);
  for (size_t r = 0; r < sizeof run_kinds / sizeof run_kinds[0]; r++) {
    char e[MC_ERR_LEN];
    size_t i = 0u;
    while (i < ncols && (quick_ok(i, f[i], w, r, &pats) || check_col(i, f[i], w, r, &pats, e, sizeof e) == 0)) {
      i++;
    }
    if (i == ncols) {
      *diverged = (run_kinds[r] == SITL_RUN_DIVERGED);
      return 0;
    }
    if (r == 0u || i > best) {
      best = i;
      snprintf(err, errlen, "%s", e);
    }
  }
  return -1;
}

int mc_csv_row_check(const char *line, size_t n, const struct mc_row_want *w, int *diverged, char *err,
                     size_t errlen)
{
  char buf[MC_ROW_LEN], *f[FIELD_MAX];
  size_t ncols = 0u;
  (void)mc_csv_columns_for(w->fault_cols, &ncols);
  if (memchr(line, '\0', n) != NULL) {
    snprintf(err, errlen, "a NUL byte at column %zu", (size_t)((const char *)memchr(line, '\0', n) - line) + 1u);
    return -1;
  }
  const size_t k = split(line, n, buf, sizeof buf, f);
  if (k != ncols + 1u) {
    snprintf(err, errlen, "%s%zu fields, the header has %zu", k == 0u ? "too long a line: " : "", k, ncols + 1u);
    return -1;
  }
  if (check_cols(f, ncols, w, diverged, err, errlen) != 0) {
    return -1;
  }
  const char *crc = f[ncols];
  char want[16];
  for (size_t i = 0; i < ncols; i++) {
    f[i][strlen(f[i])] = ','; /* the commas back, for the checksum of the row's bytes */
  }
  snprintf(want, sizeof want, "%08" PRIx32, mc_crc32(buf, (size_t)(crc - 1 - buf)));
  if (strcmp(crc, want) != 0) {
    snprintf(err, errlen, "field %zu (crc32): '%.20s' is not the checksum of the row (%s): edited or corrupted",
             ncols + 1u, crc, want);
    return -1;
  }
  return 0;
}
