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
 * @file sitl/sitl_columns.h
 * @brief Column tables: one definition per CSV (name, unit, accessor) from
 *        which both the header line and every row are written, so that the
 *        two cannot disagree (docs/spec/SITL_INTERFACE.md section 4). Used by
 *        the per-tick log (sitl_log.h) and smc_mc's runs CSV (mc_csv.c).
 */

#ifndef SITL_COLUMNS_H
#define SITL_COLUMNS_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stddef.h>

/** What one cell holds. */
enum sitl_cell_kind {
  SITL_CELL_NUM,  ///< a double, written %.9g
  SITL_CELL_UINT, ///< an unsigned integer, written %llu
  SITL_CELL_TEXT  ///< a string, written as is ("" = empty field)
};

/** One cell of a row, as an accessor gives it. */
struct sitl_cell {
  enum sitl_cell_kind kind;
  double num;
  unsigned long long u;
  const char *text;
};

/** The accessor of a column: cell idx of the column group, from one row. */
typedef void (*sitl_col_get)(const void *row, int idx, struct sitl_cell *c);

/** One column: header name, unit (documentation, "" if none), accessor. */
struct sitl_col {
  const char *name;
  const char *unit;
  sitl_col_get get;
  int idx;
};

/** How a non-number is written. */
enum sitl_nan_style {
  SITL_NAN_TEXT,     ///< NaN as "nan" (never "-nan"), infinities as %.9g does (the log)
  SITL_NONFINITE_EMPTY ///< NaN and infinities as an empty field (the runs CSV)
};

/** The header line, names joined by ',', '\n'-terminated. @return 0, or -1 if it did not fit. */
int sitl_cols_header(const struct sitl_col *cols, size_t n, char *buf, size_t len);

/** One row, '\n'-terminated. @return 0, or -1 if it did not fit. */
int sitl_cols_row(const struct sitl_col *cols, size_t n, const void *row, enum sitl_nan_style st, char *buf,
                  size_t len);

/** Shorthands for accessors. */
static inline void sitl_cell_num(struct sitl_cell *c, double v)
{
  c->kind = SITL_CELL_NUM;
  c->num = v;
}

static inline void sitl_cell_uint(struct sitl_cell *c, unsigned long long v)
{
  c->kind = SITL_CELL_UINT;
  c->u = v;
}

static inline void sitl_cell_text(struct sitl_cell *c, const char *s)
{
  c->kind = SITL_CELL_TEXT;
  c->text = s;
}

#ifdef __cplusplus
}
#endif

#endif /* SITL_COLUMNS_H */
