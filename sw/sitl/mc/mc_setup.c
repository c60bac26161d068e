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
 * @file sw/sitl/mc/mc_setup.c
 * @brief The campaign from the command line: scenario (with mc.laws), --set
 *        overrides, laws, shard slice, and every refusal BEFORE any run: the
 *        nominal configuration of each law goes through smc_sitl's checks
 *        (sitl_preflight, naming the key), the drawn plant of each run
 *        through the run's own setup (sitl_run_check), so a refused
 *        configuration is reported once, up front, never counted as a run.
 */

#define _POSIX_C_SOURCE 200809L

#include <stdlib.h>
#include <string.h>

#include "mc.h"
#include "sitl_preflight.h"

/** Parse a comma-separated list of law names into c->laws; 0 ok. */
static int mc_parse_laws(struct mc_campaign *c, const char *list, char *err, size_t errlen)
{
  char buf[512];
  snprintf(buf, sizeof buf, "%s", list);
  c->nlaws = 0;
  char *save = NULL;
  for (char *tok = strtok_r(buf, ", \t\r", &save); tok != NULL; tok = strtok_r(NULL, ", \t\r", &save)) {
    const struct sitl_controller *ops = sitl_controller_find(tok);
    if (ops == NULL) {
      char names[256];
      sitl_controller_names(names, sizeof names);
      snprintf(err, errlen, "mc.laws: unknown law '%s' (valid: %s)", tok, names);
      return 1;
    }
    for (int k = 0; k < c->nlaws; k++) {
      if (c->laws[k] == ops) {
        snprintf(err, errlen, "mc.laws: law '%s' listed twice", tok);
        return 1;
      }
    }
    if (c->nlaws == MC_MAX_LAWS) {
      snprintf(err, errlen, "mc.laws: more than %d laws", MC_MAX_LAWS);
      return 1;
    }
    c->laws[c->nlaws++] = ops;
  }
  if (c->nlaws == 0) {
    snprintf(err, errlen, "mc.laws: empty list");
    return 1;
  }
  return 0;
}

/* Take "laws = ..." out of [mc] (blanked, so line numbers stay right). */
static void take_laws(char *text, char *laws, size_t lawslen)
{
  int in_mc = 0;
  for (char *line = text; line != NULL && *line != '\0';) {
    char *eol = strchr(line, '\n');
    char *p = line;
    while (*p == ' ' || *p == '\t') {
      p++;
    }
    if (*p == '[') {
      char name[32] = "";
      sscanf(p, "[%31[^]]", name);
      in_mc = (strcmp(name, "mc") == 0);
    } else if (in_mc && strncmp(p, "laws", 4u) == 0 && (p[4] == ' ' || p[4] == '\t' || p[4] == '=')) {
      char *eq = strchr(p, '=');
      if (eq != NULL && (eol == NULL || eq < eol)) {
        size_t n = (eol != NULL) ? (size_t)(eol - (eq + 1)) : strlen(eq + 1);
        char val[512];
        n = (n >= sizeof val) ? sizeof val - 1u : n;
        memcpy(val, eq + 1, n);
        val[n] = '\0';
        char *hash = strpbrk(val, "#;");
        if (hash != NULL) {
          *hash = '\0';
        }
        snprintf(laws, lawslen, "%s", val);
        for (char *q = line; q != eol && *q != '\0'; q++) {
          *q = ' ';
        }
      }
    }
    line = (eol != NULL) ? eol + 1 : NULL;
  }
}

/**
 * Load the scenario file, taking out the one key the scenario parser does
 * not know, mc.laws (a string list); errors are reported against FILE.
 */
