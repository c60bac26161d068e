#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Count the guest instructions a program executed under qemu-arm.

Usage: qemu_icount.py LOG
LOG is written by `qemu-arm -d in_asm,exec,nochain -D LOG prog ...`: in_asm
lists each translated block's instructions once, exec logs every block
execution (nochain: every one, not only the first of a chain). Prints
"total vfp vfp_arith": all instructions, those of the VFP/NEON unit
(mnemonics v*), and the floating-point arithmetic among them
(vadd/vsub/vmul/vnmul/vmla/vmls/vdiv/vsqrt/vabs/vneg/vcvt/vcmp, any type).
Used by scripts/perf_report.sh: the difference of two runs with N1 and N2
steps, divided by N2 - N1, is the per-step count (start-up cancels).

qemu_icount.py LOG --inside ADDR prints "total vfp vfp_arith" of the
instructions executed inside the function at ADDR (its entry, hex, from
nm) and everything it calls, as callgrind --toggle-collect counts on the
host: from each execution of its entry block up to the first block at the
return address (the instruction after the call, read from the calling
block). Not reentrant functions only (the step functions are not).
"""
import re
import sys

ARITH = re.compile(r'^v(n?mla|n?mls|n?mul|add|sub|div|sqrt|abs|neg|cvt|cmpe?|fm[as])')
INSN = re.compile(r'^0x([0-9a-f]+):\s+([0-9a-f]{8}|[0-9a-f]{4}(?: [0-9a-f]{4})?)\s+(\S+)')


def count(path, inside=None):
    blocks = {}
    cur = None
    last = {}  # block start -> (address, size) of its last instruction
    total = vfp = arith = 0
    prev = None
    ret = None  # return address while inside the function, else None
    with open(path, errors='replace') as f:
        for line in f:
            m = INSN.match(line)
            if m:
                addr = int(m.group(1), 16)
                if cur is None:
                    start = addr
                    cur = blocks[addr] = [0, 0, 0]
                last[start] = (addr, len(m.group(2).replace(' ', '')) // 2)
                mnem = m.group(3)
                cur[0] += 1
                if mnem.startswith('v'):
                    cur[1] += 1
                    if ARITH.match(mnem):
                        cur[2] += 1
                continue
            cur = None
            if line.startswith('Trace'):
                pc = int(line.split('[', 1)[1].split('/')[1], 16)
                b = blocks.get(pc)
                if inside is not None:
                    if ret is None and pc == inside and prev in last:
                        a, sz = last[prev]
                        ret = a + sz
                    elif ret is not None and pc == ret:
                        ret = None
                    prev = pc
                    if ret is None:
                        continue
                if b is not None:
                    total += b[0]
                    vfp += b[1]
                    arith += b[2]
    return total, vfp, arith


if __name__ == '__main__':
    if len(sys.argv) == 4 and sys.argv[2] == '--inside':
        print(*count(sys.argv[1], int(sys.argv[3], 16) & ~1))
    elif len(sys.argv) == 2:
        print(*count(sys.argv[1]))
    else:
        sys.exit('usage: qemu_icount.py LOG [--inside HEXADDR]')
