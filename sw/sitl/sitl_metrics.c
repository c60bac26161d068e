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
 * @file sitl/sitl_metrics.c
 * @brief The metrics accumulator (sitl_metrics.h): running sums per tick,
 *        the summary at the end, its JSON (docs/SITL.md section 5).
 */

#include "sitl_metrics.h"

#include <math.h>
#include <string.h>

#include "smc_controller.h"

#include "smc_units.h"

static bool is_step(const struct sitl_ref *r)
{
  return r->kind == SITL_REF_STEP && r->amp_deg != 0.0;
}

void sitl_metrics_acc_init(struct sitl_metrics_acc *a, const struct sitl_ref ref[3])
{
  memset(a, 0, sizeof *a);
  for (int i = 0; i < 3; i++) {
    a->ref[i] = ref[i];
    a->last_out[i] = NAN;
    a->over[i] = 0.0;
  }
}

/* Error metrics of one axis at this tick. */
static void axis_tick(struct sitl_metrics_acc *a, const struct sitl_metrics_sample *k, int i)
{
  const struct sitl_ref *ref = &a->ref[i];
  double e = k->eul[i] - k->xd[i];
  const double u = k->u[i];
  if (i == 2) {
    e = smc_wrap_pi_d(e);
  }
  a->sum_e2[i] += e * e;
  if (k->tau_d != NULL) { /* NULL: not computed, the sums of zeros stay +0.0 */
    a->dist_sum[i] += k->tau_d[i];
    if (fabs(k->tau_d[i]) > a->dist_max[i]) {
      a->dist_max[i] = fabs(k->tau_d[i]);
    }
  }
  if (k->t >= 1.0 - 1e-9) {
    if (fabs(e) > a->max_e_1s[i]) {
      a->max_e_1s[i] = fabs(e);
    }
    a->has_1s = true;
  }
  if (is_step(ref) && k->t >= ref->param - 1e-12) {
    const double A = fabs(ref->amp_deg) * SMC_DEG2RAD_D;
    const double s = (ref->amp_deg > 0.0) ? 1.0 : -1.0;
    a->out_at_end[i] = fabs(e) > 0.02 * A;
    if (a->out_at_end[i]) {
      a->last_out[i] = k->t;
    }
    if (s * e > a->over[i]) {
      a->over[i] = s * e;
    }
  }
  a->effort += u * u * SITL_DT;
  if (k->n > 0) {
    const double du = fabs((double)k->u[i] - (double)a->u_prev[i]);
    a->tv += du;
    a->tv_axis[i] += du;
  }
  a->u_prev[i] = k->u[i];
}

void sitl_metrics_acc_tick(struct sitl_metrics_acc *a, const struct sitl_metrics_sample *k)
{
  const bool bad = (k->status & (SMC_STATUS_BAD_STATE | SMC_STATUS_BAD_SETPOINT | SMC_STATUS_NUMERIC)) != 0;
  if (k->saturated) {
    a->sat_ticks += 1.0;
  }
  if (bad && !a->bad_prev && !k->missed) {
    a->bad_events++;
  }
  if (!k->missed) {
    a->bad_prev = bad;
  }
  for (int i = 0; i < 3; i++) {
    axis_tick(a, k, i);
  }
  a->bad_ticks = k->bad_input_count;
  a->n++;
}

/* Step metrics of one axis at the end of the run. */
static void axis_step_metrics(const struct sitl_metrics_acc *a, int i, int rc, struct sitl_axis_metrics *x)
{
  const struct sitl_ref *ref = &a->ref[i];
  if (is_step(ref) && a->n > 0 && (double)(a->n - 1) * SITL_DT >= ref->param - 1e-12) {
    const double A = fabs(ref->amp_deg);
    x->step_deg = A;
    if (a->out_at_end[i] || rc != SITL_RUN_OK) {
      x->settling_time_s = NAN; /* never settled within the run */
    } else if (isnan(a->last_out[i])) {
      x->settling_time_s = 0.0;
    } else {
      x->settling_time_s = a->last_out[i] + SITL_DT - ref->param;
    }
    x->overshoot_pct = a->over[i] * SMC_RAD2DEG_D / A * 100.0;
  } else {
    x->step_deg = NAN;
    x->settling_time_s = NAN;
    x->overshoot_pct = NAN;
  }
}

