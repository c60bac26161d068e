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
 * @file tests/sitl_physics/test_aero.c
 * @brief Aerodynamic torque: closed forms, signs, the wind-induced
 *        equilibrium of the uncontrolled rig, and the 18 m/s
 *        disturbance/authority ratio of docs/SITL_MODEL.md.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"

#include "sitl_aero.h"
#include "sitl_physics.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Frame drag and flapping, closed forms and signs. */
START_TEST(test_closed_forms)
{
  struct sitl_aero_config c;
  sitl_aero_config_default(&c);
  const double T0[4] = { 0.0, 0.0, 0.0, 0.0 };
  const double T1[4] = { 0.5, 0.5, 0.5, 0.5 };
  const double vy[3] = { 0.0, 18.0, 0.0 };
  double tau[3];
  sitl_aero_torque(&c, vy, T0, tau);
  const double D = 0.5 * 1.225 * 0.025 * 18.0 * 18.0;
  /* air toward +y pushes the centre of pressure (below the pivot) to +y:
   * the bottom goes right, the top left: negative roll */
  ck_assert_double_eq_tol(tau[0], -0.03 * D, 1e-12);
  ck_assert_double_eq_tol(tau[1], 0.0, 1e-15);
  ck_assert_double_eq_tol(tau[2], 0.0, 1e-15);
  sitl_aero_torque(&c, vy, T1, tau);
  /* flapping tilts the top downwind: positive roll for air toward +y */
  ck_assert_double_eq_tol(tau[0], -0.03 * D + 1e-3 * 2.0 * 18.0, 1e-12);
  /* air toward -x (a head wind): drag pitches nose down, flapping nose up */
  const double vx[3] = { -10.0, 0.0, 0.0 };
  sitl_aero_torque(&c, vx, T1, tau);
  const double Dx = 0.5 * 1.225 * 0.025 * 100.0;
  ck_assert_double_eq_tol(tau[1], -0.03 * Dx + 1e-3 * 2.0 * 10.0, 1e-12);
  ck_assert_double_eq_tol(tau[0], 0.0, 1e-15);
  /* a purely vertical flow gives no moment about the pivot */
  const double vz[3] = { 0.0, 0.0, 7.0 };
  sitl_aero_torque(&c, vz, T1, tau);
  ck_assert_double_eq_tol(fabs(tau[0]) + fabs(tau[1]) + fabs(tau[2]), 0.0, 1e-15);
  /* optional rotor-drag force at the hub height */
  c.k_rd = 0.04;
  c.z_hub = -0.02;
  c.k_flap = 0.0;
  c.cd_area = 0.0;
  sitl_aero_torque(&c, vy, T1, tau);
  ck_assert_double_eq_tol(tau[0], 0.02 * 0.04 * 2.0 * 18.0, 1e-12);
  /* rotation to body axes: at psi = 90 deg an east wind is along body x */
  const double e[3] = { 0.0, 0.0, M_PI / 2.0 }, vn[3] = { 0.0, 5.0, 0.0 };
  double vb[3];
  sitl_aero_ned_to_body(e, vn, vb);
  ck_assert_double_eq_tol(vb[0], 5.0, 1e-12);
  ck_assert_double_eq_tol(vb[1], 0.0, 1e-12);
  /* validation names the key */
  char err[128];
  sitl_aero_config_default(&c);
  c.rho = -1.0;
  ck_assert_int_eq(sitl_aero_config_validate(&c, err, sizeof(err)), -1);
  ck_assert_ptr_nonnull(strstr(err, "aero.rho"));
}
END_TEST

/*
 * Whole chain (wind direction -> NED -> body -> aero torque -> plant): the
 * uncontrolled rig with equal rotor thrusts in an 18 m/s wind from the west
 * has an equilibrium roll with tan(phi) = (k_flap sum(T) V - cp_z D) / (m g c)
 * (the body-axis air velocity is [0, V cos phi, -V sin phi]); started there
 * at rest it stays there, in both presets.
 */
