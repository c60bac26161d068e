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
 * @file tests/golden/golden_cases.c
 * @brief Seeded case generator of the golden vectors (see golden_cases.h).
 */

#include "golden_cases.h"

#include <math.h>
#include <string.h>

#define GF(field, n, kind) { #field, offsetof(struct golden_rec, field) / 4u, n, kind }

const struct golden_field golden_fields[] = {
  GF(u, 3, GOLDEN_FLOAT),       GF(sigma, 3, GOLDEN_FLOAT), GF(f, 3, GOLDEN_FLOAT),
  GF(fdot, 3, GOLDEN_FLOAT),    GF(e, 3, GOLDEN_FLOAT),     GF(edot, 3, GOLDEN_FLOAT),
  GF(status, 1, GOLDEN_BITS),   GF(ubar, 4, GOLDEN_FLOAT),  GF(T, 4, GOLDEN_FLOAT),
  GF(omega, 4, GOLDEN_FLOAT),   GF(cmd, 4, GOLDEN_INT),     GF(mu, 4, GOLDEN_FLOAT),
  GF(omr, 1, GOLDEN_FLOAT),     GF(yaw_scale, 1, GOLDEN_FLOAT), GF(rp_scale, 1, GOLDEN_FLOAT),
  GF(flags, 1, GOLDEN_BITS),   GF(dhat, 3, GOLDEN_FLOAT),
};
const size_t golden_field_count = sizeof(golden_fields) / sizeof(golden_fields[0]);

/* ---- integer PRNG (splitmix32 finaliser over a Weyl sequence) ---- */

struct golden_rng {
  uint32_t s;
};

static uint32_t golden_mix(uint32_t z)
{
  z = (z ^ (z >> 16)) * 0x85ebca6bu;
  z = (z ^ (z >> 13)) * 0xc2b2ae35u;
  return z ^ (z >> 16);
}

static uint32_t golden_u32(struct golden_rng *r)
{
  r->s += 0x9e3779b9u;
  return golden_mix(r->s);
}

/** Integer in [0, n). */
static uint32_t golden_below(struct golden_rng *r, uint32_t n)
{
  return (uint32_t)(((uint64_t)golden_u32(r) * n) >> 32);
}

/** Uniform float in [lo, hi): a 24-bit integer times 2^-24 is exact, then one affine map. */
static float golden_unif(struct golden_rng *r, float lo, float hi)
{
  const float u = (float)(golden_u32(r) >> 8) * 0x1p-24f;
  return lo + (hi - lo) * u;
}

/** Log-uniform-ish positive value: lo * 2^(k/8) for integer k, exact up to one rounding. */
static float golden_logu(struct golden_rng *r, float lo, float hi)
{
  /* ldexpf and integer steps keep this bit-reproducible without libm exp/log. */
  const float x = golden_unif(r, 1.0f, 2.0f);
  float v = lo * x;
  const uint32_t octaves = golden_below(r, 16u);
  for (uint32_t i = 0; i < octaves && v * 2.0f <= hi; i++) {
    v *= 2.0f;
  }
  return (v > hi) ? hi : v;
}

static void golden_hash_bytes(uint32_t *h, const void *p, size_t n)
{
  const unsigned char *b = (const unsigned char *)p;
  for (size_t i = 0; i < n; i++) {
    *h = (*h ^ b[i]) * 16777619u;
  }
}

/* ---- configuration ---- */

enum smc_law golden_case_law(uint32_t k)
{
  static const enum smc_law dob[3] = { SMC_LAW_NTSMC_DOB, SMC_LAW_SVNTSMC_DOB, SMC_LAW_SMC_DOB };
  if (k >= GOLDEN_CASES_DOB_END) {
    return (k % 2u == 0u) ? SMC_LAW_ISMC : SMC_LAW_INTSMC;
  }
  if (k >= GOLDEN_CASES_PAPER) {
    return dob[k % 3u];
  }
  const enum smc_law law = (enum smc_law)(k % 3u);
  /* a quarter of the slope-law cases: the variant */
  return (law == SMC_LAW_SVNTSMC && (k / 6u) % 4u == 3u) ? SMC_LAW_SVNTSMC_FA : law;
}

