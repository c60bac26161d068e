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
 * @file bench/smc_bench.c
 * @brief Step-cost benchmark of the sliding-mode core (docs/spec/SITL_INTERFACE.md,
 *        "Companion programs"; not a test, nothing here is asserted).
 *
 *   smc_bench                      one line per law:
 *                                  bench law=NAME ns_per_step=X ratio_to_pid=Y
 *   smc_bench --law LAW --steps N  exactly N steps of LAW, exit 0
 *                                  (for valgrind --tool=callgrind)
 *   smc_bench --anchors            the Paparazzi anchors of issue 11, one line each:
 *                                  anchor name=NAME host_instr_per_step=N
 *                                  (callgrind, x86-64 gcc -O2, Paparazzi master
 *                                  f19834aa, ../shared/vendor/README.md);
 *                                  scripts/perf_report.sh sets every law against them
 *
 * LAW is smc, ntsmc, svntsmc, svntsmc_fa, ntsmc_dob, svntsmc_dob, smc_dob,
 * ismc, intsmc (smc_step with that law, tanh switch; the observer and
 * incremental laws get smc_feedback() every tick), pid
 * (baseline_pid_step, the Paparazzi-style Euler PID) or mixer
 * (smc_mixer_run, test-bed mode). Every law sees the same table of varied
 * inputs, drawn once from an integer PRNG: attitudes, body rates and Omr
 * spread over the flight envelope, and a setpoint that moves by less than the
 * arming threshold per tick (so SVNTSMC runs its ordinary tick, not a re-arm
 * every tick; arming is measured separately as svntsmc_arm, where every tick
 * is a setpoint step). Timing: clock_gettime(CLOCK_MONOTONIC) around batches
 * of steps; ns_per_step is the median of the batches, after warm-up batches.
 */

#define _POSIX_C_SOURCE 199309L

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "baseline_pid.h"
#include "smc_config.h"
#include "smc_controller.h"
#include "smc_mixer.h"

#define BENCH_TABLE 1024u   /* inputs cycled through (power of two) */
#define BENCH_BATCH 2048u   /* steps per timed batch */
#define BENCH_WARM 8        /* untimed warm-up batches */
#define BENCH_REPS 101      /* timed batches; the median is reported */

/** Laws of the benchmark; pid first, as every ratio refers to it. */
enum bench_law {
  BENCH_PID = 0,
  BENCH_SMC,
  BENCH_NTSMC,
  BENCH_SVNTSMC,
  BENCH_SVNTSMC_ARM,
  BENCH_SVNTSMC_FA,
  BENCH_NTSMC_DOB,
  BENCH_SVNTSMC_DOB,
  BENCH_SMC_DOB,
  BENCH_ISMC,
  BENCH_INTSMC,
  BENCH_MIXER,
  BENCH_LAW_COUNT
};

static const char *const bench_names[BENCH_LAW_COUNT] = {
  "pid", "smc", "ntsmc", "svntsmc", "svntsmc_arm", "svntsmc_fa", "ntsmc_dob", "svntsmc_dob", "smc_dob", "ismc", "intsmc",
  "mixer"
};

/** Paparazzi's steps measured like ours (host callgrind instructions per
 *  500 Hz step; ../shared/vendor/README.md): the targets of issue 11 are
 *  law <= indi_simple and law + mixer <= indi_simple + stock_mixer. */
static const struct {
  const char *name;
  unsigned instr;
} bench_anchors[] = {
  { "indi_simple", 1245u },          /* stabilization_indi_attitude_run, INDI-simple */
  { "stock_mixer", 243u },           /* motor_mixing_run, quad X */
  { "indi_simple+stock_mixer", 1488u },
  { "indi_wls", 69812u },            /* full INDI, WLS allocation (10 iterations) */
};

