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
 * @file modules/actuators/smc_motor_mixing.h
 * @brief The paper's quadrotor mixer (CONTROL_SPEC section 5, Eqs. 36-38)
 *        as a replacement for Paparazzi's motor_mixing module.
 *
 * Called from the airframe's command_laws, like motor_mixing_run():
 *
 *     <call fun="smc_motor_mixing_run(autopilot_get_motors_on(),values)"/>
 *     <set servo="TOP_LEFT" value="actuators_pprz[SERVO_TOP_LEFT_IDX]"/>
 *     ...
 *
 * The commands are handed over in actuators_pprz[] (Paparazzi's per-actuator
 * command array, servo order; SMC_MOTOR_MIXING_SERVO_* map the rotors to the
 * servos), which the command_laws set the servos from and which NPS feeds to
 * the flight dynamics when the airframe defines NPS_NO_MOTOR_MIXING.
 *
 * It turns cmd[COMMAND_ROLL/PITCH/YAW] back into the torques u2..u4 (the
 * inverse of the scaling of stabilization_attitude_smc, same airframe
 * maxima), computes the rotor thrusts with the core mixer (minimum-thrust
 * collective in test-bed mode, COMMAND_THRUST in flight mode, priority
 * desaturation), and writes one command per motor in [0, MAX_PPRZ], linear
 * in rotor speed (or thrust). Motors off: every command is
 * SMC_MOTOR_MIXING_STOP_MOTOR (-MAX_PPRZ by default), as motor_mixing does.
 *
 * Data flows one way, as PX4's rate controller gets its saturation status
 * through a setter: this module includes no stabilization header. The
 * stabilization pushes its safe request in with smc_motor_mixing_set_safe()
 * every tick, and reads back what was realised (smc_motor_mixing_get_omr(),
 * smc_motor_mixing_get_torques()) to hand it to the core itself.
 *
 * Rotor numbering is the one of CONTROL_SPEC Eq. 7 (X frame, FRD body):
 * rotor 1 rear-left and 3 front-right spin counter-clockwise seen from
 * above, 2 rear-right and 4 front-left clockwise (the ardrone2 layout).
 */

#ifndef SMC_MOTOR_MIXING_H
#define SMC_MOTOR_MIXING_H

#ifdef __cplusplus
extern "C" {
#endif

#include "std.h"
#include "paparazzi.h"
#include "generated/airframe.h"
#include "modules/stabilization/smc_mixer.h"

/** Number of motors (the paper's quadrotor). */
#define SMC_MOTOR_MIXING_NB_MOTOR SMC_ROTORS

/** Index of each rotor in smc_motor_mixing.commands[] (CONTROL_SPEC Eq. 7 numbering). */
#define SMC_MOTOR_REAR_LEFT   0 ///< rotor 1, CCW seen from above
#define SMC_MOTOR_REAR_RIGHT  1 ///< rotor 2, CW
#define SMC_MOTOR_FRONT_RIGHT 2 ///< rotor 3, CCW
#define SMC_MOTOR_FRONT_LEFT  3 ///< rotor 4, CW

/** Mixer state (one instance). */
struct SmcMotorMixing {
  int32_t commands[SMC_MOTOR_MIXING_NB_MOTOR]; ///< per-motor commands for the command_laws
  struct smc_mixer_config cfg;   ///< validated configuration
  struct smc_mixer_output out;   ///< result of the last tick
  float u_max[3];                ///< torque at |cmd| = MAX_PPRZ (roll, pitch, yaw), N m
  float thrust_full;             ///< collective at COMMAND_THRUST = MAX_PPRZ, N
  float tau[3];                  ///< torques requested in the last tick, N m
  float u1_sp;                   ///< collective requested in the last tick (flight mode), N
  bool motors_on;                ///< motors_on of the last tick
  bool safe;                     ///< safe command requested (smc_motor_mixing_set_safe), used by the next tick
  uint32_t nb_saturation;        ///< ticks where desaturation gave something up
  uint32_t nb_safe;              ///< ticks with the safe command
  int32_t init_err;              ///< enum smc_err of the airframe configuration (0: valid)
};

extern struct SmcMotorMixing smc_motor_mixing;

/** Init from the airframe defines (smc_airframe_defaults.h). */
extern void smc_motor_mixing_init(void);

/**
 * One mixing tick.
 * @param motors_on autopilot_get_motors_on(): false gives stop commands
 * @param in_cmd    the command vector (values of the command_laws)
 */
extern void smc_motor_mixing_run(bool motors_on, pprz_t in_cmd[]);

/**
 * The stabilization's safe request: while true, every tick outputs the
 * mixer's safe thrust (CONTROL_SPEC 6) instead of mixing the torques.
 * Pushed by the stabilization after each of its steps; false after init.
 */
extern void smc_motor_mixing_set_safe(bool safe);

/** Omr = Omega1 - Omega2 + Omega3 - Omega4 of the last tick, rad/s (0 with motors off). */
extern float smc_motor_mixing_get_omr(void);

/**
 * The torques u2, u3, u4 the last tick realised (after desaturation, N m),
 * the actuator feedback of the observer laws. False (nothing realised)
 * while the motors are off.
 */
extern bool smc_motor_mixing_get_torques(float u[3]);

#ifdef __cplusplus
}
#endif

#endif /* SMC_MOTOR_MIXING_H */
