#!/bin/sh
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
#
# smc_mc keeps and merges only rows it would write itself (docs/SCALING.md
# section 2, the bad-input table): one check per row of that table.
#  - --resume: a kept row with an edited seed, drawn parameter, status,
#    metric (malformed, or well-formed but not the written one), an extra or
#    missing field, a NUL byte or CRLF is refused naming file:line and field,
#    and the partial file is left as it was;
#  - --merge: the same for a part's row; the output may not be an input;
#    a refused merge prints nothing on stdout and leaves no output;
#  - every finished file has its .meta: a --shard 1/1 merges, a finished
#    campaign resumed has nothing to do;
#  - a second smc_mc on the same --out is refused while the first runs;
#  - every catchable signal stops the campaign resumably (exit 130, named);
#  - a reader closing the pipe of --out /dev/stdout: exit 1, a one-line message.
# usage: test_mc_integrity.sh SMC_MC CONF_DIR WORK_DIR
set -u
MC=$1
CONF=$2
W=$3
rm -rf "$W"
mkdir -p "$W"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
S="$CONF/mc_paper.ini"
C="--scenario $S --set run.duration=1 --set mc.laws=smc,pid --runs 20 --seed 3"
check() { # want-exit want-message command...
  want_rc=$1 want=$2
  shift 2
  "$@" >"$W/out.txt" 2>"$W/err.txt"
  rc=$?
  [ "$rc" -eq "$want_rc" ] || fail "exit $rc (want $want_rc) for: $*"
  grep -q -- "$want" "$W/err.txt" || { fail "message lacks '$want' for: $*"; cat "$W/err.txt"; }
}

# shellcheck disable=SC2086
"$MC" $C --jobs 2 --out "$W/ref.csv" >/dev/null || fail "reference campaign"
[ "$(head -n 1 "$W/ref.csv" | tr ',' '\n' | tail -n 1)" = crc32 ] || fail "the last column is not crc32"
[ -s "$W/ref.csv.meta" ] || fail "a finished campaign has no .meta"
# shellcheck disable=SC2086
"$MC" $C --resume --out "$W/ref.csv" >"$W/out.txt" || fail "--resume of a finished campaign"
grep -q "is complete" "$W/out.txt" || fail "--resume of a finished campaign reran it"

# A partial file of this campaign: the reference's first 15 lines and its .meta.
partial() { # sed-expression
  head -n 15 "$W/ref.csv" | sed "$1" > "$W/r.csv.partial"
  cp "$W/ref.csv.meta" "$W/r.csv.partial.meta"
  cp "$W/r.csv.partial" "$W/before.partial"
}
resume_refused() { # sed-expression message what
  partial "$1"
  # shellcheck disable=SC2086
  check 2 "$2" "$MC" $C --resume --out "$W/r.csv"
  cmp -s "$W/r.csv.partial" "$W/before.partial" || fail "$3: a refused --resume changed the partial file"
  [ -e "$W/r.csv" ] && fail "$3: a refused --resume wrote the output"
  rm -f "$W/r.csv" "$W/r.csv.partial" "$W/r.csv.partial.meta"
}
# field 3 = seed, 4 = Jxx, 14 = status, 16 = t_end, 17 = rms_phi_deg
resume_refused '5s/^\(smc,3,\)[0-9]*/\1123/' "r.csv.partial:5: not the row of smc run 3: field 3 (seed)" "seed"
resume_refused '6s/^\(smc,4,[0-9]*,\)[^,]*/\10.5/' "r.csv.partial:6: not the row of smc run 4: field 4 (Jxx)" "Jxx"
resume_refused '7s/,ok,0,/,diverged,0,/' "r.csv.partial:7: .*field 15 (diverged)" "status"
resume_refused '7s/,ok,0,/,bogus,0,/' "r.csv.partial:7: .*field 14 (status)" "status word"
resume_refused '8s/,ok,0,\([^,]*\),[^,]*,/,ok,0,\1,abc,/' "r.csv.partial:8: .*field 17 (rms_phi_deg): 'abc'" "metric"
resume_refused '8s/,ok,0,\([^,]*\),[^,]*,/,ok,0,\1,nan,/' "field 17 (rms_phi_deg): 'nan'" "nan metric"
resume_refused '8s/,ok,0,\([^,]*\),[0-9.]*,/,ok,0,\1,1,/' "r.csv.partial:8: .*field 33 (crc32)" "edited metric"
resume_refused '9s/$/,1/' "r.csv.partial:9: .*34 fields, the header has 33" "extra field"
resume_refused '9s/,[^,]*$//' "r.csv.partial:9: .*32 fields, the header has 33" "missing field"
resume_refused '9s/$/\r/' "r.csv.partial:9: .*field 33 (crc32)" "CRLF"
resume_refused '10s/^smc,8,/smc,9,/' "r.csv.partial:10: not the row of smc run 8: field 2 (run)" "run index"
resume_refused '1s/,crc32$//' "not a runs file (header differs)" "old header"
partial '5s/^smc,3,/smc,3\x00,/'
# shellcheck disable=SC2086
check 2 "r.csv.partial:5: .*NUL byte" "$MC" $C --resume --out "$W/r.csv"
rm -f "$W/r.csv.partial" "$W/r.csv.partial.meta"
# the intact partial file resumes to the reference's bytes
partial 's/x/x/'
# shellcheck disable=SC2086
"$MC" $C --resume --out "$W/r.csv" >/dev/null || fail "--resume of an intact partial file"
cmp -s "$W/r.csv" "$W/ref.csv" || fail "resumed file differs from the uninterrupted one"

