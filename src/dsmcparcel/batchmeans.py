"""Means of correlated time series with honest intervals, and the steady window.

Batch means: the steady window is cut into ``B`` batches of equal duration;
each batch's time average is one sample, and when the batches are longer
than the series' correlation time they are nearly independent, so the mean
of the batch averages has the Student-t interval
``t(0.975, B-1) s_B / sqrt(B)``.  When the batches are not longer than
the correlation time, successive batch averages are correlated and that
interval is too narrow (on AR(1) series with a correlation time of one
batch it covers the mean 77 % of the time, of two batches 61 %).  The
interval is therefore widened by the AR(1) factor sqrt((1 + r)/(1 - r)),
r the lag-1 correlation of the batch averages clipped to [0, 0.9]; that
brings the coverage to 89 % and 82 % there and leaves independent batches
(r about -1/B) at their 95 % (tests/test_batchmeans.py).  Over four
campaign runs repeated after the coupling fixes, the unwidened intervals
were about 1.65 times too narrow for the run-to-run shifts (24
statistics).  ``lag1`` is returned with the mean: above 0.5, the window
holds few independent batches and the interval is still optimistic.

The steady window starts where MSER (White 1997: the truncation that
minimises the squared standard error of the remaining mean, over batches of
five samples, searched in the first half) says the initial transient ends;
``steadiness`` then checks that the window is flat within its noise: the
means of its two halves differ by less than twice their combined standard
error.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import stats

__all__ = ["BatchMean", "Steadiness", "batch_mean", "correlation_factor", "mean_of_batches", "mser_start", "steadiness"]


@dataclass(frozen=True)
class BatchMean:
    mean: float
    half_width: float  # 95 % interval half width (widened for correlated batches)
    n_batches: int
    lag1: float  # correlation of successive batch averages
    independent_half_width: float = math.nan  # the same as if the batches were independent

    @property
    def relative_half_width(self) -> float:
        return self.half_width / abs(self.mean) if self.mean else math.inf

    def as_dict(self) -> dict[str, float | int]:
        return {"value": self.mean, "ci95": self.half_width, "ci95_independent": self.independent_half_width,
                "n_batches": self.n_batches, "lag1": self.lag1}


def _weights(times: np.ndarray) -> np.ndarray:
    """Each sample's share of the time it stands for (half the gaps on either side)."""
    if len(times) == 1:
        return np.ones(1)
    gaps = np.diff(times)
    w = np.empty(len(times))
    w[0], w[-1] = gaps[0] / 2, gaps[-1] / 2
    w[1:-1] = (gaps[:-1] + gaps[1:]) / 2
    return np.where(w > 0, w, 0.0)


NAN_MEAN = BatchMean(math.nan, math.nan, 0, math.nan)


def batch_mean(times: np.ndarray, values: np.ndarray, n_batches: int = 10, *, level: float = 0.95,
               weighted: bool = True, widen: bool = True) -> BatchMean:
    """Time-averaged mean of ``values`` over their time span with its batch-means interval
    (widened for correlated batches unless ``widen`` is False).

    Samples that are not finite are left out; a batch without samples is
    left out too (the interval then has fewer degrees of freedom).
    """
    t = np.asarray(times, dtype=np.float64)
    x = np.asarray(values, dtype=np.float64)
    ok = np.isfinite(t) & np.isfinite(x)
    t, x = t[ok], x[ok]
    if len(t) < 2 or n_batches < 2:
        return NAN_MEAN
    edges = np.linspace(t[0], t[-1], n_batches + 1)
    which = np.clip(np.searchsorted(edges, t, side="right") - 1, 0, n_batches - 1)
    w = _weights(t) if weighted else np.ones(len(t))
    means = []
    for b in range(n_batches):
        sel = which == b
        if sel.any():
            wb = w[sel]
            means.append(float(np.average(x[sel], weights=wb)) if wb.sum() > 0 else float(np.mean(x[sel])))
    return mean_of_batches(means, level=level, widen=widen)


