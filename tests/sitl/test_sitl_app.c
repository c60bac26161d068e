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
 * @file tests/sitl/test_sitl_app.c
 * @brief Tests of the SITL application half (issue 3): strict scenario
 *        parsing, run semantics (rows, ticks, Omr estimate, zero-order hold,
 *        the ideal-case torque identity, missed ticks, divergence), closed
 *        loop for the three laws, SVNTSMC's start on its surface, metrics
 *        recomputed independently from the log, determinism and re-entrancy.
 *
 * Usage: test_sitl_app [parser|run|closed_loop|determinism] (default: all).
 */

#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"

#include "sitl_controller.h"
#include "mc.h"
#include "sitl_log.h"
#include "sitl_physics.h"
#include "sitl_scenario.h"
#include "sitl_sim.h"
#include "sitl_metrics.h"
#include "smc_units.h"

#ifndef SITL_CONF_DIR
#define SITL_CONF_DIR "conf/sitl"
#endif

#define D2R (3.14159265358979323846 / 180.0)
#define R2D (180.0 / 3.14159265358979323846)

/* Column indices of the log (0-based; the first 24 are fixed by the interface). */
enum {
  C_T = 0, C_PHI, C_THETA, C_PSI, C_PHID, C_THETAD, C_PSID, C_PHI_D, C_THETA_D, C_PSI_D,
  C_U1, C_U2, C_U3, C_U4, C_T1, C_T2, C_T3, C_T4, C_S1, C_S2, C_S3, C_F1, C_F2, C_F3,
  C_P, C_Q, C_R, C_STATUS, C_BAD, C_MIXF, C_MISSED, C_OMR_EST, C_OMR,
  C_MPHI, C_MTHETA, C_MPSI, C_MP, C_MQ, C_MR, C_MFLAGS, C_WN, C_WE, C_WD,
  C_TDX, C_TDY, C_TDZ, C_TA1, C_TA2, C_TA3, C_TA4,
  C_UA2, C_UA3, C_UA4, C_IDPH, C_IDAX, C_EXX, C_EXY, C_EXZ, C_NCOL
};

/* ------------------------------------------------------------------ */
/* Helpers                                                              */
/* ------------------------------------------------------------------ */

static void scen(struct sitl_scenario *sc, const char *text)
{
  char err[512];
  sitl_scenario_defaults(sc);
  ck_assert_msg(sitl_scenario_load_string(sc, text, err, sizeof err) == 0, "load: %s", err);
}

static void scen_file(struct sitl_scenario *sc, const char *name)
{
  char err[512], path[512];
  snprintf(path, sizeof path, "%s/%s", SITL_CONF_DIR, name);
  sitl_scenario_defaults(sc);
  ck_assert_msg(sitl_scenario_load_file(sc, path, err, sizeof err) == 0, "load: %s", err);
}

static void set(struct sitl_scenario *sc, const char *kv)
{
  char err[512];
  ck_assert_msg(sitl_scenario_set(sc, kv, err, sizeof err) == 0, "set %s: %s", kv, err);
}

/* Expect load_string to fail with a message containing every needle. */
static void load_fails(const char *text, const char *n1, const char *n2)
{
  struct sitl_scenario sc;
  char err[512];
  sitl_scenario_defaults(&sc);
  ck_assert_msg(sitl_scenario_load_string(&sc, text, err, sizeof err) != 0, "accepted: %s", text);
  ck_assert_msg(strchr(err, '\n') == NULL, "multi-line message: %s", err);
  if (n1 != NULL) {
    ck_assert_msg(strstr(err, n1) != NULL, "'%s' lacks '%s'", err, n1);
  }
  if (n2 != NULL) {
    ck_assert_msg(strstr(err, n2) != NULL, "'%s' lacks '%s'", err, n2);
  }
}

struct logbuf {
  char *buf;
  size_t len;
  int rc;
  struct sitl_metrics m;
};

static void run_log(const struct sitl_scenario *sc, struct logbuf *lb)
{
  char err[512] = "";
  FILE *fp = open_memstream(&lb->buf, &lb->len);
  ck_assert_ptr_nonnull(fp);
  lb->rc = sitl_run_ex(sc, fp, &lb->m, err, sizeof err);
  fclose(fp);
  ck_assert_msg(lb->rc != SITL_RUN_CONFIG, "config refused: %s", err);
}

/* Parsed log: rows x C_NCOL doubles. */
struct table {
  double *v;
  size_t rows;
};

static void parse_log(const struct logbuf *lb, struct table *tb)
{
  const char *p = strchr(lb->buf, '\n');
  size_t cap = 1024;
  ck_assert_ptr_nonnull(p);
  p++;
  tb->rows = 0;
  tb->v = malloc(cap * C_NCOL * sizeof(double));
  while (*p != '\0') {
    char *end;
    if (tb->rows == cap) {
      cap *= 2;
      tb->v = realloc(tb->v, cap * C_NCOL * sizeof(double));
    }
    for (int c = 0; c < C_NCOL; c++) {
      tb->v[tb->rows * C_NCOL + (size_t)c] = strtod(p, &end);
      ck_assert_msg(end != p, "row %zu col %d unparsable", tb->rows, c);
      p = end;
      if (c + 1 < C_NCOL) {
        ck_assert_int_eq(*p, ',');
        p++;
      }
    }
    ck_assert_int_eq(*p, '\n');
    p++;
    tb->rows++;
  }
}

#define CELL(tb, r, c) ((tb)->v[(size_t)(r) * C_NCOL + (size_t)(c)])

/* ------------------------------------------------------------------ */
/* Parser                                                               */
/* ------------------------------------------------------------------ */

START_TEST(t_defaults)
{
  struct sitl_scenario sc;
  struct smc_config cfg;
  sitl_scenario_defaults(&sc);
  /* CONTROL_SPEC section 2 and docs/spec/SITL_INTERFACE.md defaults */
  ck_assert_str_eq(sc.run.law, "ntsmc");
  ck_assert_int_eq(sc.run.substeps, 4);
  ck_assert(sc.plant.model == SITL_PLANT_PAPER);
  ck_assert(sc.plant.m == 0.42 && sc.plant.L == 0.18 && sc.plant.Jxx == 1.8e-3 && sc.plant.Jyy == 1.8e-3);
  ck_assert(sc.plant.Jzz == 4.7e-3 && sc.plant.Jr == 1.85e-5 && sc.plant.kT == 5.7e-6);
  ck_assert(sc.plant.kM == 1.7e-7 && sc.plant.c == 3e-2 && sc.plant.g == 9.81);
  ck_assert(sc.plant.motor_tau == 0.0 && isinf(sc.plant.T_max));
  ck_assert(sc.ctrl.T_min == 0.096);
  ck_assert(isnan(sc.ctrl.m) && isnan(sc.ctrl.T_max) && isnan(sc.ctrl.thrust));
  sitl_scenario_resolve(&sc);
  ck_assert(sc.ctrl.m == 0.42 && sc.ctrl.Jr == 1.85e-5 && isinf(sc.ctrl.T_max));
  ck_assert(sc.ctrl.thrust == 0.42 * 9.81);
  sitl_scenario_smc_config(&sc, SMC_LAW_NTSMC, &cfg);
  for (int i = 0; i < 3; i++) {
    ck_assert_int_eq(cfg.gains.axis[i].alpha, 11);
    ck_assert_int_eq(cfg.gains.axis[i].beta, 13);
    ck_assert(cfg.gains.axis[i].xi == 0.5f && cfg.gains.axis[i].mu == 6.0f && cfg.gains.axis[i].lambda == 5.0f);
  }
  ck_assert(cfg.gains.phi_bl == 1.0f && cfg.gains.tau_f == 1.0f && cfg.gains.f_min == 0.1f && cfg.gains.f_max == 10.0f);
  ck_assert(cfg.sw == SMC_SWITCH_TANH && cfg.dt == 0.002f);
  ck_assert(fabsf(cfg.arm_threshold - (float)(1.0 * D2R)) < 1e-9f);
  ck_assert_int_eq(smc_config_validate(&cfg), SMC_OK);
}
END_TEST

