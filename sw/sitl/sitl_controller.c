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
 * @file sitl/sitl_controller.c
 * @brief Registry of SITL control laws; the sliding-mode laws wrap the
 *        airborne core (smc_controller.h) unchanged.
 */

#include "sitl_controller.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "smc_units.h"

#ifdef SITL_HAVE_BASELINES
#include "baselines/sitl_baselines.h"
#endif


static float pick(const struct sitl_gain3 *g, int axis)
{
  double v = isnan(g->axis[axis]) ? g->all : g->axis[axis];
  return (float)v;
}

static int32_t pick_int(const struct sitl_gain3 *g, int axis)
{
  double v = isnan(g->axis[axis]) ? g->all : g->axis[axis];
  /* The parser only stores integers within +-1e6 here. */
  return (int32_t)v;
}

void sitl_scenario_smc_config(const struct sitl_scenario *sc_in, enum smc_law law, struct smc_config *cfg)
{
  struct sitl_scenario sc = *sc_in;
  sitl_scenario_resolve(&sc);
  smc_config_default(cfg);
  cfg->model.m = (float)sc.ctrl.m;
  cfg->model.L = (float)sc.ctrl.L;
  cfg->model.Jxx = (float)sc.ctrl.Jxx;
  cfg->model.Jyy = (float)sc.ctrl.Jyy;
  cfg->model.Jzz = (float)sc.ctrl.Jzz;
  cfg->model.Jr = (float)sc.ctrl.Jr;
  cfg->model.kT = (float)sc.ctrl.kT;
  cfg->model.kM = (float)sc.ctrl.kM;
  cfg->model.c = (float)sc.ctrl.c;
  cfg->model.g = (float)sc.ctrl.g;
  for (int i = 0; i < SMC_AXES; i++) {
    cfg->gains.axis[i].alpha = pick_int(&sc.ctrl.alpha, i);
    cfg->gains.axis[i].beta = pick_int(&sc.ctrl.beta, i);
    cfg->gains.axis[i].xi = pick(&sc.ctrl.xi, i);
    cfg->gains.axis[i].mu = pick(&sc.ctrl.mu, i);
    cfg->gains.axis[i].lambda = pick(&sc.ctrl.lambda, i);
    cfg->gains.axis[i].dob_L = pick(&sc.ctrl.dob_L, i);
    cfg->gains.axis[i].dob_tau = pick(&sc.ctrl.dob_tau, i);
    cfg->gains.axis[i].dob_max = pick(&sc.ctrl.dob_max, i);
  }
  cfg->gains.phi_bl = (float)sc.ctrl.phi_bl;
  cfg->gains.tau_f = (float)sc.ctrl.tau_f;
  cfg->gains.f_min = (float)sc.ctrl.f_min;
  cfg->gains.f_max = (float)sc.ctrl.f_max;
  cfg->law = law;
  cfg->sw = (sc.run.sw == 0) ? SMC_SWITCH_SIGN : SMC_SWITCH_TANH;
  cfg->dt = SMC_PERIOD_S;
  cfg->arm_threshold = (float)(sc.ctrl.arm_threshold * SMC_DEG2RAD_D);
  cfg->hold_ticks = sc.ctrl.hold_ticks;
}

void sitl_scenario_mixer_config(const struct sitl_scenario *sc_in, struct smc_mixer_config *mc)
{
  struct sitl_scenario sc = *sc_in;
  sitl_scenario_resolve(&sc);
  smc_mixer_config_default(mc);
  mc->mode = (sc.ctrl.mixer == 1) ? SMC_MIXER_FLIGHT : SMC_MIXER_TESTBED;
  mc->L = (float)sc.ctrl.L;
  mc->kT = (float)sc.ctrl.kT;
  mc->kM = (float)sc.ctrl.kM;
  mc->T_min = (float)sc.ctrl.T_min;
  mc->T_max = isinf(sc.ctrl.T_max) ? INFINITY : (float)sc.ctrl.T_max;
  /* T_full only scales the actuator command (unused by the simulator), but
   * must be finite and cover the range. */
  if (isfinite(sc.ctrl.T_max)) {
    mc->T_full = (float)sc.ctrl.T_max;
  } else if (!(mc->T_full > mc->T_min)) {
    mc->T_full = mc->T_min + 1.0f;
  }
  mc->failsafe_u1 = (float)sc.ctrl.thrust;
}

/* ------------------------------------------------------------------ */
/* Sliding-mode laws: the core, unchanged                              */
/* ------------------------------------------------------------------ */

struct sitl_smc {
  struct smc_ctrl core;
};

static void *smc_create_law(const struct sitl_scenario *sc, enum smc_law law, char *err, size_t errlen)
{
  struct smc_config cfg;
  struct sitl_smc *s;
  enum smc_err e;
  sitl_scenario_smc_config(sc, law, &cfg);
  e = smc_config_validate(&cfg);
  if (e != SMC_OK) {
    snprintf(err, errlen, "ctrl: configuration refused by the core: %s", smc_err_str(e));
    return NULL;
  }
  s = calloc(1, sizeof *s);
  if (s == NULL) {
    snprintf(err, errlen, "out of memory");
    return NULL;
  }
  e = smc_init(&s->core, &cfg);
  if (e != SMC_OK) {
    snprintf(err, errlen, "ctrl: configuration refused by the core: %s", smc_err_str(e));
    free(s);
    return NULL;
  }
  return s;
}

