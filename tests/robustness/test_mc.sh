#!/bin/sh
# Monte Carlo driver (smc_mc): same --seed, same rows whatever --jobs; a
# different seed, different draws; one row per (law, run); CLI errors exit 2
# naming the culprit; --report writes the Markdown and the plots (when a
# Python with matplotlib is available).
# usage: test_mc.sh SMC_MC CONF_DIR WORK_DIR
set -u
MC=$1
export SMC_MC="$MC" # the tools read the runs columns from its --describe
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
for c in mc_paper mc_wind mc_fault_rotor mc_fault_lag mc_fault_gyro mc_fault_delay; do
  "$SITL" --scenario "$CONF/$c.ini" --print-scenario | strip > "$W/$c.keys"
  cmp -s "$W/paper.keys" "$W/$c.keys" || { fail "$c.ini differs from paper.ini outside [sensors]/[mc]"; diff "$W/paper.keys" "$W/$c.keys"; }
done

# Fault draws (issue 23): a campaign without fault keys has no fault
# columns (checked above: the header is the old one, and a.csv's rows are
# the draws of before); with them, every row records its faults, and
# smc_sitl given a row's draws (and the nominal controller model) flies the
# same run. Bad draw ranges exit 2 naming both keys.
head -1 "$W/a.csv" | grep -q 'fault_rotor' && fail "mc_paper has fault columns"
for c in rotor lag gyro delay; do
  "$MC" --scenario "$CONF/mc_fault_$c.ini" $short --set mc.laws=indi,pid --runs 3 --seed 7 --out "$W/f_$c.csv" \
    >/dev/null || fail "mc_fault_$c run"
  head -1 "$W/f_$c.csv" | grep -q ',bad_input_events,chattering_phi,chattering_theta,chattering_psi,fault_rotor,fault_rotor_eff,fault_rotor_t,fault_lag_scale,gyro_bias_p,gyro_bias_q,gyro_bias_r,vib_amp,vib_hz,vib_phase,delay,crc32$' \
    || fail "mc_fault_$c: fault columns"
done
col() { awk -F, -v want="$2" 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == want) c = k } NR > 1 && $1 == "indi" && $2 == 1 { print $c }' "$1"; }
[ "$(col "$W/f_delay.csv" delay)" = 1 ] || fail "mc_fault_delay: delay column"
[ "$(col "$W/f_lag.csv" fault_lag_scale)" = 2 ] || fail "mc_fault_lag: lag column"
r=$(col "$W/f_rotor.csv" fault_rotor); e=$(col "$W/f_rotor.csv" fault_rotor_eff); t=$(col "$W/f_rotor.csv" fault_rotor_t)
awk -v r="$r" -v e="$e" -v t="$t" 'BEGIN { exit !(r >= 1 && r <= 4 && e >= 0.6 && e <= 0.8 && t >= 2.5 && t <= 3.5) }' \
  || fail "mc_fault_rotor: draw r=$r eff=$e t=$t outside the campaign's ranges"
# Reproduce indi run 1 of the gyro campaign with smc_sitl.
nominal=$("$SITL" --scenario "$CONF/mc_fault_gyro.ini" --print-scenario | awk -F' = ' '/^\[/{s = substr($0, 2, length($0) - 2)}
  s == "ctrl" && ($1 == "Jxx" || $1 == "Jyy" || $1 == "Jzz" || $1 == "c" || $1 == "kT" || $1 == "kM") { printf " --set ctrl.%s=%s", $1, $2 }')
sets="--set run.law=indi --set run.seed=$(col "$W/f_gyro.csv" seed) --set indi.act_tau=0.02$nominal"
for k in Jxx Jyy Jzz c kT kM motor_tau; do sets="$sets --set plant.$k=$(col "$W/f_gyro.csv" $k)"; done
for k in gyro_bias_p gyro_bias_q gyro_bias_r vib_amp vib_hz vib_phase delay; do
  sets="$sets --set sensors.$k=$(col "$W/f_gyro.csv" $k)"
done
# shellcheck disable=SC2086
"$SITL" --scenario "$CONF/mc_fault_gyro.ini" $short $sets --summary "$W/f.json" --quiet || fail "reproduce: smc_sitl"
got=$(sed -n 's/.*"phi": {"rms_err_deg": \([^,]*\),.*/\1/p' "$W/f.json")
want=$(col "$W/f_gyro.csv" rms_phi_deg)
awk -v a="$got" -v b="$want" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(b > 0 && d <= 1e-4 * b) }' \
  || fail "reproduce: smc_sitl rms_phi $got, the row says $want"
