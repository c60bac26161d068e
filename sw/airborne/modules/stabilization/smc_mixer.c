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
 * @file modules/stabilization/smc_mixer.c
 * @brief Quadrotor mixer with minimum-thrust collective and priority
 *        desaturation (CONTROL_SPEC section 5, paper Eqs. 7, 36-38).
 */

#include "smc_mixer.h"
#include "smc_defaults.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

/** Requests beyond this magnitude (N, N m) are not physical: safe command. */
#define SMC_MIXER_INPUT_MAX 1e6f

/** sqrt(2) / 2 */
#define SMC_SQRT1_2 0.70710678118654752f

/** The mixer's rows of smc_params_setup.def (MIX column M(member)): where
 *  each member is, and its row. */
struct smc_mixer_row {
  uint16_t off; ///< offset in struct smc_mixer_config
  uint8_t id;   ///< enum smc_setup_id
};

#define SMC_MIX_EAT(...)
#define SMC_MIX_ROW_M(mem) { (uint16_t)offsetof(struct smc_mixer_config, mem), SMC_MIX_ROW_ID
#define SMC_MIX_ROW_ID(name) (uint8_t)SMC_SETUP_##name },
#define SMC_MIX_ROW_NO SMC_MIX_EAT

static const struct smc_mixer_row smc_mixer_rows[] = {
#define SMC_SETUP(name, af, type, unit, def, lo, hi, bounds, err, cfg, mix, ...) SMC_MIX_ROW_##mix(name)
#include "smc_params_setup.def"
#undef SMC_SETUP
};

#define SMC_MIX_NROWS (sizeof smc_mixer_rows / sizeof smc_mixer_rows[0])

/* Row r's value in c as a float (the mode as its number). */
static float smc_mixer_row_value(const struct smc_mixer_config *c, const struct smc_mixer_row *r)
{
  const char *at = (const char *)c + r->off;
  if (smc_setup_params[r->id].type == SMC_ST_MIXER) {
    enum smc_mixer_mode m;
    memcpy(&m, at, sizeof m);
    return (float)m;
  }
  float v;
  memcpy(&v, at, sizeof v);
  return v;
}

SMC_COLD void smc_mixer_config_default(struct smc_mixer_config *c)
{
  /* the rows: mode, L, kT, kM, T_min, T_max, failsafe_u1 (ctrl.thrust) */
  for (size_t i = 0; i < SMC_MIX_NROWS; i++) {
    const struct smc_setup_def *p = &smc_setup_params[smc_mixer_rows[i].id];
    char *at = (char *)c + smc_mixer_rows[i].off;
    if (p->type == SMC_ST_MIXER) {
      const enum smc_mixer_mode m = (enum smc_mixer_mode)(int)p->def;
      memcpy(at, &m, sizeof m);
    } else {
      memcpy(at, &p->def, sizeof p->def);
    }
  }
  /* the mixer's own */
  c->map = SMC_MAP_OMEGA;
  c->T_full = smc_setup_params[SMC_SETUP_T_max].def;
  c->cmd_min = 0;
  c->cmd_max = 9600; /* MAX_PPRZ */
}

/* The ranges of the mixer's rows whose code is in [first, last], in code
 * order (rows of one code in row order). */
static enum smc_err smc_mixer_rows_check(const struct smc_mixer_config *c, enum smc_err first, enum smc_err last)
{
  for (int e = (int)first; e <= (int)last; e++) {
    for (size_t i = 0; i < SMC_MIX_NROWS; i++) {
      const enum smc_setup_id id = (enum smc_setup_id)smc_mixer_rows[i].id;
      if (smc_setup_params[id].err == e && !smc_setup_ok(id, smc_mixer_row_value(c, &smc_mixer_rows[i]))) {
        return (enum smc_err)e;
      }
    }
  }
  return SMC_OK;
}

