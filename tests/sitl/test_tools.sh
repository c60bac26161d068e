#!/bin/sh
# tools/plot_sitl.py, tools/mc_report.py and smc_bench --help on good and bad
# input: bad input exits 2 with one line on stderr and no traceback; a good
# log gives PNGs; a good runs CSV a report (docs/SITL.md "Bad input").
# usage: test_tools.sh CASE SMC_SITL SMC_BENCH TOOLS_DIR WORK_DIR
set -u
CASE=$1
SITL=$2
export SMC_SITL="$SITL" # the tools read the simulator's facts from its --describe
BENCH=$3
TOOLS=$4
W=$5/$CASE
rm -rf "$W"
mkdir -p "$W"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

PY=""
for p in python3 /usr/bin/python3; do
  if $p -c 'import matplotlib, numpy' >/dev/null 2>&1; then PY=$p; break; fi
done

# bad NEEDLE CMD...: exit 2, one line on stderr holding NEEDLE, no traceback.
bad() {
  needle=$1; shift
  "$@" >"$W/out.txt" 2>"$W/err.txt"
  rc=$?
  if [ "$rc" -ne 2 ]; then fail "exit $rc, wanted 2: $*"; cat "$W/err.txt"; return; fi
  if [ "$(wc -l <"$W/err.txt")" -ne 1 ] || grep -q Traceback "$W/err.txt"; then
    fail "not one line: $*"; cat "$W/err.txt"; return
  fi
  grep -qF -- "$needle" "$W/err.txt" || { fail "stderr lacks '$needle': $*"; cat "$W/err.txt"; return; }
  echo "ok: '$needle'"
}

png() {
  [ "$(head -c 4 "$1" | od -An -c | tr -d ' ')" = "211PNG" ] || fail "$1 is not a PNG"
}

# A small runs CSV with the columns mc_report.py reads; saturation is zero
# everywhere (no box plot for it), the SMC law diverges once.
runs_csv() {
  h="run,law,status,diverged,rms_phi_deg,max_phi_deg,chattering,saturation_time_s,control_effort"
  h="$h,rms_theta_deg,rms_psi_deg,Jxx,Jyy,Jzz,c,kT,kM,motor_tau,wind_speed,gust_amp,noise_scale"
  echo "$h"
  for i in 0 1 2 3 4 5; do
    echo "$i,smc,ok,0,4.$i,6.$i,0.$i,0,0.01,1,1,1,1,1,1,1,1,1,1,1,1"
    echo "$i,pid,ok,0,0.$((i + 1)),0.9,0.0$((i + 1)),0,0.02,1,1,1,1,1,1,1,1,1,1,1,1"
  done
  echo "6,smc,diverged,1,,,,,,,,1,1,1,1,1,1,1,1,1,1"
  echo "6,pid,ok,0,0.3,0.9,0.03,0,0.02,1,1,1,1,1,1,1,1,1,1,1,1"
}

