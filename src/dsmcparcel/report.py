"""``dsmcparcel report``: the cluster analysis of one or more cases, as PNGs and tables.

Everything is read and analysed first and written only afterwards, so a bad
input (not a case, no written times, a missing field) stops the report before
anything is written into any case. Output goes to
``<case>/postProcessing/report/``: the figures of Tanaka et al. (Figs. 2, 3, 5,
6, and 4 when several cases are given), the cluster-size distribution, the slip
history as Ma et al. 2009 follow it, ``report.md`` and ``report.json``.

A 3D case is analysed through its y-z sections and its
connected regions (:mod:`dsmcparcel.clusters3d`); its maps show the first
y-z slice, and two pictures are added: the clusters' isosurface and the
distribution of their sizes.  The report says which kind it read.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from . import __version__, figures, figures3d
from .clusters import (
    ClusterOptions,
    RunClusterStatistics,
    SnapshotClusters,
    analyse_snapshot,
    parcel_weight_ratio,
    summarise_run,
)
from .clusters3d import analyse_snapshot_3d
from .correlation import Autocorrelation, CorrelationLengthStatistics, autocorrelation, correlation_length_series
from .correlation import integral_scale
from .io import Case, CaseError, Grid, ParticleProperties, Snapshot, entry_number, open_case, read_particle_properties
from .powerlaw import PowerLawFit, fit_power_law_to_runs
from .slip import SlipSeries, slip_point, slip_series
from .solverrun import LOG_NAME, format_duration, read_solver_log

__all__ = [
    "REPORT_DIR",
    "CaseAnalysis",
    "Comparison",
    "ParticleProperties",
    "ReportOptions",
    "analyse_case",
    "json_safe",
    "compare",
    "make_report",
    "read_particle_properties",
    "read_summary",
    "snapshot_clusters",
    "summary_lines",
    "write_report",
]

REPORT_DIR = Path("postProcessing") / "report"


@dataclass(frozen=True)
class ReportOptions:
    clusters: ClusterOptions = ClusterOptions()
    with_zero: bool = False  # include the initial condition at time 0
    n_maps: int = 6  # panels of Fig. 2
    block_cells: int = 4  # velocity averaging blocks of Fig. 3
    terminal_velocities: tuple[float, ...] = ()  # m/s: none, one for all cases, or one per case
    labels: tuple[str, ...] = ()
    progress: bool | None = None  # None: a bar only on a terminal


@dataclass
class CaseAnalysis:
    """Everything the report of one case shows, computed before anything is written."""

    case: Case
    label: str
    grid: Grid
    times: list[str]
    clusters: RunClusterStatistics
    slip: SlipSeries
    maps: list[tuple[float, np.ndarray]]  # (time, alphap) for Fig. 2
    last: Snapshot
    last_clusters: SnapshotClusters
    parcels_per_cell: float
    weight_ratio: float
    properties: ParticleProperties
    notes: list[str] = field(default_factory=list)
    #: alpha_p's autocorrelation at each time (None where uniform) and its integral scales over the run
    autocorrelations: list[Autocorrelation | None] = field(default_factory=list)
    correlation: CorrelationLengthStatistics | None = None

    @property
    def mean_solid_fraction(self) -> float:
        return float(np.mean([s.mean_solid_fraction for s in self.clusters.snapshots]))

    @property
    def region_volumes(self) -> list[float]:
        """3D: the volumes of the connected clusters, pooled over the times (m3)."""
        return [r.volume for s in self.clusters.snapshots for r in (s.regions or ())]

    def run_point(self) -> figures.RunPoint:
        return figures.RunPoint(
            label=self.label,
            mean_solid_fraction=self.mean_solid_fraction,
            sizes=self.clusters.d_cl,
            relaxation_distance=self.properties.relaxation_distance,
            particle_diameter=self.properties.diameter,
        )


def in_plane(values: np.ndarray, grid: Grid, ix: int = 0) -> np.ndarray:
    """On a 3D grid a field's y-z slice ``ix`` (the plane of Tanaka et al.'s 2D box); on a 2D grid the field."""
    return np.asarray(values)[:, :, ix] if grid.is_3d else np.asarray(values)


def _evenly_spaced(names: Sequence[str], count: int) -> list[str]:
    if count >= len(names):
        return list(names)
    picks = np.unique(np.round(np.linspace(0, len(names) - 1, max(count, 1))).astype(int))
    return [names[i] for i in picks]


def snapshot_clusters(snapshot: Snapshot, grid: Grid, **statistics: Any) -> SnapshotClusters:
    """The clusters of one snapshot as the report finds them: on a 2D grid analyse_snapshot, on a
    3D one the y-z sections and the connected regions (analyse_snapshot_3d); ``statistics`` are
    their keyword arguments (time, parcels_per_cell, weight_ratio, options)."""
    if grid.is_3d:
        return analyse_snapshot_3d(snapshot.alphap, grid.dx, grid.dy, grid.dz, snapshot.Up[..., 2], **statistics)
    return analyse_snapshot(snapshot.alphap, grid.dy, grid.dz, snapshot.Up[..., 2], **statistics)


def analyse_case(
    case: Case, options: ReportOptions = ReportOptions(), *, label: str | None = None,
    terminal_velocity_override: float | None = None,
) -> CaseAnalysis:  # fmt: skip
    """Read every analysed time of ``case`` and compute clusters, variance and slip."""
    times = case.written_times(with_zero=options.with_zero)
    case.check_inputs(times)
    grid = case.grid
    notes: list[str] = []

    # Parcels per cell and the spread of parcel weights set the Poisson variance;
    # the cloud keeps its parcels in a periodic box, so one time is enough.
    cloud_times = [t for t in times if case.has_cloud(t) and not case.missing_parcel_fields(t, ("d", "nParticle"))]
    if cloud_times:
        first = cloud_times[0]
        d = case.parcel_field(first, "d").astype(np.float64).ravel()
        n_particle = case.parcel_field(first, "nParticle").astype(np.float64).ravel()
        if len(d) != len(n_particle):
            raise CaseError(case.cloud_dir(first) / "nParticle",
                            f"parcel field 'nParticle' has {len(n_particle)} entries, 'd' has {len(d)}",
                            field="nParticle")  # fmt: skip
        parcels_per_cell = len(d) / grid.n_cells
        weight_ratio = parcel_weight_ratio(n_particle * d**3)
        diameter = float(np.mean(d)) if len(d) else math.nan
    else:
        parcels_per_cell, weight_ratio, diameter = math.nan, 1.0, math.nan
        notes.append("no cloud written: the normalised variance and the particle diameter are unknown")

    # dsmcParcelFoam clips the void fraction at alphacMin where parcels pack
    # a cell beyond it: there the maps and clusters show the clipped value
    alphac_min = entry_number(case.path / "constant" / "gasProperties", "alphacMin")
    clipped_per_time: list[int] = []

    map_times = set(_evenly_spaced(times, options.n_maps))
    maps: list[tuple[float, np.ndarray]] = []
    snapshots: list[SnapshotClusters] = []
    autocorrelations: list[Autocorrelation | None] = []
    points = []
    snapshot = None
    show_bar = options.progress
    for tname in tqdm(times, desc=f"{case.name}", unit="time", disable=None if show_bar is None else not show_bar,
                      leave=False):  # fmt: skip
        snapshot = case.snapshot(tname)
        statistics = dict(time=snapshot.time, parcels_per_cell=parcels_per_cell if parcels_per_cell > 0 else None,
                          weight_ratio=weight_ratio, options=options.clusters)
        found = snapshot_clusters(snapshot, grid, **statistics)
        snapshots.append(found)
        autocorrelations.append(autocorrelation(snapshot.alphap))
        points.append(slip_point(snapshot.time, snapshot.alphap, snapshot.alphac, snapshot.U, snapshot.Up, found))
        if tname in map_times:
            maps.append((snapshot.time, in_plane(snapshot.alphap, grid)))
        if math.isfinite(alphac_min):
            clipped_per_time.append(int(np.count_nonzero(snapshot.alphac <= alphac_min * (1 + 1e-9))))
    assert snapshot is not None  # written_times never returns an empty list
    if any(clipped_per_time):
        notes.append(
            f"the void fraction is clipped at alphacMin = {alphac_min:g} in up to {max(clipped_per_time)} cells "
            f"({sum(1 for n in clipped_per_time if n)} of {len(clipped_per_time)} times): parcels packed those "
            f"cells beyond {1 - alphac_min:g} solid, and the maps and clusters there show the clipped value "
            "(DSMC has no excluded volume; the particleStress force keeps dense clusters below packing)"
        )
    return CaseAnalysis(
        case=case,
        label=label or case.name,
        grid=grid,
        times=times,
        clusters=summarise_run(snapshots),
        slip=slip_series(points),
        maps=maps,
        last=snapshot,
        last_clusters=snapshots[-1],
        parcels_per_cell=parcels_per_cell,
        weight_ratio=weight_ratio,
        properties=read_particle_properties(case, diameter, terminal_velocity_override),
        notes=notes,
        autocorrelations=autocorrelations,
        correlation=correlation_length_series([s.time for s in snapshots], autocorrelations, grid.dy, grid.dz),
    )


@dataclass
class Comparison:
    """Across runs: Figs. 4-6 and the power law d_cl = C l_R^k."""

    runs: list[figures.RunPoint]
    fit: PowerLawFit | None
    panels: list[figures.MapPanel]
    common_time: float | None


def compare(analyses: Sequence[CaseAnalysis]) -> Comparison:
    runs = [a.run_point() for a in analyses]
    with_l_r = [r for r in runs if math.isfinite(r.relaxation_distance)]
    fit = fit_power_law_to_runs([r.relaxation_distance for r in with_l_r], [r.sizes for r in with_l_r])
    # Fig. 4 shows "the same instant": the latest time every case wrote, else each one's last.
    common = set.intersection(*(set(a.times) for a in analyses)) if analyses else set()
    common_name = max(common, key=float) if common else None
    panels = []
    for a in analyses:
        tname = common_name or a.times[-1]
        alphap = a.last.alphap if tname == a.last.time_name else a.case.solid_fraction(tname)
        d = a.properties.diameter
        size = f"d = {d * 1e6:.3g} µm, " if math.isfinite(d) else ""
        title = f"{a.label}\n{size}t = {float(tname):g} s"
        panels.append(figures.MapPanel(title=title, alphap=in_plane(alphap, a.grid), extent=a.grid.extent))
    return Comparison(runs=runs, fit=fit, panels=panels, common_time=float(common_name) if common_name else None)


# ----- writing ------------------------------------------------------------------


def json_safe(value: Any) -> Any:
    """JSON-safe: NaN and infinities become null, numpy scalars plain numbers."""
    if isinstance(value, dict):
        return {str(k): json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    if isinstance(value, np.ndarray):
        return json_safe(value.tolist())
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    return value


def _cluster_table(found: SnapshotClusters) -> dict[str, list[dict[str, Any]]]:
    """One time's clusters (2D) or connected regions (3D), each with the label that
    ``dsmcparcel export`` gives its cells."""
    if found.regions is not None:
        return {"regions": [
            {"label": r.label, "shape": r.shape, "n_cells": r.n_cells, "volume": r.volume, "extent": r.extent,
             "centroid": r.centroid, "mean_solid_fraction": r.mean_solid_fraction, "solid_share": r.solid_share,
             "mean_particle_velocity_z": r.mean_particle_velocity_z}
            for r in found.regions]}  # fmt: skip
    return {"clusters": [
        {"label": c.label, "shape": c.shape, "n_cells": c.n_cells, "width": c.width, "height": c.height,
         "centroid_y": c.centroid_y, "centroid_z": c.centroid_z, "mean_solid_fraction": c.mean_solid_fraction,
         "solid_share": c.solid_share, "mean_particle_velocity_z": c.mean_particle_velocity_z}
        for c in found.clusters]}  # fmt: skip


def _time_rows(analysis: CaseAnalysis) -> list[dict[str, Any]]:
    rows = []
    g = analysis.grid
    for found, point, r in zip(analysis.clusters.snapshots, analysis.slip.points, analysis.autocorrelations,
                               strict=True):  # fmt: skip
        row = found.summary()
        row.update(
            particle_velocity_z=point.particle_velocity_z,
            gas_velocity_z=point.gas_velocity_z,
            slip_velocity=point.slip_velocity,
            # this time's alone (m); the summary's are of the autocorrelation averaged over the times
            correlation_length_across=integral_scale(r.across, g.dy) if r is not None else math.nan,
            correlation_length_along=integral_scale(r.along, g.dz) if r is not None else math.nan,
            **_cluster_table(found),
        )
        rows.append(row)
    return rows


def _summary(analysis: CaseAnalysis) -> dict[str, Any]:
    summary: dict[str, Any] = dict(analysis.clusters.summary())
    later = analysis.slip.slip_velocity[len(analysis.slip.points) // 2 :]
    summary.update(
        mean_solid_fraction=analysis.mean_solid_fraction,
        parcels_per_cell=analysis.parcels_per_cell,
        slip_velocity_second_half_mean=float(np.mean(later)) if later.size else math.nan,
        slip_vs_clustering=analysis.slip.correlation(),
        correlation_length=analysis.correlation.as_dict() if analysis.correlation is not None else None,
    )
    return summary


def _run_span(analysis: CaseAnalysis) -> dict[str, Any]:
    """The simulated span (every complete write, 0 included) and the solver's wall time from its log."""
    case = analysis.case
    log = read_solver_log(case.path / LOG_NAME)
    return {
        "start_time": min(case.times),
        "end_time": max(case.times),
        "solver_log": LOG_NAME if log is not None else None,
        "solver_wall_time": log.wall_time if log is not None and log.sessions else None,
        "solver_sessions": log.sessions if log is not None else 0,
    }


