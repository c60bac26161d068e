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
 * @file modules/stabilization/smc_params_airframe.h
 * @brief GENERATED from smc_params.def by sw/tools/smc_params_gen (make params;
 *        CTest params_generated fails when it differs): do not edit. The
 *        default of every gain's airframe define STABILIZATION_SMC_<AF>
 *        (per axis _PHI, _THETA, _PSI), the row's DEF token as written,
 *        of every shared parameter's (smc_params_setup.def) and of the
 *        reference model's (smc_params_ref.def, per axis P, Q, R).
 *        Included by smc_airframe_defaults.h.
 */

#ifndef SMC_PARAMS_AIRFRAME_H
#define SMC_PARAMS_AIRFRAME_H

#ifndef STABILIZATION_SMC_XI_PHI
#define STABILIZATION_SMC_XI_PHI 0.5 ///< NTSMC surface gain xi, roll, (0, inf)
#endif
#ifndef STABILIZATION_SMC_XI_THETA
#define STABILIZATION_SMC_XI_THETA 0.5 ///< NTSMC surface gain xi, pitch, (0, inf)
#endif
#ifndef STABILIZATION_SMC_XI_PSI
#define STABILIZATION_SMC_XI_PSI 0.5 ///< NTSMC surface gain xi, yaw, (0, inf)
#endif
#ifndef STABILIZATION_SMC_MU_PHI
#define STABILIZATION_SMC_MU_PHI 6.0 ///< switching gain mu, roll, (0, inf)
#endif
#ifndef STABILIZATION_SMC_MU_THETA
#define STABILIZATION_SMC_MU_THETA 6.0 ///< switching gain mu, pitch, (0, inf)
#endif
#ifndef STABILIZATION_SMC_MU_PSI
#define STABILIZATION_SMC_MU_PSI 6.0 ///< switching gain mu, yaw, (0, inf)
#endif
#ifndef STABILIZATION_SMC_ALPHA_PHI
#define STABILIZATION_SMC_ALPHA_PHI 11 ///< NTSMC exponent numerator alpha, alpha < beta < 2 alpha, roll, odd, [1, 2147483647]
#endif
#ifndef STABILIZATION_SMC_ALPHA_THETA
#define STABILIZATION_SMC_ALPHA_THETA 11 ///< NTSMC exponent numerator alpha, alpha < beta < 2 alpha, pitch, odd, [1, 2147483647]
#endif
#ifndef STABILIZATION_SMC_ALPHA_PSI
#define STABILIZATION_SMC_ALPHA_PSI 11 ///< NTSMC exponent numerator alpha, alpha < beta < 2 alpha, yaw, odd, [1, 2147483647]
#endif
#ifndef STABILIZATION_SMC_BETA_PHI
#define STABILIZATION_SMC_BETA_PHI 13 ///< NTSMC exponent denominator beta, roll, odd, [1, 2147483647]
#endif
#ifndef STABILIZATION_SMC_BETA_THETA
#define STABILIZATION_SMC_BETA_THETA 13 ///< NTSMC exponent denominator beta, pitch, odd, [1, 2147483647]
#endif
#ifndef STABILIZATION_SMC_BETA_PSI
#define STABILIZATION_SMC_BETA_PSI 13 ///< NTSMC exponent denominator beta, yaw, odd, [1, 2147483647]
#endif
#ifndef STABILIZATION_SMC_LAMBDA_PHI
#define STABILIZATION_SMC_LAMBDA_PHI 5.0 ///< SMC surface slope lambda, roll, 1/s, (0, inf)
#endif
#ifndef STABILIZATION_SMC_LAMBDA_THETA
#define STABILIZATION_SMC_LAMBDA_THETA 5.0 ///< SMC surface slope lambda, pitch, 1/s, (0, inf)
#endif
#ifndef STABILIZATION_SMC_LAMBDA_PSI
#define STABILIZATION_SMC_LAMBDA_PSI 5.0 ///< SMC surface slope lambda, yaw, 1/s, (0, inf)
#endif
#ifndef STABILIZATION_SMC_DOB_L_PHI
#define STABILIZATION_SMC_DOB_L_PHI 30.0 ///< disturbance-observer gain L of the *_dob laws, L dt < 2, roll, 1/s, (0, inf)
#endif
#ifndef STABILIZATION_SMC_DOB_L_THETA
#define STABILIZATION_SMC_DOB_L_THETA 30.0 ///< disturbance-observer gain L of the *_dob laws, L dt < 2, pitch, 1/s, (0, inf)
#endif
#ifndef STABILIZATION_SMC_DOB_L_PSI
#define STABILIZATION_SMC_DOB_L_PSI 30.0 ///< disturbance-observer gain L of the *_dob laws, L dt < 2, yaw, 1/s, (0, inf)
#endif
#ifndef STABILIZATION_SMC_DOB_TAU_PHI
#define STABILIZATION_SMC_DOB_TAU_PHI 0.02 ///< low-pass time constant of the disturbance estimate (0: none), roll, s, [0, inf)
#endif
#ifndef STABILIZATION_SMC_DOB_TAU_THETA
#define STABILIZATION_SMC_DOB_TAU_THETA 0.02 ///< low-pass time constant of the disturbance estimate (0: none), pitch, s, [0, inf)
#endif
#ifndef STABILIZATION_SMC_DOB_TAU_PSI
#define STABILIZATION_SMC_DOB_TAU_PSI 0.02 ///< low-pass time constant of the disturbance estimate (0: none), yaw, s, [0, inf)
#endif
#ifndef STABILIZATION_SMC_DOB_MAX_PHI
#define STABILIZATION_SMC_DOB_MAX_PHI 200.0 ///< clamp of the disturbance estimate, roll, rad/s^2, (0, inf)
#endif
#ifndef STABILIZATION_SMC_DOB_MAX_THETA
#define STABILIZATION_SMC_DOB_MAX_THETA 200.0 ///< clamp of the disturbance estimate, pitch, rad/s^2, (0, inf)
#endif
#ifndef STABILIZATION_SMC_DOB_MAX_PSI
#define STABILIZATION_SMC_DOB_MAX_PSI 200.0 ///< clamp of the disturbance estimate, yaw, rad/s^2, (0, inf)
#endif
#ifndef STABILIZATION_SMC_PHI_BL
#define STABILIZATION_SMC_PHI_BL 1.0 ///< boundary layer Phi of tanh(sigma/Phi), (0, inf)
#endif
#ifndef STABILIZATION_SMC_TAU_F
#define STABILIZATION_SMC_TAU_F 1.0 ///< SVNTSMC slope-function time constant tau_f, s, (0, inf)
#endif
#ifndef STABILIZATION_SMC_F_MIN
#define STABILIZATION_SMC_F_MIN 0.1 ///< SVNTSMC lower clamp of the slope-function start f0, (0, 1]
#endif
#ifndef STABILIZATION_SMC_F_MAX
#define STABILIZATION_SMC_F_MAX 10.0 ///< SVNTSMC upper clamp of f0 (f0 of a step from rest), [1, inf)
#endif
#ifndef STABILIZATION_SMC_INCR_WN
#define STABILIZATION_SMC_INCR_WN 50.265482 ///< ismc/intsmc second-order gyro/actuator filter natural frequency (2 pi 8 Hz), wn dt < pi, rad/s, (0, inf)
#endif
#ifndef STABILIZATION_SMC_INCR_ZETA
#define STABILIZATION_SMC_INCR_ZETA 0.70710678 ///< ismc/intsmc filter damping ratio, (0, 10]
#endif
#ifndef STABILIZATION_SMC_INCR_ACT_TAU
#define STABILIZATION_SMC_INCR_ACT_TAU 0.02 ///< ismc/intsmc first-order actuator (rotor) model time constant (0: none; SITL default plant.motor_tau), s, [0, inf)
#endif

