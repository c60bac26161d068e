#!/bin/sh
# One bad input or output of smc_sitl (docs/SITL.md "Bad input and failed
# outputs"): its exit code, its one-line message, and that nothing that
# existed before was touched.
# usage: test_bad_io.sh CASE SMC_SITL CONF_DIR WORK_DIR
set -u
CASE=$1
SITL=$2
CONF=$3
W=$4/$CASE
rm -rf "$W"
mkdir -p "$W"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# expect CODE NEEDLE CMD...: exit CODE, NEEDLE in a one-line stderr.
expect() {
  code=$1; needle=$2; shift 2
  "$@" >"$W/out.txt" 2>"$W/err.txt"
  rc=$?
  if [ "$rc" -ne "$code" ]; then fail "exit $rc, wanted $code: $*"; cat "$W/err.txt"; return; fi
  if [ -n "$needle" ] && ! grep -qF -- "$needle" "$W/err.txt"; then
    fail "stderr lacks '$needle': $*"; cat "$W/err.txt"; return
  fi
  if [ "$code" -ne 0 ] && [ "$(wc -l <"$W/err.txt")" -ne 1 ]; then fail "not one line: $*"; cat "$W/err.txt"; return; fi
  echo "ok: $code '$needle'"
}

# same FILE COPY: FILE is byte-identical to COPY (an earlier result kept).
same() {
  if ! cmp -s "$1" "$2"; then fail "$1 was modified"; else echo "ok: $1 untouched"; fi
}

printf '[run]\nduration = 0.1\n' >"$W/ok.ini"
printf '[run]\nduration = 0.1\n[ctrl]\nbeta_theta = 25\n' >"$W/order.ini"
printf '[run]\nduration = 0.1\nlaw = ntsmc\n[law.ntsmc]\nctrl.alpha = 13\n' >"$W/lawsec.ini"
RUN="$SITL --scenario $W/ok.ini"

