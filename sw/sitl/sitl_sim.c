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
 *  5. the sinks get tick n: row n of the log (the true state at t and the
 *     command of step 3; sitl_log.h) and the metrics (sitl_metrics.h).
 *
 * The run reads its configuration from a resolved setup built and checked
 * once (sitl_setup.h); nothing here checks its rules again.
 */

#include "sitl_sim.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "sitl_log.h"
#include "smc_ident.h"
#include "smc_units.h"

/** Divergence limits (docs/spec/SITL_INTERFACE.md): |phi|, |theta| <= 90 deg, rates <= 50 rad/s. */
#define SITL_DIV_ANGLE (SMC_PI_D / 2.0)
#define SITL_DIV_RATE 50.0

/* Why the true state counts as diverged (which quantity, its value), or NULL. */
static const char *diverged_why(const struct sitl_truth *tr, char *buf, size_t len)
{
  static const char *const pqr[3] = {"p", "q", "r"}, *const eul[3] = {"phidot", "thetadot", "psidot"};
  /* the common case first: every test below passes (a NaN fails a
   * comparison, so a non-finite value takes the full tests) */
  if (fabs(tr->eul[0]) <= SITL_DIV_ANGLE && fabs(tr->eul[1]) <= SITL_DIV_ANGLE && isfinite(tr->eul[2]) &&
      fabs(tr->pqr[0]) <= SITL_DIV_RATE && fabs(tr->pqr[1]) <= SITL_DIV_RATE && fabs(tr->pqr[2]) <= SITL_DIV_RATE &&
      fabs(tr->eul_rates[0]) <= SITL_DIV_RATE && fabs(tr->eul_rates[1]) <= SITL_DIV_RATE &&
      fabs(tr->eul_rates[2]) <= SITL_DIV_RATE) {
    return NULL;
  }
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

/** One run being flown: its setup, controller, world, state and metrics sink. */
struct run {
  const struct sitl_setup *s;        ///< resolved and checked (sitl_setup.h): ops, mixer, thrust
  void *ctrl;
  struct sitl_physics *w;
  struct smc_mixer_output mix;       ///< held across ticks (missed ticks)
  struct sitl_ctrl_out co;           ///< held across ticks (missed ticks)
  float omr_est;                     ///< mixer Omr of the previous tick
  struct sitl_metrics_acc acc;       ///< the metrics sink
  uint32_t missed_ticks;             ///< ticks skipped by fault.missed_*
  char why_buf[96];                  ///< divergence reason with its value
  struct smc_ident ident;            ///< the identification manoeuvre (ident.enable)
  bool ident_started;                ///< it was started (once, at ident.start)
  bool dist;                         ///< the truth's wind and disturbance torque are computed
  /* tick_saturated()'s limits, the same doubles as computed at every tick */
  bool sat_hi_on;                    ///< the mixer's T_max is finite
  bool sat_lo_on;                    ///< the mixer is in flight mode
  double sat_hi, sat_lo;             ///< mixer T_max (1 - 1e-6), T_min (1 + 1e-6)
  double sat_plant;                  ///< the plant's T_max
};

/* The truth of the tick, with the disturbance torque when the run reports it. */
static void run_truth(const struct run *r, struct sitl_truth *tr)
{
  if (r->dist) {
    sitl_physics_truth(r->w, tr);
  } else {
    sitl_physics_truth_state(r->w, tr);
  }
}

/** What one tick computed (the sinks read it). */
struct tick {
  double t;
  bool missed;
  float omr_in;
  struct sitl_truth tr;
  struct sitl_measurement meas;
  double xd[3], xdd[3], xddd[3];
};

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
    r->s->ops->destroy(r->ctrl);
  }
  free(r->w);
  r->ctrl = NULL;
  r->w = NULL;
}

/* The manoeuvre of ident.* (ranges checked by the key table; smc_ident_init
 * checks them again). @return 0, or -1 with the refusal in msg. */
static int ident_open(struct run *r, const struct sitl_setup *s, char *msg, size_t len)
{
  const struct sitl_ident_config *k = &s->sc.ident;
  const struct smc_ident_config c = {
    {(float)k->amp[0], (float)k->amp[1], (float)k->amp[2]},
    (uint16_t)k->bit_ticks, (uint16_t)k->bits, (uint16_t)k->rest_ticks,
    (float)(k->angle_max * SMC_DEG2RAD_D), (float)(k->rate_max * SMC_DEG2RAD_D),
  };
  if (smc_ident_init(&r->ident, &c) != 0) {
    snprintf(msg, len, "ident.*: refused by the manoeuvre (smc_ident_init)");
    return -1;
  }
  return 0;
}

