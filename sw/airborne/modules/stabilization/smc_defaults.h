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
 * @file modules/stabilization/smc_defaults.h
 * @brief The defaults of the core's parameters that are in neither table:
 *        the control period and the final torque clamp (CONTROL_SPEC
 *        section 6).
 *
 * Every other default is a row: the gains of smc_params.def, the model copy,
 * the arming threshold, the hold, the command limits and the mixer's rotor
 * limits of smc_params_setup.def (default, range, unit, description,
 * airframe define, where it applies). The numbers are plain decimal tokens:
 * SMC_DEFAULT_F(x) is the float literal x##f, so a float user never rounds
 * through double.
 *
 * No Paparazzi header, no code: a header of constants.
 */

#ifndef SMC_DEFAULTS_H
#define SMC_DEFAULTS_H

#include "smc_units.h" /* SMC_PI, SMC_DEG2RAD, SMC_PERIOD_S_D, SMC_FLOAT_LITERAL */

/** A default token as a float literal: SMC_DEFAULT_F(0.42) is 0.42f. */
#define SMC_DEFAULT_F(x) SMC_FLOAT_LITERAL(x)

/* ---- the paper's test-bed model (CONTROL_SPEC section 2), the arming
 * threshold, the hold, the command limits and the mixer's rotor limits:
 * their defaults are the rows of smc_params_setup.def; the gains (section 4),
 * the observer's (4.5) and the incremental laws' (4.7) the rows of
 * smc_params.def ---- */

/* ---- run-time parameters of the core alone (CONTROL_SPEC section 6) ---- */
#define SMC_DEFAULT_DT SMC_PERIOD_S_D    ///< control period, s (500 Hz)
#define SMC_DEFAULT_U_MAX 1.0    ///< final torque clamp per axis, N m

#endif /* SMC_DEFAULTS_H */