SMC_COLD enum smc_err smc_mixer_config_validate(const struct smc_mixer_config *c)
{
  if (c == NULL) {
    return SMC_ERR_NULL;
  }
  if ((int)c->mode < 0 || c->mode >= SMC_MIXER_MODE_COUNT || (int)c->map < 0 || c->map >= SMC_MAP_COUNT) {
    return SMC_ERR_MIXER_MODE;
  }
  /* the rows (smc_params_setup.def): L, kT and kM, then T_min, T_max (+inf
   * allowed: no upper limit) and the collective; then T_min < T_max */
  const enum smc_err e = smc_mixer_rows_check(c, SMC_ERR_MODEL_ARM, SMC_ERR_MIXER_THRUST);
  if (e != SMC_OK) {
    return e;
  }
  if (!(c->T_max > c->T_min)) {
    return SMC_ERR_MIXER_THRUST;
  }
  if (!(isfinite(c->T_full) && c->T_full > c->T_min && c->cmd_min < c->cmd_max)) {
    return SMC_ERR_MIXER_MAP;
  }
  /* Every derived constant must be finite too: a finite kT and kM can still
   * have a ratio that overflows float (then 0 * inf = NaN in Eq. 7). The
   * worst rotor thrust is bounded by the input clamp of smc_mixer_run.
   * The full-scale rotor speed must also be nonzero: a denormal T_full over
   * a huge kT underflows sqrtf(T_full/kT) to 0 and the omega map to 0/0. */
  const float a = 1.41421356237309505f / (4.0f * c->L);
  const float b = c->kT / (4.0f * c->kM);
  const float t_worst = c->T_min + SMC_MIXER_INPUT_MAX * (0.25f + 2.0f * a + b);
  const float t_top = isfinite(c->T_max) ? c->T_max : t_worst;
  const float omega_full = sqrtf(c->T_full / c->kT);
  if (!(isfinite(a) && isfinite(b) && isfinite(c->kM / c->kT) && isfinite(sqrtf(t_top / c->kT)) &&
        isfinite(omega_full) && omega_full > 0.0f && isfinite(SMC_SQRT1_2 * c->L * t_worst))) {
    return SMC_ERR_MIXER_SCALE;
  }
  return SMC_OK;
}

static float smc_max4(const float x[4])
{
  float m = x[0];
  for (int i = 1; i < SMC_ROTORS; i++) {
    m = (x[i] > m) ? x[i] : m;
  }
  return m;
}

static float smc_min4(const float x[4])
{
  float m = x[0];
  for (int i = 1; i < SMC_ROTORS; i++) {
    m = (x[i] < m) ? x[i] : m;
  }
  return m;
}

/** Largest s in [0, 1] with spread(rp + s y) <= room, given spread(rp) <= room.
 *  spread is the max minus the min over rotors; each pair (i, j) gives one
 *  linear constraint (rp_i - rp_j) + s (y_i - y_j) <= room. */
static float smc_yaw_room(const float rp[4], const float y[4], float room)
{
  float s = 1.0f;
  for (int i = 0; i < SMC_ROTORS; i++) {
    for (int j = 0; j < SMC_ROTORS; j++) {
      const float dy = y[i] - y[j];
      if (dy > 0.0f) {
        const float lim = (room - (rp[i] - rp[j])) / dy;
        s = (lim < s) ? lim : s;
      }
    }
  }
  return (s > 0.0f) ? s : 0.0f;
}

/** The roll/pitch and yaw parts of the differential thrusts (Eqs. 36-37):
 *  a = sqrt(2) / (4 L), b = kT / (4 kM). */
static inline void smc_mixer_split(float a, float b, const float tau[3], float rp[4], float y[4])
{
  rp[0] = a * tau[0] - a * tau[1];
  rp[1] = -a * tau[0] - a * tau[1];
  rp[2] = -a * tau[0] + a * tau[1];
  rp[3] = a * tau[0] + a * tau[1];
  y[0] = b * tau[2];
  y[1] = -b * tau[2];
  y[2] = b * tau[2];
  y[3] = -b * tau[2];
}

/** Yaw first, then roll and pitch together, reduced until the spread of
 *  ub = rp_scale rp + yaw_scale y fits in room (spec 5); the flags raised. */