/* The manoeuvre's tick (ident.enable): started once at ident.start, its
 * excitation added to the controller's torques before the mixer, so the
 * log's u2..u4 and ua2..ua4 include it (docs/SITL.md "Identification"). */
static void tick_ident(struct run *r, const struct smc_input *in, double t)
{
  if (!r->ident_started && t >= r->s->sc.ident.start) {
    smc_ident_start(&r->ident, in->att[2]);
    r->ident_started = true;
  }
  float exc[3];
  (void)smc_ident_step(&r->ident, in->att, in->rates, exc); /* zero unless exciting */
  for (int i = 0; i < 3; i++) {
    r->co.u[i] += exc[i];
  }
}

/**
 * Everything before the first tick on a checked setup: create the
 * controller, initialise the world and the metrics.
 * @return SITL_RUN_OK or SITL_RUN_CONFIG (err filled, r freed).
 */
static int run_open(struct run *r, const struct sitl_setup *s, char *err, size_t errlen)
{
  char msg[600];
  memset(r, 0, sizeof *r);
  r->s = s;
  r->ctrl = sitl_setup_controller(s, msg, sizeof msg);
  if (r->ctrl == NULL) {
    return cfg_error(err, errlen, msg);
  }
  r->w = calloc(1, sizeof *r->w);
  if (r->w == NULL) {
    run_free(r);
    return cfg_error(err, errlen, "out of memory");
  }
  if (sitl_physics_init(r->w, &s->physics, s->eul0, s->rates0, msg, sizeof msg) != 0) {
    run_free(r);
    return cfg_error(err, errlen, msg);
  }
  if (s->sc.ident.enable && ident_open(r, s, msg, sizeof msg) != 0) {
    run_free(r);
    return cfg_error(err, errlen, msg);
  }
  sitl_metrics_acc_init(&r->acc, s->sc.ref);
  r->sat_hi_on = isfinite(s->mixer.T_max);
  r->sat_lo_on = s->mixer.mode == SMC_MIXER_FLIGHT;
  r->sat_hi = (double)s->mixer.T_max * (1.0 - 1e-6);
  r->sat_lo = (double)s->mixer.T_min * (1.0 + 1e-6);
  r->sat_plant = s->sc.plant.T_max;
  return SITL_RUN_OK;
}

int sitl_run_check(const struct sitl_scenario *sc, char *err, size_t errlen)
{
  struct sitl_setup *s = malloc(sizeof *s);
  struct run *r = malloc(sizeof *r);
  int rc = SITL_RUN_CONFIG;
  char msg[600];
  if (s == NULL || r == NULL) {
    cfg_error(err, errlen, "out of memory");
  } else if (sitl_setup_build(s, sc, NULL, msg, sizeof msg) != 0) {
    cfg_error(err, errlen, msg);
  } else {
    rc = run_open(r, s, err, errlen);
    run_free(r);
  }
  free(r);
  free(s);
  return rc;
}

/* Steps 2-3 of a tick: sensors, setpoints, controller and mixer (or the
 * held command of a missed tick); at tick 0 the rotors start at the first
 * command. */
