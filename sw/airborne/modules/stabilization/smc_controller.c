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
 * @file modules/stabilization/smc_controller.c
 * @brief The fixed-step sliding-mode attitude controller (CONTROL_SPEC
 *        sections 1, 4 and 6).
 */

#include "smc_controller.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

/** arm_mask with every axis set */
#define SMC_ARM_ALL ((uint8_t)((1u << SMC_AXES) - 1u))

/**
 * First tick count at which smc_slope_advance() stops counting: its test
 * (float)n dt < SMC_SLOPE_SETTLED tau_f is monotone in n, so a bisection
 * over uint32_t (32 steps, configuration time) finds it exactly.
 */
SMC_COLD static uint32_t smc_slope_stop_ticks(float dt, float tau_f)
{
  uint32_t lo = 0u;
  uint32_t hi = UINT32_MAX; /* smc_slope_advance never advances from UINT32_MAX */
  while (lo < hi) {
    const uint32_t mid = lo + (hi - lo) / 2u;
    if ((float)mid * dt < SMC_SLOPE_SETTLED * tau_f) {
      lo = mid + 1u;
    } else {
      hi = mid;
    }
  }
  return lo;
}

/** What the tick reads of the law, derived once (smc_init, smc_set_law). */
SMC_COLD static void smc_derive_law(struct smc_ctrl *ctrl)
{
  ctrl->law_base = smc_law_base(ctrl->cfg.law);
  ctrl->has_slope = smc_law_has_slope(ctrl->cfg.law);
  ctrl->has_dob = smc_law_has_dob(ctrl->cfg.law);
  ctrl->is_incr = smc_law_is_incr(ctrl->cfg.law);
}

SMC_COLD static void smc_derive_coeffs(struct smc_ctrl *ctrl)
{
  const float dt = ctrl->cfg.dt;
  const float tau_f = ctrl->cfg.gains.tau_f;
  ctrl->slope_stop = smc_slope_stop_ticks(dt, tau_f);
  /* t / tau_f > SMC_TANH_ONE there, and so at every later tick: the kernel's
   * tanh is exactly 1 (smc_fmath.h), f = f0 + (1 - f0) and fdot = +-0 */
  ctrl->slope_flat = ((float)ctrl->slope_stop * dt) / tau_f > SMC_TANH_ONE;
  smc_model_coeffs_from_model(&ctrl->cfg.model, &ctrl->model_c);
  smc_incr_coeffs_init(&ctrl->cfg.gains, dt, &ctrl->incr_c);
  for (int i = 0; i < SMC_AXES; i++) {
    smc_axis_coeffs_from_gains(&ctrl->cfg.gains.axis[i], &ctrl->coeffs[i]);
    smc_dob_coeffs_from_gains(&ctrl->cfg.gains.axis[i], ctrl->cfg.dt, &ctrl->dob_c[i]);
    ctrl->dob_inv_j[i] = 1.0f / ctrl->model_c.j[i]; /* Jx', Jy', Jzz of the inversion */
  }
}

/** Raise the incremental filters' next action to at least sync (ZERO > LAST > RUN). */
static void smc_incr_sync(struct smc_ctrl *ctrl, uint8_t sync)
{
  if (sync > ctrl->incr_sync) {
    ctrl->incr_sync = sync;
  }
}

/** Raise the observer's next action to at least sync (RESET > ANCHOR > RUN). */
static void smc_dob_sync(struct smc_ctrl *ctrl, uint8_t sync)
{
  if (sync > ctrl->dob_sync) {
    ctrl->dob_sync = sync;
  }
}

/* The input is checked as SMC_INPUT_FLOATS consecutive floats. */
typedef char smc_input_is_flat[(sizeof(struct smc_input) == SMC_INPUT_FLOATS * sizeof(float) &&
                                offsetof(struct smc_input, sp) == 6 * sizeof(float) &&
                                offsetof(struct smc_input, omr) == 15 * sizeof(float)) ? 1 : -1];
#define SMC_IN_SP (offsetof(struct smc_input, sp) / sizeof(float))
#define SMC_IN_OMR (offsetof(struct smc_input, omr) / sizeof(float))

/** A lane that passes every value: 2^31 + 0x7FFFFFFF - |x| keeps its top bit. */
#define SMC_LANE_PASS 0xFFFFFFFFu

