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
 * @file sw/sitl/mc/mc_meta.c
 * @brief The .meta sidecar of a partial file or a shard: which campaign
 *        its rows belong to (scenario hash, seed, runs per law, laws, shard
 *        slice) and what the report says about it. One key=value a line,
 *        written to a temporary file and renamed.
 */

#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <inttypes.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mc.h"
#include "sitl_output.h"

#define MC_META_MAGIC "smc_mc campaign 1"

void mc_meta_of(const struct mc_campaign *c, struct mc_meta *m)
{
  const struct sitl_mc_config *s = &c->base.mc;
  size_t used = 0u;
  memset(m, 0, sizeof *m);
  m->hash = c->hash;
  m->seed = c->seed;
  m->runs = c->runs;
  m->first = c->first;
  m->count = c->count;
  m->shard_k = c->shard_k;
  m->shard_n = c->shard_n;
  for (int k = 0; k < c->nlaws; k++) {
    const int n = snprintf(m->laws + used, sizeof m->laws - used, "%s%s", k ? "," : "", c->laws[k]->name);
    used += (n > 0) ? (size_t)n : 0u;
    used = (used >= sizeof m->laws) ? sizeof m->laws - 1u : used;
  }
  snprintf(m->scenario, sizeof m->scenario, "%s", c->scenario);
  for (char *q = m->scenario; *q != '\0'; q++) {
    *q = (*q == ';' || *q == '\n') ? ',' : *q; /* ';' separates the report's fields */
  }
  snprintf(m->report, sizeof m->report,
           "runs_per_law=%ld;laws=%d;seed=%llu;J_spread=%g;c_spread=%g;kT_spread=%g;kM_spread=%g;"
           "tau_spread=%g;wind_min=%g;wind_max=%g;sensor_noise=%g;sets=%s",
           c->runs, c->nlaws, (unsigned long long)c->seed, s->J_spread, s->c_spread, s->kT_spread,
           s->kM_spread, s->tau_spread, s->wind_min, s->wind_max, s->sensor_noise, c->sets);
}

int mc_meta_write(const char *path, const struct mc_meta *m)
{
  char tmp[MC_PATH_LEN + 8];
  snprintf(tmp, sizeof tmp, "%s.tmp", path);
  FILE *fp = fopen(tmp, "w");
  if (fp == NULL) {
    fprintf(stderr, "smc_mc: cannot create %s: %s\n", tmp, strerror(errno));
    return MC_EXIT_IO;
  }
  fprintf(fp, MC_META_MAGIC "\nhash=%016" PRIx64 "\nseed=%" PRIu64 "\nruns=%ld\nlaws=%s\nshard=%d/%d\n"
          "first=%ld\ncount=%ld\nscenario=%s\nreport=%s\n",
          m->hash, m->seed, m->runs, m->laws, m->shard_k, m->shard_n, m->first, m->count, m->scenario,
          m->report);
  if (sitl_file_commit(fp, tmp, path, 1) != 0) {
    fprintf(stderr, "smc_mc: cannot write %s: %s\n", path, strerror(errno));
    unlink(tmp);
    return MC_EXIT_IO;
  }
  return 0;
}

/* One "key=value" line into m; @return 0, 1 unknown key, -1 bad value. */
static int meta_field(struct mc_meta *m, const char *key, const char *v)
{
  char *end = NULL;
  if (strcmp(key, "hash") == 0) {
    m->hash = strtoull(v, &end, 16);
  } else if (strcmp(key, "seed") == 0) {
    m->seed = strtoull(v, &end, 10);
  } else if (strcmp(key, "runs") == 0) {
    m->runs = strtol(v, &end, 10);
  } else if (strcmp(key, "first") == 0) {
    m->first = strtol(v, &end, 10);
  } else if (strcmp(key, "count") == 0) {
    m->count = strtol(v, &end, 10);
  } else if (strcmp(key, "shard") == 0) {
    return (sscanf(v, "%d/%d", &m->shard_k, &m->shard_n) == 2) ? 0 : -1;
  } else if (strcmp(key, "laws") == 0) {
    snprintf(m->laws, sizeof m->laws, "%s", v);
    return 0;
  } else if (strcmp(key, "scenario") == 0) {
    snprintf(m->scenario, sizeof m->scenario, "%s", v);
    return 0;
  } else if (strcmp(key, "report") == 0) {
    snprintf(m->report, sizeof m->report, "%s", v);
    return 0;
  } else {
    return 1;
  }
  return (end == v || *end != '\0') ? -1 : 0;
}

int mc_meta_read(const char *path, struct mc_meta *m, char *err, size_t errlen)
{
  char line[MC_PATH_LEN + 64];
  int lineno = 0;
  memset(m, 0, sizeof *m);
  FILE *fp = fopen(path, "r");
  if (fp == NULL) {
    snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    return -1;
  }
  while (fgets(line, sizeof line, fp) != NULL) {
    lineno++;
    line[strcspn(line, "\r\n")] = '\0';
    char *eq = strchr(line, '=');
    if (lineno == 1 ? strcmp(line, MC_META_MAGIC) != 0 : eq == NULL) {
      snprintf(err, errlen, "%s:%d: not an smc_mc campaign file", path, lineno);
      fclose(fp);
      return -1;
    }
    if (lineno > 1) {
      *eq = '\0';
      if (meta_field(m, line, eq + 1) < 0) {
        snprintf(err, errlen, "%s:%d: bad value for %s: '%s'", path, lineno, line, eq + 1);
        fclose(fp);
        return -1;
      }
    }
  }
  fclose(fp);
  if (lineno < 2 || m->shard_n < 1 || m->runs < 1 || m->laws[0] == '\0') {
    snprintf(err, errlen, "%s: incomplete campaign file", path);
    return -1;
  }
  return 0;
}

/** 1 when a and b name the same campaign (and, if same_shard, the same shard of it). */
int mc_meta_same(const struct mc_meta *a, const struct mc_meta *b, int same_shard)
{
  return a->hash == b->hash && a->seed == b->seed && a->runs == b->runs && a->shard_n == b->shard_n &&
         strcmp(a->laws, b->laws) == 0 && (!same_shard || a->shard_k == b->shard_k);
}
