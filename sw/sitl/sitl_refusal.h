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
 * @file sitl/sitl_refusal.h
 * @brief A core refusal (a typed code, smc_config.h, that names a rule, not
 *        a key) as one line naming the key as written (with its axis), its
 *        value, its source and the rule, mapped on the host side without
 *        changing the core: per-axis rules are found by validating a copy of
 *        the gains per axis, and a rule over several fields is narrowed to
 *        the fields that break it on their own.
 */

#ifndef SITL_REFUSAL_H
#define SITL_REFUSAL_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stddef.h>

#include "sitl_scenario.h"
#include "smc_config.h"

/**
 * Write the refusal of code e for cfg (the core's configuration built from
 * sc) into err, e.g. "ctrl.beta_theta = 25 (--set), ctrl.alpha = 11
 * (default), pitch axis: refused by the core: need alpha < beta < 2 alpha".
 * src (may be NULL) gives each key's source. @return 1.
 */
int sitl_refuse_core(const struct sitl_scenario *sc, const struct sitl_sources *src,
                     const struct smc_config *cfg, enum smc_err e, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

#endif /* SITL_REFUSAL_H */
