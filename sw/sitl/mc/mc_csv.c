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
 * @file sw/sitl/mc/mc_csv.c
 * @brief One row of the runs CSV (docs/ROBUSTNESS.md), formatted
 *        into a buffer so that it is written, flushed and checked at once,
 *        and the key of a row read back (resume, merge).
 */

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "mc.h"

const char mc_csv_header[] =
  "law,run,seed,Jxx,Jyy,Jzz,c,kT,kM,motor_tau,wind_speed,gust_amp,noise_scale,"
  "status,diverged,t_end,"
  "rms_phi_deg,rms_theta_deg,rms_psi_deg,"
  "max_phi_deg,max_theta_deg,max_psi_deg,"
  "settling_phi_s,overshoot_phi_pct,"
  "control_effort,chattering,saturation_time_s,bad_input_ticks,bad_input_events\n";

/** A buffer being filled; full = something did not fit. */
struct sbuf {
  char *p;
  size_t len, used;
  int full;
};

static void put(struct sbuf *b, const char *fmt, ...)
{
  if (b->full) {
    return;
  }
  va_list ap;
  va_start(ap, fmt);
  const int n = vsnprintf(b->p + b->used, b->len - b->used, fmt, ap);
  va_end(ap);
  if (n < 0 || (size_t)n >= b->len - b->used) {
    b->full = 1;
    return;
  }
  b->used += (size_t)n;
}

static void put_double(struct sbuf *b, double v)
{
  if (isfinite(v)) {
    put(b, ",%.9g", v);
  } else {
    put(b, ","); /* empty field: not defined (NaN) */
  }
}

static void put_metrics(struct sbuf *b, const struct sitl_metrics *m)
{
  put_double(b, m->t_end);
  for (int a = 0; a < 3; a++) {
    put_double(b, m->axis[a].rms_err_deg);
  }
  for (int a = 0; a < 3; a++) {
    put_double(b, m->axis[a].max_err_after_1s_deg);
  }
  put_double(b, m->axis[0].settling_time_s);
  put_double(b, m->axis[0].overshoot_pct);
  put_double(b, m->control_effort);
  put_double(b, m->chattering);
  put_double(b, m->saturation_time_s);
  put(b, ",%u,%u\n", (unsigned)m->bad_input_ticks, (unsigned)m->bad_input_events);
}

int mc_csv_row(char *buf, size_t len, const char *law, long i, const struct mc_draw *d, int rc,
               const struct sitl_metrics *m)
{
  struct sbuf b = { buf, len, 0u, 0 };
  put(&b, "%s,%ld,%llu", law, i, (unsigned long long)d->seed);
  const double p[] = { d->Jxx, d->Jyy, d->Jzz, d->c, d->kT, d->kM, d->motor_tau, d->wind_speed,
                       d->gust_amp, d->noise_scale };
  for (size_t j = 0; j < sizeof p / sizeof p[0]; j++) {
    put_double(&b, p[j]);
  }
  const char *status = (rc == SITL_RUN_OK) ? "ok" : (rc == SITL_RUN_DIVERGED ? "diverged" : "config");
  put(&b, ",%s,%d", status, rc == SITL_RUN_DIVERGED ? 1 : 0);
  if (rc == SITL_RUN_CONFIG) {
    put(&b, ",,,,,,,,,,,,,,\n"); /* the 14 metric fields, empty */
  } else {
    put_metrics(&b, m);
  }
  return b.full ? -1 : 0;
}

/**
 * The law, run index and diverged flag of a row (fields 1, 2 and 15);
 * @return 0, or -1 when the line is not a row of this format.
 */
int mc_csv_row_key(const char *line, char *law, size_t lawlen, long *run, int *diverged)
{
  const char *c1 = strchr(line, ',');
  if (c1 == NULL || c1 == line || (size_t)(c1 - line) >= lawlen) {
    return -1;
  }
  memcpy(law, line, (size_t)(c1 - line));
  law[c1 - line] = '\0';
  char *end = NULL;
  *run = strtol(c1 + 1, &end, 10);
  if (end == c1 + 1 || *end != ',' || *run < 0) {
    return -1;
  }
  const char *f = end;
  for (int k = 2; k < 14 && f != NULL; k++) { /* to the comma before field 15 */
    f = strchr(f + 1, ',');
  }
  if (f == NULL || (f[1] != '0' && f[1] != '1') || f[2] != ',') {
    return -1;
  }
  *diverged = (f[1] == '1');
  return 0;
}

/** 0 when line is the row of (law, run) (its diverged flag in *diverged), -1 otherwise. */
int mc_csv_row_is(const char *line, const char *law, long run, int *diverged)
{
  char got[SITL_LAW_NAME_MAX + 1];
  long r = -1;
  if (mc_csv_row_key(line, got, sizeof got, &r, diverged) != 0 || strcmp(got, law) != 0 || r != run) {
    return -1;
  }
  return 0;
}
