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
 * @file sitl/sitl_scenario_ref.c
 * @brief Axis references const:A, step:A@T0, sine:A@F (docs/spec/SITL_INTERFACE.md
 *        "References"): evaluation, parsing, text.
 */

#include "sitl_scenario.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "sitl_scenario_keys.h"

#include "smc_units.h"

void sitl_ref_eval(const struct sitl_ref *r, double t, double *x, double *xdot, double *xddot)
{
  double a = r->amp_deg * SMC_DEG2RAD_D;
  double vx = 0.0, vd = 0.0, vdd = 0.0;
  switch (r->kind) {
    case SITL_REF_CONST:
      vx = a;
      break;
    case SITL_REF_STEP:
      vx = (t >= r->param) ? a : 0.0;
      break;
    case SITL_REF_SINE: {
      double w = 2.0 * SMC_PI_D * r->param;
      vx = a * sin(w * t);
      vd = a * w * cos(w * t);
      vdd = -a * w * w * sin(w * t);
      break;
    }
  }
  *x = vx;
  *xdot = vd;
  *xddot = vdd;
}


int sitl_ref_parse(struct sitl_ref *r, const char *text, char *err, size_t errlen)
{
  char buf[128];
  char *colon, *at;
  double a = 0.0, p = 0.0;
  size_t n = strlen(text);
  if (n >= sizeof buf) {
    snprintf(err, errlen, "reference too long");
    return 1;
  }
  memcpy(buf, text, n + 1);
  colon = strchr(buf, ':');
  if (colon == NULL) {
    snprintf(err, errlen, "expected const:A, step:A@T0 or sine:A@F");
    return 1;
  }
  *colon = '\0';
  at = strchr(colon + 1, '@');
  if (strcmp(buf, "const") == 0) {
    if (at != NULL || !sitl_parse_double(colon + 1, false, &a)) {
      snprintf(err, errlen, "const:A needs one finite number A (deg)");
      return 1;
    }
    r->kind = SITL_REF_CONST;
  } else if (strcmp(buf, "step") == 0 || strcmp(buf, "sine") == 0) {
    bool step = (buf[1] == 't');
    if (at == NULL) {
      snprintf(err, errlen, step ? "step:A@T0 needs '@T0'" : "sine:A@F needs '@F'");
      return 1;
    }
    *at = '\0';
    if (!sitl_parse_double(colon + 1, false, &a) || !sitl_parse_double(at + 1, false, &p)) {
      snprintf(err, errlen, step ? "step:A@T0 needs finite numbers A (deg) and T0 (s)"
                                 : "sine:A@F needs finite numbers A (deg) and F (Hz)");
      return 1;
    }
    if (step && p < 0.0) {
      snprintf(err, errlen, "step time T0 must be >= 0");
      return 1;
    }
    if (!step && (p < 0.0 || p > 250.0)) {
      snprintf(err, errlen, "sine frequency F must be in [0, 250] Hz (Nyquist at 500 Hz)");
      return 1;
    }
    r->kind = step ? SITL_REF_STEP : SITL_REF_SINE;
  } else {
    snprintf(err, errlen, "unknown reference kind (expected const, step or sine)");
    return 1;
  }
  if (fabs(a) > 180.0) {
    snprintf(err, errlen, "amplitude must be within +-180 deg");
    return 1;
  }
  r->amp_deg = a;
  r->param = p;
  return 0;
}

void sitl_ref_format(const struct sitl_ref *r, char *buf, size_t len)
{
  char a[40], p[40];
  switch (r->kind) {
    case SITL_REF_STEP:
      sitl_fmt_double(r->amp_deg, a, sizeof a);
      sitl_fmt_double(r->param, p, sizeof p);
      snprintf(buf, len, "step:%s@%s", a, p);
      break;
    case SITL_REF_SINE:
      sitl_fmt_double(r->amp_deg, a, sizeof a);
      sitl_fmt_double(r->param, p, sizeof p);
      snprintf(buf, len, "sine:%s@%s", a, p);
      break;
    case SITL_REF_CONST:
    default:
      sitl_fmt_double(r->amp_deg, a, sizeof a);
      snprintf(buf, len, "const:%s", a);
      break;
  }
}
