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
 * @file sitl/sitl_config.h
 * @brief Scenario -> configurations of the flight code: the core's
 *        (smc_controller.h) and the mixer's (smc_mixer.h). Between the
 *        scenario (data and parsing) and the controllers that use them.
 */

#ifndef SITL_CONFIG_H
#define SITL_CONFIG_H

#ifdef __cplusplus
extern "C" {
#endif

#include "sitl_scenario.h"
#include "smc_controller.h"
#include "smc_mixer.h"

/**
 * The core's configuration for a RESOLVED scenario (sitl_scenario_resolve:
 * no NaN model key) and law (model copy, gains, switch, dt, arm threshold,
 * hold ticks). Neither resolves nor validates: sitl_setup_build() resolves
 * once, converts once with this and validates once.
 */
void sitl_scenario_smc_config(const struct sitl_scenario *sc, enum smc_law law,
                              struct smc_config *cfg);

/** The mixer configuration of a RESOLVED scenario (the mixer's rows of
 *  smc_params_setup.def: mode, L, kT, kM, T_min, T_max, collective). */
void sitl_scenario_mixer_config(const struct sitl_scenario *sc, struct smc_mixer_config *mix);

#ifdef __cplusplus
}
#endif

#endif /* SITL_CONFIG_H */
