#!/bin/sh
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
#
# Reproduces every figure of docs/PERFORMANCE.md (issue 5):
#   1. host ns per step of each law, the PID baseline and the mixer (smc_bench);
#   2. host instructions per step (valgrind --tool=callgrind, counted inside
#      smc_step / baseline_pid_step / smc_mixer_run only) and ratios to the PID;
#   3. Cortex-A8 object: .text/.rodata/.data/.bss of the core objects
#      (arm-linux-gnueabihf-size), worst stack frame (-fstack-usage), heap
#      references (nm), fused or NEON float arithmetic (objdump), the .text
#      the flight tick can reach (scripts/text_reach.py, issue 21);
#   4. Cortex-A8 instructions per step (qemu-arm instruction trace);
#   5. issue 11: every law against Paparazzi's INDI-simple step and law +
#      mixer against INDI-simple + the stock mixer (smc_bench --anchors), on
#      the host and, scaled by the PID baseline's host/ARM ratio, on the
#      Cortex-A8.
#
#   scripts/perf_report.sh            (env: BUILD, BUILD_ARM_PERF, STEPS, QSTEPS)
#   scripts/perf_report.sh --unroll   which unrolling pays (issue 21): every
#      site of sw/airborne/modules/stabilization/smc_unroll.h inverted alone
#      (-DSMC_FLIP_<SITE>), the laws + mixer .text on the Cortex-A8 and the
#      instructions per step of every law on the host and the Cortex-A8,
#      against the flight choice (env: BUILD_UNROLL, BUILD_ARM_UNROLL,
#      UNROLL_SITES; builds of its own, about two minutes a site)
#
# Needs: cmake, gcc, valgrind, gcc-arm-linux-gnueabihf, qemu-user-static,
# check:armhf (the cross build configures the tests too), python3.
set -eu
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
BUILD_ARM_PERF=${BUILD_ARM_PERF:-build-arm-perf}
STEPS=${STEPS:-20000}   # callgrind steps per law
QSTEPS=${QSTEPS:-200}   # qemu trace: runs of QSTEPS and 2*QSTEPS steps
PY=${PYTHON:-python3}
LAWS="smc ntsmc svntsmc svntsmc_arm svntsmc_fa ntsmc_dob svntsmc_dob smc_dob ismc intsmc pid mixer"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

step_fn() {
  case $1 in pid) echo baseline_pid_step ;; mixer) echo smc_mixer_run ;; *) echo smc_step ;; esac
}

# instructions per step inside the step function: host callgrind, Cortex-A8 qemu
host_ir() { # BENCH LAW -> instructions per step
  valgrind --tool=callgrind --callgrind-out-file="$TMP/cg.one" --toggle-collect="$(step_fn "$2")" \
    "$1" --law "$2" --steps "$STEPS" >/dev/null 2>&1
  callgrind_annotate "$TMP/cg.one" | awk -v n="$STEPS" '/PROGRAM TOTALS/ { gsub(",", "", $1); printf "%.0f\n", $1 / n }'
}
arm_inside() { # ARM_BENCH LAW -> instructions per step inside the step function
  entry=$(arm-linux-gnueabihf-nm "$1" | awk -v f="$(step_fn "$2")" '$3 == f { print $1 }')
  qemu-arm-static -d in_asm,exec,nochain -D "$TMP/qa.log" "$1" --law "$2" --steps "$QSTEPS"
  a=$("$PY" scripts/qemu_icount.py "$TMP/qa.log" --inside "$entry" | cut -d' ' -f1)
  qemu-arm-static -d in_asm,exec,nochain -D "$TMP/qa.log" "$1" --law "$2" --steps "$((2 * QSTEPS))"
  b=$("$PY" scripts/qemu_icount.py "$TMP/qa.log" --inside "$entry" | cut -d' ' -f1)
  rm -f "$TMP/qa.log"
  echo $(( (b - a + QSTEPS / 2) / QSTEPS ))
}
laws_text() { # OBJDIR -> .text* bytes of the laws + mixer objects
  for o in "$1"/smc_*.c.o; do
    case $(basename "$o") in smc_ref_model.c.o|smc_ident.c.o) continue ;; esac
    arm-linux-gnueabihf-size -A "$o"
  done | awk '$1 ~ /^\.text/ { t += $2 } END { print t }'
}

