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
 *        Every row is checked (mc_check.c: field count, the drawn columns
 *        recomputed from the campaign rebuilt from the .meta, the exact
 *        form of each field, its checksum); the output may not be one of the parts
 *        and gets PATH.meta naming the whole campaign (shard 1/1). Nothing
 *        is printed on stdout unless the merged file is in place.
 *        Rows are law-major in every part, so the output takes, law by law,
 *        each part's rows of that law in shard order.
 */

#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "mc.h"

struct part {
  const char *path;
  struct mc_meta m;
  FILE *fp;
  long line; ///< lines read (the header is line 1)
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

/*
 * The campaign of the parts, rebuilt from their .meta (scenario path as
 * given, --set list, seed, runs) so that each row's drawn columns can be
 * recomputed as --resume does; @return the campaign, or NULL when the
 * scenario is not there any more or no longer gives the parts' hash (then
 * the drawn columns are checked for form only, and the merge says so).
 */
static const struct mc_campaign *rebuild(const struct mc_meta *m)
{
  static struct mc_opts o;
  static struct mc_campaign c;
  static char sets[sizeof m->report];
  const char *list = strstr(m->report, ";sets=");
  memset(&o, 0, sizeof o);
  o.scenario = m->scenario;
  o.runs = m->runs;
  o.seed = m->seed;
  o.shard_k = o.shard_n = 1;
  o.quiet = 1;
  snprintf(sets, sizeof sets, "%s", list != NULL ? list + 6 : "");
  char *save = NULL;
  for (char *t = strtok_r(sets, " ", &save); t != NULL && o.nsets < MC_MAX_SETS; t = strtok_r(NULL, " ", &save)) {
    o.sets[o.nsets++] = t;
  }
  if (mc_setup(&o, &c) == 0 && c.hash == m->hash) {
    return &c;
  }
  fprintf(stderr, "smc_mc: --merge: note: the scenario %s is not there or no longer gives the parts' campaign: "
          "the drawn columns are checked for form and checksum only\n", m->scenario);
  return NULL;
}

/* Copy part p's rows of law `law` (checked) to the output. */
static int copy_rows(struct part *p, const char *law, const struct mc_campaign *c, struct mc_out *out, long *div,
                     char **line, size_t *cap)
{
  for (long r = 0; r < p->m.count; r++) {
    int d = 0;
    char err[MC_ERR_LEN];
    const ssize_t n = getline(line, cap, p->fp);
    struct mc_draw d0;
    if (c != NULL) {
      mc_make_draw(&c->base, c->seed, p->m.first + r, &d0);
    }
    const struct mc_row_want w = { law, p->m.first + r, c != NULL ? &d0 : NULL, out->fault_cols };
    p->line++;
    if (mc_stop_signal) {
      fprintf(stderr, "smc_mc: --merge: interrupted by %s: no output written (the parts are untouched)\n",
              mc_signal_name(mc_stop_signal));
      return MC_EXIT_SIGNAL;
    }
    if (n <= 0 || (*line)[n - 1] != '\n') {
      fprintf(stderr, "smc_mc: --merge: %s:%ld: the row of %s run %ld is missing (truncated part)\n", p->path,
              p->line, law, w.run);
      return MC_EXIT_INPUT;
    }
    if (mc_csv_row_check(*line, (size_t)n, &w, &d, err, sizeof err) != 0) {
      fprintf(stderr, "smc_mc: --merge: %s:%ld: not the row of %s run %ld: %s\n", p->path, p->line, law, w.run,
              err);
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
static int merge_rows(struct part *pt, int n, struct mc_out *out, char **line, size_t *cap,
                      char summary[MC_MAX_LAWS][64])
{
  char laws[512];
  char *names[MC_MAX_LAWS];
  snprintf(laws, sizeof laws, "%s", pt[0].m.laws);
  const int nl = split_laws(laws, names);
  const struct mc_campaign *c = rebuild(&pt[0].m);
  for (int k = 0; k < MC_MAX_LAWS; k++) {
    summary[k][0] = '\0';
  }
  for (int i = 0; i < n; i++) {
    pt[i].fp = fopen(pt[i].path, "r");
    pt[i].line = 1;
    if (pt[i].fp == NULL || getline(line, cap, pt[i].fp) <= 0 || strcmp(*line, mc_csv_header_for(out->fault_cols)) != 0) {
      return mc_fail(MC_EXIT_INPUT, "--merge: %s: cannot open, or not a runs file", pt[i].path);
    }
  }
  for (int k = 0; k < nl; k++) {
    long div = 0;
    for (int i = 0; i < n; i++) {
      const int rc = copy_rows(&pt[i], names[k], c, out, &div, line, cap);
      if (rc != 0) {
        return rc;
      }
    }
    snprintf(summary[k], sizeof summary[k], "smc_mc: %-8s diverged %ld/%ld\n", names[k], div, pt[0].m.runs);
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

/* The output must not be one of the parts (nor a part's .meta): it would be replaced before it is read. */
static int out_not_input(const struct mc_opts *o)
{
  struct stat so, sp;
  if (stat(o->out, &so) != 0) {
    return 0; /* a new file is no input */
  }
  for (int i = 0; i < o->nparts; i++) {
    char meta[MC_PATH_LEN + 8];
    snprintf(meta, sizeof meta, "%s.meta", o->parts[i]);
    const int same = (stat(o->parts[i], &sp) == 0 && sp.st_dev == so.st_dev && sp.st_ino == so.st_ino) ||
                     (stat(meta, &sp) == 0 && sp.st_dev == so.st_dev && sp.st_ino == so.st_ino);
    if (same) {
      return mc_fail(MC_EXIT_INPUT, "--merge: --out %s is one of the inputs (%s or its .meta): give another "
                     "output path", o->out, o->parts[i]);
    }
  }
  return 0;
}

/* The merged file is the whole campaign: its .meta says shard 1/1 of it. */
static void whole_meta(const struct mc_meta *part, struct mc_meta *m)
{
  *m = *part;
  m->shard_k = m->shard_n = 1;
  m->first = 0;
  m->count = m->runs;
}

int mc_merge(const struct mc_opts *o)
{
  static struct part pt[MC_MAX_PARTS];
  static char summary[MC_MAX_LAWS][64];
  struct mc_out out;
  struct mc_meta whole;
  char *line = NULL;
  size_t cap = 0u;
  for (int i = 0; i < o->nparts; i++) {
    pt[i].path = o->parts[i];
    pt[i].fp = NULL;
  }
  int rc = out_not_input(o);
  rc = (rc == 0) ? check_parts(pt, o->nparts) : rc;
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
    rc = merge_rows(pt, o->nparts, &out, &line, &cap, summary);
    whole_meta(&pt[0].m, &whole);
    rc = (rc == 0) ? mc_out_commit(&out, &whole) : rc;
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
    for (int k = 0; k < MC_MAX_LAWS && summary[k][0] != '\0'; k++) {
      fputs(summary[k], stdout); /* only once the merged file is in place */
    }
    printf("smc_mc: merged %d parts (%ld runs per law) -> %s\n", o->nparts, pt[0].m.runs, o->out);
    fflush(stdout);
    if (o->report != NULL && mc_launch_report(o->out, o->report, pt[0].m.scenario, pt[0].m.report) != 0) {
      rc = MC_EXIT_IO;
    }
  }
  return rc;
}