# Shards: 1/1 has its .meta and merges; an edited part row is refused, naming it.
# shellcheck disable=SC2086
"$MC" $C --shard 1/1 --out "$W/s1.csv" >/dev/null || fail "--shard 1/1"
[ -s "$W/s1.csv.meta" ] || fail "--shard 1/1 wrote no .meta"
"$MC" --merge --out "$W/m1.csv" "$W/s1.csv" >/dev/null || fail "merge of a --shard 1/1 part"
cmp -s "$W/m1.csv" "$W/ref.csv" || fail "merged 1/1 differs"
for k in 1 2; do
  # shellcheck disable=SC2086
  "$MC" $C --shard "$k/2" --out "$W/p$k.csv" >/dev/null || fail "shard $k/2"
done
"$MC" --merge --out "$W/m2.csv" "$W/p1.csv" "$W/p2.csv" >/dev/null || fail "merge of 2 shards"
cmp -s "$W/m2.csv" "$W/ref.csv" || fail "merged shards differ"
cp "$W/p1.csv" "$W/p1.bak"
check 2 "is one of the inputs" "$MC" --merge --out "$W/p1.csv" "$W/p1.csv" "$W/p2.csv"
cmp -s "$W/p1.csv" "$W/p1.bak" || fail "--merge overwrote its input"
[ -s "$W/out.txt" ] && fail "a refused merge printed on stdout: $(cat "$W/out.txt")"
sed '4s/^\(smc,2,[0-9]*,\)[^,]*/\10.5/' "$W/p1.bak" > "$W/p1.csv"
check 2 "p1.csv:4: not the row of smc run 2: field 4 (Jxx): '0.5' where smc run 2 has" "$MC" --merge --out "$W/m3.csv" "$W/p1.csv" "$W/p2.csv"
[ -s "$W/out.txt" ] && fail "a refused merge printed per-law results: $(cat "$W/out.txt")"
[ -e "$W/m3.csv" ] || [ -e "$W/m3.csv.partial" ] && fail "a refused merge left an output"
sed '5s/,ok,0,\([^,]*\),[0-9.]*,/,ok,0,\1,1,/' "$W/p1.bak" > "$W/p1.csv" # a well-formed metric edit
check 2 "p1.csv:5: not the row of smc run 3: field 33 (crc32)" "$MC" --merge --out "$W/m3.csv" "$W/p1.csv" "$W/p2.csv"
sed '4s/,ok,0,/,okay,0,/' "$W/p1.bak" > "$W/p1.csv"
check 2 "p1.csv:4: .*field 14 (status)" "$MC" --merge --out "$W/m3.csv" "$W/p1.csv" "$W/p2.csv"
# a foreign row (another seed's, its checksum intact): its drawn columns are recomputed
# shellcheck disable=SC2086
"$MC" --scenario "$S" --set run.duration=1 --set mc.laws=smc,pid --runs 20 --seed 4 --shard 1/2 \
      --out "$W/f1.csv" >/dev/null || fail "foreign shard"
{ head -n 3 "$W/p1.bak"; sed -n 4p "$W/f1.csv"; tail -n +5 "$W/p1.bak"; } > "$W/p1.csv"
check 2 "p1.csv:4: not the row of smc run 2: field 3 (seed)" "$MC" --merge --out "$W/m3.csv" "$W/p1.csv" "$W/p2.csv"
cp "$W/p1.bak" "$W/p1.csv"
# the scenario gone: the merge still joins the parts, checking the drawn columns for form, and says so
mkdir -p "$W/moved"
cp "$S" "$W/moved/s.ini"
# shellcheck disable=SC2086
for k in 1 2; do
  "$MC" --scenario "$W/moved/s.ini" --set run.duration=1 --set mc.laws=smc,pid --runs 20 --seed 3 --shard "$k/2" \
        --out "$W/mv$k.csv" >/dev/null || fail "shard $k/2 of the moved scenario"
done
rm -r "$W/moved"
"$MC" --merge --out "$W/mv.csv" "$W/mv1.csv" "$W/mv2.csv" >/dev/null 2>"$W/err.txt" || fail "merge without its scenario"
grep -q "note: the scenario $W/moved/s.ini is not there" "$W/err.txt" || fail "merge without its scenario: no note"
cmp -s "$W/mv.csv" "$W/ref.csv" || fail "merge without its scenario: differs"