def _g(value: Any, scale: float = 1.0) -> str:
    """A summary number: three significant digits, or "?" where the report has none."""
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "?"
    return f"{value * scale:.3g}"


def summary_lines(document: dict[str, Any], folder: Path | None = None) -> list[str]:
    """What a run found, in a few lines, from its report.json ``document``:
    the time span and wall time, the clusters per time, the median d_cl, the
    slip and the growth of the solid-fraction variance over its random value.
    With ``folder`` (the report's), the paths of report.md and Fig. 2 follow.
    report.md opens with the same lines, the Allrun files print them."""
    summary, rows, run, grid = document["summary"], document["times"], document.get("run") or {}, document["grid"]
    cells = (f"{grid['nx']} x {grid['ny']} x {grid['nz']}" if document["dimensions"] == 3
             else f"{grid['ny']} x {grid['nz']}")
    wall = run.get("solver_wall_time")
    sessions = run.get("solver_sessions") or 0
    spent = (f" in {format_duration(wall)} of solver wall time" + (f" ({sessions} starts)" if sessions > 1 else "")
             if wall is not None else f", the solver's wall time unknown (no {LOG_NAME} with time steps)")
    first, last = rows[0], rows[-1]
    sections = " (on the y-z sections)" if document["dimensions"] == 3 else ""
    lines = [
        f"{document['label']}: {document['dimensions']}D, {cells} cells, t = {_g(run.get('start_time'))} to "
        f"{_g(run.get('end_time'))} s simulated{spent}.",
        f"Clusters per time{sections}: {_g(summary['mean_n_clusters'])} (V {_g(summary['mean_n_V'])}, "
        f"inverse V {_g(summary['mean_n_inverse_V'])}), the mean over {len(rows)} times from {_g(first['time'])} "
        f"to {_g(last['time'])} s; at t = {_g(last['time'])} s {last['n_clusters']} (V {last['n_V']}, "
        f"inverse V {last['n_inverse_V']}).",
        (f"Median d_cl of the V clusters: {_g(summary['d_cl_median'], 1e3)} mm ({summary['n_V_total']} V clusters, "
         f"{_g(summary['d_cl_min'], 1e3)} to {_g(summary['d_cl_max'], 1e3)} mm)."
         if summary["n_V_total"] else "Median d_cl of the V clusters: none found."),
        f"Slip velocity: {_g(summary['slip_velocity_second_half_mean'])} m/s (particles relative to the gas, "
        "the mean over the second half of the times).",
        f"Solid-fraction variance: {_g(summary['normalised_variance_final'])} times its random value at "
        f"t = {_g(last['time'])} s (the normalised variance, 1 for randomly placed particles; "
        f"{_g(first['normalised_variance'])} at t = {_g(first['time'])} s, at most "
        f"{_g(summary['normalised_variance_max'])}).",
    ]
    if folder is not None:
        lines.append(f"Report: {Path(folder) / 'report.md'}")
        fig2 = "fig2_solid_fraction.png"
        if fig2 in document.get("figures", ()):
            lines.append(f"Fig. 2 (solid fraction maps): {Path(folder) / fig2}")
    return lines


