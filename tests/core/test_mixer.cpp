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
 * @file tests/core/test_mixer.cpp
 * @brief The mixer (CONTROL_SPEC section 5, paper Eqs. 7, 36-38) against an
 *        independent Eigen inversion of Eq. 7: thrusts, Eq. 36-37
 *        differential thrusts (sum zero), the test-bed minimum-thrust
 *        collective, the flight collective, each desaturation stage with
 *        its flag (collective first, yaw next, roll and pitch last with
 *        their ratio kept), rotor speeds, Omr, command maps and their
 *        endpoints, the safe and bad-input paths, config validation.
 */

#include <Eigen/Dense>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "smc_mixer.h"
#include "test_main.h"

namespace {

/* Eq. 7 with the config's L, kT, kM: [u1 u2 u3 u4]^T = A [T1 T2 T3 T4]^T. */
Eigen::Matrix4d eq7(const smc_mixer_config &c)
{
  const double s = std::sqrt(2.0) / 2.0 * static_cast<double>(c.L);
  const double y = static_cast<double>(c.kM) / static_cast<double>(c.kT);
  Eigen::Matrix4d A;
  A << 1.0, 1.0, 1.0, 1.0,
       s, -s, -s, s,
       -s, -s, s, s,
       y, -y, y, -y;
  return A;
}

/* differential thrusts of a torque request: A^-1 [0, tau] */
Eigen::Vector4d ubar_of(const smc_mixer_config &c, const double tau[3])
{
  Eigen::Vector4d u(0.0, tau[0], tau[1], tau[2]);
  return eq7(c).inverse() * u;
}

/* float rotor thrusts as an Eigen vector */
Eigen::Vector4d vec_T(const float T[4])
{
  return Eigen::Vector4d(static_cast<double>(T[0]), static_cast<double>(T[1]),
                         static_cast<double>(T[2]), static_cast<double>(T[3]));
}

double spread(const Eigen::Vector4d &v)
{
  return v.maxCoeff() - v.minCoeff();
}

smc_mixer_config testbed()
{
  smc_mixer_config c;
  smc_mixer_config_default(&c);
  return c;
}

smc_mixer_config flight(float failsafe_u1)
{
  smc_mixer_config c = testbed();
  c.mode = SMC_MIXER_FLIGHT;
  c.failsafe_u1 = failsafe_u1;
  return c;
}

smc_mixer_output run(const smc_mixer_config &c, float u1, const double tau_d[3], bool safe = false)
{
  float tau[3] = {static_cast<float>(tau_d[0]), static_cast<float>(tau_d[1]),
                  static_cast<float>(tau_d[2])};
  smc_mixer_output o;
  std::memset(&o, 0xFF, sizeof o);
  smc_mixer_run(&c, u1, tau, safe, &o);
  return o;
}

/* The float request as the mixer sees it, back in double. */
void as_float(const double in[3], double out[3])
{
  for (int i = 0; i < 3; i++) {
    out[i] = static_cast<double>(static_cast<float>(in[i]));
  }
}

/* omega, Omr, cmd: the parts that follow from T alone. */
void check_speeds_and_cmds(const smc_mixer_config &c, const smc_mixer_output &o, const char *ctx)
{
  const double kT = static_cast<double>(c.kT);
  const double om_full = std::sqrt(static_cast<double>(c.T_full) / kT);
  double omr = 0.0;
  for (int i = 0; i < 4; i++) {
    const double T = static_cast<double>(o.T[i]);
    const double om = std::sqrt(T / kT);
    CK_CLOSE_CTX(o.omega[i], om, 1e-6 * om + 1e-6, ctx);
    omr += (i % 2 == 0) ? om : -om; /* Omega1 - Omega2 + Omega3 - Omega4 */
    const double lin = (c.map == SMC_MAP_OMEGA) ? om / om_full : T / static_cast<double>(c.T_full);
    double cmd = static_cast<double>(c.cmd_min) +
                 static_cast<double>(c.cmd_max - c.cmd_min) * lin;
    cmd = std::min(std::max(cmd, static_cast<double>(c.cmd_min)), static_cast<double>(c.cmd_max));
    /* rounded to nearest; float noise may only matter within 1e-3 of a half */
    CK_REQUIRE(std::fabs(static_cast<double>(o.cmd[i]) - cmd) <= 0.5 + 2e-3 * (1.0 + std::fabs(cmd) * 1e-3),
               "[%s] cmd[%d] = %d, expected round(%.4f)", ctx, i, o.cmd[i], cmd);
    CK_REQUIRE(o.cmd[i] >= c.cmd_min && o.cmd[i] <= c.cmd_max, "[%s] cmd[%d] out of range", ctx,
               i);
  }
  CK_CLOSE_CTX(o.omr, omr, 1e-5 * std::fabs(static_cast<double>(o.omega[0]) * 4.0) + 1e-4, ctx);
  /* achieved u = Eq. 7 of the T that are output */
  Eigen::Vector4d T = vec_T(o.T);
  Eigen::Vector4d u = eq7(c) * T;
  const double coef[4] = {1.0, std::sqrt(2.0) / 2.0 * static_cast<double>(c.L),
                          std::sqrt(2.0) / 2.0 * static_cast<double>(c.L),
                          static_cast<double>(c.kM) / static_cast<double>(c.kT)};
  for (int i = 0; i < 4; i++) {
    /* a float evaluation of Eq. 7: a few ulps of the thrusts through its coefficient */
    CK_CLOSE_CTX(o.u[i], u[i],
                 1e-6 * std::fabs(u[i]) + 8.0 * static_cast<double>(FLT_EPSILON) * T.cwiseAbs().sum() * coef[i] + 1e-12,
                 ctx);
  }
}

/* Tolerance of an achieved torque u_{i+1} (i = 0..2) reproduced from float
 * thrusts: 1e-5 of the request plus 2 float ulps of the thrusts through
 * the Eq. 7 coefficient (a 1e-6 N m request on 0.5 N rotors is only
 * representable to ~1e-9 N m). */
double torque_tol(const smc_mixer_config &c, const double tau[3], const float T[4], int i)
{
  double sumT = 0.0;
  for (int k = 0; k < 4; k++) {
    sumT += std::fabs(static_cast<double>(T[k]));
  }
  double coef = (i < 2) ? std::sqrt(2.0) / 2.0 * static_cast<double>(c.L)
                        : static_cast<double>(c.kM) / static_cast<double>(c.kT);
  return 1e-5 * (std::fabs(tau[0]) + std::fabs(tau[1]) + std::fabs(tau[2])) +
         2.0 * static_cast<double>(FLT_EPSILON) * sumT * coef + 1e-12;
}

/* Requests that need no desaturation with the default limits. */
const double k_small[][3] = {
  {0.0, 0.0, 0.0},      {0.05, 0.0, 0.0},    {0.0, -0.05, 0.0}, {0.0, 0.0, 0.02},
  {0.03, -0.02, 0.01},  {-0.1, 0.08, -0.05}, {0.2, 0.2, 0.0},   {-0.15, -0.05, 0.1},
  {1e-6, -1e-7, 1e-8},  {0.0, 0.0, -0.12},
};
const size_t N_SMALL = sizeof(k_small) / sizeof(k_small[0]);

}  // namespace