START_TEST(test_wind_equilibrium)
{
  const enum sitl_plant_model models[2] = { SITL_PLANT_PAPER, SITL_PLANT_FULL };
  for (int k = 0; k < 2; k++) {
    struct sitl_physics_config c;
    sitl_physics_config_default(&c);
    c.plant.model = models[k];
    c.wind.speed = 18.0;
    c.wind.turb_sigma = 0.0;
    const double V = 18.0, sumT = 2.0;
    const double D = 0.5 * c.aero.rho * c.aero.cd_area * V * V;
    const double mgc = c.plant.m * c.plant.g * c.plant.c;
    const double phi_eq = atan((c.aero.k_flap * sumT * V - c.aero.cp_z * D) / mgc);
    struct sitl_physics w;
    char err[128];
    const double e0[3] = { phi_eq, 0.0, 0.0 }, z[3] = { 0.0, 0.0, 0.0 };
    ck_assert_int_eq(sitl_physics_init(&w, &c, e0, z, err, sizeof(err)), 0);
    ck_assert(!w.ideal);
    const double T[4] = { 0.5, 0.5, 0.5, 0.5 };
    for (int n = 0; n < 500; n++) {
      ck_assert_int_eq(sitl_physics_step(&w, T, NULL), 0);
    }
    ck_assert_msg(fabs(w.plant.x.eul[0] - phi_eq) < 1e-9, "model %d: phi %.12f vs %.12f", k,
                  w.plant.x.eul[0], phi_eq);
    if (k == 0) {
      printf("wind equilibrium at 18 m/s, sum T = 2 N: phi = %.2f deg\n", phi_eq * 180.0 / M_PI);
    }
    /* and 2 deg away it does move */
    const double e1[3] = { phi_eq + 2.0 * M_PI / 180.0, 0.0, 0.0 };
    ck_assert_int_eq(sitl_physics_init(&w, &c, e1, z, err, sizeof(err)), 0);
    for (int n = 0; n < 50; n++) {
      ck_assert_int_eq(sitl_physics_step(&w, T, NULL), 0);
    }
    ck_assert(w.plant.x.eul[0] < e1[0] - 1e-4);
  }
}
END_TEST

/* A substep's three air velocities, for the inline path (sitl_plant_input.air)
 * and for the same torque through a dist callback picking one by stage time. */
struct air_ctx {
  const struct sitl_aero_config *aero;
  double air[3][3];
  double t_sub, h;
  int substeps_seen;
};

static void air_substep(void *ctx, double t, double h)
{
  struct air_ctx *a = (struct air_ctx *)ctx;
  a->t_sub = t;
  a->h = h;
  a->substeps_seen++;
  /* a different velocity at each stage time, changing from substep to substep */
  for (int j = 0; j < 3; j++) {
    const double tj = t + 0.5 * h * (double)j;
    a->air[j][0] = 3.0 * sin(40.0 * tj);
    a->air[j][1] = 18.0 + 2.0 * cos(25.0 * tj);
    a->air[j][2] = -1.5 + 0.5 * sin(60.0 * tj);
  }
}

static void air_dist(void *ctx, double t, const struct sitl_plant *pl, const struct sitl_plant_state *x,
                     const struct sitl_kin_trig *k, const double T[SITL_ROTORS], double tau_d[3])
{
  const struct air_ctx *a = (const struct air_ctx *)ctx;
  (void)pl;
  (void)x;
  const int j = (t == a->t_sub) ? 0 : (t == a->t_sub + 0.5 * a->h) ? 1 : 2;
  sitl_aero_torque_trig(a->aero, a->air[j], k, T, tau_d);
}

/* A disturbance callback that adds nothing: it sends the plant through its
 * general stage (the one that calls callbacks) with the inline aero on. */
static void zero_dist(void *ctx, double t, const struct sitl_plant *pl, const struct sitl_plant_state *x,
                      const struct sitl_kin_trig *k, const double T[SITL_ROTORS], double tau_d[3])
{
  (void)ctx; (void)t; (void)pl; (void)x; (void)k; (void)T;
  tau_d[0] = tau_d[1] = tau_d[2] = 0.0;
}

/*
 * The plant's inline aerodynamic torque (sitl_plant_input.aero and air, the
 * stage specialised for the campaigns' case) against the same torque
 * through a dist callback (sitl_aero_torque_trig() of the stage's Euler
 * sines and cosines, the general stage): FULL and PAPER with lagged rotors,
 * FULL without lag, and with a torque override too.
 * PAPER integrates the Euler angles with the callback's very arithmetic:
 * the same bits. FULL integrates the quaternion and computes the inline
 * torque from its rotation matrix and |v_ned| (docs/SITL_MODEL.md
 * section 1), the callback from the stage's Euler angles: the same torque
 * to round-off, so the states agree within 1e-12 (angles, rad; rates,
 * rad/s) after 300 ticks, and the rotor speeds, which the torque does not
 * touch, bit for bit. The specialised FULL stage itself gives the same
 * bits as the general one (inline aero plus a callback adding 0).
 */
