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
 * @file sitl/sitl_config.c
 * @brief The configurations a SITL run derives from its scenario: the core's
 *        (model copy, gains, switch, period, arm threshold, hold ticks) and
 *        the mixer's.
 */

#include "sitl_config.h"

#include <math.h>

#include "smc_units.h"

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
  cfg->gains.incr_wn = (float)sc.ctrl.incr_wn;
  cfg->gains.incr_zeta = (float)sc.ctrl.incr_zeta;
  cfg->gains.incr_act_tau = (float)sc.ctrl.incr_act_tau;
  cfg->law = law;
  cfg->sw = sc.run.sw;
  cfg->dt = SMC_DEFAULT_F(SMC_DEFAULT_DT);
  cfg->arm_threshold = (float)(sc.ctrl.arm_threshold * SMC_DEG2RAD_D);
  cfg->hold_ticks = sc.ctrl.hold_ticks;
}

void sitl_scenario_mixer_config(const struct sitl_scenario *sc_in, struct smc_mixer_config *mc)
{
  struct sitl_scenario sc = *sc_in;
  sitl_scenario_resolve(&sc);
  smc_mixer_config_default(mc);
  mc->mode = sc.ctrl.mixer;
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
