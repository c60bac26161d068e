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
 *        row semantics of docs/spec/SITL_INTERFACE.md, plus the run's metrics.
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
#include "smc_units.h"

/** Divergence limits (docs/spec/SITL_INTERFACE.md): |phi|, |theta| <= 90 deg, rates <= 50 rad/s. */
#define SITL_DIV_ANGLE (SMC_PI_D / 2.0)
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

/** One run being flown: its configuration, controller, world and state. */
struct run {
  struct sitl_scenario sc;           ///< resolved copy of the scenario
  const struct sitl_controller_ops *ops;
  void *ctrl;
  struct sitl_physics *w;
  struct smc_mixer_config mcfg;
  float thrust;
  long long n_missed0;               ///< first missed tick, -1 = none
  struct smc_mixer_output mix;       ///< held across ticks (missed ticks)
  struct sitl_ctrl_out co;           ///< held across ticks (missed ticks)
  float omr_est;                     ///< mixer Omr of the previous tick
  struct acc a;
  uint32_t missed_ticks;
  char why_buf[96];                  ///< divergence reason with its value
};

/** What one tick computed (the log row and the metrics read it). */
struct tick {
  double t;
  bool missed;
  float omr_in;
  struct sitl_truth tr;
  struct sitl_measurement meas;
  double xd[3], xdd[3], xddd[3];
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

static int cfg_error(char *err, size_t errlen, const char *msg)
{
  if (err != NULL && errlen > 0) {
    snprintf(err, errlen, "%s", msg);
  }
  return SITL_RUN_CONFIG;
}

static void run_free(struct run *r)
{
  if (r->ctrl != NULL) {
    r->ops->destroy(r->ctrl);
  }
  free(r->w);
  r->ctrl = NULL;
  r->w = NULL;
}

/* The physics configuration of the scenario (validated by the caller). */
static void physics_config(const struct sitl_scenario *sc, struct sitl_physics_config *pc)
{
  sitl_physics_config_default(pc);
  pc->plant = sc->plant;
  pc->wind = sc->wind;
  pc->aero = sc->aero;
  pc->sensors = sc->sensors;
  pc->faults = sc->fault;
  pc->seed = sc->run.seed;
  pc->dt = SITL_DT;
  pc->substeps = sc->run.substeps;
}

/**
 * Everything before the first tick: resolve and check the scenario,
 * validate the mixer and the physics, create the controller, initialise
 * the world. @return SITL_RUN_OK or SITL_RUN_CONFIG (err filled, r freed).
 */
static int run_setup(struct run *r, const struct sitl_scenario *sc_in, char *err, size_t errlen)
{
  struct sitl_physics_config pc;
  char msg[400];
  memset(r, 0, sizeof *r);
  r->sc = *sc_in;
  /* This law's [law.NAME] keys (sitl_law_sets.h) win over the shared ones. */
  if (sitl_law_sets_apply(&r->sc, NULL, msg, sizeof msg) != 0) {
    return cfg_error(err, errlen, msg);
  }
  sitl_scenario_resolve(&r->sc);
  if (sitl_scenario_check(&r->sc, msg, sizeof msg) != 0) {
    return cfg_error(err, errlen, msg);
  }
  r->ops = sitl_controller_find(r->sc.run.law)->ops; /* run.law checked above */
  sitl_scenario_mixer_config(&r->sc, &r->mcfg);
  const enum smc_err me = smc_mixer_config_validate(&r->mcfg);
  if (me != SMC_OK) {
    snprintf(msg, sizeof msg, "ctrl.T_min/ctrl.T_max/ctrl.thrust: mixer refused: %s", smc_err_str(me));
    return cfg_error(err, errlen, msg);
  }
  r->thrust = (float)r->sc.ctrl.thrust;
  physics_config(&r->sc, &pc);
  if (sitl_physics_config_validate(&pc, msg, sizeof msg) != 0) {
    return cfg_error(err, errlen, msg);
  }
  r->ctrl = r->ops->create(&r->sc, msg, sizeof msg);
  if (r->ctrl == NULL) {
    return cfg_error(err, errlen, msg);
  }
  r->w = calloc(1, sizeof *r->w);
  if (r->w == NULL) {
    run_free(r);
    return cfg_error(err, errlen, "out of memory");
  }
  const struct sitl_init_config *in = &r->sc.init;
  const double eul0[3] = { in->phi * SMC_DEG2RAD_D, in->theta * SMC_DEG2RAD_D, in->psi * SMC_DEG2RAD_D };
  const double rates0[3] = { in->phidot * SMC_DEG2RAD_D, in->thetadot * SMC_DEG2RAD_D, in->psidot * SMC_DEG2RAD_D };
  if (sitl_physics_init(r->w, &pc, eul0, rates0, msg, sizeof msg) != 0) {
    run_free(r);
    return cfg_error(err, errlen, msg);
  }
  r->n_missed0 = (r->sc.loop_fault.missed_ticks > 0) ? sitl_time_to_tick(r->sc.loop_fault.missed_t, SITL_DT) : -1;
  for (int i = 0; i < 3; i++) {
    r->a.last_out[i] = NAN;
    r->a.over[i] = 0.0;
  }
  return SITL_RUN_OK;
}

int sitl_run_check(const struct sitl_scenario *sc, char *err, size_t errlen)
{
  struct run *r = malloc(sizeof *r);
  if (r == NULL) {
    return cfg_error(err, errlen, "out of memory");
  }
  const int rc = run_setup(r, sc, err, errlen);
  run_free(r);
  free(r);
  return rc;
}

/* Steps 2-3 of a tick: sensors, setpoints, controller and mixer (or the
 * held command of a missed tick); at tick 0 the rotors start at the first
 * command. */
static void tick_control(struct run *r, long long n, struct tick *k)
{
  k->t = (double)n * SITL_DT;
  k->missed = (r->n_missed0 >= 0 && n >= r->n_missed0 &&
               n < r->n_missed0 + (long long)r->sc.loop_fault.missed_ticks);
  k->omr_in = r->omr_est;
  sitl_physics_measure(r->w, &k->meas);
  for (int i = 0; i < 3; i++) {
    sitl_ref_eval(&r->sc.ref[i], k->t, &k->xd[i], &k->xdd[i], &k->xddd[i]);
  }
  if (!k->missed) {
    struct smc_input in;
    for (int i = 0; i < 3; i++) {
      in.att[i] = (float)k->meas.eul[i];
      in.rates[i] = (float)k->meas.pqr[i];
      in.sp[i] = (float)k->xd[i];
      in.sp_dot[i] = (float)k->xdd[i];
      in.sp_ddot[i] = (float)k->xddd[i];
    }
    in.omr = k->omr_in;
    r->ops->step(r->ctrl, &in, &r->co);
    smc_mixer_run(&r->mcfg, r->thrust, r->co.u, r->co.safe != 0, &r->mix);
    if (r->ops->feedback != NULL) {
      r->ops->feedback(r->ctrl, &r->mix.u[1]); /* realised u2..u4 (observer laws, INDI actuator model) */
    }
  } else {
    r->missed_ticks++;
  }
  if (n == 0) {
    /* The rig's rotors are spinning at the first command when the run
     * starts, not at rest (a lagged rotor from rest would be a start-up
     * transient of the rig, not of the controller). Row 0 then shows
     * those rotors and the disturbance torque that goes with them. */
    double T0[SITL_ROTORS];
    for (int i = 0; i < SITL_ROTORS; i++) {
      T0[i] = r->mix.T[i];
    }
    sitl_physics_set_rotors(r->w, T0);
    sitl_physics_truth(r->w, &k->tr);
  }
}

/* Whether a rotor was limited at this tick (docs/SITL.md "saturation"). */
static bool tick_saturated(const struct run *r)
{
  const struct smc_mixer_output *mix = &r->mix;
  bool sat = (mix->flags & (SMC_MIX_COLLECTIVE_MOVED | SMC_MIX_YAW_REDUCED | SMC_MIX_RP_REDUCED)) != 0;
  for (int i = 0; i < SITL_ROTORS; i++) {
    const double Tr = mix->T[i];
    if (isfinite(r->mcfg.T_max) && Tr >= (double)r->mcfg.T_max * (1.0 - 1e-6)) {
      sat = true;
    }
    if (r->mcfg.mode == SMC_MIXER_FLIGHT && Tr <= (double)r->mcfg.T_min * (1.0 + 1e-6)) {
      sat = true;
    }
    if (Tr > r->sc.plant.T_max) {
      sat = true; /* the plant clips what the mixer asked */
    }
  }
  return sat;
}

/* Error metrics of one axis at this tick. */
static void tick_axis_metrics(struct run *r, const struct tick *k, int i, long long n)
{
  struct acc *a = &r->a;
  const struct sitl_ref *ref = &r->sc.ref[i];
  double e = k->tr.eul[i] - k->xd[i];
  const double u = r->co.u[i];
  if (i == 2) {
    e = smc_wrap_pi_d(e);
  }
  a->sum_e2[i] += e * e;
  a->dist_sum[i] += k->tr.tau_d[i];
  if (fabs(k->tr.tau_d[i]) > a->dist_max[i]) {
    a->dist_max[i] = fabs(k->tr.tau_d[i]);
  }
  if (k->t >= 1.0 - 1e-9) {
    if (fabs(e) > a->max_e_1s[i]) {
      a->max_e_1s[i] = fabs(e);
    }
    a->has_1s = true;
  }
  if (is_step(ref) && k->t >= ref->param - 1e-12) {
    const double A = fabs(ref->amp_deg) * SMC_DEG2RAD_D;
    const double s = (ref->amp_deg > 0.0) ? 1.0 : -1.0;
    a->out_at_end[i] = fabs(e) > 0.02 * A;
    if (a->out_at_end[i]) {
      a->last_out[i] = k->t;
    }
    if (s * e > a->over[i]) {
      a->over[i] = s * e;
    }
  }
  a->effort += u * u * SITL_DT;
  if (n > 0) {
    a->tv += fabs((double)r->co.u[i] - (double)a->u_prev[i]);
  }
  a->u_prev[i] = r->co.u[i];
}

/* The running metrics of this row. */
static void tick_metrics(struct run *r, const struct tick *k, long long n)
{
  struct acc *a = &r->a;
  const bool bad = (r->co.status & (SMC_STATUS_BAD_STATE | SMC_STATUS_BAD_SETPOINT | SMC_STATUS_NUMERIC)) != 0;
  if (tick_saturated(r)) {
    a->sat_ticks += 1.0;
  }
  if (bad && !a->bad_prev && !k->missed) {
    a->bad_events++;
  }
  if (!k->missed) {
    a->bad_prev = bad;
  }
  for (int i = 0; i < 3; i++) {
    tick_axis_metrics(r, k, i, n);
  }
  a->n++;
}

static void put_vec(FILE *log, const double *v, int n)
{
  for (int i = 0; i < n; i++) {
    put_num(log, v[i]);
  }
}

static void put_vecf(FILE *log, const float *v, int n)
{
  for (int i = 0; i < n; i++) {
    put_num(log, v[i]);
  }
}

/* Row n of the log (docs/spec/SITL_INTERFACE.md columns, then docs/SITL.md's). */
static void tick_log(FILE *log, const struct run *r, const struct tick *k)
{
  const struct sitl_truth *tr = &k->tr;
  fprintf(log, "%.9g", k->t);
  put_vec(log, tr->eul, 3);
  put_vec(log, tr->eul_rates, 3);
  put_vec(log, k->xd, 3);
  put_num(log, r->mix.u[0]);
  put_vecf(log, r->co.u, 3);
  put_vecf(log, r->mix.T, SITL_ROTORS);
  put_vecf(log, r->co.sigma, 3);
  put_vecf(log, r->co.f, 3);
  put_vec(log, tr->pqr, 3);
  fprintf(log, ",%u,%u,%u,%d", (unsigned)r->co.status, (unsigned)r->co.bad_input_count, (unsigned)r->mix.flags,
          k->missed ? 1 : 0);
  put_num(log, k->omr_in);
  put_num(log, tr->Omr);
  put_vec(log, k->meas.eul, 3);
  put_vec(log, k->meas.pqr, 3);
  fprintf(log, ",%u", k->meas.flags);
  put_vec(log, tr->v_air_ned, 3);
  put_vec(log, tr->tau_d, 3);
  put_vec(log, tr->T, SITL_ROTORS);
  fputc('\n', log);
}

/* Step 4 of a tick: the plant over [t, t + dt). Torques for the ideal case
 * are exactly the controller's, unless the mixer had to give some up (then
 * what the rotors really give). @return sitl_physics_step()'s code. */
static int tick_plant(struct run *r)
{
  double T_cmd[SITL_ROTORS], u_plant[3];
  for (int i = 0; i < SITL_ROTORS; i++) {
    T_cmd[i] = (double)r->mix.T[i];
  }
  const bool reduced = (r->mix.flags & (SMC_MIX_YAW_REDUCED | SMC_MIX_RP_REDUCED | SMC_MIX_SAFE |
                                        SMC_MIX_BAD_INPUT)) != 0;
  for (int i = 0; i < 3; i++) {
    u_plant[i] = reduced ? (double)r->mix.u[i + 1] : (double)r->co.u[i];
  }
  return sitl_physics_step(r->w, T_cmd, u_plant);
}

/* The tick loop. *n_out = ticks done; @return the divergence reason or NULL. */
static const char *run_loop(struct run *r, FILE *log, long long *n_out)
{
  const long long n_ticks = llround(r->sc.run.duration / SITL_DT);
  const char *why = NULL;
  long long n;
  for (n = 0; n < n_ticks; n++) {
    struct tick k;
    sitl_physics_truth(r->w, &k.tr);
    why = diverged_why(&k.tr, r->why_buf, sizeof r->why_buf);
    if (why != NULL) {
      break;
    }
    tick_control(r, n, &k);
    tick_metrics(r, &k, n);
    const int prc = tick_plant(r);
    if (log != NULL) {
      tick_log(log, r, &k);
    }
    r->omr_est = r->mix.omr;
    if (prc != 0) {
      why = "non-finite state";
      n++;
      break;
    }
  }
  if (why == NULL) {
    struct sitl_truth tr;
    sitl_physics_truth(r->w, &tr);
    why = diverged_why(&tr, r->why_buf, sizeof r->why_buf);
  }
  *n_out = n;
  return why;
}

/* Step metrics of one axis at the end of the run. */
static void axis_step_metrics(const struct run *r, int i, int rc, struct sitl_axis_metrics *x)
{
  const struct acc *a = &r->a;
  const struct sitl_ref *ref = &r->sc.ref[i];
  if (is_step(ref) && a->n > 0 && (double)(a->n - 1) * SITL_DT >= ref->param - 1e-12) {
    const double A = fabs(ref->amp_deg);
    x->step_deg = A;
    if (a->out_at_end[i] || rc != SITL_RUN_OK) {
      x->settling_time_s = NAN; /* never settled within the run */
    } else if (isnan(a->last_out[i])) {
      x->settling_time_s = 0.0;
    } else {
      x->settling_time_s = a->last_out[i] + SITL_DT - ref->param;
    }
    x->overshoot_pct = a->over[i] * SMC_RAD2DEG_D / A * 100.0;
  } else {
    x->step_deg = NAN;
    x->settling_time_s = NAN;
    x->overshoot_pct = NAN;
  }
}

/* The summary metrics from the running sums. */
static void run_metrics(const struct run *r, int rc, const char *why, long long n, struct sitl_metrics *m)
{
  const struct acc *a = &r->a;
  memset(m, 0, sizeof *m);
  for (int i = 0; i < 3; i++) {
    struct sitl_axis_metrics *x = &m->axis[i];
    x->rms_err_deg = (a->n > 0) ? sqrt(a->sum_e2[i] / (double)a->n) * SMC_RAD2DEG_D : (double)NAN;
    x->max_err_after_1s_deg = a->has_1s ? a->max_e_1s[i] * SMC_RAD2DEG_D : (double)NAN;
    x->dist_mean_Nm = (a->n > 0) ? a->dist_sum[i] / (double)a->n : 0.0;
    x->dist_max_abs_Nm = a->dist_max[i];
    axis_step_metrics(r, i, rc, x);
  }
  m->control_effort = a->effort;
  m->t_end = (double)a->n * SITL_DT;
  m->chattering = (m->t_end > 0.0) ? a->tv / m->t_end : 0.0;
  m->saturation_time_s = a->sat_ticks * SITL_DT;
  m->bad_input_events = a->bad_events;
  m->bad_input_ticks = r->co.bad_input_count;
  m->missed_ticks = r->missed_ticks;
  m->diverged = (rc == SITL_RUN_DIVERGED);
  m->duration = r->sc.run.duration;
  m->ticks = a->n;
  m->seed = r->sc.run.seed;
  snprintf(m->law, sizeof m->law, "%s", r->sc.run.law);
  snprintf(m->plant, sizeof m->plant, "%s", r->sc.plant.model == SITL_PLANT_FULL ? "full" : "paper");
  if (why != NULL) {
    snprintf(m->reason, sizeof m->reason, "%s at t = %.3f s", why, (double)n * SITL_DT);
  }
}

int sitl_run(const struct sitl_scenario *sc, FILE *log, struct sitl_metrics *out)
{
  return sitl_run_ex(sc, log, out, NULL, 0);
}

int sitl_run_ex(const struct sitl_scenario *sc_in, FILE *log, struct sitl_metrics *out,
                char *err, size_t errlen)
{
  struct run *r = malloc(sizeof *r);
  if (r == NULL) {
    return cfg_error(err, errlen, "out of memory");
  }
  if (run_setup(r, sc_in, err, errlen) != SITL_RUN_OK) {
    free(r);
    return SITL_RUN_CONFIG;
  }
  if (log != NULL) {
    write_header(log);
  }
  r->ops->enter(r->ctrl);
  long long n = 0;
  const char *why = run_loop(r, log, &n);
  const int rc = (why != NULL) ? SITL_RUN_DIVERGED : SITL_RUN_OK;
  if (log != NULL) {
    fflush(log);
  }
  if (out != NULL) {
    run_metrics(r, rc, why, n, out);
  }
  run_free(r);
  free(r);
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
