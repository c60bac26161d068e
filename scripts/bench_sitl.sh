#!/bin/sh
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
#
# Simulator throughput (make bench-sitl; figures in docs/SCALING.md):
#  1. smc_mc runs per second: conf/sitl/mc_paper.ini (full plant, 18 m/s wind,
#     turbulence, gust, sensor noise, plant spreads), 5 s runs, one law
#     (ntsmc), no report, on J threads;
#  2. smc_sitl simulated seconds per wall second (x real time), whole process
#     included (start-up, scenario, run), best of R repeats, no log:
#       paper      the ideal paper plant (Eq. 8) of tests/sitl/ref_spec_sim.py
#       full+wind  conf/sitl/paper.ini (full rigid body, wind, gust, aero)
#  3. the same paper case simulated by the independent double-precision Python
#     reference tests/sitl/ref_spec_sim.py, in this invocation, and the ratio.
# The machine may be shared: compare figures of one invocation, or pair runs
# of two builds (BUILD=a then BUILD=b, back to back).
#
# usage: scripts/bench_sitl.sh [BUILD [JOBS [RUNS [REPEAT]]]]
#        scripts/bench_sitl.sh --ab BASE_BUILD BUILD [PAIRS [RUNS]]
#   --ab   paired A/B of smc_mc throughput: PAIRS pairs (default 5) of the
#          campaign of 1. above on one thread, BASE_BUILD then BUILD back to
#          back, runs per CPU-second of each and their ratio BUILD/BASE per
#          pair, then the median ratio (load moves both runs of a pair alike)
#   BUILD  build directory holding sw/sitl/smc_mc and smc_sitl (default build)
#   JOBS   smc_mc threads (default: all cores)
#   RUNS   smc_mc runs (default 2000)
#   REPEAT smc_sitl repeats, the best counts (default 3)
# Environment: PYTHON (default python3); BENCH_IR=1 also prints the instructions
# per control tick of both smc_sitl presets under valgrind (callgrind): a
# figure that does not depend on the machine's load.
set -eu
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
if [ "${1:-}" = --ab ]; then
  [ $# -ge 3 ] || { echo "usage: bench_sitl.sh --ab BASE_BUILD BUILD [PAIRS [RUNS]]" >&2; exit 2; }
  A=$2 B=$3 PAIRS=${4:-5} RUNS=${5:-500}
  for b in "$A/sw/sitl/smc_mc" "$B/sw/sitl/smc_mc"; do
    [ -x "$b" ] || { echo "bench_sitl: $b not found: build first (make)" >&2; exit 2; }
  done
  TMP=$(mktemp -d)
  trap 'rm -rf "$TMP"' EXIT INT TERM
  exec "$PY" - "$A" "$B" "$PAIRS" "$RUNS" "$TMP" <<'EOF3'
import resource, statistics, subprocess, sys
a, b, pairs, runs, tmp = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
def cpu(build):
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([build + "/sw/sitl/smc_mc", "--scenario", "conf/sitl/mc_paper.ini", "--set", "run.duration=5",
                    "--set", "mc.laws=ntsmc", "--runs", str(runs), "--jobs", "1", "--seed", "1",
                    "--out", tmp + "/runs.csv"], check=True, stdout=subprocess.DEVNULL)
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
ratios = []
for i in range(pairs):
    ca, cb = cpu(a), cpu(b)
    ratios.append(ca / cb)
    print("bench_sitl ab pair=%d runs=%d base_runs_per_cpu_s=%.1f runs_per_cpu_s=%.1f ratio=%.3f"
          % (i + 1, runs, runs / ca, runs / cb, ca / cb))
print("bench_sitl ab pairs=%d median_ratio=%.3f min=%.3f max=%.3f"
      % (pairs, statistics.median(ratios), min(ratios), max(ratios)))
EOF3
fi
BUILD=${1:-build}
JOBS=${2:-$(nproc 2>/dev/null || echo 2)}
RUNS=${3:-2000}
REPEAT=${4:-3}
MC="$BUILD/sw/sitl/smc_mc"
SITL="$BUILD/sw/sitl/smc_sitl"
for b in "$MC" "$SITL"; do
  [ -x "$b" ] || { echo "bench_sitl: $b not found: build first (make)" >&2; exit 2; }
done
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT INT TERM
DUR=60   # simulated seconds per smc_sitl run (start-up is then a few per cent)
PYDUR=10 # the same case in Python, shorter (x real time does not depend on it)

# Best wall and best CPU (user + sys) seconds of N runs of a command: on a
# shared machine the CPU figure is the steadier one.
best_times() { # N COMMAND...
  "$PY" - "$@" <<'EOF2'
import resource, subprocess, sys, time
best_w = best_c = float("inf")
for _ in range(int(sys.argv[1])):
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(sys.argv[2:], check=True, stdout=subprocess.DEVNULL)
    w = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    c = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    best_w, best_c = min(best_w, w), min(best_c, c)
print("%.6f %.6f" % (best_w, best_c))
EOF2
}
# 1. Monte Carlo throughput: runs per wall second on JOBS threads, and per
# CPU second of one core (times JOBS: what JOBS idle cores would give).
tm=$(best_times 1 "$MC" --scenario conf/sitl/mc_paper.ini --set run.duration=5 --set mc.laws=ntsmc \
     --runs "$RUNS" --jobs "$JOBS" --seed 1 --out "$TMP/runs.csv")
echo "bench_sitl smc_mc scenario=mc_paper law=ntsmc duration_s=5 runs=$RUNS jobs=$JOBS" \
     "$(echo "$RUNS $JOBS $tm" | awk '{ printf "runs_per_s=%.1f runs_per_s_cpu=%.1f", $1 / $3, $2 * $1 / $4 }')"

# 2. smc_sitl, best of REPEAT whole-process runs.
PAPER_SETS="--set plant.model=paper --set plant.motor_tau=0 --set plant.T_max=inf --set wind.speed=0 \
  --set wind.gust_amp=0 --set ctrl.mixer=testbed --set run.law=ntsmc --set run.duration=$DUR"
xrt() { # DUR "wall cpu" -> "x_wall x_cpu"
  echo "$1 $2" | awk '{ printf "x_real_time=%.1f x_real_time_cpu=%.1f", $1 / $2, $1 / $3 }'
}
# shellcheck disable=SC2086
tp=$(best_times "$REPEAT" "$SITL" --scenario conf/sitl/ideal.ini $PAPER_SETS --summary "$TMP/s.json")
tf=$(best_times "$REPEAT" "$SITL" --scenario conf/sitl/paper.ini --set run.duration=$DUR --summary "$TMP/s.json")
xp=$(echo "$DUR $tp" | awk '{ printf "%.1f", $1 / $2 }')
echo "bench_sitl smc_sitl preset=paper sim_s=$DUR $(xrt "$DUR" "$tp")"
echo "bench_sitl smc_sitl preset=full+wind sim_s=$DUR $(xrt "$DUR" "$tf")"

# 3. The Python reference on the same paper case (simulation only, no I/O).
xpy=$("$PY" - "$PYDUR" <<'EOF'
import sys, time
sys.path.insert(0, "tests/sitl")
import ref_spec_sim as r
cfg = dict(r.DEFAULTS)
cfg.update(r.FIXED)
cfg["run.duration"] = sys.argv[1]
t0 = time.process_time()
rows, diverged = r.simulate(cfg)
wall = time.process_time() - t0
print("%.2f" % (float(sys.argv[1]) / wall))
EOF
)
xpc=$(echo "$DUR $tp" | awk '{ printf "%.1f", $1 / $3 }')
ratio=$(echo "$xpc $xpy" | awk '{ printf "%.0f", $1 / $2 }')
echo "bench_sitl python_ref preset=paper sim_s=$PYDUR x_real_time_cpu=$xpy"
echo "bench_sitl ratio smc_sitl/python_ref paper_cpu=$ratio"

# 4. Optional: instructions per tick (whole process / ticks), load-independent.
if [ "${BENCH_IR:-0}" = 1 ] && command -v valgrind >/dev/null; then
  ir_per_tick() {
    # shellcheck disable=SC2068
    valgrind --tool=callgrind --callgrind-out-file="$TMP/cg" "$SITL" $@ --set run.duration=10 \
             --summary "$TMP/s.json" >/dev/null 2>&1
    awk '/^summary:/ { printf "%.0f", $2 / 5000 }' "$TMP/cg"
  }
  # shellcheck disable=SC2086
  ip=$(ir_per_tick --scenario conf/sitl/ideal.ini $PAPER_SETS)
  iff=$(ir_per_tick --scenario conf/sitl/paper.ini)
  echo "bench_sitl smc_sitl preset=paper instructions_per_tick=$ip"
  echo "bench_sitl smc_sitl preset=full+wind instructions_per_tick=$iff"
fi