START_TEST(test_inline_aero_is_the_callback)
{
  struct sitl_aero_config aero;
  sitl_aero_config_default(&aero);
  const struct { enum sitl_plant_model model; double tau; bool override; } cases[4] = {
    { SITL_PLANT_FULL, 0.02, false }, { SITL_PLANT_PAPER, 0.02, false },
    { SITL_PLANT_FULL, 0.0, false }, { SITL_PLANT_FULL, 0.02, true },
  };
  for (int c = 0; c < 4; c++) {
    struct sitl_plant_config pc;
    sitl_plant_config_default(&pc);
    pc.model = cases[c].model;
    pc.motor_tau = cases[c].tau;
    struct sitl_plant pa, pb, pz;
    char err[128];
    ck_assert_int_eq(sitl_plant_init(&pa, &pc, err, sizeof(err)), 0);
    ck_assert_int_eq(sitl_plant_init(&pb, &pc, err, sizeof(err)), 0);
    ck_assert_int_eq(sitl_plant_init(&pz, &pc, err, sizeof(err)), 0);
    const double e0[3] = { 0.1, -0.05, 0.3 }, r0[3] = { 0.2, -0.1, 0.05 };
    sitl_plant_set_attitude(&pa, e0, r0);
    sitl_plant_set_attitude(&pb, e0, r0);
    sitl_plant_set_attitude(&pz, e0, r0);
    struct air_ctx ca = { &aero, { { 0.0 } }, 0.0, 0.0, 0 }, cb = ca, cz = ca;
    struct sitl_plant_input ia, ib, iz;
    sitl_plant_input_init(&ia);
    sitl_plant_input_init(&ib);
    sitl_plant_input_init(&iz);
    ia.aero = &aero;
    ia.air = ca.air;
    ia.substep = air_substep;
    ia.substep_ctx = &ca;
    ib.dist = air_dist;
    ib.dist_ctx = &cb;
    ib.substep = air_substep;
    ib.substep_ctx = &cb;
    iz.aero = &aero;
    iz.air = cz.air;
    iz.substep = air_substep;
    iz.substep_ctx = &cz;
    iz.dist = zero_dist;
    const bool full = cases[c].model == SITL_PLANT_FULL;
    double maxd = 0.0;
    for (int n = 0; n < 300; n++) {
      for (int i = 0; i < SITL_ROTORS; i++) {
        ia.T_cmd[i] = ib.T_cmd[i] = iz.T_cmd[i] = 0.5 + 0.3 * sin(0.05 * (double)(n + 7 * i));
      }
      ia.torque_override = ib.torque_override = iz.torque_override = cases[c].override;
      for (int i = 0; i < 3; i++) {
        ia.tau[i] = ib.tau[i] = iz.tau[i] = 0.01 * cos(0.03 * (double)(n + i));
      }
      pa.t = pb.t = pz.t = 0.002 * (double)n;
      ck_assert_int_eq(sitl_plant_tick(&pa, &ia, 0.002, 4), 0);
      ck_assert_int_eq(sitl_plant_tick(&pb, &ib, 0.002, 4), 0);
      ck_assert_int_eq(sitl_plant_tick(&pz, &iz, 0.002, 4), 0);
      if (!full) {
        ck_assert_msg(memcmp(&pa.x, &pb.x, sizeof pa.x) == 0, "case %d tick %d: phi %.17g vs %.17g", c, n,
                      pa.x.eul[0], pb.x.eul[0]);
        continue;
      }
      ck_assert_msg(memcmp(&pa.x, &pz.x, sizeof pa.x) == 0, "case %d tick %d: specialised phi %.17g vs general %.17g",
                    c, n, pa.x.eul[0], pz.x.eul[0]);
      for (int i = 0; i < 3; i++) {
        maxd = fmax(maxd, fmax(fabs(pa.x.eul[i] - pb.x.eul[i]), fabs(pa.x.rate[i] - pb.x.rate[i])));
      }
      ck_assert_msg(memcmp(pa.x.Omega, pb.x.Omega, sizeof pa.x.Omega) == 0, "case %d tick %d: rotor speeds", c, n);
    }
    if (full) {
      printf("inline aero vs callback, case %d: max state difference %.3g\n", c, maxd);
      ck_assert_msg(maxd < 1e-12, "case %d: inline vs callback differ by %.3g", c, maxd);
    }
    ck_assert_int_eq(ca.substeps_seen, 1200);
    /* the wind moved the rig: the test compares something */
    ck_assert(fabs(pa.x.eul[0] - e0[0]) > 1e-3);
  }
}
END_TEST

