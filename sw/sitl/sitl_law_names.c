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
 * @file sitl/sitl_law_names.c
 * @brief The names run.law accepts (sitl_law_names.h): the controller
 *        registry's names.
 */

#include "sitl_law_names.h"

#include "sitl_controller.h"

bool sitl_law_name_known(const char *name)
{
  return sitl_controller_find(name) != NULL;
}

void sitl_law_names(char *buf, size_t len)
{
  sitl_controller_names(buf, len);
}
