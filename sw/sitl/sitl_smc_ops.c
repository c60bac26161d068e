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
 * @file sitl/sitl_smc_ops.c
 * @brief The sliding-mode laws as SITL controllers: the airborne core
 *        (smc_controller.h) unchanged, one ops per core law.
 */

#include "sitl_controller_ops.h"

#include <stdio.h>
#include <stdlib.h>

struct sitl_smc {
  struct smc_ctrl core;
};

/* The core on the setup's configuration (validated there), flying law. */
static void *smc_create_law(const struct smc_config *core, enum smc_law law, char *err, size_t errlen)
{
  struct smc_config cfg = *core;
  struct sitl_smc *s;
  enum smc_err e;
  cfg.law = law;
  s = calloc(1, sizeof *s);
  if (s == NULL) {
    snprintf(err, errlen, "out of memory");
    return NULL;
  }
  e = smc_init(&s->core, &cfg); /* the core's own guard: refuses nothing the setup accepted */
  if (e != SMC_OK) {
    snprintf(err, errlen, "ctrl: configuration refused by the core: %s", smc_err_str(e));
    free(s);
    return NULL;
  }
  return s;
}

static void smc_feedback_op(void *self, const float u_real[3])
{
  (void)smc_feedback(&((struct sitl_smc *)self)->core, u_real); /* refused: the core uses its own command */
}

static void smc_enter_op(void *self)
{
  smc_enter(&((struct sitl_smc *)self)->core);
}

static void smc_step_op(void *self, const struct smc_input *in, struct sitl_ctrl_out *out)
{
  struct smc_output o;
  smc_step(&((struct sitl_smc *)self)->core, in, &o);
  for (int i = 0; i < 3; i++) {
    out->u[i] = o.u[i];
    out->sigma[i] = o.sigma[i];
    out->f[i] = o.f[i];
  }
  out->status = o.status;
  out->bad_input_count = o.bad_input_count;
  out->safe = (o.status & SMC_STATUS_SAFE) != 0;
}

static void smc_destroy_op(void *self)
{
  free(self);
}

/* One ops per core law, differing only in the law they create. Every core
 * law takes the mixer's realised torques (the observer and incremental laws use them). */
#define SITL_SMC_OPS(ops, law)                                                       \
  static void *ops##_create(const struct sitl_scenario *sc, const struct smc_config *core, char *err, \
                            size_t errlen)                                           \
  {                                                                                  \
    (void)sc;                                                                        \
    return smc_create_law(core, law, err, errlen);                                   \
  }                                                                                  \
  const struct sitl_controller_ops ops = { ops##_create, smc_enter_op, smc_step_op,  \
                                           smc_destroy_op, smc_feedback_op }
/* Every core law's ops: (ops, law), one row each. */
#define SITL_SMC_LAWS(X)                  \
  X(sitl_smc_ops, SMC_LAW_SMC)             \
  X(sitl_ntsmc_ops, SMC_LAW_NTSMC)         \
  X(sitl_svntsmc_ops, SMC_LAW_SVNTSMC)     \
  X(sitl_svntsmc_fa_ops, SMC_LAW_SVNTSMC_FA) \
  X(sitl_ntsmc_dob_ops, SMC_LAW_NTSMC_DOB) \
  X(sitl_svntsmc_dob_ops, SMC_LAW_SVNTSMC_DOB) \
  X(sitl_smc_dob_ops, SMC_LAW_SMC_DOB)     \
  X(sitl_ismc_ops, SMC_LAW_ISMC)           \
  X(sitl_intsmc_ops, SMC_LAW_INTSMC)
#define SITL_SMC_DEFINE(ops, law) SITL_SMC_OPS(ops, law);
SITL_SMC_LAWS(SITL_SMC_DEFINE)
#undef SITL_SMC_DEFINE
#undef SITL_SMC_OPS

bool sitl_ops_core_law(const struct sitl_controller_ops *ops, enum smc_law *law)
{
#define SITL_SMC_MATCH(o, l) \
  if (ops == &o) {          \
    *law = l;               \
    return true;            \
  }
  SITL_SMC_LAWS(SITL_SMC_MATCH)
#undef SITL_SMC_MATCH
  return false;
}
#undef SITL_SMC_LAWS
