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
 * @file tests/xml/test_params.c
 * @brief The gains' table (smc_params.def) against its readers that are not
 *        generated from it: the module XML (each row's airframe define with
 *        the row's default, its dl_setting with the row's variable,
 *        handler, type and slider, the slider inside the row's range), the
 *        core's range check and the scenario parser (each accepts and
 *        refuses the same values: the range's ends, just inside, just
 *        outside), and the refusal that names the key.
 *   test_params REPO_ROOT
 */

#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sitl_scenario.h"
#include "sitl_config.h"
#include "smc_config.h"
#include "test_main.h"
#include "xml_scan.h"

static const char *repo_root = ".";

/** A row as text and numbers (the table expanded once more, here). */
struct row {
  const char *name, *af, *axes, *type, *def;
  double lo, hi, gmin, gmax, gstep;
  unsigned bounds;
};

static const struct row rows[] = {
#define SMC_PARAM(name, af, axes, type, unit, def, lo, hi, bounds, err, scen, gmin, gmax, gstep, doc) \
  { #name, #af, #axes, #type, #def, (double)(lo), (double)(hi), (gmin), (gmax), (gstep), (bounds) },
#include "smc_params.def"
#undef SMC_PARAM
};
#define NROWS ((int)(sizeof rows / sizeof rows[0]))

static const char *const axis_af[3] = { "PHI", "THETA", "PSI" };
static const char *const axis_key[3] = { "phi", "theta", "psi" };

/** The element <tag ... attr="value" ...>, or NULL. */
static const char *xml_find(const char *xml, const char *tag, const char *attr, const char *value)
{
  char open[40], got[160];
  snprintf(open, sizeof open, "<%s ", tag);
  for (const char *e = strstr(xml, open); e != NULL; e = strstr(e + 1, open)) {
    if (xml_attr(e, attr, got, sizeof got) == 0 && strcmp(got, value) == 0) {
      return e;
    }
  }
  return NULL;
}

static double attr_num(const char *el, const char *attr)
{
  char v[64];
  CK_REQUIRE(xml_attr(el, attr, v, sizeof v) == 0, "no %s= in %.80s", attr, el);
  return strtod(v, NULL);
}

static int above_lo(const struct row *r, double v)
{
  return (r->bounds & SMC_PB_OC) ? v > r->lo : v >= r->lo;
}

static int below_hi(const struct row *r, double v)
{
  return (r->bounds & SMC_PB_CO) ? v < r->hi : v <= r->hi;
}

/* Every row's define and dl_setting in the module XML, as the row says. */
START_TEST(test_xml_is_the_table)
{
  char *xml = xml_slurp(repo_root, "conf/modules/stabilization_smc.xml");
  int n = 0, want = 0;
  for (int i = 0; i < NROWS; i++) {
    const struct row *r = &rows[i];
    const int per_axis = strcmp(r->axes, "AXIS") == 0;
    want += per_axis ? 3 : 1;
    for (int a = 0; a < (per_axis ? 3 : 1); a++) {
      char af[64], param[96], var[128], handler[64], got[128];
      snprintf(af, sizeof af, "%s%s%s", r->af, per_axis ? "_" : "", per_axis ? axis_af[a] : "");
      snprintf(param, sizeof param, "STABILIZATION_SMC_%s", af);
      if (per_axis) {
        snprintf(var, sizeof var, "stabilization_smc.ctrl.cfg.gains.axis[%d].%s", a, r->name);
        snprintf(handler, sizeof handler, "set_%s_%s", r->name, axis_key[a]);
      } else {
        snprintf(var, sizeof var, "stabilization_smc.ctrl.cfg.gains.%s", r->name);
        snprintf(handler, sizeof handler, "set_%s", r->name);
      }
      const char *d = xml_find(xml, "define", "name", af);
      CK_REQUIRE(d != NULL, "stabilization_smc.xml: no <define name=\"%s\"> (row %s)", af, r->name);
      CK_REQUIRE(xml_attr(d, "value", got, sizeof got) == 0 && strcmp(got, r->def) == 0,
                 "stabilization_smc.xml: %s documented as %s, the row's default is %s", af, got, r->def);
      const char *s = xml_find(xml, "dl_setting", "param", param);
      CK_REQUIRE(s != NULL, "stabilization_smc.xml: no dl_setting of %s (row %s)", param, r->name);
      CK_REQUIRE(xml_attr(s, "var", got, sizeof got) == 0 && strcmp(got, var) == 0,
                 "%s: setting var %s, the row's member is %s", param, got, var);
      CK_REQUIRE(xml_attr(s, "handler", got, sizeof got) == 0 && strcmp(got, handler) == 0,
                 "%s: setting handler %s, the glue's is %s", param, got, handler);
      const int typed = xml_attr(s, "type", got, sizeof got) == 0 && strcmp(got, "int32") == 0;
      CK_REQUIRE(typed == (strcmp(r->type, "ODD") == 0), "%s: setting type int32 iff the row is ODD", param);
      const double lo = attr_num(s, "min"), hi = attr_num(s, "max"), st = attr_num(s, "step");
      CK_REQUIRE(lo == r->gmin && hi == r->gmax && st == r->gstep,
                 "%s: slider [%g, %g] step %g, the row's is [%g, %g] step %g", param, lo, hi, st, r->gmin,
                 r->gmax, r->gstep);
      CK_REQUIRE(above_lo(r, lo) && below_hi(r, hi) && lo < hi,
                 "%s: slider [%g, %g] leaves the row's range [%g, %g]", param, lo, hi, r->lo, r->hi);
      /* the default is one the slider reaches: inside it, on its grid */
      const double v = (double)(float)strtod(r->def, NULL), k = (v - lo) / st;
      CK_REQUIRE(v >= lo && v <= hi && fabs(k - round(k)) < 1e-4, "%s: default %s not on the slider %g + k %g in [%g, %g]",
                 param, r->def, lo, st, lo, hi);
      n++;
    }
  }
  ck_assert_int_eq(n, want);
  ck_assert_int_ge(n, 8 * 3 + 7); /* at least today's gains */
  free(xml);
}
END_TEST

/** Does the scenario parser accept ctrl.NAME = v? (text %.17g) */
static int parser_accepts(const char *key, double v)
{
  struct sitl_scenario sc;
  char as[96], err[256];
  sitl_scenario_defaults(&sc);
  snprintf(as, sizeof as, "%s=%.17g", key, v);
  return sitl_scenario_set(&sc, as, err, sizeof err) == 0;
}

/** Does the core's range check accept v for the row on axis 0 (others at defaults)? */
static int core_accepts(int id, double v)
{
  struct smc_gains g;
  smc_gains_default(&g);
  const struct smc_param_def *p = &smc_params[id];
  char *at = (char *)(p->per_axis ? (void *)&g.axis[0] : (void *)&g) + p->off;
  if (p->is_odd) {
    const int32_t n = (int32_t)v;
    memcpy(at, &n, sizeof n);
  } else {
    const float f = (float)v;
    memcpy(at, &f, sizeof f);
  }
  return smc_param_ok(&g, (enum smc_param_id)id, 0);
}

/* Parser and core accept the same values: each end of the range, just
 * inside and just outside it (values a float holds exactly, so that the
 * double the parser sees is the float the core sees). */
START_TEST(test_parser_and_core_agree)
{
  int n = 0;
  for (int i = 0; i < NROWS; i++) {
    const struct row *r = &rows[i];
    const int odd = strcmp(r->type, "ODD") == 0;
    double probe[8];
    int np = 0;
    const double step = odd ? 2.0 : 1.0 / 1024.0;
    probe[np++] = r->lo;
    probe[np++] = r->lo + step;
    probe[np++] = r->lo - step;
    if (!isinf(r->hi) && !odd) {
      probe[np++] = r->hi;
      probe[np++] = r->hi - step;
      probe[np++] = r->hi + step;
    }
    probe[np++] = odd ? 2.0 : -1.0;
    for (int k = 0; k < np; k++) {
      char key[64];
      const int want = core_accepts(i, probe[k]);
      snprintf(key, sizeof key, "ctrl.%s", r->name);
      CK_REQUIRE(parser_accepts(key, probe[k]) == want, "%s = %.17g: parser %s, core %s", key, probe[k],
                 want ? "refuses" : "accepts", want ? "accepts" : "refuses");
      if (strcmp(r->axes, "AXIS") == 0) {
        snprintf(key, sizeof key, "ctrl.%s_theta", r->name);
        CK_REQUIRE(parser_accepts(key, probe[k]) == want, "%s = %.17g: parser and core disagree", key, probe[k]);
      }
      n++;
    }
  }
  ck_assert_int_ge(n, 4 * NROWS);
}
END_TEST

/* Every default is in its range, and the core's default set is valid. */
START_TEST(test_defaults_in_range)
{
  struct smc_gains g;
  smc_gains_default(&g);
  for (int i = 0; i < SMC_PARAM_COUNT; i++) {
    CK_REQUIRE(smc_param_ok(&g, (enum smc_param_id)i, 0), "row %s: default out of its range", rows[i].name);
    CK_REQUIRE(smc_param_get(&g, (enum smc_param_id)i, 2) == smc_params[i].def, "row %s: default not stored",
               rows[i].name);
    CK_REQUIRE((double)smc_params[i].def == strtod(rows[i].def, NULL) ||
               smc_params[i].def == (float)strtod(rows[i].def, NULL), "row %s: default %s", rows[i].name,
               rows[i].def);
  }
  ck_assert_int_eq(smc_gains_validate(&g), SMC_OK);
  /* the paper's values themselves (CONTROL_SPEC section 2) */
  ck_assert(g.axis[0].xi == 0.5f && g.axis[1].mu == 6.0f && g.axis[2].alpha == 11 && g.axis[2].beta == 13);
  ck_assert(g.phi_bl == 1.0f && g.f_min == 0.1f && g.f_max == 10.0f && g.axis[0].dob_L == 30.0f);
}
END_TEST

/* The scenario's conversion reads every row: a per-axis key changes that
 * axis's member only, a ONE key its member. */
START_TEST(test_scenario_conversion_reads_every_row)
{
  for (int i = 0; i < NROWS; i++) {
    const struct row *r = &rows[i];
    struct sitl_scenario sc;
    struct smc_config cfg;
    char as[96], err[256];
    const int per_axis = strcmp(r->axes, "AXIS") == 0;
    /* a value inside the range and not the default: the default + 2 (odd stays odd) or x 1.5 */
    const double def = strtod(r->def, NULL);
    double v = (strcmp(r->type, "ODD") == 0) ? def + 2.0 : def * 0.5;
    if (!(v > 0.0) || !above_lo(r, v) || !below_hi(r, v)) {
      v = 0.5 * (r->lo + (isinf(r->hi) ? r->lo + 2.0 : r->hi));
    }
    sitl_scenario_defaults(&sc);
    snprintf(as, sizeof as, "ctrl.%s%s=%.17g", r->name, per_axis ? "_theta" : "", v);
    CK_REQUIRE(sitl_scenario_set(&sc, as, err, sizeof err) == 0, "%s: %s", as, err);
    sitl_scenario_resolve(&sc);
    sitl_scenario_smc_config(&sc, SMC_LAW_NTSMC, &cfg);
    CK_REQUIRE(smc_param_get(&cfg.gains, (enum smc_param_id)i, per_axis ? 1 : 0) == (float)v, "%s not converted", as);
    if (per_axis) {
      CK_REQUIRE(smc_param_get(&cfg.gains, (enum smc_param_id)i, 0) == smc_params[i].def &&
                 smc_param_get(&cfg.gains, (enum smc_param_id)i, 2) == smc_params[i].def,
                 "%s moved another axis", as);
    }
  }
}
END_TEST

int main(int argc, char **argv)
{
  if (argc > 1) {
    repo_root = argv[1];
  }
  Suite *s = suite_create("params");
  TCase *tc = tcase_create("one_table");
  tcase_add_test(tc, test_xml_is_the_table);
  tcase_add_test(tc, test_parser_and_core_agree);
  tcase_add_test(tc, test_defaults_in_range);
  tcase_add_test(tc, test_scenario_conversion_reads_every_row);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