/* the shared parameters with an airframe define (smc_params_setup.def) */
#ifndef STABILIZATION_SMC_ARM_THRESHOLD
#define STABILIZATION_SMC_ARM_THRESHOLD (1.0f * SMC_DEG2RAD) ///< setpoint step that re-arms an SVNTSMC axis (1 deg), rad, (0, inf) (core, scenario, airframe)
#endif
#ifndef STABILIZATION_SMC_HOLD_TICKS
#define STABILIZATION_SMC_HOLD_TICKS 10 ///< ticks the last valid command is held on bad input, ticks, [0, 4294967295] (core, scenario, airframe)
#endif
#ifndef STABILIZATION_SMC_T_MIN
#define STABILIZATION_SMC_T_MIN 0.096 ///< minimum rotor thrust of the mixer, T_min < T_max, N, [0, inf) (mixer, scenario, airframe)
#endif
#ifndef STABILIZATION_SMC_T_MAX
#define STABILIZATION_SMC_T_MAX 2.5 ///< maximum rotor thrust of the mixer (inf: none; SITL default plant.T_max), N, (0, inf] (mixer, scenario, airframe)
#endif
#ifndef STABILIZATION_SMC_MASS
#define STABILIZATION_SMC_MASS 0.42 ///< controller's model: mass m, kg, (0, inf) (core, scenario, airframe)
#endif
#ifndef STABILIZATION_SMC_ARM
#define STABILIZATION_SMC_ARM 0.18 ///< controller's model: rotor arm L (rotor to centre), m, (0, inf) (core, mixer, scenario, airframe)
#endif
#ifndef STABILIZATION_SMC_JXX
#define STABILIZATION_SMC_JXX 1.8e-3 ///< controller's model: inertia about body x, kg m^2, (0, inf) (core, scenario, airframe)
#endif
#ifndef STABILIZATION_SMC_JYY
#define STABILIZATION_SMC_JYY 1.8e-3 ///< controller's model: inertia about body y, kg m^2, (0, inf) (core, scenario, airframe)
#endif
#ifndef STABILIZATION_SMC_JZZ
#define STABILIZATION_SMC_JZZ 4.7e-3 ///< controller's model: inertia about body z, kg m^2, (0, inf) (core, scenario, airframe)
#endif
#ifndef STABILIZATION_SMC_JR
#define STABILIZATION_SMC_JR 1.85e-5 ///< controller's model: rotor inertia Jr (0: no gyroscopic terms), kg m^2, [0, inf) (core, scenario, airframe)
#endif
#ifndef STABILIZATION_SMC_KT
#define STABILIZATION_SMC_KT 5.7e-6 ///< controller's model: thrust coefficient kT, T = kT Omega^2, N s^2, (0, inf) (core, mixer, scenario, airframe)
#endif
#ifndef STABILIZATION_SMC_KM
#define STABILIZATION_SMC_KM 1.7e-7 ///< controller's model: drag-torque coefficient kM, M = kM Omega^2, N m s^2, (0, inf) (core, mixer, scenario, airframe)
#endif
#ifndef STABILIZATION_SMC_COM_OFFSET
#define STABILIZATION_SMC_COM_OFFSET 3e-2 ///< controller's model: pivot to CoM along +z body, c (0 in free flight), m, (-inf, inf) (core, scenario, airframe)
#endif
#ifndef STABILIZATION_SMC_GRAVITY
#define STABILIZATION_SMC_GRAVITY 9.81 ///< controller's model: gravity g, m/s^2, [0, inf) (core, scenario, airframe)
#endif
#ifndef STABILIZATION_SMC_PHI_MIN
#define STABILIZATION_SMC_PHI_MIN (-SMC_PI / 3.0f) ///< roll setpoint lower limit (-pi/3), rad, (-inf, 0) (core, airframe)
#endif
#ifndef STABILIZATION_SMC_PHI_MAX
#define STABILIZATION_SMC_PHI_MAX (5.0f * SMC_PI / 12.0f) ///< roll setpoint upper limit (5 pi/12), rad, (0, inf) (core, airframe)
#endif
#ifndef STABILIZATION_SMC_THETA_MIN
#define STABILIZATION_SMC_THETA_MIN (-SMC_PI / 3.0f) ///< pitch setpoint lower limit (-pi/3), rad, (-inf, 0) (core, airframe)
#endif
#ifndef STABILIZATION_SMC_THETA_MAX
#define STABILIZATION_SMC_THETA_MAX (SMC_PI / 3.0f) ///< pitch setpoint upper limit (pi/3), rad, (0, inf) (core, airframe)
#endif