def read_summary(case: str | Path) -> list[str]:
    """The summary lines of ``case``'s written report (postProcessing/report/report.json)."""
    folder = Path(case).absolute() / REPORT_DIR
    path = folder / "report.json"
    try:
        document = json.loads(path.read_text())
    except FileNotFoundError:
        raise CaseError(path, "no report: run dsmcparcel report first") from None
    except json.JSONDecodeError as error:
        raise CaseError(path, f"not a report: {error}") from None
    return summary_lines(document, folder)


def _fmt(value: Any, spec: str = ".4g") -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "–"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return format(float(value), spec)
    return str(value)


def _length_text(statistics: dict[str, Any] | None, direction: str) -> str:
    """A correlation length (m) with its 95 % interval, or why there is none."""
    if statistics is None or not statistics["n_snapshots"]:
        return "–"
    entry = statistics[direction]
    if not math.isfinite(entry["value"]):
        return "beyond half the box"
    return f"{_fmt(entry['value'])} ± {_fmt(entry['ci95'], '.2g') if math.isfinite(entry['ci95']) else '?'}"


def _threshold_text(options: ClusterOptions) -> str:
    if options.threshold is not None:
        return f"{options.threshold:g}"
    return f"{options.threshold_factor:g} x the mean solid fraction of each time"