def mean_of_batches(means: Sequence[float] | np.ndarray, *, level: float = 0.95, widen: bool = True) -> BatchMean:
    """The mean of batch averages and its Student-t interval, widened by correlation_factor of their
    lag-1 correlation unless ``widen`` is False; NaN batches left out."""
    means_arr = np.asarray(means, dtype=np.float64)
    means_arr = means_arr[np.isfinite(means_arr)]
    b = len(means_arr)
    if b < 2:
        return BatchMean(float(means_arr.mean()) if b else math.nan, math.nan, b, math.nan)
    spread = float(np.std(means_arr, ddof=1))
    half = float(stats.t.ppf(0.5 + level / 2, b - 1)) * spread / math.sqrt(b)
    lag1 = (float(np.corrcoef(means_arr[:-1], means_arr[1:])[0, 1])
            if b > 2 and np.ptp(means_arr[:-1]) > 0 and np.ptp(means_arr[1:]) > 0 else math.nan)
    return BatchMean(float(means_arr.mean()), half * (correlation_factor(lag1) if widen else 1.0), b, lag1, half)


#: The largest lag-1 correlation of batch averages the interval is widened for
MAX_WIDENED_LAG1 = 0.9


def correlation_factor(lag1: float) -> float:
    """sqrt((1 + r)/(1 - r)): how much wider the interval of the mean of AR(1)-correlated batch
    averages is than that of independent ones, r = lag1 clipped to [0, MAX_WIDENED_LAG1]."""
    r = min(max(lag1, 0.0), MAX_WIDENED_LAG1) if math.isfinite(lag1) else 0.0
    return math.sqrt((1 + r) / (1 - r))


def mser_start(times: np.ndarray, values: np.ndarray, batch: int = 5) -> float:
    """The time the initial transient of ``values`` ends (MSER-``batch``)."""
    t = np.asarray(times, dtype=np.float64)
    x = np.asarray(values, dtype=np.float64)
    ok = np.isfinite(t) & np.isfinite(x)
    t, x = t[ok], x[ok]
    n = len(x) // batch
    if n < 4:
        return float(t[0]) if len(t) else math.nan
    y = x[: n * batch].reshape(n, batch).mean(axis=1)
    best, best_d = math.inf, 0
    for d in range(n // 2 + 1):
        rest = y[d:]
        score = float(np.sum((rest - rest.mean()) ** 2) / len(rest) ** 2)
        if score < best:
            best, best_d = score, d
    return float(t[best_d * batch])


@dataclass(frozen=True)
class Steadiness:
    first_half: BatchMean
    second_half: BatchMean
    z: float  # difference of the halves over its standard error

    @property
    def steady(self) -> bool:
        return math.isfinite(self.z) and abs(self.z) < 2.0

    def as_dict(self) -> dict[str, float | bool]:
        return {"first_half": self.first_half.mean, "second_half": self.second_half.mean, "z": self.z,
                "steady": self.steady}


def steadiness(times: np.ndarray, values: np.ndarray, n_batches: int = 5) -> Steadiness:
    """Compare the two halves of a window: flat within its noise when |z| < 2."""
    t = np.asarray(times, dtype=np.float64)
    x = np.asarray(values, dtype=np.float64)
    if len(t) < 4:
        return Steadiness(NAN_MEAN, NAN_MEAN, math.nan)
    middle = 0.5 * (t[0] + t[-1])
    # Unwidened: a drift within a half correlates its batches, and widening would hide the drift
    first = batch_mean(t[t <= middle], x[t <= middle], n_batches, widen=False)
    second = batch_mean(t[t > middle], x[t > middle], n_batches, widen=False)
    q = float(stats.t.ppf(0.975, max(min(first.n_batches, second.n_batches) - 1, 1)))
    se = math.hypot(first.half_width, second.half_width) / q
    z = (second.mean - first.mean) / se if se > 0 else math.nan
    return Steadiness(first, second, z)
