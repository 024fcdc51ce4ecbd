"""Clusters in a doubly periodic solid-fraction field (Tanaka et al., §3.2-3.3).

A *cluster* is a connected region of cells whose solid volume fraction exceeds
a threshold. The default threshold is ``DEFAULT_THRESHOLD_FACTOR`` (2) times
the mean solid fraction of the snapshot: at their 100 parcels per cell the
Poisson scatter of a uniform suspension is 1/sqrt(100) = 10 % of the mean, so
twice the mean is ten standard deviations of sampling noise -- a uniform
suspension gives no clusters -- while the dense strands of their Fig. 2 are
several times the mean. Cells are connected through faces and corners
(8-connectivity: strands run diagonally across the grid and a thin diagonal
arm would otherwise break into pieces), and across both periodic boundaries.
Regions smaller than ``DEFAULT_MIN_CELLS`` cells are dropped as specks.

The cluster size d_cl is Horio & Kuroki's (1994): the horizontal width of a
V-shaped cluster (their §3.3), here its extent in y in whole cells times dy.

V / inverse-V criterion. For each row (height z) of a cluster take the
horizontal span of the cluster in that row, from its leftmost to its rightmost
cell. A V (the tails blown upward by the faster gas around a slow, dense
cluster, their §3.2) is narrow at the bottom and wide at the top, so the
span grows with height; an inverse V grows downward. A cluster is

* ``"V"`` if the span correlates with height with Pearson r >= 0.5 *and* the
  straight-line fit of span against height changes by at least half the mean
  span over the cluster height;
* ``"inverse-V"`` for the same with the signs reversed;
* ``"other"`` otherwise: round blobs (span rises then falls, r ~ 0), straight
  vertical or tilted strands (constant span), clusters fewer than 3 rows tall,
  and clusters that wrap all the way round the box in either direction (a
  horizontal band or a vertical streamer has no V shape and no width).

The span uses only the outline of each row, so holes between the arms of a V
do not matter, and the criterion needs no fitted apex. Both thresholds are
parameters of :class:`ClusterOptions`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
from scipy import ndimage, sparse, stats
from scipy.sparse.csgraph import connected_components

__all__ = [
    "DEFAULT_MIN_CELLS",
    "DEFAULT_THRESHOLD_FACTOR",
    "Cluster",
    "ClusterOptions",
    "RunClusterStatistics",
    "Shape",
    "SnapshotClusters",
    "analyse_snapshot",
    "classify_shape",
    "find_clusters",
    "label_periodic",
    "metric_options",
    "normalised_variance",
    "parcel_weight_ratio",
    "poisson_variance",
    "summarise_run",
]

DEFAULT_THRESHOLD_FACTOR = 2.0
DEFAULT_MIN_CELLS = 4

Shape = Literal["V", "inverse-V", "other"]


@dataclass(frozen=True)
class ClusterOptions:
    """How clusters are found and classified (defaults documented in the module)."""

    threshold_factor: float = DEFAULT_THRESHOLD_FACTOR  # threshold = factor x mean alphap
    threshold: float | None = None  # an absolute threshold overrides the factor
    min_cells: int = DEFAULT_MIN_CELLS
    connectivity: Literal[4, 8] = 8
    min_rows: int = 3
    min_correlation: float = 0.5
    min_relative_span_change: float = 0.5

    def threshold_for(self, alphap: np.ndarray) -> float:
        if self.threshold is not None:
            return float(self.threshold)
        return self.threshold_factor * float(np.mean(alphap))


def metric_options(cells: int, reference_cells: int) -> ClusterOptions:
    """The default thresholds held in metres for a grid of ``cells`` across the box of a
    ``reference_cells`` grid: its smallest cluster and fewest rows scaled to the finer or
    coarser cells, so that a change of d_cl with the grid is not a change of what is dropped."""
    base = ClusterOptions()
    scale = cells / reference_cells
    return ClusterOptions(min_cells=max(1, round(base.min_cells * scale**2)), min_rows=max(2, round(base.min_rows * scale)))


@dataclass(frozen=True)
class Cluster:
    """One connected dense region; lengths in metres, indices on the (nz, ny) grid."""

    label: int
    cells: tuple[np.ndarray, np.ndarray] = field(repr=False)  # (iz, iy) of its cells
    n_cells: int
    width: float  # horizontal extent; d_cl when the cluster is V-shaped
    height: float
    centroid_y: float  # solids-weighted, inside the periodic box
    centroid_z: float
    mean_solid_fraction: float
    solid_share: float  # fraction of all the solids in the box that sit in this cluster
    shape: Shape
    span_correlation: float  # Pearson r of row span against height
    relative_span_change: float  # fitted change of span over the height / mean span
    mean_particle_velocity_z: float  # solids-weighted mean vertical particle velocity
    wraps_y: bool
    wraps_z: bool
    spans_y: bool  # closes on itself round the periodic width
    spans_z: bool
    slice_x: int | None = None  # in 3D: the y-z slice (x cell) it is a section of (dsmcparcel.clusters3d)

    @property
    def d_cl(self) -> float:
        """Horio & Kuroki's cluster size: the width, defined for V-shaped clusters only."""
        return self.width if self.shape == "V" else math.nan


