"""The cluster-size study's results: a table per statistic (grid by filter
width, values with 95 % intervals) and the verdicts on its four questions.

(a) At a fixed filter width, does each statistic converge with the grid?
    The verdict compares the two finest grids run at that width: they agree
    when their difference is within the two intervals combined in quadrature.
(b) How do the converged values depend on b?  A power of b fitted in
    log-log space to the finest grid's values at every b > 0 (the intervals
    as known 1-sigma errors of the logarithm), with its 95 % interval.
(c) As b shrinks, does anything converge without the filter (a cutoff of
    the model's own)?  Verdict (a) of the filter-off runs, per statistic.
(d) The exponent of d_cl and of the correlation lengths against l_R needs
    the 200 um runs at the selected width; until they are in, it is pending.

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
from dsmcparcel.powerlaw import fit_power_law
from dsmcparcel.report import json_safe
from dsmcparcel.runs import RunSpec, committed_result_path, read_record
from dsmcparcel.runstats import StatisticsError, analyse_finished_run

from .correlation import run_correlation_lengths
from .matrix import STUDY, filter_label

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


def convergence(specs: Sequence[RunSpec], per_run: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """Question (a): per filter width and statistic, the two finest grids' agreement."""
    out: dict[str, Any] = {}
    for b in sorted({_width(s) for s in specs}, key=lambda w: -1.0 if w is None else w):
        done = sorted((s for s in specs if _width(s) == b and s.name in per_run), key=_cells)
        entry: dict[str, Any] = {"grids": [_cells(s) for s in done]}
        if len(done) >= 2:
            coarse, fine = done[-2], done[-1]
            entry["compared"] = [_cells(coarse), _cells(fine)]
            entry["statistics"] = {key: agreement(_value(per_run[fine.name], key), _value(per_run[coarse.name], key))
                                   for key in STATISTICS}
        out[filter_label(b)] = entry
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


def _fmt(value: float, ci: float) -> str:
    if not math.isfinite(value):
        return "-"
    return f"{value:.4g} ± {ci:.2g}" if math.isfinite(ci) else f"{value:.4g}"


def _tables(specs: Sequence[RunSpec], per_run: dict[str, dict[str, Any]]) -> list[str]:
    grids = sorted({_cells(s) for s in specs})
    widths = sorted({_width(s) for s in specs}, key=lambda w: -1.0 if w is None else w)
    by = {(_cells(s), _width(s)): s.name for s in specs}
    lines: list[str] = []
    for key, (label, unit) in STATISTICS.items():
        lines += [f"### {label}" + (f" ({unit})" if unit else ""), "",
                  "| filter | " + " | ".join(f"{n} cells" for n in grids) + " |",
                  "|---|" + "---|" * len(grids)]
        for b in widths:
            cells = []
            for n in grids:
                name = by.get((n, b))
                cells.append(_fmt(*_value(per_run[name], key)) if name in per_run else "not run")
            lines.append(f"| {filter_label(b)} | " + " | ".join(cells) + " |")
        lines.append("")
    return lines


def _verdicts(converged: dict[str, Any], widths: dict[str, Any]) -> list[str]:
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
        unsettled = [label for label, entry in converged.items() if label != "none"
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
              "", "**(d) The exponent against l_R:** pending: the 200 um runs at the selected width.", ""]
    return lines


def write_results(specs: Sequence[RunSpec], runs: Path, results: Path,
                  say: Callable[[str], None] = print) -> dict[str, Any]:
    """Analyse the finished runs; write record.json and README.md into ``results``."""
    per_run = analyse_runs(specs, runs, results, say)
    converged = convergence(specs, per_run)
    widths = width_dependence(specs, per_run)
    results.mkdir(parents=True, exist_ok=True)
    document = {
        "study": STUDY,
        "runs_finished": sorted(per_run),
        "runs_missing": [s.name for s in specs if s.name not in per_run],
        "values": {name: {key: dict(zip(("value", "ci95"), _value(r, key))) for key in STATISTICS}
                   for name, r in per_run.items()},
        "convergence": converged,
        "width_dependence": widths,
        "runs": {name: {"wall_time": r["wall_time"], "window": r["window"],
                        "params": r["record"]["spec"]["params"]} for name, r in per_run.items()},
        "total_wall_time": sum(r["wall_time"] for r in per_run.values()),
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
        "", *_verdicts(converged, widths), "## Tables", "", *_tables(specs, per_run),
        "## Runs", "", "| run | cells | filter | parcels | window (tau_R) | wall time (h) |", "|---|---|---|---|---|---|",
        *[f"| {s.name} | {_cells(s)} | {filter_label(_width(s))} | {s.params.parcels} | "
          f"{per_run[s.name]['window']['length_tau_R']:.0f} | {per_run[s.name]['wall_time'] / 3600:.2f} |"
          for s in specs if s.name in per_run], "",
    ]
    (results / "README.md").write_text("\n".join(lines))
    say(f"{STUDY}: {len(per_run)} of {len(specs)} runs analysed; results in {results}")
    return document