START_TEST(test_defaults_and_validation)
{
  smc_mixer_config c = testbed();
  ck_assert_int_eq(c.mode, SMC_MIXER_TESTBED);
  ck_assert_int_eq(c.map, SMC_MAP_OMEGA);
  CK_CLOSE(c.L, 0.18, 1e-8);
  CK_CLOSE(c.kT, 5.7e-6, 1e-7 * 5.7e-6);
  CK_CLOSE(c.kM, 1.7e-7, 1e-7 * 1.7e-7);
  CK_CLOSE(c.T_min, 0.096, 1e-8);
  CK_CLOSE(c.T_max, 2.5, 1e-7);
  CK_CLOSE(c.T_full, 2.5, 1e-7);
  ck_assert_int_eq(c.cmd_min, 0);
  ck_assert_int_eq(c.cmd_max, 9600);
  ck_assert_int_eq(smc_mixer_config_validate(&c), SMC_OK);
  ck_assert_int_eq(smc_mixer_config_validate(nullptr), SMC_ERR_NULL);
  smc_mixer_config b = c;
  b.mode = SMC_MIXER_MODE_COUNT;
  ck_assert_int_eq(smc_mixer_config_validate(&b), SMC_ERR_MIXER_MODE);
  b = c;
  b.T_min = -0.1f;
  ck_assert_int_eq(smc_mixer_config_validate(&b), SMC_ERR_MIXER_THRUST);
  b = c;
  b.T_max = b.T_min;
  ck_assert_int_eq(smc_mixer_config_validate(&b), SMC_ERR_MIXER_THRUST);
  b = c;
  b.T_max = NAN;
  ck_assert_int_eq(smc_mixer_config_validate(&b), SMC_ERR_MIXER_THRUST);
  b = c;
  b.T_max = INFINITY; /* allowed: no upper limit */
  ck_assert_int_eq(smc_mixer_config_validate(&b), SMC_OK);
  b = c;
  b.T_full = 0.0f;
  ck_assert_int_eq(smc_mixer_config_validate(&b), SMC_ERR_MIXER_MAP);
  b = c;
  b.T_full = INFINITY;
  ck_assert_int_eq(smc_mixer_config_validate(&b), SMC_ERR_MIXER_MAP);
  b = c;
  b.cmd_min = 9600;
  ck_assert_int_eq(smc_mixer_config_validate(&b), SMC_ERR_MIXER_MAP);
  b = c;
  b.map = SMC_MAP_COUNT;
  ck_assert_int_ne(smc_mixer_config_validate(&b), SMC_OK);
  b = c;
  b.L = 0.0f;
  ck_assert_int_ne(smc_mixer_config_validate(&b), SMC_OK);
  b = c;
  b.kT = NAN;
  ck_assert_int_ne(smc_mixer_config_validate(&b), SMC_OK);
  b = c;
  b.kM = -1.0f;
  ck_assert_int_ne(smc_mixer_config_validate(&b), SMC_OK);
  /* Derived constants (fuzzing findings): each input finite and positive,
   * but kM/kT overflows, sqrt(T/kT) overflows, or the full-scale rotor
   * speed sqrt(T_full/kT) underflows to 0 (omega map 0/0). */
  b = c;
  b.kT = 1e-30f;
  b.kM = 1e30f;
  ck_assert_int_eq(smc_mixer_config_validate(&b), SMC_ERR_MIXER_SCALE);
  b = c;
  b.kT = 1e-42f; /* denormal */
  ck_assert_int_eq(smc_mixer_config_validate(&b), SMC_ERR_MIXER_SCALE);
  b = c;
  b.T_min = 0.0f;
  b.T_full = 1e-44f; /* denormal, > T_min */
  b.kT = 1e30f;
  b.kM = 1e30f;
  ck_assert_int_eq(smc_mixer_config_validate(&b), SMC_ERR_MIXER_SCALE);
  b.T_full = 2.5f; /* the same rotor with a normal full scale is accepted */
  ck_assert_int_eq(smc_mixer_config_validate(&b), SMC_OK);
}
END_TEST

