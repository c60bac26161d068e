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
 * @file modules/stabilization/smc_controller.h
 * @brief The fixed-step sliding-mode attitude controller: one instance,
 *        one entry point smc_step() called at the control rate (500 Hz).
 *
 * Per tick: validate the inputs (CONTROL_SPEC 6), clamp the setpoint,
 * convert body rates to Euler rates (section 1), arm SVNTSMC axes on entry
 * and on setpoint steps (4.3), evaluate the selected law per axis (4.1-4.3)
 * and invert the model into torques u2..u4 (section 4).
 */

#ifndef SMC_CONTROLLER_H
#define SMC_CONTROLLER_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stdbool.h>
#include <stdint.h>
#include "smc_config.h"
#include "smc_dob.h"
#include "smc_incr.h"
#include "smc_surface.h"
#include "smc_inversion.h"
#include "smc_slope.h"

/** Inputs of one control tick: 16 floats, checked as one array (smc_controller.c). */
struct smc_input {
  float att[SMC_AXES];      ///< measured phi, theta, psi (rad)
  float rates[SMC_AXES];    ///< measured body rates p, q, r (rad/s)
  float sp[SMC_AXES];       ///< x_d: phi_d, theta_d, psi_d (rad)
  float sp_dot[SMC_AXES];   ///< xdot_d (rad/s)
  float sp_ddot[SMC_AXES];  ///< xddot_d (rad/s^2)
  float omr;                ///< Omr estimate from the last mixer output (rad/s)
};

/** Floats in struct smc_input (att, rates, sp, sp_dot, sp_ddot, omr). */
#define SMC_INPUT_FLOATS 16

/** Status bits of struct smc_output.status. */
#define SMC_STATUS_BAD_STATE     (1u << 0) ///< attitude/rates/Omr rejected this tick
#define SMC_STATUS_BAD_SETPOINT  (1u << 1) ///< setpoint rejected this tick
#define SMC_STATUS_HOLD          (1u << 2) ///< last valid command held
#define SMC_STATUS_SAFE          (1u << 3) ///< safe command: zero torque, mixer to its safe thrust
#define SMC_STATUS_CLAMP_SHIFT   4         ///< bit 4 + axis: setpoint of that axis clamped
#define SMC_STATUS_CLAMPED(axis) (1u << (SMC_STATUS_CLAMP_SHIFT + (axis)))
#define SMC_STATUS_ARM_SHIFT     7         ///< bit 7 + axis: that axis armed this tick
#define SMC_STATUS_ARMED(axis)   (1u << (SMC_STATUS_ARM_SHIFT + (axis)))
#define SMC_STATUS_TORQUE_LIMIT  (1u << 10) ///< a torque hit its u_max clamp
#define SMC_STATUS_NUMERIC       (1u << 11) ///< law produced a non-finite value (treated as bad input)
#define SMC_STATUS_UNCONFIGURED  (1u << 12) ///< smc_init() refused the configuration: SAFE until it succeeds

/** Outputs of one control tick. */
struct smc_output {
  float u[SMC_AXES];      ///< torques u2, u3, u4 (N m)
  float sigma[SMC_AXES];  ///< sliding variables
  float f[SMC_AXES];      ///< slope function (1 for SMC, NTSMC)
  float fdot[SMC_AXES];   ///< its derivative (0 for SMC, NTSMC)
  float e[SMC_AXES];      ///< tracking error (yaw wrapped)
  float edot[SMC_AXES];   ///< rate error (Euler rates)
  float sp[SMC_AXES];     ///< setpoint actually used (after clamping)
  float dhat[SMC_AXES];   ///< disturbance estimate subtracted from v, rad/s^2 (0 without observer)
  uint32_t status;        ///< SMC_STATUS_* bits of this tick
  uint32_t bad_input_count; ///< ticks with rejected input since init
};