if [ "${1:-}" = "--unroll" ]; then
  HB=${BUILD_UNROLL:-build-unroll}
  AB=${BUILD_ARM_UNROLL:-build-arm-unroll}
  SITES=${UNROLL_SITES:-$(sed -n 's/^#define SMC_UNROLL_\([A-Z_0-9]*\) 1$/\1/p' sw/airborne/modules/stabilization/smc_unroll.h)}
  ULAWS=$(echo $LAWS | sed 's/ pid//')
  [ -f "$HB/CMakeCache.txt" ] || cmake -S . -B "$HB" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  if [ ! -f "$AB/CMakeCache.txt" ]; then
    cmake -S . -B "$AB" -DCMAKE_TOOLCHAIN_FILE=cmake/arm-linux-gnueabihf.cmake -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null 2>&1
  fi
  # the toolchain's target flags as the fresh cache holds them, kept in every variant
  ARM_FLAGS=$(sed -n 's/^SMC_UNROLL_ARM_FLAGS:[A-Z]*=//p' "$AB/CMakeCache.txt")
  if [ -z "$ARM_FLAGS" ]; then
    ARM_FLAGS=$(sed -n 's/^CMAKE_C_FLAGS:[A-Z]*=//p' "$AB/CMakeCache.txt")
    cmake -S . -B "$AB" "-DSMC_UNROLL_ARM_FLAGS:STRING=$ARM_FLAGS" >/dev/null 2>&1
  fi
  case " $ARM_FLAGS " in
    *" -mcpu=cortex-a8 "*) ;;
    *) echo "perf_report.sh --unroll: $AB has CMAKE_C_FLAGS='$ARM_FLAGS', no -mcpu=cortex-a8: remove $AB and rerun" >&2; exit 1 ;;
  esac
  echo "== which unrolling pays: every site of smc_unroll.h inverted alone (host $HB, Cortex-A8 $AB: $ARM_FLAGS)"
  echo "laws: $ULAWS (instructions per step inside the step function: host callgrind $STEPS steps, A8 qemu $QSTEPS/$((2 * QSTEPS)))"
  for site in flight $SITES; do
    def=""
    [ "$site" = flight ] || def="-DSMC_FLIP_$site"
    cmake -S . -B "$HB" "-DCMAKE_C_FLAGS=$def" >/dev/null
    cmake --build "$HB" --target smc_bench -j 2 >/dev/null
    cmake -S . -B "$AB" "-DCMAKE_C_FLAGS=$ARM_FLAGS $def" >/dev/null 2>&1
    cmake --build "$AB" --target smc_core smc_bench -j 2 >/dev/null
    # the flight value of the site on each target (1: unrolled / out of line)
    hv=$(echo '#include "smc_unroll.h"' | gcc -dM -E -I sw/airborne/modules/stabilization - | awk -v m="SMC_UNROLL_$site" '$2 == m { print $3 }')
    av=$(echo '#include "smc_unroll.h"' | arm-linux-gnueabihf-gcc -dM -E -I sw/airborne/modules/stabilization - | awk -v m="SMC_UNROLL_$site" '$2 == m { print $3 }')
    line="unroll site=$site host_value=${hv:--} arm_value=${av:--} text=$(laws_text "$AB/sw/airborne/modules/stabilization/CMakeFiles/smc_core.dir")"
    for law in $ULAWS; do
      line="$line $law=$(host_ir "$HB/bench/smc_bench" "$law")/$(arm_inside "$AB/bench/smc_bench" "$law")"
    done
    echo "$line" | tee -a "$TMP/unroll.txt"
  done
  # each site against the flight build: d.text and, per law that moves, host/A8 instructions
  echo "-- against the flight choice (site: its flight value host/A8; d.text bytes; law=d.host/d.A8 instructions per step)"
  awk '{ for (i = 2; i <= NF; i++) { split($i, kv, "="); v[NR, kv[1]] = kv[2]; if (NR == 1 && i > 5) { law[++nl] = kv[1] } } n = NR }
       END { for (r = 2; r <= n; r++) {
               s = sprintf("unroll_delta site=%s flight=%s/%s text=%+d", v[r, "site"], v[r, "host_value"], v[r, "arm_value"], v[r, "text"] - v[1, "text"]);
               for (k = 1; k <= nl; k++) { l = law[k]; split(v[1, l], a, "/"); split(v[r, l], b, "/");
                 if (b[1] != a[1] || b[2] != a[2]) s = s sprintf(" %s=%+d/%+d", l, b[1] - a[1], b[2] - a[2]) }
               print s } }' "$TMP/unroll.txt"
  # leave the variant builds on the flight choice
  cmake -S . -B "$HB" "-DCMAKE_C_FLAGS=" >/dev/null
  cmake -S . -B "$AB" "-DCMAKE_C_FLAGS=$ARM_FLAGS" >/dev/null 2>&1
  exit 0
