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
 * @file tests/core/test_bad_input.c
 * @brief CONTROL_SPEC section 6, "bad input, never bad output": NaN, +-Inf,
 *        huge and just-out-of-range values in every field of smc_input, one
 *        at a time; hold of the last valid output for hold_ticks ticks, then
 *        a zero-torque SAFE command; the bad-input counter; recovery re-arms
 *        every axis; values just inside the limits and denormals are valid.
 */

#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "smc_controller.h"
#include "smc_ref.h"
#include "test_main.h"

#define ARMED_ALL (SMC_STATUS_ARMED(0) | SMC_STATUS_ARMED(1) | SMC_STATUS_ARMED(2))
#define BAD_BITS (SMC_STATUS_BAD_STATE | SMC_STATUS_BAD_SETPOINT)

/* The 16 float fields of struct smc_input, their category and sanity bound. */
enum field_kind { K_STATE, K_SETPOINT };
struct field {
  const char *name;
  size_t off;
  enum field_kind kind;
  float limit; /* |x| > limit is bad (default limits) */
};

#define FIELD(member, idx, kind, lim) \
  {#member "[" #idx "]", offsetof(struct smc_input, member) + (idx) * sizeof(float), kind, lim}

static struct field k_fields[16];

static void init_fields(void)
{
  struct smc_limits l;
  smc_limits_default(&l);
  struct field f[16] = {
    FIELD(att, 0, K_STATE, l.angle_max),
    FIELD(att, 1, K_STATE, l.theta_state_max),
    FIELD(att, 2, K_STATE, l.heading_max),
    FIELD(rates, 0, K_STATE, l.rate_max),
    FIELD(rates, 1, K_STATE, l.rate_max),
    FIELD(rates, 2, K_STATE, l.rate_max),
    FIELD(sp, 0, K_SETPOINT, l.sp_angle_max),
    FIELD(sp, 1, K_SETPOINT, l.sp_angle_max),
    FIELD(sp, 2, K_SETPOINT, l.heading_max),
    FIELD(sp_dot, 0, K_SETPOINT, l.rate_max),
    FIELD(sp_dot, 1, K_SETPOINT, l.rate_max),
    FIELD(sp_dot, 2, K_SETPOINT, l.rate_max),
    FIELD(sp_ddot, 0, K_SETPOINT, l.accel_max),
    FIELD(sp_ddot, 1, K_SETPOINT, l.accel_max),
    FIELD(sp_ddot, 2, K_SETPOINT, l.accel_max),
    {"omr", offsetof(struct smc_input, omr), K_STATE, l.omr_max},
  };
  memcpy(k_fields, f, sizeof f);
}

static void set_field(struct smc_input *in, const struct field *f, float v)
{
  memcpy((char *)in + f->off, &v, sizeof v);
}

static void nominal_input(struct smc_input *in)
{
  memset(in, 0, sizeof *in);
  in->att[0] = 0.05f;
  in->att[1] = -0.03f;
  in->att[2] = 0.2f;
  in->rates[0] = 0.3f;
  in->rates[1] = -0.2f;
  in->rates[2] = 0.1f;
  in->sp[0] = 0.1745f;
  in->sp[1] = 0.05f;
  in->sp[2] = -0.1f;
  in->sp_dot[0] = 0.1f;
  in->sp_ddot[1] = 0.2f;
  in->omr = 150.0f;
}

static void check_finite(const struct smc_output *o, const char *ctx)
{
  for (int i = 0; i < 3; i++) {
    CK_REQUIRE(isfinite(o->u[i]) && isfinite(o->sigma[i]) && isfinite(o->f[i]) &&
                    isfinite(o->fdot[i]) && isfinite(o->e[i]) && isfinite(o->edot[i]) &&
                    isfinite(o->sp[i]),
                  "[%s] non-finite output, axis %d", ctx, i);
  }
}

static void check_held(const struct smc_output *o, const struct smc_output *last, const char *ctx)
{
  for (int i = 0; i < 3; i++) {
    CK_REQUIRE(o->u[i] == last->u[i], "[%s] held u[%d] %g != last valid %g", ctx, i,
                  (double)o->u[i], (double)last->u[i]);
    CK_REQUIRE(o->sigma[i] == last->sigma[i] && o->f[i] == last->f[i] &&
                    o->fdot[i] == last->fdot[i] && o->e[i] == last->e[i] &&
                    o->edot[i] == last->edot[i] && o->sp[i] == last->sp[i],
                  "[%s] held output differs from the last valid one on axis %d", ctx, i);
  }
}

/* Bad values for a field: non-finite, huge, just beyond its bound. */
static int bad_values(const struct field *f, float out[8])
{
  out[0] = NAN;
  out[1] = INFINITY;
  out[2] = -INFINITY;
  out[3] = FLT_MAX;
  out[4] = -1e30f;
  out[5] = f->limit * 1.01f;
  out[6] = -f->limit * 1.01f;
  out[7] = -NAN;
  return 8;
}

/* Every field, every bad value: hold for hold_ticks, then SAFE, count, recover, re-arm. */
START_TEST(test_each_field_hold_then_safe)
{
  init_fields();
  const uint32_t holds[] = {10u, 0u, 3u};
  for (size_t h = 0; h < 3; h++) {
    for (size_t fi = 0; fi < 16; fi++) {
      float bv[8];
      int nb = bad_values(&k_fields[fi], bv);
      for (int b = 0; b < nb; b++) {
        for (int law = 0; law < SMC_LAW_COUNT; law++) {
          char ctx[96];
          snprintf(ctx, sizeof ctx, "%s = %g, hold %u, law %d", k_fields[fi].name, (double)bv[b],
                   holds[h], law);
          struct smc_config cfg;
          smc_config_default(&cfg);
          cfg.hold_ticks = holds[h];
          cfg.law = (enum smc_law)law;
          struct smc_ctrl ctrl;
          ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
          struct smc_input in;
          nominal_input(&in);
          struct smc_output out, last;
          for (int n = 0; n < 5; n++) {
            smc_step(&ctrl, &in, &out);
          }
          ck_assert_uint_eq(out.status & (BAD_BITS | SMC_STATUS_HOLD | SMC_STATUS_SAFE), 0);
          last = out;
          struct smc_input bad = in;
          set_field(&bad, &k_fields[fi], bv[b]);
          uint32_t want_bad = (k_fields[fi].kind == K_STATE) ? SMC_STATUS_BAD_STATE
                                                             : SMC_STATUS_BAD_SETPOINT;
          uint32_t n_bad = holds[h] + 3u;
          for (uint32_t n = 1; n <= n_bad; n++) {
            memset(&out, 0xFF, sizeof out); /* NaN pattern: every field must be written */
            smc_step(&ctrl, &bad, &out);
            check_finite(&out, ctx);
            CK_REQUIRE((out.status & BAD_BITS) == want_bad, "[%s] tick %u: status 0x%x", ctx, n,
                          out.status);
            CK_REQUIRE(out.bad_input_count == n, "[%s] tick %u: count %u", ctx, n,
                          out.bad_input_count);
            if (n <= holds[h]) {
              CK_REQUIRE((out.status & SMC_STATUS_HOLD) && !(out.status & SMC_STATUS_SAFE),
                            "[%s] tick %u: not HOLD (0x%x)", ctx, n, out.status);
              check_held(&out, &last, ctx);
            } else {
              CK_REQUIRE((out.status & SMC_STATUS_SAFE) && !(out.status & SMC_STATUS_HOLD),
                            "[%s] tick %u: not SAFE (0x%x)", ctx, n, out.status);
              for (int i = 0; i < 3; i++) {
                CK_REQUIRE(out.u[i] == 0.0f, "[%s] tick %u: SAFE u[%d] = %g", ctx, n, i,
                              (double)out.u[i]);
              }
            }
          }
          /* recovery: a normal tick, every axis re-armed, the count kept */
          smc_step(&ctrl, &in, &out);
          check_finite(&out, ctx);
          CK_REQUIRE((out.status & (BAD_BITS | SMC_STATUS_HOLD | SMC_STATUS_SAFE)) == 0,
                        "[%s] recovery status 0x%x", ctx, out.status);
          CK_REQUIRE((out.status & ARMED_ALL) == ARMED_ALL, "[%s] not re-armed", ctx);
          ck_assert_uint_eq(out.bad_input_count, n_bad);
          /* the output after recovery is the output of a fresh controller on this input
           * (SVNTSMC: f0 from the recovery tick's state) */
          struct smc_ctrl fresh;
          struct smc_output fo;
          ck_assert_int_eq(smc_init(&fresh, &cfg), SMC_OK);
          smc_step(&fresh, &in, &fo);
          for (int i = 0; i < 3; i++) {
            CK_REQUIRE(out.u[i] == fo.u[i] && out.f[i] == fo.f[i] && out.sigma[i] == fo.sigma[i],
                          "[%s] recovery output differs from a fresh start on axis %d", ctx, i);
          }
          smc_step(&ctrl, &in, &out);
          ck_assert_uint_eq(out.status & ARMED_ALL, 0);
          ck_assert_uint_eq(out.bad_input_count, n_bad);
        }
      }
    }
  }
}
END_TEST

/* No valid output yet: the very first bad tick is SAFE. */
START_TEST(test_bad_first_tick_is_safe)
{
  init_fields();
  for (size_t fi = 0; fi < 16; fi++) {
    struct smc_config cfg;
    smc_config_default(&cfg);
    struct smc_ctrl ctrl;
    ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
    struct smc_input in;
    nominal_input(&in);
    set_field(&in, &k_fields[fi], NAN);
    struct smc_output out;
    smc_step(&ctrl, &in, &out);
    check_finite(&out, k_fields[fi].name);
    CK_REQUIRE(out.status & SMC_STATUS_SAFE, "%s: first bad tick not SAFE", k_fields[fi].name);
    ck_assert(!(out.status & SMC_STATUS_HOLD));
    for (int i = 0; i < 3; i++) {
      ck_assert(out.u[i] == 0.0f);
    }
    ck_assert_uint_eq(out.bad_input_count, 1);
  }
}
END_TEST

/* Bad state and bad setpoint at once set both bits; interleaved bad runs restart the hold. */
START_TEST(test_bad_both_and_runs)
{
  struct smc_config cfg;
  smc_config_default(&cfg);
  cfg.hold_ticks = 2;
  struct smc_ctrl ctrl;
  ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
  struct smc_input in, bad;
  nominal_input(&in);
  bad = in;
  bad.rates[1] = NAN;
  bad.sp_ddot[2] = INFINITY;
  struct smc_output out;
  smc_step(&ctrl, &in, &out);
  uint32_t count = 0;
  for (int run = 0; run < 4; run++) {
    /* a run of 3 bad ticks: HOLD, HOLD, SAFE; then one valid tick */
    for (int n = 1; n <= 3; n++) {
      smc_step(&ctrl, &bad, &out);
      count++;
      ck_assert_uint_eq(out.status & BAD_BITS, BAD_BITS);
      ck_assert_uint_eq(out.bad_input_count, count);
      CK_REQUIRE(((out.status & SMC_STATUS_HOLD) != 0) == (n <= 2), "run %d tick %d 0x%x", run,
                    n, out.status);
      ck_assert(((out.status & SMC_STATUS_SAFE) != 0) == (n > 2));
    }
    smc_step(&ctrl, &in, &out);
    ck_assert_uint_eq(out.status & (BAD_BITS | SMC_STATUS_HOLD | SMC_STATUS_SAFE), 0);
    ck_assert_uint_eq(out.bad_input_count, count);
  }
}
END_TEST

/* Just inside the bounds, denormals, signed zeros: valid ticks (maybe clamped). */
START_TEST(test_valid_edges)
{
  init_fields();
  const float specials[] = {1e-40f, -1.4e-45f, -0.0f, FLT_MIN};
  for (size_t fi = 0; fi < 16; fi++) {
    for (int k = 0; k < 6; k++) {
      struct smc_config cfg;
      smc_config_default(&cfg);
      cfg.law = SMC_LAW_SVNTSMC;
      struct smc_ctrl ctrl;
      ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
      struct smc_input in;
      nominal_input(&in);
      float v = (k < 4) ? specials[k] : ((k == 4) ? 0.999f : -0.999f) * k_fields[fi].limit;
      set_field(&in, &k_fields[fi], v);
      struct smc_output out;
      char ctx[64];
      snprintf(ctx, sizeof ctx, "%s = %g", k_fields[fi].name, (double)v);
      for (int n = 0; n < 3; n++) {
        smc_step(&ctrl, &in, &out);
        check_finite(&out, ctx);
        CK_REQUIRE((out.status & (BAD_BITS | SMC_STATUS_HOLD | SMC_STATUS_SAFE |
                                     SMC_STATUS_NUMERIC)) == 0,
                      "[%s] valid input rejected (0x%x)", ctx, out.status);
        for (int i = 0; i < 3; i++) {
          ck_assert(fabsf(out.u[i]) <= cfg.u_max[i]);
        }
      }
      ck_assert_uint_eq(out.bad_input_count, 0);
    }
  }
}
END_TEST

/* Changed limits change what is rejected. */
START_TEST(test_limits_applied)
{
  struct smc_config cfg;
  smc_config_default(&cfg);
  struct smc_ctrl ctrl;
  ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
  struct smc_input in;
  nominal_input(&in);
  in.rates[0] = 20.0f;
  struct smc_output out;
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & BAD_BITS, 0);
  struct smc_limits l = cfg.limits;
  l.rate_max = 10.0f;
  ck_assert_int_eq(smc_set_limits(&ctrl, &l), SMC_OK);
  smc_step(&ctrl, &in, &out);
  ck_assert_uint_eq(out.status & BAD_BITS, SMC_STATUS_BAD_STATE);
  /* setpoint limits: roll limited to 0.1 rad now */
  l = cfg.limits;
  l.phi_max = 0.1f;
  ck_assert_int_eq(smc_set_limits(&ctrl, &l), SMC_OK);
  in.rates[0] = 0.3f;
  smc_step(&ctrl, &in, &out);
  ck_assert(out.sp[0] == 0.1f);
  ck_assert(out.status & SMC_STATUS_CLAMPED(0));
}
END_TEST

