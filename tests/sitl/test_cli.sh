#!/bin/sh
# CLI contract of smc_sitl (docs/spec/SITL_INTERFACE.md): exit codes and one-line
# messages naming the key/file/line; partial log on divergence; exact header.
# usage: test_cli.sh SMC_SITL CONF_DIR WORK_DIR
set -u
SITL=$1
CONF=$2
W=$3
mkdir -p "$W"
fails=0

# expect CODE NEEDLE CMD...: exit code CODE and NEEDLE in stderr (one line).
expect() {
  code=$1; needle=$2; shift 2
  "$@" >"$W/out.txt" 2>"$W/err.txt"
  rc=$?
  if [ "$rc" -ne "$code" ]; then
    echo "FAIL: exit $rc, wanted $code: $*"; cat "$W/err.txt"; fails=$((fails + 1)); return
  fi
  if [ -n "$needle" ] && ! grep -qF -- "$needle" "$W/err.txt"; then
    echo "FAIL: stderr lacks '$needle': $*"; cat "$W/err.txt"; fails=$((fails + 1)); return
  fi
  if [ "$code" -eq 2 ] && [ "$(wc -l <"$W/err.txt")" -ne 1 ]; then
    case "$needle" in
      "missing --scenario") ;; # usage text follows the reason
      *) echo "FAIL: message not one line: $*"; cat "$W/err.txt"; fails=$((fails + 1)) ;;
    esac
  fi
  echo "ok: $code '$needle'"
}

printf '[run]\nduration = 0.1\n\n[nosuch]\nx = 1\n' >"$W/badsec.ini"
printf '[run]\nduration = 0.1\n[plant]\nmass = 1\n' >"$W/badkey.ini"
printf '[run]\nduration = 0.1\n[ctrl]\n\nmu = six\n' >"$W/badval.ini"
printf '[run]\nduration = 0.1\n[ctrl]\nalpha = 12\n' >"$W/badgain.ini"
printf '[run]\nduration = 0.1\n' >"$W/ok.ini"
printf '[run]\nduration = 3\n[wind]\nspeed = 60\n[aero]\ncd_area = 0.1\ncp_z = 0.05\n' >"$W/diverge.ini"

expect 2 "missing --scenario" "$SITL"
expect 2 "missing --scenario" "$SITL" --out "$W/x.csv"
expect 2 "$W/none.ini: cannot open" "$SITL" --scenario "$W/none.ini"
expect 2 "$W/badsec.ini:5: unknown section [nosuch]" "$SITL" --scenario "$W/badsec.ini"
expect 2 "$W/badkey.ini:4: unknown key plant.mass" "$SITL" --scenario "$W/badkey.ini"
expect 2 "$W/badval.ini:5: ctrl.mu: bad value 'six'" "$SITL" --scenario "$W/badval.ini"
expect 2 "badgain.ini:4: ctrl.alpha: bad value '12' (expected an odd integer in [1, 2147483647])" "$SITL" --scenario "$W/badgain.ini"
expect 2 "--set 'runlaw=smc': expected SECTION.KEY=VALUE" "$SITL" --scenario "$W/ok.ini" --set runlaw=smc
expect 2 "--set 'run.law': expected SECTION.KEY=VALUE (no '=')" "$SITL" --scenario "$W/ok.ini" --set run.law
expect 2 "--set: unknown section [nope]" "$SITL" --scenario "$W/ok.ini" --set nope.x=1
expect 2 "--set: unknown key run.speed" "$SITL" --scenario "$W/ok.ini" --set run.speed=1
expect 2 "--set: run.duration: bad value 'long'" "$SITL" --scenario "$W/ok.ini" --set run.duration=long
expect 2 "run.law: unknown law 'lqr' (valid: smc, ntsmc, svntsmc" "$SITL" --scenario "$W/ok.ini" --set run.law=lqr
expect 2 "--set needs a value" "$SITL" --scenario "$W/ok.ini" --set
expect 2 "unknown argument '--bogus'" "$SITL" --scenario "$W/ok.ini" --bogus
expect 2 "--out $W/nodir/x.csv: cannot open" "$SITL" --scenario "$W/ok.ini" --out "$W/nodir/x.csv"
expect 0 "" "$SITL" --scenario "$W/ok.ini" --out "$W/ok.csv" --summary "$W/ok.json"

# --set is applied after the file whatever the argument order.
expect 0 "" "$SITL" --set run.duration=0.2 --scenario "$W/ok.ini" --out "$W/ok2.csv"
rows=$(($(wc -l <"$W/ok2.csv") - 1))
if [ "$rows" -ne 100 ]; then echo "FAIL: --set before --scenario ignored ($rows rows)"; fails=$((fails + 1)); fi

# Header, exactly.
want='t,phi,theta,psi,phidot,thetadot,psidot,phi_d,theta_d,psi_d,u1,u2,u3,u4,T1,T2,T3,T4,sigma1,sigma2,sigma3,f1,f2,f3'
got=$(head -n 1 "$W/ok.csv" | cut -d, -f1-24)
if [ "$got" != "$want" ]; then echo "FAIL: header '$got'"; fails=$((fails + 1)); else echo "ok: header"; fi
rows=$(($(wc -l <"$W/ok.csv") - 1))
if [ "$rows" -ne 50 ]; then echo "FAIL: $rows rows, wanted 50"; fails=$((fails + 1)); fi
grep -q '"diverged": false' "$W/ok.json" || { echo "FAIL: summary"; fails=$((fails + 1)); }

# Divergence: exit 1, partial log (header + rows up to the divergence), summary says so.
expect 1 "run diverged" "$SITL" --scenario "$W/diverge.ini" --out "$W/div.csv" --summary "$W/div.json"
rows=$(($(wc -l <"$W/div.csv") - 1))
if [ "$rows" -lt 1 ] || [ "$rows" -ge 1500 ]; then echo "FAIL: diverged log has $rows rows"; fails=$((fails + 1)); fi
grep -q '"diverged": true' "$W/div.json" || { echo "FAIL: diverged summary"; fails=$((fails + 1)); }

echo "$fails failure(s)"
[ "$fails" -eq 0 ]
