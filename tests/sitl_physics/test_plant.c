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
 * @file tests/sitl_physics/test_plant.c
 * @brief Plant tests: pendulum period, energy and momentum conservation,
 *        PAPER vs FULL at small angles, rotor model, torque override.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"

#include "sitl_plant.h"
#include "sitl_physics.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const double DT = 0.002;

static void init_plant(struct sitl_plant *pl, enum sitl_plant_model model)
{
  struct sitl_plant_config p;
  sitl_plant_config_default(&p);
  p.model = model;
  char err[128];
  ck_assert_int_eq(sitl_plant_init(pl, &p, err, sizeof(err)), 0);
}

/**
 * Period of the free roll pendulum from the upward zero crossings of phi
 * (linear interpolation), over `cycles` periods.
 */
static double measure_roll_period(enum sitl_plant_model model, double phi0, int substeps, int cycles)
{
  struct sitl_plant pl;
  init_plant(&pl, model);
  const double e0[3] = { phi0, 0.0, 0.0 }, r0[3] = { 0.0, 0.0, 0.0 };
  sitl_plant_set_attitude(&pl, e0, r0);
  struct sitl_plant_input in;
  sitl_plant_input_init(&in); /* zero thrust: zero torque, Omr = 0 */
  double first = -1.0, last = -1.0;
  int crossings = 0;
  double prev = pl.x.eul[0];
  for (long n = 0; n < 200000 && crossings <= cycles; n++) {
    const double t = pl.t;
    ck_assert_int_eq(sitl_plant_tick(&pl, &in, DT, substeps), 0);
    const double cur = pl.x.eul[0];
    if (prev < 0.0 && cur >= 0.0) {
      const double tc = t + DT * (-prev) / (cur - prev);
      if (crossings == 0) {
        first = tc;
      }
      last = tc;
      crossings++;
    }
    prev = cur;
  }
  ck_assert_int_gt(crossings, cycles);
  return (last - first) / (double)cycles;
}

/* Free response: small-angle period 2 pi sqrt(Jx'/(m g c)) within 0.5 %. */
START_TEST(test_pendulum_period)
{
  struct sitl_plant_config p;
  sitl_plant_config_default(&p);
  const double Jxp = p.Jxx + p.m * p.c * p.c;
  const double T0 = 2.0 * M_PI * sqrt(Jxp / (p.m * p.g * p.c));
  const enum sitl_plant_model models[2] = { SITL_PLANT_PAPER, SITL_PLANT_FULL };
  for (int k = 0; k < 2; k++) {
    /* 1 deg: amplitude correction phi0^2/16 = 2e-5, far below 0.5 % */
    const double Tm = measure_roll_period(models[k], 1.0 * M_PI / 180.0, 4, 10);
    printf("pendulum (%s): period %.6f s, closed form %.6f s, rel. error %.2e\n",
           k ? "full" : "paper", Tm, T0, Tm / T0 - 1.0);
    ck_assert_msg(fabs(Tm / T0 - 1.0) < 0.005, "model %d: period %.6f s vs %.6f s", k, Tm, T0);
    /* and much tighter in fact: linear interpolation of crossings at 2 ms */
    ck_assert_msg(fabs(Tm / T0 - 1.0) < 2e-4, "model %d: period %.6f s vs %.6f s", k, Tm, T0);
  }
}
END_TEST

/* Pitch pendulum too (the FULL gravity torque -m g c sin(theta)). */
START_TEST(test_pitch_pendulum)
{
  struct sitl_plant pl;
  init_plant(&pl, SITL_PLANT_FULL);
  const double e0[3] = { 0.0, 0.5 * M_PI / 180.0, 0.0 }, r0[3] = { 0.0, 0.0, 0.0 };
  sitl_plant_set_attitude(&pl, e0, r0);
  struct sitl_plant_input in;
  sitl_plant_input_init(&in);
  const double Jyp = pl.Jyp;
  const double w0 = sqrt(pl.p.m * pl.p.g * pl.p.c / Jyp);
  /* half a period later theta = -theta0 (small-angle) */
  const long nhalf = (long)floor(M_PI / w0 / DT);
  for (long n = 0; n < nhalf; n++) {
    ck_assert_int_eq(sitl_plant_tick(&pl, &in, DT, 4), 0);
  }
  const double expect = e0[1] * cos(w0 * (double)nhalf * DT);
  ck_assert_msg(fabs(pl.x.eul[1] - expect) < 1e-3 * e0[1], "theta %.9g vs %.9g", pl.x.eul[1], expect);
  ck_assert(fabs(pl.x.eul[0]) < 1e-15);
}
END_TEST

