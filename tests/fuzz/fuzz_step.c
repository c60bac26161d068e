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
 * @file tests/fuzz/fuzz_step.c
 * @brief libFuzzer harness of the flying code: smc_step() followed by
 *        smc_mixer_run(), fed arbitrary bytes as state, setpoint, gains
 *        (through smc_set_gains), law and switch (through smc_set_law),
 *        model and mixer configuration.
 *
 * Asserted on every tick (CONTROL_SPEC section 6, "bad input, never bad
 * output"): every float the step writes is finite, |u_i| <= u_max_i; every
 * mixer thrust is finite and in [T_min, T_max], every actuator command in
 * [cmd_min, cmd_max]; a refused gain or law change leaves the previous one
 * in force; an accepted gain set passes smc_gains_validate. A violated
 * assertion aborts, which libFuzzer reports as a crash with its input.
 * Built with clang -fsanitize=fuzzer,address,undefined by scripts/fuzz.sh,
 * and with the replay driver (fuzz_replay_main.c) by the normal build.
 */

#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_input.h"
#include "smc_config.h"
#include "smc_controller.h"
#include "smc_mixer.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/** Longest run of ticks per input (keeps each input fast). */
#define FUZZ_STEP_MAX_TICKS 2048

static void fz_require(bool ok, const char *what, int tick)
{
  if (!ok) {
    fprintf(stderr, "fuzz_step: violated at tick %d: %s\n", tick, what);
    abort();
  }
}

static bool finite_n(const float *v, int n)
{
  for (int i = 0; i < n; i++) {
    if (!isfinite(v[i])) {
      return false;
    }
  }
  return true;
}

static void fuzz_gains(struct fz_reader *r, struct smc_gains *g)
{
  const uint8_t mode = fz_u8(r);
  for (int i = 0; i < SMC_AXES; i++) {
    if (mode & 1u) {
      g->axis[i].alpha = (int32_t)fz_u32(r);
      g->axis[i].beta = (int32_t)fz_u32(r);
    } else {
      /* Small integers: valid odd pairs are common, so the laws get exercised. */
      g->axis[i].alpha = (int32_t)(fz_u8(r) % 40u) - 2;
      g->axis[i].beta = (int32_t)(fz_u8(r) % 80u) - 2;
    }
    g->axis[i].xi = fz_float(r, 20.0f);
    g->axis[i].mu = fz_float(r, 50.0f);
    g->axis[i].lambda = fz_float(r, 50.0f);
    g->axis[i].dob_L = fz_float(r, 1200.0f); /* beyond L dt = 2 sometimes */
    g->axis[i].dob_tau = fz_float(r, 1.0f);
    g->axis[i].dob_max = fz_float(r, 500.0f);
  }
  g->phi_bl = fz_float(r, 5.0f);
  g->tau_f = fz_float(r, 5.0f);
  g->f_min = fz_float(r, 2.0f);
  g->f_max = fz_float(r, 50.0f);
  g->incr_wn = fz_float(r, 2000.0f); /* beyond wn dt = pi sometimes */
  g->incr_zeta = fz_float(r, 12.0f);
  g->incr_act_tau = fz_float(r, 0.5f);
}

static void fuzz_model(struct fz_reader *r, struct smc_model *m)
{
  m->m = fz_float(r, 2.0f);
  m->L = fz_float(r, 1.0f);
  m->Jxx = fz_float(r, 0.01f);
  m->Jyy = fz_float(r, 0.01f);
  m->Jzz = fz_float(r, 0.01f);
  m->Jr = fz_float(r, 1e-4f);
  m->kT = fz_float(r, 1e-5f);
  m->kM = fz_float(r, 1e-6f);
  m->c = fz_float(r, 0.2f);
  m->g = fz_float(r, 20.0f);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  struct fz_reader r = { data, size, 0u };
  struct smc_config cfg;
  smc_config_default(&cfg);
  const uint8_t hdr = fz_u8(&r);
  cfg.law = (enum smc_law)(hdr % (unsigned)SMC_LAW_COUNT);
  cfg.sw = (enum smc_switch)((hdr >> 2) & 1u);
  if (hdr & 0x08u) {
    fuzz_model(&r, &cfg.model);
  }
  if (hdr & 0x10u) {
    fuzz_gains(&r, &cfg.gains);
  }
  if (hdr & 0x20u) {
    cfg.hold_ticks = fz_u8(&r);
    for (int i = 0; i < SMC_AXES; i++) {
      cfg.u_max[i] = fz_float(&r, 2.0f);
    }
  }
  static struct smc_ctrl ctrl; /* static: large, and zeroed between inputs by smc_init */
  if (smc_init(&ctrl, &cfg) != SMC_OK) {
    fz_require(smc_config_validate(&cfg) != SMC_OK, "smc_init refused a valid configuration", -1);
    smc_config_default(&cfg);
    cfg.law = (enum smc_law)(hdr % (unsigned)SMC_LAW_COUNT);
    fz_require(smc_init(&ctrl, &cfg) == SMC_OK, "default configuration refused", -1);
  }

  struct smc_mixer_config mixc;
  smc_mixer_config_default(&mixc);
  const uint8_t mhdr = fz_u8(&r);
  mixc.mode = (mhdr & 1u) ? SMC_MIXER_FLIGHT : SMC_MIXER_TESTBED;
  mixc.map = (mhdr & 2u) ? SMC_MAP_THRUST : SMC_MAP_OMEGA;
  if (mhdr & 4u) {
    mixc.T_max = INFINITY;
  }
  if (mhdr & 8u) {
    mixc.T_min = fz_float(&r, 1.0f);
    mixc.T_max = fz_float(&r, 10.0f);
    mixc.T_full = fz_float(&r, 10.0f);
    mixc.L = fz_float(&r, 1.0f);
    mixc.kT = fz_float(&r, 1e-5f);
    mixc.kM = fz_float(&r, 1e-6f);
    mixc.failsafe_u1 = fz_float(&r, 10.0f);
  }
  if (smc_mixer_config_validate(&mixc) != SMC_OK) {
    smc_mixer_config_default(&mixc);
    mixc.mode = (mhdr & 1u) ? SMC_MIXER_FLIGHT : SMC_MIXER_TESTBED;
  }

  smc_enter(&ctrl);
  float omr = 0.0f;
  for (int tick = 0; tick < FUZZ_STEP_MAX_TICKS && fz_left(&r); tick++) {
    const uint8_t op = fz_u8(&r);
    if ((op & 0xE0u) == 0x20u) {
      struct smc_gains g = ctrl.cfg.gains;
      const struct smc_gains before = ctrl.cfg.gains;
      fuzz_gains(&r, &g);
      enum smc_err err = smc_set_gains(&ctrl, &g);
      if (err == SMC_OK) {
        fz_require(smc_gains_validate(&ctrl.cfg.gains) == SMC_OK, "accepted an invalid gain set", tick);
      } else {
        fz_require(memcmp(&before, &ctrl.cfg.gains, sizeof before) == 0,
                   "refused gain set changed the gains", tick);
      }
    } else if ((op & 0xE0u) == 0x40u) {
      const enum smc_law law_before = ctrl.cfg.law;
      const enum smc_switch sw_before = ctrl.cfg.sw;
      const uint8_t b = fz_u8(&r);
      enum smc_err err = smc_set_law(&ctrl, (enum smc_law)(b % (SMC_LAW_COUNT + 2u)), (enum smc_switch)((b >> 4) % 3u));
      if (err != SMC_OK) {
        fz_require(ctrl.cfg.law == law_before && ctrl.cfg.sw == sw_before, "refused law changed the law",
                   tick);
      } else {
        fz_require((int)ctrl.cfg.law < SMC_LAW_COUNT && (int)ctrl.cfg.sw < SMC_SWITCH_COUNT,
                   "accepted an out-of-range law or switch", tick);
      }
    } else if ((op & 0xE0u) == 0x60u) {
      if (op & 1u) {
        smc_enter(&ctrl);
      } else {
        smc_arm_axis(&ctrl, (int)(int8_t)fz_u8(&r));
      }
    } else if (op == 0x80u) {
      struct smc_model m = ctrl.cfg.model;
      fuzz_model(&r, &m);
      (void)smc_set_model(&ctrl, &m);
    }

    struct smc_input in;
    in.att[0] = fz_float(&r, 3.5f);
    in.att[1] = fz_float(&r, 1.7f);
    in.att[2] = fz_float(&r, 7.0f);
    for (int i = 0; i < SMC_AXES; i++) {
      in.rates[i] = fz_float(&r, 60.0f);
      in.sp[i] = fz_float(&r, 2.0f);
      in.sp_dot[i] = fz_float(&r, 10.0f);
      in.sp_ddot[i] = fz_float(&r, 100.0f);
    }
    /* Usually the closed-loop Omr estimate, sometimes an arbitrary one. */
    in.omr = (op & 0x10u) ? fz_float(&r, 2000.0f) : omr;

    struct smc_output out;
    smc_step(&ctrl, &in, &out);
    fz_require(finite_n(out.u, SMC_AXES), "non-finite torque", tick);
    for (int i = 0; i < SMC_AXES; i++) {
      fz_require(fabsf(out.u[i]) <= ctrl.cfg.u_max[i], "torque beyond u_max", tick);
    }
    fz_require(finite_n(out.sigma, SMC_AXES) && finite_n(out.f, SMC_AXES) && finite_n(out.fdot, SMC_AXES),
               "non-finite sigma/f/fdot", tick);
    fz_require(finite_n(out.e, SMC_AXES) && finite_n(out.edot, SMC_AXES) && finite_n(out.sp, SMC_AXES),
               "non-finite e/edot/sp", tick);
    for (int i = 0; i < SMC_AXES; i++) {
      /* a held output repeats the estimate of its tick, whatever dob_max is now */
      fz_require(isfinite(out.dhat[i]) && ((out.status & SMC_STATUS_HOLD) != 0u ||
                                           fabsf(out.dhat[i]) <= ctrl.cfg.gains.axis[i].dob_max),
                 "disturbance estimate not finite or beyond dob_max", tick);
    }

    const float u1_sp = fz_float(&r, 8.0f);
    struct smc_mixer_output mo;
    smc_mixer_run(&mixc, u1_sp, out.u, (out.status & SMC_STATUS_SAFE) != 0u, &mo);
    for (int i = 0; i < SMC_ROTORS; i++) {
      fz_require(isfinite(mo.T[i]) && mo.T[i] >= mixc.T_min && mo.T[i] <= mixc.T_max, "thrust out of range",
                 tick);
      fz_require(isfinite(mo.omega[i]), "non-finite rotor speed", tick);
      fz_require(mo.cmd[i] >= mixc.cmd_min && mo.cmd[i] <= mixc.cmd_max, "command out of range", tick);
    }
    fz_require(finite_n(mo.u, 4) && isfinite(mo.omr), "non-finite achieved torque or Omr", tick);
    omr = mo.omr;
    /* the observer laws' actuator feedback: usually the mixer's, sometimes arbitrary */
    if (op & 0x04u) {
      const float fb[3] = { fz_float(&r, 1e6f), fz_float(&r, 1e6f), fz_float(&r, 1e6f) };
      (void)smc_feedback(&ctrl, fb);
    } else {
      (void)smc_feedback(&ctrl, &mo.u[1]);
    }
  }
  return 0;
}
