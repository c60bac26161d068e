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
 * @file sitl/sitl_describe.c
 * @brief --describe (sitl_describe.h): the JSON document of
 *        docs/spec/SITL_INTERFACE.md section 8, from the law registry
 *        (sitl_controllers.def), the key table (sitl_scenario.c) at its
 *        defaults, the log's column table (sitl_log.c) and the [mc] spreads
 *        (sitl_mc_keys.def). Nothing here is a fact of its own.
 */

#include "sitl_describe.h"

#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "sitl_controller.h"
#include "sitl_log.h"
#include "sitl_scenario.h"
#include "sitl_scenario_keys.h"

#ifndef SMC_VERSION
#error "SMC_VERSION must be the project's version (CMake PROJECT_VERSION)"
#endif

/* A JSON string (RFC 8259): quote, backslash and control characters escaped. */
static void json_str(FILE *fp, const char *s)
{
  fputc('"', fp);
  for (const unsigned char *p = (const unsigned char *)s; *p != '\0'; p++) {
    if (*p == '"' || *p == '\\') {
      fprintf(fp, "\\%c", *p);
    } else if (*p < 0x20u) {
      fprintf(fp, "\\u%04x", *p);
    } else {
      fputc(*p, fp);
    }
  }
  fputc('"', fp);
}

/* A number; JSON has no infinity or NaN: "inf", "-inf" as strings, NaN as null. */
static void json_num(FILE *fp, double v)
{
  char buf[40];
  if (isnan(v)) {
    fputs("null", fp);
  } else if (isinf(v)) {
    fputs(v > 0.0 ? "\"inf\"" : "\"-inf\"", fp);
  } else {
    sitl_fmt_double(v, buf, sizeof buf);
    fputs(buf, fp);
  }
}

/* A bound of the key table: SITL_KEY_BIG means none (null). */
static void json_bound(FILE *fp, double v)
{
  if (fabs(v) >= SITL_KEY_BIG) {
    fputs("null", fp);
  } else {
    json_num(fp, v);
  }
}

static const char *json_bool(bool b)
{
  return b ? "true" : "false";
}

/* ---- laws ---- */

/* The registry's name of the law that flies core law `core`, or NULL. */
static const char *law_of_core(enum smc_law core)
{
  for (size_t i = 0; i < sitl_controller_count(); i++) {
    enum smc_law l;
    if (sitl_ops_core_law(sitl_controller_at(i)->ops, &l) && l == core) {
      return sitl_controller_at(i)->name;
    }
  }
  return NULL;
}

static void write_law(FILE *fp, const struct sitl_controller *c)
{
  enum smc_law core;
  const bool is_core = sitl_ops_core_law(c->ops, &core);
  fputs("    {\"name\": ", fp);
  json_str(fp, c->name);
  fprintf(fp, ", \"id\": %d, \"family\": \"%s\", \"core_law\": ", (int)c->law,
          is_core ? "sliding_mode" : "baseline");
  if (!is_core) {
    fputs("null, \"base\": null, \"observer\": false, \"incremental\": false, \"slope\": false}", fp);
    return;
  }
  const char *base = law_of_core(smc_law_base(core));
  fprintf(fp, "%d, \"base\": ", (int)core);
  json_str(fp, base != NULL ? base : "?");
  fprintf(fp, ", \"observer\": %s, \"incremental\": %s, \"slope\": %s}", json_bool(smc_law_has_dob(core)),
          json_bool(smc_law_is_incr(core)), json_bool(smc_law_has_slope(core)));
}

static void write_laws(FILE *fp)
{
  fputs("  \"laws\": [\n", fp);
  for (size_t i = 0; i < sitl_controller_count(); i++) {
    write_law(fp, sitl_controller_at(i));
    fputs(i + 1 < sitl_controller_count() ? ",\n" : "\n", fp);
  }
  fputs("  ],\n", fp);
}

/* ---- keys ---- */

