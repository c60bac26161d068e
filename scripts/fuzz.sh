#!/bin/sh
# Build and run the libFuzzer harnesses (docs/ROBUSTNESS.md "Fuzzing"):
#   tests/fuzz/fuzz_step.c      smc_step + smc_mixer_run on arbitrary bytes
#   tests/fuzz/fuzz_scenario.c  the SITL scenario parser on arbitrary bytes
# with clang-14 -fsanitize=fuzzer,address,undefined (the main build uses gcc,
# so the harnesses are compiled here, from the same sources).
#
# usage: scripts/fuzz.sh [SECONDS] [HARNESS...]
#   SECONDS  run time of each harness (default 60; CI uses 30)
#   HARNESS  step and/or scenario (default both)
# Environment: CLANG (default clang-14, else clang), FUZZ_BUILD (default
# build-fuzz).
# New inputs go to $FUZZ_BUILD/corpus_<name> (the committed seed corpus in
# tests/fuzz/corpus_<name> is only read); a crash leaves its reproducer in
# $FUZZ_BUILD/crash-* and makes this script exit 1. Add a minimised
# reproducer to tests/fuzz/corpus_<name>/ so that the replay CTest keeps it.
set -eu
cd "$(dirname "$0")/.."
ROOT=$(pwd)
SECONDS_EACH=${1:-60}
shift 2>/dev/null || true
HARNESSES=${*:-step scenario}
CLANG=${CLANG:-$(command -v clang-14 || command -v clang || echo clang-14)}
B=${FUZZ_BUILD:-build-fuzz}
mkdir -p "$B"

CORE=sw/airborne/modules/stabilization
SITL=sw/sitl
# The core's sources are the ones its CMake library lists (the same bytes
# that fly), not a glob: the directory also holds Paparazzi-only modules.
CORE_SRCS=$(sed -n '/^add_library(smc_core STATIC/,/^)/{/^  smc_.*\.c$/p}' $CORE/CMakeLists.txt |
  sed "s|^ *|$CORE/|")
[ -n "$CORE_SRCS" ] || { echo "fuzz.sh: no core sources found in $CORE/CMakeLists.txt" >&2; exit 1; }
CORE_SRCS="$CORE_SRCS $CORE/smc_ref_model.c"
CFLAGS="-g -O1 -std=c99 -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -I$CORE -Itests/fuzz"

build_step() {
  "$CLANG" $CFLAGS tests/fuzz/fuzz_step.c $CORE_SRCS -lm -o "$B/fuzz_step"
}

build_scenario() {
  defs=""
  # shellcheck disable=SC2046
  "$CLANG" $CFLAGS -D_POSIX_C_SOURCE=200809L $defs -I$SITL -I$SITL/physics -I$SITL/baselines \
    $(pkg-config --cflags inih) \
    tests/fuzz/fuzz_scenario.c $SITL/sitl_law.c $SITL/sitl_scenario_*.c $SITL/sitl_law_sets.c \
    $SITL/sitl_config.c $SITL/sitl_smc_ops.c $SITL/sitl_controller.c $SITL/sitl_sim.c \
    $SITL/physics/*.c $SITL/baselines/*.c $CORE_SRCS \
    $(pkg-config --libs inih) -lm -o "$B/fuzz_scenario"
}

status=0
for h in $HARNESSES; do
  case $h in
    step|scenario) ;;
    *) echo "fuzz.sh: unknown harness '$h' (step, scenario)" >&2; exit 2 ;;
  esac
  echo "fuzz.sh: building $h with $CLANG"
  "build_$h"
  mkdir -p "$B/corpus_$h"
  echo "fuzz.sh: running $h for $SECONDS_EACH s"
  # -max_len 4096: a few hundred ticks / a long scenario; -timeout: a slow input is a bug.
  if ! (cd "$B" && ./fuzz_"$h" -max_total_time="$SECONDS_EACH" -max_len=4096 -timeout=10 \
          -rss_limit_mb=2048 -print_final_stats=1 \
          "corpus_$h" "$ROOT/tests/fuzz/corpus_$h" 2>"fuzz_$h.log"); then
    echo "fuzz.sh: $h FAILED, see $B/fuzz_$h.log and $B/crash-*" >&2
    grep -E "fuzz_(step|scenario): violated|ERROR:|runtime error" "$B/fuzz_$h.log" | head -5 >&2 || true
    status=1
  else
    grep -E "stat::number_of_executed_units|stat::new_units_added" "$B/fuzz_$h.log" | sed "s/^/fuzz.sh: $h /"
  fi
done
exit $status
