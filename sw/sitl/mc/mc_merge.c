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
 * @file sw/sitl/mc/mc_merge.c
 * @brief smc_mc --merge --out RUNS.csv PART.csv...: the N parts of a
 *        --shard campaign joined into the file one process would have
 *        written. Each part's .meta must name the same campaign (scenario
 *        hash, seed, runs, laws, N) and the parts must be the shards 1..N,
 *        each once; each row is checked to be the one of its place (law,
 *        run index), so a gap, a duplicate or a foreign row is refused.
 *        Rows are law-major in every part, so the output takes, law by law,
 *        each part's rows of that law in shard order.
 */

#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "mc.h"

struct part {
  const char *path;
  struct mc_meta m;
  FILE *fp;
};

/* Read every part's .meta and check they are the shards 1..N of one campaign. */
static int check_parts(struct part *pt, int n)
{
  char meta[MC_PATH_LEN + 8], err[MC_ERR_LEN];
  for (int i = 0; i < n; i++) {
    snprintf(meta, sizeof meta, "%s.meta", pt[i].path);
    if (mc_meta_read(meta, &pt[i].m, err, sizeof err) != 0) {
      return mc_fail(MC_EXIT_INPUT, "--merge: %s (each part needs the .meta smc_mc --shard wrote beside it)", err);
    }
    const struct mc_meta *a = &pt[0].m, *b = &pt[i].m;
    if (!mc_meta_same(a, b, 0)) {
      return mc_fail(MC_EXIT_INPUT, "--merge: %s is not of the campaign of the first part (scenario hash, seed, runs, laws or "
                        "shard count differ)", pt[i].path);
    }
  }
  if (n != pt[0].m.shard_n) {
    return mc_fail(MC_EXIT_INPUT, "--merge: %s: the campaign has %d shards: give each once", pt[0].path, pt[0].m.shard_n);
  }
  for (int i = 0; i < n; i++) { /* sort by shard; a duplicate shows as two equal K */
    for (int j = i + 1; j < n; j++) {
      if (pt[j].m.shard_k < pt[i].m.shard_k) {
        const struct part t = pt[i];
        pt[i] = pt[j];
        pt[j] = t;
      }
    }
  }
  for (int i = 0; i < n; i++) {
    const struct mc_meta *m = &pt[i].m;
    const long first = m->runs * (i) / n, count = m->runs * (i + 1) / n - first;
    if (m->shard_k != i + 1 || m->first != first || m->count != count) {
      return mc_fail(MC_EXIT_INPUT, "--merge: shard %d missing or given twice (see %s)", i + 1, pt[i].path);
    }
  }
  return 0;
}

/* The laws of the campaign, as in the .meta ("a,b,c"). */
static int split_laws(char *laws, char *names[MC_MAX_LAWS])
{
  int n = 0;
  char *save = NULL;
  for (char *t = strtok_r(laws, ",", &save); t != NULL && n < MC_MAX_LAWS; t = strtok_r(NULL, ",", &save)) {
    names[n++] = t;
  }
  return n;
}

/* Copy part p's rows of law `law` (checked) to the output. */
static int copy_rows(struct part *p, const char *law, struct mc_out *out, long *div, char **line, size_t *cap)
{
  for (long r = 0; r < p->m.count; r++) {
    int d = 0;
    const ssize_t n = getline(line, cap, p->fp);
    if (n <= 0 || (*line)[n - 1] != '\n' || mc_csv_row_is(*line, law, p->m.first + r, &d) != 0) {
      fprintf(stderr, "smc_mc: --merge: %s: the row of %s run %ld is missing or not in its place\n",
              p->path, law, p->m.first + r);
      return MC_EXIT_INPUT;
    }
    *div += d;
    const int rc = mc_out_line(out, *line);
    if (rc != 0) {
      return rc;
    }
  }
  return 0;
}

/* Open the parts, check headers (all the header of out, mc_out_create's),
 * copy law by law, check each part ends. */
static int merge_rows(struct part *pt, int n, struct mc_out *out, char **line, size_t *cap)
{
  char laws[512];
  char *names[MC_MAX_LAWS];
  snprintf(laws, sizeof laws, "%s", pt[0].m.laws);
  const int nl = split_laws(laws, names);
  for (int i = 0; i < n; i++) {
    pt[i].fp = fopen(pt[i].path, "r");
    if (pt[i].fp == NULL || getline(line, cap, pt[i].fp) <= 0 || strcmp(*line, mc_csv_header_for(out->fault_cols)) != 0) {
      return mc_fail(MC_EXIT_INPUT, "--merge: %s: cannot open, or not a runs file", pt[i].path);
    }
  }
  for (int k = 0; k < nl; k++) {
    long div = 0;
    for (int i = 0; i < n; i++) {
      const int rc = copy_rows(&pt[i], names[k], out, &div, line, cap);
      if (rc != 0) {
        return rc;
      }
    }
    printf("smc_mc: %-8s diverged %ld/%ld\n", names[k], div, pt[0].m.runs);
  }
  for (int i = 0; i < n; i++) {
    if (getline(line, cap, pt[i].fp) > 0) {
      return mc_fail(MC_EXIT_INPUT, "--merge: %s: rows beyond its shard's", pt[i].path);
    }
  }
  return 0;
}

/* Whether the first part's header has the fault columns (issue 23): the
 * merged file has its header; merge_rows refuses parts that differ. */
static int parts_fault_cols(const struct part *pt)
{
  FILE *fp = fopen(pt[0].path, "r");
  char *line = NULL;
  size_t cap = 0u;
  int faults = 0;
  if (fp != NULL && getline(&line, &cap, fp) > 0) {
    faults = (strcmp(line, mc_csv_header_for(1)) == 0);
  }
  free(line);
  if (fp != NULL) {
    fclose(fp);
  }
  return faults;
}

int mc_merge(const struct mc_opts *o)
{
  static struct part pt[MC_MAX_PARTS];
  struct mc_out out;
  char *line = NULL;
  size_t cap = 0u;
  for (int i = 0; i < o->nparts; i++) {
    pt[i].path = o->parts[i];
    pt[i].fp = NULL;
  }
  int rc = check_parts(pt, o->nparts);
  if (rc == 0) {
    rc = mc_out_prepare(&out, o->out, NULL);
  }
  if (rc == 0 && o->report != NULL) {
    rc = mc_check_report_dir(o->report);
  }
  if (rc == 0) {
    out.fault_cols = parts_fault_cols(pt);
  }
  if (rc == 0 && (rc = mc_out_create(&out, NULL)) == 0) {
    rc = merge_rows(pt, o->nparts, &out, &line, &cap);
    rc = (rc == 0) ? mc_out_commit(&out, NULL) : rc;
    if (rc != 0) {
      out.rows = 0; /* a merge is redone from its parts: keep no partial file */
      mc_out_close(&out);
    }
  }
  for (int i = 0; i < o->nparts; i++) {
    if (pt[i].fp != NULL) {
      fclose(pt[i].fp);
    }
  }
  free(line);
  if (rc == 0) {
    printf("smc_mc: merged %d parts (%ld runs per law) -> %s\n", o->nparts, pt[0].m.runs, o->out);
    fflush(stdout);
    if (o->report != NULL && mc_report(o->out, o->report, pt[0].m.scenario, pt[0].m.report) != 0) {
      rc = MC_EXIT_IO;
    }
  }
  return rc;
}
