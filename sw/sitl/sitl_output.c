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
 * @file sitl/sitl_output.c
 * @brief Temporary-file-and-rename outputs (sitl_output.h), and the one
 *        close-check-rename step every writer of the project uses. POSIX.
 *
 * smc_mc's runs CSV keeps its own temporary name (PATH.partial, created
 * with O_EXCL and kept on failure, so that --resume finds it: mc_out.c);
 * it finishes through sitl_file_close_checked()/sitl_file_commit() too.
 */

#define _XOPEN_SOURCE 700 /* mkstemp, fdopen, realpath, fchmod */

#include "sitl_output.h"

#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Temporary files to remove if the process is interrupted (the handler may
 * only call async-signal-safe functions: unlink, signal, raise). */
#define SITL_OUT_MAX_PENDING 8
static const char *volatile pending[SITL_OUT_MAX_PENDING];

static void on_signal(int sig)
{
  for (int i = 0; i < SITL_OUT_MAX_PENDING; i++) {
    if (pending[i] != NULL) {
      unlink(pending[i]);
    }
  }
  signal(sig, SIG_DFL);
  raise(sig);
}

static void pending_set(const char *tmp, int add)
{
  static int handlers;
  for (int i = 0; i < SITL_OUT_MAX_PENDING; i++) {
    if (add ? pending[i] == NULL : pending[i] == tmp) {
      pending[i] = add ? tmp : NULL;
      break;
    }
  }
  if (add && !handlers) {
    /* Every catchable signal that ends the process (docs/SITL.md 1.1):
     * the temporary files go, then the process dies of that signal. */
    static const int sigs[] = { SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGUSR1, SIGUSR2, SIGALRM,
                                SIGVTALRM, SIGPROF, SIGXCPU, SIGXFSZ };
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
      signal(sigs[i], on_signal);
    }
    handlers = 1;
  }
}

/* Canonical name of a path that may not exist yet: realpath of the file, or
 * of its directory followed by its last component. "" when neither resolves. */
static void canonical(const char *path, char *buf, size_t len)
{
  char dir[SITL_OUT_PATH_MAX], *slash, *r;
  buf[0] = '\0';
  r = realpath(path, NULL);
  if (r == NULL) {
    snprintf(dir, sizeof dir, "%s", path);
    slash = strrchr(dir, '/');
    if (slash == dir) {
      r = realpath("/", NULL);
    } else if (slash != NULL) {
      *slash = '\0';
      r = realpath(dir, NULL);
    } else {
      r = realpath(".", NULL);
    }
    if (r != NULL) {
      snprintf(buf, len, "%s/%s", strcmp(r, "/") == 0 ? "" : r, slash != NULL ? slash + 1 : path);
    }
  } else {
    snprintf(buf, len, "%s", r);
  }
  free(r);
}

static int same_file(const char *a, const char *b)
{
  struct stat sa, sb;
  char ca[SITL_OUT_PATH_MAX], cb[SITL_OUT_PATH_MAX];
  if (strcmp(a, "-") == 0 || strcmp(b, "-") == 0) {
    return strcmp(a, b) == 0;
  }
  if (stat(a, &sa) == 0 && stat(b, &sb) == 0) {
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  }
  canonical(a, ca, sizeof ca);
  canonical(b, cb, sizeof cb);
  return ca[0] != '\0' && strcmp(ca, cb) == 0;
}

int sitl_output_distinct(const char *opt, const char *path, const char *const *others,
                         const char *const *others_opt, size_t n, char *err, size_t errlen)
{
  for (size_t i = 0; i < n; i++) {
    if (path != NULL && others[i] != NULL && same_file(path, others[i])) {
      snprintf(err, errlen, "%s %s: same file as %s %s (refused: one would overwrite the other)", opt, path,
               others_opt[i], others[i]);
      return SITL_OUT_INPUT;
    }
  }
  return SITL_OUT_OK;
}

static int refuse(const struct sitl_output *o, const char *why, int e, char *err, size_t errlen)
{
  snprintf(err, errlen, "%s %s: %s%s%s", o->opt, o->path, why, e ? ": " : "", e ? strerror(e) : "");
  return SITL_OUT_INPUT;
}

/* Write straight into o->target (stdout, a device, a FIFO). */
static int open_in_place(struct sitl_output *o, char *err, size_t errlen)
{
  o->tmp[0] = '\0';
  o->fp = (strcmp(o->path, "-") == 0) ? stdout : fopen(o->target, "w");
  return (o->fp == NULL) ? refuse(o, "cannot open for writing", errno, err, errlen) : SITL_OUT_OK;
}