static double kinetic(const struct sitl_plant *pl)
{
  const double *w = pl->x.rate;
  return 0.5 * (pl->Jxp * w[0] * w[0] + pl->Jyp * w[1] * w[1] + pl->p.Jzz * w[2] * w[2]);
}

static void momentum(const struct sitl_plant *pl, double H[3])
{
  double R[3][3];
  sitl_kin_dcm(pl->x.eul, R);
  const double *w = pl->x.rate;
  const double hb[3] = { pl->Jxp * w[0], pl->Jyp * w[1], pl->p.Jzz * w[2] };
  for (int i = 0; i < 3; i++) {
    H[i] = R[i][0] * hb[0] + R[i][1] * hb[1] + R[i][2] * hb[2];
  }
}

/*
 * c = 0, Jr = 0, no torque: the FULL plant is the free asymmetric rigid body.
 * Kinetic energy and inertial angular momentum are invariants. Bound: RK4
 * has a local error O((h w)^5) per step, so after N = T/h steps the relative
 * drift is at most about C (h w)^4 (w T) with w = |omega|; with C = 1,
 * h = 5e-4 s, w = 5.3 rad/s, T = 10 s: (2.65e-3)^4 * 53 = 2.6e-9. We assert
 * the relative drift < 1e-8 (a 4x margin) and report it.
 */
START_TEST(test_free_body_invariants)
{
  struct sitl_plant_config p;
  sitl_plant_config_default(&p);
  p.model = SITL_PLANT_FULL;
  p.c = 0.0;
  p.Jr = 0.0;
  p.Jyy = 2.6e-3; /* asymmetric: Jxx < Jyy < Jzz */
  struct sitl_plant pl;
  char err[128];
  ck_assert_int_eq(sitl_plant_init(&pl, &p, err, sizeof(err)), 0);
  const double e0[3] = { 0.1, -0.05, 0.3 };
  /* spin mostly about the major axis: theta stays far from 90 deg */
  pl.x.eul[0] = e0[0];
  pl.x.eul[1] = e0[1];
  pl.x.eul[2] = e0[2];
  pl.x.rate[0] = 1.2;
  pl.x.rate[1] = -0.8;
  pl.x.rate[2] = 5.0;
  const double w = sqrt(1.2 * 1.2 + 0.8 * 0.8 + 25.0);
  struct sitl_plant_input in;
  sitl_plant_input_init(&in);
  const double E0 = kinetic(&pl);
  double H0[3];
  momentum(&pl, H0);
  const double Hn0 = sqrt(H0[0] * H0[0] + H0[1] * H0[1] + H0[2] * H0[2]);
  const int sub = 4;
  const double h = DT / sub, Tsim = 10.0;
  const double bound = pow(h * w, 4.0) * w * Tsim * 4.0;
  double maxE = 0.0, maxH = 0.0, maxtheta = 0.0;
  for (long n = 0; n < (long)(Tsim / DT); n++) {
    ck_assert_int_eq(sitl_plant_tick(&pl, &in, DT, sub), 0);
    const double dE = fabs(kinetic(&pl) / E0 - 1.0);
    double H[3];
    momentum(&pl, H);
    const double dH = sqrt((H[0] - H0[0]) * (H[0] - H0[0]) + (H[1] - H0[1]) * (H[1] - H0[1]) +
                           (H[2] - H0[2]) * (H[2] - H0[2])) / Hn0;
    maxE = fmax(maxE, dE);
    maxH = fmax(maxH, dH);
    maxtheta = fmax(maxtheta, fabs(pl.x.eul[1]));
  }
  printf("free body: energy drift %.3g, momentum drift %.3g, bound %.3g\n", maxE, maxH, bound);
  ck_assert_msg(maxtheta < 1.2, "theta reached %g rad, test premise broken", maxtheta);
  ck_assert_msg(maxE < bound, "energy drift %.3g > bound %.3g", maxE, bound);
  ck_assert_msg(maxH < bound, "momentum drift %.3g > bound %.3g", maxH, bound);
  /* the body really tumbles: omega's direction in the body moved */
  ck_assert(fabs(pl.x.rate[0] - 1.2) > 0.1);
}
END_TEST

