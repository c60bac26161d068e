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
 * @file sitl/sitl_main.c
 * @brief smc_sitl: the command line of docs/spec/SITL_INTERFACE.md over sitl_app.
 *
 *   smc_sitl --scenario FILE [--set SECTION.KEY=VALUE ...] [--out LOG.csv] [--summary SUMMARY.json] [--quiet]
 *   smc_sitl --list-keys | --describe | --help
 *   smc_sitl --scenario FILE [--set ...] --print-scenario
 *
 * Exit 0 completed, 1 diverged (log so far written) or an output could not
 * be written (earlier files untouched), 2 bad usage or configuration (one
 * line on stderr naming the key, its value and source, and the rule).
 * Everything is checked before the run (sitl_preflight.h, sitl_output.h).
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sitl_describe.h"
#include "sitl_output.h"
#include "sitl_preflight.h"
#include "sitl_scenario.h"
#include "sitl_sim.h"

#define PROG "smc_sitl"

static void usage(FILE *fp)
{
  fprintf(fp,
          "usage: " PROG " --scenario FILE [--set SECTION.KEY=VALUE ...] [--out LOG.csv] [--summary SUMMARY.json] [--quiet]\n"
          "       " PROG " --scenario FILE [--set ...] --print-scenario   (resolved scenario as INI)\n"
          "       " PROG " --list-keys                                    (every key: default, unit, meaning)\n"
          "       " PROG " --describe                                     (laws, keys, columns, spreads as JSON)\n"
          "  without --out and --summary a one-line result goes to stdout (--quiet: none)\n"
          "exit: 0 completed, 1 diverged or an output could not be written, 2 bad usage or configuration\n");
}

static int fail(const char *msg)
{
  fprintf(stderr, PROG ": %s\n", msg);
  return 2;
}

/** The command line. */
struct args {
  const char *scenario, *out, *summary;
  const char **sets;
  int nsets, print, quiet;
};

/* 0 parsed, 1 done (--help, --list-keys, --describe), 2 refused (message printed). */
static int parse_args(int argc, char **argv, struct args *a)
{
  char err[512];
  for (int i = 1; i < argc; i++) {
    const char *s = argv[i];
    const char **slot = NULL;
    if (strcmp(s, "--help") == 0 || strcmp(s, "-h") == 0) {
      usage(stdout);
      return 1;
    } else if (strcmp(s, "--list-keys") == 0) {
      sitl_scenario_write_keys(stdout);
      return 1;
    } else if (strcmp(s, "--describe") == 0) {
      (void)sitl_describe_write(stdout, PROG, NULL, 0); /* a write error is caught at exit */
      return 1;
    } else if (strcmp(s, "--print-scenario") == 0) {
      a->print = 1;
      continue;
    } else if (strcmp(s, "--quiet") == 0) {
      a->quiet = 1;
      continue;
    } else if (strcmp(s, "--scenario") == 0) {
      slot = &a->scenario;
    } else if (strcmp(s, "--out") == 0) {
      slot = &a->out;
    } else if (strcmp(s, "--summary") == 0) {
      slot = &a->summary;
    } else if (strcmp(s, "--set") == 0) {
      slot = &a->sets[a->nsets];
    } else {
      snprintf(err, sizeof err, "unknown argument '%s' (try --help)", s);
      return fail(err);
    }
    if (i + 1 >= argc) {
      snprintf(err, sizeof err, "%s needs a value", s);
      return fail(err);
    }
    if (*slot != NULL && slot != &a->sets[a->nsets]) { /* one value would be silently dropped */
      snprintf(err, sizeof err, "%s given twice (each option but --set is given once)", s);
      return fail(err);
    }
    *slot = argv[++i];
    if (slot == &a->sets[a->nsets]) {
      a->nsets++;
    }
  }
  if (a->scenario == NULL) {
    usage(stderr);
    return fail("missing --scenario FILE");
  }
  return 0;
}

/* Load, override, and build the run's setup, checking everything a run
 * would check (once). 0 ok, 2 refused. */
static int load(const struct args *a, struct sitl_scenario *sc, struct sitl_sources *src, struct sitl_setup *setup)
{
  char err[1024];
  sitl_scenario_defaults(sc);
  sitl_sources_init(src);
  if (sitl_scenario_load_file_src(sc, src, a->scenario, err, sizeof err) != 0) {
    return fail(err);
  }
  for (int i = 0; i < a->nsets; i++) {
    if (sitl_scenario_set_src(sc, src, a->sets[i], err, sizeof err) != 0) {
      return fail(err);
    }
  }
  if (sitl_preflight_setup(setup, sc, src, err, sizeof err) != 0) {
    return fail(err);
  }
  return 0;
}

