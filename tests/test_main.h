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
 * @file tests/test_main.h
 * @brief The one runner of the C and C++ unit tests (check framework):
 *        assertion helpers and the main() bodies.
 *
 * Every unit-test executable links the CMake target `smc_test_main` (which
 * brings check and this directory's include path), includes this header,
 * builds its Suite with check's own API (suite_create, tcase_create,
 * tcase_add_test, tcase_set_timeout) and ends with
 *
 *     int main(void) { return test_run_suite(my_suite()); }
 *
 * or, for an executable whose suites CTest runs one at a time by name,
 * test_run_named(argc, argv, names, n, make_suite).
 */

#ifndef TEST_MAIN_H
#define TEST_MAIN_H

#include <check.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/*
 * check's ck_assert* record the location of every passing assertion (a
 * write to its IPC file); some loops make millions of them, so these
 * helpers call into check only on failure.
 */

/** Fail with a printf message unless cond holds. */
#define CK_REQUIRE(cond, ...)                                                            \
  do {                                                                                   \
    if (!(cond)) {                                                                       \
      ck_abort_msg(__VA_ARGS__);                                                         \
    }                                                                                    \
  } while (0)

/** |got - ref| <= tol, printing both values (floats promoted explicitly). */
#define CK_CLOSE(got, ref, tol)                                                          \
  do {                                                                                   \
    double ck_g_ = (double)(got), ck_r_ = (double)(ref), ck_t_ = (double)(tol);          \
    CK_REQUIRE(fabs(ck_g_ - ck_r_) <= ck_t_,                                             \
               "%s = %.9g, expected %.9g (|diff| %.3g > tol %.3g)", #got, ck_g_, ck_r_,   \
               fabs(ck_g_ - ck_r_), ck_t_);                                              \
  } while (0)

/** As CK_CLOSE with a context string (case description) in the message. */
#define CK_CLOSE_CTX(got, ref, tol, ctx)                                                 \
  do {                                                                                   \
    double ck_g_ = (double)(got), ck_r_ = (double)(ref), ck_t_ = (double)(tol);          \
    CK_REQUIRE(fabs(ck_g_ - ck_r_) <= ck_t_,                                             \
               "[%s] %s = %.9g, expected %.9g (|diff| %.3g > tol %.3g)", (ctx), #got,     \
               ck_g_, ck_r_, fabs(ck_g_ - ck_r_), ck_t_);                                \
  } while (0)

/** got == want exactly, printing both values (check's own float macros promote
 *  implicitly, which -Wdouble-promotion refuses). */
#define CK_EXACT(got, want)                                                              \
  CK_REQUIRE((got) == (want), "%s = %.9g, want %.9g", #got, (double)(got), (double)(want))

/** Value is finite. */
#define CK_FINITE(x) CK_REQUIRE(isfinite((double)(x)), "%s = %g is not finite", #x, (double)(x))

/** Run every suite of sr with check's normal output, free it; 0 when none failed, else 1. */
static inline int test_run_runner(SRunner *sr)
{
  srunner_run_all(sr, CK_NORMAL);
  const int failed = srunner_ntests_failed(sr);
  srunner_free(sr);
  return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

/** Run one suite; the process exit code (0 when every test passed, else 1). */
static inline int test_run_suite(Suite *s)
{
  return test_run_runner(srunner_create(s));
}

/**
 * Run the suite named by argv[1], or all n of names[] without an argument;
 * make(name) builds each. An unknown name prints "unknown suite NAME" and
 * gives 2 (a usage error, not a test failure).
 */
static inline int test_run_named(int argc, char **argv, const char *const *names, size_t n,
                                 Suite *(*make)(const char *name))
{
  SRunner *sr = NULL;
  for (size_t i = 0; i < n; i++) {
    if (argc < 2 || strcmp(argv[1], names[i]) == 0) {
      if (sr == NULL) {
        sr = srunner_create(make(names[i]));
      } else {
        srunner_add_suite(sr, make(names[i]));
      }
    }
  }
  if (sr == NULL) {
    fprintf(stderr, "unknown suite %s\n", argv[1]);
    return 2;
  }
  return test_run_runner(sr);
}

#endif /* TEST_MAIN_H */
