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
 * @file sitl/sitl_scenario_defaults.c
 * @brief Every scenario key at its default, and the defaults that depend on
 *        other keys (sitl_scenario_resolve).
 */

#include "sitl_scenario.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "smc_config.h" /* the core's defaults: smc_defaults.h, SMC_DEFAULT_LAW, SMC_DEFAULT_SWITCH */

/** run.law's default: the name of the core's SMC_DEFAULT_LAW (the registry's
 *  name of SMC_LAW_NTSMC; tests/xml/test_defaults.c checks the pair). */
#define SITL_DEFAULT_LAW_NAME "ntsmc"

/* [ctrl]: the core's gains (smc_params.def) and the shared parameters
 * (smc_params_setup.def: arming threshold, hold, the mixer's T_min and mode),
 * the one definitions shared with the airframe defaults; the controller's
 * model copy and the mixer's T_max and collective are the plant's (NaN).
 * A row of smc_params.def at its default: an AXIS row's all-axes key (its
 * per-axis keys unset, NaN), a ONE row; NaN for a SCEN PLANT row (the plant's
 * value, sitl_scenario_resolve). The double of the row's DEF token. */
#define GAIN_DEF_DEF(def) (def)
#define GAIN_DEF_PLANT(def) NAN
#define GAIN_DEFAULT_AXIS(name, v) k->name.all = (v); k->name.axis[0] = k->name.axis[1] = k->name.axis[2] = NAN;
#define GAIN_DEFAULT_ONE(name, v) k->name = (v);

/* A row of smc_params_setup.def with a key at its default: SCEN DEF the
 * double of the row's N(token) (a DEG row's in deg), PLANT and OWN NaN (the
 * plant's value, a rule of sitl_scenario_resolve). */
#define SETUP_DEF_VALUE_N(x) (x)
#define SETUP_DEF_AS_F32(d) SETUP_DEF_VALUE_##d
#define SETUP_DEF_AS_F32INF(d) SETUP_DEF_VALUE_##d
#define SETUP_DEF_AS_DEG(d) SETUP_DEF_VALUE_##d
#define SETUP_DEF_AS_U32(d) ((unsigned)SETUP_DEF_VALUE_##d)
#define SETUP_DEF_AS_MIXER(d) ((enum smc_mixer_mode)SETUP_DEF_VALUE_##d)
#define SETUP_DEFAULT_DEF(name, type, def) k->name = SETUP_DEF_AS_##type(def);
#define SETUP_DEFAULT_PLANT(name, type, def) k->name = NAN;
#define SETUP_DEFAULT_OWN(name, type, def) k->name = NAN;
#define SETUP_DEFAULT_NO(name, type, def)

static void ctrl_defaults(struct sitl_ctrl_config *k)
{
#define SMC_PARAM(name, af, axes, type, unit, def, lo, hi, bounds, err, scen, ...) \
  GAIN_DEFAULT_##axes(name, GAIN_DEF_##scen(def))
#include "smc_params.def"
#undef SMC_PARAM
#define SMC_SETUP(name, af, type, unit, def, lo, hi, bounds, err, cfg, mix, scen, ...) \
  SETUP_DEFAULT_##scen(name, type, def)
#include "smc_params_setup.def"
#undef SMC_SETUP
}

void sitl_scenario_defaults(struct sitl_scenario *sc)
{
  memset(sc, 0, sizeof *sc);
  snprintf(sc->run.law, sizeof sc->run.law, "%s", SITL_DEFAULT_LAW_NAME);
  sc->run.sw = SMC_DEFAULT_SWITCH; /* tanh, the paper's tanh(sigma) with Phi = 1 */
  sc->run.duration = 10.0;
  sc->run.seed = 1;
  sc->run.substeps = 4;

  /* CONTROL_SPEC section 2, and physics' defaults for the environment
   * (no wind, no sensor effect, no fault: the paper plant, ideal). */
  sitl_plant_config_default(&sc->plant);
  sitl_wind_config_default(&sc->wind);
  sitl_aero_config_default(&sc->aero);
  sitl_sensors_config_default(&sc->sensors);
  sitl_faults_default(&sc->fault);
  sc->loop_fault.missed_ticks = 0;
  sc->loop_fault.missed_t = 0.0;

  for (int i = 0; i < 3; i++) {
    sc->ref[i].kind = SITL_REF_CONST;
    sc->ref[i].amp_deg = 0.0;
    sc->ref[i].param = 0.0;
  }
  ctrl_defaults(&sc->ctrl);

  sc->ident.enable = 0;
  sc->ident.start = 1.0;
  for (int i = 0; i < 3; i++) {
    sc->ident.amp[i] = 0.02;
  }
  sc->ident.bit_ticks = 5;
  sc->ident.bits = 127;
  sc->ident.rest_ticks = 250;
  sc->ident.angle_max = 20.0;
  sc->ident.rate_max = 200.0;

#define SITL_MC_KEY(nm, def, lo, hi, unit, doc) sc->mc.nm = (def);
#include "sitl_mc_keys.def"
#undef SITL_MC_KEY
#define SITL_BASELINE_KEY(sec, nm, def, lo, hi, unit, doc) sc->bl.sec##_##nm = (def);
#include "sitl_baseline_keys.def"
#undef SITL_BASELINE_KEY
}

/* The controller's model copy from the plant where it was left NaN ("the
 * plant's value"), and the collective from m g: defaults that depend on
 * other keys, filled once the scenario is complete. */
void sitl_scenario_resolve(struct sitl_scenario *sc)
{
  struct sitl_ctrl_config *k = &sc->ctrl;
  const struct sitl_plant_config *p = &sc->plant;
#define INHERIT(f) if (isnan(k->f)) { k->f = p->f; }
  /* every SCEN PLANT row of smc_params_setup.def: the model copy m ... g */
#define SETUP_RESOLVE_PLANT(name) INHERIT(name)
#define SETUP_RESOLVE_DEF(name)
#define SETUP_RESOLVE_OWN(name)
#define SETUP_RESOLVE_NO(name)
#define SMC_SETUP(name, af, type, unit, def, lo, hi, bounds, err, cfg, mix, scen, ...) SETUP_RESOLVE_##scen(name)
#include "smc_params_setup.def"
#undef SMC_SETUP
  /* the SCEN OWN rows' rules: ctrl.T_max the plant's limit (none by default),
   * ctrl.thrust = ctrl.m ctrl.g below */
  INHERIT(T_max)
#undef INHERIT
  if (isnan(k->incr_act_tau)) {
    k->incr_act_tau = p->motor_tau;
  }
  if (isnan(k->thrust)) {
    k->thrust = k->m * k->g;
  }
}