static int mc_load_scenario(struct sitl_scenario *sc, struct sitl_sources *src, const char *path, char *laws,
                            size_t lawslen, char *err, size_t errlen)
{
  char msg[MC_ERR_LEN / 2];
  char *text = sitl_scenario_read_text(path, msg, sizeof msg); /* refuses directories, read errors */
  if (text == NULL) {
    snprintf(err, errlen, "--scenario %s: cannot read it: %s", path, msg);
    return 1;
  }
  take_laws(text, laws, lawslen);
  const int rc = sitl_scenario_load_text_src(sc, src, path, text, err, errlen);
  free(text);
  return rc;
}

/* --set overrides (mc.laws among them); @return 0 or 1 with err. */
static int apply_sets(const struct mc_opts *o, struct mc_campaign *c, struct sitl_sources *src, char *laws,
                      size_t lawslen, char *err, size_t errlen)
{
  for (int s = 0; s < o->nsets; s++) {
    if (strncmp(o->sets[s], "mc.laws=", 8u) == 0) {
      snprintf(laws, lawslen, "%s", o->sets[s] + 8);
      continue;
    }
    char msg[MC_ERR_LEN / 2];
    if (sitl_scenario_set_src(&c->base, src, o->sets[s], msg, sizeof msg) != 0) {
      /* the parser's message may already name --set */
      snprintf(err, errlen, "%s%s", strncmp(msg, "--set", 5u) == 0 ? "" : "--set: ", msg);
      return 1;
    }
  }
  return 0;
}

static void default_laws(char *laws, size_t left)
{
  char *p = laws;
  for (size_t k = 0; k < sitl_controller_count() && k < MC_MAX_LAWS; k++) {
    const int n = snprintf(p, left, "%s%s", k ? "," : "", sitl_controller_at(k)->name);
    if (n < 0 || (size_t)n >= left) {
      break;
    }
    p += n;
    left -= (size_t)n;
  }
}

/* The --set list for the report ("a.b=1 c.d=2", ';' -> ','). */
static void report_sets(const struct mc_opts *o, char *buf, size_t len)
{
  size_t used = 0u;
  buf[0] = '\0';
  for (int s = 0; s < o->nsets && used + 1u < len; s++) {
    const int n = snprintf(buf + used, len - used, "%s%s", s ? " " : "", o->sets[s]);
    if (n < 0) {
      break;
    }
    used += (size_t)n;
    used = (used >= len) ? len - 1u : used;
  }
  for (char *q = buf; *q != '\0'; q++) {
    *q = (*q == ';') ? ',' : *q;
  }
}

/* Every drawn variant of this shard, through the run's own setup (every law
 * on the nominal scenario was checked by preflight_laws already; the draws
 * change the plant, not the controllers). */
static int check_configs(const struct mc_campaign *c, char *err, size_t errlen)
{
  struct sitl_scenario sc = c->base;
  char msg[MC_ERR_LEN / 2];
  for (long i = c->first; i < c->first + c->count; i++) {
    struct mc_draw d;
    mc_make_draw(&c->base, c->seed, i, &d);
    mc_apply_draw(&c->base, &d, &sc);
    snprintf(sc.run.law, sizeof sc.run.law, "%s", c->laws[0]->name);
    if (sitl_run_check(&sc, msg, sizeof msg) != SITL_RUN_OK) {
      snprintf(err, errlen, "run %ld: drawn configuration refused (from --seed %llu and the [mc] spreads; no run made): %s",
               i, (unsigned long long)c->seed, msg);
      return 1;
    }
  }
  return 0;
}

/* Every law on the scenario as loaded, refused the way smc_sitl refuses it:
 * the key as written, its value, its source and the rule (sitl_preflight). */
static int preflight_laws(const struct mc_campaign *c, const struct sitl_sources *src, char *err, size_t errlen)
{
  char msg[MC_ERR_LEN / 2];
  for (int k = 0; k < c->nlaws; k++) {
    struct sitl_scenario sc = c->base;
    snprintf(sc.run.law, sizeof sc.run.law, "%s", c->laws[k]->name);
    if (sitl_preflight(&sc, src, msg, sizeof msg) != 0) {
      snprintf(err, errlen, "law %s: configuration refused (no run made): %s", c->laws[k]->name, msg);
      return 1;
    }
  }
  return 0;
}

