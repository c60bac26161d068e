#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""A table in the docs is what its script prints: run the command, require its
output to appear in the document as one contiguous block, line for line.

usage: test_doc_table.py DOC -- COMMAND [ARG ...]
Exit 0 when it does, 1 (with the first line that differs) when it does not.
"""
import subprocess
import sys


def main(argv):
    if len(argv) < 3 or argv[1] != "--":
        print("usage: test_doc_table.py DOC -- COMMAND [ARG ...]", file=sys.stderr)
        return 2
    doc, cmd = argv[0], argv[2:]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, universal_newlines=True)
    if p.returncode != 0:
        print("FAIL: %s exited %d" % (" ".join(cmd), p.returncode))
        return 1
    want = p.stdout.rstrip("\n").split("\n")
    with open(doc) as f:
        have = f.read().split("\n")
    for i in range(len(have) - len(want) + 1):
        if have[i:i + len(want)] == want:
            print("ok: %d lines of %s at %s:%d" % (len(want), cmd[-1], doc, i + 1))
            return 0
    first = want[0]
    at = [i for i, line in enumerate(have) if line == first]
    if not at:
        print("FAIL: %s: no line %r (the table's first line)" % (doc, first))
        return 1
    i = at[0]
    for j, line in enumerate(want):
        got = have[i + j] if i + j < len(have) else "<end of file>"
        if got != line:
            print("FAIL: %s:%d is %r, the script prints %r" % (doc, i + j + 1, got, line))
            return 1
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