fi

echo "== host build ($BUILD)"
[ -f "$BUILD/CMakeCache.txt" ] || cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$BUILD" --target smc_bench -j 2 >/dev/null
BENCH=$BUILD/bench/smc_bench

echo "== host ns per step (median of 101 warm batches of 2048 steps; CLOCK_MONOTONIC)"
"$BENCH" | tee "$TMP/ns.txt"

echo "== host instructions per step (callgrind, $STEPS steps, inside the step function)"
for law in $LAWS; do
  valgrind --tool=callgrind --callgrind-out-file="$TMP/cg.$law" --toggle-collect="$(step_fn $law)" \
    "$BENCH" --law "$law" --steps "$STEPS" >/dev/null 2>&1
  ir=$(callgrind_annotate "$TMP/cg.$law" | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1 }')
  echo "$law $ir" >>"$TMP/ir.txt"
done
awk -v n="$STEPS" '{ ir[$1] = $2 / n; order[NR] = $1 }
  END { for (i = 1; i <= NR; i++) { l = order[i];
        printf "callgrind law=%s ir_per_step=%.0f ratio_to_pid=%.2f\n", l, ir[l], ir[l] / ir["pid"] } }' \
  "$TMP/ir.txt" | tee "$TMP/irr.txt"

# The analysis flags come in through CFLAGS on a fresh cache: CMake then
# initialises CMAKE_C_FLAGS with them *and* the toolchain's CMAKE_C_FLAGS_INIT
# (-mcpu=cortex-a8 -mfpu=neon -mfloat-abi=hard ..., cmake/arm-linux-gnueabihf.cmake).
# -DCMAKE_C_FLAGS=... would replace the target flags, and every figure below
# would describe the compiler's default ARM target instead of the flight build's.
PERF_CFLAGS="-fstack-usage -fcallgraph-info=su"
arm_c_flags() { sed -n 's/^CMAKE_C_FLAGS:[A-Z]*=//p' "$BUILD_ARM_PERF/CMakeCache.txt"; }
if [ -f "$BUILD_ARM_PERF/CMakeCache.txt" ]; then
  for flag in -mcpu=cortex-a8 $PERF_CFLAGS; do
    case " $(arm_c_flags) " in
      *" $flag "*) ;;
      *) echo "perf_report.sh: $BUILD_ARM_PERF/CMakeCache.txt has CMAKE_C_FLAGS='$(arm_c_flags)', without $flag" \
              "(wanted: the Cortex-A8 target flags and '$PERF_CFLAGS'): remove $BUILD_ARM_PERF and rerun" >&2
         exit 1 ;;
    esac
  done
else
  CFLAGS="$PERF_CFLAGS" cmake -S . -B "$BUILD_ARM_PERF" -DCMAKE_TOOLCHAIN_FILE=cmake/arm-linux-gnueabihf.cmake \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null 2>&1
fi
case " $(arm_c_flags) " in
  *" -mcpu=cortex-a8 "*) ;;
  *) echo "perf_report.sh: $BUILD_ARM_PERF configured with CMAKE_C_FLAGS='$(arm_c_flags)': no -mcpu=cortex-a8" >&2
     exit 1 ;;
