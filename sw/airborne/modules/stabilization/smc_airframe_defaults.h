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
 * @file modules/stabilization/smc_airframe_defaults.h
 * @brief Airframe defines of the SMC stabilization and SMC motor-mixing
 *        modules, with their defaults (the paper's 3-DOF test bed,
 *        CONTROL_SPEC section 2). Shared by both modules so that the torque
 *        scaling of the commands is the same on both sides.
 *
 * The defaults the core shares (model, gains, observer, slope function,
 * limits, hold, rotor thrusts) and the reference model's are not retyped
 * here: each is a row of smc_params.def, smc_params_setup.def or
 * smc_params_ref.def, whose define and default the
 * generated smc_params_airframe.h holds, the value smc_config_default() and
 * the SITL scenario use too (tests/xml/test_params.c and test_defaults.c
 * compare them with the module XML). Only the modules' own defines (law,
 * switch, torque scaling, servo map) have their number here.
 *
 * Include after "generated/airframe.h". Every value may be overridden in the
 * airframe file, section prefix STABILIZATION_SMC_ (and SMC_MOTOR_MIXING_
 * for the mixer-only ones). SI units everywhere (rad, rad/s, N, N m, kg, m).
 * An airframe value is written as a double literal by the generator: the
 * code converts each with SMC_AF_F() so no float is promoted to double.
 *
 * Torque scaling. The stabilization writes cmd[COMMAND_ROLL] =
 * u2 / U_MAX_ROLL * MAX_PPRZ (same for pitch with u3, yaw with u4), clamped
 * to [-MAX_PPRZ, MAX_PPRZ]; the mixer inverts it. The default maxima are the
 * rotor authority of the X frame of CONTROL_SPEC Eq. 7 with every rotor
 * between T_MIN and T_MAX: two rotors at T_MAX and two at T_MIN give
 *   u2max = u3max = (sqrt2/2) L 2 (T_MAX - T_MIN)   (0.612 N m by default),
 *   u4max = (kM/kT) 2 (T_MAX - T_MIN)               (0.143 N m by default),
 * so MAX_PPRZ is the largest torque the rotors can make at all and the
 * command resolution is u_max / 9600 (6.4e-5 N m roll, 1.5e-5 N m yaw).
 */

#ifndef SMC_AIRFRAME_DEFAULTS_H
#define SMC_AIRFRAME_DEFAULTS_H

#include "smc_config.h" /* the core's defaults (smc_defaults.h), enum smc_law, enum smc_switch */

/** An airframe value as a float (the generator writes double literals). */
#define SMC_AF_F(x) ((float)(x))

/* ---- laws (CONTROL_SPEC section 4); law: 0 SMC, 1 NTSMC, 2 SVNTSMC, 3 SVNTSMC_FA,
 * 4 NTSMC_DOB, 5 SVNTSMC_DOB, 6 SMC_DOB, 7 ISMC, 8 INTSMC (enum smc_law) ---- */
#ifndef STABILIZATION_SMC_LAW
#define STABILIZATION_SMC_LAW SMC_DEFAULT_LAW ///< enum smc_law
#endif
#ifndef STABILIZATION_SMC_SWITCH
#define STABILIZATION_SMC_SWITCH SMC_DEFAULT_SWITCH ///< 0 sign(sigma), 1 tanh(sigma/Phi)
#endif

/* ---- the gains: STABILIZATION_SMC_<AF> (+ _PHI, _THETA, _PSI per axis)
 * for every row of smc_params.def, and the shared parameters with an
 * airframe define (smc_params_setup.def: the model MASS ... GRAVITY,
 * ARM_THRESHOLD, HOLD_TICKS, PHI_MIN ... THETA_MAX, T_MIN, T_MAX), and the
 * reference model's (smc_params_ref.def: USE_REF, REF_OMEGA_P ...
 * REF_MAX_RDOT), generated from the tables ---- */
#include "smc_params_airframe.h"

/* ---- rotors, mode, torque scaling ---- */
#ifndef STABILIZATION_SMC_TESTBED
#define STABILIZATION_SMC_TESTBED 1        ///< 1: 3-DOF test bed (Eq. 38 collective), 0: flight
#endif
#ifndef STABILIZATION_SMC_IN_FLIGHT_THRUST
/** flight mode: collective (N) under which the laws are held reset with zero
 *  torque even when Paparazzi reports in_flight (every rotor at idle) */
