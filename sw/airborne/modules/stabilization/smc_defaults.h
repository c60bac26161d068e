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
 * @brief The one definition of every parameter default of the core: the
 *        paper's 3-DOF test bed and gains (CONTROL_SPEC section 2), the
 *        observer's, the mixer's rotor limits, the command limits and the
 *        bad-input hold (CONTROL_SPEC section 6).
 *
 * The gains are not here: each is one row of smc_params.def (its default,
 * range, unit, description and airframe define).
 * Read by smc_config_default() and smc_mixer_config_default() (float), by
 * the airframe defaults of the Paparazzi modules (smc_airframe_defaults.h,
 * double literals as the airframe generator writes them) and by the SITL
 * scenario's defaults (double). The numbers are plain decimal tokens so that
 * every user gets the value it always had: SMC_DEFAULT_F(SMC_DEFAULT_MASS) is
 * the float literal 0.42f, SMC_DEFAULT_MASS the double 0.42; a float user never
 * rounds through double. tests/xml/test_defaults.c compares these values
 * with the module XML's documented defaults.
 *
 * No Paparazzi header, no code: a header of constants.
 */

#ifndef SMC_DEFAULTS_H
#define SMC_DEFAULTS_H

#include "smc_units.h" /* SMC_PI, SMC_DEG2RAD, SMC_PERIOD_S_D, SMC_FLOAT_LITERAL */

/** A default token as a float literal: SMC_DEFAULT_F(0.42) is 0.42f. */
#define SMC_DEFAULT_F(x) SMC_FLOAT_LITERAL(x)

/* ---- the paper's test-bed model (CONTROL_SPEC section 2), SI ---- */
#define SMC_DEFAULT_MASS 0.42    ///< m, kg
#define SMC_DEFAULT_ARM 0.18     ///< L, rotor to centre, m
#define SMC_DEFAULT_JXX 1.8e-3   ///< kg m^2
#define SMC_DEFAULT_JYY 1.8e-3   ///< kg m^2
#define SMC_DEFAULT_JZZ 4.7e-3   ///< kg m^2
#define SMC_DEFAULT_JR 1.85e-5   ///< rotor inertia, kg m^2
#define SMC_DEFAULT_KT 5.7e-6    ///< thrust coefficient, N s^2
#define SMC_DEFAULT_KM 1.7e-7    ///< drag-torque coefficient, N m s^2
#define SMC_DEFAULT_COM 3e-2     ///< c, pivot to CoM along +z body, m
#define SMC_DEFAULT_GRAVITY 9.81 ///< g, m/s^2

/* ---- the gains (CONTROL_SPEC section 4), the observer's (4.5) and the
 * incremental laws' (4.7): their defaults are the rows of smc_params.def ---- */

/* ---- run-time parameters (CONTROL_SPEC sections 4.3 and 6) ---- */
#define SMC_DEFAULT_DT SMC_PERIOD_S_D    ///< control period, s (500 Hz)
#define SMC_DEFAULT_ARM_THRESHOLD_DEG 1.0 ///< setpoint step that re-arms an SVNTSMC axis, deg
/** The same in rad, float (what the core stores). */
#define SMC_DEFAULT_ARM_THRESHOLD (SMC_DEFAULT_F(SMC_DEFAULT_ARM_THRESHOLD_DEG) * SMC_DEG2RAD)
#define SMC_DEFAULT_HOLD_TICKS 10 ///< ticks the last valid command is held on bad input
#define SMC_DEFAULT_U_MAX 1.0    ///< final torque clamp per axis, N m

/* ---- command limits (CONTROL_SPEC sections 2 and 6), rad, float ---- */
#define SMC_DEFAULT_PHI_MIN (-SMC_PI / 3.0f)         ///< -pi/3
#define SMC_DEFAULT_PHI_MAX (5.0f * SMC_PI / 12.0f)  ///< 5 pi/12
#define SMC_DEFAULT_THETA_MIN (-SMC_PI / 3.0f)       ///< -pi/3
#define SMC_DEFAULT_THETA_MAX (SMC_PI / 3.0f)        ///< pi/3

/* ---- the mixer's rotor limits (CONTROL_SPEC section 5) ---- */
#define SMC_DEFAULT_T_MIN 0.096  ///< minimum rotor thrust, N
#define SMC_DEFAULT_T_MAX 2.5    ///< maximum rotor thrust, N

#endif /* SMC_DEFAULTS_H */
