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
 * @file tests/robustness/test_faults.c
 * @brief The fault scenarios conf/sitl/fault_*.ini, flown by every law the
 *        controller registry holds (sitl_controller.h: the sliding-mode
 *        laws, the observer laws, pid, indi, and any law registered later),
 *        against the outcomes documented in docs/ROBUSTNESS.md "Faults":
 *        - the run completes (no divergence);
 *        - no NaN/Inf anywhere in the log except the injected measurement
 *          columns (meas_*), in particular in torques, thrusts, sigma, f;
 *        - the attitude error after the fault stays within the documented
 *          bound, and (for the step-at-fault cases) recovers;
 *        - the bad-input counter rises exactly where the controller can
 *          see the fault (NaN estimate: every NaN tick; spikes beyond the
 *          rate bound: every spike, except for the PID baseline, which only
 *          rejects non-finite input) and stays 0 where it cannot (rotor,
 *          gyro bias, stale samples, missed ticks).
 */

#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"

#include "sitl_controller.h"
#include "sitl_scenario.h"
#include "sitl_sim.h"

#define R2D (180.0 / 3.14159265358979323846)

/* the four sliding-mode laws first, then the three observer laws
 * (test_com_error relies on the order), the baselines, the incremental laws */
static const char *const LAWS[] = { "smc", "ntsmc", "svntsmc", "svntsmc_fa", "ntsmc_dob", "svntsmc_dob",
                                    "smc_dob", "pid", "indi", "ismc", "intsmc" };
#define NLAWS 11
#define NSLIDING 4
#define NDOB 3

/** What a log says about the run after the fault onset. */
struct fault_obs {
  double max_err_after;    ///< max |phi - phi_d|, |theta - theta_d|, |psi - psi_d| for t >= t_fault, deg
  double max_err_late;     ///< same for t >= t_fault + 3 s, deg
  double max_phi;          ///< max phi over the run, deg
  long rows;               ///< log rows
  long nonfinite;          ///< non-finite values outside meas_* columns
  char first_bad[64];      ///< name of the first column with a non-finite value
};

/** Parse the CSV log (header names the columns) into observations. */
static void observe(FILE *log, double t_fault, struct fault_obs *o)
{
  memset(o, 0, sizeof *o);
  o->max_phi = -1e9;
  rewind(log);
  static char line[16384];
  char names[64][24];
  int ncol = 0;
  if (fgets(line, sizeof line, log) == NULL) {
    return;
  }
  for (char *save = NULL, *tok = strtok_r(line, ",\n", &save); tok && ncol < 64;
       tok = strtok_r(NULL, ",\n", &save)) {
    size_t len = strlen(tok);
    len = (len < sizeof names[0] - 1u) ? len : sizeof names[0] - 1u;
    memcpy(names[ncol], tok, len);
    names[ncol++][len] = '\0';
  }
  ck_assert_str_eq(names[0], "t");
  ck_assert_str_eq(names[1], "phi");
  ck_assert_str_eq(names[7], "phi_d");
  while (fgets(line, sizeof line, log) != NULL) {
    double v[64] = { 0 };
    int n = 0;
    char *p = line;
    while (n < ncol) {
      char *end;
      v[n] = strtod(p, &end);
      if (end == p) { /* empty field */
        v[n] = NAN;
      }
      n++;
      p = strchr(end, ',');
      if (p == NULL) {
        break;
      }
      p++;
    }
    ck_assert_int_eq(n, ncol);
    o->rows++;
    for (int k = 0; k < ncol; k++) {
      if (!isfinite(v[k]) && strncmp(names[k], "meas_", 5) != 0) {
        if (o->nonfinite == 0) {
          snprintf(o->first_bad, sizeof o->first_bad, "%.23s at t=%g", names[k], v[0]);
        }
        o->nonfinite++;
      }
    }
    const double t = v[0];
    o->max_phi = fmax(o->max_phi, v[1] * R2D);
    if (t >= t_fault) {
      for (int a = 0; a < 3; a++) {
        double e = fabs(v[1 + a] - v[7 + a]) * R2D;
        o->max_err_after = fmax(o->max_err_after, e);
        if (t >= t_fault + 3.0) {
          o->max_err_late = fmax(o->max_err_late, e);
        }
      }
    }
  }
}