/** The mixer's members read from an airframe define: X(MEMBER, DEFINE, TYPE) for every
 *  row of smc_params_setup.def with a mixer member (MIX) and an airframe define (AF),
 *  read by the mixer module (smc_motor_mixing.c). */
#define SMC_PARAMS_AF_MIXER_ROWS(X) \
  X(T_min, STABILIZATION_SMC_T_MIN, F32) \
  X(T_max, STABILIZATION_SMC_T_MAX, F32INF) \
  X(L, STABILIZATION_SMC_ARM, F32) \
  X(kT, STABILIZATION_SMC_KT, F32) \
  X(kM, STABILIZATION_SMC_KM, F32)

/* the reference model's parameters (smc_params_ref.def) */
#ifndef STABILIZATION_SMC_USE_REF
#define STABILIZATION_SMC_USE_REF 1 ///< 1: second-order reference model on the setpoint; 0: raw setpoint to the law (the paper's steps), bool, 0 or 1 (airframe, GCS)
#endif
#ifndef STABILIZATION_SMC_REF_OMEGA_P
#define STABILIZATION_SMC_REF_OMEGA_P 10.0 ///< reference model natural frequency, roll, rad/s, (0, inf) (airframe)
#endif
#ifndef STABILIZATION_SMC_REF_OMEGA_Q
#define STABILIZATION_SMC_REF_OMEGA_Q 10.0 ///< reference model natural frequency, pitch, rad/s, (0, inf) (airframe)
#endif
#ifndef STABILIZATION_SMC_REF_OMEGA_R
#define STABILIZATION_SMC_REF_OMEGA_R 5.0 ///< reference model natural frequency, yaw, rad/s, (0, inf) (airframe)
#endif
#ifndef STABILIZATION_SMC_REF_ZETA_P
#define STABILIZATION_SMC_REF_ZETA_P 0.9 ///< reference model damping ratio, roll, (0, inf) (airframe)
#endif
#ifndef STABILIZATION_SMC_REF_ZETA_Q
#define STABILIZATION_SMC_REF_ZETA_Q 0.9 ///< reference model damping ratio, pitch, (0, inf) (airframe)
#endif
#ifndef STABILIZATION_SMC_REF_ZETA_R
#define STABILIZATION_SMC_REF_ZETA_R 0.9 ///< reference model damping ratio, yaw, (0, inf) (airframe)
#endif
#ifndef STABILIZATION_SMC_REF_MAX_P
#define STABILIZATION_SMC_REF_MAX_P 5.0 ///< reference model rate limit, roll, rad/s, (0, inf) (airframe)
#endif
#ifndef STABILIZATION_SMC_REF_MAX_Q
#define STABILIZATION_SMC_REF_MAX_Q 5.0 ///< reference model rate limit, pitch, rad/s, (0, inf) (airframe)
#endif
#ifndef STABILIZATION_SMC_REF_MAX_R
#define STABILIZATION_SMC_REF_MAX_R 3.0 ///< reference model rate limit, yaw, rad/s, (0, inf) (airframe)
#endif
#ifndef STABILIZATION_SMC_REF_MAX_PDOT
#define STABILIZATION_SMC_REF_MAX_PDOT 50.0 ///< reference model acceleration limit, roll, rad/s^2, (0, inf) (airframe)
#endif
#ifndef STABILIZATION_SMC_REF_MAX_QDOT
#define STABILIZATION_SMC_REF_MAX_QDOT 50.0 ///< reference model acceleration limit, pitch, rad/s^2, (0, inf) (airframe)
#endif
#ifndef STABILIZATION_SMC_REF_MAX_RDOT
#define STABILIZATION_SMC_REF_MAX_RDOT 20.0 ///< reference model acceleration limit, yaw, rad/s^2, (0, inf) (airframe)
#endif

#endif /* SMC_PARAMS_AIRFRAME_H */
