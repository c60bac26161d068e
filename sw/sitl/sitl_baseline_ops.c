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
 * @file sw/sitl/sitl_baseline_ops.c
 * @brief Adapters of the PID and INDI baselines to the SITL controller ops
 *        (sitl_controller_ops.h; run.law = pid, indi), configured from the
 *        [pid] and [indi] keys and the controller's nominal model copy (ctrl.*).
 *
 * Both take their nominal model from the controller's copy (ctrl.*), never
 * from the plant, so a Monte Carlo run that perturbs the plant keeps them
 * nominal like the sliding-mode laws. Their keys are the [pid] and [indi]
 * sections (sitl_baseline_keys.def).
 *
 * Both adapters apply the core's bad-input policy (CONTROL_SPEC section 6)
 * on top of the baselines' own hold: after ctrl.hold_ticks consecutive
 * rejected ticks they output zero torque and ask the mixer for its safe
 * command, so a fault scenario compares like with like.
 */

#include "sitl_controller_ops.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "smc_units.h"
#include "baseline_indi.h"
#include "baseline_pid.h"

/** The core's hold-then-safe policy, shared by both adapters. */
struct bl_policy {
  uint32_t hold_ticks; ///< ctrl.hold_ticks
  uint32_t bad_run;    ///< consecutive rejected ticks
};

static void bl_policy_apply(struct bl_policy *pol, bool ok, uint32_t bad_count, struct sitl_ctrl_out *out)
{
  for (int i = 0; i < 3; i++) {
    out->sigma[i] = 0.0f; /* no sliding variable */
    out->f[i] = 1.0f;     /* no slope function */
  }
  out->bad_input_count = bad_count;
  out->status = 0u;
  out->safe = false;
  if (ok) {
    pol->bad_run = 0u;
    return;
  }
  pol->bad_run++;
  out->status = SMC_STATUS_BAD_STATE;
  if (pol->bad_run > pol->hold_ticks) {
    for (int i = 0; i < 3; i++) {
      out->u[i] = 0.0f;
    }
    out->status |= SMC_STATUS_SAFE;
    out->safe = true;
  } else {
    out->status |= SMC_STATUS_HOLD;
  }
}

/* Per-axis key: the NAME_phi/_theta/_psi override when set, else NAME. */
static float bl_axis(double all, double override)
{
  return (float)(isnan(override) ? all : override);
}

/* ------------------------------------------------------------------ */
/* PID                                                                 */
/* ------------------------------------------------------------------ */

struct sitl_pid {
  struct baseline_pid pid;
  struct bl_policy pol;
};

/* A free PID gain (issue 23): the NAME_axis or NAME key when set, else the placed value. */
static float pid_free(float placed, double all, double override)
{
  const double v = isnan(override) ? all : override;
  return isnan(v) ? placed : (float)v;
}

/* The PID's gains from [pid]: per axis the poles placed on the nominal
 * model (baseline_pid_gains_place), then the free gains pid.kp, ki, kd,
 * kff where set (so that underdamped pairs are reachable). */
