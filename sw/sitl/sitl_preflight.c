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
 * @file sitl/sitl_preflight.c
 * @brief Pre-run checks (sitl_preflight.h): the run's own setup, built and
 *        checked with each key's source, and the law's constructor tried.
 */

#include "sitl_preflight.h"

int sitl_preflight_setup(struct sitl_setup *s, const struct sitl_scenario *sc, const struct sitl_sources *src,
                         char *err, size_t errlen)
{
  if (sitl_setup_build(s, sc, src, err, errlen) != 0) {
    return 1;
  }
  void *ctrl = sitl_setup_controller(s, err, errlen);
  if (ctrl == NULL) {
    return 1;
  }
  s->ops->destroy(ctrl);
  return 0;
}

int sitl_preflight(const struct sitl_scenario *sc, const struct sitl_sources *src, char *err, size_t errlen)
{
  struct sitl_setup s;
  return sitl_preflight_setup(&s, sc, src, err, errlen);
}