static void tick_control(struct run *r, long long n, struct tick *k)
{
  const struct sitl_setup *s = r->s;
  k->t = (double)n * SITL_DT;
  k->missed = (s->missed_first >= 0 && n >= s->missed_first && n < s->missed_end);
  k->omr_in = r->omr_est;
  sitl_physics_measure(r->w, &k->meas);
  for (int i = 0; i < 3; i++) {
    sitl_ref_eval(&s->sc.ref[i], k->t, &k->xd[i], &k->xdd[i], &k->xddd[i]);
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
    r->s->ops->step(r->ctrl, &in, &r->co);
    if (s->sc.ident.enable) {
      tick_ident(r, &in, k->t);
    }
    smc_mixer_run(&r->s->mixer, r->s->thrust, r->co.u, r->co.safe != 0, &r->mix);
    if (r->s->ops->feedback != NULL) {
      r->s->ops->feedback(r->ctrl, &r->mix.u[1]); /* realised u2..u4 (observer laws, INDI actuator model) */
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
    run_truth(r, &k->tr);
  }
}

/* Whether a rotor was limited at this tick (docs/SITL.md "saturation"). */
static bool tick_saturated(const struct run *r)
{
  const struct smc_mixer_output *mix = &r->mix;
  bool sat = (mix->flags & (SMC_MIX_COLLECTIVE_MOVED | SMC_MIX_YAW_REDUCED | SMC_MIX_RP_REDUCED)) != 0;
  for (int i = 0; i < SITL_ROTORS; i++) {
    const double Tr = mix->T[i];
    if (r->sat_hi_on && Tr >= r->sat_hi) {
      sat = true;
    }
    if (r->sat_lo_on && Tr <= r->sat_lo) {
      sat = true;
    }
    if (Tr > r->sat_plant) {
      sat = true; /* the plant clips what the mixer asked */
    }
  }
  return sat;
}

/* The metrics sink's sample of this tick. */
static void tick_metrics(struct run *r, const struct tick *k, long long n)
{
  const struct sitl_metrics_sample smp = {
    k->t, n, k->tr.eul, k->xd, r->dist ? k->tr.tau_d : NULL, r->co.u, r->co.status, r->co.bad_input_count,
    k->missed, tick_saturated(r),
  };
  sitl_metrics_acc_tick(&r->acc, &smp);
}

/* The log sink's row of this tick. */
static void tick_log(FILE *log, const struct run *r, const struct tick *k)
{
  const struct sitl_log_row row = { k->t, &k->tr, &k->meas, k->xd, &r->mix, &r->co, k->omr_in, k->missed,
                                    r->s->sc.ident.enable ? &r->ident : NULL };
  (void)sitl_log_write_row(log, &row); /* a write error is caught when the output is finished */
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
  const long long n_ticks = r->s->n_ticks;
  const char *why = NULL;
  long long n;
  for (n = 0; n < n_ticks; n++) {
    struct tick k;
    run_truth(r, &k.tr);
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
    run_truth(r, &tr);
    why = diverged_why(&tr, r->why_buf, sizeof r->why_buf);
  }
  *n_out = n;
  return why;
}

int sitl_run(const struct sitl_scenario *sc, FILE *log, struct sitl_metrics *out)
{
  return sitl_run_ex(sc, log, out, NULL, 0);
}

static int run_setup_flags(const struct sitl_setup *s, FILE *log, struct sitl_metrics *out, unsigned flags,
                           char *err, size_t errlen)
{
  struct run *r = malloc(sizeof *r);
  if (r == NULL) {
    return cfg_error(err, errlen, "out of memory");
  }
  if (run_open(r, s, err, errlen) != SITL_RUN_OK) {
    free(r);
    return SITL_RUN_CONFIG;
  }
  r->dist = log != NULL || (flags & SITL_RUN_NO_DISTURBANCE) == 0u;
  if (log != NULL) {
    (void)sitl_log_write_header(log);
  }
  s->ops->enter(r->ctrl);
  long long n = 0;
  const char *why = run_loop(r, log, &n);
  const int rc = (why != NULL) ? SITL_RUN_DIVERGED : SITL_RUN_OK;
  if (log != NULL) {
    fflush(log);
  }
  if (out != NULL) {
    const struct sitl_metrics_end end = {
      rc, why, n, r->missed_ticks, s->sc.run.duration, s->sc.run.seed, s->sc.run.law,
      s->sc.plant.model == SITL_PLANT_FULL ? "full" : "paper",
    };
    sitl_metrics_acc_finish(&r->acc, &end, out);
  }
  run_free(r);
  free(r);
  return rc;
}

int sitl_run_setup(const struct sitl_setup *s, FILE *log, struct sitl_metrics *out, char *err, size_t errlen)
{
  return run_setup_flags(s, log, out, 0u, err, errlen);
}

int sitl_run_ex(const struct sitl_scenario *sc, FILE *log, struct sitl_metrics *out, char *err, size_t errlen)
{
  return sitl_run_ex_flags(sc, log, out, 0u, err, errlen);
}

int sitl_run_ex_flags(const struct sitl_scenario *sc, FILE *log, struct sitl_metrics *out, unsigned flags,
                      char *err, size_t errlen)
{
  struct sitl_setup *s = malloc(sizeof *s);
  char msg[600];
  int rc;
  if (s == NULL) {
    return cfg_error(err, errlen, "out of memory");
  }
  if (sitl_setup_build(s, sc, NULL, msg, sizeof msg) != 0) {
    rc = cfg_error(err, errlen, msg);
  } else {
    rc = run_setup_flags(s, log, out, flags, err, errlen);
  }
  free(s);
  return rc;
}