static void *create_smc(const struct sitl_scenario *sc, char *err, size_t errlen)
{
  return smc_create_law(sc, SMC_LAW_SMC, err, errlen);
}

static void *create_ntsmc(const struct sitl_scenario *sc, char *err, size_t errlen)
{
  return smc_create_law(sc, SMC_LAW_NTSMC, err, errlen);
}

static void *create_svntsmc(const struct sitl_scenario *sc, char *err, size_t errlen)
{
  return smc_create_law(sc, SMC_LAW_SVNTSMC, err, errlen);
}

static void *create_svntsmc_fa(const struct sitl_scenario *sc, char *err, size_t errlen)
{
  return smc_create_law(sc, SMC_LAW_SVNTSMC_FA, err, errlen);
}

static void *create_ntsmc_dob(const struct sitl_scenario *sc, char *err, size_t errlen)
{
  return smc_create_law(sc, SMC_LAW_NTSMC_DOB, err, errlen);
}

static void *create_svntsmc_dob(const struct sitl_scenario *sc, char *err, size_t errlen)
{
  return smc_create_law(sc, SMC_LAW_SVNTSMC_DOB, err, errlen);
}

static void *create_smc_dob(const struct sitl_scenario *sc, char *err, size_t errlen)
{
  return smc_create_law(sc, SMC_LAW_SMC_DOB, err, errlen);
}

static void smc_feedback_op(void *self, const float u_real[3])
{
  (void)smc_feedback(&((struct sitl_smc *)self)->core, u_real); /* refused: the core uses its own command */
}

static void smc_enter_op(void *self)
{
  smc_enter(&((struct sitl_smc *)self)->core);
}

static void smc_step_op(void *self, const struct smc_input *in, struct sitl_ctrl_out *out)
{
  struct smc_output o;
  smc_step(&((struct sitl_smc *)self)->core, in, &o);
  for (int i = 0; i < 3; i++) {
    out->u[i] = o.u[i];
    out->sigma[i] = o.sigma[i];
    out->f[i] = o.f[i];
  }
  out->status = o.status;
  out->bad_input_count = o.bad_input_count;
  out->safe = (o.status & SMC_STATUS_SAFE) != 0;
}

static void smc_destroy_op(void *self)
{
  free(self);
}

/* Every core law takes the mixer's realised torques (only the observer laws use them). */
#define SITL_SMC_OPS(ident, nm, create)                                                            \
  static const struct sitl_controller_ops ident = {nm, create, smc_enter_op, smc_step_op, smc_destroy_op, \
                                                   smc_feedback_op}
SITL_SMC_OPS(ops_smc, "smc", create_smc);
SITL_SMC_OPS(ops_ntsmc, "ntsmc", create_ntsmc);
SITL_SMC_OPS(ops_svntsmc, "svntsmc", create_svntsmc);
SITL_SMC_OPS(ops_svntsmc_fa, "svntsmc_fa", create_svntsmc_fa);
SITL_SMC_OPS(ops_ntsmc_dob, "ntsmc_dob", create_ntsmc_dob);
SITL_SMC_OPS(ops_svntsmc_dob, "svntsmc_dob", create_svntsmc_dob);
SITL_SMC_OPS(ops_smc_dob, "smc_dob", create_smc_dob);
#undef SITL_SMC_OPS

/* ------------------------------------------------------------------ */
/* Registry                                                            */
/* ------------------------------------------------------------------ */

#ifndef SITL_BASELINE_OPS
#define SITL_BASELINE_OPS
#endif

static const struct sitl_controller_ops *const registry[] = {
  &ops_smc,
  &ops_ntsmc,
  &ops_svntsmc,
  &ops_svntsmc_fa,
  &ops_ntsmc_dob,
  &ops_svntsmc_dob,
  &ops_smc_dob,
  /* ---- baselines (helper "robust"): baselines/sitl_baselines.h defines
   * SITL_BASELINE_OPS as e.g. `&sitl_pid_ops, &sitl_indi_ops,` ---- */
  SITL_BASELINE_OPS
};

size_t sitl_controller_count(void)
{
  return sizeof registry / sizeof registry[0];
}

const struct sitl_controller_ops *sitl_controller_at(size_t i)
{
  return (i < sitl_controller_count()) ? registry[i] : NULL;
}

const struct sitl_controller_ops *sitl_controller_find(const char *name)
{
  if (name == NULL) {
    return NULL;
  }
  for (size_t i = 0; i < sitl_controller_count(); i++) {
    if (strcmp(registry[i]->name, name) == 0) {
      return registry[i];
    }
  }
  return NULL;
}

void sitl_controller_names(char *buf, size_t len)
{
  size_t used = 0;
  if (len == 0) {
    return;
  }
  buf[0] = '\0';
  for (size_t i = 0; i < sitl_controller_count(); i++) {
    int w = snprintf(buf + used, len - used, "%s%s", i ? ", " : "", registry[i]->name);
    if (w < 0 || (size_t)w >= len - used) {
      break;
    }
    used += (size_t)w;
  }
}
