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
 * @file sitl/sitl_scenario_load.c
 * @brief Loading a scenario from INI text (inih) or a file, with the line of
 *        every key.
 *
 * inih does the lexing; the line counting is ours (this build of inih does
 * not pass line numbers to the handler): a custom reader counts the lines it
 * hands to inih, and truncates overlong lines itself so that a line number
 * always means the physical line.
 */

#include "sitl_scenario.h"

#include <errno.h>
#include <ini.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "sitl_law_sections.h"
#include "sitl_scenario_keys.h"

/** Line length we accept (inih's INI_MAX_LINE is 200 in this build). */
#define SITL_LINE_MAX 190

struct load_ctx {
  struct sitl_scenario *sc;
  const char *name;  ///< file name or "<string>"
  const char *text;  ///< the text (a file is read whole first: sitl_scenario_read_text)
  size_t pos;
  int line;          ///< physical line last handed to inih
  int long_line;     ///< first overlong line (0 = none)
  int cur_truncated; ///< the line last handed to inih was truncated
  int failed;        ///< line of the first handler error (0 = none)
  int odd_line;      ///< first line of a construct inih accepts but we refuse (0 = none)
  const char *odd_why; ///< what that construct is
  struct sitl_sources *src; ///< where to record each key's line, or NULL
  char *err;
  size_t errlen;
};

/*
 * Constructs inih accepts that a scenario refuses (docs/SITL.md section 1):
 * an indented line (inih joins it to the previous key as a second value of
 * that key, so "duration = 1" then "  5" would set 5), ':' as the key
 * separator, and text after a section's ']'. NULL when the line is fine.
 */
static const char *odd_construct(const char *line, size_t n)
{
  size_t i = 0u;
  while (i < n && (line[i] == ' ' || line[i] == '\t')) {
    i++;
  }
  if (i == n || line[i] == ';' || line[i] == '#' || line[i] == '\r') {
    return NULL; /* blank or comment */
  }
  if (i > 0u) {
    return "indented line (an INI continuation line: inih would take it as another value of the key before; "
           "write key = value at the start of the line)";
  }
  if (line[0] == '[') {
    const char *close = memchr(line, ']', n);
    if (close == NULL) {
      return NULL; /* inih's own syntax error */
    }
    for (const char *q = close + 1; q < line + n && *q != ';' && *q != '#'; q++) {
      if (*q != ' ' && *q != '\t' && *q != '\r') {
        return "text after the section's ']' (write it on a line of its own)";
      }
    }
    return NULL;
  }
  const size_t eq = strcspn(line, "=:");
  if (eq < n && line[eq] == ':') {
    return "':' as the separator (write key = value)";
  }
  return NULL;
}

/* fgets-like reader: one physical line (truncated to SITL_LINE_MAX, rest
 * discarded and flagged), counted. */
static char *load_reader(char *str, int num, void *stream)
{
  struct load_ctx *c = stream;
  int cap = num - 2; /* room for '\n' and NUL */
  int n = 0;
  int ch;
  bool any = false, truncated = false;
  if (cap > SITL_LINE_MAX) {
    cap = SITL_LINE_MAX;
  }
  if (cap < 1) {
    return NULL;
  }
  for (;;) {
    ch = (unsigned char)c->text[c->pos];
    if (ch == '\0') {
      break;
    }
    c->pos++;
    any = true;
    if (ch == '\n') {
      break;
    }
    if (n < cap) {
      str[n++] = (char)ch;
    } else {
      truncated = true;
    }
  }
  if (!any) {
    return NULL;
  }
  c->line++;
  c->cur_truncated = truncated;
  if (c->odd_line == 0 && (c->odd_why = odd_construct(str, (size_t)n)) != NULL) {
    c->odd_line = c->line;
  }
  if (truncated && c->long_line == 0) {
    c->long_line = c->line;
  }
  str[n++] = '\n';
  str[n] = '\0';
  return str;
}

static int load_handler(void *user, const char *section, const char *name, const char *value)
{
  struct load_ctx *c = user;
  char msg[400];
  if (c->failed) {
    return 1; /* keep only the first error */
  }
  if (value == NULL) {
    value = "";
  }
  if (c->cur_truncated) {
    snprintf(c->err, c->errlen, "%s:%d: line longer than %d characters", c->name, c->line, SITL_LINE_MAX);
    c->failed = c->line;
    return 0;
  }
  if (section[0] == '\0') {
    char skey[80];
    sitl_scenario_sanitize(name, skey, sizeof skey);
    snprintf(c->err, c->errlen, "%s:%d: key '%s' outside any [section]", c->name, c->line, skey);
    c->failed = c->line;
    return 0;
  }
  if (strncmp(section, SITL_LAW_SECTION_PREFIX, strlen(SITL_LAW_SECTION_PREFIX)) == 0) {
    if (sitl_law_sections_add(c->sc, section, name, value, msg, sizeof msg) != 0) {
      snprintf(c->err, c->errlen, "%s:%d: %s", c->name, c->line, msg);
      c->failed = c->line;
      return 0;
    }
  } else {
    int index;
    if (sitl_scenario_set_kv_index(c->sc, section, name, value, msg, sizeof msg, &index) != 0) {
      snprintf(c->err, c->errlen, "%s:%d: %s", c->name, c->line, msg);
      c->failed = c->line;
      return 0;
    }
    if (c->src != NULL) {
      c->src->line[index] = c->line;
    }
  }
  return 1;
}

