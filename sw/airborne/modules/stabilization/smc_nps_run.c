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
 * @file modules/stabilization/smc_nps_run.c
 * @brief NPS only: run-time configuration and in-simulator record of one
 *        flight (conf/modules/smc_nps_run.xml, docs/PAPARAZZI.md section 12).
 *
 * This file is compiled for the nps target only (the host simulator), so it
 * may read the environment and write a file; nothing of it reaches ap.elf.
 * The record is stamped with the autopilot's own (simulated) clock, so it is
 * the same whatever NPS's time factor and whatever else runs on the host.
 * The SMC glue is reached through weak references: with a stock controller
 * (int_quat, INDI) they are null and only SMC_NPS_SET is refused. Likewise
 * Paparazzi's INDI-simple (the struct indi) for SMC_NPS_INDI: its GCS
 * settings by their shortnames, so a campaign tunes INDI at run time too,
 * and the compile-time filter and actuator-model defines that the NPS
 * variants route through smc_nps_indi_define(). With Paparazzi's full INDI
 * (stabilization_indi, STABILIZATION_ATTITUDE_INDI_FULL) SMC_NPS_INDI takes
 * its GCS settings instead, and its actuator model act_freq (the same
 * frequency for every rotor).
 */

#include "modules/stabilization/smc_nps_run.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "std.h"
#include "state.h"
#include "autopilot.h"
#include "mcu_periph/sys_time.h"
#include "firmwares/rotorcraft/stabilization.h"
#include "modules/stabilization/stabilization_attitude_smc.h"
#ifdef STABILIZATION_ATTITUDE_INDI_FULL
#include "firmwares/rotorcraft/stabilization/stabilization_indi.h"
#include "math/pprz_algebra_float.h"
/* not in stabilization_indi.h: the actuator model that its init computes from ACT_FREQ */
extern float act_first_order_cutoff[INDI_NUM_ACT];
extern float act_dyn_discrete[INDI_NUM_ACT];
/* nor the effectiveness (G1_ROLL, ...), its copies and what its init computes from it */
extern float g1[INDI_OUTPUTS][INDI_NUM_ACT];
extern float g1_est[INDI_OUTPUTS][INDI_NUM_ACT];
extern float g1_init[INDI_OUTPUTS][INDI_NUM_ACT];
extern void sum_g1_g2(void);
#else
#include "firmwares/rotorcraft/stabilization/stabilization_indi_simple.h"
#endif
#include "nps_fdm.h"
#include "nps_autopilot.h"
#include "nps_atmosphere.h"
#include "nps_sensors.h"

/* absent (null) unless the SMC stabilization is linked */
#pragma weak stabilization_smc
#ifndef STABILIZATION_ATTITUDE_INDI_FULL
/* absent (null) unless Paparazzi's INDI-simple is linked */
#pragma weak indi
#endif

/** One SMC setting by its GCS shortname (conf/modules/stabilization_smc.xml). */
struct smc_nps_setting {
  const char *name;
  void (*set)(float v);
};

#define SMC_NPS_SETTINGS(X) X(law) X(use_ref) X(switch) X(phi_bl) X(tau_f) X(f_min) X(f_max) \
  X(xi_phi) X(xi_theta) X(xi_psi) X(mu_phi) X(mu_theta) X(mu_psi) \
  X(lambda_phi) X(lambda_theta) X(lambda_psi) X(alpha_phi) X(alpha_theta) X(alpha_psi) \
  X(beta_phi) X(beta_theta) X(beta_psi) X(dob_L_phi) X(dob_L_theta) X(dob_L_psi) \
  X(dob_tau_phi) X(dob_tau_theta) X(dob_tau_psi) X(dob_max_phi) X(dob_max_theta) X(dob_max_psi) \
  X(incr_wn) X(incr_zeta) X(incr_act_tau)

#define SMC_NPS_WEAK(n) _Pragma(SMC_NPS_STR(weak stabilization_attitude_smc_set_##n))
#define SMC_NPS_STR(x) #x
SMC_NPS_SETTINGS(SMC_NPS_WEAK)

#define SMC_NPS_ENTRY(n) { #n, stabilization_attitude_smc_set_##n },
static const struct smc_nps_setting smc_nps_settings[] = { SMC_NPS_SETTINGS(SMC_NPS_ENTRY) };