static struct smc_input bench_in[BENCH_TABLE];
static struct smc_input bench_in_step[BENCH_TABLE]; /* setpoint steps of 2 deg every tick */
static float bench_tau[BENCH_TABLE][3];

/* splitmix32-like integer generator: same table on every machine. */
static uint32_t bench_rng_state = 0x5eed1234u;

static uint32_t bench_rng_u32(void)
{
  uint32_t z = (bench_rng_state += 0x9e3779b9u);
  z = (z ^ (z >> 16)) * 0x85ebca6bu;
  z = (z ^ (z >> 13)) * 0xc2b2ae35u;
  return z ^ (z >> 16);
}

/** Uniform in [lo, hi) from 24 random bits (exact in float). */
static float bench_uniform(float lo, float hi)
{
  const float u = (float)(bench_rng_u32() >> 8) * (1.0f / 16777216.0f);
  return lo + (hi - lo) * u;
}

static void bench_fill(void)
{
  const float deg = SMC_PI / 180.0f;
  float sp[3] = { 0.0f, 0.0f, 0.0f };
  for (uint32_t k = 0; k < BENCH_TABLE; k++) {
    struct smc_input *in = &bench_in[k];
    for (int i = 0; i < 3; i++) {
      /* setpoint: a random walk of at most 0.5 deg per tick, kept in +-30 deg */
      sp[i] += bench_uniform(-0.5f, 0.5f) * deg;
      sp[i] = smc_clampf(sp[i], -30.0f * deg, 30.0f * deg);
      in->sp[i] = sp[i];
      in->sp_dot[i] = bench_uniform(-1.0f, 1.0f);
      in->sp_ddot[i] = bench_uniform(-5.0f, 5.0f);
      in->att[i] = sp[i] + bench_uniform(-20.0f, 20.0f) * deg;
      in->rates[i] = bench_uniform(-3.0f, 3.0f);
    }
    in->omr = bench_uniform(-200.0f, 200.0f);
    bench_in_step[k] = *in;
    for (int i = 0; i < 2; i++) {
      bench_in_step[k].sp[i] = (k & 1u) ? 2.0f * deg : 0.0f; /* steps > arm_threshold */
    }
    for (int i = 0; i < 3; i++) {
      bench_tau[k][i] = bench_uniform(-0.3f, 0.3f);
    }
    bench_tau[k][2] *= 0.05f; /* yaw torques are small (kM / kT) */
  }
}

/** All state of one benchmarked law. */
struct bench_ctx {
  enum bench_law law;
  struct smc_ctrl ctrl;
  struct smc_output out;
  struct baseline_pid pid;
  struct smc_mixer_config mix_cfg;
  struct smc_mixer_output mix_out;
  uint32_t k;
};

static volatile float bench_sink; /* keeps the results alive */

static int bench_setup(struct bench_ctx *c, enum bench_law law)
{
  memset(c, 0, sizeof(*c));
  c->law = law;
  struct smc_config cfg;
  smc_config_default(&cfg);
  cfg.sw = SMC_SWITCH_TANH;
  switch (law) {
    case BENCH_SMC: cfg.law = SMC_LAW_SMC; break;
    case BENCH_NTSMC: cfg.law = SMC_LAW_NTSMC; break;
    case BENCH_SVNTSMC:
    case BENCH_SVNTSMC_ARM: cfg.law = SMC_LAW_SVNTSMC; break;
    case BENCH_SVNTSMC_FA: cfg.law = SMC_LAW_SVNTSMC_FA; break;
    case BENCH_NTSMC_DOB: cfg.law = SMC_LAW_NTSMC_DOB; break;
    case BENCH_SVNTSMC_DOB: cfg.law = SMC_LAW_SVNTSMC_DOB; break;
    case BENCH_SMC_DOB: cfg.law = SMC_LAW_SMC_DOB; break;
    case BENCH_ISMC: cfg.law = SMC_LAW_ISMC; break;
    case BENCH_INTSMC: cfg.law = SMC_LAW_INTSMC; break;
    default: break;
  }
  const enum smc_err err = smc_init(&c->ctrl, &cfg);
  if (err != SMC_OK) {
    fprintf(stderr, "smc_bench: smc_init: %s\n", smc_err_str(err));
    return -1;
  }
  smc_enter(&c->ctrl);
  struct baseline_pid_gains g;
  baseline_pid_gains_default(&g);
  const enum baseline_pid_err perr = baseline_pid_init(&c->pid, &g, cfg.dt);
  if (perr != BASELINE_PID_OK) {
    fprintf(stderr, "smc_bench: baseline_pid_init: %s\n", baseline_pid_err_str(perr));
    return -1;
  }
  smc_mixer_config_default(&c->mix_cfg);
  return 0;
}

