"""Clusters in a triply periodic 3D solid-fraction field.

The field is (nz, ny, nx): z up, y across, x the depth.  Two views of it:

* **Regions**: the connected dense regions in 3D, found as in 2D
  (:mod:`dsmcparcel.clusters`: cells above the threshold, joined through
  faces, edges and corners, across all three periodic boundaries, specks
  below ``min_cells`` dropped).  They give the cluster volumes, extents,
  the cluster size distribution and the clustering degree.
* **Sections**: every vertical y-z slice (one per x cell, the plane of
  Tanaka et al.'s 2D box) analysed as a 2D snapshot, with the 3D field's
  threshold.  They give V and inverse-V and d_cl exactly as in 2D, so a 3D run's d_cl and
  V/inverse-V velocities compare with a 2D run's like for like.  Only y-z
  slices are used: in a box shallower than it is wide, x-z slices would be
  narrower than a cluster.

A region's shape is the shape whose sections hold the most of its cells,
the cells of sections classified "other" and of sections below
``min_cells`` counting as "other"; a tie is "other".
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from .clusters import (Cluster, ClusterOptions, Shape, SnapshotClusters, _unwrap, find_clusters, label_periodic,
                       normalised_variance)

__all__ = ["Region", "analyse_snapshot_3d", "find_regions", "find_sections"]

_SHAPES: tuple[Shape, ...] = ("V", "inverse-V", "other")


@dataclass(frozen=True)
class Region:
    """One connected dense region of the 3D field; lengths in metres."""

    label: int
    cells: tuple[np.ndarray, np.ndarray, np.ndarray] = field(repr=False)  # (iz, iy, ix)
    n_cells: int
    volume: float
    extent: tuple[float, float, float]  # (x, y, z), whole cells
    centroid: tuple[float, float, float]  # solids-weighted, inside the periodic box
    mean_solid_fraction: float
    solid_share: float  # of all the solids in the box
    shape: Shape  # from its sections (module docstring)
    mean_particle_velocity_z: float
    wraps: tuple[bool, bool, bool]  # crosses the periodic boundary in x, y, z
    spans: tuple[bool, bool, bool]  # closes on itself round the box in x, y, z


def _weighted_velocity(solids: np.ndarray, vz: np.ndarray | None) -> float:
    if vz is None:
        return math.nan
    ok = np.isfinite(vz)
    if not ok.any() or solids[ok].sum() <= 0:
        return math.nan
    return float(np.sum(solids[ok] * vz[ok]) / np.sum(solids[ok]))


def find_sections(
    alphap: np.ndarray, dy: float, dz: float, up_z: np.ndarray | None = None,
    options: ClusterOptions = ClusterOptions(),
) -> list[Cluster]:
    """The 2D clusters of every y-z slice of the (nz, ny, nx) field, each with
    its ``slice_x``; the threshold is the whole field's, and a section's
    solid share is of the whole box's solids."""
    alphap = np.asarray(alphap, dtype=np.float64)
    fixed = dataclasses.replace(options, threshold=options.threshold_for(alphap))
    total = float(alphap.sum())
    sections: list[Cluster] = []
    for ix in range(alphap.shape[2]):
        plane = alphap[:, :, ix]
        share = float(plane.sum()) / total if total > 0 else math.nan
        for c in find_clusters(plane, dy, dz, None if up_z is None else up_z[:, :, ix], fixed):
            sections.append(dataclasses.replace(c, slice_x=ix, solid_share=c.solid_share * share))
    return sections


def find_regions(
    alphap: np.ndarray, dx: float, dy: float, dz: float, up_z: np.ndarray | None = None,
    options: ClusterOptions = ClusterOptions(), sections: list[Cluster] | None = None,
) -> list[Region]:
    """The connected dense regions of the (nz, ny, nx) field, largest first;
    ``sections`` (find_sections of the same field) give each its shape."""
    alphap = np.asarray(alphap, dtype=np.float64)
    spacing = (dx, dy, dz)
    labels, n = label_periodic(alphap > options.threshold_for(alphap), options.connectivity)
    shape_of_cell = np.full(alphap.shape, "other", dtype=object)
    for c in sections if sections is not None else find_sections(alphap, dy, dz, up_z, options):
        iz, iy = c.cells
        shape_of_cell[iz, iy, c.slice_x] = c.shape
    total = float(alphap.sum())
    regions = []
    for label in range(1, n + 1):
        iz, iy, ix = np.nonzero(labels == label)
        if len(iz) < options.min_cells:
            continue
        solids = alphap[iz, iy, ix]
        extent, centroid, wraps, spans = [], [], [], []
        for indices, period, h in ((ix, alphap.shape[2], dx), (iy, alphap.shape[1], dy), (iz, alphap.shape[0], dz)):
            unwrapped, start, whole = _unwrap(indices, period)
            extent.append(float((np.ptp(unwrapped) + 1) * h))
            centroid.append(float(((np.average(unwrapped, weights=solids) + start + 0.5) * h) % (period * h)))
            wraps.append(not whole and start + int(unwrapped.max()) >= period)
            spans.append(whole)
        held = {s: int(np.sum(shape_of_cell[iz, iy, ix] == s)) for s in _SHAPES}
        most = max(held.values())
        winners = [s for s in _SHAPES if held[s] == most]
        regions.append(Region(
            label=label, cells=(iz, iy, ix), n_cells=len(iz), volume=len(iz) * float(np.prod(spacing)),
            extent=tuple(extent), centroid=tuple(centroid),  # type: ignore[arg-type]
            mean_solid_fraction=float(solids.mean()),
            solid_share=float(solids.sum() / total) if total > 0 else math.nan,
            shape=winners[0] if len(winners) == 1 else "other",
            mean_particle_velocity_z=_weighted_velocity(solids, None if up_z is None else up_z[iz, iy, ix]),
            wraps=tuple(wraps), spans=tuple(spans),  # type: ignore[arg-type]
        ))
    regions.sort(key=lambda r: (-r.n_cells, r.label))
    return regions


def analyse_snapshot_3d(
    alphap: np.ndarray, dx: float, dy: float, dz: float, up_z: np.ndarray | None = None, *,
    time: float = math.nan, parcels_per_cell: float | None = None, weight_ratio: float = 1.0,
    options: ClusterOptions = ClusterOptions(),
) -> SnapshotClusters:
    """One 3D snapshot: its sections as the snapshot's clusters (d_cl, shapes
    and velocities as in 2D), its regions beside them (the clustering degree
    and the size distribution), the normalised variance over all cells."""
    alphap = np.asarray(alphap, dtype=np.float64)
    if alphap.ndim != 3:
        raise ValueError(f"analyse_snapshot_3d: expected an (nz, ny, nx) field, not shape {alphap.shape}")
    sections = find_sections(alphap, dy, dz, up_z, options)
    regions = find_regions(alphap, dx, dy, dz, up_z, options, sections)
    return SnapshotClusters(
        time=time,
        threshold=options.threshold_for(alphap),
        mean_solid_fraction=float(alphap.mean()),
        clusters=tuple(sections),
        normalised_variance=(
            normalised_variance(alphap, parcels_per_cell, weight_ratio) if parcels_per_cell else math.nan
        ),
        mean_particle_velocity_z=_weighted_velocity(alphap, up_z),
        regions=tuple(regions),
    )
