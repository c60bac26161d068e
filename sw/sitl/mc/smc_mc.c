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
 * @file sw/sitl/mc/smc_mc.c
 * @brief Monte Carlo robustness campaign (docs/spec/SITL_INTERFACE.md "Companion
 *        programs"): N randomised variants of a scenario per law, run on J
 *        threads, one CSV row per run streamed in run order, resumable,
 *        shardable, optional Markdown/PNG report.
 *
 *   smc_mc --scenario FILE [--set SECTION.KEY=VALUE ...] --runs N [--jobs J]
 *          [--seed S] [--shard K/N] [--resume] --out RUNS.csv [--report DIR]
 *   smc_mc --merge --out RUNS.csv [--report DIR] PART.csv ...
 *
 * Design (docs/ROBUSTNESS.md):
 *  - The scenario is resolved BEFORE any draw, so the controller's model copy
 *    (ctrl.*, and indi.act_tau) stays at the scenario's nominal values while
 *    the plant is perturbed: robustness to model error, not re-tuning.
 *  - Run i of every law gets the same draw (mc_draw.c): a paired comparison.
 *  - Every configuration is checked before the first run (mc_setup.c), every
 *    output before the first run and every write when made (mc_out.c).
 *  - Rows are written in (law, i) order as soon as their predecessors are
 *    (mc_pool.c): same --seed, same bytes, whatever --jobs, shards or
 *    interruptions.
 */

#define _POSIX_C_SOURCE 200809L

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mc.h"

static long mc_cores(void)
{
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  return (n >= 1) ? n : 1;
}

/* The outputs, checked and opened before any run. */
static int open_outputs(const struct mc_opts *o, const struct mc_campaign *c, struct mc_out *out,
                        long div[MC_MAX_LAWS])
{
  int rc = mc_out_prepare(out, o->out, o->scenario);
  if (rc == 0 && o->report != NULL) {
    rc = mc_check_report_dir(o->report);
  }
  if (rc == 0) {
    rc = o->resume ? mc_out_resume(out, c, div) : mc_out_create(out, c);
  }
  return rc;
}

/* The lines on stdout after a finished campaign. */
static void print_summary(const struct mc_campaign *c, const struct mc_out *out, long ran, double wall,
                          long threads, const long div[MC_MAX_LAWS])
{
  const double rps = (wall > 0.0) ? (double)ran / wall : 0.0;
  printf("smc_mc: %ld runs (%d laws x %ld) in %.2f s on %ld threads: %.1f runs/s -> %s\n", ran, c->nlaws,
         c->count, wall, threads, rps, out->path);
  for (int k = 0; k < c->nlaws; k++) {
    printf("smc_mc: %-8s diverged %ld/%ld\n", c->laws[k]->name, div[k], c->count);
  }
  fflush(stdout);
}

/* After the pool: commit, or say what was kept and why. */
static int finish(const struct mc_campaign *c, struct mc_out *out, int rc, long refused)
{
  if (rc == MC_EXIT_SIGNAL) {
    if (out->rows > 0 || !out->created) {
      fprintf(stderr, "smc_mc: interrupted by %s: %ld of %ld rows kept in %s; rerun with --resume to finish\n",
              mc_signal_name(mc_stop_signal), out->rows, (long)c->nlaws * c->count, out->tmp);
    } else {
      fprintf(stderr, "smc_mc: interrupted by %s before the first row: nothing written\n",
              mc_signal_name(mc_stop_signal));
    }
    mc_out_close(out);
    return rc;
  }
  if (rc == 0 && refused > 0) {
    fprintf(stderr, "smc_mc: %ld runs refused their configuration while running (out of memory?)\n", refused);
    out->rows = 0;
    out->created = 1; /* these rows are not results: do not offer them to --resume */
    rc = MC_EXIT_INPUT;
  }
  if (rc != 0) {
    mc_out_close(out);
    return rc;
  }
  struct mc_meta m;
  mc_meta_of(c, &m);
  return mc_out_commit(out, &m);
}

int main(int argc, char **argv)
{
  static struct mc_opts o;
  static struct mc_campaign c;
  struct mc_out out;
  long div[MC_MAX_LAWS] = { 0 }, threads = 0, refused = 0;
  double wall = 0.0;
  int rc = mc_parse_args(argc, argv, &o);
  if (rc >= 0) {
    return rc;
  }
  mc_install_signals(); /* from here a signal stops the campaign or merge cleanly (before its first run too) */
  if (o.merge) {
    return mc_merge(&o);
  }
  if ((rc = mc_setup(&o, &c)) != 0 || (rc = open_outputs(&o, &c, &out, div)) != 0) {
    if (rc == MC_RESUME_DONE) {
      printf("smc_mc: %s is complete (its .meta names this campaign): nothing to run\n", o.out);
      rc = 0;
    }
    return rc;
  }
  const long before = out.rows;
  const long jobs = (o.jobs > 0) ? o.jobs : mc_cores();
  rc = mc_pool_run(&c, &out, jobs, div, &threads, &refused, &wall);
  const long ran = out.rows - before;
  if ((rc = finish(&c, &out, rc, refused)) != 0) {
    return rc;
  }
  print_summary(&c, &out, ran, wall, threads, div);
  if (o.report != NULL) {
    struct mc_meta m;
    char meta[1200];
    mc_meta_of(&c, &m);
    snprintf(meta, sizeof meta, "%s;threads=%ld;wall_s=%.3f;runs_per_s=%.2f", m.report, threads, wall,
             wall > 0.0 ? (double)ran / wall : 0.0);
    if (mc_launch_report(out.path, o.report, o.scenario, meta) != 0) {
      return MC_EXIT_IO;
    }
  }
  return 0;
}
