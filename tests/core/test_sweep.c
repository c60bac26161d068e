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
 * @file tests/core/test_sweep.c
 * @brief Seeded random sweep of smc_step + smc_mixer_run (CONTROL_SPEC
 *        section 6, "bad input, never bad output").
 *
 * Usage: test_core_sweep [N [seed]] (default 100000 ticks, seed 1).
 * Inputs mix valid values (uniform over the accepted ranges, and over the
 * everyday ranges) with NaN, +-Inf, +-FLT_MAX, huge, denormal, signed zero,
 * values exactly at and one float beyond every sanity bound. Gains (random
 * valid sets, and invalid ones that must be refused), law and switching
 * function change during the run. Every tick asserts:
 *  - every output field finite, |u_i| <= u_max_i;
 *  - BAD_STATE / BAD_SETPOINT exactly when an independent predicate (the
 *    stated validation rules) says so; the counter; HOLD for hold_ticks
 *    ticks with the last valid torques, then SAFE with zero torque;
 *  - three mixer configurations (test bed, flight, thrust map with
 *    T_max = +inf): every T in [T_min, T_max], omega and u finite,
 *    cmd in [cmd_min, cmd_max], SAFE/BAD_INPUT flags when due.
 */

#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "smc_controller.h"
#include "smc_defaults.h"
#include "smc_mixer.h"
#include "smc_ref.h"
#include "test_main.h"

static long g_n_ticks = 100000;
static uint64_t g_seed = 1;

static float rnd_special(uint64_t *s, float limit)
{
  switch (ref_rand_u64(s) % 16u) {
    case 0: return NAN;
    case 1: return -NAN;
    case 2: return INFINITY;
    case 3: return -INFINITY;
    case 4: return FLT_MAX;
    case 5: return -FLT_MAX;
    case 6: return 1e30f;
    case 7: return -1e30f;
    case 8: return 1e-40f;
    case 9: return -1.4e-45f; /* smallest denormal */
    case 10: return -0.0f;
    case 11: return limit;                            /* at the bound: valid */
    case 12: return -limit;
    case 13: return nextafterf(limit, INFINITY);      /* one float beyond: bad */
    case 14: return -nextafterf(limit, INFINITY);
    default: return 0.999f * limit;
  }
}

static float rnd_valid(uint64_t *s, float limit, float everyday)
{
  float lim = (ref_rand_u64(s) & 1u) ? limit : everyday;
  return (float)ref_rand_range(s, -(double)lim, (double)lim);
}

static bool bad(float x, float limit)
{
  return !isfinite(x) || fabsf(x) > limit;
}

/* A random valid gain set (spec 6 rules). */
static void rnd_gains(uint64_t *s, struct smc_gains *g)
{
  for (int i = 0; i < SMC_AXES; i++) {
    int32_t alpha = 3 + 2 * (int32_t)(ref_rand_u64(s) % 20u); /* 3..41, odd */
    int32_t kmax = (alpha - 1) / 2;                            /* beta = alpha + 2k < 2 alpha */
    int32_t k = 1 + (int32_t)(ref_rand_u64(s) % (uint64_t)kmax);
    g->axis[i].alpha = alpha;
    g->axis[i].beta = alpha + 2 * k;
    g->axis[i].xi = (float)exp(ref_rand_range(s, log(0.05), log(5.0)));
    g->axis[i].mu = (float)exp(ref_rand_range(s, log(0.1), log(50.0)));
    g->axis[i].lambda = (float)exp(ref_rand_range(s, log(0.1), log(50.0)));
    g->axis[i].dob_L = (float)exp(ref_rand_range(s, log(0.5), log(999.0))); /* L dt < 2 at 500 Hz */
    g->axis[i].dob_tau = (ref_rand_u64(s) % 4u == 0u) ? 0.0f : (float)ref_rand_range(s, 0.0, 0.5);
    g->axis[i].dob_max = (float)exp(ref_rand_range(s, log(0.1), log(1e4)));
  }
  g->phi_bl = (float)exp(ref_rand_range(s, log(0.01), log(10.0)));
  g->tau_f = (float)exp(ref_rand_range(s, log(0.05), log(5.0)));
  g->f_min = (float)ref_rand_range(s, 0.01, 1.0);
  g->f_max = (float)ref_rand_range(s, 1.0, 100.0);
  /* The incremental laws' filter (spec 4.7) at its core defaults: set, not left as
   * stack garbage (ASan's differs from the host's), without drawing from s. */
  g->incr_wn = smc_params[SMC_PARAM_incr_wn].def;
  g->incr_zeta = smc_params[SMC_PARAM_incr_zeta].def;
  g->incr_act_tau = smc_params[SMC_PARAM_incr_act_tau].def;
}

