"""The cluster-size study's results: a table per statistic (grid by filter
width, values with 95 % intervals) and the verdicts on its four questions.

(a) At a fixed filter width, does each statistic converge with the grid?
    The verdict compares the two finest grids run at that width: they agree
    when their difference is within the two intervals combined in quadrature.
    The same at fewer parcels per cell, where two grids were run with them.
(b) How do the converged values depend on b?  A power of b fitted in
    log-log space to the finest grid's values at every b > 0 (the intervals
    as known 1-sigma errors of the logarithm), with its 95 % interval.
(c) As b shrinks, does anything converge without the filter (a cutoff of
    the model's own)?  Verdict (a) of the filter-off runs, per statistic.
(d) The exponent of d_cl and of the correlation lengths against l_R: each
    200 um run against the 61.3 um run of the same cells across, parcels
    per cell and filter width in units of the box (or both off), fitted as
    C l_R^k through the two with the intervals as known errors.

Beside them, the parcels-per-cell axis: a run with fewer parcels per cell
against the PARCELS_PER_CELL run of the same grid and width, statistic by
statistic, within the two intervals combined.

Cluster thresholds are in metres: the cluster finder's smallest cluster and
fewest rows are those of Fig. 2's grid (80 cells across Fig. 2's box, the
d61um preset) scaled to each grid.  The correlation lengths need no
threshold at all.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from dsmcparcel.clusters import metric_options
from dsmcparcel.physics import relaxation_distance
from dsmcparcel.powerlaw import fit_power_law
from dsmcparcel.riser import PRESETS
from dsmcparcel.report import json_safe
from dsmcparcel.runs import RunSpec, committed_result_path, core_time, read_record
from dsmcparcel.runstats import StatisticsError, analyse_finished_run

from .correlation import run_correlation_lengths
from .matrix import PARCELS_PER_CELL, REFERENCE_PARTICLES, STUDY, box_scale, filter_label

#: Fig. 2's grid: the cells across its box whose cluster thresholds are the study's, in metres
THRESHOLD_GRID_CELLS = 80

#: The statistics of the tables: key -> (label, unit)
STATISTICS: dict[str, tuple[str, str]] = {
    "relative_variance": ("var(alpha_p)/mean^2", ""),
    "clustering_degree": ("clustering degree", ""),
    "correlation_length_y": ("correlation length across the flow", "m"),
    "correlation_length_z": ("correlation length along the flow", "m"),
    "d_cl": ("V-cluster width d_cl", "m"),
    "clusters_per_area": ("clusters per area", "1/m^2"),
    "slip_velocity": ("slip velocity", "m/s"),
    "driving_gradient": ("driving pressure gradient", "Pa/m"),
}


def _cells(spec: RunSpec) -> int:
    return spec.params.ny


def _width(spec: RunSpec) -> float | None:
    return getattr(spec.params, "filter_width", None)


def _ppc(spec: RunSpec) -> float:
    return spec.params.parcels / (spec.params.ny * spec.params.nz)


def _particles(spec: RunSpec) -> str:
    """The preset whose particles the run has (by diameter and density)."""
    p = spec.params
    for name, preset in PRESETS.items():
        if preset.diameter == p.diameter and preset.particle_density == p.particle_density:
            return name
    return f"d{p.diameter * 1e6:g}um"


def main_matrix(specs: Sequence[RunSpec]) -> list[RunSpec]:
    """The grid-by-width runs: Fig. 2's particles at PARCELS_PER_CELL."""
    return [s for s in specs if _particles(s) == REFERENCE_PARTICLES and _ppc(s) == PARCELS_PER_CELL]


def analyse_runs(specs: Sequence[RunSpec], runs: Path, results: Path,
                 say: Callable[[str], None] = print) -> dict[str, dict[str, Any]]:
    """Each finished run's statistics (runstats) and correlation lengths, cached beside the results."""
    per_run: dict[str, dict[str, Any]] = {}
    for spec in specs:
        case = runs / spec.name
        try:
            analysed = analyse_finished_run(spec, case, committed_result_path(results, spec.name),
                                            options=metric_options(_cells(spec), THRESHOLD_GRID_CELLS))
            if analysed is None:
                continue
            analysed = dict(analysed)
            cache = results / "runs" / f"{spec.name}.correlation.json"
            analysed["correlation"] = run_correlation_lengths(spec, case, analysed["window"]["start"], cache)
        except StatisticsError as error:
            say(f"{STUDY}: {spec.name}: not analysed: {error}")
            continue
        per_run[spec.name] = analysed
    return per_run


