"""The statistics a riser run is made for, over its steady window, with intervals.

From ``riser.dat`` (one line per step, joined across restarts): the slip
velocity, the normalised solid-fraction variance and the driving pressure
gradient.  From the cell-field snapshots (``postProcessing/snapshots``,
see dsmcparcel.runs): the clustering degree, the clusters per unit area,
the V-cluster width d_cl (Horio & Kuroki's, Tanaka et al. Sec. 3.3) and the mean
vertical velocity of V and inverse-V clusters (Fig. 3), each with the number
of clusters behind it.

The steady window starts where the later of the variance's and the slip's
MSER truncation points falls (dsmcparcel.batchmeans) and runs to the end;
every value is a batch mean over it (10 batches of equal duration) with its
95 % interval.  Whether the window is flat within its noise is recorded for
the variance and the slip.  d_cl enters as the mean over the V clusters of
each batch (and its logarithm for the power-law fit), so the clusters of one
strand seen in successive snapshots count once per batch, not as
independent samples.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pyvista as pv

from . import series
from .batchmeans import batch_mean, mean_of_batches, mser_start, steadiness
from .clusters import ClusterOptions, analyse_snapshot
from .clusters3d import analyse_snapshot_3d
from .physics import STANDARD_GRAVITY, terminal_velocity
from .report import json_safe
from .runs import SNAPSHOT_DIR, RunSpec, committed_record, read_record

#: The shortest transient [tau_R]: in the 61.3 um riser the solid-fraction variance grows
#: for 60-75 tau_R from the uniform start in every run of the resolution study
MIN_TRANSIENT_TAU_R = 75.0

__all__ = ["FieldSnapshot", "StatisticsError", "analyse_finished_run", "read_riser_series",
           "read_snapshots", "run_statistics"]

class StatisticsError(Exception):
    """A run whose outputs cannot be read; the message names the file."""


def read_riser_series(case: Path) -> dict[str, np.ndarray]:
    """riser.dat joined across restarts (dsmcparcel.series), or a StatisticsError."""
    try:
        return series.read_riser_series(case)
    except series.SeriesError as error:
        raise StatisticsError(str(error)) from error


@dataclass(frozen=True)
class FieldSnapshot:
    time: float
    alphap: np.ndarray  # (nz, ny), in 3D (nz, ny, nx)
    alphac: np.ndarray
    Up: np.ndarray  # (nz, ny, 3), in 3D (nz, ny, nx, 3)
    U: np.ndarray


def _snapshot_index(path: Path) -> int:
    try:
        return int(path.stem.rsplit("_", 1)[1])
    except (IndexError, ValueError) as error:
        raise StatisticsError(f"{path}: not a snapshot name <case>_<time index>.vtm") from error


def read_snapshots(case: Path, ny: int, nz: int, width: float, height: float,
                   t_min: float = -math.inf, *, nx: int = 1, depth: float | None = None) -> list[FieldSnapshot]:
    """The cell-field snapshots of a run from ``t_min`` on, on the (nz, ny)
    grid, or with ``nx`` > 1 cells over ``depth`` the (nz, ny, nx) grid.

    The samples are the ``.vtm`` files on disk, each with the time it holds:
    vtkWrite's ``.series`` index is rewritten at every sample, so a kill can
    leave it empty, and a restart begins it anew from the restart time.  A
    restart repeats the steps after its start with the same time indices, so
    a sample written again replaces the old file of the same name.
    """
    folder = case / SNAPSHOT_DIR
    files = sorted(folder.glob("*.vtm"), key=_snapshot_index)
    if not files:
        raise StatisticsError(f"{folder}: no snapshots (*.vtm)")
    out = []
    order: np.ndarray | None = None
    for path in files:
        try:
            blocks = pv.read(path)
        except Exception as error:  # VTK's reader raises plain exceptions
            raise StatisticsError(f"{path}: unreadable ({error})") from error
        mesh = blocks
        while isinstance(mesh, pv.MultiBlock):
            if len(mesh) == 0:
                raise StatisticsError(f"{path}: no mesh in it")
            mesh = mesh[0]
        if "TimeValue" not in mesh.field_data:
            raise StatisticsError(f"{path}: no TimeValue")
        t = float(np.asarray(mesh.field_data["TimeValue"]).ravel()[0])
        if t < t_min:
            continue
        if order is None:
            centres = mesh.cell_centers().points
            iy = np.clip((centres[:, 1] / (width / ny)).astype(int), 0, ny - 1)
            iz = np.clip((centres[:, 2] / (height / nz)).astype(int), 0, nz - 1)
            flat = iz * ny + iy
            if nx > 1:
                extent = depth if depth is not None else nx * width / ny
                ix = np.clip((centres[:, 0] / (extent / nx)).astype(int), 0, nx - 1)
                flat = flat * nx + ix
            if len(flat) != nx * ny * nz or len(np.unique(flat)) != nx * ny * nz:
                raise StatisticsError(f"{path}: {len(flat)} cells do not make the {nx} x {ny} x {nz} grid")
            order = np.argsort(flat)
        shape = (nz, ny, nx) if nx > 1 else (nz, ny)

        def grid(name: str) -> np.ndarray:
            if name not in mesh.cell_data:
                raise StatisticsError(f"{path}: no cell field {name}")
            values = np.asarray(mesh.cell_data[name], dtype=np.float64)[order]
            return values.reshape(shape + values.shape[1:])

        out.append(FieldSnapshot(t, grid("alphap"), grid("alphac"), grid("Up"), grid("U")))
    out.sort(key=lambda s: s.time)
    return out


def _stat(times: np.ndarray, values: np.ndarray, n_batches: int) -> dict[str, float | int]:
    return batch_mean(times, values, n_batches).as_dict()


def coarsened(snap: FieldSnapshot, k: int) -> FieldSnapshot:
    """The snapshot on a grid ``k`` times coarser each way: solid fractions averaged over each
    block of k x k (in 3D k x k x k) cells, particle velocities weighted by them, gas velocities
    by the void fraction."""
    if k == 1:
        return snap
    shape = snap.alphap.shape
    if any(n % k for n in shape):
        raise StatisticsError(f"a {' x '.join(map(str, reversed(shape)))} grid does not coarsen by {k}")
    split = tuple(x for n in shape for x in (n // k, k))
    within = tuple(range(1, 2 * len(shape), 2))

    def blocks(a: np.ndarray) -> np.ndarray:
        return a.reshape(*split, *a.shape[len(shape):]).sum(axis=within)

    cells = k ** len(shape)
    alphap, alphac = blocks(snap.alphap) / cells, blocks(snap.alphac) / cells
    up = np.nan_to_num(snap.Up)
    with np.errstate(invalid="ignore", divide="ignore"):
        Up = blocks(up * snap.alphap[..., None]) / blocks(snap.alphap)[..., None]
        U = blocks(snap.U * snap.alphac[..., None]) / blocks(snap.alphac)[..., None]
    return FieldSnapshot(snap.time, alphap, alphac, Up, U)


def run_statistics(case: Path, params: Any, *, n_batches: int = 10, t_start: float | None = None,
                   options: ClusterOptions = ClusterOptions(), coarsen: int = 1) -> dict[str, Any]:
    """Steady-window statistics of the run in ``case`` (riser parameters ``params``).

    With ``coarsen`` k > 1 the clusters are found on a grid k times coarser
    each way (block averages), so runs on different grids can be analysed
    on one grid.
    """
    riser = read_riser_series(case)
    t = riser["time"]
    v_t = terminal_velocity(params.diameter, params.particle_density, params.gas_density, params.gas_viscosity)
    tau_r = v_t / STANDARD_GRAVITY
    mser = max(mser_start(t, riser["normalisedVariance"]), mser_start(t, riser["slip"]))
    if t_start is None:
        # the transient ends where both the variance and the slip have settled, and not before
        # MIN_TRANSIENT_TAU_R: MSER alone takes slow excursions late in a run for the transient's end
        t_start = max(mser, min(MIN_TRANSIENT_TAU_R * tau_r, 0.5 * t[-1]))
    window = t >= t_start
    tw = t[window]
    box = params.box
    nx, n_cells = box.nx, box.n_cells
    # var(alphap)/mean^2: the normalised variance times the Poisson value's
    # (1 - 1/n_cells)/ppc; once clusters form it is set by them, while the
    # normalised variance grows with the parcels per cell by its definition
    relative = riser["normalisedVariance"] * (1 - 1 / n_cells) / (params.parcels / n_cells)
    stats: dict[str, Any] = {
        "slip_velocity": _stat(tw, riser["slip"][window], n_batches),
        "normalised_variance": _stat(tw, riser["normalisedVariance"][window], n_batches),
        "relative_variance": _stat(tw, relative[window], n_batches),
        "driving_gradient": _stat(tw, riser["dpdz"][window], n_batches),
    }
    steady = {name: steadiness(tw, riser[column][window]).as_dict()
              for name, column in (("normalised_variance", "normalisedVariance"), ("slip_velocity", "slip"))}
    limits, counts = np.unique(riser["deltaTLimit"][window], return_counts=True)

    snaps = read_snapshots(case, params.ny, params.nz, params.width, params.height, t_min=t_start,
                           nx=nx, depth=box.depth)
    max_alphap = max((float(s.alphap.max()) for s in snaps), default=math.nan)
    snaps = [coarsened(s, coarsen) for s in snaps]
    dy, dz = coarsen * params.width / params.ny, coarsen * params.height / params.nz
    dx = coarsen * box.dx
    # clusters per unit area of the y-z plane (in 3D: of all its sections, nx / coarsen of them)
    area = params.width * params.height * max(nx // coarsen, 1)
    ts, degree, per_area = [], [], []
    # (time, value) of every V cluster's width and of every V / inverse-V cluster's velocity
    rows: dict[str, list[tuple[float, float]]] = {"d_cl": [], "velocity_V": [], "velocity_V_relative": [],
                                                  "velocity_inverse_V": [], "velocity_inverse_V_relative": []}
    for snap in snaps:
        if nx > 1:
            found = analyse_snapshot_3d(snap.alphap, dx, dy, dz, snap.Up[..., 2], time=snap.time, options=options)
        else:
            found = analyse_snapshot(snap.alphap, dy, dz, snap.Up[..., 2], time=snap.time, options=options)
        ts.append(snap.time)
        degree.append(found.clustering_degree)
        per_area.append(found.n_clusters / area)
        rows["d_cl"] += [(snap.time, c.width) for c in found.of_shape("V")]
        for shape, key in (("V", "velocity_V"), ("inverse-V", "velocity_inverse_V")):
            for c in found.of_shape(shape):
                rows[key].append((snap.time, c.mean_particle_velocity_z))
                rows[f"{key}_relative"].append((snap.time, c.mean_particle_velocity_z - found.mean_particle_velocity_z))
    ts_arr = np.asarray(ts)
    stats["clustering_degree"] = _stat(ts_arr, np.asarray(degree), n_batches)
    stats["clusters_per_area"] = _stat(ts_arr, np.asarray(per_area), n_batches)
    table = {key: np.array(r, dtype=np.float64).reshape(-1, 2) for key, r in rows.items()}
    table["log_d_cl"] = np.column_stack([table["d_cl"][:, 0], np.log(table["d_cl"][:, 1])])
    for key in ("d_cl", "log_d_cl", "velocity_V", "velocity_V_relative", "velocity_inverse_V",
                "velocity_inverse_V_relative"):
        stats[key] = _per_batch_mean(table[key], ts_arr, n_batches)
    d = table["d_cl"][:, 1]

    def quantiles(scale: float) -> dict[str, float]:
        names = ("median", "p10", "p90")
        if not len(d):
            return {n: math.nan for n in names}
        return {n: float(np.percentile(d, q)) / scale for n, q in zip(names, (50, 10, 90), strict=True)}

    return {
        "analysis_grid": {**({"nx": nx // coarsen} if nx > 1 else {}), "ny": params.ny // coarsen,
                          "nz": params.nz // coarsen, "coarsen": coarsen},
        "window": {"start": float(t_start), "mser_start": float(mser), "end": float(t[-1]), "tau_R": tau_r,
                   "length_tau_R": float((t[-1] - t_start) / tau_r), "steps": int(window.sum()),
                   "snapshots": len(snaps), "steady": steady},
        "statistics": stats,
        "d_cl_distribution": {
            "n_V": int(len(d)),
            **quantiles(1.0),
            **{f"{n}_cells": v for n, v in quantiles(dy).items()},
            "values": d.tolist(),
        },
        "cluster_counts": {"V": len(rows["velocity_V"]), "inverse_V": len(rows["velocity_inverse_V"])},
        "time_step_limits": {str(k): int(c) for k, c in zip(limits, counts, strict=True)},
        "steps": int(len(t)),
        "max_cell_solid_fraction": max_alphap,
        "clipped_steps": int(np.count_nonzero(riser["clippedCells"][window] > 0)),
        "series": _compact_series(riser, ts_arr, np.asarray(degree)),
    }


def _per_batch_mean(rows: np.ndarray, snapshot_times: np.ndarray, n_batches: int) -> dict[str, Any]:
    """Batch means of per-cluster values: each batch's mean over the clusters seen in it."""
    if len(rows) == 0 or len(snapshot_times) < 2:
        return {"value": math.nan, "ci95": math.nan, "n_batches": 0, "lag1": math.nan, "n_clusters": int(len(rows))}
    edges = np.linspace(snapshot_times[0], snapshot_times[-1], n_batches + 1)
    which = np.clip(np.searchsorted(edges, rows[:, 0], side="right") - 1, 0, n_batches - 1)
    means = [rows[which == b, 1].mean() if np.any(which == b) else math.nan for b in range(n_batches)]
    d = mean_of_batches(means).as_dict()
    d["n_clusters"] = int(len(rows))
    return d


