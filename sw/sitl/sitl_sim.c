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
 * @file sitl/sitl_sim.c
 * @brief The closed loop of one SITL run: sensors -> controller (the
 *        airborne core, unchanged) -> mixer -> plant, at 500 Hz, with the
 *        row semantics of SITL_INTERFACE.md, plus the run's metrics.
 *
 * Per tick n (t = n dt), in this order:
 *  1. the true state at t is read and checked for divergence;
 *  2. the sensors sample it (noise, bias, delay, faults: physics);
 *  3. unless the tick is missed (fault.missed_*), the controller runs on
 *     the measurement with Omr estimate = the mixer's Omr of tick n-1 (0 at
 *     tick 0), and the mixer turns its torques into rotor thrusts; a missed
 *     tick holds the previous command (controller and mixer outputs);
 *  4. the plant integrates [t, t + dt) with the thrusts held (zero-order
 *     hold, run.substeps RK4 steps); in the ideal case the torques reaching
 *     it are exactly the controller's u2..u4 (physics' torque override);
 *  5. row n of the log = the true state at t and the command of step 3.
 */

#include "sitl_sim.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "sitl_controller.h"
#include "sitl_law_sets.h"
#include "sitl_physics.h"
#include "smc_mixer.h"

#define SITL_PI 3.14159265358979323846
#define D2R (SITL_PI / 180.0)
#define R2D (180.0 / SITL_PI)

/** Divergence limits (SITL_INTERFACE.md): |phi|, |theta| <= 90 deg, rates <= 50 rad/s. */
#define SITL_DIV_ANGLE (SITL_PI / 2.0)
#define SITL_DIV_RATE 50.0

const char sitl_log_header_base[] =
  "t,phi,theta,psi,phidot,thetadot,psidot,phi_d,theta_d,psi_d,u1,u2,u3,u4,T1,T2,T3,T4,"
  "sigma1,sigma2,sigma3,f1,f2,f3";

/** Columns after the fixed 24 (documented in docs/SITL.md). */
static const char log_header_extra[] =
  "p,q,r,status,bad_input_count,mix_flags,missed,omr_est,omr,"
  "meas_phi,meas_theta,meas_psi,meas_p,meas_q,meas_r,meas_flags,"
  "wind_n,wind_e,wind_d,taud_x,taud_y,taud_z,Tact1,Tact2,Tact3,Tact4";

/* %.9g with one spelling of NaN (glibc prints "-nan" for negative NaNs). */
static void put_num(FILE *fp, double v)
{
  if (isnan(v)) {
    fputs(",nan", fp);
  } else {
    fprintf(fp, ",%.9g", v);
  }
}

static double wrap_pi(double a)
{
  if (!isfinite(a)) {
    return a;
  }
  a = fmod(a + SITL_PI, 2.0 * SITL_PI);
  if (a <= 0.0) {
    a += 2.0 * SITL_PI;
  }
  return a - SITL_PI;
}

/* Why the true state counts as diverged (which quantity, its value), or NULL. */
static const char *diverged_why(const struct sitl_truth *tr, char *buf, size_t len)
{
  static const char *const pqr[3] = {"p", "q", "r"}, *const eul[3] = {"phidot", "thetadot", "psidot"};
  for (int i = 0; i < 3; i++) {
    if (!isfinite(tr->eul[i]) || !isfinite(tr->eul_rates[i]) || !isfinite(tr->pqr[i])) {
      return "non-finite state";
    }
  }
  if (fabs(tr->eul[0]) > SITL_DIV_ANGLE) {
    return "|phi| > 90 deg";
  }
  if (fabs(tr->eul[1]) > SITL_DIV_ANGLE) {
    return "|theta| > 90 deg";
  }
  for (int i = 0; i < 3; i++) {
    bool body = fabs(tr->pqr[i]) > SITL_DIV_RATE;
    if (body || fabs(tr->eul_rates[i]) > SITL_DIV_RATE) {
      snprintf(buf, len, "%s = %.4g rad/s (limit |rate| <= %g)", body ? pqr[i] : eul[i],
               body ? tr->pqr[i] : tr->eul_rates[i], SITL_DIV_RATE);
      return buf;
    }
  }
  return NULL;
}