/**
 * Sanity bounds of spec 6 in the layout of struct smc_input (configuration
 * time: smc_init, smc_set_limits), two floats per 64-bit word. A lane holds
 * 2^31 + smc_abs_bits(bound): then (lane - smc_abs_bits(x)) lies in
 * [1, 2^32), so it never borrows from the next lane, and its top bit is clear
 * exactly when NOT |x| <= bound (NaN and Inf included, smc_abs_bits). The
 * setpoint angles are rejected only beyond the sanity bound; the command
 * limits clamp later.
 */
SMC_COLD static void smc_derive_bounds(struct smc_ctrl *ctrl)
{
  const struct smc_limits *l = &ctrl->cfg.limits;
  const float b[SMC_INPUT_FLOATS] = {
    l->angle_max, l->theta_state_max, l->heading_max, /* att */
    l->rate_max, l->rate_max, l->rate_max,            /* rates */
    l->sp_angle_max, l->sp_angle_max, l->heading_max, /* sp */
    l->rate_max, l->rate_max, l->rate_max,            /* sp_dot */
    l->accel_max, l->accel_max, l->accel_max,         /* sp_ddot */
    l->omr_max,                                       /* omr */
  };
  uint32_t st[SMC_INPUT_FLOATS];
  uint32_t sp[SMC_INPUT_FLOATS];
  for (size_t i = 0; i < SMC_INPUT_FLOATS; i++) {
    const uint32_t lane = 0x80000000u + smc_abs_bits(b[i]);
    ctrl->in_bound32[i] = lane;
    const bool state = (i < SMC_IN_SP || i == SMC_IN_OMR);
    st[i] = state ? lane : SMC_LANE_PASS;
    sp[i] = state ? SMC_LANE_PASS : lane;
  }
  memcpy(ctrl->in_bound_state, st, sizeof st);
  memcpy(ctrl->in_bound_sp, sp, sizeof sp);
}

SMC_COLD enum smc_err smc_init(struct smc_ctrl *ctrl, const struct smc_config *cfg)
{
  if (ctrl == NULL) {
    return SMC_ERR_NULL;
  }
  memset(ctrl, 0, sizeof(*ctrl));
  const enum smc_err err = (cfg == NULL) ? SMC_ERR_NULL : smc_config_validate(cfg);
  if (err == SMC_OK) {
    ctrl->cfg = *cfg;
  } else {
    smc_config_default(&ctrl->cfg); /* sane fields, but refuses to fly */
  }
  ctrl->configured = (err == SMC_OK);
  smc_derive_law(ctrl);
  smc_derive_coeffs(ctrl);
  smc_derive_bounds(ctrl);
  for (int i = 0; i < SMC_AXES; i++) {
    smc_slope_arm(&ctrl->slope[i], 1.0f);
  }
  ctrl->arm_mask = SMC_ARM_ALL;
  ctrl->dob_sync = SMC_DOB_SYNC_RESET;
  ctrl->incr_sync = SMC_INCR_SYNC_ZERO;
  return err;
}

void smc_enter(struct smc_ctrl *ctrl)
{
  ctrl->arm_mask = SMC_ARM_ALL;
  /* the last command was not ours: no realised acceleration to learn from */
  ctrl->dob_sync = SMC_DOB_SYNC_RESET;
  ctrl->incr_sync = SMC_INCR_SYNC_ZERO;
  ctrl->fb_valid = false;
}

bool smc_feedback(struct smc_ctrl *ctrl, const float u_real[SMC_AXES])
{
  if (!smc_all_finite(u_real, SMC_AXES)) {
    ctrl->fb_valid = false;
    return false;
  }
  for (int i = 0; i < SMC_AXES; i++) {
    ctrl->fb_u[i] = smc_clampf(u_real[i], -ctrl->cfg.u_max[i], ctrl->cfg.u_max[i]);
  }
  ctrl->fb_valid = true;
  return true;
}

void smc_arm_axis(struct smc_ctrl *ctrl, int axis)
{
  if (axis >= 0 && axis < SMC_AXES) {
    ctrl->arm_mask |= (uint8_t)(1u << axis);
  }
}