case "$CASE" in
  bench_help)
    # Every law the simulator registers is benchmarked and listed, except
    # the INDI baseline (not benchmarked).
    "$BENCH" --help >"$W/help.txt" || fail "--help exit"
    laws=$("$SITL" --scenario /dev/null --set run.law=? 2>&1 | sed -n 's/.*(valid: \(.*\)).*/\1/p' | tr -d ',')
    [ -n "$laws" ] || fail "no law list from smc_sitl"
    for l in $laws; do
      [ "$l" = indi ] && continue
      grep -q " $l\b" "$W/help.txt" || fail "smc_bench --help omits $l"
    done
    echo "laws: $laws" ;;
  plot_bad)
    [ -n "$PY" ] || { echo "no python3 with matplotlib"; exit 77; }
    : >"$W/empty.csv"
    printf 'a,b\n1,2\n' >"$W/other.csv"
    printf '\377\376garbage\n' >"$W/binary.csv"
    "$SITL" --scenario /dev/null --set run.duration=0.02 --out "$W/ok.csv" || fail "log"
    head -c 2000 "$W/ok.csv" >"$W/cut.csv"
    echo x >"$W/file"
    P="$PY $TOOLS/plot_sitl.py"
    bad "log $W/none.csv: no such file" $P --out "$W/p" "$W/none.csv"
    bad "log $W/empty.csv: empty file" $P --out "$W/p" "$W/empty.csv"
    bad "log $W/other.csv: not the expected CSV" $P --out "$W/p" "$W/other.csv"
    bad "log $W/binary.csv: not a CSV text file" $P --out "$W/p" "$W/binary.csv"
    bad "log $W/cut.csv:" $P --out "$W/p" "$W/cut.csv"
    bad "log $W: is a directory" $P --out "$W/p" "$W"
    bad "--out $W/file: exists and is not a directory" $P --out "$W/file" "$W/ok.csv"
    bad "--out $W/no/deep/dir: parent directory $W/no/deep does not exist" $P --out "$W/no/deep/dir" "$W/ok.csv"
    [ ! -e "$W/no" ] || fail "a directory tree was created"
    bad "required: --out" $P "$W/ok.csv" ;;
  plot_good)
    # The paper scenario for 6 s: A (NTSMC) completes, B (SVNTSMC, disturbance
    # x5) loses the rig at 0.96 s; the 4-6 s gust; ctrl.T_min drawn.
    [ -n "$PY" ] || { echo "no python3 with matplotlib"; exit 77; }
    S="$SITL --scenario $(dirname "$TOOLS")/conf/sitl/paper.ini --set run.duration=6"
    $S --out "$W/a.csv" || fail "log a"
    $S --set run.law=svntsmc --set aero.cd_area=0.0025 --set aero.k_flap=0.0001 --out "$W/b.csv" 2>/dev/null
    [ $? -eq 1 ] || fail "run b did not diverge"
    $S --print-scenario >"$W/r.ini" || fail "print-scenario"
    $PY "$TOOLS/plot_sitl.py" --scenario "$W/r.ini" --out "$W/p" "$W/a.csv=A" "$W/b.csv=B" >"$W/o.txt" || fail "plot exit"
    for f in angles rates sliding thrusts torques; do png "$W/p/$f.png"; done
    grep -q "thrusts.png: A (command); .*T_min (ctrl.T_min); gust window; B diverged at 0.96 s" "$W/o.txt" ||
      { fail "thrust panels lack a limit, the gust or the divergence"; cat "$W/o.txt"; }
    grep -q "angles.png: A; B; reference; gust window; B diverged at 0.96 s" "$W/o.txt" || { fail "angles legend"; cat "$W/o.txt"; }
    echo "ok: 5 PNGs" ;;
  plot_rows)
    # plot_sitl.py: a malformed line is named FILE:LINE and column; NaN/inf are
    # flagged; a long log is decimated to --max-points rows (bounded memory).
    [ -n "$PY" ] || { echo "no python3 with matplotlib"; exit 77; }
    P="$PY $TOOLS/plot_sitl.py"
    "$SITL" --scenario /dev/null --set run.duration=2 --out "$W/ok.csv" || fail "log"
    sed '5s/^\([^,]*\),[^,]*,/\1,abc,/' "$W/ok.csv" >"$W/e.csv"
    bad "log $W/e.csv:5: column 2 (phi): 'abc' is not a number" $P --out "$W/p" "$W/e.csv"
    sed '5s/^\([^,]*\),[^,]*,/\1,1_0,/' "$W/ok.csv" >"$W/e.csv"
    bad "log $W/e.csv:5: column 2 (phi): '1_0' is not a number" $P --out "$W/p" "$W/e.csv"
    sed '6s/$/,1/' "$W/ok.csv" >"$W/e.csv"
    bad "log $W/e.csv:6: 59 fields, the header has 58" $P --out "$W/p" "$W/e.csv"
    head -c -1 "$W/ok.csv" >"$W/e.csv"
    bad "log $W/e.csv:1001: last line cut (no newline)" $P --out "$W/p" "$W/e.csv"
    bad "--max-points 1: expected an integer >= 2" $P --max-points 1 --out "$W/p" "$W/ok.csv"
    [ ! -e "$W/p" ] || fail "a refused plot wrote its directory"
    sed '5s/^\([^,]*\),[^,]*,[^,]*,/\1,nan,inf,/;7s/^\([^,]*\),[^,]*,/\1,-inf,/' "$W/ok.csv" >"$W/n.csv"
    $P --out "$W/n" "$W/n.csv=N" >"$W/o.txt" || fail "NaN log: exit"
    grep -q "angles.png: .*NON-FINITE (not drawn) N: phi 2, theta 1" "$W/o.txt" || { fail "NaN/inf not flagged"; cat "$W/o.txt"; }
    grep -q "rates.png: .*NON-FINITE" "$W/o.txt" && fail "rates flagged without a NaN in them"
    sed 's/$/\r/' "$W/ok.csv" >"$W/crlf.csv"
    $P --out "$W/c" "$W/crlf.csv" >/dev/null || fail "a CRLF log was refused"
    # a reader that closes stdout early: the work goes on, exit 0, no traceback, every PNG written
    ( $P --out "$W/sp" "$W/ok.csv" 2>"$W/sp.err"; echo $? >"$W/sp.rc" ) | head -c 1 >/dev/null
    [ "$(cat "$W/sp.rc")" -eq 0 ] || fail "closed stdout: exit $(cat "$W/sp.rc")"
    [ -s "$W/sp.err" ] && fail "closed stdout: stderr: $(cat "$W/sp.err")"
    png "$W/sp/torques.png"
    $P --max-points 100 --out "$W/d" "$W/ok.csv=A" >"$W/o.txt" || fail "decimated plot"
    kept=$(sed -n 's/.*angles.png: .*decimated A 1000 rows -> \([0-9]*\) points.*/\1/p' "$W/o.txt")
    [ -n "$kept" ] && [ "$kept" -le 100 ] && [ "$kept" -ge 90 ] || { fail "decimation: '$kept' points kept of 1000 (max 100)"; cat "$W/o.txt"; } ;;
  plot_signal)
    # SIGTERM / SIGHUP while plotting: one line, exit 128 + signo, no temporary
    # file left, every earlier PNG whole (old or new, never half-written).
    [ -n "$PY" ] || { echo "no python3 with matplotlib"; exit 77; }
    "$SITL" --scenario /dev/null --set run.duration=120 --out "$W/long.csv" || fail "log"
    $PY "$TOOLS/plot_sitl.py" --out "$W/p" "$W/long.csv" >/dev/null || fail "first plot"
    for d in 1 3; do
      for sig in TERM HUP; do
        $PY "$TOOLS/plot_sitl.py" --title "again" --out "$W/p" "$W/long.csv" >/dev/null 2>"$W/e.txt" &
        pid=$!
        sleep "$d"
        kill "-$sig" "$pid" 2>/dev/null
        wait "$pid"
        rc=$?
        case $sig in TERM) want=143 ;; HUP) want=129 ;; esac
        if [ "$rc" -ne 0 ]; then
          [ "$rc" -eq "$want" ] || fail "SIG$sig after $d s: exit $rc, want $want"
          # an empty stderr: the signal came before Python had imported the
          # tool and installed its handler (a loaded machine); the default
          # action then ends it before it wrote anything, checked below
          if [ -s "$W/e.txt" ]; then
            grep -q "^plot_sitl.py: interrupted by SIG$sig (no output replaced)$" "$W/e.txt" || fail "SIG$sig: $(cat "$W/e.txt")"
          fi
        fi
        ls -A "$W/p" | grep -q '^\.' && fail "SIG$sig after $d s: temporary file left: $(ls -A "$W/p")"
        for f in angles rates sliding thrusts torques; do png "$W/p/$f.png"; done
      done
    done ;;
  direct)
    # The tools the docs run directly are executable and, started by a python3
    # without numpy (first on PATH), rerun themselves under /usr/bin/python3,
    # or say in one line what to install.
    [ -n "$PY" ] || { echo "no python3 with matplotlib"; exit 77; }
    mkdir -p "$W/bin"
    printf '#!/bin/sh\nexec %s -S "$@"\n' "$(command -v "$PY")" >"$W/bin/python3" # -S: no site-packages, no numpy
    chmod +x "$W/bin/python3"
    "$W/bin/python3" -c 'import numpy' 2>/dev/null && { echo "cannot hide numpy"; exit 77; }
    for t in plot_sitl.py mc_report.py ppz_log_plot.py smc_design.py; do
      [ -x "$TOOLS/$t" ] || fail "$t is not executable"
      PATH="$W/bin:$PATH" PYTHON="$PY" "$TOOLS/$t" --help >"$W/h.txt" 2>"$W/e.txt" || { fail "$t --help run directly"; cat "$W/e.txt"; }
      grep -q "^usage: $t" "$W/h.txt" || fail "$t --help: no usage"
    done
    PATH="$W/bin:$PATH" SMC_TOOLS_REEXEC=1 "$TOOLS/plot_sitl.py" --help >"$W/h.txt" 2>"$W/e.txt"
    [ $? -eq 2 ] && [ "$(wc -l <"$W/e.txt")" -eq 1 ] && grep -q "needs numpy and matplotlib.*apt-get install python3-numpy python3-matplotlib" "$W/e.txt" ||
      { fail "no Python with numpy: not one line saying what to install"; cat "$W/e.txt"; } ;;
  report_bad)
    [ -n "$PY" ] || { echo "no python3 with matplotlib"; exit 77; }
    runs_csv >"$W/runs.csv"
    : >"$W/empty.csv"
    echo x >"$W/file"
    R="$PY $TOOLS/mc_report.py"
    bad "report directory $W/file: exists and is not a directory" $R --runs "$W/runs.csv" --out "$W/file"
    bad "parent directory $W/no/deep does not exist" $R --runs "$W/runs.csv" --out "$W/no/deep/dir"
    [ ! -e "$W/no" ] || fail "a directory tree was created"
    bad "runs $W/empty.csv: empty file" $R --runs "$W/empty.csv" --out "$W/r"
    bad "runs $W/none.csv: no such file" $R --runs "$W/none.csv" --out "$W/r"
    bad "not the expected CSV: header lacks" $R --runs "$W/file" --out "$W/r" ;;
  report_rows)
    # Every bad row of a runs CSV is an error naming file:line and column
    # (never dropped while the table counts it); --skip-bad-rows counts and lists them.
    [ -n "$PY" ] || { echo "no python3 with matplotlib"; exit 77; }
    R="$PY $TOOLS/mc_report.py"
    runs_csv >"$W/good.csv"
    edit() { sed "$1" "$W/good.csv" >"$W/e.csv"; }
    edit '3s/,pid,ok,0,/,pid,okay,0,/'; bad "e.csv:3: column 3 (status): 'okay' is not a status" $R --runs "$W/e.csv" --out "$W/r"
    edit '3s/,pid,ok,0,/,pid,ok,1,/'; bad "e.csv:3: column 4 (diverged): '1' disagrees with status ok" $R --runs "$W/e.csv" --out "$W/r"
    edit '2s/,smc,ok,0,4.0,/,smc,ok,0,nan,/'; bad "e.csv:2: column 5 (rms_phi_deg): 'nan' is not a finite number" $R --runs "$W/e.csv" --out "$W/r"
    edit '2s/,smc,ok,0,4.0,/,smc,ok,0,inf,/'; bad "e.csv:2: column 5 (rms_phi_deg): 'inf'" $R --runs "$W/e.csv" --out "$W/r"
    edit '2s/,smc,ok,0,4.0,/,smc,ok,0,4.0x,/'; bad "e.csv:2: column 5 (rms_phi_deg): '4.0x'" $R --runs "$W/e.csv" --out "$W/r"
    edit '2s/,smc,ok,0,4.0,/,smc,ok,0,-4.0,/'; bad "e.csv:2: column 5 (rms_phi_deg): '-4.0' is not a finite number >= 0" $R --runs "$W/e.csv" --out "$W/r"
    edit '2s/,1,1,1,1,1,1,1,1,1,1$/,1,1,1,1,1,1,1,1,1,x/'; bad "e.csv:2: column 21 (noise_scale): 'x' is not a finite number" $R --runs "$W/e.csv" --out "$W/r"
    edit '2s/^0,smc,/x,smc,/'; bad "e.csv:2: column 1 (run): 'x' is not a run index" $R --runs "$W/e.csv" --out "$W/r"
    edit '4s/^1,smc,/0,smc,/'; bad "e.csv:4: column 1 (run): smc run 0 again (first at line 2)" $R --runs "$W/e.csv" --out "$W/r"
    edit '2s/,smc,ok,0,4.0,6.0,0.0,0,0.01,1,1,/,smc,config,0,4.0,,,,,,,/'
    bad "e.csv:2: column 5 (rms_phi_deg): '4.0' in a run whose configuration was refused" $R --runs "$W/e.csv" --out "$W/r"
    # smc_mc's own file: its crc32 column is checked
    if [ -x "$(dirname "$SITL")/smc_mc" ]; then
      "$(dirname "$SITL")/smc_mc" --scenario "$(dirname "$TOOLS")/conf/sitl/mc_paper.ini" --set run.duration=0.5 \
        --set mc.laws=smc,pid --runs 3 --out "$W/mc.csv" >/dev/null || fail "smc_mc"
      $R --runs "$W/mc.csv" --out "$W/rmc" >/dev/null || fail "report of smc_mc's own file"
      sed '3s/^\(smc,1,[0-9]*,\)[0-9]/\19/' "$W/mc.csv" >"$W/e.csv"
      bad "e.csv:3: column 33 (crc32):" $R --runs "$W/e.csv" --out "$W/r"
    fi
    [ ! -e "$W/r" ] || fail "a refused report wrote its directory"
    # --skip-bad-rows: left out, counted on stdout and listed in the report
    edit '3s/,pid,ok,0,/,pid,okay,0,/;4s/^1,smc,/0,smc,/'
    $R --runs "$W/e.csv" --out "$W/r" --skip-bad-rows >"$W/o.txt" || fail "--skip-bad-rows exit"
    grep -q "2 bad rows left out" "$W/o.txt" || fail "--skip-bad-rows: not counted on stdout"
    grep -q '^\*\*2 malformed or duplicated rows left out\*\*' "$W/r/report.md" || fail "--skip-bad-rows: not in the report"
    grep -q "e.csv:3: column 3 (status)" "$W/r/report.md" || fail "--skip-bad-rows: row not listed"
    grep -q '^| smc | 6 | 1 |' "$W/r/report.md" || fail "--skip-bad-rows: smc counts 6 runs"
    # an undefined (empty) metric of a completed run is counted in the table
    edit '2s/,smc,ok,0,4.0,6.0,/,smc,ok,0,4.0,,/'
    $R --runs "$W/e.csv" --out "$W/u" >/dev/null || fail "empty metric"
    grep -q "max roll error after 1 s (deg) | .* (1 undefined) |" "$W/u/report.md" || fail "undefined metric not counted" ;;
  report_good)
    [ -n "$PY" ] || { echo "no python3 with matplotlib"; exit 77; }
    runs_csv >"$W/runs.csv"
    $PY "$TOOLS/mc_report.py" --runs "$W/runs.csv" --out "$W/r" >/dev/null || fail "report exit"
    grep -q '^| smc | 7 | 1 |' "$W/r/report.md" || fail "smc row: 7 runs, 1 diverged"
    grep -q 'No box plot of the rotor saturation time' "$W/r/report.md" || fail "zero metric not named"
    [ ! -e "$W/r/box_saturation_time_s.png" ] || fail "empty saturation box plot"
    png "$W/r/box_rms_phi_deg.png"
    echo "ok: report" ;;
  *)
    echo "unknown case $CASE"; exit 2 ;;
esac
echo "$fails failure(s)"
[ "$fails" -eq 0 ]