def _markdown(
    analysis: CaseAnalysis,
    comparison: Comparison,
    summary: dict[str, Any],
    rows: list[dict[str, Any]],
    figure_names: list[str],
    cluster_options: ClusterOptions,
    headline: Sequence[str] = (),
) -> str:
    p = analysis.properties
    g = analysis.grid
    lines = [
        f"# Cluster report: {analysis.label}",
        "",
        *[f"{line}  " for line in headline],
        *([""] if headline else []),
        f"Case `{analysis.case.path}`, {len(analysis.times)} written times from {analysis.times[0]} to "
        f"{analysis.times[-1]} s; " + (
            f"3D, grid {g.nx} x {g.ny} x {g.nz} cells, depth {g.thickness:g} m, W = {g.width:g} m, "
            f"L = {g.height:g} m." if g.is_3d else
            f"2D, grid {g.ny} x {g.nz} cells, W = {g.width:g} m, L = {g.height:g} m."),
        f"Made by dsmcparcel {__version__}. Clusters: alpha_p above {_threshold_text(cluster_options)}, "
        f"at least {cluster_options.min_cells} cells, " + (
            ("joined through faces, edges and corners" if cluster_options.connectivity == 8 else
             "joined through faces") + " across all three periodic boundaries. The clusters counted, their "
            "shapes, d_cl and velocities are those of the y-z sections (each x slice analysed as in 2D); "
            "the clustering degree and the cluster volumes are the connected 3D clusters'."
            if g.is_3d else
            f"{cluster_options.connectivity}-connected across both periodic boundaries."),
        "",
        "| quantity | value |",
        "|---|---|",
        f"| mean solid fraction | {_fmt(summary['mean_solid_fraction'])} |",
        f"| parcels per cell | {_fmt(analysis.parcels_per_cell)} |",
        f"| particle diameter d (m) | {_fmt(p.diameter)} |",
        f"| terminal velocity v_t (m/s) | {_fmt(p.terminal_velocity)} |",
        f"| relaxation distance l_R = v_t²/g (m), Eq. 18-19 | {_fmt(p.relaxation_distance)} |",
        f"| mean clusters per time (V / inverse V) | {_fmt(summary['mean_n_clusters'])} "
        f"({_fmt(summary['mean_n_V'])} / {_fmt(summary['mean_n_inverse_V'])}) |",
        f"| d_cl of V clusters, min / median / max (m) | {_fmt(summary['d_cl_min'])} / "
        f"{_fmt(summary['d_cl_median'])} / {_fmt(summary['d_cl_max'])} ({summary['n_V_total']} clusters) |",
        f"| correlation length of alpha_p across / along the flow (m), 95 % | "
        f"{_length_text(summary['correlation_length'], 'across')} / "
        f"{_length_text(summary['correlation_length'], 'along')} |",
        f"| vertical particle velocity, V / inverse V (m/s) | {_fmt(summary['velocity_z_V'])} / "
        f"{_fmt(summary['velocity_z_inverse_V'])} |",
        f"| the same relative to the mean particle velocity (m/s) | {_fmt(summary['velocity_z_V_relative'])} / "
        f"{_fmt(summary['velocity_z_inverse_V_relative'])} |",
        f"| normalised variance, final / max | {_fmt(summary['normalised_variance_final'])} / "
        f"{_fmt(summary['normalised_variance_max'])} |",
        f"| slip velocity, mean of the second half (m/s) | {_fmt(summary['slip_velocity_second_half_mean'])} |",
        f"| slip against clustering degree: Pearson r | {_fmt(summary['slip_vs_clustering']['pearson_r'])} |",
        "",
        f"l_R source: {p.source}.",
        "Correlation lengths: with no threshold, the integral scale of the two-point autocorrelation of "
        "alpha_p - <alpha_p> across (y) and along (z) the flow, integrated to its first zero crossing, "
        "of the autocorrelation averaged over the times" + (" and over the y-z slices" if g.is_3d else "")
        + "; the interval from batches of the times; beyond half the box where it does not reach zero.",
        *[f"Note: {note}." for note in analysis.notes],
        "",
        "## Per written time",
        "",
        "| t (s) | clusters | V | inverse V | other | median d_cl (m) | clustering degree | "
        "normalised variance | slip (m/s) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for row in rows:
        lines.append(
            f"| {_fmt(row['time'])} | {row['n_clusters']} | {row['n_V']} | {row['n_inverse_V']} "
            f"| {row['n_other']} | "
            f"{_fmt(row['d_cl_median'])} | {_fmt(row['clustering_degree'], '.3f')} | "
            f"{_fmt(row['normalised_variance'], '.3f')} | {_fmt(row['slip_velocity'])} |"
        )
    lines += ["", "## Across runs", "", "| run | mean solid fraction | l_R (m) | V clusters | median d_cl (m) |",
              "|---|---|---|---|---|"]  # fmt: skip
    for run in comparison.runs:
        median = float(np.median(run.sizes)) if np.size(run.sizes) else math.nan
        lines.append(f"| {run.label} | {_fmt(run.mean_solid_fraction)} | {_fmt(run.relaxation_distance)} | "
                     f"{np.size(run.sizes)} | {_fmt(median)} |")  # fmt: skip
    fit = comparison.fit
    lines.append("")
    if fit is None:
        lines.append("Power law d_cl = C l_R^k: not fitted (needs V clusters in runs at two or more l_R).")
    else:
        lines.append(
            f"Power law d_cl = C l_R^k: k = {fit.exponent:.3f} ± {fit.exponent_error:.3f} (1 sigma), "
            f"95 % interval {fit.exponent_ci95[0]:.3f} to {fit.exponent_ci95[1]:.3f}, C = {fit.prefactor:.4g}; "
            f"{fit.n_points} runs, {fit.method}. Tanaka et al. find k near 0.5."
        )
    lines += ["", "## Figures", ""] + [f"![{name}]({name})" for name in figure_names] + [""]
    return "\n".join(lines)


def write_report(analysis: CaseAnalysis, comparison: Comparison, options: ReportOptions = ReportOptions()) -> Path:
    """Write the PNGs, report.md and report.json of one case; returns the folder."""
    out = analysis.case.path / REPORT_DIR
    out.mkdir(parents=True, exist_ok=True)
    g = analysis.grid
    title = analysis.label
    last = analysis.last
    if g.is_3d:
        plane = f", y-z slice x = {g.x_centres[0]:.3g} m"
        sections = [c for c in analysis.last_clusters.clusters if c.slice_x == 0]
    else:
        plane, sections = "", list(analysis.last_clusters.clusters)
    written = [
        figures.solid_fraction_maps([m for _, m in analysis.maps], [t for t, _ in analysis.maps], g.extent,
                                    out / "fig2_solid_fraction.png", title=title + plane),
        figures.flow_field(in_plane(last.alphap, g), in_plane(last.alphac, g), in_plane(last.U, g),
                           in_plane(last.Up, g), g.extent, out / "fig3_flow_field.png", clusters=sections,
                           block_cells=options.block_cells, title=f"{title}, t = {last.time:g} s{plane}"),
        figures.cluster_size_distribution(analysis.clusters.d_cl, out / "cluster_sizes.png",
                                          title=title + (" (y-z sections)" if g.is_3d else "")),
        figures.slip_history(analysis.slip, out / "slip.png", title=title),
    ]  # fmt: skip
    if g.is_3d:
        written += [
            figures3d.cluster_isosurface(last.alphap, (g.dx, g.dy, g.dz), analysis.last_clusters.threshold,
                                         out / "clusters_3d.png", origin=(g.x0, g.y0, g.z0),
                                         title=f"{title}, t = {last.time:g} s: alpha_p = "
                                               f"{analysis.last_clusters.threshold:.3g}"),
            figures3d.region_size_distribution(analysis.region_volumes, out / "cluster_volumes.png",
                                               title=title + " (3D clusters)"),
        ]
    if len(comparison.panels) > 1:
        written.append(figures.particle_size_comparison(comparison.panels, out / "fig4_particle_sizes.png"))
    written += [
        figures.cluster_size_vs_solid_fraction(comparison.runs, out / "fig5_size_vs_solid_fraction.png"),
        figures.cluster_size_vs_relaxation_distance(comparison.runs, out / "fig6_size_vs_relaxation_distance.png",
                                                    comparison.fit),
    ]  # fmt: skip
    names = [p.name for p in written]
    summary = _summary(analysis)
    rows = _time_rows(analysis)
    document = {
        "case": str(analysis.case.path),
        "label": analysis.label,
        "generated_by": f"dsmcparcel {__version__}",
        "dimensions": 3 if g.is_3d else 2,
        "grid": {"nx": g.nx, "ny": g.ny, "nz": g.nz, "width": g.width, "height": g.height, "thickness": g.thickness},
        "cluster_options": asdict(options.clusters),
        "properties": asdict(analysis.properties),
        "summary": summary,
        "times": rows,
        "size_histogram": dict(zip(("counts", "edges"), analysis.clusters.size_histogram(), strict=True)),
        "comparison": {
            "runs": [
                {"label": r.label, "mean_solid_fraction": r.mean_solid_fraction,
                 "relaxation_distance": r.relaxation_distance, "particle_diameter": r.particle_diameter,
                 "n_V": int(np.size(r.sizes)), "d_cl": r.sizes}
                for r in comparison.runs
            ],
            "power_law": comparison.fit.summary() if comparison.fit else None,
            "fig4_time": comparison.common_time,
        },
        "notes": analysis.notes,
        "figures": names,
        "run": _run_span(analysis),
    }  # fmt: skip
    (out / "report.json").write_text(json.dumps(json_safe(document), indent=2, allow_nan=False) + "\n")
    (out / "report.md").write_text(_markdown(analysis, comparison, summary, rows, names, options.clusters,
                                             summary_lines(json_safe(document))))
    return out


def make_report(paths: Sequence[str | Path], options: ReportOptions = ReportOptions()) -> list[Path]:
    """Analyse all cases, then write each one's report; returns the report folders."""
    cases = [open_case(p) for p in paths]
    for case in cases:
        if case.incomplete_note:
            print(case.incomplete_note)
    if options.terminal_velocities and len(options.terminal_velocities) not in (1, len(cases)):
        raise ValueError("give one terminal velocity for all cases or one per case")
    if options.labels and len(options.labels) != len(cases):
        raise ValueError("give one label per case")
    velocities = list(options.terminal_velocities) * (len(cases) if len(options.terminal_velocities) == 1 else 1)
    analyses = [
        analyse_case(
            case, options,
            label=options.labels[i] if options.labels else None,
            terminal_velocity_override=velocities[i] if velocities else None,
        )
        for i, case in enumerate(cases)
    ]  # fmt: skip
    comparison = compare(analyses)
    return [write_report(analysis, comparison, options) for analysis in analyses]