/* Eq. 36-37 (closed form) = Eigen's A^-1 [0 tau], and they sum to zero. */
START_TEST(test_ubar_eq36_37)
{
  smc_mixer_config c = testbed();
  const double a = std::sqrt(2.0) / (4.0 * static_cast<double>(c.L));
  const double y = static_cast<double>(c.kT) / (4.0 * static_cast<double>(c.kM));
  for (size_t k = 0; k < N_SMALL; k++) {
    double tau[3];
    as_float(k_small[k], tau);
    smc_mixer_output o = run(c, 0.0f, tau);
    Eigen::Vector4d ub = ubar_of(c, tau);
    const double closed[4] = {a * tau[0] - a * tau[1] + y * tau[2],
                              -a * tau[0] - a * tau[1] - y * tau[2],
                              -a * tau[0] + a * tau[1] + y * tau[2],
                              a * tau[0] + a * tau[1] - y * tau[2]};
    double sum = 0.0, mag = 1e-12;
    for (int i = 0; i < 4; i++) {
      mag += std::fabs(closed[i]);
    }
    for (int i = 0; i < 4; i++) {
      CK_CLOSE(ub[i], closed[i], 1e-12 * mag); /* the two references agree */
      CK_CLOSE(o.ubar[i], closed[i], 1e-6 * mag);
      sum += static_cast<double>(o.ubar[i]);
    }
    CK_CLOSE(sum, 0.0, 1e-6 * mag);
  }
}
END_TEST

