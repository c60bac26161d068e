#!/bin/sh
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
#
# smc_mc output files (docs/SCALING.md section 2, docs/SCALING.md):
#  - rows are streamed, in run order, to OUT.partial while the campaign runs;
#  - SIGINT / SIGTERM: exit 130, the finished rows kept; --resume ends with
#    the bytes of an uninterrupted campaign (any --jobs);
#  - --shard K/N parts merged by --merge give the bytes of one campaign;
#    a missing, duplicate or foreign part is refused;
#  - refusals before any run: unknown option, --set errors (named once), a
#    configuration the core refuses (no "diverged" count, the old --out
#    untouched), unusable outputs (/dev/full, /proc/version: exit 1).
# usage: test_mc_stream.sh SMC_MC CONF_DIR WORK_DIR
set -u
MC=$1
CONF=$2
W=$3
rm -rf "$W"
mkdir -p "$W"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
S="$CONF/mc_paper.ini"
C="--scenario $S --set run.duration=2 --set mc.laws=ntsmc,pid --runs 300 --seed 5"

# shellcheck disable=SC2086
"$MC" $C --jobs 2 --out "$W/ref.csv" >/dev/null || fail "reference campaign"
[ "$(wc -l < "$W/ref.csv")" -eq 601 ] || fail "reference: expected 601 lines"
[ -e "$W/ref.csv.partial" ] && fail "a finished campaign left its .partial"

# Interrupt with SIG after at least 20 rows are in the partial file; the rows
# there must be the reference's first rows while the campaign runs.
interrupt() {
  sig=$1 jobs=$2 out=$3
  rm -f "$out" "$out.partial" "$out.partial.meta"
  # shellcheck disable=SC2086
  "$MC" $C --jobs "$jobs" --out "$out" >/dev/null 2>"$W/int.err" &
  pid=$!
  i=0
  while [ "$i" -lt 400 ]; do
    [ -f "$out.partial" ] && [ "$(wc -l < "$out.partial")" -ge 20 ] && break
    sleep 0.05
    i=$((i + 1))
  done
  cp "$out.partial" "$W/snap.csv" # one read: the writer may be mid-line
  n=$(wc -l < "$W/snap.csv")
  head -n "$n" "$W/snap.csv" > "$W/snap_rows.csv"
  head -n "$n" "$W/ref.csv" | cmp -s - "$W/snap_rows.csv" || fail "$sig: streamed rows are not the reference's first $n"
  kill "-$sig" "$pid"
  wait "$pid"
  rc=$?
  [ "$rc" -eq 130 ] || fail "$sig: exit $rc, want 130"
  [ -e "$out" ] && fail "$sig: $out exists after an interrupted campaign"
  kept=$(wc -l < "$out.partial")
  [ "$kept" -ge "$n" ] && [ "$kept" -lt 601 ] || fail "$sig: $kept lines kept (had $n before the signal)"
  head -n "$kept" "$W/ref.csv" | cmp -s - "$out.partial" || fail "$sig: kept rows differ from the reference"
  grep -q "rows kept in $out.partial" "$W/int.err" || fail "$sig: no message saying what was kept"
}
interrupt INT 1 "$W/int.csv"
# a rerun without --resume must not overwrite the interrupted campaign
# shellcheck disable=SC2086
"$MC" $C --jobs 2 --out "$W/int.csv" >/dev/null 2>"$W/err.txt"
[ $? -eq 2 ] && grep -q "use\?.*--resume\|rerun with --resume" "$W/err.txt" || fail "rerun over a .partial not refused"
# another seed is another campaign: refused
"$MC" --scenario "$S" --set run.duration=2 --set mc.laws=ntsmc,pid --runs 300 --seed 6 --out "$W/int.csv" \
      --resume >/dev/null 2>"$W/err.txt"
[ $? -eq 2 ] && grep -q "belongs to another campaign" "$W/err.txt" || fail "--resume of another seed not refused"
printf 'ntsmc,1' >> "$W/int.csv.partial" # a torn last line (power cut): cut, then redone
# shellcheck disable=SC2086
"$MC" $C --jobs 2 --out "$W/int.csv" --resume >/dev/null || fail "INT: --resume failed"
cmp -s "$W/ref.csv" "$W/int.csv" || fail "INT: resumed campaign differs from the uninterrupted one"
[ -e "$W/int.csv.partial" ] && fail "INT: .partial left after --resume finished"

interrupt TERM 2 "$W/term.csv"
# shellcheck disable=SC2086
"$MC" $C --jobs 1 --out "$W/term.csv" --resume >/dev/null || fail "TERM: --resume failed"
cmp -s "$W/ref.csv" "$W/term.csv" || fail "TERM: resumed campaign differs from the uninterrupted one"

# Shards: 3 parts merged (given out of order) = one campaign; --report refused on a shard.
for k in 1 2 3; do
  # shellcheck disable=SC2086
  "$MC" $C --jobs 2 --shard "$k/3" --out "$W/p$k.csv" >/dev/null || fail "shard $k/3"
  [ -s "$W/p$k.csv.meta" ] || fail "shard $k/3 has no .meta"
