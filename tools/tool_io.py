# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Input checks and safe outputs shared by plot_sitl.py and mc_report.py.

Every refusal is one line on stderr, "PROG: what: why", never a traceback:
exit 2 for bad input (missing, empty, non-CSV or truncated file, an output
path that names a file or has no parent), 1 when writing an output fails.
Outputs are written to a temporary file beside the target and renamed into
place only once complete, so a failed run never leaves a half-written plot
or report over an earlier one.
"""

import argparse
import csv
import math
import os
import sys
import tempfile


PLOT_PYTHON = "/usr/bin/python3"  # Debian's, with python3-numpy and python3-matplotlib (scripts/install_deps.sh)


def require_plotting(prog, main_script):
    """numpy and matplotlib (Agg backend), or, run as a script by a Python that
    lacks them (a pyenv or venv python3 first on PATH), the same command again
    under $PYTHON or /usr/bin/python3 when that one has them; otherwise one
    line saying what to install, exit 2 (docs/SITL.md section 8)."""
    if main_script:
        _early_signals(prog)
    try:
        import numpy  # noqa: F401
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot  # noqa: F401
        return
    except ImportError as e:
        err = e
    if main_script and not os.environ.get("SMC_TOOLS_REEXEC"):
        for cand in [os.environ.get("PYTHON", ""), PLOT_PYTHON]:
            if cand and os.access(cand, os.X_OK):
                os.environ["SMC_TOOLS_REEXEC"] = "1"  # once: no loop between two Pythons without numpy
                os.execv(cand, [cand, os.path.abspath(sys.argv[0])] + sys.argv[1:])
    print("%s: needs numpy and matplotlib, which %s lacks (%s): install them (Debian: apt-get install "
          "python3-numpy python3-matplotlib; elsewhere: pip install numpy matplotlib), or run it with a "
          "Python that has them (PYTHON=/usr/bin/python3 or /usr/bin/python3 %s)" % (
              prog, sys.executable, err, sys.argv[0]), file=sys.stderr)
    sys.exit(2)


class InputError(Exception):
    """Bad input: exit 2."""


class OutputError(Exception):
    """An output could not be written: exit 1."""


class ArgParser(argparse.ArgumentParser):
    """argparse whose usage errors are one line (InputError), not usage + error."""

    def error(self, message):
        raise InputError("%s (try --help)" % message)


class Interrupted(Exception):
    """A signal that ends the process arrived (raised from its handler)."""

    def __init__(self, signo):
        Exception.__init__(self, signo)
        self.signo = signo


STOP_SIGNALS = ("SIGTERM", "SIGHUP", "SIGQUIT", "SIGUSR1", "SIGUSR2", "SIGALRM", "SIGXCPU", "SIGXFSZ")


def _on_signal(signo, frame):
    raise Interrupted(signo)


def _early_signals(prog):
    """Until run_main: a signal while the libraries load (nothing written yet) is one line, exit 128 + signo."""
    import signal

    def handler(signo, frame):
        try:
            os.write(2, ("%s: interrupted by %s (no output replaced)\n" % (prog, signal.Signals(signo).name)).encode())
        finally:
            os._exit(128 + signo)

    for name in ("SIGINT",) + STOP_SIGNALS:
        if hasattr(signal, name):
            signal.signal(getattr(signal, name), handler)


class _QuietWhenClosed:
    """stdout that drops what a reader which closed the pipe will not read
    (the work goes on: the outputs are files, stdout only says what was written)."""

    def __init__(self, stream):
        self._s, self._closed = stream, False

    def write(self, text):
        if not self._closed:
            try:
                return self._s.write(text)
            except BrokenPipeError:
                self._closed = True
        return len(text)

    def flush(self):
        if not self._closed:
            try:
                self._s.flush()
            except BrokenPipeError:
                self._closed = True

    def __getattr__(self, name):
        return getattr(self._s, name)


def run_main(prog, main, argv):
    """Run main(argv) and turn every failure into one line and an exit code.

    SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1/2, SIGALRM, SIGXCPU, SIGXFSZ
    unwind like an exception, so that write_atomic removes its temporary
    file and no earlier output is replaced: one line, exit 128 + signo. A
    reader that closes stdout early loses only the rest of stdout: the work
    goes on and the exit status is what it would have been."""
    import signal
    signal.signal(signal.SIGINT, signal.default_int_handler)  # KeyboardInterrupt, below
    for name in STOP_SIGNALS:
        if hasattr(signal, name):
            signal.signal(getattr(signal, name), _on_signal)
    sys.stdout = _QuietWhenClosed(sys.stdout)
    try:
        rc = main(argv)
        sys.stdout.flush()  # here, not at exit
        if sys.stdout._closed:
            sys.stdout._s = open(os.devnull, "w")  # no second error when Python flushes at exit
        return rc
    except Interrupted as e:
        print("%s: interrupted by %s (no output replaced)" % (prog, signal.Signals(e.signo).name), file=sys.stderr)
        return 128 + e.signo
    except InputError as e:
        print("%s: %s" % (prog, e), file=sys.stderr)
        return 2
    except OutputError as e:
        print("%s: %s" % (prog, e), file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("%s: interrupted (no output replaced)" % prog, file=sys.stderr)
        return 130
    except Exception as e:  # noqa: BLE001 - the promise is: never a traceback
        print("%s: internal error: %s: %s" % (prog, type(e).__name__, str(e).splitlines()[0] if str(e) else ""),
              file=sys.stderr)
        return 1


def read_text(path, what):
    """The whole text of an input file; InputError naming it on any problem."""
    if os.path.isdir(path):
        raise InputError("%s %s: is a directory" % (what, path))
    try:
        with open(path, "r", encoding="ascii", newline="") as f:
            text = f.read()
    except FileNotFoundError:
        raise InputError("%s %s: no such file" % (what, path)) from None
    except UnicodeDecodeError as e:
        raise InputError("%s %s: not a CSV text file (byte %d is not ASCII)" % (what, path, e.start)) from None
    except OSError as e:
        raise InputError("%s %s: cannot read: %s" % (what, path, e.strerror or e)) from None
    if not text.strip():
        raise InputError("%s %s: empty file" % (what, path))
    return text


def read_csv_rows(path, what, required):
    """Header and rows (lists of strings) of a CSV with the required columns."""
    text = read_text(path, what)
    rows = list(csv.reader(text.splitlines()))
    header = rows[0]
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError("%s %s: not the expected CSV: header lacks column%s %s (first line: '%.60s')" % (
            what, path, "s" if len(missing) > 1 else "", ", ".join(missing[:4]), text.splitlines()[0]))
    body = rows[1:]
    if not body:
        raise InputError("%s %s: header only, no rows" % (what, path))
    for n, r in enumerate(body, start=2):
        if len(r) != len(header):
            raise InputError("%s %s:%d: %d fields, the header has %d (truncated or not this CSV)" % (
                what, path, n, len(r), len(header)))
    return header, body


def numeric_columns(path, what, header, body):
    """Columns as lists of floats; InputError at the first non-number (file:line)."""
    cols = [[] for _ in header]
    for n, r in enumerate(body, start=2):
        for i, v in enumerate(r):
            try:
                cols[i].append(float(v))
            except ValueError:
                raise InputError("%s %s:%d: column %s: '%.20s' is not a number" % (
                    what, path, n, header[i], v)) from None
    return {name: cols[i] for i, name in enumerate(header)}


def prepare_outdir(path, opt):
    """Create the output directory (its parent must exist); InputError otherwise."""
    if os.path.isdir(path):
        return
    if os.path.exists(path):
        raise InputError("%s %s: exists and is not a directory" % (opt, path))
    parent = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(parent):
        raise InputError("%s %s: parent directory %s does not exist (not created: a typo would "
                         "otherwise build a whole tree)" % (opt, path, parent))
    try:
        os.mkdir(path)
    except OSError as e:
        raise InputError("%s %s: cannot create: %s" % (opt, path, e.strerror or e)) from None


def write_atomic(path, write):
    """Call write(tmp_path), then rename tmp_path over path; OutputError on failure."""
    d = os.path.dirname(os.path.abspath(path))
    try:
        fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", dir=d)
    except OSError as e:
        raise OutputError("%s: cannot create a temporary file beside it: %s" % (path, e.strerror or e)) from None
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except OSError as e:
        raise OutputError("%s: write error: %s (earlier file left untouched)" % (path, e.strerror or e)) from None
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def write_text_atomic(path, text):
    """write_atomic of a whole text."""
    def w(p):
        with open(p, "w") as f:
            f.write(text)
    write_atomic(path, w)


def finite(values):
    return [x for x in values if math.isfinite(x)]


# A log field as smc_sitl writes it: digits, sign, point, exponent, and the
# words nan / inf. One regex over the whole line keeps the per-row check in C.
_LOG_CHARS = None


def _log_line_ok(line):
    global _LOG_CHARS
    if _LOG_CHARS is None:
        import re
        _LOG_CHARS = re.compile(r"[0-9eE+\-.,naif]*")
    return _LOG_CHARS.fullmatch(line) is not None


def _count_lines(path, what):
    n = 0
    try:
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                n += block.count(b"\n")
    except OSError as e:
        raise InputError("%s %s: cannot read: %s" % (what, path, e.strerror or e)) from None
    return n


def _log_fields(path, what, n, line, width, header):
    """The floats of one data line; InputError naming file:line:column otherwise."""
    if not line.endswith("\n"):
        raise InputError("%s %s:%d: last line cut (no newline): truncated log" % (what, path, n))
    text = line[:-2] if line.endswith("\r\n") else line[:-1]
    fields = text.split(",")
    if len(fields) != width:
        raise InputError("%s %s:%d: %d fields, the header has %d (truncated or not this CSV)" % (
            what, path, n, len(fields), width))
    if _log_line_ok(text):
        try:
            return [float(v) for v in fields]
        except ValueError:
            pass
    for i, v in enumerate(fields):  # name the first bad field
        try:
            if not _log_line_ok(v) or not v:
                raise ValueError(v)
            float(v)
        except ValueError:
            raise InputError("%s %s:%d: column %d (%s): '%.20s' is not a number" % (
                what, path, n, i + 1, header[i], v)) from None
    raise InputError("%s %s:%d: not a line of numbers" % (what, path, n))


def stream_log(path, what, required, max_points):
    """A numeric CSV log read line by line in bounded memory (plot_sitl.py).

    Every line is checked (field count, each field a number; a bad one is an
    InputError naming file:line and column); at most max_points rows are kept
    (every k-th, and always the last), so an hour-long log costs no more
    memory than a short one. Returns (header, rows kept as lists of floats,
    total data rows, {column: count of NaN/inf over every row})."""
    if os.path.isdir(path):
        raise InputError("%s %s: is a directory" % (what, path))
    if not os.path.exists(path):
        raise InputError("%s %s: no such file" % (what, path))
    total = max(_count_lines(path, what) - 1, 1)
    stride = max(1, -(-total // (max(int(max_points), 2) - 1)))  # rows kept + the last <= max_points
    kept, nonfinite, last, nrows = [], {}, None, 0
    try:
        with open(path, "r", encoding="ascii", newline="") as f:
            first = f.readline()
            if not first.strip():
                raise InputError("%s %s: empty file" % (what, path))
            header = first.rstrip("\r\n").split(",")
            missing = [c for c in required if c not in header]
            if missing:
                raise InputError("%s %s: not the expected CSV: header lacks column%s %s (first line: '%.60s')" % (
                    what, path, "s" if len(missing) > 1 else "", ", ".join(missing[:4]), first.rstrip("\r\n")))
            for n, line in enumerate(f, start=2):
                vals = _log_fields(path, what, n, line, len(header), header)
                if "n" in line:  # nan or inf somewhere
                    for i, v in enumerate(vals):
                        if not math.isfinite(v):
                            nonfinite[header[i]] = nonfinite.get(header[i], 0) + 1
                if nrows % stride == 0:
                    kept.append(vals)
                    last = None
                else:
                    last = vals
                nrows += 1
    except UnicodeDecodeError as e:
        raise InputError("%s %s: not a CSV text file (byte %d is not ASCII)" % (what, path, e.start)) from None
    except OSError as e:
        raise InputError("%s %s: cannot read: %s" % (what, path, e.strerror or e)) from None
    if last is not None:
        kept.append(last)
    if nrows == 0:
        raise InputError("%s %s: header only, no rows" % (what, path))
    return header, kept, nrows, nonfinite
