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

/* An axis's value of a per-axis key: its override when set, else the all-axes key. */
static double pick(const struct sitl_gain3 *g, int axis)
{
  return isnan(g->axis[axis]) ? g->all : g->axis[axis];
}

void sitl_scenario_smc_config(const struct sitl_scenario *sc_in, enum smc_law law, struct smc_config *cfg)
{
  const struct sitl_scenario *sc = sc_in; /* resolved by the caller (sitl_setup_build) */
  smc_config_default(cfg);
  cfg->model.m = (float)sc->ctrl.m;
  cfg->model.L = (float)sc->ctrl.L;
  cfg->model.Jxx = (float)sc->ctrl.Jxx;
  cfg->model.Jyy = (float)sc->ctrl.Jyy;
  cfg->model.Jzz = (float)sc->ctrl.Jzz;
  cfg->model.Jr = (float)sc->ctrl.Jr;
  cfg->model.kT = (float)sc->ctrl.kT;
  cfg->model.kM = (float)sc->ctrl.kM;
  cfg->model.c = (float)sc->ctrl.c;
  cfg->model.g = (float)sc->ctrl.g;
  /* every row of smc_params.def: the per-axis key when set, else the all-axes key */
#define GAIN_AS_F32(v) ((float)(v))
#define GAIN_AS_ODD(v) ((int32_t)(v)) /* the parser only stores odd integers of the row's range */
#define GAIN_SET_AXIS(name, type)                                                \
  for (int i = 0; i < SMC_AXES; i++) {                                           \
    cfg->gains.axis[i].name = GAIN_AS_##type(pick(&sc->ctrl.name, i));            \
  }
#define GAIN_SET_ONE(name, type) cfg->gains.name = GAIN_AS_##type(sc->ctrl.name);
#define SMC_PARAM(name, af, axes, type, ...) GAIN_SET_##axes(name, type)
#include "smc_params.def"
#undef SMC_PARAM
  cfg->law = law;
  cfg->sw = sc->run.sw;
  cfg->dt = SMC_DEFAULT_F(SMC_DEFAULT_DT);
  cfg->arm_threshold = (float)(sc->ctrl.arm_threshold * SMC_DEG2RAD_D);
  cfg->hold_ticks = sc->ctrl.hold_ticks;
}

void sitl_scenario_mixer_config(const struct sitl_scenario *sc_in, struct smc_mixer_config *mc)
{
  const struct sitl_scenario *sc = sc_in; /* resolved by the caller */
  smc_mixer_config_default(mc);
  mc->mode = sc->ctrl.mixer;
  mc->L = (float)sc->ctrl.L;
  mc->kT = (float)sc->ctrl.kT;
  mc->kM = (float)sc->ctrl.kM;
  mc->T_min = (float)sc->ctrl.T_min;
  mc->T_max = isinf(sc->ctrl.T_max) ? INFINITY : (float)sc->ctrl.T_max;
  /* T_full only scales the actuator command (unused by the simulator), but
   * must be finite and cover the range. */
  if (isfinite(sc->ctrl.T_max)) {
    mc->T_full = (float)sc->ctrl.T_max;
  } else if (!(mc->T_full > mc->T_min)) {
    mc->T_full = mc->T_min + 1.0f;
  }
  mc->failsafe_u1 = (float)sc->ctrl.thrust;
}