/* Test bed (Eq. 38): u1 = 4 (T_min - min ubar), min T = T_min, T = A^-1 [u1 tau]. */
START_TEST(test_testbed_min_thrust)
{
  smc_mixer_config c = testbed();
  Eigen::Matrix4d Ai = eq7(c).inverse();
  for (size_t k = 0; k < N_SMALL; k++) {
    double tau[3];
    as_float(k_small[k], tau);
    smc_mixer_output o = run(c, 123.0f /* ignored */, tau);
    char ctx[64];
    std::snprintf(ctx, sizeof ctx, "testbed request %zu", k);
    Eigen::Vector4d ub = ubar_of(c, tau);
    double u1 = 4.0 * (static_cast<double>(c.T_min) - ub.minCoeff());
    Eigen::Vector4d T = Ai * Eigen::Vector4d(u1, tau[0], tau[1], tau[2]);
    double scale = T.cwiseAbs().sum();
    for (int i = 0; i < 4; i++) {
      CK_CLOSE_CTX(o.T[i], T[i], 1e-6 * scale + 1e-8, ctx);
    }
    double tmin = static_cast<double>(*std::min_element(o.T, o.T + 4));
    CK_CLOSE_CTX(tmin, c.T_min, 1e-6 * scale + 1e-8, ctx);
    CK_REQUIRE(o.flags == 0u, "[%s] flags 0x%x", ctx, o.flags);
    CK_CLOSE_CTX(o.yaw_scale, 1.0, 0.0, ctx);
    CK_CLOSE_CTX(o.rp_scale, 1.0, 0.0, ctx);
    /* T reproduces u1..u4 within 1e-5 relative */
    const double want[4] = {u1, tau[0], tau[1], tau[2]};
    Eigen::Vector4d got_u = eq7(c) * vec_T(o.T);
    for (int i = 0; i < 4; i++) {
      double tol = (i == 0) ? 1e-5 * std::fabs(u1) : torque_tol(c, tau, o.T, i - 1);
      CK_CLOSE_CTX(got_u[i], want[i], tol, ctx);
      CK_CLOSE_CTX(o.u[i], want[i], tol, ctx);
    }
    check_speeds_and_cmds(c, o, ctx);
  }
}
END_TEST

/* Flight: u1 from the setpoint when feasible. */
START_TEST(test_flight_collective)
{
  smc_mixer_config c = flight(1.0f);
  Eigen::Matrix4d Ai = eq7(c).inverse();
  const float u1s[] = {2.0f, 4.12f, 6.0f, 1.5f};
  for (float u1 : u1s) {
    for (size_t k = 0; k < N_SMALL; k++) {
      double tau[3];
      as_float(k_small[k], tau);
      Eigen::Vector4d T = Ai * Eigen::Vector4d(static_cast<double>(u1), tau[0], tau[1], tau[2]);
      if (T.minCoeff() < static_cast<double>(c.T_min) + 1e-4 ||
          T.maxCoeff() > static_cast<double>(c.T_max) - 1e-4) {
        continue; /* needs desaturation: tested below */
      }
      smc_mixer_output o = run(c, u1, tau);
      char ctx[64];
      std::snprintf(ctx, sizeof ctx, "flight u1 %g request %zu", static_cast<double>(u1), k);
      for (int i = 0; i < 4; i++) {
        CK_CLOSE_CTX(o.T[i], T[i], 1e-6 * T.cwiseAbs().sum(), ctx);
      }
      CK_REQUIRE(o.flags == 0u, "[%s] flags 0x%x", ctx, o.flags);
      CK_CLOSE_CTX(o.u[0], u1, 1e-5 * static_cast<double>(u1), ctx);
      for (int i = 0; i < 3; i++) {
        CK_CLOSE_CTX(o.u[i + 1], tau[i], torque_tol(c, tau, o.T, i), ctx);
      }
      check_speeds_and_cmds(c, o, ctx);
    }
  }
}
END_TEST

/* Stage 1: the collective moves to the closest feasible value; torques intact. */
START_TEST(test_stage1_collective)
{
  smc_mixer_config c = flight(1.0f);
  Eigen::Matrix4d Ai = eq7(c).inverse();
  const double Tmin = static_cast<double>(c.T_min), Tmax = static_cast<double>(c.T_max);
  for (size_t k = 0; k < N_SMALL; k++) {
    double tau[3];
    as_float(k_small[k], tau);
    Eigen::Vector4d ub = ubar_of(c, tau);
    const float u1s[] = {0.0f, -5.0f, 0.2f, 9.9f, 50.0f};
    for (float u1 : u1s) {
      double lo = 4.0 * (Tmin - ub.minCoeff()), hi = 4.0 * (Tmax - ub.maxCoeff());
      double want_u1 = std::min(std::max(static_cast<double>(u1), lo), hi);
      if (std::fabs(want_u1 - static_cast<double>(u1)) < 1e-3) {
        continue;
      }
      smc_mixer_output o = run(c, u1, tau);
      char ctx[64];
      std::snprintf(ctx, sizeof ctx, "stage 1 u1 %g request %zu", static_cast<double>(u1), k);
      CK_REQUIRE(o.flags == SMC_MIX_COLLECTIVE_MOVED, "[%s] flags 0x%x", ctx, o.flags);
      Eigen::Vector4d T = Ai * Eigen::Vector4d(want_u1, tau[0], tau[1], tau[2]);
      for (int i = 0; i < 4; i++) {
        CK_CLOSE_CTX(o.T[i], T[i], 1e-6 * T.cwiseAbs().sum(), ctx);
      }
      CK_CLOSE_CTX(o.u[0], want_u1, 1e-5 * want_u1, ctx);
      for (int i = 0; i < 3; i++) {
        CK_CLOSE_CTX(o.u[i + 1], tau[i], torque_tol(c, tau, o.T, i), ctx);
      }
      CK_CLOSE_CTX(o.yaw_scale, 1.0, 0.0, ctx);
      CK_CLOSE_CTX(o.rp_scale, 1.0, 0.0, ctx);
      check_speeds_and_cmds(c, o, ctx);
    }
  }
}
END_TEST