def _value(result: dict[str, Any], key: str) -> tuple[float, float]:
    source = result["correlation"] if key.startswith("correlation_length") else result["statistics"]
    s = source.get(key, {})
    value, ci = s.get("value"), s.get("ci95")
    return (math.nan if value is None else float(value)), (math.nan if ci is None else float(ci))


def agreement(a: tuple[float, float], b: tuple[float, float]) -> dict[str, Any]:
    """Whether two values agree within their 95 % intervals combined in quadrature."""
    difference = a[0] - b[0]
    ci = math.hypot(a[1], b[1])
    known = all(math.isfinite(x) for x in (*a, *b))
    return {"difference": difference, "ci95": ci, "relative": difference / b[0] if b[0] else math.nan,
            "agree": bool(known and abs(difference) <= ci), "known": known}


def convergence_label(width: float | None, parcels_per_cell: float) -> str:
    """The key of a width's verdict (a): its filter label, with the parcels per cell where not the matrix's."""
    label = filter_label(width)
    return label if parcels_per_cell == PARCELS_PER_CELL else f"{label} at {parcels_per_cell:g} parcels per cell"


def grid_groups(specs: Sequence[RunSpec],
                per_run: dict[str, dict[str, Any]]) -> list[tuple[float | None, float, list[RunSpec]]]:
    """The reference particles' runs by (filter width, parcels per cell), each with its runs over the
    grids: every width at PARCELS_PER_CELL, and fewer parcels per cell where two grids finished."""
    reference = [s for s in specs if _particles(s) == REFERENCE_PARTICLES]
    keys = sorted({(_width(s), _ppc(s)) for s in reference},
                  key=lambda g: (g[1] != PARCELS_PER_CELL, -1.0 if g[0] is None else g[0], -g[1]))
    groups = []
    for b, ppc in keys:
        runs = sorted((s for s in reference if _width(s) == b and _ppc(s) == ppc), key=_cells)
        if ppc == PARCELS_PER_CELL or sum(s.name in per_run for s in runs) >= 2:
            groups.append((b, ppc, runs))
    return groups