SMC_COLD enum smc_err smc_set_gains(struct smc_ctrl *ctrl, const struct smc_gains *gains)
{
  enum smc_err err = smc_gains_validate(gains);
  if (err == SMC_OK) {
    err = smc_gains_validate_dt(gains, ctrl->cfg.dt);
  }
  if (err != SMC_OK) {
    return err; /* refused whole: the gains in force stay (spec 6) */
  }
  ctrl->cfg.gains = *gains;
  smc_derive_coeffs(ctrl);
  ctrl->arm_mask = SMC_ARM_ALL; /* the surfaces changed: re-arm from the state */
  smc_dob_sync(ctrl, SMC_DOB_SYNC_ANCHOR); /* new L: z re-anchored, estimate kept */
  return SMC_OK;
}

SMC_COLD enum smc_err smc_set_law(struct smc_ctrl *ctrl, enum smc_law law, enum smc_switch sw)
{
  if ((int)law < 0 || law >= SMC_LAW_COUNT) {
    return SMC_ERR_LAW;
  }
  if ((int)sw < 0 || sw >= SMC_SWITCH_COUNT) {
    return SMC_ERR_SWITCH;
  }
  if (smc_law_has_dob(law) && !smc_law_has_dob(ctrl->cfg.law)) {
    /* into an observer law: it starts from the estimate in force (0, or
     * what is left of a fading one), so v does not jump (bumpless); out of
     * one, the estimate fades with dob_tau (smc_dob_fade) */
    smc_dob_sync(ctrl, SMC_DOB_SYNC_ANCHOR);
  }
  if (smc_law_is_incr(law) && !smc_law_is_incr(ctrl->cfg.law)) {
    /* into an incremental law: its filters start at rest from the torque
     * last realised (spec 4.7.4); ismc <-> intsmc keeps them running */
    smc_incr_sync(ctrl, SMC_INCR_SYNC_LAST);
  }
  ctrl->cfg.law = law;
  ctrl->cfg.sw = sw;
  smc_derive_law(ctrl);
  ctrl->arm_mask = SMC_ARM_ALL; /* bumpless: the new law starts from the current state */
  return SMC_OK;
}

SMC_COLD enum smc_err smc_set_model(struct smc_ctrl *ctrl, const struct smc_model *model)
{
  const enum smc_err err = smc_model_validate(model);
  if (err == SMC_OK) {
    ctrl->cfg.model = *model;
    smc_derive_coeffs(ctrl);
    smc_dob_sync(ctrl, SMC_DOB_SYNC_ANCHOR); /* last tick's inversion used the old model */
  }
  return err;
}

SMC_COLD enum smc_err smc_set_limits(struct smc_ctrl *ctrl, const struct smc_limits *limits)
{
  const enum smc_err err = smc_limits_validate(limits);
  if (err == SMC_OK) {
    ctrl->cfg.limits = *limits;
    smc_derive_bounds(ctrl);
  }
  return err;
}

#if UINTPTR_MAX > 0xFFFFFFFFu
/* 64-bit machines: two inputs per subtraction */

/** |x| of two floats per word (smc_abs_bits lane by lane). */
#define SMC_ABS2 0x7FFFFFFF7FFFFFFFull
/** Both lanes' top bits. */
#define SMC_TOP2 0x8000000080000000ull

/** Spec 6 checks of every input, finiteness and range together, two values
 *  per subtraction and one test per group (smc_derive_bounds):
 *  SMC_STATUS_BAD_STATE (attitude, rates, Omr), SMC_STATUS_BAD_SETPOINT
 *  (setpoint and its derivatives), or 0. */
static uint32_t smc_input_status(const struct smc_ctrl *ctrl, const struct smc_input *in)
{
  uint64_t w[SMC_INPUT_FLOATS / 2];
  memcpy(w, in, sizeof w);
  const uint64_t *bs = ctrl->in_bound_state;
  const uint64_t *bp = ctrl->in_bound_sp;
  /* words 0-2: att, rates; 3-6: sp .. sp_ddot[1]; 7: sp_ddot[2] and omr */
  const uint64_t st = (bs[0] - (w[0] & SMC_ABS2)) & (bs[1] - (w[1] & SMC_ABS2)) & (bs[2] - (w[2] & SMC_ABS2)) &
                      (bs[7] - (w[7] & SMC_ABS2));
  const uint64_t sp = (bp[3] - (w[3] & SMC_ABS2)) & (bp[4] - (w[4] & SMC_ABS2)) & (bp[5] - (w[5] & SMC_ABS2)) &
                      (bp[6] - (w[6] & SMC_ABS2)) & (bp[7] - (w[7] & SMC_ABS2));
  return (((st & SMC_TOP2) == SMC_TOP2) ? 0u : SMC_STATUS_BAD_STATE) |
         (((sp & SMC_TOP2) == SMC_TOP2) ? 0u : SMC_STATUS_BAD_SETPOINT);
}
#else
/* 32-bit machines (the Cortex-A8): the same lanes one at a time, where a
 * 64-bit subtraction would cost two and the word copy more */

