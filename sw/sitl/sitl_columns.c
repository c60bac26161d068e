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
 * @file sitl/sitl_columns.c
 * @brief Header and rows of a column table (sitl_columns.h), into a buffer
 *        so that a row is written and checked at once.
 */

#include "sitl_columns.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

/** A buffer being filled; full = something did not fit. */
struct sbuf {
  char *p;
  size_t len, used;
  int full;
};

static void put(struct sbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static void put(struct sbuf *b, const char *fmt, ...)
{
  if (b->full) {
    return;
  }
  va_list ap;
  va_start(ap, fmt);
  const int n = vsnprintf(b->p + b->used, b->len - b->used, fmt, ap);
  va_end(ap);
  if (n < 0 || (size_t)n >= b->len - b->used) {
    b->full = 1;
    return;
  }
  b->used += (size_t)n;
}

static void put_cell(struct sbuf *b, const struct sitl_cell *c, enum sitl_nan_style st)
{
  switch (c->kind) {
    case SITL_CELL_NUM:
      if (st == SITL_NAN_TEXT ? isnan(c->num) : !isfinite(c->num)) {
        put(b, "%s", st == SITL_NAN_TEXT ? "nan" : ""); /* glibc would print "-nan" for some */
      } else {
        put(b, "%.9g", c->num);
      }
      break;
    case SITL_CELL_UINT:
      put(b, "%llu", c->u);
      break;
    case SITL_CELL_TEXT:
      put(b, "%s", c->text);
      break;
  }
}

static int finish(struct sbuf *b)
{
  put(b, "\n");
  if (b->full && b->len > 0) {
    b->p[0] = '\0';
  }
  return b->full ? -1 : 0;
}

int sitl_cols_header(const struct sitl_col *cols, size_t n, char *buf, size_t len)
{
  struct sbuf b = { buf, len, 0u, len == 0 };
  for (size_t i = 0; i < n; i++) {
    put(&b, "%s%s", i ? "," : "", cols[i].name);
  }
  return finish(&b);
}

int sitl_cols_row(const struct sitl_col *cols, size_t n, const void *row, enum sitl_nan_style st, char *buf,
                  size_t len)
{
  struct sbuf b = { buf, len, 0u, len == 0 };
  for (size_t i = 0; i < n; i++) {
    struct sitl_cell c = { SITL_CELL_TEXT, 0.0, 0u, "" };
    cols[i].get(row, cols[i].idx, &c);
    if (i > 0) {
      put(&b, ",");
    }
    put_cell(&b, &c, st);
  }
  return finish(&b);
}
