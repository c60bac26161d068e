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
 * @file sitl/sitl_log.c
 * @brief The log's column table (sitl_log.h): name, unit, accessor of each
 *        of the 50 columns, in the order of docs/spec/SITL_INTERFACE.md 4, 4.1.
 */

#include "sitl_log.h"

#define ROW(p) ((const struct sitl_log_row *)(p))

static void g_t(const void *r, int i, struct sitl_cell *c) { (void)i; sitl_cell_num(c, ROW(r)->t); }
static void g_eul(const void *r, int i, struct sitl_cell *c) { sitl_cell_num(c, ROW(r)->tr->eul[i]); }
static void g_eul_rates(const void *r, int i, struct sitl_cell *c) { sitl_cell_num(c, ROW(r)->tr->eul_rates[i]); }
static void g_xd(const void *r, int i, struct sitl_cell *c) { sitl_cell_num(c, ROW(r)->xd[i]); }
static void g_mix_u(const void *r, int i, struct sitl_cell *c) { sitl_cell_num(c, ROW(r)->mix->u[i]); }
static void g_u(const void *r, int i, struct sitl_cell *c) { sitl_cell_num(c, ROW(r)->co->u[i]); }
static void g_T_cmd(const void *r, int i, struct sitl_cell *c) { sitl_cell_num(c, ROW(r)->mix->T[i]); }
static void g_sigma(const void *r, int i, struct sitl_cell *c) { sitl_cell_num(c, ROW(r)->co->sigma[i]); }
static void g_f(const void *r, int i, struct sitl_cell *c) { sitl_cell_num(c, ROW(r)->co->f[i]); }
static void g_pqr(const void *r, int i, struct sitl_cell *c) { sitl_cell_num(c, ROW(r)->tr->pqr[i]); }
static void g_status(const void *r, int i, struct sitl_cell *c) { (void)i; sitl_cell_uint(c, ROW(r)->co->status); }
static void g_bad(const void *r, int i, struct sitl_cell *c) { (void)i; sitl_cell_uint(c, ROW(r)->co->bad_input_count); }
static void g_mix_flags(const void *r, int i, struct sitl_cell *c) { (void)i; sitl_cell_uint(c, ROW(r)->mix->flags); }
static void g_missed(const void *r, int i, struct sitl_cell *c) { (void)i; sitl_cell_uint(c, ROW(r)->missed ? 1u : 0u); }
static void g_omr_in(const void *r, int i, struct sitl_cell *c) { (void)i; sitl_cell_num(c, ROW(r)->omr_in); }
static void g_omr(const void *r, int i, struct sitl_cell *c) { (void)i; sitl_cell_num(c, ROW(r)->tr->Omr); }
static void g_meas_eul(const void *r, int i, struct sitl_cell *c) { sitl_cell_num(c, ROW(r)->meas->eul[i]); }
static void g_meas_pqr(const void *r, int i, struct sitl_cell *c) { sitl_cell_num(c, ROW(r)->meas->pqr[i]); }
static void g_meas_flags(const void *r, int i, struct sitl_cell *c) { (void)i; sitl_cell_uint(c, ROW(r)->meas->flags); }
static void g_wind(const void *r, int i, struct sitl_cell *c) { sitl_cell_num(c, ROW(r)->tr->v_air_ned[i]); }
static void g_taud(const void *r, int i, struct sitl_cell *c) { sitl_cell_num(c, ROW(r)->tr->tau_d[i]); }
static void g_T_act(const void *r, int i, struct sitl_cell *c) { sitl_cell_num(c, ROW(r)->tr->T[i]); }
static void g_ua(const void *r, int i, struct sitl_cell *c) { sitl_cell_num(c, ROW(r)->mix->u[i + 1]); }
/* The manoeuvre's columns read 0 (idle, axis -1, no excitation) when it is not configured. */
static void g_id_phase(const void *r, int i, struct sitl_cell *c)
{
  (void)i;
  sitl_cell_uint(c, ROW(r)->ident != NULL ? ROW(r)->ident->phase : 0u);
}
static void g_id_axis(const void *r, int i, struct sitl_cell *c)
{
  (void)i;
  sitl_cell_num(c, ROW(r)->ident != NULL ? (double)ROW(r)->ident->axis : -1.0);
}
static void g_id_exc(const void *r, int i, struct sitl_cell *c)
{
  sitl_cell_num(c, ROW(r)->ident != NULL ? (double)ROW(r)->ident->exc[i] : 0.0);
}