/*
 * sitl_plant_input.air_const (the wind without a gust): the frame drag's
 * |v| taken once a tick must give the FULL plant's very bits of the three
 * |v| a substep it replaces, tick after tick, with the air changing from
 * tick to tick; and the aerodynamic torque must act (the rig moves away
 * from the same plant without aero).
 */
START_TEST(test_air_const_same_bits)
{
  struct sitl_aero_config aero;
  sitl_aero_config_default(&aero);
  struct sitl_plant_config pc;
  sitl_plant_config_default(&pc);
  pc.model = SITL_PLANT_FULL;
  pc.motor_tau = 0.02;
  struct sitl_plant pa, pb, p0;
  char err[128];
  ck_assert_int_eq(sitl_plant_init(&pa, &pc, err, sizeof(err)), 0);
  ck_assert_int_eq(sitl_plant_init(&pb, &pc, err, sizeof(err)), 0);
  ck_assert_int_eq(sitl_plant_init(&p0, &pc, err, sizeof(err)), 0);
  const double e0[3] = { 0.1, -0.05, 0.3 }, r0[3] = { 0.2, -0.1, 0.05 };
  sitl_plant_set_attitude(&pa, e0, r0);
  sitl_plant_set_attitude(&pb, e0, r0);
  sitl_plant_set_attitude(&p0, e0, r0);
  double air[3][3];
  struct sitl_plant_input ia, ib, i0;
  for (int n = 0; n < 300; n++) {
    sitl_plant_input_init(&ia);
    sitl_plant_input_init(&ib);
    sitl_plant_input_init(&i0);
    ia.aero = ib.aero = &aero;
    ia.air = ib.air = (const double (*)[3])air;
    ia.air_const = true;
    for (int j = 0; j < 3; j++) {
      air[j][0] = 3.0 * sin(0.04 * (double)n);
      air[j][1] = 18.0 + 2.0 * cos(0.025 * (double)n);
      air[j][2] = -1.5 + 0.5 * sin(0.06 * (double)n);
    }
    for (int i = 0; i < SITL_ROTORS; i++) {
      ia.T_cmd[i] = ib.T_cmd[i] = i0.T_cmd[i] = 0.5 + 0.3 * sin(0.05 * (double)(n + 7 * i));
    }
    pa.t = pb.t = p0.t = 0.002 * (double)n;
    ck_assert_int_eq(sitl_plant_tick(&pa, &ia, 0.002, 4), 0);
    ck_assert_int_eq(sitl_plant_tick(&pb, &ib, 0.002, 4), 0);
    ck_assert_int_eq(sitl_plant_tick(&p0, &i0, 0.002, 4), 0);
    ck_assert_msg(memcmp(&pa.x, &pb.x, sizeof pa.x) == 0 && memcmp(pa.q, pb.q, sizeof pa.q) == 0,
                  "tick %d: phi %.17g (one |v| a tick) vs %.17g", n, pa.x.eul[0], pb.x.eul[0]);
  }
  ck_assert_msg(fabs(pa.x.eul[0] - p0.x.eul[0]) > 1e-3, "aero moved phi by %g only", pa.x.eul[0] - p0.x.eul[0]);
}
END_TEST

/*
 * The rotor lag's RK4 factors kept in the plant (sitl_plant.lag_h): a
 * plant that changes its step (4 substeps, then 2) must follow the new
 * step exactly as a plant whose kept factors are forgotten; and the two
 * steps must differ (the test sees the factors).
 */
