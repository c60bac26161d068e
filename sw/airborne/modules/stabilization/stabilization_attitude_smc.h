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
 * @file modules/stabilization/stabilization_attitude_smc.h
 * @brief Paparazzi rotorcraft attitude controller running the sliding-mode
 *        core (SMC / NTSMC / SVNTSMC, CONTROL_SPEC section 4).
 *
 * Implements the interface of
 * firmwares/rotorcraft/stabilization/stabilization_attitude.h:
 * stabilization_attitude_init(), stabilization_attitude_enter() and
 * stabilization_attitude_run(). Owns the one controller instance and the
 * attitude reference model; writes cmd[COMMAND_ROLL/PITCH/YAW] as the
 * torques u2..u4 scaled by the maxima of smc_airframe_defaults.h, and
 * cmd[COMMAND_THRUST] from the thrust setpoint.
 *
 * Runtime tuning: the stabilization_attitude_smc_set_*() functions are the
 * dl_settings handlers of conf/modules/stabilization_smc.xml. Each one
 * validates the whole new set with the core (CONTROL_SPEC section 6); a
 * refused value leaves the gains in force, and since the setting variables
 * are the controller's own fields, the GCS reads back the kept value.
 */

#ifndef STABILIZATION_ATTITUDE_SMC_H
#define STABILIZATION_ATTITUDE_SMC_H

#ifdef __cplusplus
extern "C" {
#endif

#include "firmwares/rotorcraft/stabilization/stabilization_attitude.h"
#include "modules/stabilization/smc_controller.h"
#include "modules/stabilization/smc_ref_model.h"

/** State of the SMC attitude stabilization (one instance). */
struct StabilizationSmc {
  struct smc_ctrl ctrl;          ///< the law core; ctrl.cfg holds the gains in force
  struct smc_ref_model ref;      ///< attitude reference model
  struct smc_input in;           ///< inputs of the last tick
  struct smc_output out;         ///< outputs of the last tick
  float sp_cmd[SMC_AXES];        ///< commanded attitude of the last tick (clamped, yaw wrapped), rad
  float sp_cmd_prev[SMC_AXES];   ///< the one before (step detection for arming)
  bool sp_cmd_prev_valid;        ///< sp_cmd_prev holds a commanded attitude
  float u_max[SMC_AXES];         ///< torque at |cmd| = MAX_PPRZ per axis, N m
  int32_t cmd[SMC_AXES];         ///< last cmd[COMMAND_ROLL/PITCH/YAW] written
  int32_t thrust_cmd;            ///< last cmd[COMMAND_THRUST] written
  uint8_t use_ref;               ///< 1: reference model on, 0: raw setpoint to the law
  uint8_t testbed;               ///< 1: 3-DOF test-bed mode, 0: flight mode
  uint8_t in_flight;             ///< in_flight of the last tick
  uint32_t settings_refused;     ///< number of settings refused since init
  int32_t last_setting_err;      ///< enum smc_err of the last refused setting (0: none)
  int32_t init_err;              ///< enum smc_err of the airframe configuration (0: valid)
  uint32_t ticks;                ///< control ticks since init (SMC_ATTITUDE time = ticks dt)
};

/** The instance; the dl_settings variables are fields of it. */
extern struct StabilizationSmc stabilization_smc;

/** Build the configuration from the airframe defines (used by init, exposed for tests). */
extern void stabilization_attitude_smc_airframe_config(struct smc_config *cfg,
    struct smc_ref_config *ref, float u_max[SMC_AXES]);

/**
 * Whether the laws run this tick (else they are held reset with zero torque).
 * Test bed: the motors are on. Flight: in_flight and the collective
 * thrust_cmd / MAX_PPRZ * SMC_MOTOR_MIXING_THRUST_FULL is at least
 * STABILIZATION_SMC_IN_FLIGHT_THRUST.
 */
extern bool stabilization_attitude_smc_laws_active(bool in_flight, int32_t thrust_cmd);

/** true while the core outputs its safe command (the mixer then outputs its safe thrust). */
extern bool stabilization_attitude_smc_safe(void);

/* ---- dl_settings handlers (module="stabilization/stabilization_attitude_smc") ---- */
extern void stabilization_attitude_smc_set_law(float v);
extern void stabilization_attitude_smc_set_use_ref(float v);
extern void stabilization_attitude_smc_set_switch(float v);
/* every gain of smc_params.def: set_NAME (ONE rows) or set_NAME_phi, _theta,
 * _psi (AXIS rows); each change is validated by the core as a whole set */
#define SMC_SET_DECL_AXIS(name)                                 \
  extern void stabilization_attitude_smc_set_##name##_phi(float v);   \
  extern void stabilization_attitude_smc_set_##name##_theta(float v); \
  extern void stabilization_attitude_smc_set_##name##_psi(float v);
#define SMC_SET_DECL_ONE(name) extern void stabilization_attitude_smc_set_##name(float v);
#define SMC_PARAM(name, af, axes, ...) SMC_SET_DECL_##axes(name)
#include "smc_params.def"
#undef SMC_PARAM

#ifdef __cplusplus
}
#endif

#endif /* STABILIZATION_ATTITUDE_SMC_H */