/** Documented outcome of one fault scenario. */
struct fault_case {
  const char *file;     ///< conf/sitl/<file>
  double t_fault;       ///< fault onset, s
  double bound_after;   ///< max attitude error after the onset, deg
  double bound_late;    ///< max attitude error 3 s after the onset, deg
  double bound_phi;     ///< max roll over the run, deg (overshoot of the 10 deg step)
  long bad_core;        ///< expected bad_input_ticks for the sliding-mode laws and indi
  long bad_pid;         ///< expected bad_input_ticks for pid
  unsigned missed;      ///< expected missed_ticks
};

/*
 * Bounds: the measured worst case over the five laws of the first study (docs/ROBUSTNESS.md,
 * "Faults") with a margin of about 50 %. For the step-at-fault cases
 * (stale, missed, and lag and delay, whose step comes at 3 s) the error
 * after the onset includes the 10 deg step itself, so they are judged by
 * the overshoot (max roll) and the late error.
 */
static const struct fault_case CASES[] = {
  { "fault_rotor.ini", 3.0, 20.0, 18.0, 10.5, 0, 0, 0 },
  { "fault_gyro_step.ini", 3.0, 5.0, 5.0, 10.5, 0, 0, 0 },
  { "fault_stale.ini", 3.0, 10.01, 3.5, 25.0, 0, 0, 0 },
  { "fault_missed.ini", 3.0, 10.01, 3.5, 11.0, 0, 0, 50 },
  { "fault_spike.ini", 3.0, 1.0, 0.5, 10.5, 10, 0, 0 },
  { "fault_nan.ini", 3.0, 3.5, 0.5, 10.5, 20, 20, 0 },
  /* issue 23 (measured worst over the nine laws: lag 10.0 / 0.77, delay
   * 10.0 / 0.40, vib 0.33 / 0.10 deg) */
  { "fault_lag.ini", 3.0, 10.01, 1.2, 11.0, 0, 0, 0 },
  { "fault_delay.ini", 3.0, 10.01, 0.6, 11.0, 0, 0, 0 },
  { "fault_vib.ini", 3.0, 0.5, 0.15, 10.5, 0, 0, 0 },
};
#define NCASES (sizeof CASES / sizeof CASES[0])

#define NREG ((int)sitl_controller_count())

START_TEST(test_fault_outcome)
{
  const struct fault_case *fc = &CASES[_i / NREG];
  const char *law = sitl_controller_at((size_t)(_i % NREG))->name;
  char path[1024], err[512], set[64];
  snprintf(path, sizeof path, "%s/%s", SITL_CONF_DIR, fc->file);
  static struct sitl_scenario sc;
  sitl_scenario_defaults(&sc);
  ck_assert_msg(sitl_scenario_load_file(&sc, path, err, sizeof err) == 0, "%s", err);
  snprintf(set, sizeof set, "run.law=%s", law);
  ck_assert_msg(sitl_scenario_set(&sc, set, err, sizeof err) == 0, "%s", err);
  FILE *log = tmpfile();
  ck_assert_ptr_nonnull(log);
  struct sitl_metrics m;
  int rc = sitl_run_ex(&sc, log, &m, err, sizeof err);
  ck_assert_msg(rc == SITL_RUN_OK, "%s %s: exit %d (%s %s)", fc->file, law, rc, err, m.reason);
  struct fault_obs o;
  observe(log, fc->t_fault, &o);
  fclose(log);
  ck_assert_int_eq(o.rows, 4000); /* 8 s at 500 Hz */
  ck_assert_msg(o.nonfinite == 0, "%s %s: %ld non-finite values, first %s", fc->file, law, o.nonfinite,
                o.first_bad);
  for (int a = 0; a < 3; a++) {
    ck_assert(isfinite(m.axis[a].rms_err_deg));
  }
  ck_assert(isfinite(m.control_effort) && isfinite(m.chattering));
  ck_assert_msg(o.max_err_after <= fc->bound_after, "%s %s: error after the fault %.3f > %.3f deg", fc->file,
                law, o.max_err_after, fc->bound_after);
  ck_assert_msg(o.max_err_late <= fc->bound_late, "%s %s: late error %.3f > %.3f deg", fc->file, law,
                o.max_err_late, fc->bound_late);
  ck_assert_msg(o.max_phi <= fc->bound_phi, "%s %s: max roll %.3f > %.3f deg", fc->file, law, o.max_phi,
                fc->bound_phi);
  /* the figures of the docs/ROBUSTNESS.md fault table (ctest -V prints them) */
  const int step_case = strstr(fc->file, "stale") != NULL || strstr(fc->file, "missed") != NULL ||
                        strstr(fc->file, "lag") != NULL || strstr(fc->file, "delay") != NULL;
  printf("fault %-20s %-12s %s %.2f / late %.2f / bad input %u\n", fc->file, law,
         step_case ? "max roll" : "error after", step_case ? o.max_phi : o.max_err_after, o.max_err_late,
         (unsigned)m.bad_input_ticks);
  const long bad_expected = (strcmp(law, "pid") == 0) ? fc->bad_pid : fc->bad_core;
  ck_assert_msg((long)m.bad_input_ticks == bad_expected, "%s %s: bad_input_ticks %u, expected %ld", fc->file,
                law, (unsigned)m.bad_input_ticks, bad_expected);
  ck_assert_uint_eq(m.missed_ticks, fc->missed);
}
END_TEST