case "$CASE" in
  scenario_dir)
    for d in "$CONF" / .; do
      expect 2 "$d: is a directory" $SITL --scenario "$d"
    done
    # an endless file is refused, not read forever
    expect 2 "/dev/zero: larger than 1048576 bytes: not a scenario file" $SITL --scenario /dev/zero ;;
  out_dev_full)
    expect 1 "--out /dev/full: write error: No space left on device" $RUN --out /dev/full
    expect 1 "--summary /dev/full: write error" $RUN --summary /dev/full
    expect 1 "--out -: write error" sh -c "$RUN --out - >/dev/full"
    expect 1 "stdout: write error" sh -c "$RUN >/dev/full" # the result line
    for opt in --help --list-keys "--scenario $W/ok.ini --print-scenario"; do
      expect 1 "stdout: write error" sh -c "$SITL $opt >/dev/full"
    done ;;
  out_proc)
    cat /proc/version >"$W/before"
    expect 2 "--out /proc/version: cannot open" $RUN --out /proc/version
    cat /proc/version >"$W/after" # procfs sizes read 0: compare what it reads
    same "$W/after" "$W/before" ;;
  out_dir)
    expect 2 "--out $W: is a directory" $RUN --out "$W"
    expect 2 "--summary $W: is a directory" $RUN --summary "$W" ;;
  refused_keeps_old)
    # A gain the core refuses, and one outside its row's range (smc_params.def,
    # refused by the parser): the earlier log and summary stay as they were.
    $RUN --out "$W/log.csv" --summary "$W/s.json" || fail "first run"
    cp "$W/log.csv" "$W/log.bak"; cp "$W/s.json" "$W/s.bak"
    expect 2 "ctrl.alpha = 11 (default), ctrl.beta = 23 (--set), roll axis: refused by the core: need alpha < beta < 2 alpha" \
      $RUN --set ctrl.beta=23 --out "$W/log.csv" --summary "$W/s.json"
    same "$W/log.csv" "$W/log.bak"; same "$W/s.json" "$W/s.bak"
    expect 2 "--set: ctrl.alpha: bad value '12' (expected an odd integer in [1, 2147483647])" \
      $RUN --set ctrl.alpha=12 --out "$W/log.csv" --summary "$W/s.json"
    same "$W/log.csv" "$W/log.bak"; same "$W/s.json" "$W/s.bak" ;;
  failed_write_keeps_old)
    # The summary cannot be written: neither output replaces its earlier file.
    $RUN --out "$W/log.csv" || fail "first run"
    cp "$W/log.csv" "$W/log.bak"
    expect 1 "--summary /dev/full: write error" $RUN --set run.duration=0.2 --out "$W/log.csv" --summary /dev/full
    same "$W/log.csv" "$W/log.bak"
    if ls -a "$W" | grep -q '^\.log\.csv\.'; then fail "temporary file left behind"; fi ;;
  core_key)
    # a model key outside its row's range (smc_params_setup.def): the parser
    expect 2 "--set: ctrl.kT: value '0' out of range (0, inf)" $RUN --set ctrl.kT=0
    expect 2 "ctrl.kT = 1e-50 (--set) (0 in single precision): refused by the core" $RUN --set ctrl.kT=1e-50
    expect 2 "ctrl.alpha = 11 (default), ctrl.beta_theta = 25 ($W/order.ini:4), pitch axis: refused by the core: need alpha < beta < 2 alpha" \
      $SITL --scenario "$W/order.ini"
    # a [law.NAME] key is checked before the run too, and named with its section
    expect 2 "ctrl.alpha = 13 ([law.ntsmc]), ctrl.beta = 13 (default), roll axis: refused by the core: need alpha < beta < 2 alpha" \
      $SITL --scenario "$W/lawsec.ini"
    expect 2 "--set: ctrl.Jyy: value '-1' out of range (0, inf)" $RUN --set ctrl.Jyy=-1
    expect 2 "ctrl.Jyy = 1e-50 (--set) (0 in single precision): refused by the core: need Jxx, Jyy, Jzz finite > 0" \
      $RUN --set ctrl.Jyy=1e-50
    expect 2 "--set: ctrl.arm_threshold: value '0' out of range (0, inf)" $RUN --set ctrl.arm_threshold=0
    expect 2 "ctrl.dob_L_theta = 1500 (--set), pitch axis: refused by the core: discrete observer unstable: need dob_L * dt < 2" \
      $RUN --set run.law=ntsmc_dob --set ctrl.dob_L_theta=1500
    # outside the row's range: the parser; inside in double but 0 as the core's float: the core
    expect 2 "--set: ctrl.dob_max_psi: value '0' out of range (0, inf)" \
      $RUN --set run.law=ntsmc_dob --set ctrl.dob_max_psi=0
    expect 2 "ctrl.dob_max_psi = 1e-50 (--set) (0 in single precision), yaw axis: refused by the core: observer clamp dob_max must be finite and > 0" \
      $RUN --set run.law=ntsmc_dob --set ctrl.dob_max_psi=1e-50
    expect 2 "ctrl.T_min = 3 (--set) must be below ctrl.T_max = 2.5 (--set)" $RUN --set ctrl.T_max=2.5 --set ctrl.T_min=3
    expect 2 "ctrl.T_min = 0.096 (default) must be below ctrl.T_max = 0.05 (default: plant.T_max, --set)" $RUN --set plant.T_max=0.05 ;;
  subnormal)
    expect 2 "--set: plant.Jr: bad value '1e-320' (subnormal" $RUN --set plant.Jr=1e-320
    expect 2 "bad value '1e400' (beyond the largest double" $RUN --set plant.Jr=1e400
    expect 0 "" $RUN --set plant.Jr=0 --quiet ;;
  summary_checked_first)
    # A bad --summary is refused before a long run, and no log is left.
    expect 2 "--summary $W/nodir/s.json: cannot open" \
      $RUN --set run.duration=3600 --out "$W/log.csv" --summary "$W/nodir/s.json"
    [ ! -e "$W/log.csv" ] || fail "a log was written" ;;
  equal_outputs)
    cp "$W/ok.ini" "$W/ok.bak"
    expect 2 "--summary $W/x: same file as --out $W/x" $RUN --out "$W/x" --summary "$W/x"
    expect 2 "--out $W/ok.ini: same file as --scenario $W/ok.ini" $RUN --out "$W/ok.ini"
    expect 2 "same file as --scenario" $RUN --summary "$W/../$CASE/ok.ini"
    expect 2 "--summary -: same file as --out -" $RUN --out - --summary -
    same "$W/ok.ini" "$W/ok.bak" ;;
  result_line)
    $RUN >"$W/o.txt" 2>"$W/e.txt" || fail "run failed"
    [ "$(wc -l <"$W/o.txt")" -eq 1 ] || fail "stdout is not one line"
    grep -q '^smc_sitl law=ntsmc plant=paper completed t_end_s=0.1 rms_err_deg=' "$W/o.txt" || { fail "result line"; cat "$W/o.txt"; }
    $RUN --quiet >"$W/o.txt" || fail "quiet run failed"
    [ ! -s "$W/o.txt" ] || fail "--quiet printed"
    $RUN --summary "$W/s.json" >"$W/o.txt" || fail "summary run failed"
    [ ! -s "$W/o.txt" ] || fail "printed with --summary" ;;
  duration_rounding)
    # N = round(duration / 0.002): 0.001 s is one tick, 0.0009 s none.
    expect 0 "" $RUN --set run.duration=0.001 --out "$W/one.csv"
    [ "$(wc -l <"$W/one.csv")" -eq 2 ] || fail "0.001 s: not 1 row"
    expect 0 "" $RUN --set run.duration=0.0031 --out "$W/two.csv"
    [ "$(wc -l <"$W/two.csv")" -eq 3 ] || fail "0.0031 s: not 2 rows"
    expect 2 "run.duration = 0.0009 (--set) gives N = round(duration / 0.002 s) = 0 control ticks (need >= 0.001 s)" \
      $RUN --set run.duration=0.0009 ;;
  interrupt_keeps_old)
    # SIGINT during a long run: the earlier log stays, no temporary file is left.
    $RUN --out "$W/log.csv" || fail "first run"
    cp "$W/log.csv" "$W/log.bak"
    $RUN --set run.duration=3600 --out "$W/log.csv" --summary "$W/s.json" &
    pid=$!
    sleep 0.5
    kill -INT "$pid"
    wait "$pid"
    rc=$?
    [ "$rc" -ne 0 ] || fail "an interrupted run exited 0"
    same "$W/log.csv" "$W/log.bak"
    [ ! -e "$W/s.json" ] || fail "a summary appeared"
    if ls -a "$W" | grep -q '^\.'"log.csv\.\|^\.s\.json\."; then fail "temporary file left behind"; fi ;;
  signals)
    # Every catchable signal that ends the process: the earlier log stays, no
    # temporary file is left, and the process dies of that signal (128 + signo).
    $RUN --out "$W/log.csv" || fail "first run"
    cp "$W/log.csv" "$W/log.bak"
    for pair in HUP:1 QUIT:3 USR1:10 USR2:12 ALRM:14 PIPE:13 TERM:15; do # Linux numbers
      sig=${pair%:*} num=${pair#*:}
      $RUN --set run.duration=3600 --out "$W/log.csv" --summary "$W/s.json" &
      pid=$!
      sleep 0.3
      kill "-$sig" "$pid"
      wait "$pid"
      rc=$?
      [ "$rc" -eq $((128 + num)) ] || fail "SIG$sig: exit $rc, want $((128 + num))"
      same "$W/log.csv" "$W/log.bak"
      [ ! -e "$W/s.json" ] || fail "SIG$sig: a summary appeared"
      if ls -a "$W" | grep -q '^\.log\.csv\.\|^\.s\.json\.'; then fail "SIG$sig: temporary file left behind"; fi
    done ;;
  repeated_option)
    # An option with a value given twice is refused (one value would be dropped); --set repeats.
    expect 2 "--out given twice (each option but --set is given once)" $RUN --out "$W/a.csv" --out "$W/b.csv"
    expect 2 "--scenario given twice" $RUN --scenario "$W/ok.ini"
    expect 2 "--summary given twice" $RUN --summary "$W/a.json" --summary "$W/b.json"
    [ ! -e "$W/a.csv" ] && [ ! -e "$W/b.csv" ] || fail "a refused command line wrote a log"
    expect 0 "" $RUN --set run.duration=0.2 --set run.duration=0.1 --quiet --quiet ;;
  out_link)
    # A link to a file: that file is replaced, the link stays; a link to nothing is refused.
    $RUN --out "$W/real.csv" || fail "first run"
    ln -s real.csv "$W/link.csv"
    expect 0 "" $RUN --set run.duration=0.2 --out "$W/link.csv"
    [ -L "$W/link.csv" ] || fail "the link was replaced by a file"
    [ "$(wc -l <"$W/real.csv")" -eq 101 ] || fail "the file the link points to was not replaced"
    ln -s nowhere.csv "$W/dangling.csv"
    expect 2 "--out $W/dangling.csv: a symbolic link to nothing (refused: give the file itself)" \
      $RUN --out "$W/dangling.csv"
    [ ! -e "$W/nowhere.csv" ] || fail "a dangling link's target was created" ;;
  closed_pipe)
    # A reader that closes the pipe early: no temporary file, death by SIGPIPE (141).
    ( $SITL --scenario "$W/ok.ini" --set run.duration=20 --out - 2>"$W/e.txt"; echo $? >"$W/rc" ) | head -n 1 >/dev/null
    [ "$(cat "$W/rc")" -eq 141 ] || fail "closed pipe: exit $(cat "$W/rc"), want 141"
    if ls -a "$W" | grep -q '^\..*\.[A-Za-z0-9]\{6\}$'; then fail "temporary file left behind"; fi ;;
  ini_constructs)
    # What inih accepts beyond "[section]" and "key = value": refused or as documented.
    printf '[run]\nduration = 1\n  5\n' >"$W/cont.ini"
    expect 2 "$W/cont.ini:3: indented line (an INI continuation line" $SITL --scenario "$W/cont.ini"
    printf '[run]\n  duration = 0.1\n' >"$W/indent.ini"
    expect 2 "$W/indent.ini:2: indented line" $SITL --scenario "$W/indent.ini"
    printf '[run]\nduration: 0.1\n' >"$W/colon.ini"
    expect 2 "$W/colon.ini:2: ':' as the separator (write key = value)" $SITL --scenario "$W/colon.ini"
    printf '[run] junk\nduration = 0.1\n' >"$W/after.ini"
    expect 2 "$W/after.ini:1: text after the section's ']'" $SITL --scenario "$W/after.ini"
    printf '[run]\nduration\n' >"$W/novalue.ini"
    expect 2 "$W/novalue.ini:2: syntax error" $SITL --scenario "$W/novalue.ini"
    printf '[run]\nduration =\n' >"$W/empty.ini"
    expect 2 "$W/empty.ini:2: run.duration: bad value ''" $SITL --scenario "$W/empty.ini"
    # accepted: BOM, CRLF, indented comments, a repeated section (merged), a repeated key (last wins)
    printf '\357\273\277[run]\r\nduration = 0.5\r\n   ; note\r\n[ctrl]\r\n[run]\r\nlaw = smc\r\nduration = 0.1 ; inline\r\n' >"$W/ok2.ini"
    expect 0 "" $SITL --scenario "$W/ok2.ini" --print-scenario
    grep -q '^duration = 0.1$' "$W/out.txt" && grep -q '^law = smc$' "$W/out.txt" || fail "BOM/CRLF/merge: wrong values" ;;
  divergence_reason)
    expect 1 "rad/s (limit |rate| <= 50) at t = " \
      $SITL --scenario "$CONF/fault_rotor.ini" --set run.law=smc --set run.switch=sign --quiet ;;
  *)
    echo "unknown case $CASE"; exit 2 ;;
esac
echo "$fails failure(s)"
[ "$fails" -eq 0 ]