START_TEST(test_lag_factors_follow_h)
{
  struct sitl_plant_config pc;
  sitl_plant_config_default(&pc);
  pc.model = SITL_PLANT_FULL;
  pc.motor_tau = 0.02;
  struct sitl_plant pa, pb;
  char err[128];
  ck_assert_int_eq(sitl_plant_init(&pa, &pc, err, sizeof(err)), 0);
  const double e0[3] = { 0.1, -0.05, 0.3 }, r0[3] = { 0.2, -0.1, 0.05 };
  sitl_plant_set_attitude(&pa, e0, r0);
  struct sitl_plant_input in;
  sitl_plant_input_init(&in);
  for (int n = 0; n < 20; n++) {
    for (int i = 0; i < SITL_ROTORS; i++) {
      in.T_cmd[i] = 0.5 + 0.3 * sin(0.05 * (double)(n + 7 * i));
    }
    if (n == 10) {
      pb = pa;
      pb.lag_h = (double)NAN; /* forgotten: recomputed at its next tick */
    }
    ck_assert_int_eq(sitl_plant_tick(&pa, &in, 0.002, (n < 10) ? 4 : 2), 0);
    if (n >= 10) {
      ck_assert_int_eq(sitl_plant_tick(&pb, &in, 0.002, 2), 0);
      ck_assert_msg(memcmp(&pa.x, &pb.x, sizeof pa.x) == 0, "tick %d: Omega0 %.17g vs %.17g", n,
                    pa.x.Omega[0], pb.x.Omega[0]);
    }
  }
  ck_assert(pa.lag_h == 0.001);
  /* the same 20 ticks at 4 substeps throughout end elsewhere in the last bits */
  struct sitl_plant pc4;
  ck_assert_int_eq(sitl_plant_init(&pc4, &pc, err, sizeof(err)), 0);
  sitl_plant_set_attitude(&pc4, e0, r0);
  for (int n = 0; n < 20; n++) {
    for (int i = 0; i < SITL_ROTORS; i++) {
      in.T_cmd[i] = 0.5 + 0.3 * sin(0.05 * (double)(n + 7 * i));
    }
    ck_assert_int_eq(sitl_plant_tick(&pc4, &in, 0.002, 4), 0);
  }
  ck_assert(memcmp(pc4.x.Omega, pa.x.Omega, sizeof pa.x.Omega) != 0);
}
END_TEST

/*
 * The 18 m/s ratio of docs/SITL_MODEL.md: steady 18 m/s wind along body y
 * at level attitude; the controller holds the roll with u2 = -tau_x while
 * the test-bed mixer runs u1 = 4 T_min + (sqrt2/L)|u2| (pure roll), which
 * feeds back into the flapping moment. Authority = sqrt2/2 L 2 (T_max - T_min).
 */
START_TEST(test_authority_ratio)
{
  struct sitl_aero_config c;
  sitl_aero_config_default(&c);
  const double L = 0.18, Tmin = 0.096, Tmax = 2.5, V = 18.0;
  const double authority = sqrt(2.0) / 2.0 * L * 2.0 * (Tmax - Tmin);
  double u2 = 0.0;
  for (int it = 0; it < 100; it++) { /* fixed point of the thrust-flapping loop */
    const double u1 = 4.0 * Tmin + sqrt(2.0) / L * fabs(u2);
    const double T[4] = { u1 / 4.0, u1 / 4.0, u1 / 4.0, u1 / 4.0 };
    const double v[3] = { 0.0, V, 0.0 };
    double tau[3];
    sitl_aero_torque(&c, v, T, tau);
    u2 = -tau[0];
  }
  const double ratio = fabs(u2) / authority;
  const double drag_only = 0.5 * c.rho * c.cd_area * V * V * c.cp_z;
  printf("18 m/s: disturbance %.4f N m (frame drag alone %.4f), roll authority %.4f N m, ratio %.1f %%\n",
         fabs(u2), drag_only, authority, 100.0 * ratio);
  ck_assert_double_eq_tol(authority, 0.6119, 1e-4);
  ck_assert_msg(ratio > 0.15 && ratio < 0.5, "ratio %g", ratio);
  /* at 18 + 2 sigma_u of the MIL-HDBK default (3.4 m/s) drag grows as v^2 */
  const double v2 = 18.0 + 2.0 * 3.4;
  printf("at %.1f m/s (mean + 2 sigma_u): frame drag moment %.4f N m = %.1f %% of authority\n", v2,
         drag_only * v2 * v2 / (V * V), 100.0 * drag_only * v2 * v2 / (V * V) / authority);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("sitl_physics_aero");
  TCase *tc = tcase_create("aero");
  tcase_add_test(tc, test_closed_forms);
  tcase_add_test(tc, test_wind_equilibrium);
  tcase_add_test(tc, test_authority_ratio);
  tcase_add_test(tc, test_inline_aero_is_the_callback);
  tcase_add_test(tc, test_air_const_same_bits);
  tcase_add_test(tc, test_lag_factors_follow_h);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