static void pid_gains(const struct sitl_baseline_config *b, const struct smc_model *m, struct baseline_pid_gains *g)
{
  /* Per-axis poles: place each axis with its own poles and keep that axis
   * (the same arithmetic as one call, so unset overrides are bit-identical). */
  const double p1[3] = { b->pid_p1_phi, b->pid_p1_theta, b->pid_p1_psi };
  const double p2[3] = { b->pid_p2_phi, b->pid_p2_theta, b->pid_p2_psi };
  const double p3[3] = { b->pid_p3_phi, b->pid_p3_theta, b->pid_p3_psi };
  const double im[3] = { b->pid_i_max_phi, b->pid_i_max_theta, b->pid_i_max_psi };
  const double kp[3] = { b->pid_kp_phi, b->pid_kp_theta, b->pid_kp_psi };
  const double ki[3] = { b->pid_ki_phi, b->pid_ki_theta, b->pid_ki_psi };
  const double kd[3] = { b->pid_kd_phi, b->pid_kd_theta, b->pid_kd_psi };
  const double kff[3] = { b->pid_kff_phi, b->pid_kff_theta, b->pid_kff_psi };
  for (int i = 0; i < 3; i++) {
    struct baseline_pid_gains gi;
    baseline_pid_gains_place(m, bl_axis(b->pid_p1, p1[i]), bl_axis(b->pid_p2, p2[i]),
                             bl_axis(b->pid_p3, p3[i]), bl_axis(b->pid_i_max, im[i]), (float)b->pid_u_max, &gi);
    g->kp[i] = pid_free(gi.kp[i], b->pid_kp, kp[i]);
    g->kd[i] = pid_free(gi.kd[i], b->pid_kd, kd[i]);
    g->ki[i] = pid_free(gi.ki[i], b->pid_ki, ki[i]);
    g->kff[i] = pid_free(gi.kff[i], b->pid_kff, kff[i]);
    g->i_max[i] = gi.i_max[i];
    g->u_max[i] = gi.u_max[i];
  }
}

/* The controller's nominal model and period are the setup's core configuration (validated there). */
static void *pid_create(const struct sitl_scenario *sc, const struct smc_config *core, char *err, size_t errlen)
{
  const struct smc_config cfg = *core;
  struct baseline_pid_gains g;
  pid_gains(&sc->bl, &cfg.model, &g);
  struct sitl_pid *s = calloc(1, sizeof *s);
  if (s == NULL) {
    snprintf(err, errlen, "out of memory");
    return NULL;
  }
  enum baseline_pid_err e = baseline_pid_init(&s->pid, &g, cfg.dt);
  if (e != BASELINE_PID_OK) {
    snprintf(err, errlen, "pid: configuration refused: %s", baseline_pid_err_str(e));
    free(s);
    return NULL;
  }
  s->pol.hold_ticks = cfg.hold_ticks;
  return s;
}

static void pid_enter(void *self)
{
  struct sitl_pid *s = self;
  baseline_pid_reset(&s->pid);
  s->pol.bad_run = 0u;
}

static void pid_step(void *self, const struct smc_input *in, struct sitl_ctrl_out *out)
{
  struct sitl_pid *s = self;
  bool ok = baseline_pid_step(&s->pid, in, out->u);
  bl_policy_apply(&s->pol, ok, s->pid.bad_input_count, out);
}

static void bl_destroy(void *self)
{
  free(self);
}

const struct sitl_controller_ops sitl_pid_ops = { pid_create, pid_enter, pid_step, bl_destroy, NULL };

/* ------------------------------------------------------------------ */
/* INDI                                                                */
/* ------------------------------------------------------------------ */

struct sitl_indi {
  struct baseline_indi indi;
  struct bl_policy pol;
  float applied[3];  ///< torques the mixer realised from the last command (feedback)
  bool have_applied; ///< false until the first feedback
};

/* The INDI configuration from [indi] and the nominal model (per-axis keys:
 * the NAME_phi/_theta/_psi override, else NAME; header of baseline_indi.h). */