esac
echo "== Cortex-A8 build ($BUILD_ARM_PERF)"
echo "flags CMAKE_C_FLAGS=$(arm_c_flags) CMAKE_C_FLAGS_RELWITHDEBINFO=$(sed -n 's/^CMAKE_C_FLAGS_RELWITHDEBINFO:[A-Z]*=//p' "$BUILD_ARM_PERF/CMakeCache.txt")"
cmake --build "$BUILD_ARM_PERF" --target smc_core smc_bench -j 2 >/dev/null
OBJ=$BUILD_ARM_PERF/sw/airborne/modules/stabilization/CMakeFiles/smc_core.dir
CORE_O=$(ls "$OBJ"/smc_*.c.o)
PID_O=$(ls "$BUILD_ARM_PERF"/sw/sitl/baselines/CMakeFiles/sitl_baselines.dir/baseline_pid.c.o)

echo "-- sizes (arm-linux-gnueabihf-size -A, bytes)"
for o in $CORE_O $PID_O; do
  arm-linux-gnueabihf-size -A "$o" | awk -v f="$(basename "$o" .c.o)" '
    $1 ~ /^\.text/ { t += $2 } $1 ~ /^\.rodata/ { r += $2 } $1 ~ /^\.data/ { d += $2 } $1 ~ /^\.bss/ { b += $2 }
    END { printf "size obj=%s text=%d rodata=%d data=%d bss=%d\n", f, t, r, d, b }'
done | tee "$TMP/size.txt"
grep -v "obj=baseline_pid" "$TMP/size.txt" | awk -F'[ =]' '{ t += $5; r += $7; d += $9; b += $11 }
  END { printf "size smc_core text=%d rodata=%d data=%d bss=%d (target: text < 8192)\n", t, r, d, b }'
# laws + mixer: what smc_step, smc_mixer_run and their configuration need;
# not the glue's attitude reference model nor the identification manoeuvre
# (smc_ref_model, smc_ident: neither a law nor the mixer)
grep -Ev "obj=(baseline_pid|smc_ref_model|smc_ident)" "$TMP/size.txt" | awk -F'[ =]' '{ t += $5; r += $7; d += $9; b += $11 }
  END { printf "size laws+mixer (smc_core without smc_ref_model, smc_ident) text=%d rodata=%d data=%d bss=%d (issue 21 target: text <= 12288)\n", t, r, d, b }'

echo "-- code the flight tick can run: .text of the functions the static call graph of smc_step and smc_mixer_run reaches"
"$PY" scripts/text_reach.py arm-linux-gnueabihf-nm "$OBJ" smc_step smc_mixer_run

