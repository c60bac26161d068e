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
 * @file tests/xml/xml_scan.h
 * @brief The two readers the XML tests share: a repository file read whole,
 *        and one attribute of an element (test_defaults.c, test_params.c).
 */

#ifndef XML_SCAN_H
#define XML_SCAN_H

#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/** Whole file root/rel (heap, up to 1 MiB), or abort. */
static inline char *xml_slurp(const char *root, const char *rel)
{
  char path[512];
  snprintf(path, sizeof path, "%s/%s", root, rel);
  FILE *fp = fopen(path, "rb");
  CK_REQUIRE(fp != NULL, "cannot open %s", path);
  char *buf = calloc(1, 1u << 20);
  size_t n = fread(buf, 1, (1u << 20) - 1, fp);
  fclose(fp);
  buf[n] = '\0';
  return buf;
}

/** Attribute attr="..." of the element starting at el (bounded by its '>'),
 *  into out; 1 if absent. */
static inline int xml_attr(const char *el, const char *attr, char *out, size_t len)
{
  char key[64];
  const char *end = strchr(el, '>');
  snprintf(key, sizeof key, " %s=\"", attr);
  const char *p = strstr(el, key);
  if (p == NULL || end == NULL || p > end) {
    return 1;
  }
  p += strlen(key);
  const char *q = strchr(p, '"');
  snprintf(out, len, "%.*s", (int)(q - p), p);
  return 0;
}

#endif /* XML_SCAN_H */