/*
 * PAPER vs FULL at small angles and rates under the same torques and
 * gravity: the difference is second order (kinematics, cos(theta) in the
 * gravity torque), so with amplitudes of about 0.035 rad and 0.3 rad/s over
 * 2 s the trajectories agree to 2 % of the peak angle (3.5e-4 rad) while
 * each angle moves by up to 0.035 rad.
 */
START_TEST(test_paper_full_agree)
{
  struct sitl_plant a, b;
  init_plant(&a, SITL_PLANT_PAPER);
  init_plant(&b, SITL_PLANT_FULL);
  const double e0[3] = { 0.01, -0.008, 0.005 }, r0[3] = { 0.02, 0.01, -0.015 };
  sitl_plant_set_attitude(&a, e0, r0);
  sitl_plant_set_attitude(&b, e0, r0);
  struct sitl_plant_input in;
  sitl_plant_input_init(&in);
  double maxd = 0.0, peak = 0.0;
  for (long n = 0; n < 1000; n++) {
    const double t = (double)n * DT;
    /* zero-mean torques of 5e-4 N m (override), rotors spinning
     * unevenly so that the gyroscopic terms (Omr = 119 rad/s) take part */
    in.torque_override = true;
    for (int i = 0; i < 3; i++) {
      in.tau[i] = 5e-4 * sin(2.0 * M_PI * (0.8 + 0.4 * i) * t + i);
    }
    in.T_cmd[0] = in.T_cmd[2] = 0.6;
    in.T_cmd[1] = in.T_cmd[3] = 0.4;
    ck_assert_int_eq(sitl_plant_tick(&a, &in, DT, 4), 0);
    ck_assert_int_eq(sitl_plant_tick(&b, &in, DT, 4), 0);
    for (int i = 0; i < 3; i++) {
      maxd = fmax(maxd, fabs(a.x.eul[i] - b.x.eul[i]));
      peak = fmax(peak, fabs(a.x.eul[i]));
    }
  }
  ck_assert_msg(peak > 0.01 && peak < 0.1, "peak %g outside the small-angle premise", peak);
  ck_assert_msg(maxd < 0.02 * peak, "max |paper - full| = %.3g rad, peak %.3g", maxd, peak);
  printf("paper vs full: max difference %.3g rad at peak angle %.3g rad\n", maxd, peak);
}
END_TEST

/* PAPER is Eq. 8 term by term, including the corrected gyroscopic sign. */
START_TEST(test_paper_eq8_terms)
{
  struct sitl_plant pl;
  init_plant(&pl, SITL_PLANT_PAPER);
  struct sitl_plant_state x;
  memset(&x, 0, sizeof(x));
  x.eul[0] = 0.3; x.eul[1] = -0.2; x.eul[2] = 1.0;
  x.rate[0] = 0.5; x.rate[1] = -0.7; x.rate[2] = 1.1;
  x.Omega[0] = 600.0; x.Omega[1] = 500.0; x.Omega[2] = 650.0; x.Omega[3] = 450.0;
  struct sitl_plant_input in;
  sitl_plant_input_init(&in);
  in.torque_override = true;
  in.tau[0] = 0.01; in.tau[1] = -0.02; in.tau[2] = 0.005;
  in.tau_d[0] = 0.003; in.tau_d[1] = 0.004; in.tau_d[2] = -0.002;
  struct sitl_plant_state dx;
  sitl_plant_deriv(&pl, 0.0, &x, &in, &dx);
  const struct sitl_plant_config *p = &pl.p;
  const double Jxp = 1.8e-3 + 0.42 * 9e-4, Jyp = Jxp, Jzz = 4.7e-3;
  const double Omr = 600.0 - 500.0 + 650.0 - 450.0;
  const double mgc = 0.42 * 9.81 * 0.03;
  const double e1 = (Jyp - Jzz) / Jxp * (-0.7) * 1.1 + p->Jr * Omr / Jxp * (-0.7) + 0.01 / Jxp
                    - mgc * sin(0.3) / Jxp + 0.003 / Jxp;
  const double e2 = (Jzz - Jxp) / Jyp * 0.5 * 1.1 - p->Jr * Omr / Jyp * 0.5 - 0.02 / Jyp
                    - mgc * sin(-0.2) / Jyp + 0.004 / Jyp;
  const double e3 = (1.8e-3 - 1.8e-3) / Jzz * 0.5 * (-0.7) + 0.005 / Jzz - 0.002 / Jzz;
  ck_assert_double_eq_tol(dx.rate[0], e1, 1e-12 * fabs(e1) + 1e-12);
  ck_assert_double_eq_tol(dx.rate[1], e2, 1e-12 * fabs(e2) + 1e-12);
  ck_assert_double_eq_tol(dx.rate[2], e3, 1e-12);
  ck_assert_double_eq(dx.eul[0], 0.5);
  ck_assert_double_eq(dx.eul[1], -0.7);
  ck_assert_double_eq(dx.eul[2], 1.1);
  /* Omr override replaces the rotor-derived one */
  in.Omr = 0.0;
  sitl_plant_deriv(&pl, 0.0, &x, &in, &dx);
  ck_assert_double_eq_tol(dx.rate[0], e1 - p->Jr * Omr / Jxp * (-0.7), 1e-9);
}
END_TEST