#define STABILIZATION_SMC_IN_FLIGHT_THRUST (4.0f * SMC_AF_F(STABILIZATION_SMC_T_MIN))
#endif
#ifndef STABILIZATION_SMC_U_MAX_ROLL
/** roll torque at |cmd| = MAX_PPRZ, N m: (sqrt2/2) L 2 (T_max - T_min) */
#define STABILIZATION_SMC_U_MAX_ROLL (0.70710678f * SMC_AF_F(STABILIZATION_SMC_ARM) * 2.0f * \
  (SMC_AF_F(STABILIZATION_SMC_T_MAX) - SMC_AF_F(STABILIZATION_SMC_T_MIN)))
#endif
#ifndef STABILIZATION_SMC_U_MAX_PITCH
/** pitch torque at |cmd| = MAX_PPRZ, N m: (sqrt2/2) L 2 (T_max - T_min) */
#define STABILIZATION_SMC_U_MAX_PITCH (0.70710678f * SMC_AF_F(STABILIZATION_SMC_ARM) * 2.0f * \
  (SMC_AF_F(STABILIZATION_SMC_T_MAX) - SMC_AF_F(STABILIZATION_SMC_T_MIN)))
#endif
#ifndef STABILIZATION_SMC_U_MAX_YAW
/** yaw torque at |cmd| = MAX_PPRZ, N m: (kM/kT) 2 (T_max - T_min) */
#define STABILIZATION_SMC_U_MAX_YAW (SMC_AF_F(STABILIZATION_SMC_KM) / SMC_AF_F(STABILIZATION_SMC_KT) * 2.0f * \
  (SMC_AF_F(STABILIZATION_SMC_T_MAX) - SMC_AF_F(STABILIZATION_SMC_T_MIN)))
#endif

/** Torque scale used instead of an invalid U_MAX_* (not finite or <= 0), N m. */
#define SMC_AF_U_MAX_FALLBACK 1.0f

/**
 * The torque scale actually used by both modules: the airframe value when
 * it is finite and > 0, SMC_AF_U_MAX_FALLBACK otherwise (e.g. T_MAX = inf
 * makes the default infinite). Both sides apply the same rule, so their
 * scalings still cancel.
 */
static inline float smc_af_u_max(float u)
{
  return (u > 0.0f && u < 1e30f) ? u : SMC_AF_U_MAX_FALLBACK;
}

/* ---- mixer module only (prefix SMC_MOTOR_MIXING_) ---- */
#ifndef SMC_MOTOR_MIXING_MAP_THRUST
#define SMC_MOTOR_MIXING_MAP_THRUST 0      ///< 0: motor command linear in Omega_i, 1: in T_i
#endif
#ifndef SMC_MOTOR_MIXING_T_FULL
#define SMC_MOTOR_MIXING_T_FULL STABILIZATION_SMC_T_MAX ///< rotor thrust at motor command MAX_PPRZ, N
#endif
#ifndef SMC_MOTOR_MIXING_THRUST_FULL
/** collective u1 at COMMAND_THRUST = MAX_PPRZ (flight mode), N */
#define SMC_MOTOR_MIXING_THRUST_FULL (4.0f * SMC_AF_F(STABILIZATION_SMC_T_MAX))
#endif
#ifndef SMC_MOTOR_MIXING_FAILSAFE_THRUST
/** collective of the safe command in flight mode, N (test bed: every rotor at T_min) */
#define SMC_MOTOR_MIXING_FAILSAFE_THRUST (4.0f * SMC_AF_F(STABILIZATION_SMC_T_MIN))
#endif
#ifndef SMC_MOTOR_MIXING_STOP_MOTOR
#define SMC_MOTOR_MIXING_STOP_MOTOR (-MAX_PPRZ) ///< motor command when the motors are off
#endif
/* servo index (airframe servos section, SERVO_<NAME>_IDX) of each rotor of
 * CONTROL_SPEC Eq. 7: the mixer writes actuators_pprz[] in servo order */
#ifndef SMC_MOTOR_MIXING_SERVO_REAR_LEFT
#define SMC_MOTOR_MIXING_SERVO_REAR_LEFT 0   ///< servo of rotor 1 (CCW)
#endif
#ifndef SMC_MOTOR_MIXING_SERVO_REAR_RIGHT
#define SMC_MOTOR_MIXING_SERVO_REAR_RIGHT 1  ///< servo of rotor 2 (CW)
#endif
#ifndef SMC_MOTOR_MIXING_SERVO_FRONT_RIGHT
#define SMC_MOTOR_MIXING_SERVO_FRONT_RIGHT 2 ///< servo of rotor 3 (CCW)
#endif
#ifndef SMC_MOTOR_MIXING_SERVO_FRONT_LEFT
#define SMC_MOTOR_MIXING_SERVO_FRONT_LEFT 3  ///< servo of rotor 4 (CW)
#endif

#endif /* SMC_AIRFRAME_DEFAULTS_H */