static void golden_config(struct golden_rng *r, uint32_t k, struct smc_config *cfg)
{
  memset(cfg, 0, sizeof(*cfg));
  smc_config_default(cfg);
  cfg->law = golden_case_law(k);
  cfg->sw = (enum smc_switch)((k / 3u) % 2u);
  const bool nominal = golden_below(r, 4u) == 0u; /* a quarter with the paper's values */
  if (nominal) {
    return;
  }
  for (int i = 0; i < SMC_AXES; i++) {
    struct smc_axis_gains *g = &cfg->gains.axis[i];
    if (golden_below(r, 2u) == 0u) {
      /* odd alpha in 3..21, odd beta in (alpha, 2 alpha) */
      g->alpha = 3 + 2 * (int32_t)golden_below(r, 10u);
      const int32_t nb = (g->alpha - 1) / 2; /* odd values strictly between alpha and 2 alpha */
      g->beta = g->alpha + 2 + 2 * (int32_t)golden_below(r, (uint32_t)nb);
    }
    g->xi = golden_logu(r, 0.05f, 3.0f);
    g->mu = golden_logu(r, 0.2f, 30.0f);
    g->lambda = golden_logu(r, 0.2f, 30.0f);
  }
  cfg->gains.phi_bl = golden_logu(r, 0.02f, 5.0f);
  cfg->gains.tau_f = golden_logu(r, 0.1f, 5.0f);
  cfg->gains.f_min = golden_unif(r, 0.02f, 1.0f);
  cfg->gains.f_max = golden_unif(r, 1.0f, 30.0f);
  /* model: each parameter within +-30 % of the paper's */
  struct smc_model *m = &cfg->model;
  float *p[] = { &m->m, &m->L, &m->Jxx, &m->Jyy, &m->Jzz, &m->Jr, &m->kT, &m->kM, &m->c };
  for (size_t j = 0; j < sizeof(p) / sizeof(p[0]); j++) {
    *p[j] *= golden_unif(r, 0.7f, 1.3f);
  }
  if (golden_below(r, 4u) == 0u) {
    m->Jr = 0.0f;
  }
  if (golden_below(r, 8u) == 0u) {
    m->c = -m->c; /* CoM above the pivot */
  }
  for (int i = 0; i < SMC_AXES; i++) {
    cfg->u_max[i] = (golden_below(r, 4u) == 0u) ? golden_unif(r, 0.01f, 0.2f) : 1.0f;
  }
  cfg->arm_threshold = golden_unif(r, 0.2f, 3.0f) * (SMC_PI / 180.0f);
  cfg->hold_ticks = golden_below(r, 3u);
}

/** An observer-law case: one of the three laws, random observer gains. */
static void golden_dob_config(struct golden_rng *r, struct smc_config *cfg)
{
  for (int i = 0; i < SMC_AXES; i++) {
    struct smc_axis_gains *g = &cfg->gains.axis[i];
    g->dob_L = golden_logu(r, 1.0f, 900.0f); /* L dt <= 1.8 */
    g->dob_tau = (golden_below(r, 4u) == 0u) ? 0.0f : golden_unif(r, 0.0f, 0.2f);
    g->dob_max = golden_logu(r, 0.5f, 500.0f);
  }
}

/** An incremental-law case (version 3): ismc or intsmc, random filter and
 *  actuator model, over the random gains and model of golden_config. */
static void golden_incr_config(struct golden_rng *r, struct smc_config *cfg)
{
  cfg->gains.incr_wn = golden_logu(r, 5.0f, 1500.0f); /* wn dt < 3 < pi */
  cfg->gains.incr_zeta = golden_logu(r, 0.1f, 10.0f);
  cfg->gains.incr_act_tau = (golden_below(r, 4u) == 0u) ? 0.0f : golden_unif(r, 0.0f, 0.2f);
}