/* Rotor model: lag closed form, T_max clip, instantaneous rotors, efficiency. */
START_TEST(test_rotor_model)
{
  struct sitl_plant_config p;
  sitl_plant_config_default(&p);
  p.motor_tau = 0.05;
  p.T_max = 2.5;
  struct sitl_plant pl;
  char err[128];
  ck_assert_int_eq(sitl_plant_init(&pl, &p, err, sizeof(err)), 0);
  struct sitl_plant_input in;
  sitl_plant_input_init(&in);
  in.T_cmd[0] = 1.0; in.T_cmd[1] = 5.0; in.T_cmd[2] = -1.0; in.T_cmd[3] = (double)NAN;
  const long n = (long)(0.05 / DT); /* one time constant */
  for (long k = 0; k < n; k++) {
    ck_assert_int_eq(sitl_plant_tick(&pl, &in, DT, 4), 0);
  }
  const double W1 = sqrt(1.0 / p.kT), W2 = sqrt(2.5 / p.kT);
  const double f = 1.0 - exp(-1.0);
  ck_assert_double_eq_tol(pl.x.Omega[0], W1 * f, 1e-9 * W1);
  ck_assert_double_eq_tol(pl.x.Omega[1], W2 * f, 1e-9 * W2);
  ck_assert_double_eq(pl.x.Omega[2], 0.0);
  ck_assert_double_eq(pl.x.Omega[3], 0.0);

  /* instantaneous rotors: Omega = Omega_cmd after one tick */
  p.motor_tau = 0.0;
  ck_assert_int_eq(sitl_plant_init(&pl, &p, err, sizeof(err)), 0);
  ck_assert_int_eq(sitl_plant_tick(&pl, &in, DT, 4), 0);
  ck_assert_double_eq(pl.x.Omega[0], W1);
  ck_assert_double_eq(pl.x.Omega[1], W2);

  /* efficiency scales the thrust (and so the drag torque) of that rotor */
  sitl_plant_set_efficiency(&pl, 0, 0.7);
  double T[4];
  sitl_plant_rotor_thrusts(&pl, &pl.x, T);
  ck_assert_double_eq_tol(T[0], 0.7, 1e-12);
  ck_assert_double_eq_tol(T[1], 2.5, 1e-12);
  double tau[3];
  const double Tt[4] = { 1.0, 0.0, 0.0, 0.0 };
  sitl_plant_torques(&p, Tt, tau);
  ck_assert_double_eq_tol(tau[0], sqrt(2.0) / 2.0 * 0.18, 1e-15);
  ck_assert_double_eq_tol(tau[1], -sqrt(2.0) / 2.0 * 0.18, 1e-15);
  ck_assert_double_eq_tol(tau[2], 1.7e-7 / 5.7e-6, 1e-15);
}
END_TEST