/** (lane - |*x| bits): top bit set when |*x| <= the lane's bound (x read as
 *  an integer word, never moved through a float register). */
static inline uint32_t smc_lane(uint32_t lane, const float *x)
{
  uint32_t u;
  memcpy(&u, x, sizeof u);
  return lane - (u & 0x7FFFFFFFu);
}

/** Spec 6 checks of every input, as the 64-bit version: the same bounds,
 *  the same status bits. */
static uint32_t smc_input_status(const struct smc_ctrl *ctrl, const struct smc_input *in)
{
  const uint32_t *b = ctrl->in_bound32;
  uint32_t st = smc_lane(b[SMC_IN_OMR], &in->omr);
  uint32_t sp = 0x80000000u;
  /* a loop: unrolled, +124 B of Cortex-A8 .text for -16 to -18 instructions a tick
   * (docs/PERFORMANCE.md 4.10, smc_unroll.h) */
  SMC_LOOP(SMC_UNROLL_INPUT)
  for (int i = 0; i < SMC_AXES; i++) {
    st &= smc_lane(b[i], &in->att[i]) & smc_lane(b[3 + i], &in->rates[i]);
    sp &= smc_lane(b[6 + i], &in->sp[i]) & smc_lane(b[9 + i], &in->sp_dot[i]) & smc_lane(b[12 + i], &in->sp_ddot[i]);
  }
  return (((st & 0x80000000u) != 0u) ? 0u : SMC_STATUS_BAD_STATE) |
         (((sp & 0x80000000u) != 0u) ? 0u : SMC_STATUS_BAD_SETPOINT);
}
#endif

/** Clamp roll and pitch setpoints to the command limits (spec 6); a clamped
 *  axis has zero reference rate and acceleration. Yaw is wrapped, not clamped. */
static uint32_t smc_clamp_setpoint(const struct smc_limits *l, const struct smc_input *in,
                                   float sp[3], float sp_dot[3], float sp_ddot[3])
{
  const float lo[2] = { l->phi_min, l->theta_min };
  const float hi[2] = { l->phi_max, l->theta_max };
  uint32_t status = 0u;
  SMC_LOOP(SMC_UNROLL_SETPOINT)
  for (int i = 0; i < SMC_AXES; i++) {
    sp[i] = in->sp[i];
    sp_dot[i] = in->sp_dot[i];
    sp_ddot[i] = in->sp_ddot[i];
  }
  for (int i = 0; i < 2; i++) {
    if (sp[i] < lo[i] || sp[i] > hi[i]) {
      sp[i] = smc_clampf(sp[i], lo[i], hi[i]);
      sp_dot[i] = 0.0f;
      sp_ddot[i] = 0.0f;
      status |= SMC_STATUS_CLAMPED(i);
    }
  }
  sp[2] = smc_wrap_pi(sp[2]);
  return status;
}

/** The safe command: zero torque, neutral slope, last used setpoint. */
SMC_COLD static void smc_safe_output(const struct smc_ctrl *ctrl, uint32_t status, struct smc_output *out)
{
  memset(out, 0, sizeof(*out));
  for (int i = 0; i < SMC_AXES; i++) {
    out->f[i] = 1.0f;
    out->sp[i] = ctrl->sp_prev_valid ? ctrl->last.sp[i] : 0.0f;
  }
  out->status = status | SMC_STATUS_SAFE;
  out->bad_input_count = ctrl->bad_input_count;
}