def convergence(specs: Sequence[RunSpec], per_run: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """Question (a): per filter width and statistic, the two finest grids' agreement: at PARCELS_PER_CELL
    for every width of the matrix, and at fewer parcels per cell where two grids ran with them."""
    out: dict[str, Any] = {}
    for b, ppc, runs in grid_groups(specs, per_run):
        done = [s for s in runs if s.name in per_run]
        entry: dict[str, Any] = {"filter": filter_label(b), "parcels_per_cell": ppc,
                                 "grids": [_cells(s) for s in done]}
        if len(done) >= 2:
            coarse, fine = done[-2], done[-1]
            entry["compared"] = [_cells(coarse), _cells(fine)]
            entry["statistics"] = {key: agreement(_value(per_run[fine.name], key), _value(per_run[coarse.name], key))
                                   for key in STATISTICS}
        out[convergence_label(b, ppc)] = entry
    return out


def width_dependence(specs: Sequence[RunSpec], per_run: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """Question (b): each statistic at the finest grid of every b > 0, fitted as C b^k."""
    finest: dict[float, RunSpec] = {}
    for s in specs:
        b = _width(s)
        if b is not None and s.name in per_run and (b not in finest or _cells(s) > _cells(finest[b])):
            finest[b] = s
    out: dict[str, Any] = {"widths": sorted(finest), "grids": [_cells(finest[b]) for b in sorted(finest)]}
    fits: dict[str, Any] = {}
    for key in STATISTICS:
        points = [(b, *_value(per_run[finest[b].name], key)) for b in sorted(finest)]
        points = [(b, v, ci) for b, v, ci in points if math.isfinite(v) and v > 0 and math.isfinite(ci) and ci > 0]
        if len(points) < 2:
            fits[key] = None
            continue
        x, y, ci = (np.array(c) for c in zip(*points))
        fit = fit_power_law(x, y, ci / 1.96 / y)
        fits[key] = {k: fit.summary()[k] for k in ("exponent", "exponent_ci95_low", "exponent_ci95_high",
                                                    "prefactor", "n_points")}
    out["fits"] = fits
    return out


def parcels_per_cell_axis(specs: Sequence[RunSpec], per_run: dict[str, dict[str, Any]]) -> list[dict[str, Any]]:
    """Each finished run of Fig. 2's particles at other parcels per cell against the
    PARCELS_PER_CELL run of its grid and width."""
    reference = {(_cells(s), _width(s)): s for s in main_matrix(specs) if s.name in per_run}
    out = []
    for s in sorted(specs, key=lambda s: (_cells(s), _width(s) or 0.0, _ppc(s))):
        if _particles(s) != REFERENCE_PARTICLES or _ppc(s) == PARCELS_PER_CELL or s.name not in per_run:
            continue
        ref = reference.get((_cells(s), _width(s)))
        entry: dict[str, Any] = {"run": s.name, "cells": _cells(s), "filter": filter_label(_width(s)),
                                 "parcels_per_cell": _ppc(s), "wall_time": per_run[s.name]["wall_time"],
                                 "reference": ref.name if ref else None}
        if ref is not None:
            entry["reference_wall_time"] = per_run[ref.name]["wall_time"]
            entry["statistics"] = {key: agreement(_value(per_run[s.name], key), _value(per_run[ref.name], key))
                                   for key in STATISTICS}
        out.append(entry)
    return out


def _reference_width(spec: RunSpec) -> float | None:
    """The 61.3 um filter width that is ``spec``'s in units of the box."""
    b = _width(spec)
    return None if b is None else b / box_scale(_particles(spec))


def size_exponents(specs: Sequence[RunSpec], per_run: dict[str, dict[str, Any]]) -> list[dict[str, Any]]:
    """Question (d): each finished run of other particles against its 61.3 um counterpart
    (same cells, parcels per cell and width over box), d_cl and the correlation lengths
    fitted as C l_R^k through the two."""
    reference = {(_cells(s), _ppc(s), _width(s)): s for s in specs
                 if _particles(s) == REFERENCE_PARTICLES and s.name in per_run}
    out = []
    for s in specs:
        if _particles(s) == REFERENCE_PARTICLES or s.name not in per_run:
            continue
        b = _reference_width(s)
        ref = next((r for (n, ppc, w), r in reference.items() if n == _cells(s) and ppc == _ppc(s)
                    and (w is None if b is None else w is not None and math.isclose(w, b, rel_tol=0.02))), None)
        entry: dict[str, Any] = {"run": s.name, "reference": ref.name if ref else None,
                                 "filter": filter_label(_width(s)), "cells": _cells(s)}
        if ref is not None:
            lengths = [relaxation_distance(r.params.terminal_velocity) for r in (ref, s)]
            entry["l_R"] = lengths
            fits: dict[str, Any] = {}
            for key in ("d_cl", "correlation_length_y", "correlation_length_z"):
                values = [_value(per_run[r.name], key) for r in (ref, s)]
                if not all(math.isfinite(v) and v > 0 and math.isfinite(ci) and ci > 0 for v, ci in values):
                    fits[key] = None
                    continue
                fit = fit_power_law(np.array(lengths), np.array([v for v, _ in values]),
                                    np.array([ci / 1.96 / v for v, ci in values]))
                summary = fit.summary()
                fits[key] = {k: summary[k] for k in ("exponent", "exponent_ci95_low", "exponent_ci95_high")}
            entry["fits"] = fits
            entry["velocities"] = {key: dict(zip(("value", "ci95"), _value(per_run[s.name], key)))
                                   for key in ("velocity_V", "velocity_inverse_V")}
        out.append(entry)
    return out


def _fmt(value: float, ci: float) -> str:
    if not math.isfinite(value):
        return "-"
    return f"{value:.4g} ± {ci:.2g}" if math.isfinite(ci) else f"{value:.4g}"


def statistic_tables(specs: Sequence[RunSpec], per_run: dict[str, dict[str, Any]]) -> list[str]:
    """Grid by filter width for each statistic: a row per group of verdict (a)."""
    groups = grid_groups(specs, per_run)
    grids = sorted({_cells(s) for _, _, runs in groups for s in runs})
    lines: list[str] = []
    for key, (label, unit) in STATISTICS.items():
        lines += [f"### {label}" + (f" ({unit})" if unit else ""), "",
                  "| filter | " + " | ".join(f"{n} cells" for n in grids) + " |",
                  "|---|" + "---|" * len(grids)]
        for b, ppc, runs in groups:
            by_cells = {_cells(s): s.name for s in runs}
            cells = [_fmt(*_value(per_run[by_cells[n]], key)) if by_cells.get(n) in per_run else "not run"
                     for n in grids]
            lines.append(f"| {convergence_label(b, ppc)} | " + " | ".join(cells) + " |")
        lines.append("")
    return lines


def _ranks(record: dict[str, Any]) -> str:
    """The ranks the run's segments ran on, e.g. "1, 2" for one resumed decomposed."""
    return ", ".join(str(r) for r in sorted({s["ranks"] for s in record["segments"]}))


def _ppc_lines(axis: list[dict[str, Any]]) -> list[str]:
    lines = ["## Fewer parcels per cell", "",
             f"Each run against the {PARCELS_PER_CELL:g}-parcel-per-cell run of its grid and filter width:", ""]
    if not axis:
        return lines + ["- none run yet (`--parcels-per-cell`)", ""]
    for e in axis:
        head = f"- {e['run']} ({e['wall_time'] / 3600:.2f} h"
        if "statistics" not in e:
            lines.append(head + f"): its {PARCELS_PER_CELL:g}-parcel run is not finished")
            continue
        agree = [STATISTICS[k][0] for k, a in e["statistics"].items() if a["agree"]]
        differ = [f"{STATISTICS[k][0]} ({100 * a['relative']:+.0f} %)" for k, a in e["statistics"].items()
                  if a["known"] and not a["agree"]]
        lines.append(head + f" against {e['reference_wall_time'] / 3600:.2f} h): agree: {', '.join(agree) or 'none'}; "
                     f"differ: {', '.join(differ) or 'none'}")
    return lines + [""]


def _size_lines(sizes: list[dict[str, Any]]) -> list[str]:
    if not sizes:
        return ["**(d) The exponent against l_R:** pending: no run of the 200 um particles has finished "
                "(`--particles d200um`).", ""]
    lines = ["**(d) The exponent against l_R:** each run of other particles with its 61.3 um counterpart "
             "(the same cells, parcels per cell and filter width in units of the box), C l_R^k through the two:", ""]
    for e in sizes:
        if e["reference"] is None:
            lines.append(f"- {e['run']}: its 61.3 um counterpart is not finished")
            continue
        parts = [f"{STATISTICS[k][0]} k = {f['exponent']:.2f} [{f['exponent_ci95_low']:.2f}, "
                 f"{f['exponent_ci95_high']:.2f}]" for k, f in e["fits"].items() if f is not None]
        v = e["velocities"]
        lines.append(f"- {e['run']} against {e['reference']}: {'; '.join(parts) or 'no size known'}; "
                     f"V clusters {_fmt(v['velocity_V']['value'], v['velocity_V']['ci95'])} m/s, inverse V "
                     f"{_fmt(v['velocity_inverse_V']['value'], v['velocity_inverse_V']['ci95'])} m/s")
    return lines + [""]


def _verdicts(converged: dict[str, Any], widths: dict[str, Any], sizes: list[dict[str, Any]]) -> list[str]:
    lines = ["## Verdicts", "", "**(a) Does each statistic converge with the grid at a fixed b?** "
             "The two finest grids run at each width, their difference against the two intervals combined:", ""]
    for label, entry in converged.items():
        if "statistics" not in entry:
            lines.append(f"- {label}: {len(entry['grids'])} grid(s) finished ({entry['grids']}): not yet two")
            continue
        agree = [STATISTICS[k][0] for k, a in entry["statistics"].items() if a["agree"]]
        differ = [f"{STATISTICS[k][0]} ({100 * a['relative']:+.0f} %)" for k, a in entry["statistics"].items()
                  if a["known"] and not a["agree"]]
        lines.append(f"- {label}, {entry['compared'][0]} against {entry['compared'][1]} cells: agree: "
                     f"{', '.join(agree) or 'none'}; differ: {', '.join(differ) or 'none'}")
    lines += ["", "**(b) How do the converged values depend on b?** The finest grid's value at each b > 0, "
              "fitted as C b^k:", ""]
    fits = {k: f for k, f in widths["fits"].items() if f is not None}
    if not fits:
        lines.append(f"- pending: fewer than two filter widths have a finished run ({widths['widths']})")
    for key, f in fits.items():
        unsettled = [label for label, entry in converged.items()
                     if entry["filter"] != "none" and entry["parcels_per_cell"] == PARCELS_PER_CELL
                     and not entry.get("statistics", {}).get(key, {}).get("agree", False)]
        caveat = (f"; provisional: not converged with the grid at {', '.join(unsettled)}" if unsettled
                  else "; each width converged with the grid")
        lines.append(f"- {STATISTICS[key][0]}: k = {f['exponent']:.2f} "
                     f"[{f['exponent_ci95_low']:.2f}, {f['exponent_ci95_high']:.2f}] over {f['n_points']} widths, "
                     f"at {', '.join(map(str, widths['grids']))} cells{caveat}")
    off = converged.get("none", {})
    lines += ["", "**(c) Does anything converge without the filter (a cutoff of the model's own)?** "
              "Verdict (a) of the filter-off runs: "
              + ("; ".join(f"{STATISTICS[k][0]} {'converges' if a['agree'] else 'does not'}"
                           for k, a in off.get("statistics", {}).items()) or "pending: fewer than two grids"),
              "", *_size_lines(sizes)]
    return lines


def write_results(specs: Sequence[RunSpec], runs: Path, results: Path,
                  say: Callable[[str], None] = print) -> dict[str, Any]:
    """Analyse the finished runs; write record.json and README.md into ``results``."""
    per_run = analyse_runs(specs, runs, results, say)
    grid_by_width = main_matrix(specs)
    converged = convergence(specs, per_run)
    widths = width_dependence(grid_by_width, per_run)
    axis = parcels_per_cell_axis(specs, per_run)
    sizes = size_exponents(specs, per_run)
    results.mkdir(parents=True, exist_ok=True)
    document = {
        "study": STUDY,
        "runs_finished": sorted(per_run),
        "runs_missing": [s.name for s in specs if s.name not in per_run],
        "values": {name: {key: dict(zip(("value", "ci95"), _value(r, key))) for key in STATISTICS}
                   for name, r in per_run.items()},
        "convergence": converged,
        "width_dependence": widths,
        "parcels_per_cell_axis": axis,
        "size_exponents": sizes,
        "runs": {name: {"wall_time": r["wall_time"], "window": r["window"],
                        "params": r["record"]["spec"]["params"]} for name, r in per_run.items()},
        "total_wall_time": sum(r["wall_time"] for r in per_run.values()),
        "total_core_time": sum(core_time(r["record"]) for r in per_run.values()),
    }
    (results / "record.json").write_text(json.dumps(json_safe(document), indent=1, allow_nan=False) + "\n")
    lines = [
        "# What sets a cluster's size: grid, filter width or particles", "",
        *(["What these results show, in words: [findings.md](findings.md).", ""]
          if (results / "findings.md").is_file() else []),
        "Written by `studies/cluster_size.py` (the matrix and the box: `studies/cluster_size_study/matrix.py`; "
        "the analysis: `studies/cluster_size_study/results.py`). Each run's numbers are in `runs/<name>.json` "
        "with its parameters, seed, commit and wall time. Values are batch means over each run's steady window "
        "with their 95 % intervals.", "",
        f"Runs finished: {len(per_run)} of {len(specs)}; missing: {', '.join(document['runs_missing']) or 'none'}.",
        "", *_verdicts(converged, widths, sizes), *_ppc_lines(axis),
        f"## Tables (61.3 um, {PARCELS_PER_CELL:g} parcels per cell unless a row says)", "",
        *statistic_tables(specs, per_run),
        "## Runs", "",
        f"{len(per_run)} runs: {document['total_wall_time'] / 3600:.2f} h of wall time, "
        f"{document['total_core_time'] / 3600:.2f} h of core time (wall time times ranks).", "",
        "| run | cells | filter | parcels | window (tau_R) | ranks | wall time (h) | core time (h) |",
        "|---|---|---|---|---|---|---|---|",
        *[f"| {s.name} | {_cells(s)} | {filter_label(_width(s))} | {s.params.parcels} | "
          f"{per_run[s.name]['window']['length_tau_R']:.0f} | "
          f"{_ranks(per_run[s.name]['record'])} | "
          f"{per_run[s.name]['wall_time'] / 3600:.2f} | {core_time(per_run[s.name]['record']) / 3600:.2f} |"
          for s in specs if s.name in per_run], "",
    ]
    (results / "README.md").write_text("\n".join(lines))
    say(f"{STUDY}: {len(per_run)} of {len(specs)} runs analysed; results in {results}")
    return document
