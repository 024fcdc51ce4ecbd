"""Cluster size against the particle relaxation distance: d_cl = C l_R^k (Tanaka et al., Fig. 6).

l_R = v_t tau_R with tau_R = v_t / g (their Eq. 18-19), so l_R = v_t^2 / g;
they find k near 0.5. The terminal velocity v_t is the Morsi & Alexander
(1972) one of ``dsmcparcel.physics``, as their particle model uses.

The fit is a straight line in log-log space, ln d = ln C + k ln l_R, by
scipy.optimize.curve_fit. Its quoted 1-sigma error on k is the half width of
the 68.27 % confidence interval: with the scatter estimated from the residuals
that is the standard error times Student's t for n - 2 degrees of freedom (the
plain standard error would cover the true k less often than claimed when there
are only a few points); with known per-point uncertainties (absolute sigma) it
is the standard error itself.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import optimize, stats

from .physics import STANDARD_GRAVITY, relaxation_distance, relaxation_time, terminal_velocity

__all__ = [
    "STANDARD_GRAVITY",
    "PowerLawFit",
    "fit_power_law",
    "fit_power_law_to_runs",
    "relaxation_distance",
    "relaxation_time",
    "terminal_velocity",
]

ONE_SIGMA = stats.norm.cdf(1.0) - stats.norm.cdf(-1.0)  # 0.6827


@dataclass(frozen=True)
class PowerLawFit:
    """y = prefactor * x**exponent with its uncertainty."""

    prefactor: float
    exponent: float
    exponent_stderr: float
    exponent_error: float  # 1-sigma: half width of the 68.27 % interval
    exponent_ci95: tuple[float, float]
    log_prefactor_stderr: float
    covariance: np.ndarray  # of (ln C, k)
    n_points: int
    dof: int
    reduced_chi2: float
    method: str

    def __call__(self, x: np.ndarray | float) -> np.ndarray:
        return self.prefactor * np.asarray(x, dtype=np.float64) ** self.exponent

    def band(self, x: np.ndarray, level: float = ONE_SIGMA) -> tuple[np.ndarray, np.ndarray]:
        """Confidence band of the fitted line (not of single points) at ``x``."""
        lx = np.log(np.asarray(x, dtype=np.float64))
        jac = np.stack([np.ones_like(lx), lx], axis=-1)
        spread = np.sqrt(np.einsum("...i,ij,...j->...", jac, self.covariance, jac))
        factor = self._quantile(level)
        centre = np.log(self.prefactor) + self.exponent * lx
        return np.exp(centre - factor * spread), np.exp(centre + factor * spread)

    def _quantile(self, level: float) -> float:
        tail = 0.5 + level / 2.0
        if self.method.endswith("absolute sigma"):
            return float(stats.norm.ppf(tail))
        return float(stats.t.ppf(tail, self.dof))

    def summary(self) -> dict[str, float | int | str]:
        return {
            "prefactor": self.prefactor,
            "exponent": self.exponent,
            "exponent_error_1sigma": self.exponent_error,
            "exponent_stderr": self.exponent_stderr,
            "exponent_ci95_low": self.exponent_ci95[0],
            "exponent_ci95_high": self.exponent_ci95[1],
            "n_points": self.n_points,
            "dof": self.dof,
            "reduced_chi2": self.reduced_chi2,
            "method": self.method,
        }


def fit_power_law(
    x: Sequence[float] | np.ndarray,
    y: Sequence[float] | np.ndarray,
    sigma_log: Sequence[float] | np.ndarray | None = None,
    *,
    absolute_sigma: bool = True,
) -> PowerLawFit:
    """Fit y = C x^k in log-log space.

    ``sigma_log`` are 1-sigma uncertainties of ln y (relative errors of y).
    Without them, or with ``absolute_sigma=False``, the scatter is estimated
    from the residuals (needs at least 3 points) and intervals use Student's t.
    """
    x = np.asarray(x, dtype=np.float64)
    y = np.asarray(y, dtype=np.float64)
    if x.shape != y.shape or x.ndim != 1:
        raise ValueError("x and y must be one-dimensional and of equal length")
    if not (np.all(np.isfinite(x) & (x > 0)) and np.all(np.isfinite(y) & (y > 0))):
        raise ValueError("x and y must be positive and finite")
    lx, ly = np.log(x), np.log(y)
    n = len(lx)
    known_sigma = sigma_log is not None and absolute_sigma
    if n < (2 if known_sigma else 3) or np.ptp(lx) == 0:
        raise ValueError(f"a power-law fit with {'known' if known_sigma else 'estimated'} scatter "
                         f"needs {'2' if known_sigma else '3'} or more distinct x values, got {n}")
    sigma = None if sigma_log is None else np.asarray(sigma_log, dtype=np.float64)
    if sigma is not None and (sigma.shape != lx.shape or np.any(~(sigma > 0))):
        raise ValueError("sigma_log must be positive, one per point")

    # Start from the unweighted least-squares line; the model is linear, so curve_fit's
    # answer is exact and its covariance is the usual (J^T W J)^-1 (times s^2 if estimated).
    start = np.polyfit(lx, ly, 1)[::-1]
    params, covariance = optimize.curve_fit(
        lambda t, log_c, k: log_c + k * t, lx, ly, p0=start, sigma=sigma, absolute_sigma=known_sigma
    )
    log_c, k = (float(v) for v in params)
    weights = np.ones(n) if sigma is None else 1.0 / sigma**2
    residuals = ly - (log_c + k * lx)
    dof = n - 2
    reduced_chi2 = float(np.sum(weights * residuals**2) / dof) if dof > 0 else math.nan
    stderr = float(math.sqrt(covariance[1, 1]))
    if known_sigma:
        method = "weighted least squares in log-log, absolute sigma"
        quantile68, quantile95 = 1.0, float(stats.norm.ppf(0.975))
    else:
        method = "least squares in log-log, scatter from residuals" + (", weighted" if sigma is not None else "")
        quantile68 = float(stats.t.ppf(0.5 + ONE_SIGMA / 2.0, dof))
        quantile95 = float(stats.t.ppf(0.975, dof))
    return PowerLawFit(
        prefactor=math.exp(log_c),
        exponent=k,
        exponent_stderr=stderr,
        exponent_error=quantile68 * stderr,
        exponent_ci95=(k - quantile95 * stderr, k + quantile95 * stderr),
        log_prefactor_stderr=float(math.sqrt(covariance[0, 0])),
        covariance=np.asarray(covariance, dtype=np.float64),
        n_points=n,
        dof=dof,
        reduced_chi2=reduced_chi2,
        method=method,
    )


def fit_power_law_to_runs(
    relaxation_distances: Sequence[float], sizes_per_run: Sequence[Sequence[float] | np.ndarray]
) -> PowerLawFit | None:
    """Fit d_cl = C l_R^k to runs, each a set of cluster sizes at one l_R.

    Clusters of one run are not independent (the same strand is seen at many
    written times), so each run enters as one point: the geometric mean of its
    sizes, weighted by the standard error of its mean log size. With three or
    more runs the scatter between runs sets the error (the weights only share
    it out); with two, only the within-run errors are known. None when there
    is not enough to fit.
    """
    points = [
        (float(l), np.log(np.asarray(s, dtype=np.float64)))
        for l, s in zip(relaxation_distances, sizes_per_run, strict=True)
        if len(s) > 0 and l > 0
    ]
    if len({l for l, _ in points}) < 2:
        return None
    x = np.array([l for l, _ in points])
    y = np.exp([ls.mean() for _, ls in points])
    sem = np.array([ls.std(ddof=1) / math.sqrt(len(ls)) if len(ls) > 1 else math.nan for _, ls in points])
    usable_sigma = bool(np.all(sem > 0))
    if len(points) >= 3:
        return fit_power_law(x, y, sem if usable_sigma else None, absolute_sigma=False)
    if usable_sigma:
        return fit_power_law(x, y, sem, absolute_sigma=True)
    return None
