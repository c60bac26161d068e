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
 * @file sw/sitl/mc/mc.h
 * @brief smc_mc internals: the campaign, its options and the modules that
 *        share them (draws, CSV rows, output files, the worker pool, merge).
 *
 * A campaign is nlaws x runs jobs; job j is law j / count, run first + j %
 * count, where [first, first + count) is the shard's slice of the run
 * indices (all of them without --shard). Rows are written in job order
 * (law-major), which is the order of the single-process file, so shards
 * merged law by law give the same bytes.
 */

#ifndef MC_H
#define MC_H

#include <stdint.h>
#include <stdio.h>

#include "sitl_columns.h"
#include "sitl_controller.h"
#include "sitl_scenario.h"
#include "sitl_sim.h"

#define MC_MAX_LAWS 16
#define MC_MAX_SETS 256
#define MC_MAX_RUNS 10000000L /* per law; memory does not grow with it (rows are streamed) */
#define MC_MAX_PARTS 1000
#define MC_ERR_LEN 1024
#define MC_PATH_LEN 4096
#define MC_ROW_LEN 1024

/** Exit codes (docs/SCALING.md section 2). */
#define MC_EXIT_OK 0
#define MC_EXIT_IO 1      ///< an output could not be written
#define MC_EXIT_INPUT 2   ///< bad usage, scenario, configuration or input file
#define MC_EXIT_SIGNAL 130 ///< stopped by a signal (SIGINT, SIGTERM, SIGHUP, ...: finished rows kept)
#define MC_RESUME_DONE (-2) ///< mc_out_resume(): the shard part is already complete (not an exit code)

/** The command line. */
struct mc_opts {
  const char *scenario, *out, *report;
  const char *sets[MC_MAX_SETS];
  int nsets;
  long runs;           ///< runs per law, -1 = not given
  long jobs;           ///< threads, 0 = all cores
  uint64_t seed;
  int shard_k, shard_n; ///< --shard K/N (1 <= K <= N), 1/1 without
  int resume;          ///< --resume
  int merge;           ///< --merge
  const char *parts[MC_MAX_PARTS]; ///< --merge inputs
  int nparts;
  int quiet;           ///< mc_setup for --merge's draws: no message, no check of the drawn runs
};

/** A resolved campaign (or one shard of it). */
struct mc_campaign {
  struct sitl_scenario base;       ///< resolved nominal scenario
  const struct sitl_controller *laws[MC_MAX_LAWS]; ///< registry rows
  int nlaws;
  long runs;                       ///< runs per law of the whole campaign
  uint64_t seed;
  int shard_k, shard_n;
  long first, count;               ///< this shard's run indices [first, first + count)
  uint64_t hash;                   ///< scenario identity (mc_campaign_hash)
  char scenario[MC_PATH_LEN];      ///< --scenario as given (named in the report)
  char sets[300];                  ///< the --set list for the report ("a.b=1 c.d=2")
  int fault_cols;                  ///< mc_draws_faults(&base.mc): the CSV has the fault columns
};

/** What was drawn for run i (identical for every law). */
struct mc_draw {
  uint64_t seed;       ///< run.seed of the variant
  double Jxx, Jyy, Jzz, c, kT, kM, motor_tau;
  double wind_speed;   ///< mean wind, m/s
  double gust_amp;     ///< 1-cosine gust peak, m/s (scaled with the wind)
  double noise_scale;  ///< factor on the configured sensor noise
  /* issue 23: the faults of the run (drawn when the [mc] fault keys ask for
   * them, the scenario's otherwise), recorded when fault_cols is set */
  int fault_cols;      ///< the campaign draws faults: the CSV has the fault columns
  int rotor;           ///< fault.rotor, 0 = none
  double rotor_eff, rotor_t; ///< fault.rotor_eff, fault.rotor_t
  double lag_scale;    ///< fault.lag_scale
  double gyro_bias[3]; ///< sensors.gyro_bias_p/_q/_r, deg/s (the scenario's plus the drawn one)
  double vib_amp, vib_hz, vib_phase; ///< sensors.vib_*
  int delay;           ///< sensors.delay, ticks
};

