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
 * @file sitl/sitl_scenario_store.c
 * @brief Setting one key: parse its text, check its range, store it in the
 *        scenario; the --set syntax SECTION.KEY=VALUE; the axis references
 *        const:A, step:A@T0, sine:A@F that a ref.* key holds
 *        (docs/spec/SITL_INTERFACE.md "References"): parsing, text, evaluation.
 */

#include "sitl_scenario.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "sitl_law_names.h"
#include "sitl_scenario_keys.h"

#include "smc_units.h"

/* Print a possibly hostile string safely: printable ASCII only, bounded. */
void sitl_scenario_sanitize(const char *in, char *out, size_t len)
{
  size_t j = 0;
  for (size_t i = 0; in[i] != '\0' && j + 1 < len; i++) {
    unsigned char ch = (unsigned char)in[i];
    out[j++] = (ch >= 0x20 && ch < 0x7f) ? (char)ch : '?';
    if (i >= 60) {
      if (j + 4 < len) {
        out[j++] = '.';
        out[j++] = '.';
        out[j++] = '.';
      }
      break;
    }
  }
  out[j] = '\0';
}

static bool in_range(const struct sitl_key_def *k, double v)
{
  if (isinf(v)) {
    return (k->flags & KF_INF) && v > 0;
  }
  if ((k->flags & KF_LO_OPEN) ? !(v > k->lo) : !(v >= k->lo)) {
    return false;
  }
  if ((k->flags & KF_HI_OPEN) ? !(v < k->hi) : !(v <= k->hi)) {
    return false;
  }
  return true;
}

static void range_text(const struct sitl_key_def *k, char *buf, size_t len)
{
  char lo[32], hi[32];
  if (k->lo <= -SITL_KEY_BIG) {
    snprintf(lo, sizeof lo, "-inf");
  } else {
    snprintf(lo, sizeof lo, "%g", k->lo);
  }
  if (k->hi >= SITL_KEY_BIG) {
    snprintf(hi, sizeof hi, "inf");
  } else {
    snprintf(hi, sizeof hi, "%g", k->hi);
  }
  snprintf(buf, len, "%s%s, %s%s%s", (k->flags & KF_LO_OPEN) ? "(" : "[", lo, hi,
           ((k->flags & KF_HI_OPEN) || k->hi >= SITL_KEY_BIG) && !(k->flags & KF_INF && k->hi >= SITL_KEY_BIG) ? ")" : "]",
           (k->flags & KF_INF) ? " or inf" : "");
}

/* Parse and store a double key (KT_DOUBLE, KT_DOUBLE3) at dst. */
static int store_double(const struct sitl_key_def *k, char *dst, const char *vbuf, const char *kn,
                        const char *sval, char *err, size_t errlen)
{
  char why[160];
  double v;
  enum sitl_num_why nw = sitl_parse_number(vbuf, (k->flags & KF_INF) != 0, &v);
  if (nw == NUM_TINY) {
    snprintf(err, errlen, "%s: bad value '%s' (subnormal: nonzero but below the smallest normal "
             "double 2.2e-308; write 0 or a normal number)", kn, sval);
    return 1;
  }
  if (nw == NUM_HUGE) {
    snprintf(err, errlen, "%s: bad value '%s' (beyond the largest double 1.8e308)", kn, sval);
    return 1;
  }
  if (nw != NUM_OK) {
    snprintf(err, errlen, "%s: bad value '%s' (expected a finite number%s)", kn, sval,
             (k->flags & KF_INF) ? " or inf" : "");
    return 1;
  }
  if (!in_range(k, v)) {
    range_text(k, why, sizeof why);
    snprintf(err, errlen, "%s: value '%s' out of range %s", kn, sval, why);
    return 1;
  }
  memcpy(dst, &v, sizeof v);
  if (k->type == KT_DOUBLE3) {
    memcpy(dst + sizeof v, &v, sizeof v);
    memcpy(dst + 2 * sizeof v, &v, sizeof v);
  }
  return 0;
}