/* Break one rule of a valid set. */
static void break_gains(uint64_t *s, struct smc_gains *g)
{
  int ax = (int)(ref_rand_u64(s) % 3u);
  switch (ref_rand_u64(s) % 12u) {
    case 0: g->axis[ax].alpha = 2 * (int32_t)(ref_rand_u64(s) % 10u); break;
    case 1: g->axis[ax].beta = g->axis[ax].alpha; break;
    case 2: g->axis[ax].beta = 2 * g->axis[ax].alpha + 1; break;
    case 3: g->axis[ax].xi = -g->axis[ax].xi; break;
    case 4: g->axis[ax].mu = NAN; break;
    case 5: g->axis[ax].lambda = 0.0f; break;
    case 6: g->phi_bl = -INFINITY; break;
    case 7: g->f_min = 1.5f; break;
    case 8: g->axis[ax].dob_L = (ref_rand_u64(s) % 2u == 0u) ? 0.0f : 1000.0f; break; /* L dt = 2 */
    case 9: g->axis[ax].dob_tau = -0.01f; break;
    case 10: g->axis[ax].dob_max = INFINITY; break;
    default: g->f_max = 0.5f; break;
  }
}

/* Sanity bound of each of the 16 input fields (att, rates, sp, sp_dot, sp_ddot, omr). */
static void limits_array(const struct smc_limits *L, float lim[16])
{
  const float v[16] = {L->angle_max,   L->theta_state_max, L->heading_max,  L->rate_max,
                       L->rate_max,    L->rate_max,        L->sp_angle_max, L->sp_angle_max,
                       L->heading_max, L->rate_max,        L->rate_max,     L->rate_max,
                       L->accel_max,   L->accel_max,       L->accel_max,    L->omr_max};
  memcpy(lim, v, sizeof v);
}

static float rnd_log(uint64_t *s, double lo, double hi)
{
  return (float)exp(ref_rand_range(s, log(lo), log(hi)));
}

/* Random valid limits: command ranges around 0, sanity bounds anywhere sensible. */
static void rnd_limits(uint64_t *s, struct smc_limits *l)
{
  l->phi_min = -(float)ref_rand_range(s, 0.05, 1.5);
  l->phi_max = (float)ref_rand_range(s, 0.05, 1.5);
  l->theta_min = -(float)ref_rand_range(s, 0.05, 1.5);
  l->theta_max = (float)ref_rand_range(s, 0.05, 1.5);
  l->angle_max = (float)ref_rand_range(s, 0.5, 3.14159);
  l->theta_state_max = (float)ref_rand_range(s, 0.3, 1.56);
  l->heading_max = rnd_log(s, 4.0, 2000.0);
  l->sp_angle_max = (float)ref_rand_range(s, 0.5, 7.0);
  l->rate_max = rnd_log(s, 2.0, 100.0);
  l->accel_max = rnd_log(s, 50.0, 1e5);
  l->omr_max = rnd_log(s, 100.0, 3e4);
}

/* Random valid mixer configuration (flight or test bed, either map). */
static void rnd_mixer(uint64_t *s, struct smc_mixer_config *c)
{
  c->mode = (ref_rand_u64(s) & 1u) ? SMC_MIXER_FLIGHT : SMC_MIXER_TESTBED;
  c->map = (ref_rand_u64(s) & 1u) ? SMC_MAP_THRUST : SMC_MAP_OMEGA;
  c->L = (float)ref_rand_range(s, 0.05, 0.5);
  c->kT = rnd_log(s, 1e-6, 1e-5);
  c->kM = rnd_log(s, 5e-8, 5e-7);
  c->T_min = (float)ref_rand_range(s, 0.0, 0.5);
  c->T_max = (ref_rand_u64(s) % 4u == 0) ? INFINITY : c->T_min + (float)ref_rand_range(s, 0.1, 5.0);
  c->T_full = c->T_min + (float)ref_rand_range(s, 0.1, 5.0);
  c->failsafe_u1 = (float)ref_rand_range(s, 0.0, 10.0);
  c->cmd_min = (int32_t)(ref_rand_u64(s) % 1001u);
  c->cmd_max = c->cmd_min + 100 + (int32_t)(ref_rand_u64(s) % 10000u);
}