/* Ideal case: with the override the torques are exactly u, whatever T_cmd. */
START_TEST(test_ideal_override)
{
  struct sitl_physics_config c;
  sitl_physics_config_default(&c);
  ck_assert(sitl_physics_is_ideal(&c));
  struct sitl_physics w1, w2;
  char err[128];
  const double e0[3] = { 0.0, 0.0, 0.0 };
  ck_assert_int_eq(sitl_physics_init(&w1, &c, e0, e0, err, sizeof(err)), 0);
  ck_assert_int_eq(sitl_physics_init(&w2, &c, e0, e0, err, sizeof(err)), 0);
  const double Ta[4] = { 1.0, 1.0, 1.0, 1.0 }, Tb[4] = { 2.0, 0.5, 2.0, 0.5 };
  const double u[3] = { 0.01, -0.004, 0.002 };
  /* and the override really is used: a plant fed Tb gives the same attitude
   * as long as Omr is the same (Tb has Omr != 0, so compare with Jr = 0) */
  c.plant.Jr = 0.0;
  ck_assert_int_eq(sitl_physics_init(&w1, &c, e0, e0, err, sizeof(err)), 0);
  ck_assert_int_eq(sitl_physics_init(&w2, &c, e0, e0, err, sizeof(err)), 0);
  for (int k = 0; k < 100; k++) {
    ck_assert_int_eq(sitl_physics_step(&w1, Ta, u), 0);
    ck_assert_int_eq(sitl_physics_step(&w2, Tb, u), 0);
  }
  ck_assert(memcmp(w1.plant.x.eul, w2.plant.x.eul, sizeof(w1.plant.x.eul)) == 0);
  /* closed form: phi = u2 t^2 / (2 Jx') - gravity; check the sign and size */
  ck_assert(w1.plant.x.eul[0] > 0.0);
  /* non-ideal configurations */
  struct sitl_physics_config d = c;
  d.wind.speed = 1.0;
  ck_assert(!sitl_physics_is_ideal(&d));
  d = c; d.plant.motor_tau = 0.01;
  ck_assert(!sitl_physics_is_ideal(&d));
  d = c; d.plant.T_max = 2.5;
  ck_assert(!sitl_physics_is_ideal(&d));
  d = c; d.plant.model = SITL_PLANT_FULL;
  ck_assert(!sitl_physics_is_ideal(&d));
  d = c; d.sensors.delay = 1;
  ck_assert(!sitl_physics_is_ideal(&d));
  d = c; d.faults.rotor = 2;
  ck_assert(!sitl_physics_is_ideal(&d));
  d = c; d.wind.gust_amp = 3.0;
  ck_assert(!sitl_physics_is_ideal(&d));
}
END_TEST

/* Fourth order: halving the step divides the error of the attitude after
 * 1 s by about 16 (measured against a 16x finer run). */
static double free_body_roll(int substeps)
{
  struct sitl_plant_config p;
  sitl_plant_config_default(&p);
  p.model = SITL_PLANT_FULL;
  p.Jyy = 2.6e-3;
  struct sitl_plant pl;
  char err[128];
  ck_assert_int_eq(sitl_plant_init(&pl, &p, err, sizeof(err)), 0);
  pl.x.eul[0] = 0.3;
  pl.x.rate[0] = 3.0;
  pl.x.rate[1] = -2.0;
  pl.x.rate[2] = 6.0;
  struct sitl_plant_input in;
  sitl_plant_input_init(&in);
  const double dt = 0.02; /* coarse on purpose: h w = 0.14 at 1 substep */
  for (int n = 0; n < 50; n++) {
    ck_assert_int_eq(sitl_plant_tick(&pl, &in, dt, substeps), 0);
  }
  return pl.x.eul[0];
}

START_TEST(test_rk4_order)
{
  const double ref = free_body_roll(64);
  const double e1 = fabs(free_body_roll(1) - ref);
  const double e2 = fabs(free_body_roll(2) - ref);
  const double e4 = fabs(free_body_roll(4) - ref);
  printf("rk4 order: errors %.3g %.3g %.3g, ratios %.2f %.2f\n", e1, e2, e4, e1 / e2, e2 / e4);
  ck_assert_msg(e1 / e2 > 12.0 && e1 / e2 < 20.0, "ratio %g", e1 / e2);
  ck_assert_msg(e2 / e4 > 12.0 && e2 / e4 < 20.0, "ratio %g", e2 / e4);
}
END_TEST

