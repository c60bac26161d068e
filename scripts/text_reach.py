#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Code bytes that entry points can run: the .text of every function of the
analysed objects their static call graph reaches.

Usage: text_reach.py NM DIR ENTRY...
NM is the target's nm (sizes of the functions, nm -S); DIR holds the objects
(*.o) and the *.ci call-graph files of gcc -fcallgraph-info (one per object).
Prints one line: the reached functions' bytes, how many, and the bytes of the
objects' functions that no entry reaches (API twins the tests call, set-up
code outside the given entries). Used by scripts/perf_report.sh: the flight
tick's instruction-cache footprint is the reached part, not the whole objects.
"""
import glob
import os
import re
import subprocess
import sys

EDGE = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')


def sizes(nm, objs):
    out = {}
    for o in objs:
        text = subprocess.run([nm, "-S", "-t", "d", o], check=True, capture_output=True, text=True).stdout
        for line in text.splitlines():
            f = line.split()
            if len(f) == 4 and f[2] in ("t", "T"):
                out[f[3]] = out.get(f[3], 0) + int(f[1])
    return out


def edges(d):
    e = {}
    for path in glob.glob(os.path.join(d, "*.ci")):
        with open(path) as f:
            for line in f:
                m = EDGE.match(line)
                if m:
                    # gcc titles local functions "path/file.c:name", nm names them "name"
                    src, dst = (x.split(":")[-1] for x in m.groups())
                    e.setdefault(src, set()).add(dst)
    return e


def main():
    if len(sys.argv) < 4:
        sys.exit("usage: text_reach.py NM DIR ENTRY...")
    nm, d, entries = sys.argv[1], sys.argv[2], sys.argv[3:]
    objs = sorted(glob.glob(os.path.join(d, "*.o")))
    if not objs:
        sys.exit("text_reach: no objects in %s" % d)
    size, e = sizes(nm, objs), edges(d)
    seen, todo = set(), [x for x in entries if x in size]
    if len(todo) != len(entries):
        sys.exit("text_reach: entry not defined in %s: %s" % (d, " ".join(x for x in entries if x not in size)))
    while todo:
        f = todo.pop()
        if f in seen:
            continue
        seen.add(f)
        todo.extend(t for t in e.get(f, ()) if t in size)
    reached = sum(size[f] for f in seen)
    print("text_reach entries=%s reached_bytes=%d functions=%d unreached_bytes=%d"
          % ("+".join(entries), reached, len(seen), sum(size.values()) - reached))


if __name__ == "__main__":
    main()