/** State of the flight's run-time configuration and record. */
struct SmcNpsRun {
  FILE *rec;            ///< record file (NULL: no record)
  double stop_s;        ///< simulated end time (<= 0: none)
  double stop_tilt;     ///< true roll or pitch (rad) that ends the flight early (<= 0: none)
  double wind_speed;    ///< base wind, m/s
  double gust[3];       ///< t0 (s), duration (s), extra speed (m/s)
  bool gust_on;         ///< the gust is being applied
  bool settings_done;   ///< SMC_NPS_SET applied
};

static struct SmcNpsRun smc_nps_run;

/** Stop the simulator on a malformed variable (exit 2, naming it). */
static void smc_nps_fail(const char *var, const char *value, const char *why)
{
  fprintf(stderr, "smc_nps_run: %s='%s': %s\n", var, value, why);
  exit(2);
}

/** Read exactly n numbers from variable var into v; false when var is unset. */
static bool smc_nps_numbers(const char *var, double *v, int n)
{
  const char *s = getenv(var);
  if (s == NULL || s[0] == '\0') {
    return false;
  }
  const char *p = s;
  for (int i = 0; i < n; i++) {
    char *end;
    errno = 0;
    v[i] = strtod(p, &end);
    if (end == p || errno != 0 || !isfinite(v[i])) {
      smc_nps_fail(var, s, "expected finite numbers");
    }
    p = end;
  }
  while (*p == ' ' || *p == '\t') { p++; }
  if (*p != '\0') {
    smc_nps_fail(var, s, "trailing characters after the numbers");
  }
  return true;
}

/** Apply one "name=value" of SMC_NPS_SET through the glue's settings handler. */
static void smc_nps_apply_one(const char *all, const char *item, size_t len)
{
  char buf[64];
  if (len == 0 || len >= sizeof(buf)) {
    smc_nps_fail("SMC_NPS_SET", all, "empty or overlong item");
  }
  memcpy(buf, item, len);
  buf[len] = '\0';
  char *eq = strchr(buf, '=');
  char *end = NULL;
  double v = (eq != NULL) ? strtod(eq + 1, &end) : 0.0;
  if (eq == NULL || end == eq + 1 || *end != '\0' || !isfinite(v)) {
    smc_nps_fail("SMC_NPS_SET", buf, "expected name=number");
  }
  *eq = '\0';
  for (size_t i = 0; i < sizeof(smc_nps_settings) / sizeof(smc_nps_settings[0]); i++) {
    if (strcmp(smc_nps_settings[i].name, buf) == 0) {
      uint32_t refused = stabilization_smc.settings_refused;
      smc_nps_settings[i].set((float)v);
      if (stabilization_smc.settings_refused != refused) {
        smc_nps_fail("SMC_NPS_SET", item, "refused by the SMC settings handler");
      }
      return;
    }
  }
  smc_nps_fail("SMC_NPS_SET", buf, "no such SMC setting");
}

/** Apply SMC_NPS_SET ("name=value,name=value"), once, after every init. */
static void smc_nps_apply_settings(void)
{
  const char *s = getenv("SMC_NPS_SET");
  if (s == NULL || s[0] == '\0') {
    return;
  }
  if (&stabilization_smc == NULL) {
    smc_nps_fail("SMC_NPS_SET", s, "this build has no SMC stabilization");
  }
  const char *p = s;
  while (*p != '\0') {
    size_t len = strcspn(p, ", ");
    if (len > 0) {
      smc_nps_apply_one(s, p, len);
    }
    p += len;
    while (*p == ',' || *p == ' ') { p++; }
  }
}

/** One INDI-simple setting: its GCS shortname (Paparazzi's
 *  conf/modules/stabilization_indi_simple.xml), its range there (the gains
 *  kd_* must also be > 0: the attitude loop divides by them). */
struct smc_nps_indi_setting {
  const char *name;
  float min, max;
};

#ifndef STABILIZATION_ATTITUDE_INDI_FULL
static const struct smc_nps_indi_setting smc_nps_indi_settings[] = {
  { "kp_p", 0.f, 2500.f }, { "kd_p", 1e-3f, 100.f }, { "ctl_eff_p", 0.001f, 10.f },
  { "kp_q", 0.f, 2500.f }, { "kd_q", 1e-3f, 100.f }, { "ctl_eff_q", 0.001f, 10.f },
  { "kp_r", 0.f, 2500.f }, { "kd_r", 1e-3f, 100.f }, { "ctl_eff_r", 0.0001f, 10.f },
  { "g2", 0.f, 10.f }, { "use_adaptive", 0.f, 1.f }, { "max_yaw_rate_attitude", 0.f, 400.f },
};
#define SMC_NPS_INDI_NAME "INDI-simple"
#else
/** Full INDI's GCS settings (Paparazzi's conf/modules/stabilization_indi.xml,
 *  their ranges there), act_freq, its ACT_FREQ (rad/s) for every rotor, and
 *  g1_scale_p, _q, _r: factors of its effectiveness rows G1_ROLL, G1_PITCH and
 *  G1_YAW (INDI-simple's ctl_eff_p, _q, _r are GCS settings; full INDI's G1
 *  is a compile-time matrix). */
