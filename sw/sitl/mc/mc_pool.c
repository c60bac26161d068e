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
 * @file sw/sitl/mc/mc_pool.c
 * @brief The workers and the in-order writer.
 *
 * J threads take jobs in order from a shared counter and fly them; the main
 * thread writes row j as soon as rows 0..j-1 are written (results that
 * finish early wait in a ring of MC_WINDOW slots; a worker does not start a
 * job more than MC_WINDOW ahead of the writer, so memory does not grow with
 * the campaign). Every row is flushed when written. SIGINT/SIGTERM: no new
 * job starts, the running ones finish, every row that can be written in
 * order is, and the caller exits 130 with the partial file kept.
 */

#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <pthread.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "mc.h"

#define MC_WINDOW 4096L

volatile int mc_stop_signal = 0;

static void on_signal(int sig)
{
  mc_stop_signal = sig;
}

/* Every signal whose default is to end the process and that can be caught
 * (docs/SCALING.md section 2): each stops the campaign the same way. */
static const int stop_signals[] = { SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM,
                                    SIGVTALRM, SIGPROF, SIGXCPU, SIGXFSZ };

void mc_install_signals(void)
{
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  for (size_t i = 0; i < sizeof stop_signals / sizeof stop_signals[0]; i++) {
    sigaction(stop_signals[i], &sa, NULL);
  }
  /* A reader that closes the pipe early: writes then fail with EPIPE, and
   * are reported as the write errors they are (exit 1), not a silent death. */
  sa.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &sa, NULL);
}

const char *mc_signal_name(int sig)
{
  static const char *const names[] = { "SIGINT", "SIGTERM", "SIGHUP", "SIGQUIT", "SIGUSR1", "SIGUSR2",
                                       "SIGALRM", "SIGVTALRM", "SIGPROF", "SIGXCPU", "SIGXFSZ" };
  for (size_t i = 0; i < sizeof stop_signals / sizeof stop_signals[0]; i++) {
    if (stop_signals[i] == sig) {
      return names[i];
    }
  }
  return "a signal";
}

struct slot {
  int ready;
  int rc;
  struct sitl_metrics m;
};

struct pool {
  const struct mc_campaign *c;
  long total;          ///< jobs of the shard
  long next;           ///< next job to start
  long written;        ///< next job to write
  int stop;            ///< no new job (signal or write error)
  struct slot *slots;  ///< [MC_WINDOW], job j in slot j % MC_WINDOW
  pthread_mutex_t lock;
  pthread_cond_t ready_cv, space_cv;
};

/* Law and run index of job j. */
static void job_of(const struct mc_campaign *c, long j, int *k, long *i)
{
  *k = (int)(j / c->count);
  *i = c->first + j % c->count;
}

static void fly(const struct mc_campaign *c, long job, struct slot *s)
{
  int k;
  long i;
  struct mc_draw d;
  struct sitl_scenario sc;
  job_of(c, job, &k, &i);
  mc_make_draw(&c->base, c->seed, i, &d);
  mc_apply_draw(&c->base, &d, &sc);
  snprintf(sc.run.law, sizeof sc.run.law, "%s", c->laws[k]->name);
  /* the rows carry no disturbance torque: not computed (sitl_sim.h) */
  s->rc = sitl_run_ex_flags(&sc, NULL, &s->m, SITL_RUN_NO_DISTURBANCE, NULL, 0);
}

static void *worker(void *arg)
{
  struct pool *p = arg;
  pthread_mutex_lock(&p->lock);
  for (;;) {
    while (!p->stop && !mc_stop_signal && p->next < p->total && p->next >= p->written + MC_WINDOW) {
      pthread_cond_wait(&p->space_cv, &p->lock);
    }
    if (p->stop || mc_stop_signal || p->next >= p->total) {
      break;
    }
    const long job = p->next++;
    pthread_mutex_unlock(&p->lock);
    struct slot s;
    fly(p->c, job, &s);
    pthread_mutex_lock(&p->lock);
    s.ready = 1;
    p->slots[job % MC_WINDOW] = s;
    pthread_cond_broadcast(&p->ready_cv);
  }
  pthread_mutex_unlock(&p->lock);
  return NULL;
}

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Write the row of job j from its slot; @return 0 or MC_EXIT_IO. */
static int write_row(const struct mc_campaign *c, struct mc_out *out, long j, const struct slot *s,
                     long div[MC_MAX_LAWS], long *refused)
{
  int k;
  long i;
  struct mc_draw d;
  char row[MC_ROW_LEN];
  job_of(c, j, &k, &i);
  mc_make_draw(&c->base, c->seed, i, &d);
  if (mc_csv_row(row, sizeof row, c->laws[k]->name, i, &d, s->rc, &s->m) != 0) {
    fprintf(stderr, "smc_mc: row of %s run %ld too long\n", c->laws[k]->name, i);
    return MC_EXIT_IO;
  }
  div[k] += (s->rc == SITL_RUN_DIVERGED);
  *refused += (s->rc == SITL_RUN_CONFIG);
  return mc_out_line(out, row);
}

