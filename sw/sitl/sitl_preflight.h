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
 * @file sitl/sitl_preflight.h
 * @brief Every check a run would make of its configuration, made before
 *        anything is opened or simulated, each refusal naming the key as
 *        written (with its axis), its value, its source and the rule.
 *
 * The checks are the run's own (sitl_setup.h builds the setup and checks
 * each rule once; sitl_refusal.h names the key of a core refusal), made
 * with each key's source so that a refusal names it as written.
 */

#ifndef SITL_PREFLIGHT_H
#define SITL_PREFLIGHT_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stddef.h>
#include "sitl_scenario.h"
#include "sitl_setup.h"

/**
 * Check sc (as loaded: not yet resolved) against the scenario's cross-key
 * rules, the core's model and mixer rules, and the law's constructor (the
 * core's gain rules for the sliding-mode laws). src (may be NULL) gives each
 * key's source. 0 = the run will not refuse it; nonzero with one line in err,
 * e.g. "ctrl.beta_theta = 25 (--set), ctrl.alpha = 11 (default), pitch axis:
 * refused by the core: need alpha < beta < 2 alpha".
 */
int sitl_preflight(const struct sitl_scenario *sc, const struct sitl_sources *src, char *err, size_t errlen);

/** sitl_preflight() keeping the checked setup in *s, for sitl_run_setup() (built once). */
int sitl_preflight_setup(struct sitl_setup *s, const struct sitl_scenario *sc, const struct sitl_sources *src,
                         char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

#endif /* SITL_PREFLIGHT_H */
