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
 * @file sitl/physics/sitl_physics.c
 * @brief Plant + wind + aero + sensors + faults, one control tick at a time.
 */

#include "sitl_physics.h"

#include <math.h>
#include <stdio.h>
#include <assert.h>
#include <string.h>
#include "smc_units.h"

void sitl_physics_config_default(struct sitl_physics_config *c)
{
  memset(c, 0, sizeof(*c));
  sitl_plant_config_default(&c->plant);
  sitl_wind_config_default(&c->wind);
  sitl_aero_config_default(&c->aero);
  sitl_sensors_config_default(&c->sensors);
  sitl_faults_default(&c->faults);
  c->seed = 1u;
  c->dt = SMC_PERIOD_S_D;
  c->substeps = 4;
}

int sitl_physics_config_validate(const struct sitl_physics_config *c, char *err, size_t n)
{
  if (sitl_plant_config_validate(&c->plant, err, n) != 0 ||
      sitl_wind_config_validate(&c->wind, err, n) != 0 ||
      sitl_aero_config_validate(&c->aero, err, n) != 0 ||
      sitl_sensors_config_validate(&c->sensors, err, n) != 0 ||
      sitl_faults_validate(&c->faults, err, n) != 0) {
    return -1;
  }
  if (!isfinite(c->dt) || !(c->dt > 0.0)) {
    if (err != NULL && n > 0) {
      snprintf(err, n, "dt must be finite and > 0");
    }
    return -1;
  }
  if (c->substeps < 1 || c->substeps > SITL_SUBSTEPS_MAX) {
    if (err != NULL && n > 0) {
      snprintf(err, n, "run.substeps must be in 1..%d", SITL_SUBSTEPS_MAX);
    }
    return -1;
  }
  return 0;
}

/** Wind on at all: a steady wind, a turbulence intensity or a gust. */
static bool wind_any(const struct sitl_wind_config *w)
{
  return w->speed != 0.0 || w->turb_sigma > 0.0 || w->gust_amp != 0.0;
}

bool sitl_physics_is_ideal(const struct sitl_physics_config *c)
{
  return c->plant.model == SITL_PLANT_PAPER && c->plant.motor_tau == 0.0 && isinf(c->plant.T_max) &&
         c->plant.T_max > 0.0 && !wind_any(&c->wind) && sitl_sensors_is_ideal(&c->sensors, &c->faults);
}

int sitl_physics_init(struct sitl_physics *w, const struct sitl_physics_config *c,
                      const double eul0[3], const double eul_rates0[3], char *err, size_t n)
{
  /* The caller validated c once (sitl_physics_config_validate; the
   * simulator's setup, sitl_setup.h): an invariant here, not a second check. */
  assert(sitl_physics_config_validate(c, NULL, 0) == 0);
  memset(w, 0, sizeof(*w));
  w->c = *c;
  /* fault.lag_scale: the rotors lag lag_scale x plant.motor_tau while every
   * controller's model keeps plant.motor_tau (issue 23; x 1 is exact). */
  struct sitl_plant_config pc = c->plant;
  pc.motor_tau *= c->faults.lag_scale;
  if (sitl_plant_init(&w->plant, &pc, err, n) != 0 ||
      sitl_wind_init(&w->wind, &c->wind, c->seed, err, n) != 0 ||
      sitl_sensors_init(&w->sensors, &c->sensors, &c->faults, c->dt, c->seed, err, n) != 0) {
    return -1;
  }
  for (int i = 0; i < 3; i++) {
    if (!isfinite(eul0[i]) || !isfinite(eul_rates0[i])) {
      if (err != NULL && n > 0) {
        snprintf(err, n, "init.%s must be finite", (i == 0) ? "phi" : (i == 1) ? "theta" : "psi");
      }
      return -1;
    }
  }
  sitl_plant_set_attitude(&w->plant, eul0, eul_rates0);
  sitl_faults_apply_plant(&c->faults, 0.0, &w->plant);
  w->n = 0;
  w->ideal = sitl_physics_is_ideal(c);
  w->wind_on = wind_any(&c->wind);
  return 0;
}

void sitl_physics_set_rotors(struct sitl_physics *w, const double T[SITL_ROTORS])
{
  sitl_plant_set_rotor_thrusts(&w->plant, T);
}

double sitl_physics_time(const struct sitl_physics *w)
{
  return (double)w->n * w->c.dt;
}

void sitl_physics_measure(struct sitl_physics *w, struct sitl_measurement *m)
{
  double pqr[3];
  sitl_plant_body_rates(&w->plant, &w->plant.x, pqr);
  sitl_sensors_sample(&w->sensors, w->plant.x.eul, pqr, m);
}

/* sitl_wind_velocity() at t with the tick's turbulence: the same operations
 * in the same order (the same doubles), without the call and the copy. */
static void wind_at(const struct sitl_wind *wd, double t, double v[3])
{
  const double along = wd->c.speed + sitl_wind_gust(&wd->c, t) + wd->uvw[0];
  for (int i = 0; i < 3; i++) {
    v[i] = along * wd->d[i] + wd->uvw[1] * wd->e_v[i];
  }
  v[2] += wd->uvw[2];
}