static const struct smc_nps_indi_setting smc_nps_indi_settings[] = {
  { "kp_p", 0.f, 2500.f }, { "kd_p", 0.1f, 100.f }, { "kp_q", 0.f, 2500.f }, { "kd_q", 0.1f, 100.f },
  { "kp_r", 0.f, 2500.f }, { "kd_r", 0.1f, 100.f }, { "use_adaptive", 0.f, 1.f },
  { "lim_yaw_spec_moment", 0.f, 10.f }, { "act_freq", 1.f, 1000.f },
  { "g1_scale_p", 0.1f, 10.f }, { "g1_scale_q", 0.1f, 10.f }, { "g1_scale_r", 0.1f, 10.f },
};
#define SMC_NPS_INDI_NAME "full INDI"
#endif

/** INDI's compile-time defines that the NPS variants route through
 *  smc_nps_indi_define() (same order as its index): the second-order filter
 *  cut-offs of the rates and commands (Hz: FILT_CUTOFF, FILT_CUTOFF_RDOT),
 *  the first-order actuator model of INDI-simple (rad/s: ACT_FREQ_P, _Q, _R)
 *  and the cut-off of full INDI's effectiveness estimation filter (Hz:
 *  ESTIMATION_FILT_CUTOFF). */
static const struct smc_nps_indi_setting smc_nps_indi_defines[] = {
  { "filt_cutoff", 0.5f, 100.f }, { "filt_cutoff_rdot", 0.5f, 100.f }, { "act_freq_p", 1.f, 1000.f },
  { "act_freq_q", 1.f, 1000.f }, { "act_freq_r", 1.f, 1000.f }, { "estimation_filt_cutoff", 0.5f, 100.f },
};
#define SMC_NPS_INDI_NB_DEFINES ((int)(sizeof(smc_nps_indi_defines) / sizeof(smc_nps_indi_defines[0])))

/** Which of them this build's INDI-simple read through smc_nps_indi_define(). */
static bool smc_nps_indi_define_used[SMC_NPS_INDI_NB_DEFINES];

/** The number of item name in SMC_NPS_INDI s, or NAN when absent or not a number. */
static float smc_nps_indi_item(const char *s, const char *name)
{
  size_t n = strlen(name);
  const char *p = s;
  while (p != NULL && *p != '\0') {
    while (*p == ',' || *p == ' ') { p++; }
    if (strncmp(p, name, n) == 0 && p[n] == '=') {
      char *end;
      double v = strtod(p + n + 1, &end);
      return (end != p + n + 1 && (*end == '\0' || *end == ',' || *end == ' ')) ? (float)v : NAN;
    }
    p = strchr(p, ',');
  }
  return NAN;
}

float smc_nps_indi_define(int i, float dflt)
{
  if (i < 0 || i >= SMC_NPS_INDI_NB_DEFINES) {
    return dflt;
  }
  smc_nps_indi_define_used[i] = true;
  const char *s = getenv("SMC_NPS_INDI");
  float v = (s != NULL) ? smc_nps_indi_item(s, smc_nps_indi_defines[i].name) : NAN;
  /* a bad value is refused with its name by smc_nps_apply_indi() at the first step */
  return isfinite(v) && v >= smc_nps_indi_defines[i].min && v <= smc_nps_indi_defines[i].max ? v : dflt;
}

#ifndef STABILIZATION_ATTITUDE_INDI_FULL
/** INDI-simple is linked (struct indi). */
static bool smc_nps_indi_linked(void) { return &indi != NULL; }

/** The field of struct indi that setting i writes (the same order as the table). */
static void smc_nps_indi_write(size_t i, float v)
{
  float *f[] = { &indi.gains.att.p, &indi.gains.rate.p, &indi.g1.p, &indi.gains.att.q, &indi.gains.rate.q,
                 &indi.g1.q, &indi.gains.att.r, &indi.gains.rate.r, &indi.g1.r, &indi.g2
               };
  if (i < sizeof(f) / sizeof(f[0])) {
    *f[i] = v;
  } else if (i == sizeof(f) / sizeof(f[0])) {
    indi.adaptive = v > 0.5f;
  } else {
    indi.attitude_max_yaw_rate = v;
  }
}
#else
/** Full INDI is linked whenever this is compiled with it. */
static bool smc_nps_indi_linked(void) { return true; }