/*
 * The Monte Carlo finding of docs/ROBUSTNESS.md ("Why the sliding-mode laws
 * diverge"), pinned as a test: the paper's experiment without wind, plant
 * CoM offset c = 0.015 m while the controllers assume 0.03 m. With the
 * paper's mu = 6 the sliding-mode laws (SVNTSMC_FA too) lose the rig (the surplus
 * gravity compensation m g (c_nom - c) sin(phi) out-pushes their bounded
 * switching term); the PID (stiffer), INDI and the incremental laws
 * (they measure the torque) and the observer laws with the same mu = 6
 * (they estimate the surplus) hold it within 1 deg (intsmc: 3.5, its
 * surface's own pace); with mu = 30 every law completes.
 */
START_TEST(test_com_error)
{
  const char *law = LAWS[_i % NLAWS];
  const int mu30 = _i >= NLAWS;
  const int sliding = (_i % NLAWS) < NSLIDING;
  const int dob = !sliding && (_i % NLAWS) < NSLIDING + NDOB;
  char path[1024], err[512], set[64];
  snprintf(path, sizeof path, "%s/paper.ini", SITL_CONF_DIR);
  static struct sitl_scenario sc;
  sitl_scenario_defaults(&sc);
  ck_assert_msg(sitl_scenario_load_file(&sc, path, err, sizeof err) == 0, "%s", err);
  snprintf(set, sizeof set, "run.law=%s", law);
  const char *sets[] = { set, "plant.c=0.015", "ctrl.c=0.03", "wind.speed=0", mu30 ? "ctrl.mu=30" : "ctrl.mu=6" };
  for (size_t k = 0; k < sizeof sets / sizeof sets[0]; k++) {
    ck_assert_msg(sitl_scenario_set(&sc, sets[k], err, sizeof err) == 0, "%s", err);
  }
  struct sitl_metrics m;
  int rc = sitl_run_ex(&sc, NULL, &m, err, sizeof err);
  if (sliding && !mu30) {
    ck_assert_msg(rc == SITL_RUN_DIVERGED, "%s mu 6: expected to lose the rig, exit %d", law, rc);
  } else {
    ck_assert_msg(rc == SITL_RUN_OK, "%s mu %d: exit %d (%s)", law, mu30 ? 30 : 6, rc, m.reason);
    if (!sliding && (!dob || !mu30)) {
      /* svntsmc_dob: its surface starts flat (f0 = f_max) and reaches the
       * 10 deg step slowly, as svntsmc does with the right c (7.0 deg after
       * 1 s); the c error itself costs it nothing */
      /* intsmc: the paper's NTSMC surface reaches the step as slowly
       * (3.06 deg after 1 s with the right c, 2.34 with this error): the
       * increment measures the c error, which costs it nothing either */
      const double bound = (strcmp(law, "svntsmc_dob") == 0) ? 7.5 : (strcmp(law, "intsmc") == 0) ? 3.5 : 1.0;
      ck_assert_msg(m.axis[0].max_err_after_1s_deg < bound, "%s: max roll error %.3f deg", law,
                    m.axis[0].max_err_after_1s_deg);
    }
  }
}
END_TEST

