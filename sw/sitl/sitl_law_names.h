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
 * @file sitl/sitl_law_names.h
 * @brief The run.law names of the SITL (sitl_controllers.def) as an enum: what the
 *        scenario needs to check run.law and [law.NAME], without the
 *        controllers (sitl_controller.h builds its registry on the same list).
 */

#ifndef SITL_LAW_NAMES_H
#define SITL_LAW_NAMES_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stdbool.h>
#include <stddef.h>

/** One value per row of sitl_controllers.def, in its order. */
enum sitl_law {
#define SITL_LAW(id, name, ops) SITL_LAW_##id,
#include "sitl_controllers.def"
#undef SITL_LAW
  SITL_LAW_COUNT ///< number of laws, not a law
};

/** run.law name of law ("?" out of range). */
const char *sitl_law_name(enum sitl_law law);

/**
 * Whether name (NULL accepted: false) is a run.law name; if so and law is
 * not NULL, its enum value is stored there.
 */
bool sitl_law_find(const char *name, enum sitl_law *law);

/** "smc, ntsmc, svntsmc[, ...]" into buf (always NUL-terminated), for messages. */
void sitl_law_names(char *buf, size_t len);

#ifdef __cplusplus
}
#endif

#endif /* SITL_LAW_NAMES_H */