/** The variable of full INDI that setting i writes (the same order as the table);
 *  act_freq also its discrete actuator model, as stabilization_indi_init() computes it. */
static void smc_nps_indi_write(size_t i, float v)
{
  float *f[] = { &indi_gains.att.p, &indi_gains.rate.p, &indi_gains.att.q, &indi_gains.rate.q,
                 &indi_gains.att.r, &indi_gains.rate.r
               };
  if (i < sizeof(f) / sizeof(f[0])) {
    *f[i] = v;
  } else if (i == sizeof(f) / sizeof(f[0])) {
    indi_use_adaptive = v > 0.5f;
  } else if (i == sizeof(f) / sizeof(f[0]) + 1) {
    stablization_indi_yaw_dist_limit = v;
  } else if (i == sizeof(f) / sizeof(f[0]) + 2) {
    for (int k = 0; k < INDI_NUM_ACT; k++) {
      act_first_order_cutoff[k] = v;
      act_dyn_discrete[k] = (float)(1.0 - exp((double)(-v / PERIODIC_FREQUENCY)));
    }
  } else {
    /* row 0, 1, 2: roll, pitch, yaw; then g1g2 and the estimator's copies as at init */
    int row = (int)(i - (sizeof(f) / sizeof(f[0]) + 3));
    for (int k = 0; k < INDI_NUM_ACT; k++) {
      g1[row][k] *= v;
    }
    sum_g1_g2();
    float_vect_copy(g1_est[0], g1[0], INDI_OUTPUTS * INDI_NUM_ACT);
    float_vect_copy(g1_init[0], g1[0], INDI_OUTPUTS * INDI_NUM_ACT);
  }
}
#endif

/** Apply SMC_NPS_INDI ("kp_p=..,kd_p=..,..."), once, after every init. */
static void smc_nps_apply_indi(void)
{
  const char *s = getenv("SMC_NPS_INDI");
  if (s == NULL || s[0] == '\0') {
    return;
  }
  if (!smc_nps_indi_linked()) {
    smc_nps_fail("SMC_NPS_INDI", s, "this build has no INDI stabilization");
  }
  const char *p = s;
  while (*p != '\0') {
    size_t len = strcspn(p, ", ");
    char buf[64];
    if (len == 0 || len >= sizeof(buf)) {
      smc_nps_fail("SMC_NPS_INDI", s, "empty or overlong item");
    }
    memcpy(buf, p, len);
    buf[len] = '\0';
    char *eq = strchr(buf, '=');
    char *end = NULL;
    double v = (eq != NULL) ? strtod(eq + 1, &end) : 0.0;
    if (eq == NULL || end == eq + 1 || *end != '\0' || !isfinite(v)) {
      smc_nps_fail("SMC_NPS_INDI", buf, "expected name=number");
    }
    *eq = '\0';
    size_t n = sizeof(smc_nps_indi_settings) / sizeof(smc_nps_indi_settings[0]), i = 0;
    while (i < n && strcmp(smc_nps_indi_settings[i].name, buf) != 0) { i++; }
    int d = 0;
    while (i == n && d < SMC_NPS_INDI_NB_DEFINES && strcmp(smc_nps_indi_defines[d].name, buf) != 0) { d++; }
    if (i == n && d == SMC_NPS_INDI_NB_DEFINES) {
      smc_nps_fail("SMC_NPS_INDI", buf, "no such setting of this build's INDI (" SMC_NPS_INDI_NAME ")");
    }
    const struct smc_nps_indi_setting *e = (i < n) ? &smc_nps_indi_settings[i] : &smc_nps_indi_defines[d];
    if (v < e->min || v > e->max) {
      *eq = '=';
      smc_nps_fail("SMC_NPS_INDI", buf, "outside the setting's range");
    }
    if (i < n) {
      smc_nps_indi_write(i, (float)v);
    } else if (!smc_nps_indi_define_used[d]) {
      /* already applied at init by smc_nps_indi_define(), unless this build keeps it a constant */
      *eq = '=';
      smc_nps_fail("SMC_NPS_INDI", buf, "a compile-time define that this build does not read at run time");
    }
    p += len;
    while (*p == ',' || *p == ' ') { p++; }
  }
}