/* ---- inputs ---- */

static void golden_input(struct golden_rng *r, struct smc_input *in)
{
  memset(in, 0, sizeof(*in));
  const uint32_t shape = golden_below(r, 16u);
  const float wide = (shape == 0u) ? 1.0f : 0.0f; /* occasionally far from hover */
  in->att[0] = golden_unif(r, -1.0f - 2.0f * wide, 1.0f + 2.0f * wide);
  in->att[1] = golden_unif(r, -1.0f - 0.5f * wide, 1.0f + 0.5f * wide);
  in->att[2] = golden_unif(r, -3.2f - 6.0f * wide, 3.2f + 6.0f * wide);
  for (int i = 0; i < 3; i++) {
    in->rates[i] = golden_unif(r, -6.0f - 20.0f * wide, 6.0f + 20.0f * wide);
    in->sp_dot[i] = golden_unif(r, -3.0f, 3.0f);
    in->sp_ddot[i] = golden_unif(r, -30.0f, 30.0f);
  }
  in->sp[0] = golden_unif(r, -1.3f, 1.5f); /* beyond [-pi/3, 5 pi/12] sometimes: clamped */
  in->sp[1] = golden_unif(r, -1.3f, 1.3f);
  in->sp[2] = golden_unif(r, -3.5f, 3.5f);
  in->omr = golden_unif(r, -600.0f, 600.0f);
  if (shape == 1u) { /* at rest, level, no reference motion: edot = 0 exactly */
    for (int i = 0; i < 3; i++) {
      in->rates[i] = 0.0f;
      in->sp_dot[i] = 0.0f;
      in->att[i] = 0.0f;
    }
  } else if (shape == 2u) { /* on the setpoint: e = 0 exactly (yaw within (-pi, pi]) */
    for (int i = 0; i < 3; i++) {
      in->sp[i] = golden_unif(r, -0.9f, 0.9f);
      in->att[i] = in->sp[i];
    }
  } else if (shape == 3u) { /* tiny rates: signed powers near zero */
    for (int i = 0; i < 3; i++) {
      in->rates[i] = golden_unif(r, -1e-6f, 1e-6f);
      in->sp_dot[i] = 0.0f;
    }
  }
}

/** Next tick's input: the same state moved a little, setpoint moved below the arming threshold. */
static void golden_next(struct golden_rng *r, const struct smc_config *cfg, const struct smc_input *a,
                        struct smc_input *b)
{
  *b = *a;
  for (int i = 0; i < 3; i++) {
    b->att[i] += b->rates[i] * cfg->dt;
    b->rates[i] += golden_unif(r, -0.05f, 0.05f);
    b->sp[i] += golden_unif(r, -0.5f, 0.5f) * cfg->arm_threshold;
  }
}

/** Observer (and incremental-law) history: 1..32 more ticks, each with the mixer's realised
 *  torques (a random fraction of the command, as under saturation), a
 *  refused non-finite report, or none. *in ends as the last input. */
static void golden_dob_history(struct golden_rng *r, struct smc_ctrl *ctrl, struct smc_input *in,
                               struct smc_output *out, uint32_t *input_hash)
{
  const uint32_t ticks = 1u + golden_below(r, 32u);
  for (uint32_t t = 0; t < ticks; t++) {
    const uint32_t kind = golden_below(r, 16u);
    float fb[3];
    for (int i = 0; i < 3; i++) {
      fb[i] = out->u[i] * golden_unif(r, 0.2f, 1.0f);
    }
    if (kind == 0u) {
      fb[golden_below(r, 3u)] = NAN;
    }
    if (kind < 12u) {
      golden_hash_bytes(input_hash, fb, sizeof(fb));
      (void)smc_feedback(ctrl, fb);
    }
    struct smc_input next;
    golden_next(r, &ctrl->cfg, in, &next);
    smc_step(ctrl, &next, out);
    golden_hash_bytes(input_hash, &next, sizeof(next));
    *in = next;
  }
}