/* Largest s in [0, 1] with spread(a + s b) <= D (pairwise constraints, exact in double). */
double max_scale(const Eigen::Vector4d &a, const Eigen::Vector4d &b, double D)
{
  double s = 1.0;
  for (int i = 0; i < 4; i++) {
    for (int j = 0; j < 4; j++) {
      double db = b[i] - b[j], da = a[i] - a[j];
      if (db > 0.0) {
        s = std::min(s, (D - da) / db);
      }
    }
  }
  return std::max(s, 0.0);
}

/* Stage 2: yaw scaled by the largest factor that fits; roll/pitch intact. */
START_TEST(test_stage2_yaw)
{
  const double reqs[][3] = {{0.05, 0.03, 0.5}, {-0.1, 0.0, -0.3}, {0.0, 0.0, 0.2},
                            {0.2, -0.1, 0.25}, {0.01, 0.01, -1.0}};
  for (int mode = 0; mode < 2; mode++) {
    smc_mixer_config c = (mode == 0) ? testbed() : flight(1.0f);
    const double D = static_cast<double>(c.T_max) - static_cast<double>(c.T_min);
    for (const auto &rq : reqs) {
      double tau[3];
      as_float(rq, tau);
      const double rp[3] = {tau[0], tau[1], 0.0}, yw[3] = {0.0, 0.0, tau[2]};
      Eigen::Vector4d a = ubar_of(c, rp), b = ubar_of(c, yw);
      ck_assert(spread(a + b) > D && spread(a) <= D); /* the case is a stage-2 case */
      double s = max_scale(a, b, D);
      smc_mixer_output o = run(c, 5.0f, tau);
      char ctx[80];
      std::snprintf(ctx, sizeof ctx, "stage 2 mode %d tau %g %g %g", mode, tau[0], tau[1], tau[2]);
      CK_REQUIRE((o.flags & SMC_MIX_YAW_REDUCED) && !(o.flags & SMC_MIX_RP_REDUCED) &&
                   !(o.flags & (SMC_MIX_SAFE | SMC_MIX_BAD_INPUT)),
                 "[%s] flags 0x%x", ctx, o.flags);
      CK_CLOSE_CTX(o.yaw_scale, s, 1e-5, ctx);
      CK_CLOSE_CTX(o.rp_scale, 1.0, 0.0, ctx);
      /* the spread fits exactly: one rotor at T_min, one at T_max */
      CK_CLOSE_CTX(*std::min_element(o.T, o.T + 4), c.T_min, 2e-5, ctx);
      CK_CLOSE_CTX(*std::max_element(o.T, o.T + 4), c.T_max, 2e-5, ctx);
      Eigen::Vector4d T = (a + s * b).array() + (static_cast<double>(c.T_min) - (a + s * b).minCoeff());
      for (int i = 0; i < 4; i++) {
        CK_CLOSE_CTX(o.T[i], T[i], 2e-5, ctx);
      }
      CK_CLOSE_CTX(o.u[1], tau[0], 1e-5 * (std::fabs(tau[0]) + std::fabs(tau[1])) + 1e-7, ctx);
      CK_CLOSE_CTX(o.u[2], tau[1], 1e-5 * (std::fabs(tau[0]) + std::fabs(tau[1])) + 1e-7, ctx);
      CK_CLOSE_CTX(o.u[3], s * tau[2], 1e-4 * std::fabs(tau[2]) + 1e-7, ctx);
      check_speeds_and_cmds(c, o, ctx);
    }
  }
}
END_TEST

