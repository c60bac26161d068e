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
 * @file sitl/physics/sitl_aero.c
 * @brief Frame drag at the centre of pressure plus lumped rotor drag / blade
 *        flapping moment (docs/SITL_MODEL.md section 3).
 */

#include "sitl_aero.h"
#include "sitl_kin.h"

#include <math.h>
#include <stdio.h>

void sitl_aero_config_default(struct sitl_aero_config *c)
{
  c->rho = 1.225;
  c->cd_area = 0.025;
  c->cp_z = 0.03;
  c->k_flap = 1.0e-3;
  c->k_rd = 0.0;
  c->z_hub = 0.0;
}

static int bad(char *err, size_t n, const char *key, const char *rule)
{
  if (err != NULL && n > 0) {
    snprintf(err, n, "%s %s", key, rule);
  }
  return -1;
}

int sitl_aero_config_validate(const struct sitl_aero_config *c, char *err, size_t n)
{
  const struct { const char *key; double v; } nonneg[] = {
    { "aero.rho", c->rho }, { "aero.cd_area", c->cd_area },
    { "aero.k_flap", c->k_flap }, { "aero.k_rd", c->k_rd },
  };
  for (size_t i = 0; i < sizeof(nonneg) / sizeof(nonneg[0]); i++) {
    if (!isfinite(nonneg[i].v) || nonneg[i].v < 0.0) {
      return bad(err, n, nonneg[i].key, "must be finite and >= 0");
    }
  }
  if (!isfinite(c->cp_z)) {
    return bad(err, n, "aero.cp_z", "must be finite");
  }
  if (!isfinite(c->z_hub)) {
    return bad(err, n, "aero.z_hub", "must be finite");
  }
  return 0;
}

void sitl_aero_ned_to_body(const double eul[3], const double v_ned[3], double v_body[3])
{
  double R[3][3];
  sitl_kin_dcm(eul, R);
  sitl_aero_rotate_to_body(R, v_ned, v_body);
}