/* Wait (bounded, so signals and progress are seen) for the next row. */
static int wait_next(struct pool *p, double t0, long start, int tty)
{
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  ts.tv_nsec += 200000000L;
  if (ts.tv_nsec >= 1000000000L) {
    ts.tv_sec++;
    ts.tv_nsec -= 1000000000L;
  }
  while (!p->slots[p->written % MC_WINDOW].ready) {
    if (pthread_cond_timedwait(&p->ready_cv, &p->lock, &ts) == ETIMEDOUT) {
      if (tty) {
        const double el = now_s() - t0;
        fprintf(stderr, "\rsmc_mc: %ld/%ld runs, %.1f s, %.0f runs/s   ", p->written, p->total, el,
                el > 0.0 ? (double)(p->written - start) / el : 0.0);
      }
      return 0;
    }
  }
  return 0;
}

/* The writer loop, run by the calling thread; @return 0 or an exit code. */
static int write_loop(struct pool *p, struct mc_out *out, long div[MC_MAX_LAWS], long *refused, double t0)
{
  const long start = p->written;
  const int tty = isatty(STDERR_FILENO);
  int rc = 0;
  pthread_mutex_lock(&p->lock);
  while (p->written < p->total && rc == 0) {
    wait_next(p, t0, start, tty);
    struct slot *s = &p->slots[p->written % MC_WINDOW];
    if (!s->ready) {
      if (mc_stop_signal && !p->stop) {
        p->stop = 1; /* let the running jobs finish, then write what is in order */
        pthread_cond_broadcast(&p->space_cv);
      }
      if (mc_stop_signal && p->next == p->written) {
        break;
      }
      continue;
    }
    const struct slot done = *s;
    s->ready = 0;
    const long j = p->written++;
    pthread_cond_broadcast(&p->space_cv);
    pthread_mutex_unlock(&p->lock);
    rc = write_row(p->c, out, j, &done, div, refused);
    pthread_mutex_lock(&p->lock);
  }
  p->stop = 1;
  pthread_cond_broadcast(&p->space_cv);
  pthread_mutex_unlock(&p->lock);
  if (tty) {
    fputc('\n', stderr);
  }
  return rc != 0 ? rc : (p->written < p->total ? MC_EXIT_SIGNAL : 0);
}

/**
 * Fly jobs out->rows .. total-1 of the shard on `jobs` threads, writing
 * each row in order. div[k] counts the diverged rows of law k written.
 * @return 0, MC_EXIT_IO or MC_EXIT_SIGNAL.
 */
int mc_pool_run(const struct mc_campaign *c, struct mc_out *out, long jobs, long div[MC_MAX_LAWS],
                long *threads, long *refused, double *wall)
{
  static struct pool p;
  memset(&p, 0, sizeof p);
  p.c = c;
  p.total = (long)c->nlaws * c->count;
  p.next = p.written = out->rows;
  p.slots = calloc((size_t)MC_WINDOW, sizeof *p.slots);
  pthread_t *th = calloc((size_t)jobs, sizeof *th);
  if (p.slots == NULL || th == NULL) {
    free(p.slots);
    free(th);
    fprintf(stderr, "smc_mc: out of memory\n");
    return MC_EXIT_IO;
  }
  pthread_mutex_init(&p.lock, NULL);
  pthread_cond_init(&p.ready_cv, NULL);
  pthread_cond_init(&p.space_cv, NULL);
  const double t0 = now_s();
  long started = 0;
  for (long j = 0; j < jobs && j < p.total - p.next; j++) {
    if (pthread_create(&th[started], NULL, worker, &p) == 0) {
      started++;
    }
  }
  int rc = 0;
  if (started == 0 && p.next < p.total) {
    fprintf(stderr, "smc_mc: cannot start a worker thread\n");
    rc = MC_EXIT_IO;
  } else {
    rc = write_loop(&p, out, div, refused, t0);
  }
  for (long j = 0; j < started; j++) {
    pthread_join(th[j], NULL);
  }
  *wall = now_s() - t0;
  *threads = started;
  free(th);
  free(p.slots);
  return rc;
}