START_TEST(t_unknown_section_key)
{
  load_fails("[run]\nduration = 2\n[foo]\nbar = 1\n", "<string>:4:", "unknown section [foo]");
  load_fails("[run]\n\nlaww = smc\n", "<string>:3:", "unknown key run.laww");
  load_fails("law = smc\n", "<string>:1:", "outside any [section]");
  load_fails("[run\nlaw = smc\n", "<string>:1:", "syntax error");
  load_fails("[run]\njust words\n", "<string>:2:", "syntax error");
}
END_TEST

START_TEST(t_bad_values)
{
  static const struct { const char *text, *key, *val; } cases[] = {
    {"[run]\nduration = 1.0x\n", "run.duration", "'1.0x'"},
    {"[run]\nduration = nan\n", "run.duration", "'nan'"},
    {"[run]\nduration = inf\n", "run.duration", "'inf'"},
    {"[run]\nduration = 0x10\n", "run.duration", "'0x10'"},
    {"[run]\nduration =\n", "run.duration", "''"},
    {"[run]\nduration = 1e999\n", "run.duration", "'1e999'"},
    {"[run]\nduration = -1\n", "run.duration", "out of range"},
    {"[run]\nseed = -1\n", "run.seed", "'-1'"},
    {"[run]\nsubsteps = 0\n", "run.substeps", "'0'"},
    {"[run]\nsubsteps = 2.5\n", "run.substeps", "'2.5'"},
    {"[run]\nlaw = lqr\n", "run.law", "valid: smc, ntsmc, svntsmc"},
    {"[run]\nswitch = sgn\n", "run.switch", "'sgn'"},
    {"[plant]\nmodel = exact\n", "plant.model", "'exact'"},
    {"[plant]\nm = 0\n", "plant.m", "out of range"},
    {"[plant]\nJxx = 1 2\n", "plant.Jxx", "'1 2'"},
    {"[ref]\nphi = step:10\n", "ref.phi", "'step:10'"},
    {"[ref]\nphi = sine:1@300\n", "ref.phi", "250"},
    {"[ref]\nphi = ramp:1\n", "ref.phi", "unknown reference kind"},
    {"[ref]\ntheta = const:1@2\n", "ref.theta", "const:A"},
    {"[init]\nphi = 95\n", "init.phi", "out of range"},
    {"[ctrl]\nalpha = 11.5\n", "ctrl.alpha", "'11.5'"},
    {"[ctrl]\nmixer = quad\n", "ctrl.mixer", "'quad'"},
    {"[sensors]\ndelay = 65\n", "sensors.delay", "'65'"},
    {"[fault]\nrotor = 5\n", "fault.rotor", "'5'"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    load_fails(cases[i].text, cases[i].key, cases[i].val);
    load_fails(cases[i].text, "<string>:2:", NULL);
  }
}
END_TEST

START_TEST(t_good_values)
{
  struct sitl_scenario sc;
  scen(&sc, "# comment\n; comment\n[run]\nduration = 3 # inline\nseed = 18446744073709551615 ; inline\n"
            "switch = sign\n[plant]\nT_max = inf\nmodel = full\n[ctrl]\nT_max = +inf\nmixer = flight\n"
            "[ref]\nphi = step:-10@0.5\ntheta = sine:5@0.25\npsi = const:30\n[mc]\nJ_spread = 0.1\n");
  ck_assert(sc.run.duration == 3.0 && sc.run.seed == UINT64_MAX && sc.run.sw == 0);
  ck_assert(isinf(sc.plant.T_max) && isinf(sc.ctrl.T_max) && sc.ctrl.mixer == 1);
  ck_assert(sc.plant.model == SITL_PLANT_FULL);
  ck_assert(sc.ref[0].kind == SITL_REF_STEP && sc.ref[0].amp_deg == -10.0 && sc.ref[0].param == 0.5);
  ck_assert(sc.ref[1].kind == SITL_REF_SINE && sc.ref[2].kind == SITL_REF_CONST && sc.ref[2].amp_deg == 30.0);
  ck_assert(sc.mc.J_spread == 0.1);
}
END_TEST

START_TEST(t_long_line_and_file)
{
  char text[600], err[512], path[] = "/tmp/sitl_test_XXXXXX";
  struct sitl_scenario sc;
  FILE *fp;
  int fd;
  memset(text, 0, sizeof text);
  strcpy(text, "[run]\nduration = ");
  memset(text + strlen(text), '1', 300);
  strcat(text, "\n");
  load_fails(text, "<string>:2:", "longer than");

  sitl_scenario_defaults(&sc);
  ck_assert(sitl_scenario_load_file(&sc, "/nonexistent/x.ini", err, sizeof err) != 0);
  ck_assert_msg(strstr(err, "/nonexistent/x.ini") && strstr(err, "cannot open"), "%s", err);

  fd = mkstemp(path);
  ck_assert_int_ge(fd, 0);
  fp = fdopen(fd, "w");
  fputs("[run]\nduration = 2\n\n[ctrl]\nmu = abc\n", fp);
  fclose(fp);
  ck_assert(sitl_scenario_load_file(&sc, path, err, sizeof err) != 0);
  ck_assert_msg(strstr(err, path) && strstr(err, ":5:") && strstr(err, "ctrl.mu") && strstr(err, "'abc'"),
                "%s", err);
  remove(path);
}
END_TEST

START_TEST(t_set)
{
  struct sitl_scenario sc;
  char err[512];
  sitl_scenario_defaults(&sc);
  ck_assert(sitl_scenario_set(&sc, "run.law=smc", err, sizeof err) == 0);
  ck_assert_str_eq(sc.run.law, "smc");
  ck_assert(sitl_scenario_set(&sc, "plant.c = 0.05", err, sizeof err) == 0 && sc.plant.c == 0.05);
  ck_assert(sitl_scenario_set(&sc, "runlaw=smc", err, sizeof err) != 0);
  ck_assert_msg(strstr(err, "--set") && strstr(err, "SECTION.KEY=VALUE"), "%s", err);
  ck_assert(sitl_scenario_set(&sc, "run.law", err, sizeof err) != 0);
  ck_assert_msg(strstr(err, "no '='"), "%s", err);
  ck_assert(sitl_scenario_set(&sc, "foo.bar=1", err, sizeof err) != 0);
  ck_assert_msg(strstr(err, "unknown section [foo]"), "%s", err);
  ck_assert(sitl_scenario_set(&sc, "run.bar=1", err, sizeof err) != 0);
  ck_assert_msg(strstr(err, "unknown key run.bar"), "%s", err);
  ck_assert(sitl_scenario_set(&sc, ".x=1", err, sizeof err) != 0);
  ck_assert(sitl_scenario_set(&sc, "run.=1", err, sizeof err) != 0);
}
END_TEST

START_TEST(t_per_axis)
{
  struct sitl_scenario sc;
  struct smc_config cfg;
  /* A per-axis key wins over the all-axes key whatever their order. */
  scen(&sc, "[ctrl]\nmu_phi = 9\nmu = 2\nalpha_psi = 5\nbeta_psi = 7\nxi_theta = 0.25\n");
  sitl_scenario_smc_config(&sc, SMC_LAW_NTSMC, &cfg);
  ck_assert(cfg.gains.axis[0].mu == 9.0f && cfg.gains.axis[1].mu == 2.0f && cfg.gains.axis[2].mu == 2.0f);
  ck_assert_int_eq(cfg.gains.axis[2].alpha, 5);
  ck_assert_int_eq(cfg.gains.axis[2].beta, 7);
  ck_assert_int_eq(cfg.gains.axis[0].alpha, 11);
  ck_assert(cfg.gains.axis[1].xi == 0.25f && cfg.gains.axis[0].xi == 0.5f);
  /* The controller's model copy follows the plant unless set. */
  scen(&sc, "[plant]\nJxx = 2e-3\n[ctrl]\nJyy = 3e-3\n");
  sitl_scenario_resolve(&sc); /* the conversion reads a resolved scenario */
  sitl_scenario_smc_config(&sc, SMC_LAW_NTSMC, &cfg);
  ck_assert(cfg.model.Jxx == 2e-3f && cfg.model.Jyy == 3e-3f && cfg.model.Jzz == 4.7e-3f);
}
END_TEST

START_TEST(t_roundtrip)
{
  struct sitl_scenario a, b;
  char *s1 = NULL, *s2 = NULL;
  size_t n1 = 0, n2 = 0;
  FILE *fp;
  char err[512];
  scen(&a, "[run]\nlaw = svntsmc\nseed = 42\nswitch = sign\n[plant]\nmodel = full\nT_max = 2.5\n"
           "[ref]\nphi = sine:7.5@0.3\n[ctrl]\nmu_theta = 4\n[wind]\nspeed = 12.5\n[sensors]\ngyro_bias_q = 0.3\n");
  fp = open_memstream(&s1, &n1);
  sitl_scenario_write_ini(&a, fp);
  fclose(fp);
  sitl_scenario_defaults(&b);
  ck_assert_msg(sitl_scenario_load_string(&b, s1, err, sizeof err) == 0, "%s", err);
  fp = open_memstream(&s2, &n2);
  sitl_scenario_write_ini(&b, fp);
  fclose(fp);
  ck_assert_str_eq(s1, s2);
  ck_assert(memcmp(&a.plant, &b.plant, sizeof a.plant) == 0);
  ck_assert(b.sensors.gyro_bias[1] == 0.3 && b.sensors.gyro_bias[0] == 0.0);
  free(s1);
  free(s2);
}
END_TEST

START_TEST(t_ref_eval)
{
  struct sitl_ref r;
  char err[128];
  double x, xd, xdd, xp, xm, d1, d2, h = 1e-4;
  ck_assert(sitl_ref_parse(&r, "sine:10@0.5", err, sizeof err) == 0);
  for (double t = 0.0; t < 3.0; t += 0.37) {
    sitl_ref_eval(&r, t, &x, &xd, &xdd);
    ck_assert(fabs(x - 10.0 * D2R * sin(3.14159265358979323846 * t)) < 1e-15);
    sitl_ref_eval(&r, t + h, &xp, &d1, &d2);
    sitl_ref_eval(&r, t - h, &xm, &d1, &d2);
    ck_assert(fabs((xp - xm) / (2 * h) - xd) < 1e-7);
    ck_assert(fabs((xp - 2 * x + xm) / (h * h) - xdd) < 1e-5);
  }
  ck_assert(sitl_ref_parse(&r, "step:10@0.5", err, sizeof err) == 0);
  sitl_ref_eval(&r, 0.4999999, &x, &xd, &xdd);
  ck_assert(x == 0.0);
  sitl_ref_eval(&r, 0.5, &x, &xd, &xdd);
  ck_assert(x == 10.0 * D2R && xd == 0.0 && xdd == 0.0);
  ck_assert(sitl_ref_parse(&r, "step:10@0", err, sizeof err) == 0);
  sitl_ref_eval(&r, 0.0, &x, &xd, &xdd);
  ck_assert(x == 10.0 * D2R); /* step:10@0 is 10 from the first tick */
}
END_TEST

START_TEST(t_fuzz_smoke)
{
  /* Arbitrary bytes (deterministic generator): never a crash, 0 or 1 back. */
  static const char alphabet[] = "[]=:;#.\n\n abcdefrunlawplantctrl0123456789-+e@\t\r\x01\xff";
  uint64_t s = 0x9E3779B97F4A7C15u;
  char text[400], err[256];
  for (int k = 0; k < 3000; k++) {
    struct sitl_scenario sc;
    size_t n = (size_t)(k % 399);
    for (size_t i = 0; i < n; i++) {
      s ^= s << 13;
      s ^= s >> 7;
      s ^= s << 17;
      text[i] = (k & 1) ? alphabet[s % (sizeof alphabet - 1)] : (char)(1 + s % 255);
    }
    text[n] = '\0';
    sitl_scenario_defaults(&sc);
    int rc = sitl_scenario_load_string(&sc, text, err, sizeof err);
    ck_assert(rc == 0 || rc == 1);
    rc = sitl_scenario_set(&sc, text, err, sizeof err);
    ck_assert(rc == 0 || rc == 1);
  }
}
END_TEST

/* ------------------------------------------------------------------ */
/* Run semantics                                                        */
/* ------------------------------------------------------------------ */

static const char header24[] =
  "t,phi,theta,psi,phidot,thetadot,psidot,phi_d,theta_d,psi_d,u1,u2,u3,u4,T1,T2,T3,T4,"
  "sigma1,sigma2,sigma3,f1,f2,f3";

/* Fields of one CSV line (commas + 1; the line ends at '\n' or '\0'). */
static size_t fields_of(const char *line)
{
  size_t n = 1;
  for (const char *p = line; *p != '\0' && *p != '\n'; p++) {
    n += (*p == ',');
  }
  return n;
}

/* The log's header and its rows come from one column table: same number of
 * fields as the table has columns, the spec's 24 first, every row of a real
 * run as wide as the header, and a row of odd values (NaN, inf, huge counts)
 * too. A column whose accessor wrote two fields, or none, fails here. */
START_TEST(t_log_columns)
{
  size_t n = 0;
  const struct sitl_col *cols = sitl_log_columns(&n);
  char hdr[4096], row[4096];
  ck_assert_uint_eq(n, 58); /* docs/spec/SITL_INTERFACE.md 4.1: "the log has 58" */
  ck_assert_int_eq(sitl_cols_header(cols, n, hdr, sizeof hdr), 0);
  ck_assert_uint_eq(fields_of(hdr), n);
  ck_assert(strncmp(hdr, header24, strlen(header24)) == 0 && hdr[strlen(header24)] == ',');
  ck_assert_uint_eq(fields_of(header24), SITL_LOG_BASE_COLUMNS);
  struct sitl_truth tr;
  struct sitl_measurement meas;
  struct smc_mixer_output mix;
  struct sitl_ctrl_out co;
  double xd[3] = { NAN, -INFINITY, -1e308 };
  memset(&tr, 0, sizeof tr);
  memset(&meas, 0, sizeof meas);
  memset(&mix, 0, sizeof mix);
  memset(&co, 0, sizeof co);
  tr.eul[0] = -NAN;
  co.status = 0xffffffffu;
  co.bad_input_count = 0xffffffffu;
  meas.flags = 15u;
  const struct sitl_log_row r = { 1e-300, &tr, &meas, xd, &mix, &co, NAN, 1, NULL };
  ck_assert_int_eq(sitl_cols_row(cols, n, &r, SITL_NAN_TEXT, row, sizeof row), 0);
  ck_assert_uint_eq(fields_of(row), n);
  ck_assert(strstr(row, "-nan") == NULL);
  ck_assert(strstr(row, ",4294967295,4294967295,") != NULL); /* status, bad_input_count */
  /* A row that does not fit is refused, not cut. */
  ck_assert_int_eq(sitl_cols_row(cols, n, &r, SITL_NAN_TEXT, row, 40), -1);
  /* Every line of a real log. */
  struct sitl_scenario sc;
  struct logbuf lb;
  scen(&sc, "[run]\nduration = 0.02\n");
  run_log(&sc, &lb);
  ck_assert_int_eq(lb.rc, SITL_RUN_OK);
  ck_assert(strncmp(lb.buf, hdr, strlen(hdr)) == 0);
  size_t lines = 0;
  for (const char *p = lb.buf; *p != '\0'; p = strchr(p, '\n') + 1, lines++) {
    ck_assert_uint_eq(fields_of(p), n);
  }
  ck_assert_uint_eq(lines, 1 + 10);
  free(lb.buf);
}
END_TEST

/* The k-th (0-based) field of line into buf. */
static void field(const char *line, size_t k, char *buf, size_t len)
{
  for (size_t i = 0; i < k && line != NULL; i++) {
    line = strchr(line, ',');
    line = (line != NULL) ? line + 1 : NULL;
  }
  ck_assert_ptr_nonnull(line);
  size_t n = strcspn(line, ",\n");
  ck_assert_uint_lt(n, len);
  memcpy(buf, line, n);
  buf[n] = '\0';
}

/* smc_mc's runs CSV: header and rows from one column table too (mc_csv.c). */
START_TEST(t_mc_csv_columns)
{
  size_t n = 0;
  const struct sitl_col *cols = mc_csv_columns(&n);
  const char *hdr = mc_csv_header();
  char row[MC_ROW_LEN], f[64];
  struct mc_draw d;
  memset(&d, 0, sizeof d);
  d.seed = 42u;
  d.Jxx = 0.01;
  d.Jyy = 0.02;
  d.Jzz = 0.03;
  d.c = -0.001;
  d.kT = 1e-5;
  d.kM = 2e-7;
  d.motor_tau = 0.05;
  d.wind_speed = 3.0;
  d.gust_amp = 1.5;
  d.noise_scale = 1.0;
  struct sitl_metrics m;
  memset(&m, 0, sizeof m);
  m.axis[0].settling_time_s = NAN;
  m.chattering = INFINITY;
  m.bad_input_ticks = 7u;
  m.bad_input_events = 2u;
  m.chattering_axis[0] = 0.25;
  m.chattering_axis[1] = 0.5;
  m.chattering_axis[2] = 1.0;
  ck_assert_ptr_nonnull(cols);
  ck_assert_uint_eq(n, 32);
  ck_assert_uint_eq(fields_of(hdr), n + 1u); /* the table's columns and crc32 */
  ck_assert(strstr(hdr, ",crc32\n") != NULL);
  ck_assert(hdr[strlen(hdr) - 1] == '\n');
  for (int rc = SITL_RUN_OK; rc <= SITL_RUN_CONFIG; rc++) {
    ck_assert_int_eq(mc_csv_row(row, sizeof row, "ntsmc", 12, &d, rc, &m), 0);
    ck_assert_uint_eq(fields_of(row), n + 1u);
    ck_assert(row[strlen(row) - 1] == '\n');
    /* the key reader finds the column the table calls "diverged" */
    char law[32];
    long run = -1;
    int div = -1;
    ck_assert_int_eq(mc_csv_row_key(row, law, sizeof law, &run, &div), 0);
    ck_assert_str_eq(law, "ntsmc");
    ck_assert_int_eq(run, 12);
    ck_assert_int_eq(div, rc == SITL_RUN_DIVERGED);
    for (size_t k = 0; k < n; k++) {
      field(hdr, k, f, sizeof f);
      ck_assert_str_eq(f, cols[k].name);
      if (strcmp(cols[k].name, "diverged") == 0) {
        field(row, k, f, sizeof f);
        ck_assert_int_eq(atoi(f), div);
      }
    }
  }
  /* NaN and inf are empty fields; a refused configuration has no metrics. */
  ck_assert_int_eq(mc_csv_row(row, sizeof row, "smc", 0, &d, SITL_RUN_OK, &m), 0);
  ck_assert(strstr(row, ",ok,0,0,0,0,0,0,0,0,,0,0,,0,7,2,0.25,0.5,1,") != NULL);
  ck_assert_int_eq(mc_csv_row(row, sizeof row, "smc", 0, &d, SITL_RUN_CONFIG, &m), 0);
  ck_assert(strstr(row, ",config,0,,,,,,,,,,,,,,,,,") != NULL);
  ck_assert_int_eq(mc_csv_row(row, 20, "smc", 0, &d, SITL_RUN_OK, &m), -1);
}
END_TEST

/* Edit one byte of row at the first occurrence of what, to by. */
static int refused_after(const char *row, const char *what, const char *by, const struct mc_row_want *w,
                         const char *field_named)
{
  char ed[MC_ROW_LEN], err[MC_ERR_LEN];
  const char *p = strstr(row, what);
  int div = 0;
  ck_assert_ptr_nonnull(p);
  snprintf(ed, sizeof ed, "%.*s%s%s", (int)(p - row), row, by, p + strlen(what));
  const int rc = mc_csv_row_check(ed, strlen(ed), w, &div, err, sizeof err);
  ck_assert_msg(rc != 0 || strcmp(what, by) == 0, "accepted: %s", ed);
  if (rc != 0) {
    ck_assert_msg(strstr(err, field_named) != NULL, "'%s' does not name %s", err, field_named);
  }
  return rc;
}

/* A row read back (resume, merge): the row as written passes; an edit of a
 * drawn field, of the status, of a metric's form, of the field count, or of
 * any byte under the checksum is refused, naming the field. */
START_TEST(t_mc_row_check)
{
  char row[MC_ROW_LEN], err[MC_ERR_LEN];
  struct mc_draw d = { .seed = 42u, .Jxx = 0.01, .Jyy = 0.02, .Jzz = 0.03, .c = -0.001, .kT = 1e-5, .kM = 2e-7,
                       .motor_tau = 0.05, .wind_speed = 3.0, .gust_amp = 1.5, .noise_scale = 1.0 };
  struct sitl_metrics m;
  int div = -1;
  memset(&m, 0, sizeof m);
  m.axis[0].rms_err_deg = 1.25;
  m.control_effort = 3.5;
  m.bad_input_ticks = 7u;
  /* the CRC-32 check value of the zlib polynomial */
  ck_assert_uint_eq(mc_crc32("123456789", 9u), 0xCBF43926u);
  const struct mc_row_want w = { "smc", 3, &d, 0 }, nodraw = { "smc", 3, NULL, 0 }, other = { "smc", 4, &d, 0 };
  for (int rc = SITL_RUN_OK; rc <= SITL_RUN_CONFIG; rc++) {
    ck_assert_int_eq(mc_csv_row(row, sizeof row, "smc", 3, &d, rc, &m), 0);
    ck_assert_int_eq(mc_csv_row_check(row, strlen(row), &w, &div, err, sizeof err), 0);
    ck_assert_int_eq(div, rc == SITL_RUN_DIVERGED);
    ck_assert_int_eq(mc_csv_row_check(row, strlen(row), &nodraw, &div, err, sizeof err), 0);
    ck_assert_int_ne(mc_csv_row_check(row, strlen(row), &other, &div, err, sizeof err), 0);
    ck_assert(strstr(err, "(run)") != NULL);
  }
  ck_assert_int_eq(mc_csv_row(row, sizeof row, "smc", 3, &d, SITL_RUN_OK, &m), 0);
  refused_after(row, "smc,3,42,", "smc,3,43,", &w, "(seed)");
  refused_after(row, ",0.01,", ",0.011,", &w, "(Jxx)");
  refused_after(row, ",ok,0,", ",ko,0,", &w, "(status)");
  refused_after(row, ",ok,0,", ",diverged,0,", &w, "(diverged)");
  refused_after(row, ",1.25,", ",x1.25,", &w, "(rms_phi_deg)");
  refused_after(row, ",1.25,", ",1.250,", &w, "(rms_phi_deg)"); /* not the form %.9g writes */
  refused_after(row, ",1.25,", ",nan,", &w, "(rms_phi_deg)");
  refused_after(row, ",1.25,", ",1.26,", &w, "(crc32)"); /* a well-formed edit: only the checksum sees it */
  refused_after(row, ",7,", ",-7,", &w, "(bad_input_ticks)");
  refused_after(row, ",7,", ",7,1,", &w, "fields");
  refused_after(row, "\n", "\r\n", &w, "(crc32)");
  /* the drawn columns without the draw (merge): only their form is checked */
  refused_after(row, ",0.01,", ",0.01x,", &nodraw, "(Jxx)");
  refused_after(row, ",0.01,", ",0.011,", &nodraw, "(crc32)");
  row[5] = '\0';
  ck_assert_int_ne(mc_csv_row_check(row, strlen(row + 6) + 6u, &w, &div, err, sizeof err), 0);
  ck_assert(strstr(err, "NUL byte at column 6") != NULL);
}
END_TEST

/* run.substeps: the key table's range and physics' are the one constant. */
START_TEST(t_substeps_limit)
{
  struct sitl_scenario sc;
  struct sitl_physics_config pc;
  char kv[64], err[256];
  sitl_scenario_defaults(&sc);
  snprintf(kv, sizeof kv, "run.substeps=%d", SITL_SUBSTEPS_MAX);
  ck_assert_int_eq(sitl_scenario_set(&sc, kv, err, sizeof err), 0);
  snprintf(kv, sizeof kv, "run.substeps=%d", SITL_SUBSTEPS_MAX + 1);
  ck_assert_int_ne(sitl_scenario_set(&sc, kv, err, sizeof err), 0);
  sitl_physics_config_default(&pc);
  pc.substeps = SITL_SUBSTEPS_MAX;
  ck_assert_int_eq(sitl_physics_config_validate(&pc, err, sizeof err), 0);
  pc.substeps = SITL_SUBSTEPS_MAX + 1;
  ck_assert_int_ne(sitl_physics_config_validate(&pc, err, sizeof err), 0);
  pc.substeps = 0;
  ck_assert_int_ne(sitl_physics_config_validate(&pc, err, sizeof err), 0);
}
END_TEST

START_TEST(t_header_rows)
{
  struct sitl_scenario sc;
  struct logbuf lb;
  struct table tb;
  scen(&sc, "[run]\nduration = 0.1\n[ref]\nphi = step:10@0\n");
  run_log(&sc, &lb);
  ck_assert_int_eq(lb.rc, SITL_RUN_OK);
  ck_assert(strncmp(lb.buf, header24, strlen(header24)) == 0);
  ck_assert(lb.buf[strlen(header24)] == ',');
  parse_log(&lb, &tb);
  ck_assert_uint_eq(tb.rows, 50); /* N = round(0.1 / 0.002) */
  ck_assert_uint_eq(lb.m.ticks, 50);
  for (size_t n = 0; n < tb.rows; n++) {
    ck_assert(fabs(CELL(&tb, n, C_T) - 0.002 * (double)n) < 1e-12);
    ck_assert(fabs(CELL(&tb, n, C_PHI_D) - 10.0 * D2R) < 1e-8);
    ck_assert(CELL(&tb, n, C_F1) == 1.0); /* NTSMC: no slope function */
  }
  /* Row 0 is the initial state (rest, level). */
  ck_assert(CELL(&tb, 0, C_PHI) == 0.0 && CELL(&tb, 0, C_PHID) == 0.0);
  free(tb.v);
  free(lb.buf);
  /* round(): 0.0031 s is 1.55 ticks -> 2 rows; 0.0029 s -> 1 row. */
  set(&sc, "run.duration=0.0031");
  run_log(&sc, &lb);
  ck_assert_uint_eq(lb.m.ticks, 2);
  free(lb.buf);
  set(&sc, "run.duration=0.0029");
  run_log(&sc, &lb);
  ck_assert_uint_eq(lb.m.ticks, 1);
  free(lb.buf);
}
END_TEST

START_TEST(t_ideal_torque_identity)
{
  /* Ideal paper plant with c = 0, Jr = 0, pitch and yaw at rest: roll obeys
   * phiddot = u2 / Jxx exactly (no state-dependent term), so with u2 held
   * over the tick the rate increment is u2 dt / Jxx up to rounding: the
   * torque reaching the plant is exactly the controller's u2. */
  struct sitl_scenario sc;
  struct logbuf lb;
  struct table tb;
  scen(&sc, "[run]\nduration = 1\nlaw = smc\n[plant]\nc = 0\nJr = 0\n[ref]\nphi = step:10@0\n");
  run_log(&sc, &lb);
  parse_log(&lb, &tb);
  /* Tick 0 starts from phidot = 0, so the logged phidot(1) (9 significant
   * digits) resolves the increment to 1e-9: tighter than the float rounding
   * (~1e-7) a mixer round trip T -> Eq. 7 would leave. Later ticks are
   * limited by the print resolution of phidot itself. */
  {
    double expect = CELL(&tb, 0, C_U2) * 0.002 / 1.8e-3;
    ck_assert(CELL(&tb, 0, C_PHID) == 0.0);
    ck_assert_msg(fabs(CELL(&tb, 1, C_PHID) - expect) <= 6e-9 * fabs(expect), "tick 0: %.12g vs %.12g",
                  CELL(&tb, 1, C_PHID), expect);
  }
  for (size_t n = 0; n + 1 < tb.rows; n++) {
    double du = CELL(&tb, n + 1, C_PHID) - CELL(&tb, n, C_PHID);
    double expect = CELL(&tb, n, C_U2) * 0.002 / 1.8e-3;
    double tol = 6e-9 * (fabs(CELL(&tb, n + 1, C_PHID)) + fabs(CELL(&tb, n, C_PHID)) + fabs(expect));
    ck_assert_msg(fabs(du - expect) <= tol, "tick %zu: %g vs %g", n, du, expect);
    ck_assert(CELL(&tb, n, C_THETAD) == 0.0 && CELL(&tb, n, C_PSID) == 0.0);
  }
  free(tb.v);
  free(lb.buf);
}
END_TEST

START_TEST(t_omr_estimate)
{
  /* Omr estimate at tick n = the mixer's output at tick n - 1, 0 at tick 0;
   * the paper plant's Omr over [t, t + dt) = that of tick n (logged truth of
   * row n + 1 is the Omr the plant ran on over tick n). */
  struct sitl_scenario sc;
  struct logbuf lb;
  struct table tb;
  scen(&sc, "[run]\nduration = 0.5\n[ref]\nphi = step:10@0\ntheta = step:-5@0.1\npsi = step:20@0\n");
  run_log(&sc, &lb);
  parse_log(&lb, &tb);
  ck_assert(CELL(&tb, 0, C_OMR_EST) == 0.0);
  for (size_t n = 1; n < tb.rows; n++) {
    double o = 0.0;
    for (int r = 0; r < 4; r++) {
      double om = sqrt(CELL(&tb, n - 1, C_T1 + r) / 5.7e-6);
      o += (r % 2 == 0) ? om : -om;
    }
    ck_assert_msg(fabs(CELL(&tb, n, C_OMR_EST) - o) <= 1e-4 * (fabs(o) + 1.0), "tick %zu: %g vs %g", n,
                  CELL(&tb, n, C_OMR_EST), o);
    ck_assert_msg(fabs(CELL(&tb, n, C_OMR) - o) <= 1e-4 * (fabs(o) + 1.0), "plant Omr tick %zu", n);
  }
  free(tb.v);
  free(lb.buf);
}
END_TEST

START_TEST(t_refused_gains)
{
  struct sitl_scenario sc;
  char err[512];
  /* a gain outside its row's range (smc_params.def): refused while parsing, naming the key */
  sitl_scenario_defaults(&sc);
  ck_assert_int_ne(sitl_scenario_load_string(&sc, "[ctrl]\nalpha = 12\n", err, sizeof err), 0);
  ck_assert_msg(strstr(err, "ctrl.alpha: bad value '12' (expected an odd integer") != NULL, "%s", err);
  ck_assert_int_ne(sitl_scenario_load_string(&sc, "[ctrl]\nmu_theta = -1\n", err, sizeof err), 0);
  ck_assert_msg(strstr(err, "ctrl.mu_theta: value '-1' out of range (0, inf)") != NULL, "%s", err);
  /* the core's rule over two gains, and a range broken only by the float the core receives */
  scen(&sc, "[ctrl]\nalpha = 13\nbeta = 11\n");
  ck_assert_int_eq(sitl_run_ex(&sc, NULL, NULL, err, sizeof err), SITL_RUN_CONFIG);
  ck_assert_msg(strstr(err, smc_err_str(SMC_ERR_ALPHA_BETA_ORDER)) != NULL, "%s", err);
  scen(&sc, "[ctrl]\nmu = 1e-50\n");
  ck_assert_int_eq(sitl_run_ex(&sc, NULL, NULL, err, sizeof err), SITL_RUN_CONFIG);
  ck_assert_msg(strstr(err, smc_err_str(SMC_ERR_MU)) != NULL && strstr(err, "ctrl.mu = 1e-50") != NULL, "%s", err);
  scen(&sc, "[ctrl]\nT_min = 3\nT_max = 2\n");
  ck_assert_int_eq(sitl_run_ex(&sc, NULL, NULL, err, sizeof err), SITL_RUN_CONFIG);
  ck_assert_msg(strstr(err, "ctrl.T_min") != NULL, "%s", err);
}
END_TEST

START_TEST(t_missed_ticks)
{
  struct sitl_scenario sc;
  struct logbuf lb;
  struct table tb;
  scen(&sc, "[run]\nduration = 1\n[ref]\nphi = step:10@0\n[fault]\nmissed_ticks = 5\nmissed_t = 0.5\n");
  run_log(&sc, &lb);
  parse_log(&lb, &tb);
  ck_assert_uint_eq(lb.m.missed_ticks, 5);
  for (size_t n = 0; n < tb.rows; n++) {
    int missed = (n >= 250 && n < 255);
    ck_assert_int_eq((int)CELL(&tb, n, C_MISSED), missed);
    if (missed) {
      for (int c = C_U1; c <= C_F3; c++) {
        ck_assert_msg(CELL(&tb, n, c) == CELL(&tb, 249, c), "tick %zu col %d not held", n, c);
      }
    }
  }
  /* The controller runs again at tick 255 on a moved state. */
  ck_assert(CELL(&tb, 255, C_U2) != CELL(&tb, 249, C_U2));
  free(tb.v);
  free(lb.buf);
}
END_TEST

START_TEST(t_diverge)
{
  /* A 60 m/s wind on a large frame: far beyond any authority. */
  struct sitl_scenario sc;
  struct logbuf lb;
  struct table tb;
  scen(&sc, "[run]\nduration = 5\n[wind]\nspeed = 60\n[aero]\ncd_area = 0.1\ncp_z = 0.05\n");
  run_log(&sc, &lb);
  ck_assert_int_eq(lb.rc, SITL_RUN_DIVERGED);
  ck_assert(lb.m.diverged);
  ck_assert_msg(strlen(lb.m.reason) > 0, "no reason");
  parse_log(&lb, &tb);
  ck_assert_uint_gt(tb.rows, 1);
  ck_assert_uint_lt(tb.rows, 2500);
  ck_assert_uint_eq(tb.rows, lb.m.ticks);
  for (size_t n = 0; n < tb.rows; n++) {
    ck_assert(fabs(CELL(&tb, n, C_PHI)) <= 90.0 * D2R && fabs(CELL(&tb, n, C_THETA)) <= 90.0 * D2R);
  }
  ck_assert(isnan(lb.m.axis[0].settling_time_s));
  free(tb.v);
  free(lb.buf);
}
END_TEST

START_TEST(t_metrics_from_log)
{
  /* Every metric recomputed from the log by an independent implementation. */
  struct sitl_scenario sc;
  struct logbuf lb;
  struct table tb;
  double se[3] = {0}, mx[3] = {0}, eff = 0, tv = 0, tv_axis[3] = {0}, last_out = -1, over = 0;
  scen_file(&sc, "ideal.ini");
  set(&sc, "run.duration=4");
  set(&sc, "ref.theta=sine:3@0.7");
  set(&sc, "ref.psi=step:-20@0.5");
  run_log(&sc, &lb);
  parse_log(&lb, &tb);
  for (size_t n = 0; n < tb.rows; n++) {
    double t = CELL(&tb, n, C_T);
    for (int i = 0; i < 3; i++) {
      double e = CELL(&tb, n, C_PHI + i) - CELL(&tb, n, C_PHI_D + i);
      if (i == 2) {
        e = atan2(sin(e), cos(e));
      }
      se[i] += e * e;
      if (t >= 1.0 - 1e-9 && fabs(e) > mx[i]) {
        mx[i] = fabs(e);
      }
      eff += CELL(&tb, n, C_U2 + i) * CELL(&tb, n, C_U2 + i) * 0.002;
      if (n > 0) {
        const double du = fabs(CELL(&tb, n, C_U2 + i) - CELL(&tb, n - 1, C_U2 + i));
        tv += du;
        tv_axis[i] += du;
      }
    }
    /* yaw step of -20 deg at 0.5 s */
    if (t >= 0.5 - 1e-12) {
      double e = CELL(&tb, n, C_PSI) - CELL(&tb, n, C_PSI_D);
      if (fabs(e) > 0.02 * 20.0 * D2R) {
        last_out = t;
      }
      if (-e > over) {
        over = -e;
      }
    }
  }
  for (int i = 0; i < 3; i++) {
    double rms = sqrt(se[i] / (double)tb.rows) * R2D;
    ck_assert_msg(fabs(lb.m.axis[i].rms_err_deg - rms) <= 1e-6 * rms + 1e-9, "rms %d: %g vs %g", i,
                  lb.m.axis[i].rms_err_deg, rms);
    ck_assert(fabs(lb.m.axis[i].max_err_after_1s_deg - mx[i] * R2D) <= 1e-6 * mx[i] * R2D + 1e-9);
  }
  ck_assert(fabs(lb.m.control_effort - eff) <= 1e-6 * eff);
  ck_assert(fabs(lb.m.chattering - tv / 4.0) <= 1e-6 * tv / 4.0);
  for (int i = 0; i < 3; i++) { /* per-axis terms from the log's torques, independently */
    ck_assert_msg(fabs(lb.m.chattering_axis[i] - tv_axis[i] / 4.0) <= 1e-6 * tv / 4.0, "chattering axis %d", i);
  }
  ck_assert(isnan(lb.m.axis[1].step_deg) && isnan(lb.m.axis[1].settling_time_s));
  ck_assert(lb.m.axis[2].step_deg == 20.0);
  ck_assert(last_out > 0.5);
  ck_assert_msg(fabs(lb.m.axis[2].settling_time_s - (last_out + 0.002 - 0.5)) < 1e-9, "settling %g vs %g",
                lb.m.axis[2].settling_time_s, last_out + 0.002 - 0.5);
  ck_assert(fabs(lb.m.axis[2].overshoot_pct - over * R2D / 20.0 * 100.0) < 1e-5);
  ck_assert(lb.m.saturation_time_s == 0.0 && lb.m.bad_input_events == 0);
  free(tb.v);
  free(lb.buf);
}
END_TEST

START_TEST(t_bad_input_events)
{
  /* Two NaN windows of the attitude estimate: two events, their ticks counted. */
  struct sitl_scenario sc;
  struct logbuf lb;
  scen(&sc, "[run]\nduration = 1\n[fault]\nnan_ticks = 3\nnan_t = 0.2\n");
  run_log(&sc, &lb);
  ck_assert_int_eq(lb.rc, SITL_RUN_OK);
  ck_assert_uint_eq(lb.m.bad_input_events, 1);
  ck_assert_uint_eq(lb.m.bad_input_ticks, 3);
  free(lb.buf);
}
END_TEST

/* ------------------------------------------------------------------ */
/* Closed loop                                                          */
/* ------------------------------------------------------------------ */

START_TEST(t_converge_all_laws)
{
  static const char *const laws[3] = {"smc", "ntsmc", "svntsmc"};
  for (int k = 0; k < 3; k++) {
    struct sitl_scenario sc;
    struct logbuf lb;
    struct table tb;
    char kv[64];
    scen_file(&sc, "ideal.ini");
    snprintf(kv, sizeof kv, "run.law=%s", laws[k]);
    set(&sc, kv);
    set(&sc, "run.duration=12");
    run_log(&sc, &lb);
    ck_assert_int_eq(lb.rc, SITL_RUN_OK);
    parse_log(&lb, &tb);
    {
      size_t last = tb.rows - 1;
      double e = CELL(&tb, last, C_PHI) - 10.0 * D2R;
      ck_assert_msg(fabs(e) < 0.05 * D2R, "%s: final roll error %g deg", laws[k], e * R2D);
      ck_assert_msg(fabs(CELL(&tb, last, C_PHID)) < 0.05 * D2R, "%s: final rate", laws[k]);
      ck_assert(fabs(CELL(&tb, last, C_THETA)) < 1e-6 && fabs(CELL(&tb, last, C_PSI)) < 1e-6);
      ck_assert_msg(!isnan(lb.m.axis[0].settling_time_s), "%s never settled", laws[k]);
    }
    free(tb.v);
    free(lb.buf);
  }
}
END_TEST

START_TEST(t_svntsmc_on_surface)
{
  /* init.phidot = 20 deg/s toward the 10 deg setpoint: e0 < 0, edot0 > 0,
   * f0_raw = -e0 / (xi sig(edot0)^r) = 1.21 in [f_min, f_max]: SVNTSMC starts
   * on its surface, NTSMC (f = 1) does not. */
  const double e0 = -10.0 * D2R, ed0 = 20.0 * D2R, xi = 0.5, r = 13.0 / 11.0;
  const double f0 = -e0 / (xi * pow(ed0, r));
  struct sitl_scenario sc;
  struct logbuf lb;
  struct table tb;
  ck_assert(f0 > 0.1 && f0 < 10.0);
  scen_file(&sc, "ideal.ini");
  set(&sc, "init.phidot=20");
  set(&sc, "run.duration=0.02");
  set(&sc, "run.law=svntsmc");
  run_log(&sc, &lb);
  parse_log(&lb, &tb);
  ck_assert_msg(fabs(CELL(&tb, 0, C_S1)) < 1e-6, "svntsmc sigma1(0) = %g", CELL(&tb, 0, C_S1));
  ck_assert_msg(fabs(CELL(&tb, 0, C_F1) - f0) < 1e-5 * f0, "f1(0) = %g vs %g", CELL(&tb, 0, C_F1), f0);
  free(tb.v);
  free(lb.buf);

  set(&sc, "run.law=ntsmc");
  run_log(&sc, &lb);
  parse_log(&lb, &tb);
  {
    double s_nt = e0 + xi * pow(ed0, r); /* = e0 (1 - 1/f0) */
    ck_assert_msg(fabs(CELL(&tb, 0, C_S1)) > 0.01, "ntsmc sigma1(0) = %g", CELL(&tb, 0, C_S1));
    ck_assert(fabs(CELL(&tb, 0, C_S1) - s_nt) < 1e-6);
  }
  free(tb.v);
  free(lb.buf);

  /* From rest (edot0 = 0) Eq. 31 is singular: f0 = f_max, off the surface. */
  set(&sc, "init.phidot=0");
  set(&sc, "run.law=svntsmc");
  run_log(&sc, &lb);
  parse_log(&lb, &tb);
  ck_assert(fabs(CELL(&tb, 0, C_F1) - 10.0) < 1e-6);
  ck_assert(fabs(CELL(&tb, 0, C_S1) - e0) < 1e-6);
  free(tb.v);
  free(lb.buf);
}
END_TEST

START_TEST(t_paper_scenario_runs)
{
  /* The paper's experiment completes its log for both compared laws and the
   * summary is self-consistent (whether a law holds under the wind is the
   * result being reported, not asserted). */
  static const char *const laws[2] = {"ntsmc", "svntsmc"};
  for (int k = 0; k < 2; k++) {
    struct sitl_scenario sc;
    struct logbuf lb;
    char kv[64];
    scen_file(&sc, "paper.ini");
    snprintf(kv, sizeof kv, "run.law=%s", laws[k]);
    set(&sc, kv);
    run_log(&sc, &lb);
    ck_assert(lb.rc == SITL_RUN_OK || lb.rc == SITL_RUN_DIVERGED);
    ck_assert_str_eq(lb.m.law, laws[k]);
    ck_assert(lb.m.ticks > 0);
    free(lb.buf);
  }
}
END_TEST

/* ------------------------------------------------------------------ */
/* Determinism and re-entrancy                                          */
/* ------------------------------------------------------------------ */

static const char turb_scenario[] =
  "[run]\nduration = 2\nseed = 7\n[plant]\nmodel = full\nmotor_tau = 0.02\n[ref]\nphi = step:10@0\n"
  "[wind]\nspeed = 8\nturb_sigma = 1.5\nturb_L = 10\ngust_amp = 2\ngust_start = 0.5\ngust_duration = 1\n"
  "[aero]\ncd_area = 0.002\n[sensors]\ngyro_noise = 0.5\natt_noise = 0.1\n";

START_TEST(t_same_seed_same_bytes)
{
  struct sitl_scenario sc;
  struct logbuf a, b, c;
  struct table ta, tc;
  size_t differ = 0;
  scen(&sc, turb_scenario);
  run_log(&sc, &a);
  run_log(&sc, &b);
  ck_assert_uint_eq(a.len, b.len);
  ck_assert(memcmp(a.buf, b.buf, a.len) == 0);
  set(&sc, "run.seed=8");
  run_log(&sc, &c);
  parse_log(&a, &ta);
  parse_log(&c, &tc);
  ck_assert_uint_eq(ta.rows, tc.rows);
  for (size_t n = 0; n < ta.rows; n++) {
    if (CELL(&ta, n, C_WE) != CELL(&tc, n, C_WE) || CELL(&ta, n, C_WD) != CELL(&tc, n, C_WD)) {
      differ++;
    }
  }
  ck_assert_msg(differ > ta.rows / 2, "turbulence differs on only %zu rows", differ);
  free(ta.v);
  free(tc.v);
  free(a.buf);
  free(b.buf);
  free(c.buf);
}
END_TEST

/* SITL_RUN_NO_DISTURBANCE (what smc_mc flies): the paper scenario through
 * its gust, every metric the same double but the disturbance torque's two
 * (0 with the flag); with a log the flag changes nothing (the log's tau_d
 * columns need the torque). */
START_TEST(t_no_disturbance_flag)
{
  struct sitl_scenario sc;
  struct sitl_metrics m0, m1;
  char err[512] = "";
  scen_file(&sc, "paper.ini");
  set(&sc, "run.duration=5");
  set(&sc, "sensors.gyro_noise=0.2");
  memset(&m0, 0, sizeof m0);
  memset(&m1, 0, sizeof m1);
  ck_assert_int_eq(sitl_run_ex_flags(&sc, NULL, &m0, 0u, err, sizeof err), SITL_RUN_OK);
  ck_assert_int_eq(sitl_run_ex_flags(&sc, NULL, &m1, SITL_RUN_NO_DISTURBANCE, err, sizeof err), SITL_RUN_OK);
  for (int i = 0; i < 3; i++) {
    ck_assert(m1.axis[i].dist_mean_Nm == 0.0 && m1.axis[i].dist_max_abs_Nm == 0.0);
    /* the wind from the west loads the roll axis, the pitch axis a little,
     * the yaw axis not at all (docs/SITL_MODEL.md sections 1 and 3) */
    ck_assert_msg((i == 2) ? m0.axis[i].dist_max_abs_Nm == 0.0 : m0.axis[i].dist_max_abs_Nm > ((i == 0) ? 1e-3 : 0.0),
                  "axis %d: disturbance torque %g", i, m0.axis[i].dist_max_abs_Nm);
    m0.axis[i].dist_mean_Nm = m0.axis[i].dist_max_abs_Nm = 0.0;
  }
  ck_assert(memcmp(&m0, &m1, sizeof m0) == 0);
  /* with a log: the same bytes with and without the flag */
  char *b0 = NULL, *b1 = NULL;
  size_t l0 = 0, l1 = 0;
  FILE *f0 = open_memstream(&b0, &l0), *f1 = open_memstream(&b1, &l1);
  ck_assert_ptr_nonnull(f0);
  ck_assert_ptr_nonnull(f1);
  set(&sc, "run.duration=4.5");
  ck_assert_int_eq(sitl_run_ex_flags(&sc, f0, &m0, 0u, err, sizeof err), SITL_RUN_OK);
  ck_assert_int_eq(sitl_run_ex_flags(&sc, f1, &m1, SITL_RUN_NO_DISTURBANCE, err, sizeof err), SITL_RUN_OK);
  fclose(f0);
  fclose(f1);
  ck_assert_uint_eq(l0, l1);
  ck_assert(memcmp(b0, b1, l0) == 0);
  ck_assert(memcmp(&m0, &m1, sizeof m0) == 0);
  free(b0);
  free(b1);
}
END_TEST

struct job {
  struct sitl_scenario sc;
  char *buf;
  size_t len;
};

static void *job_run(void *arg)
{
  struct job *j = arg;
  FILE *fp = open_memstream(&j->buf, &j->len);
  sitl_run(&j->sc, fp, NULL);
  fclose(fp);
  return NULL;
}

START_TEST(t_threads)
{
  /* Four runs in parallel threads give the bytes of the same runs in sequence. */
  struct job jobs[4];
  pthread_t th[4];
  for (int k = 0; k < 4; k++) {
    char kv[32];
    scen(&jobs[k].sc, turb_scenario);
    snprintf(kv, sizeof kv, "run.seed=%d", 100 + k);
    set(&jobs[k].sc, kv);
    set(&jobs[k].sc, "run.duration=0.5");
    ck_assert_int_eq(pthread_create(&th[k], NULL, job_run, &jobs[k]), 0);
  }
  for (int k = 0; k < 4; k++) {
    pthread_join(th[k], NULL);
  }
  for (int k = 0; k < 4; k++) {
    struct logbuf lb;
    run_log(&jobs[k].sc, &lb);
    ck_assert_uint_eq(lb.len, jobs[k].len);
    ck_assert(memcmp(lb.buf, jobs[k].buf, lb.len) == 0);
    free(lb.buf);
    free(jobs[k].buf);
  }
}
END_TEST

/* ------------------------------------------------------------------ */

static Suite *make_suite(const char *name)
{
  Suite *s = suite_create(name);
  TCase *tc = tcase_create(name);
  tcase_set_timeout(tc, 120);
  if (strcmp(name, "parser") == 0) {
    tcase_add_test(tc, t_defaults);
    tcase_add_test(tc, t_unknown_section_key);
    tcase_add_test(tc, t_bad_values);
    tcase_add_test(tc, t_good_values);
    tcase_add_test(tc, t_long_line_and_file);
    tcase_add_test(tc, t_set);
    tcase_add_test(tc, t_per_axis);
    tcase_add_test(tc, t_roundtrip);
    tcase_add_test(tc, t_ref_eval);
    tcase_add_test(tc, t_fuzz_smoke);
  } else if (strcmp(name, "run") == 0) {
    tcase_add_test(tc, t_header_rows);
    tcase_add_test(tc, t_log_columns);
    tcase_add_test(tc, t_mc_csv_columns);
    tcase_add_test(tc, t_mc_row_check);
    tcase_add_test(tc, t_substeps_limit);
    tcase_add_test(tc, t_ideal_torque_identity);
    tcase_add_test(tc, t_omr_estimate);
    tcase_add_test(tc, t_refused_gains);
    tcase_add_test(tc, t_missed_ticks);
    tcase_add_test(tc, t_diverge);
    tcase_add_test(tc, t_metrics_from_log);
    tcase_add_test(tc, t_bad_input_events);
  } else if (strcmp(name, "closed_loop") == 0) {
    tcase_add_test(tc, t_converge_all_laws);
    tcase_add_test(tc, t_svntsmc_on_surface);
    tcase_add_test(tc, t_paper_scenario_runs);
  } else if (strcmp(name, "determinism") == 0) {
    tcase_add_test(tc, t_same_seed_same_bytes);
    tcase_add_test(tc, t_no_disturbance_flag);
    tcase_add_test(tc, t_threads);
  }
  suite_add_tcase(s, tc);
  return s;
}

int main(int argc, char **argv)
{
  static const char *const all[] = {"parser", "run", "closed_loop", "determinism"};
  return test_run_named(argc, argv, all, sizeof all / sizeof all[0], make_suite);
}