/* Parse and store an integer key (KT_INT, KT_UINT, KT_ODD, KT_U64) at dst. */
static int store_integer(const struct sitl_key_def *k, char *dst, const char *vbuf, const char *kn,
                         const char *sval, char *err, size_t errlen)
{
  long long v;
  if (k->type == KT_U64) {
    uint64_t u;
    if (!sitl_parse_u64(vbuf, &u)) {
      snprintf(err, errlen, "%s: bad value '%s' (expected an unsigned integer)", kn, sval);
      return 1;
    }
    memcpy(dst, &u, sizeof u);
    return 0;
  }
  if (!sitl_parse_int(vbuf, (long long)k->lo, (long long)k->hi, &v) || (k->type == KT_ODD && v % 2 == 0)) {
    snprintf(err, errlen, "%s: bad value '%s' (expected %s integer in [%.0f, %.0f])", kn, sval,
             (k->type == KT_ODD) ? "an odd" : "an", k->lo, k->hi);
    return 1;
  }
  if (k->type == KT_INT) {
    int iv = (int)v;
    memcpy(dst, &iv, sizeof iv);
  } else if (k->type == KT_UINT) {
    unsigned uv = (unsigned)v;
    memcpy(dst, &uv, sizeof uv);
  } else {
    /* Oddness and range are the row's (smc_params.def); the order alpha < beta < 2 alpha is the core's. */
    double dv = (double)v;
    memcpy(dst, &dv, sizeof dv);
  }
  return 0;
}

/* run.law: a name the controller registry knows (sitl_law_names.h). */
static int store_law(char *dst, const char *vbuf, const char *kn, const char *sval, char *err, size_t errlen)
{
  char names[256];
  if (!sitl_law_find(vbuf, NULL)) {
    sitl_law_names(names, sizeof names);
    snprintf(err, errlen, "%s: unknown law '%s' (valid: %s)", kn, sval, names);
    return 1;
  }
  if (strlen(vbuf) >= SITL_LAW_NAME_MAX) {
    snprintf(err, errlen, "%s: law name too long", kn);
    return 1;
  }
  memcpy(dst, vbuf, strlen(vbuf) + 1);
  return 0;
}

/* Index of vbuf in the two words of a two-valued key, -1 for neither. */
static int word_index(const char *vbuf, const char *w0, const char *w1)
{
  if (strcmp(vbuf, w0) == 0) {
    return 0;
  }
  return (strcmp(vbuf, w1) == 0) ? 1 : -1;
}

/* Parse and store an enum key (switch, model, mixer) at dst; the words are
 * sitl_key_word_switch() and co. of the enum values 0 and 1. */
static int store_enum(const struct sitl_key_def *k, char *dst, const char *vbuf, const char *kn,
                      const char *sval, char *err, size_t errlen)
{
  const char *(*name)(int) = (k->type == KT_SWITCH) ? sitl_key_word_switch
                             : (k->type == KT_MODEL) ? sitl_key_word_model
                                                     : sitl_key_word_mixer;
  const int i = word_index(vbuf, name(0), name(1));
  if (i < 0) {
    snprintf(err, errlen, "%s: bad value '%s' (expected %s or %s)", kn, sval, name(0), name(1));
    return 1;
  }
  if (k->type == KT_SWITCH) {
    const enum smc_switch v = (i == 0) ? SMC_SWITCH_SIGN : SMC_SWITCH_TANH;
    memcpy(dst, &v, sizeof v);
  } else if (k->type == KT_MODEL) {
    const enum sitl_plant_model v = (i == 0) ? SITL_PLANT_PAPER : SITL_PLANT_FULL;
    memcpy(dst, &v, sizeof v);
  } else {
    const enum smc_mixer_mode v = (i == 0) ? SMC_MIXER_TESTBED : SMC_MIXER_FLIGHT;
    memcpy(dst, &v, sizeof v);
  }
  return 0;
}

/* Parse and store the value of key k at dst. */
static int store_value(const struct sitl_key_def *k, char *dst, const char *vbuf, const char *kn, const char *sval,
                       char *err, size_t errlen)
{
  char why[160];
  switch (k->type) {
    case KT_LAW:
      return store_law(dst, vbuf, kn, sval, err, errlen);
    case KT_SWITCH:
    case KT_MODEL:
    case KT_MIXER:
      return store_enum(k, dst, vbuf, kn, sval, err, errlen);
    case KT_REF: {
      struct sitl_ref r;
      if (sitl_ref_parse(&r, vbuf, why, sizeof why) != 0) {
        snprintf(err, errlen, "%s: bad value '%s' (%s)", kn, sval, why);
        return 1;
      }
      memcpy(dst, &r, sizeof r);
      return 0;
    }
    case KT_DOUBLE:
    case KT_DOUBLE3:
      return store_double(k, dst, vbuf, kn, sval, err, errlen);
    case KT_INT:
    case KT_UINT:
    case KT_ODD:
    case KT_U64:
      return store_integer(k, dst, vbuf, kn, sval, err, errlen);
  }
  snprintf(err, errlen, "%s: internal: unknown key type", kn);
  return 1;
}

/* The value text as a key reads it: leading blanks, a '#' inline comment
 * (inih only knows ';') and trailing blanks removed; 1 when too long. */
