"""Correlation lengths of the solid-fraction fluctuations: a cluster size without a threshold.

d_cl (dsmcparcel.clusters) needs a solid-fraction threshold and a smallest
cluster in cells; the correlation length needs neither.  For a field
alpha_p(z, y) on the doubly periodic (nz, ny) grid, with fluctuation
a' = alpha_p - <alpha_p>, the normalised two-point autocorrelation across
the flow (y) and along it (z, the flow direction) is

    R_y(r) = <a'(z, y) a'(z, y + r)> / <a'^2>,    R_z(r) = <a'(z, y) a'(z + r, y)> / <a'^2>,

the averages over every cell of the box.  On a periodic box the FFT gives
these circular averages exactly (Wiener-Khinchin: the inverse transform of
|FFT a'|^2 along one axis), with no window and no zero padding.

The correlation length is the **integral scale**: R integrated from r = 0
to its first zero crossing,

    L = integral_0^{r_0} R(r) dr,    R(r_0) = 0,

by the trapezoidal rule on the lags 0, h, 2h, ... and a straight line
between the two lags that bracket the crossing.  For R = exp(-r/l) it is
l; for R = exp(-r^2/(2 l^2)) it is l sqrt(pi/2); for a single wave of
wavelength lambda (R = cos(2 pi r/lambda)) it is lambda/(2 pi).  On the
lags the trapezoidal rule reads exp(-r/l) long by (h/2l) coth(h/2l): 2 % at
l = 2 cells, 0.5 % at 4.  A field with no zero crossing before half the box
(r = W/2 or L/2, beyond which the periodic R repeats itself mirrored) has a
length the box cannot measure: NaN.  Uncorrelated cell noise gives about
h/2, the grid's floor.  The integration stops at the first zero because
past it R is mostly the sampling noise of the box's few correlation areas,
which a full integral would add up.  Subtracting the box mean lowers R by
about 2 pi l_y l_z / (W L) (for either covariance above), so the length
reads low by about r_0 times that when the box holds few correlation areas.

Why not the wavelength of the spectrum's peak: a covariance like the two
above has a spectrum that falls monotonically from k = 0, so its peak is the
box's longest wave, and where the spectrum does peak its resolution is the
box's, W/m for the m-th wave, too coarse to follow a cluster size of a few
cells.

In 3D the (nz, ny, nx) field is taken as its y-z slices (one per x cell,
the plane of the 2D runs, as dsmcparcel.clusters3d does): each slice's
fluctuation about its own mean, and the autocovariance averaged over the
slices before it is normalised.

Over a run the length is that of the autocorrelation averaged over all
the snapshots given, each snapshot counting once.  Its 95 % interval comes
from batches of equal duration (as dsmcparcel.batchmeans cuts them): each
batch's averaged autocorrelation gives one length, and the interval is that
of the mean of the batch lengths (dsmcparcel.batchmeans.mean_of_batches,
widened for correlated batches).  The length comes from the average over
the whole span rather than from the mean of the batch lengths because a
noisy R, stopped at its first zero, is stopped after a positive excursion
of the noise: on planted fields like those of tests/test_correlation.py
(64 correlation lengths across the box, ten seeds) the mean of batches of
one or two snapshots reads 1-4 % long, the length of the average of 16
snapshots is within 2 %.  A snapshot with no fluctuation (a uniform field)
has no autocorrelation and is left out.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import fft

from .batchmeans import BatchMean, mean_of_batches

__all__ = [
    "Autocorrelation",
    "CorrelationLengthStatistics",
    "CorrelationLengths",
    "autocorrelation",
    "correlation_length_series",
    "correlation_lengths",
    "integral_scale",
]


@dataclass(frozen=True)
class Autocorrelation:
    """The normalised autocorrelation of one field across (y) and along (z) the flow,
    at the lags 0, 1, ..., n // 2 cells (R = 1 at lag 0)."""

    across: np.ndarray  # R_y at lags 0 .. ny // 2
    along: np.ndarray  # R_z at lags 0 .. nz // 2


@dataclass(frozen=True)
class CorrelationLengths:
    """Integral scales (m) of one field; NaN where R has no zero before half the box."""

    across: float  # along y
    along: float  # along z, the flow direction


