#!/bin/sh
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
#
# A disk that fills up mid-write (a 64 KiB tmpfs; needs root, else skipped
# with 77): smc_mc exits 1 naming ENOSPC and keeps a resumable partial file,
# whose --resume elsewhere gives the bytes of an uninterrupted campaign;
# smc_sitl exits 1 and leaves no temporary file and the earlier log as it was.
# usage: test_full_disk.sh SMC_MC SMC_SITL CONF_DIR WORK_DIR
set -u
MC=$1
SITL=$2
CONF=$3
W=$4
rm -rf "$W"
mkdir -p "$W/full" "$W/roomy"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
mount -t tmpfs -o size=64k tmpfs "$W/full" 2>/dev/null || { echo "skip: cannot mount a small tmpfs (not root?)"; exit 77; }
trap 'umount "$W/full" 2>/dev/null' EXIT
C="--scenario $CONF/mc_paper.ini --set run.duration=0.5 --set mc.laws=smc,pid --runs 400 --seed 2"
# shellcheck disable=SC2086
"$MC" $C --out "$W/full/r.csv" >"$W/out.txt" 2>"$W/err.txt"
rc=$?
[ "$rc" -eq 1 ] || fail "smc_mc on a full disk: exit $rc, want 1"
grep -q "^smc_mc: --out $W/full/r.csv.partial: write failed: No space left on device$" "$W/err.txt" || fail "message: $(cat "$W/err.txt")"
[ "$(wc -l < "$W/err.txt")" -eq 1 ] || fail "not one line on stderr"
[ -s "$W/out.txt" ] && fail "a failed campaign printed results"
[ -e "$W/full/r.csv" ] && fail "a failed campaign wrote its output"
[ -s "$W/full/r.csv.partial" ] && [ -s "$W/full/r.csv.partial.meta" ] || fail "no resumable partial file"
cp "$W/full/r.csv.partial" "$W/full/r.csv.partial.meta" "$W/roomy/"
# shellcheck disable=SC2086
"$MC" $C --out "$W/roomy/r.csv" --resume >/dev/null || fail "--resume after the full disk"
# shellcheck disable=SC2086
"$MC" $C --out "$W/roomy/ref.csv" >/dev/null || fail "reference"
cmp -s "$W/roomy/r.csv" "$W/roomy/ref.csv" || fail "resumed after ENOSPC: differs from an uninterrupted campaign"
rm -f "$W/full/"*
# smc_sitl: an earlier log kept, no temporary file left
printf '[run]\nduration = 0.01\n' > "$W/short.ini"
"$SITL" --scenario "$W/short.ini" --out "$W/full/log.csv" || fail "small log"
cp "$W/full/log.csv" "$W/log.bak"
"$SITL" --scenario "$W/short.ini" --set run.duration=5 --out "$W/full/log.csv" 2>"$W/err.txt"
rc=$?
[ "$rc" -eq 1 ] || fail "smc_sitl on a full disk: exit $rc, want 1"
grep -q "No space left on device" "$W/err.txt" || fail "smc_sitl message: $(cat "$W/err.txt")"
cmp -s "$W/full/log.csv" "$W/log.bak" || fail "smc_sitl: the earlier log was changed"
[ "$(ls -A "$W/full" | wc -l)" -eq 1 ] || fail "smc_sitl left a temporary file: $(ls -A "$W/full")"
echo "$fails failure(s)"
[ "$fails" -eq 0 ]
