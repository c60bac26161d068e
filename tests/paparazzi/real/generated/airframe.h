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
/* four servos: actuators.h declares actuators_pprz[], which the SMC mixer
 * writes (its default rotor -> servo map 0..3 applies) */
#define ACTUATORS_NB 4
#define PERIODIC_FREQUENCY 500
#endif
