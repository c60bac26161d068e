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
 * @file sw/sitl/mc/mc_out.c
 * @brief smc_mc's output files (docs/SCALING.md section 2).
 *
 * Rows are streamed to PATH.partial (beside PATH, so the final rename stays
 * on one file system), each written and flushed as soon as the rows before
 * it are; beside it PATH.partial.meta names the campaign (scenario hash,
 * seed, runs, laws, shard). On success the partial file is renamed to PATH
 * (an earlier PATH is replaced only then); on SIGINT/SIGTERM or a failed
 * write it stays, and --resume checks its .meta, keeps its complete rows
 * and runs the rest. Every finished file gets PATH.meta (read by --merge
 * and by --resume of a finished campaign). PATH.partial is locked while
 * written, so a second smc_mc on the same --out is refused.
 * A target that exists and is not a regular file (/dev/stdout, /dev/full,
 * a pipe) is written in place, every write checked, without resume. A
 * symbolic link to a regular file: that file is replaced (PATH.partial
 * beside it), the link stays; a link to nothing is refused.
 */

#define _XOPEN_SOURCE 700 /* realpath */

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mc.h"
#include "sitl_output.h"

/* "smc_mc: OPT PATH: WHAT: strerror(errno)", exit 1. */
static int io_fail(const char *opt, const char *path, const char *what)
{
  fprintf(stderr, "smc_mc: %s %s: %s: %s\n", opt, path, what, strerror(errno));
  return MC_EXIT_IO;
}

/** Where the output goes; refuses a directory and the scenario file itself. */
int mc_out_prepare(struct mc_out *o, const char *path, const char *scenario)
{
  struct stat st, ss;
  memset(o, 0, sizeof *o);
  if (path[0] == '\0' || strlen(path) + 16u >= sizeof o->path) {
    fprintf(stderr, "smc_mc: --out '%s': empty or too long a path\n", path);
    return MC_EXIT_INPUT;
  }
  const int link = (lstat(path, &st) == 0 && S_ISLNK(st.st_mode));
  if (link && stat(path, &ss) != 0) {
    fprintf(stderr, "smc_mc: --out %s: a symbolic link to nothing (refused: give the file itself)\n", path);
    return MC_EXIT_INPUT;
  }
  snprintf(o->path, sizeof o->path, "%s", path);
  if (link && stat(path, &st) == 0 && S_ISREG(st.st_mode)) {
    /* A link to a file: the file it points to is replaced, the link stays (as smc_sitl does). */
    char *real = realpath(path, NULL);
    if (real != NULL && strlen(real) + 16u < sizeof o->path) {
      snprintf(o->path, sizeof o->path, "%s", real);
    }
    free(real);
  }
  snprintf(o->tmp, sizeof o->tmp, "%.*s.partial", (int)sizeof o->path - 16, o->path);
  snprintf(o->meta, sizeof o->meta, "%.*s.partial.meta", (int)sizeof o->path - 16, o->path);
  if (stat(path, &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      fprintf(stderr, "smc_mc: --out %s: is a directory\n", path);
      return MC_EXIT_INPUT;
    }
    if (scenario != NULL && stat(scenario, &ss) == 0 && ss.st_dev == st.st_dev && ss.st_ino == st.st_ino) {
      fprintf(stderr, "smc_mc: --out %s: is the scenario file %s\n", path, scenario);
      return MC_EXIT_INPUT;
    }
    if (!S_ISREG(st.st_mode)) {
      o->direct = 1;
      snprintf(o->tmp, sizeof o->tmp, "%s", path);
    }
  }
  return 0;
}

/* Write the .meta sidecar of the partial file. */
static int write_partial_meta(struct mc_out *o, const struct mc_campaign *c)
{
  struct mc_meta m;
  if (o->direct) {
    return 0;
  }
  mc_meta_of(c, &m);
  return mc_meta_write(o->meta, &m);
}