/** Bad tick: hold the last valid command, then the safe command (spec 6). */
SMC_COLD static void smc_reject(struct smc_ctrl *ctrl, uint32_t status, struct smc_output *out)
{
  if (ctrl->bad_input_count < UINT32_MAX) {
    ctrl->bad_input_count++;
  }
  if (ctrl->bad_run < UINT32_MAX) {
    ctrl->bad_run++;
  }
  ctrl->arm_mask = SMC_ARM_ALL; /* the state may have jumped: re-arm on recovery */
  ctrl->fb_valid = false;
  if (ctrl->last_valid && ctrl->bad_run <= ctrl->cfg.hold_ticks) {
    *out = ctrl->last;
    out->status = status | SMC_STATUS_HOLD;
    out->bad_input_count = ctrl->bad_input_count;
    /* the estimate is frozen while the command is held, resumed on recovery */
    smc_dob_sync(ctrl, SMC_DOB_SYNC_ANCHOR);
    smc_incr_sync(ctrl, SMC_INCR_SYNC_LAST);
  } else {
    smc_safe_output(ctrl, status, out);
    /* SAFE: nothing the observer knows still holds; restart from zero */
    smc_dob_sync(ctrl, SMC_DOB_SYNC_RESET);
    smc_incr_sync(ctrl, SMC_INCR_SYNC_ZERO);
  }
}

/** The observer's rare ticks, out of line (smc_dob_tick): a law without
 *  observer fading what an observer law left, or the re-anchor of an
 *  observer law (dob_sync: entry, hold, gain, model or law change). */
SMC_COLD static void smc_dob_rare(const struct smc_ctrl *ctrl, const float xdot[SMC_AXES], struct smc_dob dob[SMC_AXES],
                                  float dhat[SMC_AXES])
{
  const struct smc_dob_coeffs *c = ctrl->dob_c;
  if (!ctrl->has_dob) {
    memcpy(dob, ctrl->dob, sizeof ctrl->dob);
    for (int i = 0; i < SMC_AXES; i++) {
      dhat[i] = (dob[i].est != 0.0f) ? smc_dob_fade(&c[i], &dob[i]) : 0.0f;
    }
  } else {
    const bool reset = (ctrl->dob_sync == SMC_DOB_SYNC_RESET);
    for (int i = 0; i < SMC_AXES; i++) {
      smc_dob_anchor(&c[i], &dob[i], reset ? 0.0f : ctrl->dob[i].est, xdot[i]); /* sets every field */
      dhat[i] = dob[i].est;
    }
  }
}

/**
 * The observer's part of a tick, on a working copy dob[] (committed with the
 * rest of the step): an observer law updates from the virtual acceleration
 * realised over the last tick,
 *   a_prev = v_prev + (u_real - u_inv) / J   (u_real: smc_feedback(), else the clamped output last.u),
 * or re-anchors (dob_sync); any other law fades what an observer law left.
 * The law and the sync are tested once per tick, not per axis (issue 11).
 */
static void smc_dob_tick(const struct smc_ctrl *ctrl, const float xdot[SMC_AXES], struct smc_dob dob[SMC_AXES],
                         float dhat[SMC_AXES])
{
  if (!ctrl->has_dob || ctrl->dob_sync != SMC_DOB_SYNC_RUN) {
    smc_dob_rare(ctrl, xdot, dob, dhat);
    return;
  }
  const struct smc_dob_coeffs *c = ctrl->dob_c;
  const float *u_real = ctrl->fb_valid ? ctrl->fb_u : ctrl->last.u;
  /* a loop: unrolled, +252 B of Cortex-A8 .text for -18 host / -27 to
   * -28 Cortex-A8 instructions of the observer laws (docs/PERFORMANCE.md 4.10) */
  SMC_LOOP(SMC_UNROLL_DOB)
  for (int i = 0; i < SMC_AXES; i++) {
    const float a_prev = ctrl->dob_v_prev[i] + (u_real[i] - ctrl->dob_u_inv[i]) * ctrl->dob_inv_j[i];
    dhat[i] = smc_dob_update_to(&c[i], &ctrl->dob[i], &dob[i], xdot[i], a_prev);
  }
}

/** tanh(t / tau_f) of the slope s: exactly 1 once settled (smc_derive_coeffs:
 *  there the kernel returns 1 too), +0 on its arming tick, the kernel between. */