static uint32_t smc_mixer_desaturate(const float rp[4], const float y[4], float room, float ub[4],
                                     float *yaw_scale, float *rp_scale)
{
  uint32_t flags;
  const float rp_spread = smc_max4(rp) - smc_min4(rp);
  if (rp_spread > room) {
    *yaw_scale = 0.0f;
    *rp_scale = room / rp_spread;
    flags = SMC_MIX_YAW_REDUCED | SMC_MIX_RP_REDUCED;
  } else {
    *yaw_scale = smc_yaw_room(rp, y, room);
    flags = SMC_MIX_YAW_REDUCED;
  }
  for (int i = 0; i < SMC_ROTORS; i++) {
    ub[i] = *rp_scale * rp[i] + *yaw_scale * y[i];
  }
  return flags;
}

/** floorf(y) as an int32 for y inside the int32 range (the command band):
 *  truncation, one down for negative non-integers; no libm call. */
static inline int32_t smc_floor_i32(float y)
{
  const int32_t i = (int32_t)y;
  return ((float)i > y) ? i - 1 : i;
}

/** Rotor speeds, achieved u1..u4 (Eq. 7), Omr and commands from out->T.
 *  The configuration is read into locals first: the stores through out
 *  could alias *c, which would make every rotor reload it. */
static void smc_mixer_finish(const struct smc_mixer_config *c, struct smc_mixer_output *out)
{
  const float *T = out->T;
  const float lk = SMC_SQRT1_2 * c->L;
  const float kt = c->kT;
  const float km_kt = c->kM / kt;
  const float t_full = c->T_full;
  const bool thrust_map = (c->map == SMC_MAP_THRUST);
  const float cmin = (float)c->cmd_min;
  const float cmax = (float)c->cmd_max;
  /* cmd + 0.5 >= cmd_min + 0.5 > 0: truncation is floorf */
  const bool nonneg = (c->cmd_min >= 0);
  const float span = cmax - cmin;
  const float omega_full = sqrtf(t_full / kt);
  out->u[0] = T[0] + T[1] + T[2] + T[3];
  out->u[1] = lk * (T[0] - T[1] - T[2] + T[3]);
  out->u[2] = lk * (-T[0] - T[1] + T[2] + T[3]);
  out->u[3] = km_kt * (T[0] - T[1] + T[2] - T[3]);
  float *omega = out->omega; /* in place: no local copy to move */
  /* unrolled on the Cortex-A8 only (smc_unroll.h, docs/PERFORMANCE.md 4.10) */
  SMC_LOOP(SMC_UNROLL_MIX_OMEGA)
  for (int i = 0; i < SMC_ROTORS; i++) {
    omega[i] = sqrtf(T[i] / kt);
  }
  /* the map and the rounding chosen once, not per rotor: x = T / T_full or omega / omega_full */
  const float *mapped = thrust_map ? T : omega;
  const float full = thrust_map ? t_full : omega_full;
  /* these two loops: unrolled, +320 B of Cortex-A8 .text for -19 instructions
   * there, +26 on the host (docs/PERFORMANCE.md 4.10) */
  if (nonneg) {
    SMC_LOOP(SMC_UNROLL_MIX_CMD)
    for (int i = 0; i < SMC_ROTORS; i++) {
      /* x >= cmin already: T >= T_min >= 0 (its row's range), so mapped / full
       * >= 0 (or -0) and cmin + span (mapped / full) rounds to at least cmin
       * (never NaN: T is finite, full > 0, smc_mixer_config_validate); the
       * clamp's lower half could never act, only the upper one is kept */
      const float x = cmin + span * (mapped[i] / full);
      out->cmd[i] = (int32_t)(((x > cmax) ? cmax : x) + 0.5f);
    }
  } else {
    SMC_LOOP(SMC_UNROLL_MIX_CMD)
    for (int i = 0; i < SMC_ROTORS; i++) {
      out->cmd[i] = smc_floor_i32(smc_clampf(cmin + span * (mapped[i] / full), cmin, cmax) + 0.5f);
    }
  }
  out->omr = omega[0] - omega[1] + omega[2] - omega[3];
}

SMC_COLD static void smc_mixer_safe(const struct smc_mixer_config *c, uint32_t flags, struct smc_mixer_output *out)
{
  const float t = (c->mode == SMC_MIXER_TESTBED) ? c->T_min
                  : smc_clampf(0.25f * c->failsafe_u1, c->T_min, c->T_max);
  for (int i = 0; i < SMC_ROTORS; i++) {
    out->T[i] = t;
  }
  out->yaw_scale = 0.0f;
  out->rp_scale = 0.0f;
  out->flags = flags | SMC_MIX_SAFE;
  smc_mixer_finish(c, out);
}