/** Run n steps of the context's law. */
static void bench_run(struct bench_ctx *c, uint32_t n)
{
  float acc = 0.0f;
  uint32_t k = c->k;
  switch (c->law) {
    case BENCH_PID:
      for (uint32_t s = 0; s < n; s++, k = (k + 1u) & (BENCH_TABLE - 1u)) {
        float u[3];
        baseline_pid_step(&c->pid, &bench_in[k], u);
        acc += u[0];
      }
      break;
    case BENCH_SMC:
    case BENCH_NTSMC:
    case BENCH_SVNTSMC:
    case BENCH_SVNTSMC_FA:
      for (uint32_t s = 0; s < n; s++, k = (k + 1u) & (BENCH_TABLE - 1u)) {
        smc_step(&c->ctrl, &bench_in[k], &c->out);
        acc += c->out.u[0];
      }
      break;
    case BENCH_NTSMC_DOB:
    case BENCH_SVNTSMC_DOB:
    case BENCH_SMC_DOB:
    case BENCH_ISMC:
    case BENCH_INTSMC:
      /* with the mixer's report every tick, as in flight (the table's
       * torques stand in for the realised ones) */
      for (uint32_t s = 0; s < n; s++, k = (k + 1u) & (BENCH_TABLE - 1u)) {
        smc_step(&c->ctrl, &bench_in[k], &c->out);
        (void)smc_feedback(&c->ctrl, bench_tau[k]);
        acc += c->out.u[0];
      }
      break;
    case BENCH_SVNTSMC_ARM:
      for (uint32_t s = 0; s < n; s++, k = (k + 1u) & (BENCH_TABLE - 1u)) {
        smc_step(&c->ctrl, &bench_in_step[k], &c->out);
        acc += c->out.u[0];
      }
      break;
    case BENCH_MIXER:
      for (uint32_t s = 0; s < n; s++, k = (k + 1u) & (BENCH_TABLE - 1u)) {
        smc_mixer_run(&c->mix_cfg, 0.0f, bench_tau[k], false, &c->mix_out);
        acc += c->mix_out.T[0];
      }
      break;
    default:
      break;
  }
  c->k = k;
  bench_sink = acc;
}