void sitl_metrics_acc_finish(const struct sitl_metrics_acc *a, const struct sitl_metrics_end *e,
                             struct sitl_metrics *m)
{
  memset(m, 0, sizeof *m);
  for (int i = 0; i < 3; i++) {
    struct sitl_axis_metrics *x = &m->axis[i];
    x->rms_err_deg = (a->n > 0) ? sqrt(a->sum_e2[i] / (double)a->n) * SMC_RAD2DEG_D : (double)NAN;
    x->max_err_after_1s_deg = a->has_1s ? a->max_e_1s[i] * SMC_RAD2DEG_D : (double)NAN;
    x->dist_mean_Nm = (a->n > 0) ? a->dist_sum[i] / (double)a->n : 0.0;
    x->dist_max_abs_Nm = a->dist_max[i];
    axis_step_metrics(a, i, e->rc, x);
  }
  m->control_effort = a->effort;
  m->t_end = (double)a->n * SITL_DT;
  for (int i = 0; i < 3; i++) {
    m->chattering_axis[i] = (m->t_end > 0.0) ? a->tv_axis[i] / m->t_end : 0.0;
  }
  m->chattering = (m->t_end > 0.0) ? a->tv / m->t_end : 0.0;
  m->saturation_time_s = a->sat_ticks * SITL_DT;
  m->bad_input_events = a->bad_events;
  m->bad_input_ticks = a->bad_ticks;
  m->missed_ticks = e->missed_ticks;
  m->diverged = (e->rc == SITL_RUN_DIVERGED);
  m->duration = e->duration;
  m->ticks = a->n;
  m->seed = e->seed;
  snprintf(m->law, sizeof m->law, "%s", e->law);
  snprintf(m->plant, sizeof m->plant, "%s", e->plant);
  if (e->why != NULL) {
    snprintf(m->reason, sizeof m->reason, "%s at t = %.3f s", e->why, (double)e->n * SITL_DT);
  }
}
static void json_num(FILE *fp, const char *key, double v, bool comma)
{
  if (isfinite(v)) {
    fprintf(fp, "\"%s\": %.9g%s", key, v, comma ? ", " : "");
  } else {
    fprintf(fp, "\"%s\": null%s", key, comma ? ", " : "");
  }
}

void sitl_metrics_write_json(const struct sitl_metrics *m, FILE *fp)
{
  static const char *const axis[3] = {"phi", "theta", "psi"};
  fprintf(fp, "{\n  \"law\": \"%s\",\n  \"plant\": \"%s\",\n  \"seed\": %llu,\n", m->law, m->plant,
          (unsigned long long)m->seed);
  fprintf(fp, "  \"duration_s\": %.9g,\n  \"t_end_s\": %.9g,\n  \"ticks\": %llu,\n", m->duration, m->t_end,
          (unsigned long long)m->ticks);
  fprintf(fp, "  \"diverged\": %s,\n", m->diverged ? "true" : "false");
  if (m->reason[0] != '\0') {
    fprintf(fp, "  \"diverged_reason\": \"%s\",\n", m->reason);
  } else {
    fprintf(fp, "  \"diverged_reason\": null,\n");
  }
  for (int i = 0; i < 3; i++) {
    const struct sitl_axis_metrics *x = &m->axis[i];
    fprintf(fp, "  \"%s\": {", axis[i]);
    json_num(fp, "rms_err_deg", x->rms_err_deg, true);
    json_num(fp, "max_err_after_1s_deg", x->max_err_after_1s_deg, true);
    json_num(fp, "step_deg", x->step_deg, true);
    json_num(fp, "settling_time_s", x->settling_time_s, true);
    json_num(fp, "overshoot_pct", x->overshoot_pct, true);
    json_num(fp, "dist_mean_Nm", x->dist_mean_Nm, true);
    json_num(fp, "dist_max_abs_Nm", x->dist_max_abs_Nm, false);
    fprintf(fp, "},\n");
  }
  fprintf(fp, "  ");
  json_num(fp, "control_effort", m->control_effort, false);
  fprintf(fp, ",\n  ");
  json_num(fp, "chattering_index", m->chattering, false);
  fprintf(fp, ",\n  ");
  json_num(fp, "saturation_time_s", m->saturation_time_s, false);
  fprintf(fp, ",\n  \"bad_input_events\": %u,\n  \"bad_input_ticks\": %u,\n  \"missed_ticks\": %u\n}\n",
          (unsigned)m->bad_input_events, (unsigned)m->bad_input_ticks, (unsigned)m->missed_ticks);
}