/** One controller instance; all state lives here. */
struct smc_ctrl {
  struct smc_config cfg;                     ///< validated configuration
  struct smc_axis_coeffs coeffs[SMC_AXES];   ///< derived from cfg.gains
  struct smc_slope slope[SMC_AXES];          ///< SVNTSMC slope per axis
  bool sp_prev_valid;                        ///< last.sp holds the last clamped setpoint
  uint8_t arm_mask;                          ///< bit i: arm axis i at the next valid tick
  uint32_t bad_run;                          ///< consecutive bad ticks
  uint32_t bad_input_count;                  ///< total bad ticks
  struct smc_output last;                    ///< last valid output (held on bad input; its sp and u
                                             ///< are the arming's and the observer's last setpoint and torque)
  bool last_valid;                           ///< last holds a valid command
  bool configured;                           ///< the last smc_init() succeeded
  /* disturbance observer of the *_dob laws (smc_dob.h) */
  struct smc_dob_coeffs dob_c[SMC_AXES];     ///< derived from cfg.gains and cfg.dt
  struct smc_dob dob[SMC_AXES];              ///< observer state per axis
  float dob_inv_j[SMC_AXES];                 ///< 1 / Jx', 1 / Jy', 1 / Jzz of the model inversion
  float dob_v_prev[SMC_AXES];                ///< v of the last valid tick (estimate subtracted)
  float dob_u_inv[SMC_AXES];                 ///< its model-inversion torque, before the u_max clamp
  float fb_u[SMC_AXES];                      ///< realised torques reported by smc_feedback()
  bool fb_valid;                             ///< fb_u holds the realisation of the last command
  uint8_t dob_sync;                          ///< SMC_DOB_SYNC_*: what the next valid tick does
  /* spec 6 sanity bounds in the layout of struct smc_input, two 32-bit lanes
   * per word (smc_controller.c, smc_derive_bounds) */
  uint64_t in_bound_state[SMC_INPUT_FLOATS / 2]; ///< state lanes; setpoint lanes always pass
  uint64_t in_bound_sp[SMC_INPUT_FLOATS / 2];    ///< setpoint lanes; state lanes always pass
  uint32_t in_bound32[SMC_INPUT_FLOATS];         ///< every input's lane, one a word (32-bit machines)
  /* derived at configuration time so the tick does not recompute them
   * (smc_controller.c: smc_derive_law, smc_derive_coeffs; issue 11) */
  struct smc_model_coeffs model_c;           ///< smc_model_coeffs_from_model(&cfg.model)
  enum smc_law law_base;                     ///< smc_law_base(cfg.law)
  bool has_slope;                            ///< smc_law_has_slope(cfg.law)
  bool has_dob;                              ///< smc_law_has_dob(cfg.law)
  bool slope_flat;                           ///< tanh(t / tau_f) is exactly 1 from slope_stop on
  uint32_t slope_stop;                       ///< first tick count smc_slope_advance() does not advance
  /* the incremental laws ismc, intsmc (smc_incr.h, CONTROL_SPEC 4.7) */
  bool is_incr;                              ///< smc_law_is_incr(cfg.law)
  uint8_t incr_sync;                         ///< SMC_INCR_SYNC_*: what the next valid tick does
  struct smc_incr_coeffs incr_c;             ///< derived from cfg.gains and cfg.dt
  struct smc_incr incr;                      ///< filter state (body axes)
};

/** dob_sync: update the observer from the last tick's realised acceleration. */
#define SMC_DOB_SYNC_RUN 0u
/** dob_sync: re-anchor keeping the estimate (law switch, gains, bad-input hold). */
#define SMC_DOB_SYNC_ANCHOR 1u
/** dob_sync: re-anchor from a zero estimate (init, enter, after SAFE). */
#define SMC_DOB_SYNC_RESET 2u

/**
 * Initialise with a configuration. An invalid configuration is refused with
 * its error code; the instance then holds the paper defaults (so every field
 * is sane) but is NOT configured: smc_step() outputs the SAFE command with
 * SMC_STATUS_UNCONFIGURED on every tick until an smc_init() succeeds. A
 * vehicle never flies on gains nobody chose.
 */
enum smc_err smc_init(struct smc_ctrl *ctrl, const struct smc_config *cfg);

/** Enter the controller: every axis is armed from the state of the next tick. */
void smc_enter(struct smc_ctrl *ctrl);

/**
 * Arm one axis's slope function from the state of the next valid tick, as
 * smc_enter() does for every axis. Used by callers that smooth the setpoint
 * (a reference model) and so detect commanded steps themselves.
 * An axis outside 0..SMC_AXES-1 is ignored.
 */
void smc_arm_axis(struct smc_ctrl *ctrl, int axis);

/** Replace the gains; invalid sets are refused whole, the old gains stay. Re-arms. */
enum smc_err smc_set_gains(struct smc_ctrl *ctrl, const struct smc_gains *gains);

/** Change the law and switching function, bumplessly (re-arms from the current state). */
enum smc_err smc_set_law(struct smc_ctrl *ctrl, enum smc_law law, enum smc_switch sw);

/** Replace the model; refused whole if invalid. */
enum smc_err smc_set_model(struct smc_ctrl *ctrl, const struct smc_model *model);

/** Replace the limits; refused whole if invalid. */
enum smc_err smc_set_limits(struct smc_ctrl *ctrl, const struct smc_limits *limits);

/**
 * Actuator feedback: the torques u2, u3, u4 the mixer realised for the last
 * command (struct smc_mixer_output u[1..3], after desaturation). Call after
 * each mixer run, before the next smc_step(); the observer laws then
 * estimate from what the rotors did, not from what was asked (anti-windup
 * under rotor saturation). Without it the core's own clamped command is
 * taken as realised. Non-finite torques are refused (returns false, the
 * report is dropped); finite ones are clamped to +-u_max. Used by the next
 * step only.
 */
bool smc_feedback(struct smc_ctrl *ctrl, const float u_real[SMC_AXES]);

/**
 * One control tick. Never writes NaN/Inf: on bad input the last valid
 * command is held for cfg.hold_ticks ticks, then a zero-torque SAFE command
 * is output (the mixer turns it into its safe thrust).
 */
void smc_step(struct smc_ctrl *ctrl, const struct smc_input *in, struct smc_output *out);

#ifdef __cplusplus
}
#endif

#endif /* SMC_CONTROLLER_H */