/* indi.act_tau (and its per-axis overrides) = -1 means plant.motor_tau: the
 * nominal one, fixed before the plant's lag is drawn (sitl_baseline_ops.c). */
static void fix_indi_act_tau(struct sitl_baseline_config *b, double motor_tau)
{
  double *t[] = { &b->indi_act_tau, &b->indi_act_tau_phi, &b->indi_act_tau_theta, &b->indi_act_tau_psi };
  for (size_t k = 0; k < sizeof t / sizeof t[0]; k++) {
    if (*t[k] < 0.0) { /* NaN (unset override) stays NaN */
      *t[k] = motor_tau;
    }
  }
}

/** @return 0, or MC_EXIT_INPUT with the reason on stderr. */
int mc_setup(const struct mc_opts *o, struct mc_campaign *c)
{
  char err[MC_ERR_LEN], laws[512] = "";
  sitl_scenario_defaults(&c->base);
  struct sitl_sources src; /* where each key came from, for the refusals */
  sitl_sources_init(&src);
  if (mc_load_scenario(&c->base, &src, o->scenario, laws, sizeof laws, err, sizeof err) != 0 ||
      apply_sets(o, c, &src, laws, sizeof laws, err, sizeof err) != 0) {
    return o->quiet ? MC_EXIT_INPUT : mc_fail(MC_EXIT_INPUT, "%s", err);
  }
  if (laws[0] == '\0') {
    default_laws(laws, sizeof laws); /* every registered law */
  }
  if (mc_parse_laws(c, laws, err, sizeof err) != 0 || preflight_laws(c, &src, err, sizeof err) != 0) {
    return o->quiet ? MC_EXIT_INPUT : mc_fail(MC_EXIT_INPUT, "%s", err);
  }
  if (mc_check_fault_ranges(&c->base, &src, err, sizeof err) != 0) {
    fprintf(stderr, "smc_mc: %s\n", err);
    return MC_EXIT_INPUT;
  }
  /* Nominal controller: fix its model copy before the plant is perturbed. */
  sitl_scenario_resolve(&c->base);
  fix_indi_act_tau(&c->base.bl, c->base.plant.motor_tau);
  c->fault_cols = mc_draws_faults(&c->base.mc);
  c->runs = o->runs;
  c->seed = o->seed;
  c->shard_k = o->shard_k;
  c->shard_n = o->shard_n;
  c->first = o->runs * (o->shard_k - 1) / o->shard_n;
  c->count = o->runs * o->shard_k / o->shard_n - c->first;
  snprintf(c->scenario, sizeof c->scenario, "%s", o->scenario);
  report_sets(o, c->sets, sizeof c->sets);
  c->hash = mc_campaign_hash(c);
  if (!o->quiet && c->count > 0 && check_configs(c, err, sizeof err) != 0) {
    return mc_fail(MC_EXIT_INPUT, "%s", err);
  }
  return 0;
}

/**
 * FNV-1a of the resolved scenario as INI (every key, the [mc] spreads
 * included) and the list of laws: two campaigns with the same hash, seed
 * and runs give the same rows.
 */
uint64_t mc_campaign_hash(const struct mc_campaign *c)
{
  char *text = NULL;
  size_t len = 0u;
  uint64_t h = 0xcbf29ce484222325ull;
  FILE *fp = open_memstream(&text, &len);
  if (fp != NULL) {
    sitl_scenario_write_ini(&c->base, fp);
    fputs("[mc]\nlaws =", fp);
    for (int k = 0; k < c->nlaws; k++) {
      fprintf(fp, " %s", c->laws[k]->name);
    }
    fclose(fp);
  }
  for (size_t i = 0; text != NULL && i < len; i++) {
    h = (h ^ (uint8_t)text[i]) * 0x100000001b3ull;
  }
  free(text);
  return h;
}
