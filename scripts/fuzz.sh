#!/bin/sh
# Build and run the libFuzzer harnesses (docs/ROBUSTNESS.md "Fuzzing"):
#   tests/fuzz/fuzz_step.c      smc_step + smc_mixer_run on arbitrary bytes
#   tests/fuzz/fuzz_scenario.c  the SITL scenario parser on arbitrary bytes
# built by CMake with -DSMC_FUZZ=ON and clang-14 (-fsanitize=fuzzer,address,
# undefined; the main build uses gcc), from the same targets as every build.
#
# usage: scripts/fuzz.sh [SECONDS] [HARNESS...]
#   SECONDS  run time of each harness (default 60; CI uses 30)
#   HARNESS  step and/or scenario (default both)
# Environment: CLANG (default clang-14, else clang; CLANGXX, default the
# matching clang++, compiles the project's C++ tests if that build is asked
# for), FUZZ_BUILD (default build-fuzz), JOBS (default 2).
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
# clang-14 -> clang++-14, clang -> clang++ (same directory)
CLANGXX=${CLANGXX:-$(echo "$CLANG" | sed 's/clang\(-[0-9][0-9]*\)\{0,1\}$/clang++\1/')}
B=${FUZZ_BUILD:-build-fuzz}
JOBS=${JOBS:-2}

for h in $HARNESSES; do
  case $h in
    step|scenario) ;;
    *) echo "fuzz.sh: unknown harness '$h' (step, scenario)" >&2; exit 2 ;;
  esac
done

mkdir -p "$B"
# Debug: no NDEBUG, and no -O3 on the plant; SMC_FUZZ sets -O1 everywhere.
if ! cmake -S . -B "$B" -DSMC_FUZZ=ON -DCMAKE_BUILD_TYPE=Debug \
       -DCMAKE_C_COMPILER="$CLANG" -DCMAKE_CXX_COMPILER="$CLANGXX" >"$B/configure.log" 2>&1; then
  echo "fuzz.sh: configuring $B failed, see $B/configure.log:" >&2
  tail -n 20 "$B/configure.log" >&2
  exit 1
fi

status=0
for h in $HARNESSES; do
  echo "fuzz.sh: building $h with $CLANG"
  if ! cmake --build "$B" --target "fuzz_$h" -j "$JOBS" >"$B/build_$h.log" 2>&1; then
    echo "fuzz.sh: building $h failed, see $B/build_$h.log:" >&2
    grep -E "error|warning" "$B/build_$h.log" | head -n 20 >&2 || true
    exit 1
  fi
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