def label_periodic(mask: np.ndarray, connectivity: Literal[4, 8] = 8) -> tuple[np.ndarray, int]:
    """Connected components of ``mask`` on a torus: periodic in every direction,
    in 2D (nz, ny) or 3D (nz, ny, nx).

    ``connectivity`` 8 joins cells that share a face, an edge or a corner
    (8 neighbours in 2D, 26 in 3D), 4 only cells that share a face (4 in
    2D, 6 in 3D).  scipy.ndimage.label works on a copy padded by one
    wrapped cell on each side; every padded cell is a copy of an interior
    cell, so the labels of both copies belong to one component, which
    scipy's connected_components merges.  Returns labels 1..n (0 =
    background) and n.
    """
    mask = np.asarray(mask, dtype=bool)
    rank = mask.ndim
    structure = ndimage.generate_binary_structure(rank, rank if connectivity == 8 else 1)
    padded = np.pad(mask, 1, mode="wrap")
    padded_labels, n_padded = ndimage.label(padded, structure=structure)
    if n_padded == 0:
        return np.zeros(mask.shape, dtype=np.int64), 0
    where = np.nonzero(padded)
    interior = padded_labels[(slice(1, -1),) * rank]
    copy_of = interior[tuple((i - 1) % n for i, n in zip(where, mask.shape))]
    graph = sparse.coo_matrix(
        (np.ones(len(where[0])), (padded_labels[where], copy_of)), shape=(n_padded + 1, n_padded + 1)
    )
    _, component = connected_components(graph, directed=False)
    merged = np.where(mask, component[interior], -1)
    # Renumber the components found in the interior as 1..n, background 0.
    unique, inverse = np.unique(merged, return_inverse=True)
    inverse = inverse.reshape(mask.shape)
    offset = 1 if unique[0] == -1 else 0
    labels = np.where(mask, inverse + 1 - offset, 0)
    return labels.astype(np.int64), int(len(unique) - offset)


def _unwrap(indices: np.ndarray, period: int) -> tuple[np.ndarray, int, bool]:
    """Shift periodic indices so the set is contiguous from 0; also return the shift and
    whether the set covers the whole period.

    The cut goes after the widest run of unoccupied indices, which for a
    connected cluster is the only one.
    """
    occupied = np.unique(indices)
    if len(occupied) == period:
        return indices.copy(), 0, True
    gaps = (np.roll(occupied, -1) - occupied) % period
    start = int(occupied[(int(np.argmax(gaps)) + 1) % len(occupied)])
    return (indices - start) % period, start, False