/* mc_cli.c */
int mc_parse_args(int argc, char **argv, struct mc_opts *o);
void mc_usage(FILE *fp);
/** "smc_mc: MESSAGE" on stderr; @return code. */
int mc_fail(int code, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* mc_setup.c: scenario, laws, shard slice, validation before any run. */
int mc_setup(const struct mc_opts *o, struct mc_campaign *c);
uint64_t mc_campaign_hash(const struct mc_campaign *c);

/* mc_draw.c */
/** true when an [mc] fault key asks for fault draws (then the CSV records them). */
int mc_draws_faults(const struct sitl_mc_config *mc);
/** The [mc] fault ranges of sc are ordered (min <= max, whole delays); 0, or 1
 *  with err naming both keys, their values and where they came from (src may be NULL). */
int mc_check_fault_ranges(const struct sitl_scenario *sc, const struct sitl_sources *src, char *err,
                          size_t errlen);
void mc_make_draw(const struct sitl_scenario *base, uint64_t S, long i, struct mc_draw *d);
void mc_apply_draw(const struct sitl_scenario *base, const struct mc_draw *d, struct sitl_scenario *sc);

/* mc_csv.c */
/** The header line of the runs CSV, from the same column table as the rows. */
const char *mc_csv_header(void);
/** The header of a campaign with (fault_cols != 0) or without the fault columns. */
const char *mc_csv_header_for(int fault_cols);
/** The last column of every runs CSV: the row's checksum (mc_crc32). */
#define MC_CRC_COLUMN "crc32"
/** --describe: the JSON of sitl_describe.h with "runs_columns"; the exit code. */
int mc_describe(FILE *fp);
/** That column table and its length (tests): without the fault columns. */
const struct sitl_col *mc_csv_columns(size_t *n);
/** The column table with (fault_cols != 0) or without the fault columns. */
const struct sitl_col *mc_csv_columns_for(int fault_cols, size_t *n);
/** What column c of the runs CSV holds, from the way it is written: "key" (law,
 *  run, seed), "drawn" (a drawn plant, wind or noise parameter), "outcome"
 *  (status, diverged), "metric", "fault" (a drawn fault parameter), "check"
 *  (the checksum: no accessor). For --describe, so that no tool lists them. */
const char *mc_csv_role(const struct sitl_col *c);
int mc_csv_row(char *buf, size_t len, const char *law, long i, const struct mc_draw *d, int rc,
               const struct sitl_metrics *m);
/** The cell of column col (< the table's length) in that row. */
void mc_csv_cell(size_t col, const char *law, long i, const struct mc_draw *d, int rc,
                 const struct sitl_metrics *m, struct sitl_cell *cell);
/** CRC-32 of n bytes (zlib's): the crc32 field that ends every row. */
uint32_t mc_crc32(const char *p, size_t n);
int mc_csv_row_key(const char *line, char *law, size_t lawlen, long *run, int *diverged);

/* mc_check.c: a row read back (--resume, --merge) against what the campaign writes there. */
/** What the row must be: law, run and, when known, that run's fresh draw. */
struct mc_row_want {
  const char *law;
  long run;
  const struct mc_draw *draw; ///< NULL: the drawn columns are only parsed (not recomputed)
  int fault_cols;             ///< the campaign's rows have the fault columns (mc_csv_columns_for)
};
/**
 * 0 when the n bytes of line are a row this campaign could have written
 * for w (its diverged flag in *diverged); -1 otherwise, with the field and
 * the reason in err ("field 4 (Jxx): '0.02' where run 3 draws '0.0213'").
 */
int mc_csv_row_check(const char *line, size_t n, const struct mc_row_want *w, int *diverged, char *err,
                     size_t errlen);

struct mc_meta;

/* mc_out.c: output files (docs/SCALING.md section 2). */
struct mc_out {
  char path[MC_PATH_LEN]; ///< the target (--out)
  char tmp[MC_PATH_LEN];  ///< what is written: PATH.partial (PATH itself in direct mode)
  char meta[MC_PATH_LEN]; ///< the campaign identity beside tmp: PATH.partial.meta
  FILE *fp;
  int direct;             ///< target is not a regular file (a device, a pipe): written in place
  long rows;              ///< rows in the file
  int created;            ///< this invocation created tmp (removed again if it holds no row)
  int fault_cols;         ///< header with the fault columns (set by a merge before mc_out_create)
};
int mc_out_prepare(struct mc_out *o, const char *path, const char *scenario);
int mc_out_create(struct mc_out *o, const struct mc_campaign *c);
int mc_out_resume(struct mc_out *o, const struct mc_campaign *c, long div[MC_MAX_LAWS]);
int mc_out_line(struct mc_out *o, const char *line);
int mc_out_lock(const struct mc_out *o);
/** Close, check and rename into place, with PATH.meta naming the campaign m (NULL: none, direct mode). */
int mc_out_commit(struct mc_out *o, const struct mc_meta *m);
void mc_out_close(struct mc_out *o);
int mc_check_report_dir(const char *dir);

/** The identity of a campaign file, from its .meta sidecar. */
struct mc_meta {
  uint64_t hash, seed;
  long runs, first, count;
  int shard_k, shard_n;
  char laws[512];
  char scenario[MC_PATH_LEN];
  char report[1024];          ///< fixed part of the report's --meta
};
void mc_meta_of(const struct mc_campaign *c, struct mc_meta *m);
int mc_meta_write(const char *path, const struct mc_meta *m);
int mc_meta_read(const char *path, struct mc_meta *m, char *err, size_t errlen);
int mc_meta_same(const struct mc_meta *a, const struct mc_meta *b, int same_shard);

/* mc_pool.c: the workers and the in-order writer. */
extern volatile int mc_stop_signal;
void mc_install_signals(void);
/** "SIGHUP" for SIGHUP, ... (the signals mc_install_signals catches). */
const char *mc_signal_name(int sig);
int mc_pool_run(const struct mc_campaign *c, struct mc_out *out, long jobs, long div[MC_MAX_LAWS],
                long *threads, long *refused, double *wall);

/* mc_merge.c */
int mc_merge(const struct mc_opts *o);

/* mc_launch_report.c: mc_report.py next to the executable, or SMC_MC_REPORT */
int mc_launch_report_check(void);
int mc_launch_report(const char *csv, const char *dir, const char *scenario, const char *meta);

#endif /* MC_H */