static float smc_slope_th(const struct smc_ctrl *ctrl, const struct smc_slope *s)
{
  if (s->ticks >= ctrl->slope_stop && ctrl->slope_flat) {
    return 1.0f;
  }
  if (s->ticks == 0u) {
    /* the arming tick: t = 0 dt / tau_f = +0 (dt, tau_f > 0), whose kernel
     * tanh is +0 exactly (its odd polynomial: 0 + 0 (0 q)) */
    return 0.0f;
  }
  /* smc_slope_tanh() with the kernel out of line (the same bits; issue 21) */
#if SMC_UNROLL_SLOPE_TANH_CALL
  return smc_tanh_k_call(((float)s->ticks * ctrl->cfg.dt) / ctrl->cfg.gains.tau_f);
#else
  return smc_tanh_k(((float)s->ticks * ctrl->cfg.dt) / ctrl->cfg.gains.tau_f);
#endif
}

/** Slope function and law of every axis: v = law - dhat (spec 4.1-4.3, smc_dob.h). */
static void smc_eval_laws(const struct smc_ctrl *ctrl, struct smc_slope slope[SMC_AXES],
                          const float sp_ddot[SMC_AXES], struct smc_output *o, float v[SMC_AXES])
{
  const struct smc_config *cfg = &ctrl->cfg;
  if (ctrl->has_slope) {
    float th = 0.0f;
    float q = 0.0f;
    /* a loop: unrolled, +232 B of Cortex-A8 .text for -21 host / -23 Cortex-A8
     * instructions of the SVNTSMC laws (docs/PERFORMANCE.md 4.10) */
    SMC_LOOP(SMC_UNROLL_SLOPE)
    for (int i = 0; i < SMC_AXES; i++) {
      /* Axes armed on the same tick (entry, law change: the usual case)
       * share tanh(t / tau_f) and q = (1 - tanh^2) / tau_f. */
      if (i == 0 || slope[i].ticks != slope[i - 1].ticks) {
        th = smc_slope_th(ctrl, &slope[i]);
        q = (1.0f - th * th) / cfg->gains.tau_f;
      }
      smc_slope_eval_q(&slope[i], th, q, &o->f[i], &o->fdot[i]);
    }
  } else {
    for (int i = 0; i < SMC_AXES; i++) {
      o->f[i] = 1.0f;
      o->fdot[i] = 0.0f;
    }
  }
  /* an axis armed this tick has f0 = +0 and so f = +0 here: the law computes
   * its f0 from its own sig(edot)^r (smc_law_eval_arm) */
  const struct smc_law_in lin = { o->e, o->edot, sp_ddot, o->f, o->fdot, slope, &cfg->gains };
  smc_law_axes_inline(ctrl->law_base, cfg->sw, cfg->gains.phi_bl, ctrl->coeffs, &lin, o->sigma, v);
  SMC_LOOP(SMC_UNROLL_VDHAT)
  for (int i = 0; i < SMC_AXES; i++) {
    v[i] -= o->dhat[i]; /* x - (+0) == x bit for bit: the laws without observer are unchanged */
  }
}

/** The observer has work this tick: an observer law, or an estimate left to fade.
 *  Otherwise its state is not touched (the other laws pay three compares). */
static bool smc_dob_live(const struct smc_ctrl *ctrl)
{
  /* est != 0 (either sign of zero is none) for any axis, by the bits of |est| */
  return ctrl->has_dob ||
         (smc_abs_bits(ctrl->dob[0].est) | smc_abs_bits(ctrl->dob[1].est) | smc_abs_bits(ctrl->dob[2].est)) != 0u;
}

#if SMC_UNROLL_COPY_NEON && defined(__GNUC__) && defined(__ARM_NEON)
/** 16 bytes moved through one NEON register (integer lanes: no float
 *  arithmetic, docs/PERFORMANCE.md 3). */
typedef uint32_t smc_words4 __attribute__((vector_size(16)));

/**
 * *dst = *src for the held output. On the Cortex-A8 GCC copies a struct of
 * this size (104 B) with a call to the C library's memcpy, about 70
 * instructions a tick; here six 16-byte NEON loads and stores and two words
 * (the same bytes).
 */
static inline void smc_output_copy(struct smc_output *dst, const struct smc_output *src)
{
  char *d = (char *)dst;
  const char *s = (const char *)src;
  size_t k = 0u;
  SMC_LOOP(SMC_UNROLL_COPY)
  for (int i = 0; i < (int)(sizeof *dst / 16u); i++, k += 16u) {
    smc_words4 w;
    memcpy(&w, s + k, sizeof w);
    memcpy(d + k, &w, sizeof w);
  }
  memcpy(d + k, s + k, sizeof *dst - k);
}
#else
/** *dst = *src for the held output (inline moves on the host). */
static inline void smc_output_copy(struct smc_output *dst, const struct smc_output *src)
{
  *dst = *src;
}
#endif