/* A temporary file beside o->target, with the mode a new file would get. */
static int open_beside(struct sitl_output *o, char *err, size_t errlen)
{
  char *slash = strrchr(o->target, '/');
  int fd, w;
  mode_t mask = umask(0);
  umask(mask);
  if (slash == NULL) {
    w = snprintf(o->tmp, sizeof o->tmp, ".%s.XXXXXX", o->target);
  } else {
    w = snprintf(o->tmp, sizeof o->tmp, "%.*s/.%s.XXXXXX", (int)(slash - o->target), o->target, slash + 1);
  }
  if (w < 0 || (size_t)w >= sizeof o->tmp) {
    return refuse(o, "path too long", 0, err, errlen);
  }
  fd = mkstemp(o->tmp);
  if (fd < 0) {
    int e = errno;
    struct stat st;
    char *x = strrchr(o->tmp, '/');
    if (x != NULL) {
      *x = '\0';
    }
    if (e == ENOENT && stat(x != NULL ? o->tmp : ".", &st) != 0) {
      o->tmp[0] = '\0';
      return refuse(o, "cannot open: its directory does not exist", 0, err, errlen);
    }
    o->tmp[0] = '\0';
    return refuse(o, "cannot open: cannot create a temporary file beside it", e, err, errlen);
  }
  (void)fchmod(fd, (mode_t)(0666 & ~mask));
  o->fp = fdopen(fd, "w");
  if (o->fp == NULL) {
    int e = errno;
    close(fd);
    unlink(o->tmp);
    o->tmp[0] = '\0';
    return refuse(o, "cannot open", e, err, errlen);
  }
  pending_set(o->tmp, 1);
  return SITL_OUT_OK;
}

int sitl_output_open(struct sitl_output *o, const char *opt, const char *path, char *err, size_t errlen)
{
  struct stat st;
  char *real;
  memset(o, 0, sizeof *o);
  o->opt = opt;
  o->path = path;
  if (path == NULL || path[0] == '\0') {
    snprintf(err, errlen, "%s: empty path", opt);
    return SITL_OUT_INPUT;
  }
  snprintf(o->target, sizeof o->target, "%s", path);
  if (strcmp(path, "-") == 0) {
    return open_in_place(o, err, errlen);
  }
  if (stat(path, &st) != 0) {
    const int e = errno;
    if (e == ENOENT && lstat(path, &st) == 0 && S_ISLNK(st.st_mode)) {
      return refuse(o, "a symbolic link to nothing (refused: give the file itself)", 0, err, errlen);
    }
    return (e == ENOENT) ? open_beside(o, err, errlen) : refuse(o, "cannot open", e, err, errlen);
  }
  if (S_ISDIR(st.st_mode)) {
    return refuse(o, "is a directory (expected a file name)", 0, err, errlen);
  }
  if (!S_ISREG(st.st_mode)) {
    return open_in_place(o, err, errlen);
  }
  /* Replace the file a symlink points to, not the link. */
  real = realpath(path, NULL);
  if (real != NULL) {
    snprintf(o->target, sizeof o->target, "%s", real);
    free(real);
  }
  return open_beside(o, err, errlen);
}

int sitl_file_close_checked(FILE *fp, int sync)
{
  int bad = 0, e = 0;
  if (fflush(fp) != 0 || ferror(fp) || (sync && fsync(fileno(fp)) != 0)) {
    bad = 1;
    e = errno;
  }
  if (fp != stdout && fclose(fp) != 0 && !bad) {
    bad = 1;
    e = errno;
  }
  errno = e;
  return bad ? -1 : 0;
}

int sitl_file_commit(FILE *fp, const char *tmp, const char *target, int sync)
{
  if (sitl_file_close_checked(fp, sync) != 0) {
    return -1;
  }
  return (rename(tmp, target) != 0) ? -1 : 0;
}

int sitl_output_finish(struct sitl_output *o, char *err, size_t errlen)
{
  if (o->fp == NULL) {
    return SITL_OUT_OK;
  }
  const int bad = sitl_file_close_checked(o->fp, 0);
  const int e = errno;
  o->fp = NULL;
  if (bad) {
    snprintf(err, errlen, "%s %s: write error: %s%s", o->opt, o->path, e ? strerror(e) : "I/O error",
             o->tmp[0] ? " (earlier file left untouched)" : "");
    sitl_output_abort(o);
    return SITL_OUT_IO;
  }
  return SITL_OUT_OK;
}

int sitl_output_commit(struct sitl_output *o, char *err, size_t errlen)
{
  if (o->tmp[0] == '\0') {
    return SITL_OUT_OK;
  }
  if (rename(o->tmp, o->target) != 0) {
    int e = errno;
    snprintf(err, errlen, "%s %s: cannot rename %s into place: %s", o->opt, o->path, o->tmp, strerror(e));
    sitl_output_abort(o);
    return SITL_OUT_IO;
  }
  pending_set(o->tmp, 0);
  o->tmp[0] = '\0';
  return SITL_OUT_OK;
}

void sitl_output_abort(struct sitl_output *o)
{
  if (o->fp != NULL && o->fp != stdout) {
    fclose(o->fp);
  }
  o->fp = NULL;
  if (o->tmp[0] != '\0') {
    unlink(o->tmp);
    pending_set(o->tmp, 0);
    o->tmp[0] = '\0';
  }
}
