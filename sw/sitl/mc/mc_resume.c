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
 * @file sw/sitl/mc/mc_resume.c
 * @brief --resume: reopen PATH.partial of an interrupted campaign, check it
 *        is this campaign's (its .meta: scenario hash, seed, runs, laws,
 *        shard), keep its complete rows (each checked to be the row of its
 *        place: law and run index, the draw recomputed from the seed, every
 *        field in the program's own form, the row's checksum: mc_check.c),
 *        cut a torn last line, and append from there. The rows kept were written by the same program from the same
 *        draws, so the finished file has the bytes of an uninterrupted run.
 */

#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

#include "mc.h"

/* The partial file's campaign must be this one. */
static int same_campaign(const struct mc_out *o, const struct mc_campaign *c)
{
  struct mc_meta want, got;
  char err[MC_ERR_LEN];
  mc_meta_of(c, &want);
  if (mc_meta_read(o->meta, &got, err, sizeof err) != 0) {
    fprintf(stderr, "smc_mc: --resume: %s\n", err);
    return MC_EXIT_INPUT;
  }
  if (!mc_meta_same(&got, &want, 1)) {
    fprintf(stderr,
            "smc_mc: --resume: %s belongs to another campaign (scenario hash %016llx, seed %llu, %ld runs, "
            "laws %s, shard %d/%d; this one: %016llx, %llu, %ld, %s, %d/%d)\n",
            o->tmp, (unsigned long long)got.hash, (unsigned long long)got.seed, got.runs, got.laws,
            got.shard_k, got.shard_n, (unsigned long long)want.hash, (unsigned long long)want.seed,
            want.runs, want.laws, want.shard_k, want.shard_n);
    return MC_EXIT_INPUT;
  }
  return 0;
}

/* Row `lineno` of the file must be the row of law k, run first + j % count:
 * its key, its drawn columns recomputed from the seed, its result fields
 * and its checksum (mc_check.c). */
static int keep_row(const char *path, long lineno, const char *line, size_t n, const struct mc_campaign *c, int k,
                    long *div)
{
  const long run = c->first + (lineno - 2) % c->count;
  struct mc_draw d;
  char err[MC_ERR_LEN];
  int dv = 0;
  mc_make_draw(&c->base, c->seed, run, &d);
  const struct mc_row_want w = { c->laws[k]->name, run, &d, c->fault_cols };
  if (mc_csv_row_check(line, n, &w, &dv, err, sizeof err) != 0) {
    fprintf(stderr, "smc_mc: --resume: %s:%ld: not the row of %s run %ld: %s (refused: remove the file or fix "
            "it; nothing was changed)\n", path, lineno, w.law, run, err);
    return MC_EXIT_INPUT;
  }
  *div += dv;
  return 0;
}

/* Read and check the rows; *keep = bytes of the header and the good rows. */
static int scan_rows(struct mc_out *o, const struct mc_campaign *c, long div[MC_MAX_LAWS], off_t *keep)
{
  char *line = NULL;
  size_t cap = 0u;
  ssize_t n = getline(&line, &cap, o->fp);
  const long total = (long)c->nlaws * c->count;
  int rc = 0;
  if (n < 0 || strcmp(line, mc_csv_header_for(c->fault_cols)) != 0) {
    fprintf(stderr, "smc_mc: --resume: %s: not a runs file (header differs)\n", o->tmp);
    free(line);
    return MC_EXIT_INPUT;
  }
  *keep = (off_t)n;
  o->rows = 0;
  while ((n = getline(&line, &cap, o->fp)) > 0 && line[n - 1] == '\n') {
    const long j = o->rows;
    if (j >= total) {
      fprintf(stderr, "smc_mc: --resume: %s:%ld: a row beyond the campaign's %ld\n", o->tmp, j + 2, total);
      rc = MC_EXIT_INPUT;
      break;
    }
    const int k = (int)(j / c->count);
    if ((rc = keep_row(o->tmp, j + 2, line, (size_t)n, c, k, &div[k])) != 0) {
      break;
    }
    *keep += (off_t)n;
    o->rows++;
  }
  free(line);
  return rc;
}

/* A finished file of this very campaign or shard (PATH.meta matches, every
 * row there): a requeued job has nothing left to do. */
static int part_complete(const struct mc_out *o, const struct mc_campaign *c)
{
  char meta[MC_PATH_LEN + 8], err[MC_ERR_LEN], line[64];
  struct mc_meta want, got;
  long lines = 0;
  snprintf(meta, sizeof meta, "%s.meta", o->path);
  mc_meta_of(c, &want);
  if (mc_meta_read(meta, &got, err, sizeof err) != 0 || !mc_meta_same(&got, &want, 1)) {
    return 0;
  }
  FILE *fp = fopen(o->path, "r");
  if (fp == NULL) {
    return 0;
  }
  while (fgets(line, sizeof line, fp) != NULL) {
    lines += (strchr(line, '\n') != NULL);
  }
  fclose(fp);
  return lines == 1 + (long)c->nlaws * c->count;
}

/** @return 0 (o->rows rows kept, positioned to append) or an exit code. */
int mc_out_resume(struct mc_out *o, const struct mc_campaign *c, long div[MC_MAX_LAWS])
{
  if (o->direct) {
    fprintf(stderr, "smc_mc: --resume: --out %s is not a regular file\n", o->path);
    return MC_EXIT_INPUT;
  }
  if (access(o->tmp, F_OK) != 0) {
    if (part_complete(o, c)) {
      return MC_RESUME_DONE;
    }
    fprintf(stderr, "smc_mc: --resume: no %s: starting from the first run\n", o->tmp);
    return mc_out_create(o, c);
  }
  int rc = same_campaign(o, c);
  if (rc != 0) {
    return rc;
  }
  o->fp = fopen(o->tmp, "r+");
  if (o->fp == NULL) {
    fprintf(stderr, "smc_mc: --resume: cannot open %s: %s\n", o->tmp, strerror(errno));
    return MC_EXIT_IO;
  }
  off_t keep = 0;
  rc = mc_out_lock(o);
  rc = (rc == 0) ? scan_rows(o, c, div, &keep) : rc;
  if (rc == 0 && (fflush(o->fp) != 0 || ftruncate(fileno(o->fp), keep) != 0 || fseeko(o->fp, keep, SEEK_SET) != 0)) {
    fprintf(stderr, "smc_mc: --resume: cannot cut %s after its last complete row: %s\n", o->tmp, strerror(errno));
    rc = MC_EXIT_IO;
  }
  if (rc != 0) {
    fclose(o->fp);
    o->fp = NULL;
    return rc;
  }
  return 0;
}