/* Refuse outputs equal to each other or to the scenario, then open both. */
static int open_outputs(const struct args *a, struct sitl_output *log, struct sitl_output *sum)
{
  const char *others[2] = {a->scenario, a->out};
  const char *others_opt[2] = {"--scenario", "--out"};
  char err[SITL_OUT_PATH_MAX + 256];
  int rc = SITL_OUT_OK;
  memset(log, 0, sizeof *log);
  memset(sum, 0, sizeof *sum);
  if (sitl_output_distinct("--out", a->out, others, others_opt, 1, err, sizeof err) != 0 ||
      sitl_output_distinct("--summary", a->summary, others, others_opt, 2, err, sizeof err) != 0) {
    return fail(err);
  }
  if (a->out != NULL) {
    rc = sitl_output_open(log, "--out", a->out, err, sizeof err);
  }
  if (rc == SITL_OUT_OK && a->summary != NULL) {
    rc = sitl_output_open(sum, "--summary", a->summary, err, sizeof err);
  }
  if (rc != SITL_OUT_OK) {
    sitl_output_abort(log);
    fprintf(stderr, PROG ": %s\n", err);
  }
  return rc;
}

/* Finish both outputs, then rename both: either both land or neither. */
static int close_outputs(struct sitl_output *log, struct sitl_output *sum)
{
  char err[SITL_OUT_PATH_MAX * 2 + 256];
  int rc = sitl_output_finish(log, err, sizeof err);
  if (rc == SITL_OUT_OK) {
    rc = sitl_output_finish(sum, err, sizeof err);
  }
  if (rc == SITL_OUT_OK) {
    rc = sitl_output_commit(log, err, sizeof err);
  }
  if (rc == SITL_OUT_OK) {
    rc = sitl_output_commit(sum, err, sizeof err);
  }
  if (rc != SITL_OUT_OK) {
    sitl_output_abort(log);
    sitl_output_abort(sum);
    fprintf(stderr, PROG ": %s\n", err);
  }
  return rc;
}

/* The one-line result (docs/SITL.md "Result line"). */
static void print_result(const struct sitl_metrics *m)
{
  printf("%s law=%s plant=%s %s t_end_s=%.9g rms_err_deg=%.6g,%.6g,%.6g max_err_after_1s_deg=%.6g,%.6g,%.6g "
         "effort=%.6g chattering=%.6g saturation_s=%.6g bad_input_events=%u\n",
         PROG, m->law, m->plant, m->diverged ? "diverged" : "completed", m->t_end, m->axis[0].rms_err_deg,
         m->axis[1].rms_err_deg, m->axis[2].rms_err_deg, m->axis[0].max_err_after_1s_deg,
         m->axis[1].max_err_after_1s_deg, m->axis[2].max_err_after_1s_deg, m->control_effort, m->chattering,
         m->saturation_time_s, (unsigned)m->bad_input_events);
}

static int run(const struct args *a, const struct sitl_setup *setup)
{
  struct sitl_output log, sum;
  struct sitl_metrics m;
  char err[512];
  int rc = open_outputs(a, &log, &sum);
  if (rc != SITL_OUT_OK) {
    return rc;
  }
  rc = sitl_run_setup(setup, log.fp, &m, err, sizeof err);
  if (rc == SITL_RUN_CONFIG) { /* preflight makes this unreachable; never leave a half file */
    sitl_output_abort(&log);
    sitl_output_abort(&sum);
    return fail(err);
  }
  if (sum.fp != NULL) {
    sitl_metrics_write_json(&m, sum.fp);
  }
  if (close_outputs(&log, &sum) != SITL_OUT_OK) {
    return 1;
  }
  if (a->out == NULL && a->summary == NULL && !a->quiet) {
    print_result(&m);
    if (fflush(stdout) != 0 || ferror(stdout)) {
      fprintf(stderr, PROG ": stdout: write error\n");
      return 1;
    }
  }
  if (rc == SITL_RUN_DIVERGED) {
    fprintf(stderr, PROG ": run diverged: %s%s\n", m.reason, a->out != NULL ? " (log written up to there)" : "");
    return 1;
  }
  return 0;
}

int main(int argc, char **argv)
{
  struct args a;
  struct sitl_scenario sc;
  struct sitl_sources src;
  static struct sitl_setup setup; /* large: not on the stack */
  int rc;

  memset(&a, 0, sizeof a);
  a.sets = calloc((size_t)argc + 1u, sizeof *a.sets);
  if (a.sets == NULL) {
    return fail("out of memory");
  }
  rc = parse_args(argc, argv, &a);
  if (rc == 0) {
    rc = load(&a, &sc, &src, &setup);
  }
  free(a.sets);
  if (rc == 0 && a.print) {
    struct sitl_scenario r = sc;
    sitl_scenario_resolve(&r);
    sitl_scenario_write_ini(&r, stdout);
    rc = 1;
  }
  if (rc != 1) {
    return (rc == 0) ? run(&a, &setup) : rc;
  }
  /* --help, --list-keys, --describe, --print-scenario: what they printed must have been written. */
  if (fflush(stdout) != 0 || ferror(stdout)) {
    fprintf(stderr, PROG ": stdout: write error\n");
    return 1;
  }
  return 0;
}