static void golden_bad(struct golden_rng *r, struct smc_input *in)
{
  float *w = (float *)in; /* struct smc_input is 16 floats */
  const uint32_t j = golden_below(r, (uint32_t)(sizeof(*in) / sizeof(float)));
  switch (golden_below(r, 3u)) {
    case 0: w[j] = NAN; break;
    case 1: w[j] = (golden_below(r, 2u) == 0u) ? INFINITY : -INFINITY; break;
    default: w[j] = 1e6f; break; /* finite but beyond every sanity bound */
  }
}

/**
 * Hash a configuration as the version-2 files did: every byte but the
 * incremental laws' three gains (appended to struct smc_gains later, all at
 * their defaults in the cases before GOLDEN_CASES_DOB_END), so the hash of
 * the old cases is that of the version-2 file; the incremental cases (incr)
 * hash those gains too.
 */
static void golden_hash_config(uint32_t *h, const struct smc_config *cfg, bool incr)
{
  const size_t a = offsetof(struct smc_config, gains.incr_wn);
  const size_t b = offsetof(struct smc_config, gains.incr_act_tau) + sizeof(float);
  golden_hash_bytes(h, cfg, a);
  golden_hash_bytes(h, (const unsigned char *)cfg + b, sizeof(*cfg) - b);
  if (incr) {
    golden_hash_bytes(h, (const unsigned char *)cfg + a, b - a);
  }
}

/* ---- one case ---- */