struct sweep_stats {
  long ticks, bad_ticks, hold, safe, clamped, torque_limit, numeric, armed, gain_sets, refused,
    law_changes, limit_sets, inits, mixer_configs, mix_desat, mix_safe;
};

static void check_mixer(const struct smc_mixer_config *mixc, float u1_sp, const float tau[3],
                        bool safe, long tick, const char *name, struct sweep_stats *st)
{
  struct smc_mixer_output mo;
  memset(&mo, 0xFF, sizeof mo);
  smc_mixer_run(mixc, u1_sp, tau, safe, &mo);
  bool bad_req = !isfinite(tau[0]) || !isfinite(tau[1]) || !isfinite(tau[2]) ||
                 (mixc->mode == SMC_MIXER_FLIGHT && !isfinite(u1_sp));
  for (int i = 0; i < SMC_ROTORS; i++) {
    CK_REQUIRE(isfinite(mo.T[i]) && mo.T[i] >= mixc->T_min && mo.T[i] <= mixc->T_max,
               "tick %ld %s: T[%d] = %g outside [%g, %g] (tau %g %g %g, u1 %g)", tick, name, i,
               (double)mo.T[i], (double)mixc->T_min, (double)mixc->T_max, (double)tau[0],
               (double)tau[1], (double)tau[2], (double)u1_sp);
    CK_REQUIRE(isfinite(mo.omega[i]) && mo.omega[i] >= 0.0f, "tick %ld %s: omega[%d] = %g", tick,
               name, i, (double)mo.omega[i]);
    CK_REQUIRE(mo.cmd[i] >= mixc->cmd_min && mo.cmd[i] <= mixc->cmd_max,
               "tick %ld %s: cmd[%d] = %d outside [%d, %d]", tick, name, i, mo.cmd[i], mixc->cmd_min,
               mixc->cmd_max);
    CK_REQUIRE(isfinite(mo.u[i]), "tick %ld %s: u[%d] not finite", tick, name, i);
  }
  CK_REQUIRE(isfinite(mo.omr) && isfinite(mo.yaw_scale) && isfinite(mo.rp_scale),
             "tick %ld %s: omr/scales not finite", tick, name);
  if (safe || bad_req || (mo.flags & SMC_MIX_BAD_INPUT)) {
    CK_REQUIRE(mo.flags & SMC_MIX_SAFE, "tick %ld %s: SAFE flag missing (0x%x)", tick, name,
               mo.flags);
    st->mix_safe++;
  }
  /* a request far beyond anything physical (> 1e3 N or N m) may be refused as
   * bad input by a sanity bound, or desaturated: only the invariants apply */
  bool absurd = fabsf(tau[0]) > 1e3f || fabsf(tau[1]) > 1e3f || fabsf(tau[2]) > 1e3f ||
                (mixc->mode == SMC_MIXER_FLIGHT && fabsf(u1_sp) > 1e3f);
  if (bad_req) {
    CK_REQUIRE(mo.flags & SMC_MIX_BAD_INPUT, "tick %ld %s: BAD_INPUT flag missing", tick, name);
  } else if (!absurd) {
    CK_REQUIRE(!(mo.flags & SMC_MIX_BAD_INPUT),
               "tick %ld %s: BAD_INPUT on a finite request (u1 %g, tau %g %g %g, safe %d)", tick,
               name, (double)u1_sp, (double)tau[0], (double)tau[1], (double)tau[2], safe);
  }
  if (mo.flags & (SMC_MIX_YAW_REDUCED | SMC_MIX_RP_REDUCED)) {
    st->mix_desat++;
  }
}

