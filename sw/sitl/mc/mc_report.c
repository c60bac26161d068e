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
 * @file sw/sitl/mc/mc_report.c
 * @brief The campaign report (--report, also after --merge): tools/mc_report.py
 *        run on the finished CSV, its exit status checked.
 */

#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "mc.h"

extern char **environ;

/** Run tools/mc_report.py (PYTHON or /usr/bin/python3) on the CSV. */
int mc_report(const char *csv, const char *dir, const char *scenario, const char *meta)
{
  const char *py = getenv("PYTHON");
  if (py == NULL || py[0] == '\0') {
    py = "/usr/bin/python3";
  }
  const char *script = getenv("SMC_MC_REPORT");
  if (script == NULL || script[0] == '\0') {
    script = SMC_SOURCE_DIR "/tools/mc_report.py";
  }
  char *argv[] = { (char *)py, (char *)script, (char *)"--runs", (char *)csv, (char *)"--out", (char *)dir,
                   (char *)"--scenario", (char *)scenario, (char *)"--meta", (char *)meta, NULL };
  pid_t pid;
  const int e = posix_spawnp(&pid, py, NULL, NULL, argv, environ);
  if (e != 0) {
    fprintf(stderr, "smc_mc: --report: cannot start %s: %s\n", py, strerror(e));
    return 1;
  }
  int st = 0;
  while (waitpid(pid, &st, 0) < 0) {
    if (errno != EINTR) {
      fprintf(stderr, "smc_mc: --report: waitpid: %s\n", strerror(errno));
      return 1;
    }
  }
  if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
    fprintf(stderr, "smc_mc: --report: %s %s failed (status %d)\n", py, script,
            WIFEXITED(st) ? WEXITSTATUS(st) : -1);
    return 1;
  }
  return 0;
}