void golden_run_case(uint32_t k, struct golden_rec *rec, uint32_t *input_hash)
{
  struct golden_rng r = { golden_mix(GOLDEN_SEED ^ (k * 0x2545f491u)) };
  struct smc_config cfg;
  golden_config(&r, k, &cfg);
  if (k >= GOLDEN_CASES_DOB_END) {
    golden_incr_config(&r, &cfg);
  } else if (k >= GOLDEN_CASES_PAPER) {
    golden_dob_config(&r, &cfg);
  }
  static struct smc_ctrl ctrl; /* static: keeps the test's stack small */
  if (smc_init(&ctrl, &cfg) != SMC_OK) {
    smc_config_default(&cfg); /* cannot happen for the generated sets; keeps the case defined */
    smc_init(&ctrl, &cfg);
  }
  smc_enter(&ctrl);
  golden_hash_config(input_hash, &cfg, k >= GOLDEN_CASES_DOB_END);

  /* 30 % arming ticks, 30 % aged, 30 % re-arming, 10 % bad input */
  const uint32_t pick = golden_below(&r, 10u);
  const enum golden_scenario sc = (pick < 3u)   ? GOLDEN_ARM_TICK
                                  : (pick < 6u) ? GOLDEN_AGED_TICK
                                  : (pick < 9u) ? GOLDEN_REARM_TICK
                                                : GOLDEN_BAD_TICK;
  struct smc_input in;
  golden_input(&r, &in);
  struct smc_output out;
  memset(&out, 0, sizeof(out));
  smc_step(&ctrl, &in, &out);
  golden_hash_bytes(input_hash, &in, sizeof(in));
  if (k >= GOLDEN_CASES_PAPER) {
    golden_dob_history(&r, &ctrl, &in, &out, input_hash);
  }
  if (sc != GOLDEN_ARM_TICK) {
    struct smc_input next;
    golden_next(&r, &cfg, &in, &next);
    if (sc == GOLDEN_AGED_TICK) {
      for (int i = 0; i < SMC_AXES; i++) {
        ctrl.slope[i].ticks = golden_below(&r, 4000u); /* up to 8 s after arming */
      }
    } else if (sc == GOLDEN_REARM_TICK) {
      for (int i = 0; i < SMC_AXES; i++) {
        if (golden_below(&r, 2u) == 0u) {
          next.sp[i] += golden_unif(&r, 2.0f, 20.0f) * cfg.arm_threshold;
        }
      }
    } else {
      golden_bad(&r, &next);
    }
    smc_step(&ctrl, &next, &out);
    golden_hash_bytes(input_hash, &next, sizeof(next));
  }

  memset(rec, 0, sizeof(*rec));
  for (int i = 0; i < 3; i++) {
    rec->u[i] = out.u[i];
    rec->sigma[i] = out.sigma[i];
    rec->f[i] = out.f[i];
    rec->fdot[i] = out.fdot[i];
    rec->e[i] = out.e[i];
    rec->edot[i] = out.edot[i];
    rec->dhat[i] = out.dhat[i];
  }
  rec->status = out.status;

  /* Mixer: the step's torques, or larger requests that need desaturation. */
  struct smc_mixer_config mix;
  memset(&mix, 0, sizeof(mix));
  smc_mixer_config_default(&mix);
  mix.mode = (enum smc_mixer_mode)golden_below(&r, 2u);
  mix.map = (enum smc_mixer_map)golden_below(&r, 2u);
  if (golden_below(&r, 4u) == 0u) {
    mix.T_max = INFINITY;
  }
  float tau[3] = { out.u[0], out.u[1], out.u[2] };
  if (golden_below(&r, 3u) == 0u) {
    tau[0] = golden_unif(&r, -1.5f, 1.5f);
    tau[1] = golden_unif(&r, -1.5f, 1.5f);
    tau[2] = golden_unif(&r, -0.2f, 0.2f);
    golden_hash_bytes(input_hash, tau, sizeof(tau)); /* drawn here: an input (else an output) */
  }
  if (golden_below(&r, 100u) == 0u) {
    tau[golden_below(&r, 3u)] = NAN; /* the mixer's own bad-input path */
  }
  const float u1_sp = golden_unif(&r, -1.0f, 12.0f);
  const bool safe = ((out.status & SMC_STATUS_SAFE) != 0u) || golden_below(&r, 50u) == 0u;
  golden_hash_bytes(input_hash, &mix, sizeof(mix));
  golden_hash_bytes(input_hash, &u1_sp, sizeof(u1_sp));
  struct smc_mixer_output mo;
  memset(&mo, 0, sizeof(mo));
  smc_mixer_run(&mix, u1_sp, tau, safe, &mo);
  for (int i = 0; i < 4; i++) {
    rec->ubar[i] = mo.ubar[i];
    rec->T[i] = mo.T[i];
    rec->omega[i] = mo.omega[i];
    rec->cmd[i] = mo.cmd[i];
    rec->mu[i] = mo.u[i];
  }
  rec->omr = mo.omr;
  rec->yaw_scale = mo.yaw_scale;
  rec->rp_scale = mo.rp_scale;
  rec->flags = mo.flags;
}

void golden_rec_to_bytes(const struct golden_rec *rec, unsigned char *bytes)
{
  uint32_t w[GOLDEN_WORDS];
  memcpy(w, rec, sizeof(w));
  for (uint32_t i = 0; i < GOLDEN_WORDS; i++) {
    for (int b = 0; b < 4; b++) {
      bytes[4u * i + (uint32_t)b] = (unsigned char)(w[i] >> (8 * b));
    }
  }
}

void golden_rec_from_bytes(const unsigned char *bytes, struct golden_rec *rec)
{
  uint32_t w[GOLDEN_WORDS];
  for (uint32_t i = 0; i < GOLDEN_WORDS; i++) {
    w[i] = (uint32_t)bytes[4u * i] | ((uint32_t)bytes[4u * i + 1u] << 8) |
           ((uint32_t)bytes[4u * i + 2u] << 16) | ((uint32_t)bytes[4u * i + 3u] << 24);
  }
  memcpy(rec, w, sizeof(w));
}
