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
 * @file sitl/sitl_controller.c
 * @brief Registry of the SITL controllers: the rows of sitl_controllers.def, each
 *        with its name and its adapter's ops.
 */

#include "sitl_controller.h"

#include <stdio.h>

static const struct sitl_controller registry[SITL_LAW_COUNT] = {
#define SITL_LAW(id, name, ops) [SITL_LAW_##id] = { SITL_LAW_##id, name, &ops },
#include "sitl_controllers.def"
#undef SITL_LAW
};

size_t sitl_controller_count(void)
{
  return sizeof registry / sizeof registry[0];
}

const struct sitl_controller *sitl_controller_at(size_t i)
{
  return (i < sitl_controller_count()) ? &registry[i] : NULL;
}

const struct sitl_controller *sitl_controller_find(const char *name)
{
  enum sitl_law law;
  return sitl_law_find(name, &law) ? &registry[law] : NULL;
}

void sitl_controller_names(char *buf, size_t len)
{
  sitl_law_names(buf, len);
}
