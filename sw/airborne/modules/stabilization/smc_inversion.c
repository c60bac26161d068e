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
 * @file modules/stabilization/smc_inversion.c
 * @brief The model constants of the inversion (CONTROL_SPEC 4, paper
 *        Eqs. 14-16), derived once per model.
 */

#include "smc_inversion.h"

SMC_COLD void smc_model_coeffs_from_model(const struct smc_model *m, struct smc_model_coeffs *mc)
{
  const float mc2 = m->m * m->c * m->c;
  const float jx = m->Jxx + mc2; /* Jx' */
  const float jy = m->Jyy + mc2; /* Jy' */
  mc->j[0] = jx;
  mc->j[1] = jy;
  mc->j[2] = m->Jzz;
  mc->cor[0] = (m->Jzz - m->Jyy - mc2);
  mc->cor[1] = (m->Jxx + mc2 - m->Jzz);
  mc->cor[2] = (m->Jyy - m->Jxx);
  mc->jr = m->Jr;
  mc->mgc = m->m * m->g * m->c;
}