static const struct sitl_col columns[] = {
  {"t", "s", g_t, 0},
  {"phi", "rad", g_eul, 0}, {"theta", "rad", g_eul, 1}, {"psi", "rad", g_eul, 2},
  {"phidot", "rad/s", g_eul_rates, 0}, {"thetadot", "rad/s", g_eul_rates, 1}, {"psidot", "rad/s", g_eul_rates, 2},
  {"phi_d", "rad", g_xd, 0}, {"theta_d", "rad", g_xd, 1}, {"psi_d", "rad", g_xd, 2},
  {"u1", "N", g_mix_u, 0},
  {"u2", "N m", g_u, 0}, {"u3", "N m", g_u, 1}, {"u4", "N m", g_u, 2},
  {"T1", "N", g_T_cmd, 0}, {"T2", "N", g_T_cmd, 1}, {"T3", "N", g_T_cmd, 2}, {"T4", "N", g_T_cmd, 3},
  {"sigma1", "", g_sigma, 0}, {"sigma2", "", g_sigma, 1}, {"sigma3", "", g_sigma, 2},
  {"f1", "", g_f, 0}, {"f2", "", g_f, 1}, {"f3", "", g_f, 2},
  /* section 4.1 */
  {"p", "rad/s", g_pqr, 0}, {"q", "rad/s", g_pqr, 1}, {"r", "rad/s", g_pqr, 2},
  {"status", "", g_status, 0},
  {"bad_input_count", "", g_bad, 0},
  {"mix_flags", "", g_mix_flags, 0},
  {"missed", "", g_missed, 0},
  {"omr_est", "rad/s", g_omr_in, 0},
  {"omr", "rad/s", g_omr, 0},
  {"meas_phi", "rad", g_meas_eul, 0}, {"meas_theta", "rad", g_meas_eul, 1}, {"meas_psi", "rad", g_meas_eul, 2},
  {"meas_p", "rad/s", g_meas_pqr, 0}, {"meas_q", "rad/s", g_meas_pqr, 1}, {"meas_r", "rad/s", g_meas_pqr, 2},
  {"meas_flags", "", g_meas_flags, 0},
  {"wind_n", "m/s", g_wind, 0}, {"wind_e", "m/s", g_wind, 1}, {"wind_d", "m/s", g_wind, 2},
  {"taud_x", "N m", g_taud, 0}, {"taud_y", "N m", g_taud, 1}, {"taud_z", "N m", g_taud, 2},
  {"Tact1", "N", g_T_act, 0}, {"Tact2", "N", g_T_act, 1}, {"Tact3", "N", g_T_act, 2}, {"Tact4", "N", g_T_act, 3},
  /* section 4.1: the identification manoeuvre's (docs/SITL.md "Identification") */
  {"ua2", "N m", g_ua, 0}, {"ua3", "N m", g_ua, 1}, {"ua4", "N m", g_ua, 2},
  {"ident_phase", "", g_id_phase, 0}, {"ident_axis", "", g_id_axis, 0},
  {"exc_x", "N m", g_id_exc, 0}, {"exc_y", "N m", g_id_exc, 1}, {"exc_z", "N m", g_id_exc, 2},
};

#define NCOLS (sizeof columns / sizeof columns[0])

/* 58 cells of at most 24 characters ("-1.23456789e-308," is 16). */
#define LINE_MAX_LEN (NCOLS * 24u + 2u)

const struct sitl_col *sitl_log_columns(size_t *n)
{
  *n = NCOLS;
  return columns;
}

int sitl_log_write_header(FILE *fp)
{
  char line[LINE_MAX_LEN];
  if (sitl_cols_header(columns, NCOLS, line, sizeof line) != 0) {
    return -1;
  }
  return (fputs(line, fp) == EOF) ? -1 : 0;
}

int sitl_log_write_row(FILE *fp, const struct sitl_log_row *row)
{
  char line[LINE_MAX_LEN];
  if (sitl_cols_row(columns, NCOLS, row, SITL_NAN_TEXT, line, sizeof line) != 0) {
    return -1;
  }
  return (fputs(line, fp) == EOF) ? -1 : 0;
}
