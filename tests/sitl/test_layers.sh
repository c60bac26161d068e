#!/bin/sh
# The SITL libraries depend one way (sw/sitl/CMakeLists.txt, docs/SITL.md
# "Source layout"): no library uses a symbol defined by a library above it.
# usage: test_layers.sh NAME=ARCHIVE ...   (from the bottom layer up)
set -eu
[ $# -ge 2 ] || { echo "test_layers.sh: expected NAME=ARCHIVE pairs, bottom first" >&2; exit 2; }
NM=${NM:-nm}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
i=0
for arg in "$@"; do
  name=${arg%%=*}
  lib=${arg#*=}
  [ -f "$lib" ] || { echo "test_layers.sh: $name: no archive $lib" >&2; exit 2; }
  "$NM" -g --defined-only "$lib" | awk 'NF == 3 { print $3 }' | sort -u > "$tmp/def.$i"
  "$NM" -g --undefined-only "$lib" | awk '{ print $NF }' | sort -u > "$tmp/und.$i"
  [ -s "$tmp/def.$i" ] || { echo "test_layers.sh: $name defines nothing" >&2; exit 1; }
  echo "$name" > "$tmp/name.$i"
  i=$((i + 1))
done
n=$i
bad=0
i=0
while [ $i -lt $n ]; do
  j=$((i + 1))
  while [ $j -lt $n ]; do
    up=$(comm -12 "$tmp/und.$i" "$tmp/def.$j")
    if [ -n "$up" ]; then
      echo "test_layers.sh: $(cat "$tmp/name.$i") uses $(cat "$tmp/name.$j") above it:" $up
      bad=1
    fi
    j=$((j + 1))
  done
  i=$((i + 1))
done
[ $bad -eq 0 ] && echo "test_layers.sh: $n libraries, every dependency downward"
exit $bad
