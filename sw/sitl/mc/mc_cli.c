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
 * @file sw/sitl/mc/mc_cli.c
 * @brief smc_mc's command line: every option is recognised before its value
 *        is taken, so an unknown one is named as such.
 */

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "mc.h"
#include "sitl_describe.h"

/* The simulator's document plus the runs CSV's columns as a campaign with
 * fault draws writes them: the table's, then the checksum. 0, or 1 on a write error. */
int mc_describe(FILE *fp)
{
  static struct sitl_col cols[128];
  static const char *roles[128];
  size_t n;
  const struct sitl_col *table = mc_csv_columns_for(1, &n);
  if (n + 1u > sizeof cols / sizeof cols[0]) {
    fprintf(stderr, "smc_mc: --describe: %zu columns do not fit\n", n);
    return 1;
  }
  memcpy(cols, table, n * sizeof *cols);
  cols[n] = (struct sitl_col){ MC_CRC_COLUMN, "", NULL, 0 };
  for (size_t i = 0; i <= n; i++) {
    roles[i] = mc_csv_role(&cols[i]);
  }
  const struct sitl_describe_extra runs = { "runs_columns", cols, n + 1u, roles };
  if (sitl_describe_write(fp, "smc_mc", &runs, 1) != 0) {
    fprintf(stderr, "smc_mc: --describe: stdout: write error\n");
    return 1;
  }
  return 0;
}

void mc_usage(FILE *fp)
{
  fprintf(fp,
          "usage: smc_mc --scenario FILE [--set SECTION.KEY=VALUE ...] --runs N [--jobs J] [--seed S]\n"
          "              [--shard K/N] [--resume] --out RUNS.csv [--report DIR]\n"
          "       smc_mc --merge --out RUNS.csv [--report DIR] PART.csv ...\n"
          "       smc_mc --describe   (laws, keys, columns, spreads as JSON)\n"
          "  N randomised variants of the scenario per law (mc.laws, default every law), spreads\n"
          "  from the [mc] keys (docs/ROBUSTNESS.md); J threads (default: all cores); same S, same rows.\n"
          "  Rows are streamed to RUNS.csv.partial and renamed to RUNS.csv when the campaign is complete;\n"
          "  after an interruption (SIGINT/SIGTERM: exit 130) --resume runs only the missing rows.\n"
          "  --shard K/N runs the K-th of N slices of the run indices; --merge joins the N parts.\n"
          "exit: 0 done, 1 an output could not be written, 2 bad input, 130 interrupted\n");
}

static int parse_long(const char *s, long lo, long hi, long *out)
{
  char *end = NULL;
  errno = 0;
  const long v = strtol(s, &end, 10);
  if (errno != 0 || end == s || *end != '\0' || v < lo || v > hi) {
    return 1;
  }
  *out = v;
  return 0;
}

static int parse_u64(const char *s, uint64_t *out)
{
  char *end = NULL;
  errno = 0;
  if (s[0] < '0' || s[0] > '9') {
    return 1;
  }
  const unsigned long long v = strtoull(s, &end, 10);
  if (errno != 0 || end == s || *end != '\0') {
    return 1;
  }
  *out = (uint64_t)v;
  return 0;
}

/** "K/N" with 1 <= K <= N <= MC_MAX_PARTS. */
static int parse_shard(const char *s, int *k, int *n)
{
  char kb[24], nb[24];
  long kv, nv;
  const char *slash = strchr(s, '/');
  if (slash == NULL || (size_t)(slash - s) >= sizeof kb || strlen(slash + 1) >= sizeof nb) {
    return 1;
  }
  memcpy(kb, s, (size_t)(slash - s));
  kb[slash - s] = '\0';
  snprintf(nb, sizeof nb, "%s", slash + 1);
  if (parse_long(nb, 1, MC_MAX_PARTS, &nv) != 0 || parse_long(kb, 1, nv, &kv) != 0) {
    return 1;
  }
  *k = (int)kv;
  *n = (int)nv;
  return 0;
}

/* "smc_mc: MESSAGE", the usage too when asked; @return code. */
static int vfail(int code, int usage, const char *fmt, va_list ap) __attribute__((format(printf, 3, 0)));

static int vfail(int code, int usage, const char *fmt, va_list ap)
{
  fprintf(stderr, "smc_mc: ");
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  if (usage) {
    mc_usage(stderr);
  }
  return code;
}

int mc_fail(int code, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  code = vfail(code, 0, fmt, ap);
  va_end(ap);
  return code;
}

static int usage_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

static int usage_error(const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  const int code = vfail(MC_EXIT_INPUT, 1, fmt, ap);
  va_end(ap);
  return code;
}

