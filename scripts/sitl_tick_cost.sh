#!/bin/sh
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
#
# Instructions per simulated control tick of smc_sitl, as a campaign runs it
# (--summary only, no log), under valgrind's callgrind: the difference of a
# 4 s and a 2 s run divided by the 1000 ticks between them, so that start-up
# (scenario parse, checks, controller creation) cancels. A figure that does
# not depend on the machine's load (docs/SCALING.md section 1).
#
# Cases: conf/sitl/paper.ini as it is (plant.model=full, 18 m/s wind, gust,
# turbulence, 4 RK4 substeps) and the same with plant.model=paper (Eq. 8).
# The 2 s to 4 s window holds no gust (it starts at 4 s): the figure is the
# steady cost of a tick in turbulence.
#
# usage: scripts/sitl_tick_cost.sh [BUILD [TOP]]
#   BUILD  build directory holding sw/sitl/smc_sitl (default build)
#   TOP    how many functions of the 4 s run to list, by exclusive
#          instructions (divided by its 2000 ticks, start-up included;
#          default 12; 0 = none)
set -eu
cd "$(dirname "$0")/.."
BUILD=${1:-build}
TOP=${2:-12}
SITL="$BUILD/sw/sitl/smc_sitl"
[ -x "$SITL" ] || { echo "sitl_tick_cost: $SITL not found: build first (make)" >&2; exit 2; }
command -v valgrind >/dev/null || { echo "sitl_tick_cost: valgrind not found (scripts/install_deps.sh)" >&2; exit 2; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT INT TERM
TICKS=1000 # ticks between the 2 s and the 4 s run (500 Hz)

run_ir() { # OUT DURATION SETS... -> total instructions of the whole process
  out=$1 dur=$2
  shift 2
  valgrind --tool=callgrind --callgrind-out-file="$out" "$SITL" --scenario conf/sitl/paper.ini "$@" \
           --set run.duration="$dur" --summary "$TMP/s.json" >/dev/null 2>"$TMP/vg.err" ||
    { cat "$TMP/vg.err" >&2; echo "sitl_tick_cost: smc_sitl failed" >&2; exit 1; }
  awk '/^summary:/ { print $2 }' "$out"
}

case_cost() { # NAME SETS...
  name=$1
  shift
  i4=$(run_ir "$TMP/cg4" 4 "$@")
  i2=$(run_ir "$TMP/cg2" 2 "$@")
  echo "sitl_tick_cost case=$name $(echo "$i4 $i2 $TICKS" |
        awk '{ printf "instructions_per_tick=%.0f run4s=%d run2s=%d", ($1 - $2) / $3, $1, $2 }')"
  if [ "$TOP" -gt 0 ] && command -v callgrind_annotate >/dev/null; then
    # exclusive instructions of the 4 s run per function, per tick of the run
    callgrind_annotate --inclusive=no "$TMP/cg4" 2>/dev/null |
      awk -v n="$TOP" -v t=2000 '
        /PROGRAM TOTALS/ { tot = $1; gsub(",", "", tot); next }
        $1 ~ /^[0-9,]+$/ && $0 ~ /:/ && shown < n && tot > 0 {
          ir = $1; gsub(",", "", ir); fn = ""
          for (i = 2; i <= NF; i++) if ($i ~ /:/) { fn = $i; break }
          sub(/^.*:/, "", fn)
          printf "  %-32s %7.0f per tick of the 4 s run (%4.1f %%)\n", fn, ir / t, 100 * ir / tot; shown++ }'
  fi
}

case_cost paper.ini
case_cost paper.ini+plant.model=paper --set plant.model=paper
