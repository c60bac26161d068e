/*
 * Stand-in for the generated/airframe.h of a Paparazzi build, used only by
 * check_real_headers.sh to compile the SMC modules against the real
 * Paparazzi headers (the SMC airframe defines keep their defaults).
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
#define PERIODIC_FREQUENCY 500
#endif
