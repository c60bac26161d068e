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
 * @file sitl/sitl_describe.h
 * @brief The simulator describes itself (--describe, docs/spec/SITL_INTERFACE.md
 *        section 8): one JSON document with the laws, every scenario key with
 *        its default, the log columns, the Monte Carlo spreads and the version,
 *        read from the tables themselves, so that a tool reads them instead of
 *        keeping its own copy.
 */

#ifndef SITL_DESCRIBE_H
#define SITL_DESCRIBE_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stddef.h>
#include <stdio.h>

#include "sitl_columns.h"

/** Version of the document's shape: bumped when a field is renamed or removed. */
#define SITL_DESCRIBE_FORMAT 1

/** A column table a program adds to the document (smc_mc: its runs CSV). */
struct sitl_describe_extra {
  const char *name; ///< JSON member, e.g. "runs_columns"
  const struct sitl_col *cols;
  size_t n;
  /** Per column, what it holds ("key", "drawn", "outcome", "metric", "fault",
   *  "check" for smc_mc's runs CSV), written as "role"; NULL: no role. */
  const char *const *roles;
};

/**
 * Write the document for program prog (its name, in "program") with the
 * extra column tables (n_extra of them, may be 0) to fp.
 * @return 0, or -1 when a write failed.
 */
int sitl_describe_write(FILE *fp, const char *prog, const struct sitl_describe_extra *extra, size_t n_extra);

#ifdef __cplusplus
}
#endif

#endif /* SITL_DESCRIBE_H */