/** Running sums of the metrics. */
struct acc {
  double sum_e2[3];
  double dist_sum[3];
  double dist_max[3];
  double max_e_1s[3];
  bool has_1s;
  double last_out[3]; ///< last tick time out of the 2 % band (NAN = none)
  double over[3];     ///< max signed excursion beyond the step, rad
  bool out_at_end[3];
  double effort;
  double tv;
  float u_prev[3];
  double sat_ticks;
  uint32_t bad_events;
  bool bad_prev;
  uint64_t n;
};

static bool is_step(const struct sitl_ref *r)
{
  return r->kind == SITL_REF_STEP && r->amp_deg != 0.0;
}

static void write_header(FILE *log)
{
  fputs(sitl_log_header_base, log);
  fputc(',', log);
  fputs(log_header_extra, log);
  fputc('\n', log);
}

static void cfg_error(char *err, size_t errlen, const char *msg)
{
  if (err != NULL && errlen > 0) {
    snprintf(err, errlen, "%s", msg);
  }
}

int sitl_run(const struct sitl_scenario *sc, FILE *log, struct sitl_metrics *out)
{
  return sitl_run_ex(sc, log, out, NULL, 0);
}

int sitl_run_ex(const struct sitl_scenario *sc_in, FILE *log, struct sitl_metrics *out,
                char *err, size_t errlen)
{
  struct sitl_scenario sc = *sc_in;
  const struct sitl_controller_ops *ops;
  struct sitl_physics_config pc;
  struct sitl_physics *w = NULL;
  struct smc_mixer_config mcfg;
  struct smc_mixer_output mix;
  struct sitl_ctrl_out co;
  struct acc a;
  struct sitl_metrics m;
  char msg[400];
  void *ctrl = NULL;
  double eul0[3], rates0[3];
  long long n_ticks, n_missed0 = -1;
  float omr_est = 0.0f;
  float thrust;
  enum smc_err me;
  int rc = SITL_RUN_OK;
  const char *why = NULL;
  char why_buf[64];
  long long n;

  memset(&m, 0, sizeof m);
  memset(&a, 0, sizeof a);
  memset(&co, 0, sizeof co);
  memset(&mix, 0, sizeof mix);

  /* This law's [law.NAME] keys (sitl_law_sets.h) win over the shared ones. */
  if (sitl_law_sets_apply(&sc, msg, sizeof msg) != 0) {
    cfg_error(err, errlen, msg);
    return SITL_RUN_CONFIG;
  }
  sitl_scenario_resolve(&sc);
  if (sitl_scenario_check(&sc, msg, sizeof msg) != 0) {
    cfg_error(err, errlen, msg);
    return SITL_RUN_CONFIG;
  }
  ops = sitl_controller_find(sc.run.law);
  sitl_scenario_mixer_config(&sc, &mcfg);
  me = smc_mixer_config_validate(&mcfg);
  if (me != SMC_OK) {
    snprintf(msg, sizeof msg, "ctrl.T_min/ctrl.T_max/ctrl.thrust: mixer refused: %s", smc_err_str(me));
    cfg_error(err, errlen, msg);
    return SITL_RUN_CONFIG;
  }
  thrust = (float)sc.ctrl.thrust;

  sitl_physics_config_default(&pc);
  pc.plant = sc.plant;
  pc.wind = sc.wind;
  pc.aero = sc.aero;
  pc.sensors = sc.sensors;
  pc.faults = sc.fault;
  pc.seed = sc.run.seed;
  pc.dt = SITL_DT;
  pc.substeps = sc.run.substeps;
  if (sitl_physics_config_validate(&pc, msg, sizeof msg) != 0) {
    cfg_error(err, errlen, msg);
    return SITL_RUN_CONFIG;
  }

  ctrl = ops->create(&sc, msg, sizeof msg);
  if (ctrl == NULL) {
    cfg_error(err, errlen, msg);
    return SITL_RUN_CONFIG;
  }
  w = calloc(1, sizeof *w);
  if (w == NULL) {
    ops->destroy(ctrl);
    cfg_error(err, errlen, "out of memory");
    return SITL_RUN_CONFIG;
  }
  eul0[0] = sc.init.phi * D2R;
  eul0[1] = sc.init.theta * D2R;
  eul0[2] = sc.init.psi * D2R;
  rates0[0] = sc.init.phidot * D2R;
  rates0[1] = sc.init.thetadot * D2R;
  rates0[2] = sc.init.psidot * D2R;
  if (sitl_physics_init(w, &pc, eul0, rates0, msg, sizeof msg) != 0) {
    ops->destroy(ctrl);
    free(w);
    cfg_error(err, errlen, msg);
    return SITL_RUN_CONFIG;
  }

  n_ticks = llround(sc.run.duration / SITL_DT);
  if (sc.loop_fault.missed_ticks > 0) {
    n_missed0 = sitl_time_to_tick(sc.loop_fault.missed_t, SITL_DT);
  }
  for (int i = 0; i < 3; i++) {
    a.last_out[i] = NAN;
    a.over[i] = 0.0;
  }
  if (log != NULL) {
    write_header(log);
  }
  ops->enter(ctrl);

  for (n = 0; n < n_ticks; n++) {
    struct sitl_truth tr;
    struct sitl_measurement meas;
    struct smc_input in;
    double xd[3], xdd[3], xddd[3];
    double T_cmd[SITL_ROTORS], u_plant[3];
    double t = (double)n * SITL_DT;
    bool missed = (n_missed0 >= 0 && n >= n_missed0 && n < n_missed0 + (long long)sc.loop_fault.missed_ticks);
    float omr_in = omr_est;
    int prc;

    sitl_physics_truth(w, &tr);
    why = diverged_why(&tr, why_buf, sizeof why_buf);
    if (why != NULL) {
      rc = SITL_RUN_DIVERGED;
      break;
    }
    sitl_physics_measure(w, &meas);
    for (int i = 0; i < 3; i++) {
      sitl_ref_eval(&sc.ref[i], t, &xd[i], &xdd[i], &xddd[i]);
    }
    if (!missed) {
      for (int i = 0; i < 3; i++) {
        in.att[i] = (float)meas.eul[i];
        in.rates[i] = (float)meas.pqr[i];
        in.sp[i] = (float)xd[i];
        in.sp_dot[i] = (float)xdd[i];
        in.sp_ddot[i] = (float)xddd[i];
      }
      in.omr = omr_in;
      ops->step(ctrl, &in, &co);
      smc_mixer_run(&mcfg, thrust, co.u, co.safe != 0, &mix);
      if (ops->feedback != NULL) {
        ops->feedback(ctrl, &mix.u[1]); /* realised u2..u4 (anti-windup of the observer laws) */
      }
    } else {
      m.missed_ticks++;
    }
    if (n == 0) {
      /* The rig's rotors are spinning at the first command when the run
       * starts, not at rest (a lagged rotor from rest would be a start-up
       * transient of the rig, not of the controller). Row 0 then shows
       * those rotors and the disturbance torque that goes with them. */
      double T0[SITL_ROTORS];
      for (int r = 0; r < SITL_ROTORS; r++) {
        T0[r] = mix.T[r];
      }
      sitl_physics_set_rotors(w, T0);
      sitl_physics_truth(w, &tr);
    }
    for (int r = 0; r < SITL_ROTORS; r++) {
      T_cmd[r] = (double)mix.T[r];
    }
    /* Torques for the ideal case: exactly the controller's, unless the mixer
     * had to give some up (then what the rotors really give). */
    for (int i = 0; i < 3; i++) {
      bool reduced = (mix.flags & (SMC_MIX_YAW_REDUCED | SMC_MIX_RP_REDUCED | SMC_MIX_SAFE |
                                   SMC_MIX_BAD_INPUT)) != 0;
      u_plant[i] = reduced ? (double)mix.u[i + 1] : (double)co.u[i];
    }

    /* Metrics of this row. */
    {
      bool sat = (mix.flags & (SMC_MIX_COLLECTIVE_MOVED | SMC_MIX_YAW_REDUCED | SMC_MIX_RP_REDUCED)) != 0;
      bool bad = (co.status & (SMC_STATUS_BAD_STATE | SMC_STATUS_BAD_SETPOINT | SMC_STATUS_NUMERIC)) != 0;
      for (int r = 0; r < SITL_ROTORS; r++) {
        double Tr = mix.T[r];
        if (isfinite(mcfg.T_max) && Tr >= (double)mcfg.T_max * (1.0 - 1e-6)) {
          sat = true;
        }
        if (mcfg.mode == SMC_MIXER_FLIGHT && Tr <= (double)mcfg.T_min * (1.0 + 1e-6)) {
          sat = true;
        }
        if (Tr > sc.plant.T_max) {
          sat = true; /* the plant clips what the mixer asked */
        }
      }
      if (sat) {
        a.sat_ticks += 1.0;
      }
      if (bad && !a.bad_prev && !missed) {
        a.bad_events++;
      }
      if (!missed) {
        a.bad_prev = bad;
      }
      for (int i = 0; i < 3; i++) {
        double e = tr.eul[i] - xd[i];
        double u = co.u[i];
        if (i == 2) {
          e = wrap_pi(e);
        }
        a.sum_e2[i] += e * e;
        a.dist_sum[i] += tr.tau_d[i];
        if (fabs(tr.tau_d[i]) > a.dist_max[i]) {
          a.dist_max[i] = fabs(tr.tau_d[i]);
        }
        if (t >= 1.0 - 1e-9) {
          if (fabs(e) > a.max_e_1s[i]) {
            a.max_e_1s[i] = fabs(e);
          }
          a.has_1s = true;
        }
        if (is_step(&sc.ref[i]) && t >= sc.ref[i].param - 1e-12) {
          double A = fabs(sc.ref[i].amp_deg) * D2R;
          double s = (sc.ref[i].amp_deg > 0.0) ? 1.0 : -1.0;
          a.out_at_end[i] = fabs(e) > 0.02 * A;
          if (a.out_at_end[i]) {
            a.last_out[i] = t;
          }
          if (s * e > a.over[i]) {
            a.over[i] = s * e;
          }
        }
        a.effort += u * u * SITL_DT;
        if (n > 0) {
          a.tv += fabs((double)co.u[i] - (double)a.u_prev[i]);
        }
        a.u_prev[i] = co.u[i];
      }
      a.n++;
    }

    prc = sitl_physics_step(w, T_cmd, u_plant);

    if (log != NULL) {
      fprintf(log, "%.9g", t);
      for (int i = 0; i < 3; i++) {
        put_num(log, tr.eul[i]);
      }
      for (int i = 0; i < 3; i++) {
        put_num(log, tr.eul_rates[i]);
      }
      for (int i = 0; i < 3; i++) {
        put_num(log, xd[i]);
      }
      put_num(log, mix.u[0]);
      for (int i = 0; i < 3; i++) {
        put_num(log, co.u[i]);
      }
      for (int r = 0; r < SITL_ROTORS; r++) {
        put_num(log, mix.T[r]);
      }
      for (int i = 0; i < 3; i++) {
        put_num(log, co.sigma[i]);
      }
      for (int i = 0; i < 3; i++) {
        put_num(log, co.f[i]);
      }
      for (int i = 0; i < 3; i++) {
        put_num(log, tr.pqr[i]);
      }
      fprintf(log, ",%u,%u,%u,%d", (unsigned)co.status, (unsigned)co.bad_input_count, (unsigned)mix.flags,
              missed ? 1 : 0);
      put_num(log, omr_in);
      put_num(log, tr.Omr);
      for (int i = 0; i < 3; i++) {
        put_num(log, meas.eul[i]);
      }
      for (int i = 0; i < 3; i++) {
        put_num(log, meas.pqr[i]);
      }
      fprintf(log, ",%u", meas.flags);
      for (int i = 0; i < 3; i++) {
        put_num(log, tr.v_air_ned[i]);
      }
      for (int i = 0; i < 3; i++) {
        put_num(log, tr.tau_d[i]);
      }
      for (int r = 0; r < SITL_ROTORS; r++) {
        put_num(log, tr.T[r]);
      }
      fputc('\n', log);
    }
    omr_est = mix.omr;
    if (prc != 0) {
      why = "non-finite state";
      rc = SITL_RUN_DIVERGED;
      n++;
      break;
    }
  }
  if (rc == SITL_RUN_OK) {
    struct sitl_truth tr;
    sitl_physics_truth(w, &tr);
    why = diverged_why(&tr, why_buf, sizeof why_buf);
    if (why != NULL) {
      rc = SITL_RUN_DIVERGED;
    }
  }
  if (log != NULL) {
    fflush(log);
  }

  /* Metrics. */
  for (int i = 0; i < 3; i++) {
    struct sitl_axis_metrics *x = &m.axis[i];
    x->rms_err_deg = (a.n > 0) ? sqrt(a.sum_e2[i] / (double)a.n) * R2D : (double)NAN;
    x->max_err_after_1s_deg = a.has_1s ? a.max_e_1s[i] * R2D : (double)NAN;
    x->dist_mean_Nm = (a.n > 0) ? a.dist_sum[i] / (double)a.n : 0.0;
    x->dist_max_abs_Nm = a.dist_max[i];
    if (is_step(&sc.ref[i]) && a.n > 0 && (double)(a.n - 1) * SITL_DT >= sc.ref[i].param - 1e-12) {
      double A = fabs(sc.ref[i].amp_deg);
      x->step_deg = A;
      if (a.out_at_end[i] || rc != SITL_RUN_OK) {
        x->settling_time_s = NAN; /* never settled within the run */
      } else if (isnan(a.last_out[i])) {
        x->settling_time_s = 0.0;
      } else {
        x->settling_time_s = a.last_out[i] + SITL_DT - sc.ref[i].param;
      }
      x->overshoot_pct = a.over[i] * R2D / A * 100.0;
    } else {
      x->step_deg = NAN;
      x->settling_time_s = NAN;
      x->overshoot_pct = NAN;
    }
  }
  m.control_effort = a.effort;
  m.t_end = (double)a.n * SITL_DT;
  m.chattering = (m.t_end > 0.0) ? a.tv / m.t_end : 0.0;
  m.saturation_time_s = a.sat_ticks * SITL_DT;
  m.bad_input_events = a.bad_events;
  m.bad_input_ticks = co.bad_input_count;
  m.diverged = (rc == SITL_RUN_DIVERGED);
  m.duration = sc.run.duration;
  m.ticks = a.n;
  m.seed = sc.run.seed;
  snprintf(m.law, sizeof m.law, "%s", sc.run.law);
  snprintf(m.plant, sizeof m.plant, "%s", sc.plant.model == SITL_PLANT_FULL ? "full" : "paper");
  if (why != NULL) {
    snprintf(m.reason, sizeof m.reason, "%s at t = %.3f s", why, (double)n * SITL_DT);
  }
  if (out != NULL) {
    *out = m;
  }
  ops->destroy(ctrl);
  free(w);
  return rc;
}

