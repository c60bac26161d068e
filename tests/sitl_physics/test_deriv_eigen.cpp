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
 * @file tests/sitl_physics/test_deriv_eigen.cpp
 * @brief The plant's derivative against an independent Eigen computation at
 *        random states: FULL omegadot = Jp^-1 (tau + tau_g + tau_d - w x Jp w - w x h),
 *        Euler rates by solving omega = M(x) xdot, torques by the allocation
 *        matrix of Eq. 7, rotor lag; PAPER = Eq. 8 written as a vector.
 */

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "sitl_plant.h"
#include "test_main.h"

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::Vector4d;

/** |got - want| <= tol (1 + |want|): a relative tolerance that stays absolute near 0. */
static void check_close(const char *what, int trial, double got, double want, double tol)
{
  CK_REQUIRE(std::fabs(got - want) <= tol * (1.0 + std::fabs(want)),
             "state %d, %s: got %.17g want %.17g", trial, what, got, want);
}

START_TEST(test_deriv_matches_eigen)
{
  std::mt19937_64 gen(12345);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int trial = 0; trial < 2000; trial++) {
    sitl_plant_config p;
    sitl_plant_config_default(&p);
    p.model = (trial % 2) ? SITL_PLANT_FULL : SITL_PLANT_PAPER;
    /* random but physical parameters, so no term hides behind a zero */
    p.Jxx = 1.8e-3 * (1.0 + 0.5 * U(gen));
    p.Jyy = 2.2e-3 * (1.0 + 0.5 * U(gen));
    p.Jzz = 4.7e-3 * (1.0 + 0.5 * U(gen));
    p.Jr = 1.85e-5 * (1.0 + 0.5 * U(gen));
    p.c = 0.03 * U(gen);
    p.motor_tau = (trial % 3 == 0) ? 0.0 : 0.03 * (1.0 + 0.5 * U(gen));
    p.T_max = 2.5;
    sitl_plant pl;
    char err[128];
    CK_REQUIRE(sitl_plant_init(&pl, &p, err, sizeof err) == 0, "state %d: init failed: %s", trial, err);
    for (int i = 0; i < 4; i++) {
      sitl_plant_set_efficiency(&pl, i, 0.6 + 0.4 * std::fabs(U(gen)));
    }
    sitl_plant_state x;
    for (int i = 0; i < 3; i++) {
      x.eul[i] = 1.2 * U(gen);
      x.rate[i] = 5.0 * U(gen);
    }
    for (int i = 0; i < 4; i++) {
      x.Omega[i] = 300.0 + 400.0 * std::fabs(U(gen));
    }
    sitl_plant_input in;
    sitl_plant_input_init(&in);
    for (int i = 0; i < 4; i++) {
      in.T_cmd[i] = 3.0 * U(gen) + 1.0; /* some negative, some above T_max */
    }
    for (int i = 0; i < 3; i++) {
      in.tau_d[i] = 0.05 * U(gen);
    }
    sitl_plant_state dx;
    sitl_plant_deriv(&pl, 0.0, &x, &in, &dx);

    /* ---- independent reference ---- */
    const double m = p.m, c = p.c, g = p.g;
    const Matrix3d Jp = Vector3d(p.Jxx + m * c * c, p.Jyy + m * c * c, p.Jzz).asDiagonal();
    Vector4d Om(x.Omega[0], x.Omega[1], x.Omega[2], x.Omega[3]);
    Vector4d eff(pl.eff[0], pl.eff[1], pl.eff[2], pl.eff[3]);
    Vector4d T = (eff.array() * p.kT * Om.array().square()).matrix();
    const double a = std::sqrt(2.0) / 2.0 * p.L, k = p.kM / p.kT;
    Eigen::Matrix<double, 3, 4> B;
    B << a, -a, -a, a,
         -a, -a, a, a,
         k, -k, k, -k;
    const Vector3d tau = B * T;
    const double Omr = Om(0) - Om(1) + Om(2) - Om(3);
    const Vector3d td(in.tau_d[0], in.tau_d[1], in.tau_d[2]);
    const double ph = x.eul[0], th = x.eul[1];
    Vector3d want_rate, want_eul;
    if (p.model == SITL_PLANT_FULL) {
      const Vector3d w(x.rate[0], x.rate[1], x.rate[2]);
      const Vector3d h(0.0, 0.0, -p.Jr * Omr);
      const Vector3d tg(-m * g * c * std::sin(ph) * std::cos(th), -m * g * c * std::sin(th), 0.0);
      want_rate = Jp.inverse() * (tau + tg + td - w.cross(Jp * w) - w.cross(h));
      Matrix3d M;
      M << 1.0, 0.0, -std::sin(th),
           0.0, std::cos(ph), std::sin(ph) * std::cos(th),
           0.0, -std::sin(ph), std::cos(ph) * std::cos(th);
      want_eul = M.fullPivLu().solve(w);
    } else {
      const Vector3d xd(x.rate[0], x.rate[1], x.rate[2]);
      const double Jx = Jp(0, 0), Jy = Jp(1, 1), Jz = Jp(2, 2);
      /* Eq. 8 as Jp xddot = tau + tau_d - m g c [sin phi, sin theta, 0] + coupling */
      const Vector3d coupling((Jy - Jz) * xd(1) * xd(2) + p.Jr * Omr * xd(1),
                              (Jz - Jx) * xd(0) * xd(2) - p.Jr * Omr * xd(0),
                              (p.Jxx - p.Jyy) * xd(0) * xd(1));
      const Vector3d grav(m * g * c * std::sin(ph), m * g * c * std::sin(th), 0.0);
      want_rate = Jp.inverse() * (coupling + tau + td - grav);
      want_eul = xd;
    }
    for (int i = 0; i < 3; i++) {
      check_close("eul", trial, dx.eul[i], want_eul(i), 1e-12);
      check_close("rate", trial, dx.rate[i], want_rate(i), 1e-11);
    }
    for (int i = 0; i < 4; i++) {
      const double Tc = std::min(std::max(in.T_cmd[i], 0.0), p.T_max);
      const double want = (p.motor_tau > 0.0) ? (std::sqrt(Tc / p.kT) - x.Omega[i]) / p.motor_tau : 0.0;
      check_close("Omega", trial, dx.Omega[i], want, 1e-12);
    }
  }
}
END_TEST

int main()
{
  Suite *s = suite_create("sitl_physics_deriv");
  TCase *tc = tcase_create("deriv");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_deriv_matches_eigen);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