/** The wind at a substep's stage times when a gust may act over the tick
 *  (sitl_substep_fn; sitl_plant_input.air): the turbulence of the tick, the
 *  gust at the substep's start, middle and end. A substep that starts at
 *  the time the previous one of the tick ended (the same double) reuses
 *  that velocity. */
static void wind_substep(void *ctx, double t, double h)
{
  struct sitl_physics *w = (struct sitl_physics *)ctx;
  if (t == w->air_end_t) {
    memcpy(w->air[0], w->air[2], sizeof w->air[0]);
  } else {
    wind_at(&w->wind, t, w->air[0]);
  }
  wind_at(&w->wind, t + 0.5 * h, w->air[1]);
  w->air_end_t = t + h;
  wind_at(&w->wind, w->air_end_t, w->air[2]);
}

/**
 * The turbulence advanced once a tick, by dt (the exact discretisation of
 * the Dryden filters at the tick, docs/SITL_MODEL.md section 2), and held
 * over the tick. Without a gust over the tick the air velocity is the same
 * at every stage of every substep: set here, and no substep callback;
 * otherwise wind_substep() adds the gust at the stage times.
 */
static void wind_tick(struct sitl_physics *w, double t, struct sitl_plant_input *in)
{
  sitl_wind_step(&w->wind, w->c.dt);
  in->aero = &w->c.aero;
  in->air = w->air;
  if (sitl_wind_gust_off(&w->c.wind, t, t + w->c.dt)) {
    /* sitl_wind_velocity()'s sum with its gust term, 0.0, added as it adds
     * it (speed + 0.0 + u is speed + u to the bit, -0.0 aside: speed >= 0
     * makes speed + 0.0 the same double) */
    const struct sitl_wind *wd = &w->wind;
    const double along = wd->c.speed + 0.0 + wd->uvw[0];
    for (int i = 0; i < 3; i++) {
      w->air[0][i] = along * wd->d[i] + wd->uvw[1] * wd->e_v[i];
    }
    w->air[0][2] += wd->uvw[2];
    memcpy(w->air[1], w->air[0], sizeof w->air[0]);
    memcpy(w->air[2], w->air[0], sizeof w->air[0]);
    in->air_const = true;
  } else {
    w->air_end_t = NAN; /* a new turbulence: no velocity of this tick yet */
    in->substep = wind_substep;
    in->substep_ctx = w;
  }
}

void sitl_physics_truth_state(const struct sitl_physics *w, struct sitl_truth *tr)
{
  const struct sitl_plant *pl = &w->plant;
  /* every field is set below but these two, 0 without the wind and the
   * torque (sitl_physics_truth() fills them): the bytes of a memset */
  for (int i = 0; i < 3; i++) {
    tr->v_air_ned[i] = 0.0;
    tr->tau_d[i] = 0.0;
  }
  tr->t = sitl_physics_time(w);
  for (int i = 0; i < 3; i++) {
    tr->eul[i] = pl->x.eul[i];
  }
  sitl_plant_euler_rates(pl, &pl->x, tr->eul_rates);
  sitl_plant_body_rates(pl, &pl->x, tr->pqr);
  for (int i = 0; i < SITL_ROTORS; i++) {
    tr->Omega[i] = pl->x.Omega[i];
  }
  sitl_plant_rotor_thrusts(pl, &pl->x, tr->T);
  tr->Omr = sitl_plant_omr(&pl->x);
}

void sitl_physics_truth(const struct sitl_physics *w, struct sitl_truth *tr)
{
  const struct sitl_plant *pl = &w->plant;
  sitl_physics_truth_state(w, tr);
  if (w->wind_on) {
    struct sitl_kin_trig k;
    sitl_plant_trig(pl, &pl->x, &k);
    sitl_wind_velocity(&w->wind, tr->t, tr->v_air_ned);
    sitl_aero_torque_trig(&w->c.aero, tr->v_air_ned, &k, tr->T, tr->tau_d);
  }
}

int sitl_physics_step(struct sitl_physics *w, const double T_cmd[SITL_ROTORS], const double u[3])
{
  const double t = sitl_physics_time(w);
  sitl_faults_apply_plant(&w->c.faults, t, &w->plant);
  struct sitl_plant_input in;
  sitl_plant_input_init(&in);
  for (int i = 0; i < SITL_ROTORS; i++) {
    in.T_cmd[i] = T_cmd[i];
  }
  if (w->ideal && u != NULL) {
    in.torque_override = true;
    for (int i = 0; i < 3; i++) {
      in.tau[i] = u[i];
    }
  }
  if (w->wind_on) {
    wind_tick(w, t, &in);
  }
  w->plant.t = t;
  const int rc = sitl_plant_tick(&w->plant, &in, w->c.dt, w->c.substeps);
  w->n++;
  w->plant.t = sitl_physics_time(w);
  return rc;
}
