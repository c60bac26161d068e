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
 * @file sw/sitl/mc/mc_launch_report.c
 * @brief The campaign report (--report, also after --merge): tools/mc_report.py
 *        started on the finished CSV, its exit status checked. The script
 *        gets this executable (--smc-mc) to read the runs columns from its
 *        --describe.
 *
 * The script is found next to the executable (the build copies it there,
 * sw/sitl/mc/CMakeLists.txt), or where SMC_MC_REPORT says: the program does
 * not depend on where its sources were.
 */

#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "mc.h"

extern char **environ;

#define MC_REPORT_NAME "mc_report.py"

/* SMC_MC_REPORT, else mc_report.py in the directory of this executable
 * (/proc/self/exe). 0, or 1 with the message printed. */
static int report_script(char *buf, size_t len)
{
  const char *env = getenv("SMC_MC_REPORT");
  if (env != NULL && env[0] != '\0') {
    snprintf(buf, len, "%s", env);
    return 0;
  }
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1u);
  char *slash = (n > 0) ? memchr(exe, '/', (size_t)n) : NULL;
  if (slash != NULL) {
    exe[n] = '\0';
    slash = strrchr(exe, '/');
    *slash = '\0';
    const int w = snprintf(buf, len, "%s/" MC_REPORT_NAME, exe);
    if (w > 0 && (size_t)w < len && access(buf, R_OK) == 0) {
      return 0;
    }
  }
  fprintf(stderr, "smc_mc: --report: cannot find " MC_REPORT_NAME " next to the executable%s%s "
          "(the build puts it there; or set SMC_MC_REPORT to tools/" MC_REPORT_NAME ")\n",
          slash != NULL ? " in " : "", slash != NULL ? exe : "");
  return 1;
}

/** Whether --report can find its script, checked before any run: 0, or MC_EXIT_INPUT (message printed). */
int mc_launch_report_check(void)
{
  char script[4200];
  return (report_script(script, sizeof script) != 0) ? MC_EXIT_INPUT : 0;
}

/** Run mc_report.py (PYTHON or /usr/bin/python3) on the CSV. */
int mc_launch_report(const char *csv, const char *dir, const char *scenario, const char *meta)
{
  char self[4096];
  const ssize_t ns = readlink("/proc/self/exe", self, sizeof self - 1u);
  if (ns <= 0) {
    fprintf(stderr, "smc_mc: --report: /proc/self/exe: %s\n", strerror(errno));
    return 1;
  }
  self[ns] = '\0';
  const char *py = getenv("PYTHON");
  if (py == NULL || py[0] == '\0') {
    py = "/usr/bin/python3";
  }
  char script[4200];
  if (report_script(script, sizeof script) != 0) {
    return 1;
  }
  char *argv[] = { (char *)py, script, (char *)"--runs", (char *)csv, (char *)"--out", (char *)dir,
                   (char *)"--scenario", (char *)scenario, (char *)"--meta", (char *)meta,
                   (char *)"--smc-mc", self, NULL };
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