/** Commit a valid tick: slopes, observer (when live), what the next tick's
 *  observer needs, the held output. */
static void smc_commit(struct smc_ctrl *ctrl, const struct smc_slope slope[SMC_AXES],
                       const struct smc_dob *dob, const float v[SMC_AXES],
                       const float u_inv[SMC_AXES], struct smc_output *o)
{
  if (ctrl->has_slope) {
    /* smc_slope_advance() with its stop tick derived at configuration time */
    const uint32_t stop = ctrl->slope_stop;
    SMC_LOOP(SMC_UNROLL_COMMIT)
    for (int i = 0; i < SMC_AXES; i++) {
      ctrl->slope[i] = slope[i];
      ctrl->slope[i].ticks += (slope[i].ticks < stop) ? 1u : 0u;
    }
  }
  if (dob != NULL) {
    memcpy(ctrl->dob, dob, sizeof ctrl->dob);
    memcpy(ctrl->dob_v_prev, v, sizeof ctrl->dob_v_prev);
    memcpy(ctrl->dob_u_inv, u_inv, sizeof ctrl->dob_u_inv);
  }
  ctrl->dob_sync = SMC_DOB_SYNC_RUN;
  ctrl->incr_sync = SMC_INCR_SYNC_RUN;
  ctrl->fb_valid = false; /* consumed: the next report is of this tick's command */
  ctrl->sp_prev_valid = true;
  ctrl->arm_mask = 0u;
  ctrl->bad_run = 0u;
  o->bad_input_count = ctrl->bad_input_count;
  smc_output_copy(&ctrl->last, o);
  ctrl->last_valid = true;
}

/** Errors of a valid tick (spec section 1): Euler rates from the gyro's body
 *  rates, e and edot, the yaw error wrapped to (-pi, pi]. */
static void smc_errors(const struct smc_input *in, const float sp_dot[SMC_AXES], struct smc_trig *trig,
                       float xdot[SMC_AXES], struct smc_output *o)
{
  smc_trig_from_att_inline(in->att, trig);
  smc_euler_rates_inline(trig, in->rates, xdot);
  SMC_LOOP(SMC_UNROLL_ERRORS)
  for (int i = 0; i < SMC_AXES; i++) {
    o->e[i] = in->att[i] - o->sp[i];
    o->edot[i] = xdot[i] - sp_dot[i];
  }
  o->e[2] = smc_wrap_pi(smc_wrap_pi(in->att[2]) - o->sp[2]); /* yaw error in (-pi, pi] */
}

/**
 * Arming (spec 4.3): on entry, after gain/law changes or bad input, and on
 * a setpoint step larger than the threshold in one tick. Works on the copy
 * slope[] so a numeric fault leaves the committed state untouched. Returns
 * the SMC_STATUS_ARMED bits.
 */
static uint32_t smc_arm(const struct smc_ctrl *ctrl, const struct smc_output *o, struct smc_slope slope[SMC_AXES])
{
  const struct smc_config *cfg = &ctrl->cfg;
  const uint32_t arm = ctrl->sp_prev_valid ? ctrl->arm_mask : SMC_ARM_ALL;
  uint32_t status = 0u;
  /* Only the SVNTSMC laws read the slope, and every law or gain change
   * re-arms every axis (smc_set_law, smc_set_gains), so the other laws
   * neither copy nor arm it: their slope state is never read. */
  const bool has_slope = ctrl->has_slope;
  if (has_slope) {
    memcpy(slope, ctrl->slope, sizeof ctrl->slope);
  }
  /* a loop: unrolled, +264 B of Cortex-A8 .text for -10 host / -22 Cortex-A8
   * instructions every law (docs/PERFORMANCE.md 4.10) */
  SMC_LOOP(SMC_UNROLL_ARM)
  for (int i = 0; i < SMC_AXES; i++) {
    const bool arm_now = ((arm >> i) & 1u) != 0u;
    float step = 0.0f;
    if (!arm_now) {
      step = o->sp[i] - ctrl->last.sp[i];
      if (i == 2) {
        step = smc_wrap_pi(step);
      }
    }
    if (arm_now || fabsf(step) > cfg->arm_threshold) {
      if (has_slope) {
        /* smc_slope_arm() with f0 = +0, which marks the axis: the law
         * computes its f0 from the law's own power (smc_law_eval_arm in
         * smc_surface.h), one power fewer per armed axis */
        slope[i].f0 = 0.0f;
        slope[i].ticks = 0u;
      }
      status |= SMC_STATUS_ARMED(i);
    }
  }
  return status;
}

