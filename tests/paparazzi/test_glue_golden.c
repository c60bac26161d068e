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
 * @file tests/paparazzi/test_glue_golden.c
 * @brief Golden run of the glue and the mixer module, host only: every law,
 *        4000 ticks of seeded state and setpoints (steps, yaw across +-pi,
 *        NaN and Inf setpoints, motors off, on-ground phases); the bits of
 *        every tick's commands, setpoint and derivatives, torques, sigma,
 *        slope, status, motor commands, thrusts, mixer flags and safe count
 *        are hashed (FNV-1a 64) and compared with the committed hash of the
 *        build's airframe configuration (GLUE_GOLDEN_HASH, CMakeLists.txt).
 *        The golden vectors and Monte Carlo tables do not exercise the glue,
 *        its reference model or the mixer module; this does, bit for bit.
 *        A deliberate behaviour change prints the new hash to commit.
 */

#include "test_main.h"

#include <stdio.h>
#include <string.h>

#include "generated/airframe.h"
#include "state.h"
#include "autopilot.h"
#include "modules/actuators/smc_motor_mixing.h"
#include "modules/stabilization/stabilization_attitude_smc.h"

static uint64_t hash = 14695981039346656037ull;

static void mix_u32(uint32_t v)
{
  for (int b = 0; b < 4; b++) {
    hash = (hash ^ ((v >> (8 * b)) & 0xffu)) * 1099511628211ull;
  }
}

static void mix_f(const float *v, int n)
{
  for (int i = 0; i < n; i++) {
    uint32_t u;
    memcpy(&u, &v[i], sizeof(u));
    mix_u32(u);
  }
}

/* xorshift32: inputs from integers only, the same on every host */
static uint32_t rng = 12345u;
static float uniform(float lo, float hi)
{
  rng ^= rng << 13;
  rng ^= rng >> 17;
  rng ^= rng << 5;
  return lo + (hi - lo) * (float)(rng >> 8) * (1.0f / 16777216.0f);
}

static void tick(int n)
{
  shim_state_set(uniform(-0.3f, 0.3f), uniform(-0.2f, 0.2f), uniform(-3.2f, 3.2f),
                 uniform(-1.0f, 1.0f), uniform(-1.0f, 1.0f), uniform(-0.5f, 0.5f));
  shim_set_motors_on(!(n > 1500 && n < 1600));
  struct FloatEulers e = { (n / 300) % 2 ? 0.2f : -0.1f, 0.05f * (float)((n / 170) % 3),
                           (n / 500) % 2 ? 3.1f : -3.1f };
  e.phi = (n > 2500 && n < 2530) ? NAN : e.phi;
  e.theta = (n > 3000 && n < 3100) ? INFINITY : e.theta;
  struct StabilizationSetpoint sp = stab_sp_from_eulers_f(&e);
  struct ThrustSetpoint th = th_sp_from_thrust_i(3000 + (n % 700), THRUST_AXIS_Z);
  int32_t cmd[COMMANDS_NB];
  stabilization_attitude_run(!(n > 1700 && n < 1750), &sp, &th, cmd);
  pprz_t v[COMMANDS_NB];
  for (int k = 0; k < COMMANDS_NB; k++) {
    v[k] = (pprz_t)cmd[k];
    mix_u32((uint32_t)cmd[k]);
  }
  smc_motor_mixing_run(autopilot_get_motors_on(), v);
  const struct StabilizationSmc *s = &stabilization_smc;
  mix_u32(s->out.status);
  mix_f(s->in.sp, SMC_AXES);
  mix_f(s->in.sp_dot, SMC_AXES);
  mix_f(s->in.sp_ddot, SMC_AXES);
  mix_f(s->out.u, SMC_AXES);
  mix_f(s->out.sigma, SMC_AXES);
  mix_f(s->out.f, SMC_AXES);
  for (int i = 0; i < SMC_MOTOR_MIXING_NB_MOTOR; i++) {
    mix_u32((uint32_t)smc_motor_mixing.commands[i]);
  }
  mix_f(smc_motor_mixing.out.T, SMC_MOTOR_MIXING_NB_MOTOR);
  mix_u32(smc_motor_mixing.out.flags);
  mix_u32(smc_motor_mixing.nb_safe);
}

/* the laws the hashes cover: the seven of enum smc_law when they were made
 * (a law added later leaves them as they are) */
#define GOLDEN_LAWS 7

START_TEST(glue_and_mixer_bit_for_bit)
{
  uint32_t safe_ticks = 0;
  ck_assert_int_ge(SMC_LAW_COUNT, GOLDEN_LAWS);
  for (int law = 0; law < GOLDEN_LAWS; law++) {
    stabilization_attitude_init();
    smc_motor_mixing_init();
    stabilization_attitude_smc_set_law((float)law);
    ck_assert_uint_eq(stabilization_smc.settings_refused, 0u);
    shim_set_motors_on(true);
    stabilization_attitude_enter();
    for (int n = 0; n < 4000; n++) {
      tick(n);
    }
    safe_ticks += smc_motor_mixing.nb_safe;
  }
  /* the run reaches the safe command and the mixer's safe thrust */
  ck_assert_uint_gt(safe_ticks, 0u);
  printf("glue golden: hash 0x%016llx, expected 0x%016llx (%u safe mixer ticks)\n",
         (unsigned long long)hash, (unsigned long long)GLUE_GOLDEN_HASH, safe_ticks);
  ck_assert_msg(hash == GLUE_GOLDEN_HASH, "glue output changed: hash 0x%016llx; if the change is meant, "
                "commit this value as GLUE_GOLDEN_HASH in tests/paparazzi/CMakeLists.txt",
                (unsigned long long)hash);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("pprz_glue_golden");
  TCase *tc = tcase_create("glue_golden");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, glue_and_mixer_bit_for_bit);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
