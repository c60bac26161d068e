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
 * @file sitl/physics/sitl_physics.h
 * @brief The physics half of the SITL in one object: plant + wind + aero +
 *        sensors + faults, advanced one control tick at a time.
 *
 * The run loop (sitlapp) does, per control tick n = 0 .. N-1:
 * @code
 *   sitl_physics_measure(&w, &meas);              // what the controller sees at t = n dt
 *   sitl_physics_truth(&w, &truth);               // for the log (true state)
 *   ... controller(meas) -> u2..u4 ... mixer -> T_cmd[4] ...
 *   rc = sitl_physics_step(&w, T_cmd, u);         // integrate [t, t + dt); u may be NULL
 *   if (rc != 0) diverged (non-finite state)
 * @endcode
 * sitl_physics_step() applies the rotor-efficiency fault at t, holds T_cmd
 * over the tick, evaluates the aerodynamic torque of the wind at every RK4
 * stage (attitude and rotor thrusts of the stage; turbulence advanced once
 * per tick, by dt, and held over it; the gust is evaluated at the stage
 * time) and, when the configuration is the ideal
 * case (sitl_physics_is_ideal()) and u != NULL, passes u2..u4 to the plant
 * unchanged (torque override), with Omr from the rotor speeds, which with
 * motor_tau = 0 are exactly those implied by T_cmd (docs/spec/SITL_INTERFACE.md).
 */

#ifndef SITL_PHYSICS_H
#define SITL_PHYSICS_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "sitl_rng.h"
#include "sitl_plant.h"
#include "sitl_wind.h"
#include "sitl_aero.h"
#include "sitl_sensors.h"

/** Everything the physics needs from a scenario. */
struct sitl_physics_config {
  struct sitl_plant_config plant;     ///< plant.*
  struct sitl_wind_config wind;       ///< wind.*
  struct sitl_aero_config aero;       ///< aero.*
  struct sitl_sensors_config sensors; ///< sensors.*
  struct sitl_faults faults;          ///< fault.*
  uint64_t seed;                      ///< run.seed (default 1)
  double dt;                          ///< control period, s (0.002)
  int substeps;                       ///< run.substeps, 1..SITL_SUBSTEPS_MAX (4)
};

/** True state for the log, SI. */
struct sitl_truth {
  double t;                   ///< time, s
  double eul[3];              ///< phi, theta, psi, rad
  double eul_rates[3];        ///< Euler rates, rad/s
  double pqr[3];              ///< body rates, rad/s
  double Omega[SITL_ROTORS];  ///< rotor speeds, rad/s
  double T[SITL_ROTORS];      ///< actual rotor thrusts (with efficiency), N
  double Omr;                 ///< Omega1 - Omega2 + Omega3 - Omega4, rad/s
  double v_air_ned[3];        ///< wind (air velocity), NED, m/s
  double tau_d[3];            ///< aerodynamic disturbance torque at t, body, N m
};

/** The simulator's physics. */
struct sitl_physics {
  struct sitl_physics_config c; ///< configuration
  struct sitl_plant plant;      ///< plant
  struct sitl_wind wind;        ///< wind
  struct sitl_sensors sensors;  ///< sensors and faults
  long n;                       ///< next tick to integrate
  bool ideal;                   ///< sitl_physics_is_ideal(&c)
  bool wind_on;                 ///< any wind (steady, turbulence or gust)
  /* The wind velocity (NED, m/s) at the current RK4 substep's start,
   * middle and end (sitl_plant_input.air): without a gust over the tick
   * written once a tick (every stage shares one velocity), otherwise once
   * a substep (the two middle stages share a time). */
  double air[3][3];
  double air_end_t;             ///< time of air[2] within the tick (NaN: none yet)
};

/** Largest run.substeps: the scenario's key table and physics share this one limit. */
#define SITL_SUBSTEPS_MAX 1000

/** Defaults of every part; seed 1, dt 0.002, 4 substeps. */
void sitl_physics_config_default(struct sitl_physics_config *c);

/** Validate every part. @return 0, or -1 with a message naming the key. */
int sitl_physics_config_validate(const struct sitl_physics_config *c, char *err, size_t n);

/**
 * The ideal case of docs/spec/SITL_INTERFACE.md: PAPER, motor_tau = 0, T_max = inf,
 * no wind (speed, turbulence and gust all zero), no sensor effect, no fault.
 */
bool sitl_physics_is_ideal(const struct sitl_physics_config *c);

/**
 * Initialise at t = 0 with the initial attitude and Euler rates (rad, rad/s).
 * Rotor speeds start at 0 (call sitl_physics_set_rotors() to start them at
 * the first command when motor_tau > 0). c must have passed
 * sitl_physics_config_validate() (asserted). @return 0, or -1 with err filled.
 */
int sitl_physics_init(struct sitl_physics *w, const struct sitl_physics_config *c,
                      const double eul0[3], const double eul_rates0[3], char *err, size_t n);

/** Set the rotor speeds to the steady state of thrusts T (see sitl_plant_set_rotor_thrusts()). */
void sitl_physics_set_rotors(struct sitl_physics *w, const double T[SITL_ROTORS]);

/** Measure the current tick (call once per tick, before sitl_physics_step()). */
void sitl_physics_measure(struct sitl_physics *w, struct sitl_measurement *m);

/** True state, wind and disturbance at the current time. */
void sitl_physics_truth(const struct sitl_physics *w, struct sitl_truth *tr);

/** sitl_physics_truth() without the wind: v_air_ned and tau_d are 0 (the
 *  other fields the same doubles); for a run that reports neither. */
void sitl_physics_truth_state(const struct sitl_physics *w, struct sitl_truth *tr);

/**
 * Integrate one control tick with T_cmd held.
 * @param T_cmd  commanded rotor thrusts, N (mixer output)
 * @param u      controller torques u2, u3, u4 (N m), used only in the ideal case; may be NULL
 * @return 0, or -1 when the state became non-finite
 */
int sitl_physics_step(struct sitl_physics *w, const double T_cmd[SITL_ROTORS], const double u[3]);

/** Current simulated time, s. */
double sitl_physics_time(const struct sitl_physics *w);

#ifdef __cplusplus
}
#endif

#endif /* SITL_PHYSICS_H */