def _compact_series(riser: dict[str, np.ndarray], ts: np.ndarray, degree: np.ndarray,
                    points: int = 200) -> dict[str, list[float]]:
    """Every n-th step of the riser series (for the committed plots), and the clustering degree."""
    t = riser["time"]
    pick = np.unique(np.linspace(0, len(t) - 1, min(points, len(t))).astype(int))
    return {"time": t[pick].tolist(), "slip": riser["slip"][pick].tolist(),
            "normalised_variance": riser["normalisedVariance"][pick].tolist(),
            "snapshot_time": ts.tolist(), "clustering_degree": degree.tolist()}


#: Raised when what a run's analysis holds changes, so cached analyses are redone
ANALYSIS_VERSION = 5  # 5: intervals widened for correlated batches (batchmeans)


def analyse_finished_run(spec: RunSpec, case: Path, cache: Path,
                         options: ClusterOptions = ClusterOptions(), coarsen: int = 1) -> dict[str, Any] | None:
    """The statistics of a finished run with its record and costs, cached in ``cache``
    (redone when the run got more segments or the analysis changed); None when unfinished.
    Without the case folder (a run finished elsewhere) the committed cache stands,
    if it is this spec's run and the current analysis."""
    if not case.exists() and committed_record(cache, spec) is not None:
        cached = json.loads(cache.read_text())
        if cached.get("analysis_version") != ANALYSIS_VERSION:
            raise StatisticsError(f"{cache}: analysed by version {cached.get('analysis_version')} of the analysis, "
                                  f"not {ANALYSIS_VERSION}, and {case} is not here to analyse again: rerun it")
        return cached
    record = read_record(case)
    if record is None or record.get("status") != "finished":
        return None
    if record.get("spec", {}).get("params", {}).get("end_time", 0.0) < spec.params.end_time:
        return None  # finished at an earlier end time: to be extended
    if cache.is_file():
        cached = json.loads(cache.read_text())
        if (cached.get("record", {}).get("segments") == record.get("segments")
                and cached.get("analysis_version") == ANALYSIS_VERSION):
            return cached
    stats = run_statistics(case, spec.params, options=options, coarsen=coarsen)
    steps = stats["steps"]
    wall = float(record["wall_time"])
    result = {
        "name": spec.name,
        "analysis_version": ANALYSIS_VERSION,
        "record": record,
        "wall_time": wall,
        "parcel_steps_per_second": spec.params.parcels * steps / wall if wall > 0 else math.nan,
        "wall_time_per_simulated_second": wall / spec.params.end_time,
        **stats,
    }
    cache.parent.mkdir(parents=True, exist_ok=True)
    tmp = cache.with_suffix(".tmp")
    tmp.write_text(json.dumps(json_safe(result), indent=1, allow_nan=False) + "\n")
    tmp.replace(cache)
    return json.loads(cache.read_text())