def classify_shape(
    rows: np.ndarray, spans: np.ndarray, options: ClusterOptions = ClusterOptions()
) -> tuple[Shape, float, float]:
    """V / inverse-V / other from the horizontal span of each row against its height.

    Returns the shape, the Pearson correlation and the relative span change.
    """
    rows = np.asarray(rows, dtype=np.float64)
    spans = np.asarray(spans, dtype=np.float64)
    if len(rows) < max(options.min_rows, 2) or np.ptp(spans) == 0 or np.ptp(rows) == 0:
        return "other", 0.0, 0.0
    fit = stats.linregress(rows, spans)
    change = float(fit.slope * np.ptp(rows) / np.mean(spans))
    r = float(fit.rvalue)
    if r >= options.min_correlation and change >= options.min_relative_span_change:
        return "V", r, change
    if r <= -options.min_correlation and change <= -options.min_relative_span_change:
        return "inverse-V", r, change
    return "other", r, change


def find_clusters(
    alphap: np.ndarray,
    dy: float,
    dz: float,
    up_z: np.ndarray | None = None,
    options: ClusterOptions = ClusterOptions(),
) -> list[Cluster]:
    """Clusters of the (nz, ny) solid-fraction field ``alphap`` on a doubly periodic grid.

    ``up_z`` (the cell particle velocity along z) gives each cluster its mean
    vertical particle velocity; without it that is NaN. Largest first.
    """
    alphap = np.asarray(alphap, dtype=np.float64)
    nz, ny = alphap.shape
    labels, n = label_periodic(alphap > options.threshold_for(alphap), options.connectivity)
    total_solids = float(alphap.sum())
    clusters = []
    for label in range(1, n + 1):
        iz, iy = np.nonzero(labels == label)
        if len(iz) < options.min_cells:
            continue
        iy_u, start_y, spans_y = _unwrap(iy, ny)
        iz_u, start_z, spans_z = _unwrap(iz, nz)
        solids = alphap[iz, iy]
        if spans_y or spans_z:
            shape, r, change = "other", 0.0, 0.0
        else:
            rows = np.unique(iz_u)
            spans = np.array([np.ptp(iy_u[iz_u == row]) + 1 for row in rows])
            shape, r, change = classify_shape(rows, spans, options)
        velocity = math.nan
        if up_z is not None:
            vz = np.asarray(up_z)[iz, iy]
            ok = np.isfinite(vz)
            if ok.any() and solids[ok].sum() > 0:
                velocity = float(np.sum(solids[ok] * vz[ok]) / np.sum(solids[ok]))
        clusters.append(
            Cluster(
                label=label,
                cells=(iz, iy),
                n_cells=len(iz),
                width=(np.ptp(iy_u) + 1) * dy,
                height=(np.ptp(iz_u) + 1) * dz,
                centroid_y=float(((np.average(iy_u, weights=solids) + start_y + 0.5) * dy) % (ny * dy)),
                centroid_z=float(((np.average(iz_u, weights=solids) + start_z + 0.5) * dz) % (nz * dz)),
                mean_solid_fraction=float(solids.mean()),
                solid_share=float(solids.sum() / total_solids) if total_solids > 0 else math.nan,
                shape=shape,
                span_correlation=r,
                relative_span_change=change,
                mean_particle_velocity_z=velocity,
                wraps_y=not spans_y and start_y + int(iy_u.max()) >= ny,
                wraps_z=not spans_z and start_z + int(iz_u.max()) >= nz,
                spans_y=spans_y,
                spans_z=spans_z,
            )
        )
    clusters.sort(key=lambda c: (-c.n_cells, c.label))
    return clusters


# ----- fluctuations against a random (Poisson) arrangement --------------------


def parcel_weight_ratio(solid_volume: np.ndarray) -> float:
    """<w^2>/<w>^2 of the parcels' solid volumes; 1 when all parcels are alike."""
    w = np.asarray(solid_volume, dtype=np.float64)
    if w.size == 0 or np.mean(w) == 0:
        return 1.0
    return float(np.mean(w**2) / np.mean(w) ** 2)