/** A new output with its header; an existing PATH.partial is never overwritten. */
int mc_out_create(struct mc_out *o, const struct mc_campaign *c)
{
  if (o->direct) {
    o->fp = fopen(o->tmp, "w");
  } else {
    const int fd = open(o->tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
    if (fd < 0 && errno == EEXIST) {
      fprintf(stderr, "smc_mc: --out %s: %s exists (an interrupted campaign): rerun with --resume, "
              "or remove it\n", o->path, o->tmp);
      return MC_EXIT_INPUT;
    }
    o->fp = (fd >= 0) ? fdopen(fd, "w") : NULL;
  }
  if (o->fp == NULL) {
    return io_fail("--out", o->tmp, "cannot create");
  }
  int rc = mc_out_lock(o);
  rc = (rc == 0 && c != NULL) ? write_partial_meta(o, c) : rc;
  if (rc != 0) {
    mc_out_close(o);
    unlink(o->tmp);
    return rc;
  }
  o->created = 1;
  o->rows = -1; /* the header is not a row */
  return mc_out_line(o, mc_csv_header_for((c != NULL) ? c->fault_cols : o->fault_cols));
}

/** Append one line and flush it; @return 0 or MC_EXIT_IO. */
int mc_out_line(struct mc_out *o, const char *line)
{
  if (fputs(line, o->fp) == EOF || fflush(o->fp) != 0) {
    return io_fail("--out", o->tmp, "write failed");
  }
  o->rows++;
  return 0;
}

/** Flush, sync, close and rename into place; PATH.meta names what it holds (docs/SCALING.md section 2). */
int mc_out_commit(struct mc_out *o, const struct mc_meta *m)
{
  FILE *fp = o->fp;
  o->fp = NULL;
  if (sitl_file_close_checked(fp, !o->direct) != 0) {
    return io_fail("--out", o->tmp, "write failed");
  }
  if (o->direct) {
    return 0;
  }
  if (m != NULL) {
    char meta[MC_PATH_LEN + 8];
    snprintf(meta, sizeof meta, "%s.meta", o->path);
    if (mc_meta_write(meta, m) != 0) {
      return MC_EXIT_IO;
    }
  }
  if (rename(o->tmp, o->path) != 0) {
    return io_fail("--out", o->path, "cannot rename the finished file into place");
  }
  unlink(o->meta);
  return 0;
}

/**
 * Lock PATH.partial for this process (a POSIX record lock, released when
 * it ends however it ends): a second smc_mc on the same --out is refused
 * instead of writing into the first one's file.
 */
int mc_out_lock(const struct mc_out *o)
{
  struct flock fl;
  memset(&fl, 0, sizeof fl);
  fl.l_type = F_WRLCK;
  fl.l_whence = SEEK_SET;
  if (o->direct || fcntl(fileno(o->fp), F_SETLK, &fl) == 0) {
    return 0;
  }
  if (errno == EACCES || errno == EAGAIN) {
    fprintf(stderr, "smc_mc: --out %s: %s is being written by another smc_mc: wait for it, or stop it first\n",
            o->path, o->tmp);
    return MC_EXIT_INPUT;
  }
  return io_fail("--out", o->tmp, "cannot lock");
}

/** Close without committing: the partial file stays (interrupt, failure). */
void mc_out_close(struct mc_out *o)
{
  if (o->fp != NULL) {
    fclose(o->fp);
    o->fp = NULL;
  }
  if (!o->direct && o->created && o->rows <= 0) {
    unlink(o->tmp); /* nothing worth resuming */
    unlink(o->meta);
  }
}

/**
 * --report DIR, checked before any run: its script is there, and DIR is an
 * existing directory, or one level created in an existing one (a deep tree
 * is a typo, not a request).
 */
int mc_check_report_dir(const char *dir)
{
  struct stat st;
  if (mc_launch_report_check() != 0) {
    return MC_EXIT_INPUT;
  }
  if (stat(dir, &st) == 0) {
    if (!S_ISDIR(st.st_mode)) {
      fprintf(stderr, "smc_mc: --report %s: exists and is not a directory\n", dir);
      return MC_EXIT_INPUT;
    }
    if (access(dir, W_OK | X_OK) != 0) {
      return io_fail("--report", dir, "cannot write in it");
    }
    return 0;
  }
  if (mkdir(dir, 0777) != 0) {
    return io_fail("--report", dir, "cannot create it (its parent must exist)");
  }
  return 0;
}
