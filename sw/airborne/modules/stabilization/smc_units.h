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
 * @file modules/stabilization/smc_units.h
 * @brief Units and angle conventions, one definition each: pi, degrees and
 *        radians, the control rate and period (CONTROL_SPEC section 1), and
 *        the double-precision wrap to (-pi, pi] of the host-side truth.
 *
 * Each constant exists in single precision (the airborne code) and, where
 * the host side needs it, in double precision (suffix _D: plant, scenario,
 * truth metrics). The float value is the double one rounded to float
 * (tests/core/test_units.c checks it), so both sides name the same number.
 * Angles are in radians everywhere in code; degrees appear only at the
 * edges (scenario keys, reports).
 *
 * The float wrap to (-pi, pi] is smc_wrap_pi() (smc_math.h), used by the
 * core, the reference model and the baselines; the double one below
 * follows the same convention. No Paparazzi header is included.
 */

#ifndef SMC_UNITS_H
#define SMC_UNITS_H

#ifdef __cplusplus
extern "C" {
#endif

#include <math.h>

/** A decimal token as a float literal: SMC_FLOAT_LITERAL(0.002) is 0.002f,
 *  so a float constant is never rounded through double. */
#define SMC_FLOAT_LITERAL(x) SMC_FLOAT_LITERAL_(x)
#define SMC_FLOAT_LITERAL_(x) x##f

/** pi, double precision (host side). */
#define SMC_PI_D 3.14159265358979323846
/** pi, single precision: the same token as a float literal. */
#define SMC_PI SMC_FLOAT_LITERAL(SMC_PI_D)

/** One degree in radians, single precision: (float)SMC_DEG2RAD_D. */
#define SMC_DEG2RAD 0.017453292519943295f
/** One degree in radians, double precision. */
#define SMC_DEG2RAD_D (SMC_PI_D / 180.0)
/** One radian in degrees, double precision (reports). */
#define SMC_RAD2DEG_D (180.0 / SMC_PI_D)

/** Control rate of the paper's loop, Hz. */
#define SMC_RATE_HZ 500
/** Control period 1 / SMC_RATE_HZ, s, double precision (the SITL's tick). */
#define SMC_PERIOD_S_D 0.002
/** Control period, s, single precision: the same token as a float literal. */
#define SMC_PERIOD_S SMC_FLOAT_LITERAL(SMC_PERIOD_S_D)

/**
 * Wrap to (-pi, pi] in double precision, for the host side's truth (the
 * SITL's yaw error metrics, which are computed in double). Same convention
 * as the float smc_wrap_pi(): -pi maps to +pi, bounded work for any finite
 * input (fmod, no loop). A non-finite input is returned unchanged, so a
 * diverged truth keeps its Inf in the metrics.
 *
 * It is fmod(a + pi, 2 pi) - pi moved into (-pi, pi]: the addition of pi
 * rounds, so an in-range a comes back to within a few ulp of pi (an error
 * under about 1e-16 rad reads as 0). The committed reference summaries and
 * Monte Carlo tables were made with this formula; smc_wrap_pi's exact
 * pass-through of in-range values would change them in the last digits
 * (conf/sitl/fault_nan.ini: psi rms_err_deg 0 becomes 9.6e-17), so it
 * stays until they are regenerated.
 */
static inline double smc_wrap_pi_d(double a)
{
  /* When s = a + pi is in (0, 2 pi), fmod(s, 2 pi) is s itself (fmod is
   * exact and its quotient truncates to 0) and the correction below is not
   * taken: s - pi is the formula's double without the fmod call (the SITL
   * wraps the yaw error every tick). NaN and infinities fail the test. */
  const double s = a + SMC_PI_D;
  if (s > 0.0 && s < 2.0 * SMC_PI_D) {
    return s - SMC_PI_D;
  }
  if (!isfinite(a)) {
    return a;
  }
  double w = fmod(s, 2.0 * SMC_PI_D); /* in (-2 pi, 2 pi) */
  if (w <= 0.0) {
    w += 2.0 * SMC_PI_D;                        /* in (0, 2 pi] */
  }
  return w - SMC_PI_D;                          /* in (-pi, pi] */
}

#ifdef __cplusplus
}
#endif

#endif /* SMC_UNITS_H */
