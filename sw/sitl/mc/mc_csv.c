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
 *
 * Every row ends with one more field after the table's columns, crc32: the
 * CRC-32 (zlib's, 8 lowercase hex digits) of the row's bytes before the
 * comma that precedes it, so that an edited or corrupted row kept by
 * --resume or given to --merge is refused (mc_check.c).
 */

#include <inttypes.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "mc.h"

/** What one row shows: run i of a law, its draw and its result. */
struct mc_row {
  const char *law;
  long i;
  const struct mc_draw *d;
  int rc;
  const struct sitl_metrics *m;
};

#define ROW(p) ((const struct mc_row *)(p))

static void g_law(const void *r, int k, struct sitl_cell *c) { (void)k; sitl_cell_text(c, ROW(r)->law); }
static void g_run(const void *r, int k, struct sitl_cell *c) { (void)k; sitl_cell_uint(c, (unsigned long long)ROW(r)->i); }
static void g_seed(const void *r, int k, struct sitl_cell *c) { (void)k; sitl_cell_uint(c, ROW(r)->d->seed); }

/* The drawn parameters, in column order. */
static void g_draw(const void *r, int k, struct sitl_cell *c)
{
  const struct mc_draw *d = ROW(r)->d;
  const double p[] = { d->Jxx, d->Jyy, d->Jzz, d->c, d->kT, d->kM, d->motor_tau, d->wind_speed,
                       d->gust_amp, d->noise_scale };
  sitl_cell_num(c, p[k]);
}

/* The run's faults (issue 23), in column order: only in a campaign that draws them. */
static void g_fault(const void *r, int k, struct sitl_cell *c)
{
  const struct mc_draw *d = ROW(r)->d;
  if (k == 0) {
    sitl_cell_uint(c, (unsigned long long)d->rotor);
  } else if (k == 10) {
    sitl_cell_uint(c, (unsigned long long)d->delay);
  } else {
    const double v[] = { 0.0, d->rotor_eff, d->rotor_t, d->lag_scale, d->gyro_bias[0], d->gyro_bias[1],
                         d->gyro_bias[2], d->vib_amp, d->vib_hz, d->vib_phase };
    sitl_cell_num(c, v[k]);
  }
}

static void g_status(const void *r, int k, struct sitl_cell *c)
{
  const int rc = ROW(r)->rc;
  (void)k;
  sitl_cell_text(c, (rc == SITL_RUN_OK) ? "ok" : (rc == SITL_RUN_DIVERGED ? "diverged" : "config"));
}

static void g_diverged(const void *r, int k, struct sitl_cell *c)
{
  (void)k;
  sitl_cell_uint(c, ROW(r)->rc == SITL_RUN_DIVERGED ? 1u : 0u);
}

/* The metrics, in column order; every one empty for a refused configuration. */
static void g_metric(const void *r, int k, struct sitl_cell *c)
{
  const struct sitl_metrics *m = ROW(r)->m;
  if (ROW(r)->rc == SITL_RUN_CONFIG) {
    sitl_cell_text(c, "");
  } else if (k == 12) {
    sitl_cell_uint(c, m->bad_input_ticks);
  } else if (k == 13) {
    sitl_cell_uint(c, m->bad_input_events);
  } else if (k >= 14) {
    sitl_cell_num(c, m->chattering_axis[k - 14]);
  } else {
    const double v[] = { m->t_end, m->axis[0].rms_err_deg, m->axis[1].rms_err_deg, m->axis[2].rms_err_deg,
                         m->axis[0].max_err_after_1s_deg, m->axis[1].max_err_after_1s_deg,
                         m->axis[2].max_err_after_1s_deg, m->axis[0].settling_time_s,
                         m->axis[0].overshoot_pct, m->control_effort, m->chattering, m->saturation_time_s };
    sitl_cell_num(c, v[k]);
  }
}

/* The runs CSV (docs/ROBUSTNESS.md): header and rows from this one table. */
static const struct sitl_col columns[] = {
  {"law", "", g_law, 0}, {"run", "", g_run, 0}, {"seed", "", g_seed, 0},
  {"Jxx", "kg m^2", g_draw, 0}, {"Jyy", "kg m^2", g_draw, 1}, {"Jzz", "kg m^2", g_draw, 2},
  {"c", "m", g_draw, 3}, {"kT", "N s^2", g_draw, 4}, {"kM", "N m s^2", g_draw, 5},
  {"motor_tau", "s", g_draw, 6}, {"wind_speed", "m/s", g_draw, 7}, {"gust_amp", "m/s", g_draw, 8},
  {"noise_scale", "", g_draw, 9},
  {"status", "", g_status, 0}, {"diverged", "", g_diverged, 0},
  {"t_end", "s", g_metric, 0},
  {"rms_phi_deg", "deg", g_metric, 1}, {"rms_theta_deg", "deg", g_metric, 2}, {"rms_psi_deg", "deg", g_metric, 3},
  {"max_phi_deg", "deg", g_metric, 4}, {"max_theta_deg", "deg", g_metric, 5}, {"max_psi_deg", "deg", g_metric, 6},
  {"settling_phi_s", "s", g_metric, 7}, {"overshoot_phi_pct", "%", g_metric, 8},
  {"control_effort", "N^2 m^2 s", g_metric, 9}, {"chattering", "N m/s", g_metric, 10},
  {"saturation_time_s", "s", g_metric, 11}, {"bad_input_ticks", "", g_metric, 12},
  {"bad_input_events", "", g_metric, 13},
  {"chattering_phi", "N m/s", g_metric, 14}, {"chattering_theta", "N m/s", g_metric, 15},
  {"chattering_psi", "N m/s", g_metric, 16},
  /* fault columns (issue 23): the scenario keys that reproduce the run's faults */
  {"fault_rotor", "", g_fault, 0}, {"fault_rotor_eff", "1", g_fault, 1}, {"fault_rotor_t", "s", g_fault, 2},
  {"fault_lag_scale", "1", g_fault, 3}, {"gyro_bias_p", "deg/s", g_fault, 4},
  {"gyro_bias_q", "deg/s", g_fault, 5}, {"gyro_bias_r", "deg/s", g_fault, 6},
  {"vib_amp", "deg/s", g_fault, 7}, {"vib_hz", "Hz", g_fault, 8}, {"vib_phase", "deg", g_fault, 9},
  {"delay", "ticks", g_fault, 10},
};

/** Columns of a campaign without fault draws (the fault columns follow them). */
#define NCOLS_BASE 32u
#define NCOLS_ALL (sizeof columns / sizeof columns[0])

/** Field 15 (1-based): diverged, read back by mc_csv_row_key. */
#define DIVERGED_FIELD 15

/** The name of the checksum field that ends every row. */
#define CRC_NAME MC_CRC_COLUMN

static char header[NCOLS_BASE * 24u + sizeof CRC_NAME];
static char header_faults[NCOLS_ALL * 24u + sizeof CRC_NAME];
static pthread_once_t header_once = PTHREAD_ONCE_INIT;

static void header_init(void)
{
  /* fit: names are short */
  const size_t nb = sitl_cols_header(columns, NCOLS_BASE, header, sizeof header) == 0 ? strlen(header) : 0u;
  const size_t nf = sitl_cols_header(columns, NCOLS_ALL, header_faults, sizeof header_faults) == 0
                        ? strlen(header_faults) : 0u;
  if (nb > 0u) {
    snprintf(header + nb - 1u, sizeof header - nb + 1u, "," CRC_NAME "\n");
  }
  if (nf > 0u) {
    snprintf(header_faults + nf - 1u, sizeof header_faults - nf + 1u, "," CRC_NAME "\n");
  }
}

/** CRC-32 (the polynomial of zlib and PNG, reflected 0xEDB88320), bit by bit. */
uint32_t mc_crc32(const char *p, size_t n)
{
  uint32_t crc = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; i++) {
    crc ^= (unsigned char)p[i];
    for (int b = 0; b < 8; b++) {
      crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
  }
  return ~crc;
}

const char *mc_csv_header(void)
{
  return mc_csv_header_for(0);
}

const char *mc_csv_header_for(int fault_cols)
{
  pthread_once(&header_once, header_init);
  return fault_cols ? header_faults : header;
}

const char *mc_csv_role(const struct sitl_col *c)
{
  if (c->get == NULL) {
    return "check";
  }
  if (c->get == g_draw) {
    return "drawn";
  }
  if (c->get == g_fault) {
    return "fault";
  }
  if (c->get == g_metric) {
    return "metric";
  }
  if (c->get == g_status || c->get == g_diverged) {
    return "outcome";
  }
  return "key"; /* g_law, g_run, g_seed */
}

const struct sitl_col *mc_csv_columns(size_t *n)
{
  return mc_csv_columns_for(0, n);
}

const struct sitl_col *mc_csv_columns_for(int fault_cols, size_t *n)
{
  *n = fault_cols ? NCOLS_ALL : NCOLS_BASE;
  return columns;
}

int mc_csv_row(char *buf, size_t len, const char *law, long i, const struct mc_draw *d, int rc,
               const struct sitl_metrics *m)
{
  const struct mc_row r = { law, i, d, rc, m };
  if (sitl_cols_row(columns, d->fault_cols ? NCOLS_ALL : NCOLS_BASE, &r, SITL_NONFINITE_EMPTY, buf, len) != 0) {
    return -1;
  }
  const size_t n = strlen(buf) - 1u; /* the row without its '\n' */
  const int w = snprintf(buf + n, len - n, ",%08" PRIx32 "\n", mc_crc32(buf, n));
  if (w < 0 || (size_t)w >= len - n) {
    buf[0] = '\0';
    return -1;
  }
  return 0;
}

/** Cell col of the row mc_csv_row would write (mc_check.c compares rows cell by cell). */
void mc_csv_cell(size_t col, const char *law, long i, const struct mc_draw *d, int rc,
                 const struct sitl_metrics *m, struct sitl_cell *cell)
{
  const struct mc_row r = { law, i, d, rc, m };
  cell->kind = SITL_CELL_TEXT;
  cell->text = "";
  columns[col].get(&r, columns[col].idx, cell);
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
  for (int k = 2; k < DIVERGED_FIELD - 1 && f != NULL; k++) { /* to the comma before the field */
    f = strchr(f + 1, ',');
  }
  if (f == NULL || (f[1] != '0' && f[1] != '1') || f[2] != ',') {
    return -1;
  }
  *diverged = (f[1] == '1');
  return 0;
}
