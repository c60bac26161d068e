#!/bin/sh
# Monte Carlo driver (smc_mc): same --seed, same rows whatever --jobs; a
# different seed, different draws; one row per (law, run); CLI errors exit 2
# naming the culprit; --report writes the Markdown and the plots (when a
# Python with matplotlib is available).
# usage: test_mc.sh SMC_MC CONF_DIR WORK_DIR
set -u
MC=$1
CONF=$2
W=$3
mkdir -p "$W"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
S="$CONF/mc_paper.ini"
short="--set run.duration=2"

"$MC" --scenario "$S" $short --runs 6 --jobs 1 --seed 42 --out "$W/a.csv" >/dev/null || fail "jobs 1 run"
"$MC" --scenario "$S" $short --runs 6 --jobs 3 --seed 42 --out "$W/b.csv" >/dev/null || fail "jobs 3 run"
cmp -s "$W/a.csv" "$W/b.csv" || fail "same seed, different jobs: rows differ"
"$MC" --scenario "$S" $short --runs 6 --jobs 2 --seed 43 --out "$W/c.csv" >/dev/null || fail "seed 43 run"
cmp -s "$W/a.csv" "$W/c.csv" && fail "different seeds gave identical rows"

# 11 laws x 6 runs + header; paired draws: run i has the same seed for every law.
n=$(wc -l < "$W/a.csv")
[ "$n" -eq 67 ] || fail "expected 67 lines, got $n"
head -1 "$W/a.csv" | grep -q '^law,run,seed,Jxx,' || fail "header"
for law in smc ntsmc svntsmc svntsmc_fa ntsmc_dob svntsmc_dob smc_dob pid indi; do
  grep -q "^$law,5," "$W/a.csv" || fail "no row for $law run 5"
done
s_smc=$(grep '^smc,3,' "$W/a.csv" | cut -d, -f3-13)
s_indi=$(grep '^indi,3,' "$W/a.csv" | cut -d, -f3-13)
[ "$s_smc" = "$s_indi" ] || fail "run 3 draws differ between laws"

# mc.laws restricts the laws (from --set here; the [mc] section works alike).
"$MC" --scenario "$S" $short --set mc.laws=pid,svntsmc --runs 2 --out "$W/d.csv" >/dev/null || fail "mc.laws"
[ "$(cut -d, -f1 "$W/d.csv" | sort -u | tr '\n' ' ')" = "law pid svntsmc " ] || fail "mc.laws rows"

# Errors: exit 2 and a message naming what is wrong.
check_err() {
  want=$1; shift
  "$MC" "$@" >/dev/null 2>"$W/err.txt"
  rc=$?
  [ "$rc" -eq 2 ] || fail "exit $rc (want 2) for: $*"
  grep -q -- "$want" "$W/err.txt" || { fail "message lacks '$want' for: $*"; cat "$W/err.txt"; }
}
check_err "required" --scenario "$S" --out "$W/e.csv"
check_err "--runs" --scenario "$S" --runs 0 --out "$W/e.csv"
check_err "mc.laws: unknown law 'lqr'" --scenario "$S" --set mc.laws=lqr --runs 1 --out "$W/e.csv"
check_err "mc.J_spread" --scenario "$S" --set mc.J_spread=2 --runs 1 --out "$W/e.csv"
check_err "nosuch.ini" --scenario "$W/nosuch.ini" --runs 1 --out "$W/e.csv"
check_err "unknown option" --scenario "$S" --runs 1 --out "$W/e.csv" --bogus 1

# The campaigns are the paper's experiment plus noise and spreads: every key
# outside [sensors] and [mc] must equal paper.ini's (catches drift when
# paper.ini is recalibrated; then update conf/sitl/mc_*.ini alike).
SITL="$(dirname "$MC")/smc_sitl"
strip() { awk '/^\[/{keep = ($0 != "[sensors]" && $0 != "[mc]")} keep' ; }
"$SITL" --scenario "$CONF/paper.ini" --print-scenario | strip > "$W/paper.keys"
for c in mc_paper mc_wind; do
  "$SITL" --scenario "$CONF/$c.ini" --print-scenario | strip > "$W/$c.keys"
  cmp -s "$W/paper.keys" "$W/$c.keys" || { fail "$c.ini differs from paper.ini outside [sensors]/[mc]"; diff "$W/paper.keys" "$W/$c.keys"; }
done

# Report (skipped without matplotlib).
PY=${PYTHON:-/usr/bin/python3}
if "$PY" -c 'import matplotlib, numpy' >/dev/null 2>&1; then
  PYTHON=$PY "$MC" --scenario "$S" $short --runs 4 --out "$W/r.csv" --report "$W/rep" >/dev/null || fail "report run"
  [ -s "$W/rep/report.md" ] || fail "no report.md"
  for law in smc ntsmc svntsmc pid indi; do
    grep -q "^| $law | 4 |" "$W/rep/report.md" || fail "report lacks the $law row"
  done
  [ -s "$W/rep/box_rms_phi_deg.png" ] || fail "no box plot"
else
  echo "skip: no matplotlib for $PY"
fi
echo "$fails failure(s)"
[ "$fails" -eq 0 ]
