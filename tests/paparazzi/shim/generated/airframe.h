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
 * @file tests/paparazzi/shim/generated/airframe.h
 * @brief Test stand-in of the generated airframe header: the command
 *        indices (ardrone2 order: PITCH, ROLL, YAW, THRUST, so an index
 *        mix-up shows), AC_ID, PERIODIC_FREQUENCY. Airframe defines of the
 *        SMC modules come from the compiler command line (-D...) per test.
 */
#ifndef AIRFRAME_H
#define AIRFRAME_H

#define AC_ID 1
#define COMMAND_PITCH 0
#define COMMAND_ROLL 1
#define COMMAND_YAW 2
#define COMMAND_THRUST 3
#define COMMANDS_NB 4
/* the ardrone2 servos; the SMC mixer writes actuators_pprz[] in this order
 * (rotors 1-4 = BOTTOM_LEFT, BOTTOM_RIGHT, TOP_RIGHT, TOP_LEFT: not the
 * identity, so a mix-up of rotor and servo order shows) */
#define SERVO_TOP_LEFT_IDX 0
#define SERVO_TOP_RIGHT_IDX 1
#define SERVO_BOTTOM_RIGHT_IDX 2
#define SERVO_BOTTOM_LEFT_IDX 3
#define ACTUATORS_NB 4
#define SMC_MOTOR_MIXING_SERVO_REAR_LEFT SERVO_BOTTOM_LEFT_IDX
#define SMC_MOTOR_MIXING_SERVO_REAR_RIGHT SERVO_BOTTOM_RIGHT_IDX
#define SMC_MOTOR_MIXING_SERVO_FRONT_RIGHT SERVO_TOP_RIGHT_IDX
#define SMC_MOTOR_MIXING_SERVO_FRONT_LEFT SERVO_TOP_LEFT_IDX

#ifndef PERIODIC_FREQUENCY
#define PERIODIC_FREQUENCY 500
#endif

#endif /* AIRFRAME_H */