static int trim_value(const char *value, char *vbuf, size_t size)
{
  size_t vn;
  while (*value == ' ' || *value == '\t') {
    value++;
  }
  vn = strlen(value);
  if (vn >= size) {
    return 1;
  }
  memcpy(vbuf, value, vn + 1);
  char *hash = strchr(vbuf, '#');
  if (hash != NULL) {
    *hash = '\0';
  }
  vn = strlen(vbuf);
  while (vn > 0 && (vbuf[vn - 1] == ' ' || vbuf[vn - 1] == '\t' || vbuf[vn - 1] == '\r')) {
    vbuf[--vn] = '\0';
  }
  return 0;
}

int sitl_scenario_set_kv_index(struct sitl_scenario *sc, const char *section, const char *key, const char *value,
                               char *err, size_t errlen, int *index)
{
  char ssec[80], skey[80], sval[80], kn[168];
  const struct sitl_key_def *k;
  char vbuf[256];

  if (sc == NULL || section == NULL || key == NULL || value == NULL) {
    snprintf(err, errlen, "internal: NULL argument");
    return 1;
  }
  sitl_scenario_sanitize(section, ssec, sizeof ssec);
  sitl_scenario_sanitize(key, skey, sizeof skey);
  if (!sitl_key_section_known(section)) {
    snprintf(err, errlen, "unknown section [%s] (key %s.%s)", ssec, ssec, skey);
    return 1;
  }
  k = sitl_key_find(section, key);
  if (k == NULL) {
    snprintf(err, errlen, "unknown key %s.%s", ssec, skey);
    return 1;
  }
  *index = (int)(k - sitl_keys);
  if (trim_value(value, vbuf, sizeof vbuf) != 0) {
    snprintf(err, errlen, "%s.%s: value too long", ssec, skey);
    return 1;
  }
  sitl_scenario_sanitize(vbuf, sval, sizeof sval);
  snprintf(kn, sizeof kn, "%s.%s", ssec, skey);
  return store_value(k, (char *)sc + k->off, vbuf, kn, sval, err, errlen);
}

int sitl_scenario_set_kv(struct sitl_scenario *sc, const char *section, const char *key,
                         const char *value, char *err, size_t errlen)
{
  int index;
  return sitl_scenario_set_kv_index(sc, section, key, value, err, errlen, &index);
}

int sitl_scenario_set(struct sitl_scenario *sc, const char *assignment, char *err, size_t errlen)
{
  return sitl_scenario_set_src(sc, NULL, assignment, err, errlen);
}

int sitl_scenario_set_src(struct sitl_scenario *sc, struct sitl_sources *src, const char *assignment,
                          char *err, size_t errlen)
{
  return sitl_scenario_set_marked(sc, src, assignment, SITL_SRC_SET, err, errlen);
}

int sitl_scenario_set_marked(struct sitl_scenario *sc, struct sitl_sources *src, const char *assignment,
                             int mark, char *err, size_t errlen)
{
  char buf[512];
  char sarg[80];
  char *dot, *eq;
  size_t n;
  if (assignment == NULL) {
    snprintf(err, errlen, "--set: missing argument (expected SECTION.KEY=VALUE)");
    return 1;
  }
  sitl_scenario_sanitize(assignment, sarg, sizeof sarg);
  n = strlen(assignment);
  if (n >= sizeof buf) {
    snprintf(err, errlen, "--set '%s': too long", sarg);
    return 1;
  }
  memcpy(buf, assignment, n + 1);
  eq = strchr(buf, '=');
  if (eq == NULL) {
    snprintf(err, errlen, "--set '%s': expected SECTION.KEY=VALUE (no '=')", sarg);
    return 1;
  }
  *eq = '\0';
  dot = strchr(buf, '.');
  if (dot == NULL || dot == buf || dot[1] == '\0') {
    snprintf(err, errlen, "--set '%s': expected SECTION.KEY=VALUE (no SECTION.KEY before '=')", sarg);
    return 1;
  }
  *dot = '\0';
  /* Trim whitespace around section, key and value. */
  {
    char *s = buf, *k = dot + 1, *v = eq + 1;
    size_t l;
    while (*s == ' ') {
      s++;
    }
    while (*k == ' ') {
      k++;
    }
    l = strlen(k);
    while (l > 0 && k[l - 1] == ' ') {
      k[--l] = '\0';
    }
    int index;
    if (sitl_scenario_set_kv_index(sc, s, k, v, err, errlen, &index) != 0) {
      char inner[400];
      snprintf(inner, sizeof inner, "%s", err);
      snprintf(err, errlen, "--set: %s", inner);
      return 1;
    }
    if (src != NULL) {
      src->line[index] = mark;
    }
  }
  return 0;
}

/* ---- Axis references (ref.* keys) ---- */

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