/* Stage 3: even zero yaw does not fit: yaw 0, roll and pitch scaled together. */
START_TEST(test_stage3_roll_pitch)
{
  const double reqs[][3] = {{0.5, 0.3, 0.1}, {-1.0, 0.0, 0.0}, {0.4, -0.4, -0.2},
                            {0.0, 2.0, 0.5}, {1e3, 5e2, 1e2}};
  for (int mode = 0; mode < 2; mode++) {
    smc_mixer_config c = (mode == 0) ? testbed() : flight(1.0f);
    const double D = static_cast<double>(c.T_max) - static_cast<double>(c.T_min);
    for (const auto &rq : reqs) {
      double tau[3];
      as_float(rq, tau);
      const double rp[3] = {tau[0], tau[1], 0.0};
      Eigen::Vector4d a = ubar_of(c, rp);
      ck_assert(spread(a) > D);
      double g = D / spread(a);
      smc_mixer_output o = run(c, 5.0f, tau);
      char ctx[80];
      std::snprintf(ctx, sizeof ctx, "stage 3 mode %d tau %g %g %g", mode, tau[0], tau[1], tau[2]);
      CK_REQUIRE((o.flags & SMC_MIX_RP_REDUCED) && !(o.flags & (SMC_MIX_SAFE | SMC_MIX_BAD_INPUT)),
                 "[%s] flags 0x%x", ctx, o.flags);
      if (tau[2] != 0.0) {
        CK_REQUIRE(o.flags & SMC_MIX_YAW_REDUCED, "[%s] yaw not given up first (0x%x)", ctx,
                   o.flags);
      }
      CK_CLOSE_CTX(o.yaw_scale, 0.0, 0.0, ctx);
      CK_CLOSE_CTX(o.rp_scale, g, 1e-5 * g, ctx);
      CK_CLOSE_CTX(o.u[3], 0.0, 1e-6, ctx);
      CK_CLOSE_CTX(o.u[1], g * tau[0], 1e-4 * g * (std::fabs(tau[0]) + std::fabs(tau[1])) + 1e-7, ctx);
      CK_CLOSE_CTX(o.u[2], g * tau[1], 1e-4 * g * (std::fabs(tau[0]) + std::fabs(tau[1])) + 1e-7, ctx);
      /* the roll/pitch ratio is kept (cross product of the directions vanishes) */
      double cross = static_cast<double>(o.u[1]) * tau[1] - static_cast<double>(o.u[2]) * tau[0];
      CK_CLOSE_CTX(cross, 0.0, 1e-5 * (std::fabs(tau[0]) + std::fabs(tau[1])) * (std::fabs(tau[0]) + std::fabs(tau[1])) * g, ctx);
      CK_CLOSE_CTX(*std::min_element(o.T, o.T + 4), c.T_min, 2e-5, ctx);
      CK_CLOSE_CTX(*std::max_element(o.T, o.T + 4), c.T_max, 2e-5, ctx);
      check_speeds_and_cmds(c, o, ctx);
    }
  }
}
END_TEST

/* No upper limit (T_max = +inf): the test bed never desaturates; cmd saturates at cmd_max. */
START_TEST(test_unbounded_tmax)
{
  smc_mixer_config c = testbed();
  c.T_max = INFINITY;
  ck_assert_int_eq(smc_mixer_config_validate(&c), SMC_OK);
  const double tau_d[3] = {3.0, -2.0, 1.0};
  double tau[3];
  as_float(tau_d, tau);
  smc_mixer_output o = run(c, 0.0f, tau);
  CK_REQUIRE(o.flags == 0u, "flags 0x%x", o.flags);
  Eigen::Vector4d ub = ubar_of(c, tau);
  double u1 = 4.0 * (static_cast<double>(c.T_min) - ub.minCoeff());
  Eigen::Vector4d T = eq7(c).inverse() * Eigen::Vector4d(u1, tau[0], tau[1], tau[2]);
  for (int i = 0; i < 4; i++) {
    CK_CLOSE(o.T[i], T[i], 1e-6 * T.cwiseAbs().sum());
    ck_assert(std::isfinite(o.T[i]));
  }
  check_speeds_and_cmds(c, o, "T_max inf");
  ck_assert_int_eq(*std::max_element(o.cmd, o.cmd + 4), c.cmd_max); /* T > T_full */
}
END_TEST