/** The torque realised on the last tick, for the incremental laws (spec
 *  4.7.2): smc_feedback()'s report, else the core's own clamped command
 *  (the held one after a hold), or zero after a SAFE command or entry. */
static const float *smc_incr_u_real(const struct smc_ctrl *ctrl)
{
  static const float zero[SMC_AXES] = { 0.0f, 0.0f, 0.0f };
  if (ctrl->fb_valid) {
    return ctrl->fb_u;
  }
  return (ctrl->incr_sync == SMC_INCR_SYNC_ZERO) ? zero : ctrl->last.u;
}

/** Clamp every torque to u_max (spec 6): SMC_STATUS_TORQUE_LIMIT or 0. */
static uint32_t smc_clamp_torques(const struct smc_config *cfg, float u[SMC_AXES])
{
  uint32_t status = 0u;
  SMC_LOOP(SMC_UNROLL_TORQUE)
  for (int i = 0; i < SMC_AXES; i++) {
    if (fabsf(u[i]) > cfg->u_max[i]) {
      u[i] = smc_clampf(u[i], -cfg->u_max[i], cfg->u_max[i]);
      status |= SMC_STATUS_TORQUE_LIMIT;
    }
  }
  return status;
}

void smc_step(struct smc_ctrl *ctrl, const struct smc_input *in, struct smc_output *out)
{
  const struct smc_config *cfg = &ctrl->cfg;
  if (!ctrl->configured) {
    smc_safe_output(ctrl, SMC_STATUS_UNCONFIGURED, out);
    return;
  }
  uint32_t status = smc_input_status(ctrl, in);
  if (status != 0u) {
    smc_reject(ctrl, status, out);
    return;
  }

  /* built in place: a rejected tick overwrites all of *out (smc_reject) */
  struct smc_output *o = out;
  float sp_dot[SMC_AXES];
  float sp_ddot[SMC_AXES];
  status = smc_clamp_setpoint(&cfg->limits, in, o->sp, sp_dot, sp_ddot);
  /* Laws act on Euler rates; the gyro gives body rates (spec section 1). */
  struct smc_trig trig;
  float xdot[SMC_AXES];
  smc_errors(in, sp_dot, &trig, xdot, o);
  struct smc_slope slope[SMC_AXES];
  status |= smc_arm(ctrl, o, slope);

  struct smc_dob dob[SMC_AXES];
  const bool dob_live = smc_dob_live(ctrl);
  if (dob_live) {
    smc_dob_tick(ctrl, xdot, dob, o->dhat);
  } else {
    o->dhat[0] = o->dhat[1] = o->dhat[2] = 0.0f;
  }

  float v[SMC_AXES];
  smc_eval_laws(ctrl, slope, sp_ddot, o, v);
  if (ctrl->is_incr) {
    /* spec 4.7: the filters advance in place; a tick rejected below raises
     * incr_sync (smc_reject), so the next valid tick re-anchors them */
    const struct smc_incr_in iin = { in->rates, smc_incr_u_real(ctrl), ctrl->model_c.j, v, trig,
                                     { xdot[0], xdot[1], xdot[2] }, ctrl->incr_sync != SMC_INCR_SYNC_RUN };
    smc_incr_step(&ctrl->incr_c, &ctrl->incr, &iin, o->u);
  } else {
    smc_model_torques_inline(&ctrl->model_c, &trig, xdot, in->omr, v, o->u);
  }

  /* a non-finite estimate makes v and so u non-finite: caught here too */
  if (!smc_all_finite(o->u, SMC_AXES) || !smc_all_finite(o->sigma, SMC_AXES)) {
    smc_reject(ctrl, SMC_STATUS_NUMERIC, out);
    return;
  }
  const float u_inv[SMC_AXES] = { o->u[0], o->u[1], o->u[2] }; /* before the clamp: the observer's */
  o->status = status | smc_clamp_torques(cfg, o->u);
  smc_commit(ctrl, slope, dob_live ? dob : NULL, v, u_inv, o);
}
