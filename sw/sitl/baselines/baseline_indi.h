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
 * @file sw/sitl/baselines/baseline_indi.h
 * @brief Baseline (not flown): incremental nonlinear dynamic inversion
 *        attitude controller after Smeur, de Croon and Chu, "Adaptive
 *        incremental nonlinear dynamic inversion for attitude control of
 *        micro air vehicles", JGCD 39(3), 2016 (fixed effectiveness, i.e.
 *        their section III without the LMS adaptation of section IV).
 *
 * Per tick (dt fixed, 500 Hz in the SITL):
 *  1. the gyro p, q, r goes through a second-order low-pass
 *     H(s) = wn^2 / (s^2 + 2 zeta wn s + wn^2); the filter's derivative
 *     state is the angular-acceleration estimate omegadot_f (Smeur Eq. 9:
 *     the derivative of the filtered gyro);
 *  2. the torque that actually reached the rotors is modelled as a
 *     first-order lag of the applied torque (time constant act_tau: the
 *     nominal rotor-speed lag, since dT = 2 kT Omega dOmega has the rotor's
 *     time constant) and passed through the SAME second-order filter, so
 *     that u_f and omegadot_f carry the same delay (Smeur section III.B);
 *  3. the virtual control nu (desired body angular acceleration) is a PD
 *     on the Euler-angle error plus the reference acceleration (the body
 *     rates of the PD optionally through Paparazzi's first-order rate
 *     low-pass STABILIZATION_INDI_FILT_CUTOFF_P/Q/R, a Tustin filter
 *     y = (x + x_prev + (K - 1) y_prev) / (K + 1), K = 2 rate_lp_tau / dt;
 *     rate_lp_tau = 0: the measured rates, Paparazzi's default),
 *     v = xddot_d - kp e - kd edot (Euler accelerations), mapped to body
 *     axes exactly: nu = M(x) v + Mdot(x, xdot) xdot (omega = M(x) xdot);
 *  4. the increment: u = u_f + G^-1 (nu - omegadot_f) with G^-1 = the
 *     nominal inertia diag(Jx', Jy', Jzz) divided by the user's G1 scale
 *     (the effectiveness of a torque on the angular acceleration, Smeur
 *     Eq. 8 in torque space; Paparazzi's STABILIZATION_INDI_G1_P/Q/R),
 *     clamped to +-u_max.
 * Filter, actuator model and rate low-pass are per axis, like Paparazzi's
 * (STABILIZATION_INDI_FILT_CUTOFF for roll and pitch, _FILT_CUTOFF_RDOT for
 * yaw, STABILIZATION_INDI_ACT_FREQ_P/Q/R); the filter damping is free
 * (Paparazzi's Butterworth is zeta = 0.7071).
 * The gravity, gyroscopic and disturbance torques are not modelled: INDI
 * measures their sum through omegadot_f, which is the point of the method.
 *
 * Bad input (any non-finite or absurd measurement or setpoint): the filter
 * state is left untouched, the last valid command is returned and
 * bad_input_count is incremented; the output is always finite.
 */

#ifndef BASELINE_INDI_H
#define BASELINE_INDI_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stdbool.h>
#include <stdint.h>

/** Configuration of the INDI baseline; SI units. */
struct baseline_indi_config {
  float J[3];       ///< G^-1: nominal Jx' = Jxx + m c^2, Jy' = Jyy + m c^2, Jzz (kg m^2)
  float kp[3];      ///< attitude PD proportional gain per axis (1/s^2)
  float kd[3];      ///< attitude PD derivative gain per axis (1/s)
  float filt_wn[3];   ///< second-order filter natural frequency per axis (rad/s), > 0
  float filt_zeta[3]; ///< its damping ratio per axis, > 0
  float act_tau[3];   ///< actuator (rotor) first-order time constant per axis (s), >= 0; 0 = none
  float rate_lp_tau[3]; ///< time constant of the PD's rate low-pass per axis (s), >= 0; 0 = none
  float dt;         ///< control period (s), > 0
  float u_max[3];   ///< output torque clamp per axis (N m), > 0
};

/** Error codes of baseline_indi_init. */
enum baseline_indi_err {
  BASELINE_INDI_OK = 0,
  BASELINE_INDI_ERR_NULL,    ///< NULL pointer
  BASELINE_INDI_ERR_J,       ///< an inertia not finite or <= 0
  BASELINE_INDI_ERR_GAIN,    ///< kp or kd not finite or < 0
  BASELINE_INDI_ERR_FILTER,  ///< filt_wn or filt_zeta not finite or <= 0
  BASELINE_INDI_ERR_ACT,     ///< act_tau not finite or < 0
  BASELINE_INDI_ERR_RATE_LP, ///< rate_lp_tau not finite or < 0
  BASELINE_INDI_ERR_DT,      ///< dt not finite or <= 0
  BASELINE_INDI_ERR_U_MAX,   ///< u_max not finite or <= 0
};

/** Reason for an error code (never NULL). */
const char *baseline_indi_err_str(enum baseline_indi_err err);

/** One second-order low-pass per axis: value y and derivative yd. */
struct baseline_indi_lpf2 {
  float y[3];
  float yd[3];
};

/** One INDI instance; all state lives here. */
struct baseline_indi {
  struct baseline_indi_config p;   ///< validated configuration
  float fa[3][2][2];               ///< per axis, exact ZOH discretisation of the filter: x+ = fa x + fb u
  float fb[3][2];
  float act_k[3];                  ///< 1 - exp(-dt / act_tau) (1 when act_tau = 0)
  float rate_lp_K[3];              ///< 2 rate_lp_tau / dt of the rate low-pass (0: off)
  float rate_lp_x[3];              ///< its last input (rad/s)
  float rate_lp_y[3];              ///< its last output (rad/s)
  struct baseline_indi_lpf2 gyro;  ///< filtered gyro, y = Omega_f, yd = omegadot_f
  struct baseline_indi_lpf2 act;   ///< filtered actuator model, y = u_f
  float act_state[3];              ///< first-order actuator model output (N m)
  float u_cmd[3];                  ///< last command (N m)
  float nu[3];                     ///< last virtual control (rad/s^2), for logs
  bool started;                    ///< filters initialised from a first valid sample
  uint32_t bad_input_count;        ///< ticks with rejected input since init
};

/**
 * Defaults used by the SITL (documented in docs/ROBUSTNESS.md): J of the
 * paper's test bed, kp = 30 1/s^2 and kd = 11 1/s (the exact linearisation
 * of the SMC law of CONTROL_SPEC 4.1 inside its boundary layer, lambda = 5,
 * mu = 6, Phi = 1: poles at -5 and -6 1/s), Butterworth filter at 8 Hz
 * (wn = 50.27 rad/s, zeta = 0.7071, Paparazzi's stabilization_indi default
 * cutoff) on every axis, act_tau = 0.02 s, no rate low-pass, dt = 0.002 s,
 * u_max = 1 N m.
 */
void baseline_indi_config_default(struct baseline_indi_config *p);

/** Validate and initialise; on error *indi is zeroed and the code returned. */
enum baseline_indi_err baseline_indi_init(struct baseline_indi *indi,
                                          const struct baseline_indi_config *p);

/** Forget the filter and actuator state (e.g. on entering the controller). */
void baseline_indi_reset(struct baseline_indi *indi);

/**
 * One control tick.
 * @param att       measured phi, theta, psi (rad)
 * @param rates     measured body rates p, q, r (rad/s)
 * @param sp        setpoint phi_d, theta_d, psi_d (rad)
 * @param sp_dot    setpoint Euler rates (rad/s)
 * @param sp_ddot   setpoint Euler accelerations (rad/s^2)
 * @param u_applied torques u2..u4 that the mixer actually realised from the
 *                  previous command (after its desaturation), or NULL to
 *                  use the previous command itself
 * @param[out] u    torques u2, u3, u4 (N m), always finite, |u| <= u_max
 * @return true when the input was accepted, false when it was rejected
 */
bool baseline_indi_step(struct baseline_indi *indi, const float att[3], const float rates[3],
                        const float sp[3], const float sp_dot[3], const float sp_ddot[3],
                        const float u_applied[3], float u[3]);

#ifdef __cplusplus
}
#endif

#endif /* BASELINE_INDI_H */