/* Command map endpoints: T_full -> cmd_max, T = 0 -> cmd_min; Omega and thrust maps. */
START_TEST(test_command_map)
{
  for (int map = 0; map < 2; map++) {
    smc_mixer_config c = flight(1.0f);
    c.map = static_cast<smc_mixer_map>(map);
    c.T_min = 0.0f;
    c.T_max = 4.0f;
    c.T_full = 2.5f;
    c.cmd_min = 1000;
    c.cmd_max = 2000;
    ck_assert_int_eq(smc_mixer_config_validate(&c), SMC_OK);
    const double zero[3] = {0.0, 0.0, 0.0};
    /* u1 = 4 T_full: every rotor at full scale */
    smc_mixer_output o = run(c, 10.0f, zero);
    for (int i = 0; i < 4; i++) {
      CK_CLOSE(o.T[i], 2.5, 1e-6);
      ck_assert_int_eq(o.cmd[i], 2000);
    }
    /* u1 = 0: stopped rotors */
    o = run(c, 0.0f, zero);
    for (int i = 0; i < 4; i++) {
      CK_CLOSE(o.T[i], 0.0, 1e-7);
      CK_CLOSE(o.omega[i], 0.0, 1e-3);
      ck_assert_int_eq(o.cmd[i], 1000);
    }
    /* above full scale: clamped to cmd_max */
    o = run(c, 14.0f, zero);
    for (int i = 0; i < 4; i++) {
      CK_CLOSE(o.T[i], 3.5, 1e-6);
      ck_assert_int_eq(o.cmd[i], 2000);
    }
    /* a quarter of full thrust: 1250 (thrust map) or 1500 (Omega map: sqrt(1/4) = 1/2) */
    o = run(c, 2.5f, zero);
    for (int i = 0; i < 4; i++) {
      ck_assert_int_eq(o.cmd[i], map == SMC_MAP_THRUST ? 1250 : 1500);
    }
    /* in between, against the closed form */
    const float u1s[] = {0.3f, 1.1f, 3.7f, 7.77f, 9.99f};
    for (float u1 : u1s) {
      const double tq[3] = {0.01, -0.02, 0.003};
      double tau[3];
      as_float(tq, tau);
      o = run(c, u1, tau);
      char ctx[48];
      std::snprintf(ctx, sizeof ctx, "map %d u1 %g", map, static_cast<double>(u1));
      check_speeds_and_cmds(c, o, ctx);
    }
  }
  /* defaults: T_min maps to round(9600 sqrt(0.096 / 2.5)) = 1881 */
  smc_mixer_config c = testbed();
  const double zero[3] = {0.0, 0.0, 0.0};
  smc_mixer_output o = run(c, 0.0f, zero);
  for (int i = 0; i < 4; i++) {
    CK_CLOSE(o.T[i], 0.096, 1e-7);
    ck_assert_int_eq(o.cmd[i], static_cast<int32_t>(std::lround(9600.0 * std::sqrt(0.096 / 2.5))));
  }
}
END_TEST

/* Safe command: test bed T_min each; flight failsafe_u1 / 4 clamped to [T_min, T_max]. */
START_TEST(test_safe_and_bad_input)
{
  const double tq[3] = {0.1, -0.05, 0.02};
  double tau[3];
  as_float(tq, tau);
  smc_mixer_config tb = testbed();
  smc_mixer_output o = run(tb, 3.0f, tau, true);
  CK_REQUIRE(o.flags & SMC_MIX_SAFE, "flags 0x%x", o.flags);
  ck_assert(!(o.flags & SMC_MIX_BAD_INPUT));
  for (int i = 0; i < 4; i++) {
    ck_assert(o.T[i] == tb.T_min);
  }
  check_speeds_and_cmds(tb, o, "testbed safe");
  struct {
    float fs, want;
  } fl[] = {{4.0f, 1.0f}, {0.0f, 0.096f}, {100.0f, 2.5f}, {1.2f, 0.3f}};
  for (const auto &f : fl) {
    smc_mixer_config c = flight(f.fs);
    o = run(c, 3.0f, tau, true);
    CK_REQUIRE(o.flags & SMC_MIX_SAFE, "flags 0x%x", o.flags);
    for (int i = 0; i < 4; i++) {
      CK_CLOSE(o.T[i], f.want, 1e-6);
    }
    check_speeds_and_cmds(c, o, "flight safe");
  }
  /* non-finite requests: the safe command, flagged */
  const float bads[] = {NAN, INFINITY, -INFINITY};
  for (float b : bads) {
    for (int k = 0; k < 4; k++) {
      for (int mode = 0; mode < 2; mode++) {
        smc_mixer_config c = (mode == 0) ? testbed() : flight(2.0f);
        float t3[3] = {0.01f, 0.02f, 0.0f};
        float u1 = 3.0f;
        if (k < 3) {
          t3[k] = b;
        } else if (mode == 1) {
          u1 = b; /* u1_sp only matters in flight mode */
        } else {
          continue;
        }
        smc_mixer_output out;
        smc_mixer_run(&c, u1, t3, false, &out);
        CK_REQUIRE((out.flags & (SMC_MIX_SAFE | SMC_MIX_BAD_INPUT)) == (SMC_MIX_SAFE | SMC_MIX_BAD_INPUT),
                   "mode %d field %d = %g: flags 0x%x", mode, k, static_cast<double>(b), out.flags);
        double want = (mode == 0) ? static_cast<double>(c.T_min) : 0.5;
        for (int i = 0; i < 4; i++) {
          CK_CLOSE(out.T[i], want, 1e-6);
          ck_assert(std::isfinite(out.u[i]) && std::isfinite(out.omega[i]));
        }
        ck_assert(std::isfinite(out.omr) && std::isfinite(out.yaw_scale) && std::isfinite(out.rp_scale));
        check_speeds_and_cmds(c, out, "bad input");
      }
    }
  }
  /* NaN in test-bed mode's ignored u1_sp is harmless */
  smc_mixer_output out;
  float t3[3] = {0.01f, 0.02f, 0.0f};
  smc_mixer_run(&tb, NAN, t3, false, &out);
  for (int i = 0; i < 4; i++) {
    ck_assert(std::isfinite(out.T[i]) && out.T[i] >= tb.T_min);
  }
}
END_TEST