/* Kinematics: body <-> Euler rates are inverses; accessors agree across presets. */
START_TEST(test_kinematics)
{
  const double e[3] = { 0.4, -0.6, 2.0 }, xd[3] = { 0.3, -1.2, 0.8 };
  double pqr[3], back[3];
  sitl_kin_body_rates(e, xd, pqr);
  sitl_kin_euler_rates(e, pqr, back);
  for (int i = 0; i < 3; i++) {
    ck_assert_double_eq_tol(back[i], xd[i], 1e-14);
  }
  struct sitl_plant a, b;
  init_plant(&a, SITL_PLANT_PAPER);
  init_plant(&b, SITL_PLANT_FULL);
  sitl_plant_set_attitude(&a, e, xd);
  sitl_plant_set_attitude(&b, e, xd);
  double ra[3], rb[3], ea[3], eb[3];
  sitl_plant_body_rates(&a, &a.x, ra);
  sitl_plant_body_rates(&b, &b.x, rb);
  sitl_plant_euler_rates(&a, &a.x, ea);
  sitl_plant_euler_rates(&b, &b.x, eb);
  for (int i = 0; i < 3; i++) {
    ck_assert_double_eq_tol(ra[i], rb[i], 1e-15);
    ck_assert_double_eq_tol(ea[i], eb[i], 1e-14);
    ck_assert_double_eq_tol(b.x.rate[i], pqr[i], 1e-15);
  }
  /* DCM is orthonormal and maps body x to NED per ZYX */
  double R[3][3];
  sitl_kin_dcm(e, R);
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++) {
      double s = 0.0;
      for (int k = 0; k < 3; k++) {
        s += R[k][i] * R[k][j];
      }
      ck_assert_double_eq_tol(s, (i == j) ? 1.0 : 0.0, 1e-15);
    }
  }
  ck_assert_double_eq_tol(R[2][0], -sin(e[1]), 1e-15);
}
END_TEST

/*
 * The FULL plant's quaternion (sitl_kin.h): q of ZYX Euler angles is a unit
 * quaternion whose rotation is sitl_kin_dcm() of the angles; the angles
 * come back from it with sines and cosines that are libm's to an ulp or
 * two; an angle past +-pi comes back near its reference, not wrapped.
 */
START_TEST(test_quaternion)
{
  const double grid[5] = { -2.9, -1.1, 0.0, 0.7, 3.1 };
  const double thetas[5] = { -1.45, -0.6, 0.0, 0.3, 1.45 };
  for (int a = 0; a < 5; a++) {
    for (int b = 0; b < 5; b++) {
      for (int c = 0; c < 5; c++) {
        const double e[3] = { grid[a], thetas[b], grid[(c + 2) % 5] };
        double q[4], Rq[3][3], Re[3][3], back[3];
        sitl_kin_quat_of_euler(e, q);
        ck_assert_double_eq_tol(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-15);
        sitl_kin_quat_dcm(q, Rq);
        sitl_kin_dcm(e, Re);
        for (int i = 0; i < 3; i++) {
          for (int j = 0; j < 3; j++) {
            ck_assert_double_eq_tol(Rq[i][j], Re[i][j], 2e-15);
          }
        }
        struct sitl_kin_trig k;
        sitl_kin_euler_of_quat(q, NULL, back, &k);
        for (int i = 0; i < 3; i++) {
          /* theta near 90 deg: asin loses digits (d theta = d R20 / cos theta) */
          ck_assert_double_eq_tol(back[i], e[i], 1e-13);
        }
        ck_assert_double_eq_tol(k.sf, sin(back[0]), 1e-15);
        ck_assert_double_eq_tol(k.cf, cos(back[0]), 1e-15);
        ck_assert_double_eq_tol(k.st, sin(back[1]), 1e-15);
        ck_assert_double_eq_tol(k.ct, cos(back[1]), 1e-15);
        ck_assert_double_eq_tol(k.ss, sin(back[2]), 1e-15);
        ck_assert_double_eq_tol(k.cs, cos(back[2]), 1e-15);
      }
    }
  }
  /* continuity: phi = 7 and psi = -9.5 rad come back as such near their references */
  const double far[3] = { 7.0, 0.2, -9.5 }, ref[3] = { 6.99, 0.0, -9.49 };
  double q[4], back[3];
  struct sitl_kin_trig k;
  sitl_kin_quat_of_euler(far, q);
  sitl_kin_euler_of_quat(q, ref, back, &k);
  for (int i = 0; i < 3; i++) {
    ck_assert_double_eq_tol(back[i], far[i], 1e-13);
  }
  sitl_kin_euler_of_quat(q, NULL, back, &k);
  ck_assert_double_eq_tol(back[0], 7.0 - 2.0 * M_PI, 1e-13);
  ck_assert_double_eq_tol(back[2], -9.5 + 4.0 * M_PI, 1e-13);
}
END_TEST