static int load_common(struct load_ctx *c)
{
  int rc = ini_parse_stream(load_reader, c, load_handler, c);
  /* inih returns the line of its first error, ours included: a syntax
   * error on an earlier line than our first handler error wins. */
  if (c->odd_line != 0 && (c->failed == 0 || c->odd_line < c->failed) && !(rc > 0 && rc < c->odd_line)) {
    snprintf(c->err, c->errlen, "%s:%d: %s", c->name, c->odd_line, c->odd_why);
    return 1;
  }
  if (c->failed && !(rc > 0 && rc < c->failed)) {
    return 1;
  }
  if (c->long_line != 0) {
    snprintf(c->err, c->errlen, "%s:%d: line longer than %d characters", c->name, c->long_line,
             SITL_LINE_MAX);
    return 1;
  }
  if (rc > 0) {
    snprintf(c->err, c->errlen, "%s:%d: syntax error (expected [section] or key = value)", c->name, rc);
    return 1;
  }
  if (rc != 0) {
    snprintf(c->err, c->errlen, "%s: parse error %d", c->name, rc);
    return 1;
  }
  return 0;
}

int sitl_scenario_load_file(struct sitl_scenario *sc, const char *path, char *err, size_t errlen)
{
  return sitl_scenario_load_file_src(sc, NULL, path, err, errlen);
}

int sitl_scenario_load_file_src(struct sitl_scenario *sc, struct sitl_sources *src, const char *path,
                                char *err, size_t errlen)
{
  char *text;
  int rc;
  if (path == NULL) {
    snprintf(err, errlen, "no scenario file given");
    return 1;
  }
  text = sitl_scenario_read_text(path, err, errlen);
  if (text == NULL) {
    return 1;
  }
  rc = sitl_scenario_load_text_src(sc, src, path, text, err, errlen);
  free(text);
  return rc;
}

int sitl_scenario_load_string(struct sitl_scenario *sc, const char *text, char *err, size_t errlen)
{
  return sitl_scenario_load_text_src(sc, NULL, "<string>", text, err, errlen);
}

int sitl_scenario_load_text_src(struct sitl_scenario *sc, struct sitl_sources *src, const char *name,
                                const char *text, char *err, size_t errlen)
{
  struct load_ctx c;
  memset(&c, 0, sizeof c);
  if (text == NULL || name == NULL) {
    snprintf(err, errlen, "%s: NULL text", name != NULL ? name : "<string>");
    return 1;
  }
  c.text = text;
  c.sc = sc;
  c.src = src;
  c.name = name;
  c.err = err;
  c.errlen = errlen;
  if (src != NULL) {
    src->file = name;
  }
  return load_common(&c);
}

/** Largest scenario file read (a scenario is a few KiB; /dev/zero is not one). */
#define SITL_SCENARIO_MAX_BYTES ((size_t)1 << 20)

char *sitl_scenario_read_text(const char *path, char *err, size_t errlen)
{
  struct stat st;
  size_t len;
  char *text;
  FILE *fp;
  bool bad;
  /* fopen(dir, "rb") succeeds on Linux and its first read fails: say what
   * it is rather than how reading it failed. */
  if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
    snprintf(err, errlen, "%s: is a directory (expected an INI scenario file)", path);
    return NULL;
  }
  fp = fopen(path, "rb");
  if (fp == NULL) {
    snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    return NULL;
  }
  text = malloc(SITL_SCENARIO_MAX_BYTES + 1u);
  if (text == NULL) {
    fclose(fp);
    snprintf(err, errlen, "%s: out of memory", path);
    return NULL;
  }
  errno = 0;
  len = fread(text, 1u, SITL_SCENARIO_MAX_BYTES + 1u, fp);
  bad = true;
  if (ferror(fp)) {
    /* A read error (EISDIR, EIO) is not the end of the file. */
    snprintf(err, errlen, "%s: read error after %zu bytes: %s", path, len, strerror(errno != 0 ? errno : EIO));
  } else if (len > SITL_SCENARIO_MAX_BYTES) {
    snprintf(err, errlen, "%s: larger than %zu bytes: not a scenario file", path, SITL_SCENARIO_MAX_BYTES);
  } else {
    bad = false;
  }
  fclose(fp);
  if (bad) {
    free(text);
    return NULL;
  }
  /* A NUL in a file must not end the text silently. */
  for (size_t i = 0; i < len; i++) {
    text[i] = (text[i] == '\0') ? ' ' : text[i];
  }
  text[len] = '\0';
  return text;
}