void smc_nps_run_init(void)
{
  struct SmcNpsRun *r = &smc_nps_run;
  double w[3], g, stop;
  memset(r, 0, sizeof(*r));
  r->wind_speed = nps_atmosphere.wind_speed;
  if (smc_nps_numbers("SMC_NPS_WIND", w, 3)) {
    /* nps_atmosphere_init() ran before the autopilot's init (nps_main_init) */
    nps_atmosphere_set_wind_dir(w[1]);
    nps_atmosphere_set_wind_speed(w[0]);
    nps_atmosphere.turbulence_severity = (int)w[2];
    r->wind_speed = w[0];
  }
  if (!smc_nps_numbers("SMC_NPS_GUST", r->gust, 3)) {
    r->gust[1] = 0.0;
  }
  if (smc_nps_numbers("SMC_NPS_GYRO_NOISE", &g, 1)) {
    sensors.gyro.noise_std_dev.x = g;
    sensors.gyro.noise_std_dev.y = g;
    sensors.gyro.noise_std_dev.z = g;
  }
  r->stop_s = smc_nps_numbers("SMC_NPS_STOP_S", &stop, 1) ? stop : 0.0;
  r->stop_tilt = smc_nps_numbers("SMC_NPS_STOP_TILT", &stop, 1) ? stop : 0.0;
  const char *path = getenv("SMC_NPS_RECORD");
  if (path != NULL && path[0] != '\0') {
    r->rec = fopen(path, "w");
    if (r->rec == NULL) {
      smc_nps_fail("SMC_NPS_RECORD", path, strerror(errno));
    }
  }
}

/** One SMC_NPS_REC line: the SMC_NPS_TRUTH fields, then dhat (0 without SMC). */
static void smc_nps_record(FILE *f, float t)
{
  struct FloatEulers sp = stab_sp_to_eulers_f(&stabilization.sp);
  struct FloatEulers *est = stateGetNedToBodyEulers_f();
  const float *dh = (&stabilization_smc != NULL) ? stabilization_smc.out.dhat : NULL;
  fprintf(f, "%.4f 1 SMC_NPS_REC %.4f %d %d %.6g,%.6g,%.6g %.6g,%.6g,%.6g %.6g,%.6g,%.6g"
          " %.6g,%.6g,%.6g %.4f %.5f,%.5f,%.5f,%.5f %.6g,%.6g,%.6g\n",
          (double)t, (double)t, autopilot_in_flight() ? 1 : 0, autopilot_get_motors_on() ? 1 : 0,
          (double)sp.phi, (double)sp.theta, (double)sp.psi,
          (double)est->phi, (double)est->theta, (double)est->psi,
          fdm.ltp_to_body_eulers.phi, fdm.ltp_to_body_eulers.theta, fdm.ltp_to_body_eulers.psi,
          fdm.body_ecef_rotvel.p, fdm.body_ecef_rotvel.q, fdm.body_ecef_rotvel.r,
          -fdm.ltpprz_pos.z, nps_autopilot.commands[0], nps_autopilot.commands[1 % NPS_COMMANDS_NB],
          nps_autopilot.commands[2 % NPS_COMMANDS_NB], nps_autopilot.commands[3 % NPS_COMMANDS_NB],
          dh ? (double)dh[0] : 0.0, dh ? (double)dh[1] : 0.0, dh ? (double)dh[2] : 0.0);
}

void smc_nps_run_periodic(void)
{
  struct SmcNpsRun *r = &smc_nps_run;
  float t = get_sys_time_float();
  if (!r->settings_done) {
    smc_nps_apply_settings();
    smc_nps_apply_indi();
    r->settings_done = true;
  }
  bool gust = r->gust[1] > 0.0 && t >= r->gust[0] && t < r->gust[0] + r->gust[1];
  if (gust != r->gust_on) {
    nps_atmosphere_set_wind_speed(r->wind_speed + (gust ? r->gust[2] : 0.0));
    r->gust_on = gust;
  }
  if (r->rec != NULL) {
    smc_nps_record(r->rec, t);
  }
  /* a vehicle tipped over is a crash: the rest of its record would only cost time */
  bool tipped = r->stop_tilt > 0.0 && (fabs(fdm.ltp_to_body_eulers.phi) > r->stop_tilt ||
                                       fabs(fdm.ltp_to_body_eulers.theta) > r->stop_tilt);
  if ((r->stop_s > 0.0 && t >= r->stop_s) || tipped) {
    if (r->rec != NULL && fclose(r->rec) != 0) {
      fprintf(stderr, "smc_nps_run: closing the record failed: %s\n", strerror(errno));
      exit(1);
    }
    exit(0);
  }
}