/*
 * FULL against a closed form: a free symmetric-free body (c = 0, Jr = 0, no
 * torque) spinning about its principal z axis keeps omega = (0, 0, r) and
 * turns as R(t) = R0 Rz(r t). From a tilted start at r = 2 rad/s over 10 s
 * (20 rad, psi past +-pi three times) the attitude matches it to 1e-12,
 * the Euler angles never jump by 2 pi, and the plant's quaternion stays a
 * unit one (|q| - 1 < 4e-16).
 */
START_TEST(test_quaternion_spin)
{
  struct sitl_plant_config p;
  sitl_plant_config_default(&p);
  p.model = SITL_PLANT_FULL;
  p.c = 0.0;
  p.Jr = 0.0;
  struct sitl_plant pl;
  char err[128];
  ck_assert_int_eq(sitl_plant_init(&pl, &p, err, sizeof(err)), 0);
  const double e0[3] = { 0.3, -0.4, 1.0 }, r = 2.0;
  double R0[3][3];
  sitl_kin_dcm(e0, R0);
  pl.x.eul[0] = e0[0];
  pl.x.eul[1] = e0[1];
  pl.x.eul[2] = e0[2];
  pl.x.rate[0] = 0.0;
  pl.x.rate[1] = 0.0;
  pl.x.rate[2] = r;
  struct sitl_plant_input in;
  sitl_plant_input_init(&in);
  double maxR = 0.0, maxjump = 0.0, maxn = 0.0;
  const long N = (long)(10.0 / DT);
  for (long n = 1; n <= N; n++) {
    double prev[3];
    memcpy(prev, pl.x.eul, sizeof prev);
    ck_assert_int_eq(sitl_plant_tick(&pl, &in, DT, 4), 0);
    const double a = r * DT * (double)n, ca = cos(a), sa = sin(a);
    const double Rz[3][3] = { { ca, -sa, 0.0 }, { sa, ca, 0.0 }, { 0.0, 0.0, 1.0 } };
    double R[3][3];
    sitl_kin_dcm(pl.x.eul, R);
    for (int i = 0; i < 3; i++) {
      for (int j = 0; j < 3; j++) {
        double ex = 0.0;
        for (int m = 0; m < 3; m++) {
          ex += R0[i][m] * Rz[m][j];
        }
        maxR = fmax(maxR, fabs(R[i][j] - ex));
      }
      maxjump = fmax(maxjump, fabs(pl.x.eul[i] - prev[i]));
    }
    maxn = fmax(maxn, fabs(sqrt(pl.q[0] * pl.q[0] + pl.q[1] * pl.q[1] + pl.q[2] * pl.q[2] + pl.q[3] * pl.q[3]) - 1.0));
  }
  printf("quaternion spin: attitude error %.3g, largest Euler step %.3g rad, |q| - 1 %.3g, psi %.3f rad\n", maxR,
         maxjump, maxn, pl.x.eul[2]);
  ck_assert_msg(maxR < 1e-12, "attitude error %.3g", maxR);
  ck_assert_msg(maxjump < 0.05, "an Euler angle jumped by %.3g rad", maxjump);
  ck_assert_msg(maxn < 4e-16, "|q| - 1 = %.3g", maxn);
  ck_assert_double_eq_tol(pl.x.rate[2], r, 1e-12);
  ck_assert(fabs(pl.x.eul[2]) > 2.0 * M_PI); /* psi integrated past +-pi, continuously */
}
END_TEST

/* The stage trigonometry (sitl_kin_trig_advance): angle-addition steps agree
 * with libm on the new angles to a few ulp, for small increments (the series)
 * and for increments past SITL_TRIG_STEP_MAX (libm itself), also chained over
 * many steps the way a tick chains its stages. */
