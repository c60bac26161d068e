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
 * @file sitl/sitl_output.h
 * @brief Output files that a failed run never destroys (docs/SITL.md
 *        "Outputs and failures").
 *
 * An output is validated and opened before the run: a regular file (or a
 * new one) is written to a temporary file beside it, ".NAME.XXXXXX", and
 * renamed over NAME only once every write, the flush and the close have
 * succeeded; "-" is stdout, and a device or FIFO (/dev/null, /dev/full) is
 * written in place, since renaming over it would replace the device. A
 * directory, a missing parent directory or an uncreatable temporary file is
 * refused before anything runs. Temporary files are removed on failure and
 * on SIGINT/SIGTERM.
 *
 * Return codes: SITL_OUT_OK, SITL_OUT_INPUT (refused path: exit 2) or
 * SITL_OUT_IO (a write, flush, close or rename failed: exit 1); err names
 * the option, the path and the reason.
 */

#ifndef SITL_OUTPUT_H
#define SITL_OUTPUT_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stddef.h>
#include <stdio.h>

#define SITL_OUT_OK 0
#define SITL_OUT_IO 1
#define SITL_OUT_INPUT 2

/** Longest path handled. */
#define SITL_OUT_PATH_MAX 4096

/** One output file. */
struct sitl_output {
  const char *opt;               ///< option that named it ("--out"), for messages
  const char *path;              ///< path as given
  char target[SITL_OUT_PATH_MAX]; ///< file renamed over on success (symlinks resolved)
  char tmp[SITL_OUT_PATH_MAX];   ///< temporary file, "" when written in place
  FILE *fp;                      ///< stream to write, NULL when not open
};

/**
 * Refuse path if it names the same file as any of others[0..n-1] (NULL
 * entries skipped; "-" equals "-"). others_opt[i] names the option or
 * "--scenario". SITL_OUT_OK or SITL_OUT_INPUT.
 */
int sitl_output_distinct(const char *opt, const char *path, const char *const *others,
                         const char *const *others_opt, size_t n, char *err, size_t errlen);

/** Validate and open (see the file comment). */
int sitl_output_open(struct sitl_output *o, const char *opt, const char *path, char *err, size_t errlen);

/** Flush, check every earlier write, close (nothing renamed yet). */
int sitl_output_finish(struct sitl_output *o, char *err, size_t errlen);

/** Rename the finished temporary file into place (no-op when in place). */
int sitl_output_commit(struct sitl_output *o, char *err, size_t errlen);

/** Close and remove the temporary file: the earlier file stays untouched. */
void sitl_output_abort(struct sitl_output *o);

/**
 * The last steps of writing a file atomically, for every writer of the
 * project (smc_sitl's outputs here, smc_mc's runs CSV and .meta files):
 * flush, fsync when sync, and close fp (stdout is flushed, not closed),
 * every earlier write checked. @return 0, or -1 with errno of the first
 * failing step; the stream is closed either way.
 */
int sitl_file_close_checked(FILE *fp, int sync);

/**
 * sitl_file_close_checked(), then rename tmp over target (the earlier target
 * is replaced only now). @return 0, or -1 with errno; tmp is left for the
 * caller to keep (a resumable partial file) or remove.
 */
int sitl_file_commit(FILE *fp, const char *tmp, const char *target, int sync);

#ifdef __cplusplus
}
#endif

#endif /* SITL_OUTPUT_H */