void smc_mixer_run(const struct smc_mixer_config *c, float u1_sp, const float tau[3], bool safe,
                   struct smc_mixer_output *out)
{
  const bool use_u1 = (c->mode == SMC_MIXER_FLIGHT);
  /* |x| <= 1e6 is false for NaN and Inf too: one comparison a value
   * (smc_abs_bits, smc_math.h), one test for all */
  const uint32_t lim = smc_abs_bits(SMC_MIXER_INPUT_MAX);
  const uint32_t d = (lim - smc_abs_bits(tau[0])) | (lim - smc_abs_bits(tau[1])) | (lim - smc_abs_bits(tau[2])) |
                     (use_u1 ? (lim - smc_abs_bits(u1_sp)) : 0u);
  const bool bad = !smc_bits_ok(d);
  if (bad || safe) {
    memset(out, 0, sizeof(*out));
    smc_mixer_safe(c, bad ? SMC_MIX_BAD_INPUT : 0u, out);
    return;
  }

  /* Eqs. 36-37: differential thrusts, split into the roll/pitch part and
   * the yaw part so that each can be given up separately. */
  const float a = 1.41421356237309505f / (4.0f * c->L);
  const float b = c->kT / (4.0f * c->kM);
  float rp[4];
  float y[4];
  smc_mixer_split(a, b, tau, rp, y);
  SMC_LOOP(SMC_UNROLL_MIX_UBAR)
  for (int i = 0; i < SMC_ROTORS; i++) {
    out->ubar[i] = rp[i] + y[i];
  }

  /* Desaturation (spec 5): collective first, then yaw, then roll and pitch
   * together. room is the thrust band every rotor must fit in. */
  const float room = c->T_max - c->T_min;
  float yaw_scale = 1.0f;
  float rp_scale = 1.0f;
  uint32_t flags = 0u;
  /* no desaturation (the usual tick): ub = 1 rp + 1 y = ubar bit for bit,
   * so its extremes are ubar's */
  float ub_min = smc_min4(out->ubar);
  float ub_max = smc_max4(out->ubar);
  float ub[4] = { out->ubar[0], out->ubar[1], out->ubar[2], out->ubar[3] };
  if (ub_max - ub_min > room) {
    /* rp and y again, the same operations (the usual tick keeps them in
     * registers and never stores them) */
    float rp_d[4];
    float y_d[4];
    smc_mixer_split(a, b, tau, rp_d, y_d);
    flags |= smc_mixer_desaturate(rp_d, y_d, room, ub, &yaw_scale, &rp_scale);
    ub_min = smc_min4(ub);
    ub_max = smc_max4(ub);
  }
  const float lo = c->T_min - ub_min; /* least collective per rotor */
  const float hi = c->T_max - ub_max; /* largest (may be +inf) */
  float coll;
  if (use_u1) {
    const float req = 0.25f * u1_sp;
    coll = smc_clampf(req, lo, (hi > lo) ? hi : lo);
    if (coll != req) {
      flags |= SMC_MIX_COLLECTIVE_MOVED;
    }
  } else {
    coll = lo; /* Eq. 38: u1 = 4 (T_min - min ubar) */
  }
  /* a loop: unrolled, +120 B of Cortex-A8 .text for -15 instructions there,
   * +13 on the host (docs/PERFORMANCE.md 4.10) */
  SMC_LOOP(SMC_UNROLL_MIX_TCLAMP)
  for (int i = 0; i < SMC_ROTORS; i++) {
    /* the final clamp only removes rounding of the band arithmetic */
    out->T[i] = smc_clampf(coll + ub[i], c->T_min, c->T_max);
  }
  if (!smc_all_finite(out->T, SMC_ROTORS)) {
    smc_mixer_safe(c, SMC_MIX_BAD_INPUT, out);
    return;
  }
  out->yaw_scale = yaw_scale;
  out->rp_scale = rp_scale;
  out->flags = flags;
  smc_mixer_finish(c, out);
}