# A long campaign: a second smc_mc on its --out is refused while it runs;
# then each signal stops it resumably.
L="--scenario $S --set run.duration=2 --set mc.laws=ntsmc,pid --runs 300 --seed 5 --jobs 1"
start_long() { # out
  rm -f "$1" "$1.partial" "$1.partial.meta"
  # shellcheck disable=SC2086
  "$MC" $L --out "$1" >/dev/null 2>"$W/long.err" &
  pid=$!
  i=0
  while [ "$i" -lt 400 ]; do
    [ -f "$1.partial" ] && [ "$(wc -l < "$1.partial")" -ge 5 ] && break
    sleep 0.05
    i=$((i + 1))
  done
}
start_long "$W/l.csv"
# shellcheck disable=SC2086
check 2 "is being written by another smc_mc" "$MC" $L --resume --out "$W/l.csv"
kill -TERM "$pid"
wait "$pid"
for sig in HUP QUIT USR1 USR2 ALRM; do
  start_long "$W/s.csv"
  kill "-$sig" "$pid"
  wait "$pid"
  rc=$?
  [ "$rc" -eq 130 ] || fail "SIG$sig: exit $rc, want 130"
  grep -q "interrupted by SIG$sig: .* rows kept in $W/s.csv.partial" "$W/long.err" || fail "SIG$sig: message: $(cat "$W/long.err")"
  [ -s "$W/s.csv.partial" ] && [ -s "$W/s.csv.partial.meta" ] || fail "SIG$sig: no resumable partial file"
  [ -e "$W/s.csv" ] && fail "SIG$sig: the output exists after an interrupted campaign"
done

# An option given twice is refused (--set repeats).
# shellcheck disable=SC2086
check 2 "--out given twice (each option but --set is given once)" "$MC" $C --out "$W/a.csv" --out "$W/b.csv"
# shellcheck disable=SC2086
check 2 "--seed given twice" "$MC" $C --seed 4 --out "$W/a.csv"
check 2 "--merge given twice" "$MC" --merge --merge --out "$W/a.csv" "$W/p1.csv" "$W/p2.csv"
[ -e "$W/a.csv" ] || [ -e "$W/b.csv" ] && fail "a refused command line wrote an output"

# An output that is a link to a file: that file is replaced, the link stays
# (as smc_sitl does); a link to nothing is refused.
echo "earlier" > "$W/target.csv"
ln -s target.csv "$W/link.csv"
# shellcheck disable=SC2086
"$MC" $C --out "$W/link.csv" >/dev/null || fail "--out a link"
[ -L "$W/link.csv" ] || fail "--out a link: the link was replaced by a file"
cmp -s "$W/target.csv" "$W/ref.csv" || fail "--out a link: the file it points to is not the campaign"
ln -s nowhere.csv "$W/dangling.csv"
# shellcheck disable=SC2086
check 2 "--out $W/dangling.csv: a symbolic link to nothing" "$MC" $C --out "$W/dangling.csv"
[ -e "$W/nowhere.csv" ] || [ -e "$W/dangling.csv.partial" ] && fail "a dangling --out link was written"
"$MC" --merge --out "$W/link.csv" "$W/p1.csv" "$W/p2.csv" >/dev/null || fail "--merge --out a link"
[ -L "$W/link.csv" ] && cmp -s "$W/target.csv" "$W/ref.csv" || fail "--merge --out a link: link or target wrong"

# A reader that closes the pipe early.
# shellcheck disable=SC2086
( "$MC" $C --out /dev/stdout 2>"$W/pipe.err"; echo $? > "$W/pipe.rc" ) | head -n 1 > /dev/null
[ "$(cat "$W/pipe.rc")" -eq 1 ] || fail "closed pipe: exit $(cat "$W/pipe.rc"), want 1"
grep -q "smc_mc: --out /dev/stdout: write failed: Broken pipe" "$W/pipe.err" || fail "closed pipe: $(cat "$W/pipe.err")"
[ "$(wc -l < "$W/pipe.err")" -eq 1 ] || fail "closed pipe: more than one line on stderr"
# stdout closed early: the campaign still completes (SIGPIPE ignored, the result is in place)
# shellcheck disable=SC2086
( "$MC" $C --out "$W/so.csv" 2>"$W/so.err"; echo $? > "$W/so.rc" ) | head -c 1 > /dev/null
[ "$(cat "$W/so.rc")" -eq 0 ] || fail "stdout closed: exit $(cat "$W/so.rc"): $(cat "$W/so.err")"
cmp -s "$W/so.csv" "$W/ref.csv" || fail "stdout closed: the campaign file is not complete"
[ -e "$W/so.csv.partial" ] && fail "stdout closed: a partial file left"
echo "$fails failure(s)"
[ "$fails" -eq 0 ]