static double bench_now_ns(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int bench_cmp_double(const void *a, const void *b)
{
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/** Median ns per step of one law. */
static double bench_time(struct bench_ctx *c)
{
  double t[BENCH_REPS];
  for (int w = 0; w < BENCH_WARM; w++) {
    bench_run(c, BENCH_BATCH);
  }
  for (int r = 0; r < BENCH_REPS; r++) {
    const double t0 = bench_now_ns();
    bench_run(c, BENCH_BATCH);
    t[r] = (bench_now_ns() - t0) / (double)BENCH_BATCH;
  }
  qsort(t, BENCH_REPS, sizeof(t[0]), bench_cmp_double);
  return t[BENCH_REPS / 2];
}

/* The law list comes from bench_names, so a law added there is listed. */
static void bench_usage(FILE *f)
{
  fprintf(f, "usage: smc_bench [--law LAW --steps N | --anchors]\n  LAW:");
  for (int i = 0; i < BENCH_LAW_COUNT; i++) {
    fprintf(f, " %s", bench_names[i]);
  }
  fprintf(f, "; N: 1..4000000000\n");
}

int main(int argc, char **argv)
{
  static struct bench_ctx ctx; /* static: no large stack frame */
  const char *law_name = NULL;
  const char *steps_arg = NULL;
  for (int a = 1; a < argc; a++) {
    if (strcmp(argv[a], "--law") == 0 && a + 1 < argc) {
      law_name = argv[++a];
    } else if (strcmp(argv[a], "--steps") == 0 && a + 1 < argc) {
      steps_arg = argv[++a];
    } else if (strcmp(argv[a], "--anchors") == 0 && argc == 2) {
      for (size_t i = 0; i < sizeof bench_anchors / sizeof bench_anchors[0]; i++) {
        printf("anchor name=%s host_instr_per_step=%u\n", bench_anchors[i].name, bench_anchors[i].instr);
      }
      return 0;
    } else if (strcmp(argv[a], "--help") == 0 || strcmp(argv[a], "-h") == 0) {
      bench_usage(stdout);
      return 0;
    } else {
      fprintf(stderr, "smc_bench: unknown or incomplete argument '%s'\n", argv[a]);
      bench_usage(stderr);
      return 2;
    }
  }
  if ((law_name == NULL) != (steps_arg == NULL)) {
    fprintf(stderr, "smc_bench: --law and --steps go together\n");
    bench_usage(stderr);
    return 2;
  }
  bench_fill();

  if (law_name != NULL) {
    int law = -1;
    for (int i = 0; i < BENCH_LAW_COUNT; i++) {
      if (strcmp(law_name, bench_names[i]) == 0) {
        law = i;
      }
    }
    if (law < 0) {
      fprintf(stderr, "smc_bench: unknown law '%s'\n", law_name);
      bench_usage(stderr);
      return 2;
    }
    char *end = NULL;
    const unsigned long long n = strtoull(steps_arg, &end, 10);
    if (end == steps_arg || *end != '\0' || steps_arg[0] == '-' || n < 1ull || n > 4000000000ull) {
      fprintf(stderr, "smc_bench: --steps must be an integer in 1..4000000000, got '%s'\n", steps_arg);
      return 2;
    }
    if (bench_setup(&ctx, (enum bench_law)law) != 0) {
      return 1;
    }
    bench_run(&ctx, (uint32_t)n);
    return 0;
  }

  double ns[BENCH_LAW_COUNT];
  for (int i = 0; i < BENCH_LAW_COUNT; i++) {
    if (bench_setup(&ctx, (enum bench_law)i) != 0) {
      return 1;
    }
    ns[i] = bench_time(&ctx);
  }
  /* Print the laws first, the baseline and the mixer after (pid ratio = 1). */
  static const enum bench_law order[BENCH_LAW_COUNT] = {
    BENCH_SMC, BENCH_NTSMC, BENCH_SVNTSMC, BENCH_SVNTSMC_ARM, BENCH_SVNTSMC_FA, BENCH_NTSMC_DOB,
    BENCH_SVNTSMC_DOB, BENCH_SMC_DOB, BENCH_PID, BENCH_MIXER
  };
  for (int j = 0; j < BENCH_LAW_COUNT; j++) {
    const int i = (int)order[j];
    printf("bench law=%s ns_per_step=%.1f ratio_to_pid=%.2f\n", bench_names[i], ns[i],
           ns[i] / ns[BENCH_PID]);
  }
  /* the anchors are instruction counts: scripts/perf_report.sh compares */
  for (size_t i = 0; i < sizeof bench_anchors / sizeof bench_anchors[0]; i++) {
    printf("anchor name=%s host_instr_per_step=%u\n", bench_anchors[i].name, bench_anchors[i].instr);
  }
  return 0;
}