def _autocovariance(fluctuation: np.ndarray, axis: int) -> np.ndarray:
    """The circular autocovariance along ``axis`` averaged over the other axes, lags 0 .. n // 2."""
    n = fluctuation.shape[axis]
    spectrum = fft.rfft(fluctuation, axis=axis)
    lagged = fft.irfft(np.abs(spectrum) ** 2, n=n, axis=axis) / n
    others = tuple(k for k in range(fluctuation.ndim) if k != axis)
    return np.take(lagged.mean(axis=others), np.arange(n // 2 + 1))


def autocorrelation(field: np.ndarray) -> Autocorrelation | None:
    """R_y and R_z of an (nz, ny) field, or of the y-z slices of an (nz, ny, nx) field
    (each slice about its own mean, the autocovariance averaged over the slices);
    None when the field has no fluctuation."""
    values = np.asarray(field, dtype=np.float64)
    if values.ndim not in (2, 3):
        raise ValueError(f"autocorrelation: expected an (nz, ny) or (nz, ny, nx) field, not shape {values.shape}")
    fluctuation = values - values.mean(axis=(0, 1), keepdims=True)
    along, across = _autocovariance(fluctuation, 0), _autocovariance(fluctuation, 1)
    variance = float(across[0])
    # round-off of a uniform field leaves a variance of order eps^2 <alpha_p>^2
    scale = float(np.mean(np.abs(values))) or 1.0
    if not variance > (1e-12 * scale) ** 2:
        return None
    return Autocorrelation(across=across / variance, along=along / variance)


def integral_scale(correlation: np.ndarray, spacing: float) -> float:
    """The integral of R from lag 0 to its first zero crossing (trapezoidal, the crossing
    interpolated linearly), R sampled at lags 0, spacing, 2 spacing, ...; NaN without a crossing."""
    r = np.asarray(correlation, dtype=np.float64)
    below = np.flatnonzero(r <= 0.0)
    if below.size == 0 or below[0] == 0:
        return math.nan
    m = int(below[0])
    fraction = r[m - 1] / (r[m - 1] - r[m])  # of the step from lag m - 1 to the zero
    return spacing * (float(np.trapezoid(r[:m])) + 0.5 * r[m - 1] * fraction)


def correlation_lengths(field: np.ndarray, dy: float, dz: float) -> CorrelationLengths:
    """The integral scales (m) across (y, cells dy) and along (z, cells dz) the flow of one
    (nz, ny) or (nz, ny, nx) solid-fraction field; NaN for a uniform field."""
    found = autocorrelation(field)
    if found is None:
        return CorrelationLengths(math.nan, math.nan)
    return CorrelationLengths(integral_scale(found.across, dy), integral_scale(found.along, dz))


@dataclass(frozen=True)
class CorrelationLengthStatistics:
    """The integral scales over a run (m): ``mean`` that of the autocorrelation averaged over
    all the snapshots, ``half_width`` the 95 % interval of the batch lengths' mean.

    A length is NaN when the averaged autocorrelation has no zero before half
    the box (the structures are longer than the box can measure); its interval
    is NaN when a batch's has none.
    """

    across: BatchMean
    along: BatchMean
    n_snapshots: int  # with fluctuations, of those given
    unresolved_across: int = 0  # batches without a zero crossing
    unresolved_along: int = 0

    def as_dict(self) -> dict[str, object]:
        return {
            "definition": "integral scale of the solid-fraction autocorrelation to its first zero crossing",
            "across": {**self.across.as_dict(), "unresolved_batches": self.unresolved_across},
            "along": {**self.along.as_dict(), "unresolved_batches": self.unresolved_along},
            "n_snapshots": self.n_snapshots,
        }


def _length_with_interval(whole: np.ndarray, batches: list[np.ndarray], spacing: float) -> tuple[BatchMean, int]:
    value = integral_scale(whole, spacing)
    lengths = [integral_scale(r, spacing) for r in batches]
    unresolved = sum(1 for x in lengths if not math.isfinite(x))
    spread = mean_of_batches(lengths) if not unresolved else BatchMean(math.nan, math.nan, len(lengths), math.nan)
    return BatchMean(value, spread.half_width, len(lengths), spread.lag1, spread.independent_half_width), unresolved


def correlation_length_series(
    times: Sequence[float] | np.ndarray, fields: Sequence[np.ndarray | Autocorrelation | None], dy: float,
    dz: float, n_batches: int = 10,
) -> CorrelationLengthStatistics:  # fmt: skip
    """The integral scales across and along the flow over the snapshots ``fields`` at ``times``
    (solid-fraction fields, or their :func:`autocorrelation` already taken, None for a uniform
    one): the length of the autocorrelation averaged over all of them, and the 95 % interval
    from ``n_batches`` batches of equal duration (fewer when there are fewer snapshots)."""
    t = np.asarray(times, dtype=np.float64)
    if len(t) != len(fields):
        raise ValueError(f"correlation_length_series: {len(t)} times for {len(fields)} fields")
    found = [f if isinstance(f, Autocorrelation) or f is None else autocorrelation(f) for f in fields]
    kept = [(float(t[i]), f) for i, f in enumerate(found) if f is not None and math.isfinite(t[i])]
    if not kept:
        nan = BatchMean(math.nan, math.nan, 0, math.nan)
        return CorrelationLengthStatistics(nan, nan, 0)
    t_kept = np.array([time for time, _ in kept])
    count = max(1, min(n_batches, len(kept)))
    edges = np.linspace(t_kept.min(), t_kept.max(), count + 1)
    which = np.clip(np.searchsorted(edges, t_kept, side="right") - 1, 0, count - 1)
    across = np.array([f.across for _, f in kept])
    along = np.array([f.along for _, f in kept])
    batches = [np.flatnonzero(which == b) for b in range(count) if np.any(which == b)]
    mean_across, unresolved_across = _length_with_interval(across.mean(axis=0), [across[b].mean(axis=0)
                                                                                for b in batches], dy)
    mean_along, unresolved_along = _length_with_interval(along.mean(axis=0), [along[b].mean(axis=0)
                                                                             for b in batches], dz)
    return CorrelationLengthStatistics(mean_across, mean_along, len(kept), unresolved_across, unresolved_along)
