#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""tools_tuning_quickstart: every command of docs/TUNING.md section 1 runs.

    test_tuning_quickstart.py REPO BUILD_DIR WORK_DIR

Reads the indented command lines of section 1 (those starting with
build/, /usr/bin/python3 or cat), and runs them in order with bash in
WORK_DIR, where build, conf and tools link to the build tree and the
sources, so they run as written from the top of a tree. The tuner's command
runs at a budget of 8 evaluations of one training and one stress run (its
full budget is section 3's, minutes): the same command, its inputs and
output checked. `make` targets are not run (Paparazzi builds); they must
exist in the Makefile. Each command must exit 0 and the files they write
must be there.
"""
import os
import re
import subprocess
import sys

REPO, BUILD, WORK = sys.argv[1:4]
FAILS = []
PREFIXES = ("build/", "/usr/bin/python3 ", "cat ")
TUNE_BUDGET = " --evals 8 --train-runs 1 --stress-runs 1 --start-tries 1"


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        FAILS.append(what)


def section1(text):
    m = re.search(r"^## 1\..*?(?=^## 2\.)", text, re.M | re.S)
    return m.group(0) if m else ""


def commands(sec):
    out = []
    for line in sec.splitlines():
        if line.startswith("    ") and line.strip().startswith(PREFIXES):
            out.append(line.strip())
    return out


def main():
    doc = open(os.path.join(REPO, "docs", "TUNING.md")).read()
    sec = section1(doc)
    check(bool(sec), "docs/TUNING.md has a section 1")
    cmds = commands(sec)
    check(len(cmds) >= 6, "section 1 has its commands (%d)" % len(cmds))
    os.makedirs(WORK, exist_ok=True)
    for name, target in (("build", BUILD), ("conf", os.path.join(REPO, "conf")), ("tools", os.path.join(REPO, "tools"))):
        link = os.path.join(WORK, name)
        if os.path.lexists(link):
            os.remove(link)
        os.symlink(os.path.abspath(target), link)
    for c in cmds:
        run = c + TUNE_BUDGET if "tools/smc_tune.py" in c else c
        p = subprocess.run(["bash", "-c", "set -o pipefail; " + run], cwd=WORK, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, universal_newlines=True)
        check(p.returncode == 0, "%s (exit %d%s)" % (c, p.returncode, ": " + p.stderr.strip()[-300:] if p.returncode else ""))
        for out in re.findall(r"(?:--out|--summary|>)\s+(\S+)", c):
            check(os.path.isfile(os.path.join(WORK, out)) and os.path.getsize(os.path.join(WORK, out)) > 0,
                  "  wrote %s" % out)
    makefile = open(os.path.join(REPO, "Makefile")).read()
    for t in sorted(set(re.findall(r"`make ([a-z-]+)`", sec))):
        check(re.search(r"^%s:" % re.escape(t), makefile, re.M) is not None, "make %s is a Makefile target" % t)
    print("%d failure(s)" % len(FAILS))
    return 1 if FAILS else 0


if __name__ == "__main__":
    sys.exit(main())
