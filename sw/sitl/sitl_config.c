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

/* A row of smc_params_setup.def with a key, converted to its member: the
 * core's (CFG C(GROUP, MEMBER)) and the mixer's (MIX M(MEMBER)), a DEG key's
 * deg to rad in double then float. */
#define SETUP_AS_F32(v) ((float)(v))
#define SETUP_AS_F32INF(v) ((float)(v)) /* +inf stays +inf: no upper limit */
#define SETUP_AS_DEG(v) ((float)((v) * SMC_DEG2RAD_D))
#define SETUP_AS_U32(v) (v)
#define SETUP_AS_MIXER(v) (v)
#define SETUP_EAT(...)
#define SETUP_VALUE(name, type) SETUP_AS_##type(sc->ctrl.name);
#define SETUP_CORE_AT_C(grp, mem) cfg->SMC_SP_PATH_##grp(mem) = SETUP_VALUE
#define SETUP_CORE_AT_NO SETUP_EAT
#define SETUP_MIX_AT_M(mem) mix->mem = SETUP_VALUE
#define SETUP_MIX_AT_NO SETUP_EAT
#define SETUP_TO_CORE_DEF(cfg_col, name, type) SETUP_CORE_AT_##cfg_col(name, type)
#define SETUP_TO_CORE_PLANT SETUP_TO_CORE_DEF
#define SETUP_TO_CORE_OWN SETUP_TO_CORE_DEF
#define SETUP_TO_CORE_NO(cfg_col, name, type)
#define SETUP_TO_MIX_DEF(mix_col, name, type) SETUP_MIX_AT_##mix_col(name, type)
#define SETUP_TO_MIX_PLANT SETUP_TO_MIX_DEF
#define SETUP_TO_MIX_OWN SETUP_TO_MIX_DEF
#define SETUP_TO_MIX_NO(mix_col, name, type)

void sitl_scenario_smc_config(const struct sitl_scenario *sc_in, enum smc_law law, struct smc_config *cfg)
{
  const struct sitl_scenario *sc = sc_in; /* resolved by the caller (sitl_setup_build) */
  smc_config_default(cfg);
  /* every row of smc_params_setup.def that is the core's and a key: the
   * model copy, arm_threshold, hold_ticks */
#define SMC_SETUP(name, af, type, unit, def, lo, hi, bounds, err, cfg_col, mix_col, scen, ...) \
  SETUP_TO_CORE_##scen(cfg_col, name, type)
#include "smc_params_setup.def"
#undef SMC_SETUP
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
}

void sitl_scenario_mixer_config(const struct sitl_scenario *sc_in, struct smc_mixer_config *mix)
{
  const struct sitl_scenario *sc = sc_in; /* resolved by the caller */
  smc_mixer_config_default(mix);
  /* every row of smc_params_setup.def that is the mixer's and a key: mode,
   * L, kT, kM, T_min, T_max, failsafe_u1 (ctrl.thrust) */
#define SMC_SETUP(name, af, type, unit, def, lo, hi, bounds, err, cfg_col, mix_col, scen, ...) \
  SETUP_TO_MIX_##scen(mix_col, name, type)
#include "smc_params_setup.def"
#undef SMC_SETUP
  /* T_full only scales the actuator command (unused by the simulator), but
   * must be finite and cover the range. */
  if (isfinite(sc->ctrl.T_max)) {
    mix->T_full = (float)sc->ctrl.T_max;
  } else if (!(mix->T_full > mix->T_min)) {
    mix->T_full = mix->T_min + 1.0f;
  }
}