static void json_num(FILE *fp, const char *key, double v, bool comma)
{
  if (isfinite(v)) {
    fprintf(fp, "\"%s\": %.9g%s", key, v, comma ? ", " : "");
  } else {
    fprintf(fp, "\"%s\": null%s", key, comma ? ", " : "");
  }
}

void sitl_metrics_write_json(const struct sitl_metrics *m, FILE *fp)
{
  static const char *const axis[3] = {"phi", "theta", "psi"};
  fprintf(fp, "{\n  \"law\": \"%s\",\n  \"plant\": \"%s\",\n  \"seed\": %llu,\n", m->law, m->plant,
          (unsigned long long)m->seed);
  fprintf(fp, "  \"duration_s\": %.9g,\n  \"t_end_s\": %.9g,\n  \"ticks\": %llu,\n", m->duration, m->t_end,
          (unsigned long long)m->ticks);
  fprintf(fp, "  \"diverged\": %s,\n", m->diverged ? "true" : "false");
  if (m->reason[0] != '\0') {
    fprintf(fp, "  \"diverged_reason\": \"%s\",\n", m->reason);
  } else {
    fprintf(fp, "  \"diverged_reason\": null,\n");
  }
  for (int i = 0; i < 3; i++) {
    const struct sitl_axis_metrics *x = &m->axis[i];
    fprintf(fp, "  \"%s\": {", axis[i]);
    json_num(fp, "rms_err_deg", x->rms_err_deg, true);
    json_num(fp, "max_err_after_1s_deg", x->max_err_after_1s_deg, true);
    json_num(fp, "step_deg", x->step_deg, true);
    json_num(fp, "settling_time_s", x->settling_time_s, true);
    json_num(fp, "overshoot_pct", x->overshoot_pct, true);
    json_num(fp, "dist_mean_Nm", x->dist_mean_Nm, true);
    json_num(fp, "dist_max_abs_Nm", x->dist_max_abs_Nm, false);
    fprintf(fp, "},\n");
  }
  fprintf(fp, "  ");
  json_num(fp, "control_effort", m->control_effort, false);
  fprintf(fp, ",\n  ");
  json_num(fp, "chattering_index", m->chattering, false);
  fprintf(fp, ",\n  ");
  json_num(fp, "saturation_time_s", m->saturation_time_s, false);
  fprintf(fp, ",\n  \"bad_input_events\": %u,\n  \"bad_input_ticks\": %u,\n  \"missed_ticks\": %u\n}\n",
          (unsigned)m->bad_input_events, (unsigned)m->bad_input_ticks, (unsigned)m->missed_ticks);
}