START_TEST(test_trig_advance)
{
  const double e0[3] = { 0.4, -1.3, 3.1 };
  const double steps[] = { 0.0, 1e-9, -3e-4, 2e-3, -0.02, SITL_TRIG_STEP_MAX, -0.2, 1.7 };
  for (size_t n = 0; n < sizeof(steps) / sizeof(steps[0]); n++) {
    double e1[3];
    for (int i = 0; i < 3; i++) {
      e1[i] = e0[i] + steps[n] * (double)(i + 1) / 3.0;
    }
    struct sitl_kin_trig k0, k1, ref;
    sitl_kin_trig_of(e0, &k0);
    sitl_kin_trig_advance(&k0, e0, e1, &k1);
    sitl_kin_trig_of(e1, &ref);
    const double got[6] = { k1.sf, k1.cf, k1.st, k1.ct, k1.ss, k1.cs };
    const double want[6] = { ref.sf, ref.cf, ref.st, ref.ct, ref.ss, ref.cs };
    for (int i = 0; i < 6; i++) {
      ck_assert_double_eq_tol(got[i], want[i], 4e-16);
    }
  }
  /* 4000 chained steps of 1e-3 rad (8 ticks of 4 substeps x 4 stages is 128):
   * the drift stays at rounding level */
  double e[3] = { 0.1, 0.2, -0.3 }, prev[3];
  struct sitl_kin_trig k;
  sitl_kin_trig_of(e, &k);
  for (int n = 0; n < 4000; n++) {
    memcpy(prev, e, sizeof(e));
    e[0] += 1e-3;
    e[1] -= 7e-4;
    e[2] += 2e-4;
    sitl_kin_trig_advance(&k, prev, e, &k);
  }
  struct sitl_kin_trig ref;
  sitl_kin_trig_of(e, &ref);
  ck_assert_double_eq_tol(k.sf, ref.sf, 1e-13);
  ck_assert_double_eq_tol(k.cf, ref.cf, 1e-13);
  ck_assert_double_eq_tol(k.st, ref.st, 1e-13);
  ck_assert_double_eq_tol(k.ct, ref.ct, 1e-13);
  ck_assert_double_eq_tol(k.ss, ref.ss, 1e-13);
  ck_assert_double_eq_tol(k.cs, ref.cs, 1e-13);
}
END_TEST

/* Bad parameters are refused with the key named; a blown-up state is reported. */
START_TEST(test_validation)
{
  struct sitl_plant_config p;
  char err[128];
  sitl_plant_config_default(&p);
  ck_assert_int_eq(sitl_plant_config_validate(&p, err, sizeof(err)), 0);
  p.Jxx = 0.0;
  ck_assert_int_eq(sitl_plant_config_validate(&p, err, sizeof(err)), -1);
  ck_assert_str_eq(err, "plant.Jxx must be finite and > 0");
  sitl_plant_config_default(&p);
  p.motor_tau = -1.0;
  ck_assert_int_eq(sitl_plant_config_validate(&p, err, sizeof(err)), -1);
  ck_assert_ptr_nonnull(strstr(err, "plant.motor_tau"));
  sitl_plant_config_default(&p);
  p.T_max = (double)NAN;
  ck_assert_int_eq(sitl_plant_config_validate(&p, err, sizeof(err)), -1);
  ck_assert_ptr_nonnull(strstr(err, "plant.T_max"));
  sitl_plant_config_default(&p);
  p.c = (double)INFINITY;
  ck_assert_int_eq(sitl_plant_config_validate(&p, err, sizeof(err)), -1);
  ck_assert_ptr_nonnull(strstr(err, "plant.c"));

  struct sitl_plant pl;
  init_plant(&pl, SITL_PLANT_FULL);
  struct sitl_plant_input in;
  sitl_plant_input_init(&in);
  in.torque_override = true;
  in.tau[0] = (double)INFINITY;
  ck_assert_int_eq(sitl_plant_tick(&pl, &in, DT, 4), -1);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("sitl_physics_plant");
  TCase *tc = tcase_create("plant");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_pendulum_period);
  tcase_add_test(tc, test_pitch_pendulum);
  tcase_add_test(tc, test_free_body_invariants);
  tcase_add_test(tc, test_paper_full_agree);
  tcase_add_test(tc, test_paper_eq8_terms);
  tcase_add_test(tc, test_rotor_model);
  tcase_add_test(tc, test_ideal_override);
  tcase_add_test(tc, test_rk4_order);
  tcase_add_test(tc, test_kinematics);
  tcase_add_test(tc, test_trig_advance);
  tcase_add_test(tc, test_quaternion);
  tcase_add_test(tc, test_quaternion_spin);
  tcase_add_test(tc, test_validation);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