/** One run of paper.ini with the given keys; the metrics. */
static void fly(const char *const *sets, size_t n, struct sitl_metrics *m)
{
  char path[1024], err[512];
  snprintf(path, sizeof path, "%s/paper.ini", SITL_CONF_DIR);
  static struct sitl_scenario sc;
  sitl_scenario_defaults(&sc);
  ck_assert_msg(sitl_scenario_load_file(&sc, path, err, sizeof err) == 0, "%s", err);
  for (size_t k = 0; k < n; k++) {
    ck_assert_msg(sitl_scenario_set(&sc, sets[k], err, sizeof err) == 0, "%s: %s", sets[k], err);
  }
  const int rc = sitl_run_ex(&sc, NULL, m, err, sizeof err);
  ck_assert_msg(rc == SITL_RUN_OK, "%s: exit %d (%s %s)", sets[0], rc, err, m->reason);
}

/*
 * CONTROL_SPEC 4.7.6, "the actuator model is wrong": the paper's experiment
 * with rotors 2x slower than both controllers' model (plant.motor_tau 0.04 s,
 * act_tau 0.02 s). ismc with the hand gains of conf/sitl/tuned.ini against
 * INDI with exactly ismc's linear part (tools/equivalent_gains.py: kp =
 * lambda mu / Phi, kd = lambda + mu / Phi): with the model right both fly
 * the same tail error (1 %), with the rotors slow the bounded switching term
 * keeps ismc's roll error after 1 s at 0.37x INDI's (measured 0.053 vs 0.145
 * deg; bound 0.6x), and both stay under 0.1 / 0.2 deg.
 */
START_TEST(test_slow_rotors)
{
  const double tau = (_i == 0) ? 0.02 : 0.04;
  char mt[48];
  snprintf(mt, sizeof mt, "plant.motor_tau=%g", tau);
  const char *ismc[] = { "run.law=ismc", mt, "ctrl.incr_act_tau=0.02", "ctrl.phi_bl=1", "ctrl.lambda_phi=11",
                         "ctrl.mu_phi=22", "ctrl.lambda_theta=6.6", "ctrl.mu_theta=30.8", "ctrl.lambda_psi=4.3",
                         "ctrl.mu_psi=18", "ctrl.incr_wn=50" };
  /* the equivalent gains, by hand: kp = lambda mu / Phi, kd = lambda + mu / Phi */
  const char *indi[] = { "run.law=indi", mt, "indi.act_tau=0.02", "indi.kp_phi=242", "indi.kd_phi=33",
                         "indi.kp_theta=203.28", "indi.kd_theta=37.4", "indi.kp_psi=77.4", "indi.kd_psi=22.3",
                         "indi.filt_hz=7.957747155", "indi.filt_zeta=0.70710678" };
  struct sitl_metrics a, b;
  fly(ismc, sizeof ismc / sizeof ismc[0], &a);
  fly(indi, sizeof indi / sizeof indi[0], &b);
  const double ea = a.axis[0].max_err_after_1s_deg, eb = b.axis[0].max_err_after_1s_deg;
  printf("slow rotors: motor_tau %.2f s: ismc %.4f deg, indi (equivalent gains) %.4f deg, ratio %.2f\n", tau, ea,
         eb, ea / eb);
  if (_i == 0) {
    CK_CLOSE(ea, eb, 0.01 * eb);
    ck_assert(eb < 0.1);
  } else {
    ck_assert_msg(ea <= 0.6 * eb, "ismc %.4f deg not <= 0.6 x INDI's %.4f", ea, eb);
    ck_assert(eb < 0.2 && ea < 0.1);
  }
}
END_TEST

int main(void)
{
  Suite *s = suite_create("faults");
  TCase *tc = tcase_create("faults");
  tcase_set_timeout(tc, 120);
  tcase_add_loop_test(tc, test_fault_outcome, 0, (int)NCASES * NREG);
  tcase_add_loop_test(tc, test_com_error, 0, 2 * NLAWS);
  tcase_add_loop_test(tc, test_slow_rotors, 0, 2);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
