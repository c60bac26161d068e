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
 * @file sitl/sitl_controller.h
 * @brief Registry of the SITL controllers: one row per run.law value
 *        (sitl_controllers.def), with its name and ops (sitl_controller_ops.h), as
 *        Crazyflie's table of controllers. Every lookup by name goes through
 *        it.
 */

#ifndef SITL_CONTROLLER_H
#define SITL_CONTROLLER_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stddef.h>
#include "sitl_controller_ops.h"
#include "sitl_law_names.h"

/** One row of the registry. */
struct sitl_controller {
  enum sitl_law law;                      ///< its enum value (index in the registry)
  const char *name;                       ///< run.law value
  const struct sitl_controller_ops *ops;  ///< its adapter
};

/** The registered law called name (NULL accepted), or NULL. */
const struct sitl_controller *sitl_controller_find(const char *name);

/** Number of registered laws (SITL_LAW_COUNT). */
size_t sitl_controller_count(void);

/** The i-th registered law, whose law is i (NULL past the end). */
const struct sitl_controller *sitl_controller_at(size_t i);

/** "smc, ntsmc, svntsmc[, ...]" into buf (always NUL-terminated). */
void sitl_controller_names(char *buf, size_t len);

#ifdef __cplusplus
}
#endif

#endif /* SITL_CONTROLLER_H */