static const char *type_word(enum sitl_key_type t)
{
  switch (t) {
    case KT_DOUBLE: return "double";
    case KT_DOUBLE3: return "double3";
    case KT_INT: return "int";
    case KT_UINT: return "uint";
    case KT_ODD: return "odd";
    case KT_U64: return "u64";
    case KT_LAW: return "law";
    case KT_SWITCH: return "switch";
    case KT_MODEL: return "model";
    case KT_MIXER: return "mixer";
    case KT_REF: return "ref";
  }
  return "?";
}

static bool numeric_type(enum sitl_key_type t)
{
  return t == KT_DOUBLE || t == KT_DOUBLE3 || t == KT_INT || t == KT_UINT || t == KT_ODD || t == KT_U64;
}

/* A value as the key table writes it: a number for the numeric types ("inf"
 * as a string), null when unset (NaN: its default is another key's), else a string. */
static void json_value(FILE *fp, const struct sitl_scenario *sc, const struct sitl_key_def *k)
{
  char buf[128];
  sitl_key_value_text(sc, k, buf, sizeof buf);
  if (buf[0] == '\0') {
    fputs("null", fp);
  } else if (numeric_type(k->type) && strcmp(buf, "inf") != 0) {
    fputs(buf, fp); /* the shortest round-trip decimal or an integer: valid JSON */
  } else {
    json_str(fp, buf);
  }
}

/* The all-axes key of a per-axis override NAME_phi / _theta / _psi ("" if k is none). */
static void axis_parent(const struct sitl_key_def *k, char *buf, size_t len)
{
  static const char *const sfx[] = { "_phi", "_theta", "_psi" };
  const size_t n = strlen(k->name);
  buf[0] = '\0';
  for (size_t i = 0; i < 3; i++) {
    const size_t m = strlen(sfx[i]);
    if (n > m && strcmp(k->name + n - m, sfx[i]) == 0) {
      char base[64];
      snprintf(base, sizeof base, "%.*s", (int)(n - m), k->name);
      if (sitl_key_find(k->section, base) != NULL) {
        snprintf(buf, len, "%s.%s", k->section, base);
      }
      return;
    }
  }
}

/* True when k has per-axis overrides (k.name + "_phi" is a key). */
static bool has_axes(const struct sitl_key_def *k)
{
  char name[64];
  snprintf(name, sizeof name, "%s_phi", k->name);
  return sitl_key_find(k->section, name) != NULL;
}

/** What a key of a gain carries of its row of smc_params.def beyond the key table. */
struct gain_row {
  const char *name, *af, *type;
  int per_axis, code;
  double def, gmin, gmax, gstep;
};

