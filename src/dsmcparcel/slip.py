"""Inter-phase slip velocity against time and against a clustering degree.

Ma et al. 2009 (the 389-particle DNS, "Direct numerical simulation of particle
clustering in gas-solid flow with a macro-scale particle method") follow the average slip velocity while a suspension
clusters and relate it to a clustering degree; the copy of the paper at hand
stops before its definitions, so the ones used here are stated in full:

* mean particle vertical velocity: the solids-volume-weighted mean over the
  box, sum(alphap Up_z) / sum(alphap) (one particle density, so this is the
  mass-weighted mean, the momentum of the solids over their mass);
* mean gas vertical velocity: the gas-volume-weighted (interstitial) mean,
  sum(alphac U_z) / sum(alphac);
* slip velocity: mean particle minus mean gas vertical
  velocity. In a riser the particles lag the gas, so it is negative, and its
  magnitude is about the terminal velocity in a uniform dilute suspension and
  grows as clusters form;
* clustering degree: the fraction of all the solids that sit in clusters
  (``clusters`` module: connected regions above the threshold), 0 for a
  uniform suspension and towards 1 when all solids gather in dense strands.
  The normalised solid-fraction variance (1 for a random suspension) is kept
  alongside as a threshold-free measure.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import stats

from .clusters import SnapshotClusters

__all__ = [
    "SlipPoint",
    "SlipSeries",
    "mean_gas_velocity_z",
    "mean_particle_velocity_z",
    "slip_point",
    "slip_series",
]


def mean_particle_velocity_z(alphap: np.ndarray, up: np.ndarray) -> float:
    """sum(alphap Up_z) / sum(alphap), skipping cells without particles (NaN Up)."""
    alphap = np.asarray(alphap, dtype=np.float64)
    vz = np.asarray(up, dtype=np.float64)[..., 2]
    ok = np.isfinite(vz) & (alphap > 0)
    return float(np.sum(alphap[ok] * vz[ok]) / np.sum(alphap[ok])) if ok.any() else math.nan


def mean_gas_velocity_z(alphac: np.ndarray, u: np.ndarray) -> float:
    """sum(alphac U_z) / sum(alphac): the interstitial gas velocity averaged over the gas."""
    alphac = np.asarray(alphac, dtype=np.float64)
    uz = np.asarray(u, dtype=np.float64)[..., 2]
    return float(np.sum(alphac * uz) / np.sum(alphac))


@dataclass(frozen=True)
class SlipPoint:
    time: float
    particle_velocity_z: float
    gas_velocity_z: float
    clustering_degree: float
    normalised_variance: float

    @property
    def slip_velocity(self) -> float:
        """Mean particle minus mean gas vertical velocity (negative when particles lag)."""
        return self.particle_velocity_z - self.gas_velocity_z


def slip_point(
    time: float,
    alphap: np.ndarray,
    alphac: np.ndarray,
    u: np.ndarray,
    up: np.ndarray,
    clusters: SnapshotClusters | None = None,
) -> SlipPoint:
    return SlipPoint(
        time=time,
        particle_velocity_z=mean_particle_velocity_z(alphap, up),
        gas_velocity_z=mean_gas_velocity_z(alphac, u),
        clustering_degree=clusters.clustering_degree if clusters else math.nan,
        normalised_variance=clusters.normalised_variance if clusters else math.nan,
    )


@dataclass(frozen=True)
class SlipSeries:
    """Slip velocity and clustering degree over the written times of one run."""

    points: tuple[SlipPoint, ...]

    @property
    def times(self) -> np.ndarray:
        return np.array([p.time for p in self.points])

    @property
    def slip_velocity(self) -> np.ndarray:
        return np.array([p.slip_velocity for p in self.points])

    @property
    def particle_velocity_z(self) -> np.ndarray:
        return np.array([p.particle_velocity_z for p in self.points])

    @property
    def gas_velocity_z(self) -> np.ndarray:
        return np.array([p.gas_velocity_z for p in self.points])

    @property
    def clustering_degree(self) -> np.ndarray:
        return np.array([p.clustering_degree for p in self.points])

    @property
    def normalised_variance(self) -> np.ndarray:
        return np.array([p.normalised_variance for p in self.points])

    def correlation(self) -> dict[str, float]:
        """Linear regression of slip velocity on clustering degree (Pearson r, slope)."""
        x, y = self.clustering_degree, self.slip_velocity
        ok = np.isfinite(x) & np.isfinite(y)
        if ok.sum() < 3 or np.ptp(x[ok]) == 0 or np.ptp(y[ok]) == 0:
            return {"pearson_r": math.nan, "slope": math.nan, "intercept": math.nan, "p_value": math.nan}
        fit = stats.linregress(x[ok], y[ok])
        return {"pearson_r": float(fit.rvalue), "slope": float(fit.slope),
                "intercept": float(fit.intercept), "p_value": float(fit.pvalue)}  # fmt: skip


def slip_series(points: Sequence[SlipPoint]) -> SlipSeries:
    return SlipSeries(tuple(sorted(points, key=lambda p: p.time)))