START_TEST(test_sweep)
{
  uint64_t s = g_seed;
  struct smc_config cfg;
  smc_config_default(&cfg);
  struct smc_ctrl ctrl;
  ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
  struct smc_mixer_config mix[3];
  smc_mixer_config_default(&mix[0]);
  mix[1] = mix[0];
  mix[1].mode = SMC_MIXER_FLIGHT;
  mix[1].failsafe_u1 = 1.0f;
  mix[2] = mix[0];
  mix[2].mode = SMC_MIXER_FLIGHT;
  mix[2].map = SMC_MAP_THRUST;
  mix[2].T_max = INFINITY;
  mix[2].T_full = 3.0f;
  mix[2].cmd_min = 1000;
  mix[2].cmd_max = 2000;
  mix[2].failsafe_u1 = 100.0f; /* clamped per rotor to [T_min, T_max] */
  for (int i = 0; i < 3; i++) {
    ck_assert_int_eq(smc_mixer_config_validate(&mix[i]), SMC_OK);
  }
  float lim[16];
  limits_array(&ctrl.cfg.limits, lim);
  const float everyday[16] = {1.0f, 1.0f, 3.2f, 3.0f, 3.0f, 3.0f, 1.0f, 1.0f,
                              3.2f, 2.0f, 2.0f, 2.0f, 20.0f, 20.0f, 20.0f, 1500.0f};
  struct sweep_stats st;
  memset(&st, 0, sizeof st);
  uint32_t expect_count = 0, bad_run = 0;
  bool have_valid = false;
  struct smc_output last_valid;
  memset(&last_valid, 0, sizeof last_valid);
  float omr_fb = 0.0f;
  int regime = 0;
  long regime_left = 0;
  float smooth[16];
  for (int k = 0; k < 16; k++) {
    smooth[k] = 0.1f * everyday[k];
  }
  for (long t = 0; t < g_n_ticks; t++) {
    /* occasional configuration changes */
    uint64_t r = ref_rand_u64(&s) % 3000u;
    if (r == 0) {
      struct smc_gains g;
      rnd_gains(&s, &g);
      ck_assert_int_eq(smc_gains_validate(&g), SMC_OK);
      ck_assert_int_eq(smc_set_gains(&ctrl, &g), SMC_OK);
      st.gain_sets++;
    } else if (r == 1) {
      struct smc_gains g = ctrl.cfg.gains, old = ctrl.cfg.gains;
      break_gains(&s, &g);
      CK_REQUIRE(smc_set_gains(&ctrl, &g) != SMC_OK, "tick %ld: invalid gains accepted", t);
      CK_REQUIRE(memcmp(&ctrl.cfg.gains, &old, sizeof old) == 0, "tick %ld: refused gains kept",
                 t);
      st.refused++;
    } else if (r == 2) {
      enum smc_law law = (enum smc_law)(ref_rand_u64(&s) % SMC_LAW_COUNT);
      enum smc_switch sw = (enum smc_switch)(ref_rand_u64(&s) % SMC_SWITCH_COUNT);
      ck_assert_int_eq(smc_set_law(&ctrl, law, sw), SMC_OK);
      st.law_changes++;
    } else if (r == 3) {
      struct smc_gains g;
      smc_gains_default(&g);
      ck_assert_int_eq(smc_set_gains(&ctrl, &g), SMC_OK);
    } else if (r == 4) {
      struct smc_limits l;
      rnd_limits(&s, &l);
      ck_assert_int_eq(smc_set_limits(&ctrl, &l), SMC_OK);
      st.limit_sets++;
    } else if (r == 5 && (ref_rand_u64(&s) % 4u) == 0) {
      /* a fresh controller: random hold, torque limits, threshold; counters restart */
      struct smc_config c2;
      smc_config_default(&c2);
      c2.hold_ticks = (uint32_t)(ref_rand_u64(&s) % 21u);
      for (int i = 0; i < 3; i++) {
        c2.u_max[i] = rnd_log(&s, 0.01, 2.0);
      }
      c2.arm_threshold = rnd_log(&s, 1e-3, 0.2);
      c2.law = (enum smc_law)(ref_rand_u64(&s) % SMC_LAW_COUNT);
      ck_assert_int_eq(smc_init(&ctrl, &c2), SMC_OK);
      expect_count = 0;
      bad_run = 0;
      have_valid = false;
      st.inits++;
    } else if (r == 6) {
      int k = 1 + (int)(ref_rand_u64(&s) % 2u);
      do {
        rnd_mixer(&s, &mix[k]);
      } while (smc_mixer_config_validate(&mix[k]) != SMC_OK);
      st.mixer_configs++;
    }
    limits_array(&ctrl.cfg.limits, lim);
    /* the input: regimes of random length (iid random, smooth flight, bad burst) */
    if (regime_left == 0) {
      regime = (int)(ref_rand_u64(&s) % 3u);
      regime_left = 1 + (long)(ref_rand_u64(&s) % ((regime == 2) ? 30u : 400u));
    }
    regime_left--;
    float v[16];
    int one = (int)(ref_rand_u64(&s) % 16u);
    if (regime == 0) { /* iid: half all valid, the rest with specials */
      uint64_t mode = ref_rand_u64(&s) % 10u;
      for (int k = 0; k < 16; k++) {
        bool special = (mode >= 5 && mode < 8) ? (k == one) : (mode >= 8 && ref_rand01(&s) < 0.15);
        v[k] = special ? rnd_special(&s, lim[k]) : rnd_valid(&s, lim[k], everyday[k]);
      }
    } else if (regime == 1) { /* smooth: constant setpoint, small state drift, Omr fed back */
      for (int k = 0; k < 16; k++) {
        v[k] = smooth[k];
        if (k < 6) {
          v[k] += (float)ref_rand_range(&s, -1e-3, 1e-3) * everyday[k];
          if (!bad(v[k], lim[k])) {
            smooth[k] = v[k];
          }
        }
      }
      v[15] = omr_fb; /* the loop as flown: Omr from the last mixer output */
    } else { /* bad burst: one field certainly bad each tick */
      for (int k = 0; k < 16; k++) {
        v[k] = smooth[k];
      }
      switch (ref_rand_u64(&s) % 4u) {
        case 0: v[one] = NAN; break;
        case 1: v[one] = -INFINITY; break;
        case 2: v[one] = nextafterf(lim[one], INFINITY); break;
        default: v[one] = -1e30f; break;
      }
    }
    if (regime == 0 && ref_rand_u64(&s) % 200u == 0) { /* a new smooth operating point */
      for (int k = 0; k < 16; k++) {
        smooth[k] = rnd_valid(&s, everyday[k], everyday[k]);
      }
    }
    struct smc_input in;
    memcpy(in.att, &v[0], 3 * sizeof(float));
    memcpy(in.rates, &v[3], 3 * sizeof(float));
    memcpy(in.sp, &v[6], 3 * sizeof(float));
    memcpy(in.sp_dot, &v[9], 3 * sizeof(float));
    memcpy(in.sp_ddot, &v[12], 3 * sizeof(float));
    in.omr = v[15];
    bool state_bad = false, sp_bad = false;
    for (int k = 0; k < 16; k++) {
      bool b = bad(v[k], lim[k]);
      if (k < 6 || k == 15) {
        state_bad |= b;
      } else {
        sp_bad |= b;
      }
    }
    struct smc_output out;
    memset(&out, 0xFF, sizeof out);
    smc_step(&ctrl, &in, &out);
    /* never bad output */
    for (int i = 0; i < 3; i++) {
      CK_REQUIRE(isfinite(out.u[i]) && isfinite(out.sigma[i]) && isfinite(out.f[i]) &&
                   isfinite(out.fdot[i]) && isfinite(out.e[i]) && isfinite(out.edot[i]) &&
                   isfinite(out.sp[i]),
                 "tick %ld: non-finite output on axis %d", t, i);
      CK_REQUIRE(fabsf(out.u[i]) <= ctrl.cfg.u_max[i], "tick %ld: |u[%d]| = %g > u_max", t, i,
                 (double)out.u[i]);
    }
    /* validation exactly per the rules */
    CK_REQUIRE(((out.status & SMC_STATUS_BAD_STATE) != 0) == state_bad,
               "tick %ld: BAD_STATE %d, predicate %d", t, (out.status & SMC_STATUS_BAD_STATE) != 0,
               state_bad);
    CK_REQUIRE(((out.status & SMC_STATUS_BAD_SETPOINT) != 0) == sp_bad,
               "tick %ld: BAD_SETPOINT %d, predicate %d", t,
               (out.status & SMC_STATUS_BAD_SETPOINT) != 0, sp_bad);
    bool numeric = (out.status & SMC_STATUS_NUMERIC) != 0;
    bool tick_bad = state_bad || sp_bad || numeric;
    if (numeric) {
      st.numeric++;
    }
    if (tick_bad) {
      expect_count++;
      bad_run++;
      st.bad_ticks++;
      if (have_valid && bad_run <= ctrl.cfg.hold_ticks) {
        CK_REQUIRE((out.status & SMC_STATUS_HOLD) && !(out.status & SMC_STATUS_SAFE),
                   "tick %ld: bad run %u should HOLD (0x%x)", t, bad_run, out.status);
        for (int i = 0; i < 3; i++) {
          CK_REQUIRE(out.u[i] == last_valid.u[i], "tick %ld: held u[%d] %g != %g", t, i,
                     (double)out.u[i], (double)last_valid.u[i]);
        }
        st.hold++;
      } else {
        CK_REQUIRE((out.status & SMC_STATUS_SAFE) && !(out.status & SMC_STATUS_HOLD),
                   "tick %ld: bad run %u should be SAFE (0x%x)", t, bad_run, out.status);
        for (int i = 0; i < 3; i++) {
          CK_REQUIRE(out.u[i] == 0.0f, "tick %ld: SAFE u[%d] = %g", t, i, (double)out.u[i]);
        }
        st.safe++;
      }
    } else {
      CK_REQUIRE(!(out.status & (SMC_STATUS_HOLD | SMC_STATUS_SAFE)),
                 "tick %ld: valid tick with HOLD/SAFE (0x%x)", t, out.status);
      if (bad_run > 0) {
        CK_REQUIRE((out.status & (SMC_STATUS_ARMED(0) | SMC_STATUS_ARMED(1) |
                                  SMC_STATUS_ARMED(2))) ==
                     (SMC_STATUS_ARMED(0) | SMC_STATUS_ARMED(1) | SMC_STATUS_ARMED(2)),
                   "tick %ld: recovery did not re-arm every axis", t);
      }
      bad_run = 0;
      have_valid = true;
      last_valid = out;
      if (out.status & SMC_STATUS_ARMED(0)) {
        st.armed++;
      }
    }
    CK_REQUIRE(out.bad_input_count == expect_count, "tick %ld: count %u, expected %u", t,
               out.bad_input_count, expect_count);
    if (out.status & (SMC_STATUS_CLAMPED(0) | SMC_STATUS_CLAMPED(1))) {
      st.clamped++;
    }
    if (out.status & SMC_STATUS_TORQUE_LIMIT) {
      st.torque_limit++;
    }
    /* the mixers, fed as flown; sometimes with a hostile request */
    bool safe = (out.status & SMC_STATUS_SAFE) != 0;
    float tau[3] = {out.u[0], out.u[1], out.u[2]};
    float u1 = (float)ref_rand_range(&s, 0.0, 12.0);
    if (ref_rand_u64(&s) % 50u == 0) {
      u1 = rnd_special(&s, 10.0f);
    }
    if (ref_rand_u64(&s) % 100u == 0) {
      tau[ref_rand_u64(&s) % 3u] = rnd_special(&s, 1.0f);
    }
    check_mixer(&mix[0], u1, tau, safe, t, "testbed", &st);
    check_mixer(&mix[1], u1, tau, safe, t, "flight", &st);
    check_mixer(&mix[2], u1, tau, safe, t, "thrust map", &st);
    struct smc_mixer_output mo;
    smc_mixer_run(&mix[0], u1, tau, safe, &mo);
    omr_fb = mo.omr;
    st.ticks++;
  }
  printf("sweep seed %llu: %ld ticks, %ld bad (%ld held, %ld safe, %ld numeric), %ld clamped, "
         "%ld torque-limited, %ld roll arms, %ld gain sets, %ld refused, %ld law changes, "
         "%ld limit sets, %ld re-inits, %ld mixer configs, %ld mixer desaturations, "
         "%ld mixer safe\n",
         (unsigned long long)g_seed, st.ticks, st.bad_ticks, st.hold, st.safe, st.numeric,
         st.clamped, st.torque_limit, st.armed, st.gain_sets, st.refused, st.law_changes,
         st.limit_sets, st.inits, st.mixer_configs, st.mix_desat, st.mix_safe);
}
END_TEST

int main(int argc, char **argv)
{
  if (argc > 1) {
    g_n_ticks = strtol(argv[1], NULL, 10);
  }
  if (argc > 2) {
    g_seed = strtoull(argv[2], NULL, 10);
  }
  Suite *s = suite_create("smc_sweep");
  TCase *tc = tcase_create("sweep");
  tcase_set_timeout(tc, 1200);
  tcase_add_test(tc, test_sweep);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
