# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""The simulator's facts as the simulator states them: `smc_sitl --describe`
(or `smc_mc --describe`, the same document plus its runs columns;
docs/spec/SITL_INTERFACE.md section 8). The one source, for every tool, of
the law list and enum numbers, the scenario keys' defaults and ranges, the
plant defaults, the log columns and the Monte Carlo spreads: a tool reads
them here instead of keeping its own copy.

Which executable: the one given (a tool's --smc-mc or --sitl), else the
environment's SMC_SITL, else smc_sitl next to this file (the build's copy of
the tools beside the executables, build/sw/sitl), else build/sw/sitl/smc_sitl
of this checkout. The runs CSV's columns are smc_mc's: the one given, else
$SMC_MC, else smc_mc in the directory of the smc_sitl above.
"""

import functools
import json
import os
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DEFAULT_EXE = (os.path.join(HERE, "smc_sitl") if os.path.exists(os.path.join(HERE, "smc_sitl"))
               else os.path.join(ROOT, "build", "sw", "sitl", "smc_sitl"))


class FactsError(RuntimeError):
    """The executable is missing or its document is not the one expected."""


def executable(exe=None):
    """The executable to ask: exe, else $SMC_SITL, else the build tree's."""
    return exe or os.environ.get("SMC_SITL") or DEFAULT_EXE


def mc_executable(exe=None):
    """smc_mc: exe, else $SMC_MC, else smc_mc beside executable()."""
    return exe or os.environ.get("SMC_MC") or os.path.join(os.path.dirname(executable()), "smc_mc")


@functools.lru_cache(maxsize=None)
def _describe(exe):
    if not os.path.exists(exe):
        raise FactsError("%s --describe: no such executable: build first (make build) or set SMC_SITL" % exe)
    try:
        p = subprocess.run([exe, "--describe"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=60)
    except (OSError, subprocess.SubprocessError) as e:
        raise FactsError("%s --describe: %s" % (exe, e)) from None
    if p.returncode != 0:
        raise FactsError("%s --describe: exit %d: %s" % (exe, p.returncode, p.stderr.strip()[:200]))
    try:
        d = json.loads(p.stdout)
    except ValueError as e:
        raise FactsError("%s --describe: not JSON (%s)" % (exe, e)) from None
    for member in ("version", "laws", "keys", "columns", "mc_spreads", "plant_defaults", "period_s"):
        if member not in d:
            raise FactsError("%s --describe: no %r member" % (exe, member))
    return d


def describe(exe=None):
    """The whole document (a dict; do not modify it)."""
    return _describe(executable(exe))


def number(x):
    """A value of the document: "inf" / "-inf" (the JSON spellings of infinities)
    as floats, any other value (a number, a word, None) as it is."""
    if x in ("inf", "-inf"):
        return float(x)
    return x


def laws(exe=None):
    """Every law of the registry, in its order: dicts with name, id, family
    ("sliding_mode" | "baseline"), core_law (the airframe's enum number, or
    None), base, observer, incremental, slope."""
    return describe(exe)["laws"]


def law_names(exe=None):
    return tuple(law["name"] for law in laws(exe))


def key(name, exe=None):
    """The entry of scenario key "section.name" (KeyError if there is none)."""
    for k in describe(exe)["keys"]:
        if k["key"] == name:
            return k
    raise KeyError("%s: not a scenario key of %s" % (name, executable(exe)))


def key_default(name, exe=None):
    """A key's default as a number or word (None: it defaults to another key's value)."""
    return number(key(name, exe)["default"])


def plant_defaults(exe=None):
    """{"m": 0.42, ...}: the [plant] keys at their defaults (floats; inf for none)."""
    return {k: number(x) for k, x in describe(exe)["plant_defaults"].items()}


def mc_spreads(exe=None):
    """The [mc] keys: dicts with key, name, default, min, max, unit, doc."""
    return describe(exe)["mc_spreads"]


def runs_columns(mc_exe=None):
    """smc_mc's runs CSV columns in order (fault columns included, crc32 last):
    dicts with name, unit and role ("key", "drawn", "outcome", "metric",
    "fault", "check")."""
    exe = mc_executable(mc_exe)
    d = _describe(exe)
    if "runs_columns" not in d:
        raise FactsError("%s --describe: no 'runs_columns' member (not smc_mc?)" % exe)
    for c in d["runs_columns"]:
        if c.get("role") not in ("key", "drawn", "outcome", "metric", "fault", "check"):
            raise FactsError("%s --describe: runs column %r has no known role" % (exe, c.get("name")))
    return d["runs_columns"]


def runs_columns_of(role, mc_exe=None):
    """The names of the runs columns with that role, in order."""
    return [c["name"] for c in runs_columns(mc_exe) if c["role"] == role]


def log_columns(exe=None):
    """The per-tick log's columns in order: dicts with name and unit."""
    return describe(exe)["columns"]


def period(exe=None):
    """The control period, s."""
    return describe(exe)["period_s"]
