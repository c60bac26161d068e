# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Paired bootstrap statistics for controller comparisons (docs/TUNING.md
section 5): two controllers flown on the SAME Monte Carlo draws (run i of
each law has the same plant, wind and seed, docs/spec/SITL_INTERFACE.md
6.1) are compared by resampling the draw indices jointly, so the spread of
the draws themselves cancels out of the difference.

Values are per-draw arrays; NaN marks a lost draw (no metric): a statistic
is taken over the completed draws of each resample (as the tables do) and
lost draws are compared as counts. Percentile intervals (Efron), B
resamples from a seeded generator: the same inputs give the same interval.
numpy only."""

import numpy as np

B_DEFAULT = 2000


def _stat_rows(x, stat):
    """stat over each row of the 2-D array x, ignoring NaN (lost draws)."""
    if stat == "median":
        return np.nanmedian(x, axis=1)
    if stat == "p95":
        return np.nanquantile(x, 0.95, axis=1)
    if stat == "lost":
        return np.isnan(x).sum(axis=1).astype(float)
    if stat == "mean":
        return np.nanmean(x, axis=1)
    raise ValueError("statistic %r: one of median, p95, lost, mean" % stat)


def statistic(x, stat):
    """The statistic of one sample (NaN = lost draw)."""
    x = np.asarray(x, dtype=float)
    if stat != "lost" and np.all(np.isnan(x)):
        return float("nan")
    return float(_stat_rows(x[None, :], stat)[0])


def _indices(n, b, seed):
    return np.random.default_rng(seed).integers(0, n, size=(b, n))


def _quiet(f):
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN resamples give NaN, counted below
        return f()


def _interval(v, level):
    v = v[np.isfinite(v)]
    if v.size == 0:
        return float("nan"), float("nan")
    lo, hi = np.quantile(v, [(1.0 - level) / 2.0, 1.0 - (1.0 - level) / 2.0])
    return float(lo), float(hi)


def bootstrap(x, stat, b=B_DEFAULT, seed=1, level=0.95):
    """(estimate, low, high) of stat over x by the percentile bootstrap."""
    x = np.asarray(x, dtype=float)
    if x.ndim != 1 or x.size == 0:
        raise ValueError("bootstrap: a non-empty 1-D sample")
    idx = _indices(x.size, b, seed)
    v = _quiet(lambda: _stat_rows(x[idx], stat))
    lo, hi = _interval(v, level)
    return statistic(x, stat), lo, hi


def paired(a, b_, stat, b=B_DEFAULT, seed=1, level=0.95, ratio=False):
    """Paired comparison of stat between controllers a and b_ on the same
    draws: (estimate, low, high) of stat(a) - stat(b_) (or stat(a) / stat(b_)
    with ratio=True), resampling the draw index jointly."""
    a, b_ = np.asarray(a, dtype=float), np.asarray(b_, dtype=float)
    if a.shape != b_.shape or a.ndim != 1 or a.size == 0:
        raise ValueError("paired: two non-empty samples of the same draws (%s vs %s)" % (a.shape, b_.shape))
    idx = _indices(a.size, b, seed)

    def diff():
        sa, sb = _stat_rows(a[idx], stat), _stat_rows(b_[idx], stat)
        return sa / sb if ratio else sa - sb
    v = _quiet(diff)
    ea, eb = statistic(a, stat), statistic(b_, stat)
    est = (ea / eb if eb else float("nan")) if ratio else ea - eb
    lo, hi = _interval(v, level)
    return est, lo, hi


def verdict(est, lo, hi, lower_is_better=True, ref=0.0):
    """Which side the interval supports: 'a' (a better), 'b', or 'no claim'
    (the interval contains ref, or is undefined)."""
    if not (np.isfinite(lo) and np.isfinite(hi)):
        return "no claim"
    if hi < ref:
        return "a" if lower_is_better else "b"
    if lo > ref:
        return "b" if lower_is_better else "a"
    return "no claim"