def poisson_variance(
    mean_alphap: float, parcels_per_cell: float, n_cells: int | None = None, weight_ratio: float = 1.0
) -> float:
    """Spatial variance of the cell solid fraction when every parcel sits in a cell
    chosen independently and uniformly (multinomial counts, Poisson for many cells):
    mean^2 <w^2>/<w>^2 (1 - 1/n_cells) / parcels_per_cell."""
    finite_box = 1.0 - 1.0 / n_cells if n_cells else 1.0
    return mean_alphap**2 * weight_ratio * finite_box / parcels_per_cell


def normalised_variance(alphap: np.ndarray, parcels_per_cell: float, weight_ratio: float = 1.0) -> float:
    """Variance of alphap over the cells divided by its Poisson value: 1 for a random
    suspension, growing as clusters form."""
    alphap = np.asarray(alphap, dtype=np.float64)
    expected = poisson_variance(float(alphap.mean()), parcels_per_cell, alphap.size, weight_ratio)
    return float(np.var(alphap) / expected) if expected > 0 else math.nan


# ----- one snapshot and a whole run -------------------------------------------


@dataclass(frozen=True)
class SnapshotClusters:
    """The clusters at one written time, with the snapshot's fluctuation measures."""

    time: float
    threshold: float
    mean_solid_fraction: float
    clusters: tuple[Cluster, ...]
    normalised_variance: float
    mean_particle_velocity_z: float
    #: in 3D (dsmcparcel.clusters3d): the connected regions, the clusters being their y-z sections
    regions: tuple[Any, ...] | None = None

    @property
    def is_3d(self) -> bool:
        return self.regions is not None

    def of_shape(self, shape: Shape) -> list[Cluster]:
        return [c for c in self.clusters if c.shape == shape]

    @property
    def n_clusters(self) -> int:
        return len(self.clusters)

    @property
    def d_cl(self) -> np.ndarray:
        """Widths of the V-shaped clusters (m)."""
        return np.array([c.width for c in self.of_shape("V")], dtype=np.float64)

    @property
    def clustering_degree(self) -> float:
        """Fraction of all the solids that sit in clusters (in 3D, in the regions)."""
        return float(sum(c.solid_share for c in (self.regions if self.regions is not None else self.clusters)))

    def summary(self) -> dict[str, float | int]:
        return {
            "time": self.time,
            "threshold": self.threshold,
            "mean_solid_fraction": self.mean_solid_fraction,
            "n_clusters": self.n_clusters,
            "n_V": len(self.of_shape("V")),
            "n_inverse_V": len(self.of_shape("inverse-V")),
            "n_other": len(self.of_shape("other")),
            "d_cl_median": float(np.median(self.d_cl)) if self.d_cl.size else math.nan,
            "clustering_degree": self.clustering_degree,
            "normalised_variance": self.normalised_variance,
            **({"n_regions": len(self.regions)} if self.regions is not None else {}),
        }


def analyse_snapshot(
    alphap: np.ndarray,
    dy: float,
    dz: float,
    up_z: np.ndarray | None = None,
    *,
    time: float = math.nan,
    parcels_per_cell: float | None = None,
    weight_ratio: float = 1.0,
    options: ClusterOptions = ClusterOptions(),
) -> SnapshotClusters:
    alphap = np.asarray(alphap, dtype=np.float64)
    mean_velocity = math.nan
    if up_z is not None:
        vz = np.asarray(up_z)
        ok = np.isfinite(vz)
        if ok.any() and alphap[ok].sum() > 0:
            mean_velocity = float(np.sum(alphap[ok] * vz[ok]) / np.sum(alphap[ok]))
    return SnapshotClusters(
        time=time,
        threshold=options.threshold_for(alphap),
        mean_solid_fraction=float(alphap.mean()),
        clusters=tuple(find_clusters(alphap, dy, dz, up_z, options)),
        normalised_variance=(
            normalised_variance(alphap, parcels_per_cell, weight_ratio) if parcels_per_cell else math.nan
        ),
        mean_particle_velocity_z=mean_velocity,
    )