# Turning another fault on moves neither the plant draws nor the rotor draw.
"$MC" --scenario "$CONF/mc_fault_rotor.ini" $short --set mc.laws=indi,pid --set mc.gyro_bias=2 --runs 3 --seed 7 \
  --out "$W/f_rb.csv" >/dev/null || fail "rotor + bias run"
# the plant draws (fields 1-13) and the rotor draw, found by name (columns may be added before them)
rf=$(head -1 "$W/f_rotor.csv" | tr , '\n' | grep -n '^fault_rotor' | cut -d: -f1 | paste -sd,)
[ -n "$rf" ] || fail "mc_fault_rotor: no fault_rotor columns"
[ "$(cut -d, -f"1-13,$rf" "$W/f_rb.csv")" = "$(cut -d, -f"1-13,$rf" "$W/f_rotor.csv")" ] \
  || fail "a gyro-bias draw moved the plant or rotor draws"
[ "$(col "$W/f_rb.csv" gyro_bias_p)" = 0 ] && fail "mc.gyro_bias drew nothing"
# Shards of a fault campaign merge into the whole campaign, fault columns included.
for k in 1 2; do
  "$MC" --scenario "$CONF/mc_fault_gyro.ini" $short --set mc.laws=indi,pid --runs 3 --seed 7 --shard $k/2 \
    --out "$W/f_g$k.csv" >/dev/null || fail "gyro shard $k"
done
"$MC" --merge "$W/f_g1.csv" "$W/f_g2.csv" --out "$W/f_gm.csv" >/dev/null || fail "merge of fault shards"
cmp -s "$W/f_gm.csv" "$W/f_gyro.csv" || fail "merged fault shards differ from the whole campaign"
check_err "mc.rotor_loss_min = 0.5 (--set), mc.rotor_loss_max = 0.4 (.*mc_fault_rotor.ini:[0-9]*): a draw range needs min <= max" --scenario "$CONF/mc_fault_rotor.ini" \
  --set mc.rotor_loss_min=0.5 --runs 1 --out "$W/e.csv"
check_err "mc.delay_max = 1.5 (--set): delays are whole ticks" --scenario "$S" --set mc.delay_max=1.5 --runs 1 --out "$W/e.csv"
check_err "mc.vib_hz_max" --scenario "$S" --set mc.vib_hz_max=-1 --runs 1 --out "$W/e.csv"

# Report (skipped without matplotlib).
PY=${PYTHON:-/usr/bin/python3}
if "$PY" -c 'import matplotlib, numpy' >/dev/null 2>&1; then
  PYTHON=$PY "$MC" --scenario "$S" $short --runs 4 --out "$W/r.csv" --report "$W/rep" >/dev/null || fail "report run"
  [ -s "$W/rep/report.md" ] || fail "no report.md"
  for law in smc ntsmc svntsmc pid indi; do
    grep -q "^| $law | 4 |" "$W/rep/report.md" || fail "report lacks the $law row"
  done
  [ -s "$W/rep/box_rms_phi_deg.png" ] || fail "no box plot"
  # The Monte Carlo fault table (scripts/fault_mc.sh): its median and p95
  # against an independent computation (numpy's linear quantile), lost runs.
  "$PY" "$(dirname "$0")/../../tools/fault_mc_table.py" --title T --out "$W/ft.md" rotor="$W/f_rotor.csv" \
    lag="$W/f_lag.csv" >/dev/null || fail "fault_mc_table run"
  want=$(awk -F, 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == "rms_phi_deg") c = k }
    NR > 1 && $1 == "pid" && $14 == "ok" { v[n++] = $c } NR > 1 && $1 == "pid" && $15 == 1 { lost++ }
    END { for (i = 0; i < n; i++) for (j = i + 1; j < n; j++) if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
          p = 0.95 * (n - 1); lo = int(p); hi = (lo + 1 < n) ? lo + 1 : lo
          printf "| lag | pid | %d | %d | %.3g | %.3g |", n + lost, lost, (n % 2) ? v[(n - 1) / 2] : (v[n / 2 - 1] + v[n / 2]) / 2,
                 v[lo] + (v[hi] - v[lo]) * (p - lo) }' "$W/f_lag.csv")
  grep -qF "$want" "$W/ft.md" || { fail "fault table row: want '$want'"; grep "lag | pid" "$W/ft.md"; }
  "$PY" "$(dirname "$0")/../../tools/fault_mc_table.py" --title T --out "$W/ft.md" "$W/f_lag.csv" >/dev/null 2>"$W/err.txt"
  [ $? -eq 2 ] && grep -q "expected NAME=RUNS.csv" "$W/err.txt" || fail "fault_mc_table: bad argument not refused"

else
  echo "skip: no matplotlib for $PY"
fi
echo "$fails failure(s)"
[ "$fails" -eq 0 ]