/* One option that takes a value; @return 0 or an exit code. */
static int take_value(struct mc_opts *o, const char *opt, const char *val)
{
  if (strcmp(opt, "--scenario") == 0) {
    o->scenario = val;
  } else if (strcmp(opt, "--out") == 0) {
    o->out = val;
  } else if (strcmp(opt, "--report") == 0) {
    o->report = val;
  } else if (strcmp(opt, "--set") == 0) {
    if (o->nsets == MC_MAX_SETS) {
      return usage_error("more than %d --set", MC_MAX_SETS);
    }
    o->sets[o->nsets++] = val;
  } else if (strcmp(opt, "--runs") == 0) {
    if (parse_long(val, 1, MC_MAX_RUNS, &o->runs) != 0) {
      return usage_error("--runs %s: expected an integer in [1, %ld]", val, MC_MAX_RUNS);
    }
  } else if (strcmp(opt, "--jobs") == 0) {
    if (parse_long(val, 1, 4096, &o->jobs) != 0) {
      return usage_error("--jobs %s: expected an integer in [1, 4096]", val);
    }
  } else if (strcmp(opt, "--seed") == 0) {
    if (parse_u64(val, &o->seed) != 0) {
      return usage_error("--seed %s: expected a non-negative integer", val);
    }
  } else if (strcmp(opt, "--shard") == 0) {
    if (parse_shard(val, &o->shard_k, &o->shard_n) != 0) {
      return usage_error("--shard %s: expected K/N with 1 <= K <= N <= %d", val, MC_MAX_PARTS);
    }
  }
  return 0;
}

static int takes_value(const char *opt)
{
  static const char *const names[] = { "--scenario", "--out", "--report", "--set", "--runs",
                                       "--jobs", "--seed", "--shard" };
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
    if (strcmp(opt, names[i]) == 0) {
      return 1;
    }
  }
  return 0;
}

/* What each mode requires. */
static int check_mode(const struct mc_opts *o)
{
  if (o->merge) {
    if (o->out == NULL || o->nparts == 0) {
      return usage_error("--merge needs --out RUNS.csv and at least one PART.csv");
    }
    if (o->scenario != NULL || o->runs >= 0 || o->nsets > 0 || o->resume || o->shard_n > 1) {
      return usage_error("--merge takes only --out, --report and the parts");
    }
    return 0;
  }
  if (o->nparts > 0) {
    return usage_error("unexpected argument '%s' (only --merge takes files)", o->parts[0]);
  }
  if (o->scenario == NULL || o->out == NULL || o->runs < 0) {
    return usage_error("--scenario, --runs and --out are required");
  }
  if (o->report != NULL && o->shard_n > 1) {
    return usage_error("--report needs the whole campaign: give it to --merge, not to a --shard");
  }
  return 0;
}

/* An option other than --set given a second time: refused, as one of its
 * values would otherwise be silently dropped (docs/SCALING.md section 2). */
static int repeated(const char *opt, unsigned *seen)
{
  static const char *const once[] = { "--scenario", "--out", "--report", "--runs", "--jobs",
                                      "--seed", "--shard", "--resume", "--merge" };
  for (size_t i = 0; i < sizeof once / sizeof once[0]; i++) {
    if (strcmp(opt, once[i]) == 0) {
      const unsigned bit = 1u << i;
      const int again = (*seen & bit) != 0u;
      *seen |= bit;
      return again;
    }
  }
  return 0;
}

/** @return -1 to go on, or the exit code (0 for --help and --describe). */
int mc_parse_args(int argc, char **argv, struct mc_opts *o)
{
  unsigned seen = 0u;
  memset(o, 0, sizeof *o);
  o->runs = -1;
  o->seed = 1u;
  o->shard_k = o->shard_n = 1;
  for (int a = 1; a < argc; a++) {
    const char *opt = argv[a];
    if (repeated(opt, &seen)) {
      return usage_error("%s given twice (each option but --set is given once)", opt);
    }
    if (strcmp(opt, "-h") == 0 || strcmp(opt, "--help") == 0) {
      mc_usage(stdout);
      return 0;
    } else if (strcmp(opt, "--describe") == 0) {
      return mc_describe(stdout);
    } else if (strcmp(opt, "--resume") == 0) {
      o->resume = 1;
    } else if (strcmp(opt, "--merge") == 0) {
      o->merge = 1;
    } else if (takes_value(opt)) {
      if (a + 1 >= argc) {
        return usage_error("%s: missing value%s", opt, "");
      }
      const int rc = take_value(o, opt, argv[++a]);
      if (rc != 0) {
        return rc;
      }
    } else if (opt[0] == '-' && opt[1] != '\0') {
      return usage_error("unknown option %s%s", opt, "");
    } else if (o->nparts < MC_MAX_PARTS) {
      o->parts[o->nparts++] = opt;
    } else {
      return usage_error("more than %d parts", MC_MAX_PARTS);
    }
  }
  const int rc = check_mode(o);
  return (rc != 0) ? rc : -1;
}