echo "-- stack (-fstack-usage), largest frames of the core"
cat "$OBJ"/*.su | sort -t "$(printf '\t')" -k2,2n | tail -4 | sed 's/^/stack /'
cat "$OBJ"/*.su | awk -F '\t' '{ if ($2 + 0 > m) m = $2 + 0; if ($3 != "static") dyn = dyn " " $1 }
  END { printf "stack core max_frame=%d bytes (target: <= 512)%s\n", m, (dyn == "" ? ", all static" : ", dynamic:" dyn) }'
echo "-- worst stack path from the entry points (static call graph, libm leaves not counted)"
"$PY" scripts/stack_depth.py "$OBJ" smc_step smc_mixer_run smc_init smc_set_gains smc_ref_model_step
echo "-- heap: undefined symbols of the core objects"
UNDEF=$(arm-linux-gnueabihf-nm -u $CORE_O | awk 'NF == 2 { print $2 }' | sort -u | tr '\n' ' ')
echo "nm undefined: $UNDEF"
if echo " $UNDEF " | grep -Eq ' (malloc|calloc|realloc|free|aligned_alloc|posix_memalign|strdup|alloca|__builtin_alloca) '; then
  echo "heap core: REFERENCED"
else
  echo "heap core: none (no malloc/calloc/realloc/free/aligned_alloc/posix_memalign/strdup/alloca)"
fi
echo "-- float code generation of the core"
arm-linux-gnueabihf-objdump -d $CORE_O >"$TMP/core.dis"
echo "fused MAC (vfma/vfms/vfnma/vfnms, VFPv4): $(grep -cE '\svfn?m[as]\.' "$TMP/core.dis" || true)"
echo "NEON float arithmetic (.f32 on d/q vectors): $(grep -E '\sv(add|sub|mul|mla|mls|div|abs|neg|max|min|cvt|recp|rsqrt)[a-z]*\.f32\s+[dq][0-9]' "$TMP/core.dis" | grep -c . || true)"
echo "VFP chained (non-fused) vmla/vmls: $(grep -cE '\svn?ml[as]\.f32\s+s' "$TMP/core.dis" || true)"

echo "== Cortex-A8 instructions per step (qemu-arm trace, runs of $QSTEPS and $((2 * QSTEPS)) steps)"
# insn_per_step: the whole benchmark loop (with the observer laws' smc_feedback);
# inside_per_step: inside the step function and its callees only, as callgrind
# counts on the host (qemu_icount.py --inside).
ABENCH=$BUILD_ARM_PERF/bench/smc_bench
for law in $LAWS; do
  entry=$(arm-linux-gnueabihf-nm "$ABENCH" | awk -v f="$(step_fn "$law")" '$3 == f { print $1 }')
  for n in "$QSTEPS" "$((2 * QSTEPS))"; do
    qemu-arm-static -d in_asm,exec,nochain -D "$TMP/q.log" "$ABENCH" --law "$law" --steps "$n"
    echo "$law $n $("$PY" scripts/qemu_icount.py "$TMP/q.log") $("$PY" scripts/qemu_icount.py "$TMP/q.log" --inside "$entry")" >>"$TMP/q.txt"
    rm -f "$TMP/q.log"
  done
done
awk -v n="$QSTEPS" '{ k = $1; if (!(k in a)) { a[k] = $3; v[k] = $4; f[k] = $5; s[k] = $6; order[++m] = k }
                      else { A[k] = ($3 - a[k]) / n; V[k] = ($4 - v[k]) / n; F[k] = ($5 - f[k]) / n; S[k] = ($6 - s[k]) / n } }
  END { for (i = 1; i <= m; i++) { k = order[i];
        printf "arm law=%s insn_per_step=%.0f vfp_per_step=%.0f vfp_arith_per_step=%.0f ratio_to_pid=%.2f inside_per_step=%.0f\n",
               k, A[k], V[k], F[k], A[k] / A["pid"], S[k] } }' "$TMP/q.txt" | tee "$TMP/arm.txt"

echo "== issue 11: each law against Paparazzi INDI-simple, law + mixer against INDI-simple + stock mixer"
# Paparazzi was measured on the host only; on the Cortex-A8 its targets are
# scaled by our Paparazzi-style PID's ARM/host instruction ratio. Both sides
# of the Cortex-A8 comparison count inside the step function (inside_per_step),
# as callgrind does on the host.
"$BENCH" --anchors | tee "$TMP/anchors.txt"
awk 'FILENAME ~ /anchors\.txt$/ { split($2, a, "="); split($3, b, "="); anc[a[2]] = b[2]; next }
     FILENAME ~ /irr\.txt$/ { split($2, a, "="); split($3, b, "="); h[a[2]] = b[2]; order[++n] = a[2]; next }
     { split($2, a, "="); split($7, b, "="); q[a[2]] = b[2] }
  END { s = q["pid"] / h["pid"]; t1 = anc["indi_simple"]; t2 = anc["indi_simple+stock_mixer"];
        printf "target host law<=%d law+mixer<=%d; Cortex-A8 (x %.3f, the PID ARM/host ratio) law<=%.0f law+mixer<=%.0f\n",
               t1, t2, s, t1 * s, t2 * s;
        for (i = 1; i <= n; i++) { l = order[i]; if (l == "pid" || l == "mixer") continue;
          printf "vs_paparazzi law=%s host=%.0f (%s) host+mixer=%.0f (%s) arm=%.0f (%s) arm+mixer=%.0f (%s)\n", l,
                 h[l], (h[l] <= t1 ? "met" : "over"), h[l] + h["mixer"], (h[l] + h["mixer"] <= t2 ? "met" : "over"),
                 q[l], (q[l] <= t1 * s ? "met" : "over"), q[l] + q["mixer"], (q[l] + q["mixer"] <= t2 * s ? "met" : "over") } }' \
  "$TMP/anchors.txt" "$TMP/irr.txt" "$TMP/arm.txt"
