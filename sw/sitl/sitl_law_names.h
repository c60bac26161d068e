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
 * @brief The names run.law accepts, for the scenario's parser and checks.
 *
 * Why a seam of its own: the scenario is the lowest layer of the simulator
 * (plain data and parsing) and must not include the controller registry
 * (sitl_controller.h), which itself builds controllers from a scenario.
 * The scenario asks only these two questions; sitl_law_names.c answers them
 * from the registry's table.
 */

#ifndef SITL_LAW_NAMES_H
#define SITL_LAW_NAMES_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stdbool.h>
#include <stddef.h>

/** True when name is a law of the controller registry (a valid run.law). */
bool sitl_law_name_known(const char *name);

/** The valid names, "smc, ntsmc, svntsmc[, ...]", into buf (always NUL-terminated). */
void sitl_law_names(char *buf, size_t len);

#ifdef __cplusplus
}
#endif

#endif /* SITL_LAW_NAMES_H */