/* A law that overflows (valid but extreme gains or model) is treated as bad
 * input (SMC_STATUS_NUMERIC): hold, then SAFE, counted; never Inf out. */
START_TEST(test_numeric_overflow)
{
  for (int variant = 0; variant < 2; variant++) {
    struct smc_config cfg;
    smc_config_default(&cfg);
    cfg.hold_ticks = 2;
    struct smc_ctrl ctrl;
    ck_assert_int_eq(smc_init(&ctrl, &cfg), SMC_OK);
    struct smc_input in;
    nominal_input(&in);
    in.rates[0] = 10.0f; /* edot = 10: k (10^(2-r) + mu) overflows float when k ~ 1e38 */
    struct smc_output out, last;
    smc_step(&ctrl, &in, &out);
    ck_assert_uint_eq(out.status & (BAD_BITS | SMC_STATUS_NUMERIC | SMC_STATUS_SAFE), 0);
    last = out;
    if (variant == 0) {
      struct smc_gains g = cfg.gains;
      g.axis[0].xi = 1e-38f; /* finite and > 0: a valid set, k = 8.5e37 */
      ck_assert_int_eq(smc_set_gains(&ctrl, &g), SMC_OK);
    } else {
      struct smc_model m = cfg.model;
      m.Jxx = 3e38f; /* finite and > 0: a valid model, Jx' v overflows */
      ck_assert_int_eq(smc_set_model(&ctrl, &m), SMC_OK);
    }
    for (uint32_t n = 1; n <= 4; n++) {
      smc_step(&ctrl, &in, &out);
      check_finite(&out, "numeric");
      CK_REQUIRE(out.status & SMC_STATUS_NUMERIC, "variant %d tick %u: NUMERIC not set (0x%x)",
                 variant, n, out.status);
      ck_assert_uint_eq(out.bad_input_count, n);
      if (n <= 2) {
        CK_REQUIRE(out.status & SMC_STATUS_HOLD, "variant %d tick %u: not HOLD", variant, n);
        for (int i = 0; i < 3; i++) {
          ck_assert(out.u[i] == last.u[i]);
        }
      } else {
        CK_REQUIRE(out.status & SMC_STATUS_SAFE, "variant %d tick %u: not SAFE", variant, n);
        for (int i = 0; i < 3; i++) {
          ck_assert(out.u[i] == 0.0f);
        }
      }
    }
  }
}
END_TEST

static Suite *bad_suite(void)
{
  Suite *s = suite_create("smc_bad_input");
  TCase *tc = tcase_create("bad_input");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_each_field_hold_then_safe);
  tcase_add_test(tc, test_bad_first_tick_is_safe);
  tcase_add_test(tc, test_bad_both_and_runs);
  tcase_add_test(tc, test_valid_edges);
  tcase_add_test(tc, test_limits_applied);
  tcase_add_test(tc, test_numeric_overflow);
  suite_add_tcase(s, tc);
  return s;
}

int main(void)
{
  return test_run_suite(bad_suite());
}