done
"$MC" --merge --out "$W/merged.csv" "$W/p3.csv" "$W/p1.csv" "$W/p2.csv" >/dev/null || fail "merge"
cmp -s "$W/ref.csv" "$W/merged.csv" || fail "merged shards differ from one campaign"
# a requeued shard whose part is complete has nothing to do (the part untouched)
cp "$W/p2.csv" "$W/p2.bak"
# shellcheck disable=SC2086
"$MC" $C --shard 2/3 --resume --out "$W/p2.csv" > "$W/out.txt" || fail "--resume of a finished shard"
grep -q "is complete" "$W/out.txt" && cmp -s "$W/p2.csv" "$W/p2.bak" || fail "--resume of a finished shard redid it"
PY=${PYTHON:-/usr/bin/python3}
if "$PY" -c 'import matplotlib, numpy' >/dev/null 2>&1; then # --report on a merged file
  PYTHON=$PY "$MC" --merge --out "$W/merged_r.csv" --report "$W/rep" "$W/p1.csv" "$W/p2.csv" "$W/p3.csv" \
    >/dev/null || fail "merge with --report"
  for law in ntsmc pid; do
    grep -q "^| $law | 300 |" "$W/rep/report.md" || fail "merged report lacks the $law row"
  done
else
  echo "skip: no matplotlib for $PY (--report on a merged file)"
fi
check2() { # want-exit want-message command...
  want_rc=$1 want=$2
  shift 2
  "$@" >"$W/out.txt" 2>"$W/err.txt"
  rc=$?
  [ "$rc" -eq "$want_rc" ] || fail "exit $rc (want $want_rc) for: $*"
  grep -q -- "$want" "$W/err.txt" || { fail "message lacks '$want' for: $*"; cat "$W/err.txt"; }
}
check2 2 "give each once" "$MC" --merge --out "$W/m.csv" "$W/p1.csv" "$W/p2.csv"
check2 2 "missing or given twice" "$MC" --merge --out "$W/m.csv" "$W/p1.csv" "$W/p2.csv" "$W/p2.csv"
# shellcheck disable=SC2086
"$MC" --scenario "$S" --set run.duration=2 --set mc.laws=ntsmc,pid --runs 300 --seed 9 --shard 3/3 \
      --out "$W/q3.csv" >/dev/null
check2 2 "not of the campaign" "$MC" --merge --out "$W/m.csv" "$W/p1.csv" "$W/p2.csv" "$W/q3.csv"
sed -i '5d' "$W/p2.csv" # a lost row
check2 2 "p2.csv:5: not the row of ntsmc run 103: field 2 (run)" "$MC" --merge --out "$W/m.csv" "$W/p1.csv" "$W/p2.csv" "$W/p3.csv"
[ -e "$W/m.csv" ] || [ -e "$W/m.csv.partial" ] && fail "a refused merge left an output"
# shellcheck disable=SC2086
check2 2 "--report needs the whole campaign" "$MC" $C --shard 1/3 --out "$W/p.csv" --report "$W/rep"

# Refusals before any run (issue: unknown options, --set, core refusal).
short="--scenario $S --set run.duration=1 --runs 2"
# shellcheck disable=SC2086
check2 2 "unknown option --bogus" "$MC" $short --out "$W/e.csv" --bogus
# shellcheck disable=SC2086
check2 2 "unknown option --bogus" "$MC" $short --out "$W/e.csv" --bogus 1
# shellcheck disable=SC2086
check2 2 "unknown key ctrl.foo" "$MC" $short --out "$W/e.csv" --set ctrl.foo=1
grep -q -- "--set --set" "$W/err.txt" && fail "--set named twice: $(cat "$W/err.txt")"
echo "earlier result" > "$W/old.csv"
# shellcheck disable=SC2086
check2 2 "configuration refused (no run made)" "$MC" $short --out "$W/old.csv" --set ctrl.beta=23
grep -q "diverged" "$W/out.txt" && fail "a refused configuration was counted as runs"
[ "$(cat "$W/old.csv")" = "earlier result" ] || fail "a refused configuration touched the old --out"
[ -e "$W/old.csv.partial" ] && fail "a refused configuration left a .partial"

check2 2 "cannot read" "$MC" --scenario / --runs 1 --out "$W/e.csv"
# Refusals name the key as written, its axis, value and source, as smc_sitl's do.
# shellcheck disable=SC2086
check2 2 "ctrl.kT = 1e-50 (--set) (0 in single precision): refused by the core: kT and kM must be finite and > 0" "$MC" $short --out "$W/k.csv" --set ctrl.kT=1e-50
# shellcheck disable=SC2086
check2 2 "ctrl.dob_L_theta = 1500 (--set), pitch axis: refused by the core" "$MC" $short --out "$W/k.csv" \
  --set mc.laws=ntsmc_dob --set ctrl.dob_L_theta=1500

# Outputs checked before any run; every write checked.
# shellcheck disable=SC2086
check2 1 "/dev/full: write failed" "$MC" $short --out /dev/full
# shellcheck disable=SC2086
check2 1 "cannot create" "$MC" $short --out /proc/version
# shellcheck disable=SC2086
check2 1 "cannot create" "$MC" $short --out "$W/no/such/dir/x.csv"
# shellcheck disable=SC2086
check2 2 "is a directory" "$MC" $short --out "$W"
# shellcheck disable=SC2086
check2 2 "is the scenario file" "$MC" $short --out "$S"
# shellcheck disable=SC2086
check2 1 "its parent must exist" "$MC" $short --out "$W/r.csv" --report "$W/no/such/deep/dir"
[ -e "$W/no" ] && fail "--report created a directory tree"
[ -e "$W/r.csv" ] && fail "--report refused, but the campaign ran"
# shellcheck disable=SC2086
check2 2 "not a directory" "$MC" $short --out "$W/r.csv" --report "$W/ref.csv"
check2 1 "/dev/full: write failed" "$MC" --merge --out /dev/full "$W/p1.csv" "$W/p3.csv" "$W/p2.csv"
echo "$fails failure(s)"
[ "$fails" -eq 0 ]