def _mean(values: Sequence[float]) -> float:
    finite = [v for v in values if math.isfinite(v)]
    return float(np.mean(finite)) if finite else math.nan


@dataclass(frozen=True)
class RunClusterStatistics:
    """Cluster statistics over the written times of one run."""

    snapshots: tuple[SnapshotClusters, ...]

    @property
    def times(self) -> np.ndarray:
        return np.array([s.time for s in self.snapshots])

    def counts(self, shape: Shape | None = None) -> np.ndarray:
        return np.array([s.n_clusters if shape is None else len(s.of_shape(shape)) for s in self.snapshots])

    @property
    def d_cl(self) -> np.ndarray:
        """All V-cluster widths, pooled over the times (m)."""
        parts = [s.d_cl for s in self.snapshots]
        return np.concatenate(parts) if parts else np.empty(0)

    @property
    def normalised_variance(self) -> np.ndarray:
        return np.array([s.normalised_variance for s in self.snapshots])

    @property
    def clustering_degree(self) -> np.ndarray:
        return np.array([s.clustering_degree for s in self.snapshots])

    def mean_velocity(self, shape: Shape) -> float:
        """Mean vertical particle velocity of the clusters of one shape, over all times."""
        return _mean([c.mean_particle_velocity_z for s in self.snapshots for c in s.of_shape(shape)])

    def mean_velocity_relative(self, shape: Shape) -> float:
        """The same, relative to the mean particle velocity of the whole box at each time."""
        return _mean(
            [
                c.mean_particle_velocity_z - s.mean_particle_velocity_z
                for s in self.snapshots
                for c in s.of_shape(shape)
            ]
        )

    def size_histogram(self, bins: int | np.ndarray = 10) -> tuple[np.ndarray, np.ndarray]:
        """Histogram (counts, edges in m) of the pooled d_cl."""
        sizes = self.d_cl
        if sizes.size == 0:
            return np.zeros(0, dtype=np.int64), np.zeros(0)
        return np.histogram(sizes, bins=bins)

    def summary(self) -> dict[str, float | int]:
        sizes = self.d_cl
        pick = (lambda f: float(f(sizes))) if sizes.size else (lambda f: math.nan)
        return {
            "n_times": len(self.snapshots),
            "mean_n_clusters": float(np.mean(self.counts())) if self.snapshots else math.nan,
            "mean_n_V": float(np.mean(self.counts("V"))) if self.snapshots else math.nan,
            "mean_n_inverse_V": float(np.mean(self.counts("inverse-V"))) if self.snapshots else math.nan,
            "n_V_total": int(sizes.size),
            "d_cl_min": pick(np.min),
            "d_cl_median": pick(np.median),
            "d_cl_max": pick(np.max),
            "d_cl_geometric_mean": pick(lambda x: np.exp(np.mean(np.log(x)))),
            "velocity_z_V": self.mean_velocity("V"),
            "velocity_z_inverse_V": self.mean_velocity("inverse-V"),
            "velocity_z_V_relative": self.mean_velocity_relative("V"),
            "velocity_z_inverse_V_relative": self.mean_velocity_relative("inverse-V"),
            "normalised_variance_final": float(self.normalised_variance[-1]) if self.snapshots else math.nan,
            "normalised_variance_max": _max_finite(self.normalised_variance),
        }


def _max_finite(values: np.ndarray) -> float:
    finite = values[np.isfinite(values)]
    return float(finite.max()) if finite.size else math.nan


def summarise_run(snapshots: Sequence[SnapshotClusters]) -> RunClusterStatistics:
    return RunClusterStatistics(tuple(sorted(snapshots, key=lambda s: s.time)))