static const struct gain_row gain_rows[] = {
#define DESCRIBE_AXIS 1
#define DESCRIBE_ONE 0
#define SMC_PARAM(name, af, axes, type, unit, def, lo, hi, bounds, err, scen, gmin, gmax, gstep, doc) \
  { #name, #af, #type, DESCRIBE_##axes, (int)SMC_PARAM_ERR(err, af), (double)(def), (gmin), (gmax), (gstep) },
#include "smc_params.def"
#undef SMC_PARAM
#undef DESCRIBE_AXIS
#undef DESCRIBE_ONE
};

/* The row of a ctrl key (ctrl.NAME, or ctrl.NAME_phi/_theta/_psi of an AXIS
 * row: axis 0..2, else -1), or NULL for a key that is not a gain's. */
static const struct gain_row *gain_row_of(const struct sitl_key_def *k, int *axis)
{
  static const char *const sfx[3] = { "_phi", "_theta", "_psi" };
  if (strcmp(k->section, "ctrl") != 0) {
    return NULL;
  }
  for (size_t i = 0; i < sizeof gain_rows / sizeof gain_rows[0]; i++) {
    const struct gain_row *r = &gain_rows[i];
    const size_t n = strlen(r->name);
    if (strncmp(k->name, r->name, n) != 0) {
      continue;
    }
    if (k->name[n] == '\0') {
      *axis = -1;
      return r;
    }
    for (int a = 0; r->per_axis && a < 3; a++) {
      if (strcmp(k->name + n, sfx[a]) == 0) {
        *axis = a;
        return r;
      }
    }
  }
  return NULL;
}

/* ", \"param\": {...}" for a gain's key (its row: the core's type and
 * default, the error code, the airframe define, the GCS slider), null otherwise. */
static void write_param(FILE *fp, const struct sitl_key_def *k)
{
  static const char *const af_sfx[3] = { "_PHI", "_THETA", "_PSI" };
  int axis = -1;
  const struct gain_row *r = gain_row_of(k, &axis);
  fputs(", \"param\": ", fp);
  if (r == NULL) {
    fputs("null", fp);
    return;
  }
  fputs("{\"row\": ", fp);
  json_str(fp, r->name);
  fprintf(fp, ", \"core_type\": \"%s\", \"core_default\": ", strcmp(r->type, "ODD") == 0 ? "odd_int32" : "float");
  json_num(fp, r->def);
  fprintf(fp, ", \"error_code\": %d, \"airframe\": ", r->code);
  if (r->per_axis && axis < 0) {
    fprintf(fp, "\"STABILIZATION_SMC_%s_PHI|_THETA|_PSI\"", r->af);
  } else {
    fprintf(fp, "\"STABILIZATION_SMC_%s%s\"", r->af, axis >= 0 ? af_sfx[axis] : "");
  }
  fputs(", \"gcs_min\": ", fp);
  json_num(fp, r->gmin);
  fputs(", \"gcs_max\": ", fp);
  json_num(fp, r->gmax);
  fputs(", \"gcs_step\": ", fp);
  json_num(fp, r->gstep);
  fputc('}', fp);
}

static void write_key(FILE *fp, const struct sitl_scenario *def, const struct sitl_scenario *res,
                      const struct sitl_key_def *k)
{
  char key[96], parent[96];
  snprintf(key, sizeof key, "%s.%s", k->section, k->name);
  axis_parent(k, parent, sizeof parent);
  fputs("    {\"key\": ", fp);
  json_str(fp, key);
  fprintf(fp, ", \"type\": \"%s\", \"default\": ", type_word(k->type));
  json_value(fp, def, k);
  fputs(", \"resolved\": ", fp);
  json_value(fp, res, k);
  fputs(", \"unit\": ", fp);
  json_str(fp, k->unit);
  const bool bounded = numeric_type(k->type) && k->type != KT_U64;
  fputs(", \"min\": ", fp);
  json_bound(fp, bounded ? k->lo : SITL_KEY_BIG);
  fputs(", \"max\": ", fp);
  json_bound(fp, bounded ? k->hi : SITL_KEY_BIG);
  fprintf(fp, ", \"min_open\": %s, \"max_open\": %s, \"inf_ok\": %s, \"from_plant\": %s, \"per_axis\": %s",
          json_bool((k->flags & KF_LO_OPEN) != 0u), json_bool((k->flags & KF_HI_OPEN) != 0u),
          json_bool((k->flags & KF_INF) != 0u), json_bool((k->flags & KF_PLANT) != 0u), json_bool(has_axes(k)));
  fputs(", \"axis_of\": ", fp);
  if (parent[0] != '\0') {
    json_str(fp, parent);
  } else {
    fputs("null", fp);
  }
  fputs(", \"doc\": ", fp);
  json_str(fp, k->doc);
  write_param(fp, k);
  fputc('}', fp);
}

static void write_keys(FILE *fp, const struct sitl_scenario *def, const struct sitl_scenario *res)
{
  fputs("  \"keys\": [\n", fp);
  for (size_t i = 0; i < sitl_nkeys; i++) {
    write_key(fp, def, res, &sitl_keys[i]);
    fputs(i + 1 < sitl_nkeys ? ",\n" : "\n", fp);
  }
  fputs("  ],\n", fp);
}

/* {"m": 0.42, ...}: the plant section's numeric keys at their defaults. */
static void write_plant(FILE *fp, const struct sitl_scenario *def)
{
  bool first = true;
  fputs("  \"plant_defaults\": {", fp);
  for (size_t i = 0; i < sitl_nkeys; i++) {
    const struct sitl_key_def *k = &sitl_keys[i];
    if (strcmp(k->section, "plant") == 0 && numeric_type(k->type)) {
      fputs(first ? "" : ", ", fp);
      json_str(fp, k->name);
      fputs(": ", fp);
      json_value(fp, def, k);
      first = false;
    }
  }
  fputs("},\n", fp);
}

/* The [mc] section's keys: the Monte Carlo draws' spreads and ranges. */
static void write_spreads(FILE *fp, const struct sitl_scenario *def)
{
  size_t n = 0, done = 0;
  for (size_t i = 0; i < sitl_nkeys; i++) {
    n += (strcmp(sitl_keys[i].section, "mc") == 0) ? 1u : 0u;
  }
  fputs("  \"mc_spreads\": [\n", fp);
  for (size_t i = 0; i < sitl_nkeys; i++) {
    const struct sitl_key_def *k = &sitl_keys[i];
    if (strcmp(k->section, "mc") != 0) {
      continue;
    }
    fputs("    {\"key\": ", fp);
    char key[96];
    snprintf(key, sizeof key, "mc.%s", k->name);
    json_str(fp, key);
    fputs(", \"name\": ", fp);
    json_str(fp, k->name);
    fputs(", \"default\": ", fp);
    json_value(fp, def, k);
    fputs(", \"min\": ", fp);
    json_bound(fp, k->lo);
    fputs(", \"max\": ", fp);
    json_bound(fp, k->hi);
    fputs(", \"unit\": ", fp);
    json_str(fp, k->unit);
    fputs(", \"doc\": ", fp);
    json_str(fp, k->doc);
    fputs(++done < n ? "},\n" : "}\n", fp);
  }
  fputs("  ],\n", fp);
}

/* A column table; the first n_fixed columns are fixed by the interface
 * ("fixed": true), and n_fixed = SIZE_MAX writes no "fixed" member. */
static void write_columns(FILE *fp, const char *name, const struct sitl_col *cols, size_t n, size_t n_fixed,
                          const char *const *roles, bool last)
{
  fprintf(fp, "  \"%s\": [\n", name);
  for (size_t i = 0; i < n; i++) {
    fputs("    {\"name\": ", fp);
    json_str(fp, cols[i].name);
    fputs(", \"unit\": ", fp);
    json_str(fp, cols[i].unit);
    if (n_fixed != SIZE_MAX) {
      fprintf(fp, ", \"fixed\": %s", json_bool(i < n_fixed));
    }
    if (roles != NULL) {
      fputs(", \"role\": ", fp);
      json_str(fp, roles[i]);
    }
    fputs(i + 1 < n ? "},\n" : "}\n", fp);
  }
  fputs(last ? "  ]\n" : "  ],\n", fp);
}

int sitl_describe_write(FILE *fp, const char *prog, const struct sitl_describe_extra *extra, size_t n_extra)
{
  /* static: the scenario is large, and this runs once per process */
  static struct sitl_scenario def, res;
  sitl_scenario_defaults(&def);
  res = def;
  sitl_scenario_resolve(&res);

  fputs("{\n  \"program\": ", fp);
  json_str(fp, prog);
  fputs(",\n  \"version\": ", fp);
  json_str(fp, SMC_VERSION);
  fprintf(fp, ",\n  \"format\": %d,\n  \"period_s\": ", SITL_DESCRIBE_FORMAT);
  json_num(fp, SITL_DT);
  fputs(",\n", fp);
  write_laws(fp);
  write_keys(fp, &def, &res);
  write_plant(fp, &def);
  write_spreads(fp, &def);
  size_t ncols;
  const struct sitl_col *cols = sitl_log_columns(&ncols);
  write_columns(fp, "columns", cols, ncols, SITL_LOG_BASE_COLUMNS, NULL, n_extra == 0);
  for (size_t i = 0; i < n_extra; i++) {
    write_columns(fp, extra[i].name, extra[i].cols, extra[i].n, SIZE_MAX, extra[i].roles, i + 1 == n_extra);
  }
  fputs("}\n", fp);
  return (fflush(fp) != 0 || ferror(fp)) ? -1 : 0;
}
