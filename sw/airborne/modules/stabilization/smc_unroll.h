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
 * @file modules/stabilization/smc_unroll.h
 * @brief Which loops of the tick are unrolled and which kernels are called
 *        out of line (issue 21), one switch per site.
 *
 * Each site has a default, the flight build's choice (docs/PERFORMANCE.md
 * 4.10, chosen from the table `scripts/perf_report.sh --unroll` prints). A
 * build defining SMC_FLIP_<SITE> inverts that one site, which is how the
 * script measures what each choice costs in .text and gains in instructions;
 * every choice computes the same operations in the same order (the same
 * bits). A site's value is 1 (unrolled whole / called out of line) or 0.
 * SMC_LOOP(SMC_UNROLL_<SITE>) goes before the site's loop.
 */

#ifndef SMC_UNROLL_H
#define SMC_UNROLL_H

/** 32-bit ARM (the Cortex-A8): GCC keeps float code scalar there (NEON
 *  arithmetic is not IEEE), while x86-64 GCC -O2 runs a 4-float loop as
 *  one SSE operation, which unrolling would undo. */
#if defined(__GNUC__) && defined(__arm__)
#define SMC_ARM32 1
#else
#define SMC_ARM32 0
#endif

#if defined(__GNUC__)
#define SMC_LOOP_1 _Pragma("GCC unroll 8")
#else
#define SMC_LOOP_1
#endif
#define SMC_LOOP_0
#define SMC_LOOP_CAT(a, b) a##b
#define SMC_LOOP_X(v) SMC_LOOP_CAT(SMC_LOOP_, v)
/** Before a loop: unrolled whole when v is 1, a plain loop when 0. */
#define SMC_LOOP(v) SMC_LOOP_X(v)

/* ---- loops (1: unrolled whole) ---- */

/* the spec 6 input checks, 16 lanes: smc_input_status (32-bit machines) */
#if (0) != defined(SMC_FLIP_INPUT)
#define SMC_UNROLL_INPUT 1
#else
#define SMC_UNROLL_INPUT 0
#endif
/* the setpoint copy: smc_clamp_setpoint */
#if (1) != defined(SMC_FLIP_SETPOINT)
#define SMC_UNROLL_SETPOINT 1
#else
#define SMC_UNROLL_SETPOINT 0
#endif
/* e and edot: smc_errors */
#if (1) != defined(SMC_FLIP_ERRORS)
#define SMC_UNROLL_ERRORS 1
#else
#define SMC_UNROLL_ERRORS 0
#endif
/* the arming test of each axis: smc_arm */
#if (0) != defined(SMC_FLIP_ARM)
#define SMC_UNROLL_ARM 1
#else
#define SMC_UNROLL_ARM 0
#endif
/* the observer update: smc_dob_tick */
#if (0) != defined(SMC_FLIP_DOB)
#define SMC_UNROLL_DOB 1
#else
#define SMC_UNROLL_DOB 0
#endif
/* the slope function of the SVNTSMC laws: smc_eval_laws */
#if (0) != defined(SMC_FLIP_SLOPE)
#define SMC_UNROLL_SLOPE 1
#else
#define SMC_UNROLL_SLOPE 0
#endif
/* the law of each axis: smc_law_axes_inline (smc_surface.h) */
#if (0) != defined(SMC_FLIP_LAW)
#define SMC_UNROLL_LAW 1
#else
#define SMC_UNROLL_LAW 0
#endif
/* v - dhat: smc_eval_laws */
#if (1) != defined(SMC_FLIP_VDHAT)
#define SMC_UNROLL_VDHAT 1
#else
#define SMC_UNROLL_VDHAT 0
#endif
/* the torque clamp: smc_clamp_torques */
#if (1) != defined(SMC_FLIP_TORQUE)
#define SMC_UNROLL_TORQUE 1
#else
#define SMC_UNROLL_TORQUE 0
#endif
/* the slope commit: smc_commit */
#if (1) != defined(SMC_FLIP_COMMIT)
#define SMC_UNROLL_COMMIT 1
#else
#define SMC_UNROLL_COMMIT 0
#endif
/* the held output, 16 bytes a turn: smc_output_copy (Cortex-A8) */
#if (0) != defined(SMC_FLIP_COPY)
#define SMC_UNROLL_COPY 1
#else
#define SMC_UNROLL_COPY 0
#endif
/* the finiteness test of u, sigma and the rotor thrusts: smc_all_finite (smc_math.h) */
#if (SMC_ARM32) != defined(SMC_FLIP_FINITE)
#define SMC_UNROLL_FINITE 1
#else
#define SMC_UNROLL_FINITE 0
#endif
/* ubar = rp + y: smc_mixer_run */
#if (SMC_ARM32) != defined(SMC_FLIP_MIX_UBAR)
#define SMC_UNROLL_MIX_UBAR 1
#else
#define SMC_UNROLL_MIX_UBAR 0
#endif
/* the final thrust clamp: smc_mixer_run */
#if (0) != defined(SMC_FLIP_MIX_TCLAMP)
#define SMC_UNROLL_MIX_TCLAMP 1
#else
#define SMC_UNROLL_MIX_TCLAMP 0
#endif
/* the rotor speeds: smc_mixer_finish (Cortex-A8 only: +28 B for -12 mixer
 * instructions there, +6 on the host, docs/PERFORMANCE.md 4.10) */
#if (SMC_ARM32) != defined(SMC_FLIP_MIX_OMEGA)
#define SMC_UNROLL_MIX_OMEGA 1
#else
#define SMC_UNROLL_MIX_OMEGA 0
#endif
/* the two command loops: smc_mixer_finish */
#if (0) != defined(SMC_FLIP_MIX_CMD)
#define SMC_UNROLL_MIX_CMD 1
#else
#define SMC_UNROLL_MIX_CMD 0
#endif

/* ---- kernels (1: out of line / as named) ---- */

/* tanh(t / tau_f) of the slope by the out-of-line smc_tanh_k_call (0: the kernel inline): smc_slope_th */
#if (1) != defined(SMC_FLIP_SLOPE_TANH_CALL)
#define SMC_UNROLL_SLOPE_TANH_CALL 1
#else
#define SMC_UNROLL_SLOPE_TANH_CALL 0
#endif
/* the held output copied in NEON moves (0: struct assignment, a memcpy call on the Cortex-A8): smc_output_copy */
#if (SMC_ARM32) != defined(SMC_FLIP_COPY_NEON)
#define SMC_UNROLL_COPY_NEON 1
#else
#define SMC_UNROLL_COPY_NEON 0
#endif

#endif /* SMC_UNROLL_H */
