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
 * @brief The gains' table (smc_params.def), the shared parameters'
 *        table (smc_params_setup.def) and the reference model's table
 *        (smc_params_ref.def) against their readers that are not
 *        generated from them: the module XML (each row's airframe define with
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
#include "sitl_scenario_keys.h"
#include "smc_config.h"
#include "smc_mixer.h"
#include "smc_ref_model.h"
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
#define SMC_PARAM(name, af, axes, type, unit, def, lo, hi, bounds, err, scen, gmin, gmax, gstep, doc, where) \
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

/* ---- the shared parameters' table (smc_params_setup.def) ---- */

/** A row of smc_params_setup.def as text and numbers. */
struct srow {
  const char *name, *af, *type, *unit, *def;
  int num;
  const char *cfg, *mix, *scen;
  double lo, hi;
  unsigned bounds, where;
};

#define SROW_DEF_N(x) #x, 1
#define SROW_DEF_E(e) #e, 0
static const struct srow srows[] = {
#define SMC_SETUP(name, af, type, unit, def, lo, hi, bounds, err, cfg, mix, scen, doc, where) \
  { #name, #af, #type, unit, SROW_DEF_##def, #cfg, #mix, #scen, (double)(lo), (double)(hi), (bounds), (where) },
#include "smc_params_setup.def"
#undef SMC_SETUP
};
#define NSROWS ((int)(sizeof srows / sizeof srows[0]))

static int is(const char *a, const char *b)
{
  return strcmp(a, b) == 0;
}

/** The float the core holds of a key value v (a DEG key in deg). */
static float core_value_of_key(const struct srow *r, double v)
{
  return is(r->type, "DEG") ? (float)(v * (3.14159265358979323846 / 180.0)) : (float)v;
}

/* Every row with an airframe define is documented in each module XML that
 * names it, with the row's default (as the float the flight code uses) and
 * unit; WHERE says AF exactly when the row has a define, GCS exactly when
 * the module has its dl_setting. */
START_TEST(test_setup_xml_is_the_table)
{
  static const char *const files[2] = { "conf/modules/stabilization_smc.xml", "conf/modules/smc_motor_mixing.xml" };
  char *xml[2];
  int documented = 0;
  for (int f = 0; f < 2; f++) {
    xml[f] = xml_slurp(repo_root, files[f]);
  }
  for (int i = 0; i < NSROWS; i++) {
    const struct srow *r = &srows[i];
    const int has_af = !is(r->af, "NO");
    char param[96];
    CK_REQUIRE(((r->where & SMC_AT_AF) != 0) == has_af, "row %s: WHERE says AF %s, AF is %s", r->name,
               (r->where & SMC_AT_AF) ? "yes" : "no", r->af);
    if (!has_af) {
      continue;
    }
    snprintf(param, sizeof param, "STABILIZATION_SMC_%s", r->af);
    CK_REQUIRE(((r->where & SMC_AT_GCS) != 0) == (xml_find(xml[0], "dl_setting", "param", param) != NULL),
               "row %s: WHERE says GCS iff stabilization_smc.xml has a dl_setting of %s", r->name, param);
    CK_REQUIRE(xml_find(xml[0], "define", "name", r->af) != NULL, "stabilization_smc.xml: no <define name=\"%s\"> (row %s)",
               r->af, r->name);
    for (int f = 0; f < 2; f++) {
      char got[128];
      const char *d = xml_find(xml[f], "define", "name", r->af);
      if (d == NULL) {
        continue;
      }
      CK_REQUIRE(xml_attr(d, "value", got, sizeof got) == 0, "%s: %s has no value", files[f], r->af);
      const float want = smc_setup_params[i].def;
      CK_REQUIRE((float)strtod(got, NULL) == want, "%s: %s documented as %s, the row's default is %.9g (%s)", files[f],
                 r->af, got, (double)want, r->def);
      CK_REQUIRE(xml_attr(d, "unit", got, sizeof got) == 0 ? is(got, r->unit) : r->unit[0] == '\0',
                 "%s: %s unit \"%s\", the row's is \"%s\"", files[f], r->af, got, r->unit);
      documented++;
    }
  }
  ck_assert_int_ge(documented, 16 + 4); /* the model, arm, hold, limits, T_min, T_max; the mixer's 5 */
  free(xml[0]);
  free(xml[1]);
}
END_TEST

/** Does the parser accept ctrl.NAME = text? */
static int parser_accepts_text(const char *name, const char *text)
{
  struct sitl_scenario sc;
  char as[96], err[256];
  sitl_scenario_defaults(&sc);
  snprintf(as, sizeof as, "ctrl.%s=%s", name, text);
  return sitl_scenario_set(&sc, as, err, sizeof err) == 0;
}

/* Parser and core (or mixer) accept the same values of every keyed row with
 * a range: each end, just inside, just outside, -1, and inf. */
START_TEST(test_setup_parser_and_core_agree)
{
  int n = 0;
  for (int i = 0; i < NSROWS; i++) {
    const struct srow *r = &srows[i];
    const int u32 = is(r->type, "U32");
    if (is(r->scen, "NO") || is(r->type, "MIXER")) {
      continue;
    }
    /* the key's range in its unit (a DEG row's ends are 0 and inf: the same in deg) */
    const double lo = r->lo, hi = r->hi;
    const double step = u32 ? 1.0 : 1.0 / 1024.0;
    double probe[8];
    int np = 0;
    if (!isinf(lo)) {
      probe[np++] = lo;
      probe[np++] = lo + step;
      probe[np++] = lo - step;
    }
    if (!isinf(hi)) {
      probe[np++] = hi;
      probe[np++] = hi - step;
      probe[np++] = hi + step;
    }
    probe[np++] = -1.0;
    probe[np++] = 0.25;
    for (int k = 0; k < np; k++) {
      char text[64];
      snprintf(text, sizeof text, "%.17g", probe[k]);
      const int want = u32 ? (probe[k] == floor(probe[k]) && probe[k] >= lo && probe[k] <= hi)
                           : smc_setup_ok((enum smc_setup_id)i, core_value_of_key(r, probe[k]));
      CK_REQUIRE(parser_accepts_text(r->name, text) == want, "ctrl.%s = %s: parser %s, row %s", r->name, text,
                 want ? "refuses" : "accepts", want ? "accepts" : "refuses");
      n++;
    }
    CK_REQUIRE(parser_accepts_text(r->name, "inf") == smc_setup_ok((enum smc_setup_id)i, INFINITY),
               "ctrl.%s = inf: parser and row disagree", r->name);
  }
  ck_assert_int_ge(n, 4 * 14);
}
END_TEST

/* Every default is the row's: the core's and the mixer's members, the
 * scenario's keys (DEF: the row's token as a double; PLANT: the plant key's
 * default, which is the row's token), and the core's defaults are valid. */
START_TEST(test_setup_defaults_are_the_rows)
{
  struct smc_config c;
  struct smc_mixer_config mix;
  struct sitl_scenario sc, res;
  smc_config_default(&c);
  smc_mixer_config_default(&mix);
  sitl_scenario_defaults(&sc);
  res = sc;
  sitl_scenario_resolve(&res);
  ck_assert_int_eq(smc_config_validate(&c), SMC_OK);
  ck_assert_int_eq(smc_mixer_config_validate(&mix), SMC_OK);
  for (int i = 0; i < NSROWS; i++) {
    const struct srow *r = &srows[i];
    const struct smc_setup_def *p = &smc_setup_params[i];
    const double tok = r->num ? strtod(r->def, NULL) : (double)NAN;
    CK_REQUIRE(smc_setup_ok((enum smc_setup_id)i, p->def) || p->err == SMC_OK, "row %s: default out of its range", r->name);
    if (r->num && !is(r->type, "DEG")) {
      CK_REQUIRE(p->def == (float)tok, "row %s: core default %.9g, token %s", r->name, (double)p->def, r->def);
    }
    if (is(r->type, "DEG")) {
      CK_REQUIRE(p->def == (float)tok * SMC_DEG2RAD, "row %s: core default not %s deg", r->name, r->def);
    }
    CK_REQUIRE(((r->where & SMC_AT_CORE) != 0) == (p->group != SMC_SG_NONE), "row %s: WHERE and CFG disagree", r->name);
    if (p->group != SMC_SG_NONE) {
      CK_REQUIRE(smc_setup_get(&c, (enum smc_setup_id)i) == p->def, "row %s: smc_config_default holds %.9g", r->name,
                 (double)smc_setup_get(&c, (enum smc_setup_id)i));
    }
    const struct sitl_key_def *k = NULL;
    if (!is(r->scen, "NO")) {
      char key[64];
      snprintf(key, sizeof key, "ctrl.%s", r->name);
      k = sitl_key_find_dotted(key);
      CK_REQUIRE(k != NULL, "row %s: no key %s", r->name, key);
      CK_REQUIRE(((k->flags & KF_PLANT) != 0) == !is(r->scen, "DEF"), "%s: from_plant iff SCEN is not DEF", key);
      CK_REQUIRE(is(k->unit, is(r->type, "DEG") ? "deg" : r->unit), "%s: unit %s", key, k->unit);
    }
    CK_REQUIRE(((r->where & SMC_AT_SCEN) != 0) == (k != NULL), "row %s: WHERE and SCEN disagree", r->name);
  }
  /* the scenario's values, by member (independent of the table's expansion) */
  ck_assert(sc.ctrl.arm_threshold == 1.0 && sc.ctrl.hold_ticks == 10u && sc.ctrl.T_min == 0.096);
  ck_assert(sc.ctrl.mixer == SMC_MIXER_TESTBED && isnan(sc.ctrl.T_max) && isnan(sc.ctrl.thrust) && isnan(sc.ctrl.m));
  ck_assert(res.plant.m == 0.42 && res.ctrl.m == 0.42 && res.ctrl.L == 0.18 && res.ctrl.Jxx == 1.8e-3 &&
            res.ctrl.Jzz == 4.7e-3 && res.ctrl.Jr == 1.85e-5 && res.ctrl.kT == 5.7e-6 && res.ctrl.kM == 1.7e-7 &&
            res.ctrl.c == 3e-2 && res.ctrl.g == 9.81 && isinf(res.ctrl.T_max) && res.ctrl.thrust == 0.42 * 9.81);
  /* the mixer's, by member: 4 T_min is the failsafe collective's default, exactly */
  ck_assert(mix.mode == SMC_MIXER_TESTBED && mix.L == 0.18f && mix.kT == 5.7e-6f && mix.kM == 1.7e-7f);
  ck_assert(mix.T_min == 0.096f && mix.T_max == 2.5f && mix.T_full == 2.5f && mix.failsafe_u1 == 4.0f * 0.096f);
  /* the core's, by member */
  ck_assert(c.model.m == 0.42f && c.model.g == 9.81f && c.hold_ticks == 10u && c.arm_threshold == SMC_DEG2RAD);
  ck_assert(c.limits.phi_min == -SMC_PI / 3.0f && c.limits.phi_max == 5.0f * SMC_PI / 12.0f &&
            c.limits.theta_min == -SMC_PI / 3.0f && c.limits.theta_max == SMC_PI / 3.0f);
}
END_TEST

/* The conversion reads every keyed row: a non-default value of the key
 * arrives in the core's and the mixer's member. */
START_TEST(test_setup_conversion_reads_every_row)
{
  for (int i = 0; i < NSROWS; i++) {
    const struct srow *r = &srows[i];
    struct sitl_scenario sc;
    struct smc_config cfg;
    struct smc_mixer_config mix;
    char as[96], err[256];
    if (is(r->scen, "NO")) {
      continue;
    }
    const int mixer = is(r->type, "MIXER");
    const double v = mixer ? 1.0 : is(r->type, "U32") ? 7.0 : (r->lo < 0.0 ? -0.25 : 0.25) * (r->hi < 0.5 ? -1.0 : 1.0);
    sitl_scenario_defaults(&sc);
    if (mixer) {
      snprintf(as, sizeof as, "ctrl.%s=flight", r->name);
    } else {
      snprintf(as, sizeof as, "ctrl.%s=%.17g", r->name, v);
    }
    CK_REQUIRE(sitl_scenario_set(&sc, as, err, sizeof err) == 0, "%s: %s", as, err);
    sitl_scenario_resolve(&sc);
    sitl_scenario_smc_config(&sc, SMC_LAW_NTSMC, &cfg);
    sitl_scenario_mixer_config(&sc, &mix);
    const float want = core_value_of_key(r, v);
    if (r->where & SMC_AT_CORE) {
      CK_REQUIRE(smc_setup_get(&cfg, (enum smc_setup_id)i) == want, "%s: core holds %.9g", as,
                 (double)smc_setup_get(&cfg, (enum smc_setup_id)i));
    }
    if (r->where & SMC_AT_MIXER) {
      const float got = is(r->name, "T_min") ? mix.T_min : is(r->name, "T_max") ? mix.T_max
                      : is(r->name, "thrust") ? mix.failsafe_u1 : is(r->name, "L") ? mix.L
                      : is(r->name, "kT") ? mix.kT : is(r->name, "kM") ? mix.kM : (float)mix.mode;
      CK_REQUIRE(got == want, "%s: mixer holds %.9g", as, (double)got);
    }
  }
}
END_TEST

/* ---- the reference model's table (smc_params_ref.def) ---- */

/** A row of smc_params_ref.def as text: per axis or the flag. */
struct rrow {
  const char *name, *head, *tail, *unit, *def[3];
  int per_axis;
  unsigned where;
};

static const struct rrow rrows[] = {
#define SMC_REF_FLAG(name, af, unit, def, doc, where) { #name, #af, "", unit, { #def, #def, #def }, 0, (where) },
#define SMC_REF_AXIS(name, head, tail, unit, dp, dq, dr, lo, hi, bounds, doc, where) \
  { #name, #head, #tail, unit, { #dp, #dq, #dr }, 1, (where) },
#include "smc_params_ref.def"
#undef SMC_REF_AXIS
#undef SMC_REF_FLAG
};
#define NRROWS ((int)(sizeof rrows / sizeof rrows[0]))

/* Every reference row's airframe define (each axis P, Q, R) is documented in
 * stabilization_smc.xml with the row's default (as the flight code's float,
 * the flag as its token) and unit; GCS in WHERE exactly when the module has
 * its dl_setting; AF always. */
START_TEST(test_ref_xml_is_the_table)
{
  static const char *const pqr[3] = { "P", "Q", "R" };
  char *xml = xml_slurp(repo_root, "conf/modules/stabilization_smc.xml");
  int documented = 0, axis_rows = 0;
  for (int i = 0; i < NRROWS; i++) {
    const struct rrow *r = &rrows[i];
    CK_REQUIRE((r->where & SMC_AT_AF) != 0 && (r->where & (SMC_AT_CORE | SMC_AT_MIXER | SMC_AT_SCEN)) == 0,
               "ref row %s: WHERE must be AF (+ GCS) only", r->name);
    for (int a = 0; a < (r->per_axis ? 3 : 1); a++) {
      char af[64], param[96], got[128];
      if (r->per_axis) {
        snprintf(af, sizeof af, "REF_%s%s%s", r->head, pqr[a], r->tail);
      } else {
        snprintf(af, sizeof af, "%s", r->head);
      }
      snprintf(param, sizeof param, "STABILIZATION_SMC_%s", af);
      CK_REQUIRE(((r->where & SMC_AT_GCS) != 0) == (xml_find(xml, "dl_setting", "param", param) != NULL),
                 "ref row %s: WHERE says GCS iff stabilization_smc.xml has a dl_setting of %s", r->name, param);
      const char *d = xml_find(xml, "define", "name", af);
      CK_REQUIRE(d != NULL, "stabilization_smc.xml: no <define name=\"%s\"> (row %s)", af, r->name);
      CK_REQUIRE(xml_attr(d, "value", got, sizeof got) == 0, "stabilization_smc.xml: %s has no value", af);
      if (r->per_axis) {
        const float want = smc_ref_params[axis_rows].def[a];
        CK_REQUIRE((float)strtod(got, NULL) == want, "stabilization_smc.xml: %s documented as %s, the row's default is %.9g (%s)",
                   af, got, (double)want, r->def[a]);
      } else {
        CK_REQUIRE(is(got, r->def[0]), "stabilization_smc.xml: %s documented as %s, the row's default is %s", af, got,
                   r->def[0]);
      }
      CK_REQUIRE(xml_attr(d, "unit", got, sizeof got) == 0 ? is(got, r->unit) : r->unit[0] == '\0',
                 "stabilization_smc.xml: %s unit \"%s\", the row's is \"%s\"", af, got, r->unit);
      documented++;
    }
    if (r->per_axis) {
      CK_REQUIRE(is(smc_ref_params[axis_rows].name, r->name), "ref row %d: core %s, table %s", axis_rows,
                 smc_ref_params[axis_rows].name, r->name);
      axis_rows++;
    }
  }
  ck_assert_int_eq(axis_rows, SMC_REF_NPARAMS);
  ck_assert_int_eq(documented, 1 + 4 * 3); /* USE_REF, omega, zeta, max rate, max accel per axis */
  free(xml);
}
END_TEST

/* The defaults (the glue's fallback) are the module's documented values, by
 * member, and valid; the range check refuses exactly outside each row's
 * range: 0, -1, inf and NaN refused, just above 0 and 1e30 accepted, on
 * every member of every axis. */
START_TEST(test_ref_defaults_and_ranges)
{
  struct smc_ref_config d, p;
  smc_ref_config_default(&d);
  ck_assert(smc_ref_config_valid(&d));
  /* by member, independent of the table's expansion (the module XML's values) */
  for (int i = 0; i < 2; i++) {
    ck_assert(d.axis[i].omega == 10.0f && d.axis[i].zeta == 0.9f && d.axis[i].max_rate == 5.0f &&
              d.axis[i].max_accel == 50.0f);
  }
  ck_assert(d.axis[2].omega == 5.0f && d.axis[2].zeta == 0.9f && d.axis[2].max_rate == 3.0f && d.axis[2].max_accel == 20.0f);
  static const float probe[6] = { 0.0f, -1.0f, INFINITY, NAN, 1e-30f, 1e30f };
  static const int ok[6] = { 0, 0, 0, 0, 1, 1 };
  float *member[4];
  ck_assert_int_eq(SMC_REF_NPARAMS, 4); // the members below
  for (int a = 0; a < SMC_REF_AXES; a++) {
    for (int id = 0; id < SMC_REF_NPARAMS; id++) {
      for (int k = 0; k < 6; k++) {
        p = d;
        member[0] = &p.axis[a].omega;
        member[1] = &p.axis[a].zeta;
        member[2] = &p.axis[a].max_rate;
        member[3] = &p.axis[a].max_accel;
        *member[id] = probe[k];
        CK_REQUIRE(smc_ref_config_valid(&p) == (ok[k] != 0), "ref %s axis %d = %g: valid %d, want %d",
                   smc_ref_params[id].name, a, (double)probe[k], (int)smc_ref_config_valid(&p), ok[k]);
        CK_REQUIRE(smc_ref_param_ok((enum smc_ref_param_id)id, probe[k]) == (ok[k] != 0), "ref %s = %g: row check",
                   smc_ref_params[id].name, (double)probe[k]);
      }
    }
  }
  ck_assert(!smc_ref_param_ok(SMC_REF_NPARAMS, 1.0f));
  ck_assert(!smc_ref_config_valid(NULL));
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
  tcase_add_test(tc, test_setup_xml_is_the_table);
  tcase_add_test(tc, test_setup_parser_and_core_agree);
  tcase_add_test(tc, test_setup_defaults_are_the_rows);
  tcase_add_test(tc, test_setup_conversion_reads_every_row);
  tcase_add_test(tc, test_ref_xml_is_the_table);
  tcase_add_test(tc, test_ref_defaults_and_ranges);
  suite_add_tcase(s, tc);
  return test_run_suite(s);
}
