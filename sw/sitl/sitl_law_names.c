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
 * @brief run.law names (sitl_controllers.def) to and from enum sitl_law.
 */

#include "sitl_law_names.h"

#include <stdio.h>
#include <string.h>

static const char *const law_names[SITL_LAW_COUNT] = {
#define SITL_LAW(id, name, ops) [SITL_LAW_##id] = name,
#include "sitl_controllers.def"
#undef SITL_LAW
};

const char *sitl_law_name(enum sitl_law law)
{
  return ((unsigned)law < (unsigned)SITL_LAW_COUNT) ? law_names[law] : "?";
}

bool sitl_law_find(const char *name, enum sitl_law *law)
{
  if (name == NULL) {
    return false;
  }
  for (int i = 0; i < SITL_LAW_COUNT; i++) {
    if (strcmp(law_names[i], name) == 0) {
      if (law != NULL) {
        *law = (enum sitl_law)i;
      }
      return true;
    }
  }
  return false;
}

void sitl_law_names(char *buf, size_t len)
{
  size_t used = 0;
  if (len == 0) {
    return;
  }
  buf[0] = '\0';
  for (int i = 0; i < SITL_LAW_COUNT; i++) {
    int w = snprintf(buf + used, len - used, "%s%s", i ? ", " : "", law_names[i]);
    if (w < 0 || (size_t)w >= len - used) {
      break;
    }
    used += (size_t)w;
  }
}
