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
 * @file sitl/sitl_scenario_number.c
 * @brief Strict numbers of the scenario keys, and their shortest round-trip text
 *        (sitl_scenario_keys.h).
 */

#include "sitl_scenario_keys.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Strict number: the whole (whitespace-trimmed) text is one finite normal
 * (or zero) double, or "inf"/"+inf" when allow_inf. */
enum sitl_num_why sitl_parse_number(const char *s, bool allow_inf, double *out)
{
  char *end = NULL;
  double v;
  while (*s == ' ' || *s == '\t') {
    s++;
  }
  if (*s == '\0') {
    return NUM_SYNTAX;
  }
  if (allow_inf && (strcmp(s, "inf") == 0 || strcmp(s, "+inf") == 0)) {
    *out = INFINITY;
    return NUM_OK;
  }
  /* strtod accepts hex floats, "nan", "infinity": refuse anything non-decimal. */
  for (const char *p = s; *p != '\0'; p++) {
    if (strchr("0123456789+-.eE \t", *p) == NULL) {
      return NUM_SYNTAX;
    }
  }
  errno = 0;
  v = strtod(s, &end);
  if (end == s) {
    return NUM_SYNTAX;
  }
  while (*end == ' ' || *end == '\t') {
    end++;
  }
  if (*end != '\0') {
    return NUM_SYNTAX;
  }
  /* ERANGE: overflow (+-HUGE_VAL) or underflow (a subnormal or 0 for a
   * nonzero text); an exact subnormal is refused the same way. */
  if (errno == ERANGE || !isfinite(v) || (v != 0.0 && !isnormal(v))) {
    return (isinf(v) || fabs(v) >= 1.0) ? NUM_HUGE : NUM_TINY;
  }
  *out = v;
  return NUM_OK;
}

bool sitl_parse_double(const char *s, bool allow_inf, double *out)
{
  return sitl_parse_number(s, allow_inf, out) == NUM_OK;
}

/* Strict integer (decimal, optional sign) within [lo, hi]. */
bool sitl_parse_int(const char *s, long long lo, long long hi, long long *out)
{
  char *end = NULL;
  long long v;
  while (*s == ' ' || *s == '\t') {
    s++;
  }
  if (*s == '\0') {
    return false;
  }
  for (const char *p = s; *p != '\0'; p++) {
    if (strchr("0123456789+- \t", *p) == NULL) {
      return false;
    }
  }
  errno = 0;
  v = strtoll(s, &end, 10);
  if (end == s || errno == ERANGE) {
    return false;
  }
  while (*end == ' ' || *end == '\t') {
    end++;
  }
  if (*end != '\0' || v < lo || v > hi) {
    return false;
  }
  *out = v;
  return true;
}

/* Unsigned 64-bit decimal (run.seed). */
bool sitl_parse_u64(const char *s, uint64_t *out)
{
  uint64_t v = 0;
  bool any = false;
  while (*s == ' ' || *s == '\t') {
    s++;
  }
  if (*s == '+') {
    s++;
  }
  for (; *s >= '0' && *s <= '9'; s++) {
    uint64_t d = (uint64_t)(*s - '0');
    if (v > (UINT64_MAX - d) / 10u) {
      return false;
    }
    v = v * 10u + d;
    any = true;
  }
  while (*s == ' ' || *s == '\t') {
    s++;
  }
  if (!any || *s != '\0') {
    return false;
  }
  *out = v;
  return true;
}

/* Shortest of %.15g / %.16g / %.17g that reads back to the same double. */
void sitl_fmt_double(double v, char *buf, size_t len)
{
  for (int prec = 15; prec <= 17; prec++) {
    snprintf(buf, len, "%.*g", prec, v);
    if (strtod(buf, NULL) == v) {
      return;
    }
  }
}