static void indi_config(const struct sitl_scenario *sc, const struct smc_config *cfg, struct baseline_indi_config *p)
{
  const struct smc_model *m = &cfg->model;
  const struct sitl_baseline_config *b = &sc->bl;
  baseline_indi_config_default(p);
  /* G^-1: the nominal inertia about the pivot (CONTROL_SPEC section 2),
   * over the user's effectiveness scale G1 (x 1 is exact). */
  const float J[3] = { m->Jxx + m->m * m->c * m->c, m->Jyy + m->m * m->c * m->c, m->Jzz };
  const double kp[3] = { b->indi_kp_phi, b->indi_kp_theta, b->indi_kp_psi };
  const double kd[3] = { b->indi_kd_phi, b->indi_kd_theta, b->indi_kd_psi };
  const double hz[3] = { b->indi_filt_hz_phi, b->indi_filt_hz_theta, b->indi_filt_hz_psi };
  const double zeta[3] = { b->indi_filt_zeta_phi, b->indi_filt_zeta_theta, b->indi_filt_zeta_psi };
  const double tau[3] = { b->indi_act_tau_phi, b->indi_act_tau_theta, b->indi_act_tau_psi };
  const double g1[3] = { b->indi_g1_scale_phi, b->indi_g1_scale_theta, b->indi_g1_scale_psi };
  const double lp[3] = { b->indi_rate_lp_hz_phi, b->indi_rate_lp_hz_theta, b->indi_rate_lp_hz_psi };
  for (int i = 0; i < 3; i++) {
    p->J[i] = J[i] / bl_axis(b->indi_g1_scale, g1[i]);
    p->kp[i] = bl_axis(b->indi_kp, kp[i]);
    p->kd[i] = bl_axis(b->indi_kd, kd[i]);
    p->u_max[i] = (float)b->indi_u_max;
    p->filt_wn[i] = (float)(2.0 * SMC_PI_D * (isnan(hz[i]) ? b->indi_filt_hz : hz[i]));
    p->filt_zeta[i] = bl_axis(b->indi_filt_zeta, zeta[i]);
    /* The actuator model is the nominal rotor lag: plant.motor_tau unless set.
     * (smc_mc fixes indi.act_tau to the nominal value before drawing the plant.) */
    const double t = isnan(tau[i]) ? b->indi_act_tau : tau[i];
    p->act_tau[i] = (float)((t < 0.0) ? sc->plant.motor_tau : t);
    const double f = isnan(lp[i]) ? b->indi_rate_lp_hz : lp[i];
    p->rate_lp_tau[i] = (f > 0.0) ? (float)(1.0 / (2.0 * SMC_PI_D * f)) : 0.0f;
  }
  p->dt = cfg->dt;
}

static void *indi_create(const struct sitl_scenario *sc, const struct smc_config *core, char *err, size_t errlen)
{
  const struct smc_config cfg = *core;
  struct baseline_indi_config p;
  indi_config(sc, &cfg, &p);

  struct sitl_indi *s = calloc(1, sizeof *s);
  if (s == NULL) {
    snprintf(err, errlen, "out of memory");
    return NULL;
  }
  enum baseline_indi_err e = baseline_indi_init(&s->indi, &p);
  if (e != BASELINE_INDI_OK) {
    snprintf(err, errlen, "indi: configuration refused: %s", baseline_indi_err_str(e));
    free(s);
    return NULL;
  }
  s->pol.hold_ticks = cfg.hold_ticks;
  return s;
}

static void indi_enter(void *self)
{
  struct sitl_indi *s = self;
  baseline_indi_reset(&s->indi);
  s->have_applied = false;
  s->pol.bad_run = 0u;
}

static void indi_step(void *self, const struct smc_input *in, struct sitl_ctrl_out *out)
{
  struct sitl_indi *s = self;
  bool ok = baseline_indi_step(&s->indi, in->att, in->rates, in->sp, in->sp_dot, in->sp_ddot,
                               s->have_applied ? s->applied : NULL, out->u);
  bl_policy_apply(&s->pol, ok, s->indi.bad_input_count, out);
}

/* The actuator model is driven by what the rotors realised (a real INDI sees
 * the actuator commands after the mixer), so saturation does not wind up the
 * increment: the simulator's mixer reports it after each commanded tick. */
static void indi_feedback(void *self, const float u_real[3])
{
  struct sitl_indi *s = self;
  for (int i = 0; i < 3; i++) {
    s->applied[i] = isfinite(u_real[i]) ? u_real[i] : 0.0f;
  }
  s->have_applied = true;
}

const struct sitl_controller_ops sitl_indi_ops = { indi_create, indi_enter, indi_step, bl_destroy, indi_feedback };