/* Seeded random requests: T in range always; exact inversion when nothing saturates. */
START_TEST(test_random_requests)
{
  uint64_t s = 0x4D1Eu;
  auto rnd = [&s](double lo, double hi) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(s >> 11) / 9007199254740992.0;
  };
  for (int n = 0; n < 20000; n++) {
    smc_mixer_config c = (n % 2) ? testbed() : flight(1.0f);
    double mag = (n % 7 == 0) ? 2.0 : 0.2;
    const double tq[3] = {rnd(-mag, mag), rnd(-mag, mag), rnd(-mag, mag) * 0.3};
    double tau[3];
    as_float(tq, tau);
    float u1 = static_cast<float>(rnd(-1.0, 12.0));
    smc_mixer_output o = run(c, u1, tau);
    char ctx[64];
    std::snprintf(ctx, sizeof ctx, "random %d", n);
    for (int i = 0; i < 4; i++) {
      CK_REQUIRE(o.T[i] >= c.T_min && o.T[i] <= c.T_max, "[%s] T[%d] = %g", ctx, i,
                 static_cast<double>(o.T[i]));
    }
    check_speeds_and_cmds(c, o, ctx);
    if (o.flags == 0u) {
      double u1_want = (c.mode == SMC_MIXER_TESTBED)
                         ? 4.0 * (static_cast<double>(c.T_min) - ubar_of(c, tau).minCoeff())
                         : static_cast<double>(u1);
      Eigen::Vector4d T = eq7(c).inverse() * Eigen::Vector4d(u1_want, tau[0], tau[1], tau[2]);
      for (int i = 0; i < 4; i++) {
        CK_CLOSE_CTX(o.T[i], T[i], 1e-6 * T.cwiseAbs().sum(), ctx);
      }
    }
    /* reductions are monotone in priority: RP only with yaw already gone */
    if ((o.flags & SMC_MIX_RP_REDUCED) && tau[2] != 0.0) {
      CK_REQUIRE(o.yaw_scale == 0.0f, "[%s] roll/pitch reduced before yaw", ctx);
    }
    CK_REQUIRE(o.yaw_scale >= 0.0f && o.yaw_scale <= 1.0f && o.rp_scale >= 0.0f && o.rp_scale <= 1.0f,
               "[%s] scales %g %g", ctx, static_cast<double>(o.yaw_scale), static_cast<double>(o.rp_scale));
  }
}
END_TEST

int main()
{
  Suite *s = suite_create("smc_mixer");
  TCase *tc = tcase_create("mixer");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_defaults_and_validation);
  tcase_add_test(tc, test_ubar_eq36_37);
  tcase_add_test(tc, test_testbed_min_thrust);
  tcase_add_test(tc, test_flight_collective);
  tcase_add_test(tc, test_stage1_collective);
  tcase_add_test(tc, test_stage2_yaw);
  tcase_add_test(tc, test_stage3_roll_pitch);
  tcase_add_test(tc, test_unbounded_tmax);
  tcase_add_test(tc, test_command_map);
  tcase_add_test(tc, test_safe_and_bad_input);
  tcase_add_test(tc, test_random_requests);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
