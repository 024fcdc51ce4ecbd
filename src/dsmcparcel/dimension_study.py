"""2D against 3D at seed 000's 61.3 um conditions (issue 18): how much of the
seed's picture is two-dimensional.

The matrix: the same box in the y-z plane, 60 mm wide and 75 mm high, in
the cells of Fig. 2 and of the campaign (2.5 mm) and at the campaign's 12
parcels per cell and collision time-step limit, run for 200 relaxation
times tau_R and sampled every tau_R/2:

* ``2d-seed1``, ``2d-seed2``: seed 000's one-cell-thick box (24 x 30 cells);
* ``3d``, ``3d-seed2``: the same box 60 mm deep (24 x 24 x 30 cells),
  triply periodic.

Each run's statistics come from its steady window (dsmcparcel.runstats:
batch means, the transient cut by MSER and at least 70 tau_R), the 3D
run's clusters from its y-z sections as in 2D (dsmcparcel.clusters3d).
The comparison is of slip, normalised and relative variance, clustering
degree and d_cl, the mean of the 3D seeds against the mean of the 2D
seeds, each difference with its 95 % interval (the intervals combined in
quadrature).  The normalised
variance compares like for like at equal parcels per cell; the relative
variance var(alpha_p)/mean^2 does not depend on them once clusters form.

    studies/dimension_study.py --np 2      # each run on 2 ranks (resumable)
    studies/dimension_study.py --analyse   # only (re)write the results
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .figures import _figure, _save
from .openfoam import PROJECT_DIR
from .physics import STANDARD_GRAVITY
from .report import json_safe
from .riser import PRESETS, RiserParameters
from .runs import RunSpec, committed_result_path
from .runstats import StatisticsError, analyse_finished_run
from .sweep import SweepError, add_matrix_arguments, interrupted, run_matrix

__all__ = ["STUDY", "dimension_specs", "main", "write_results"]

STUDY = "dimension_study"
RUNS = PROJECT_DIR / "run" / STUDY
RESULTS = PROJECT_DIR / "studies" / "results" / STUDY

WIDTH, HEIGHT, CELL = 0.06, 0.075, 2.5e-3
PARCELS_PER_CELL = 12
MAX_COLLISION_PROBABILITY = 0.2

#: What is compared, by the key of runstats' statistics, and its label
COMPARED = {"slip_velocity": "slip velocity (m/s)", "normalised_variance": "normalised variance",
            "relative_variance": "relative variance var/mean^2", "clustering_degree": "clustering degree",
            "d_cl": "d_cl of V clusters (m)"}


def dimension_specs(relaxation_times: float = 200.0, cell: float = CELL, width: float = WIDTH,
                    height: float = HEIGHT, parcels_per_cell: float = PARCELS_PER_CELL) -> list[RunSpec]:
    """The study's runs: two 2D seeds and two 3D ones, the 3D box as deep as it is wide."""
    if not relaxation_times > 0:
        raise SweepError(f"{STUDY}: the run length must be positive, not {relaxation_times:g} tau_R")
    ny, nz = round(width / cell), round(height / cell)
    if ny < 2 or nz < 2:
        raise SweepError(f"{STUDY}: a {width:g} x {height:g} m box holds fewer than 2 cells of {cell:g} m")
    base = PRESETS["d61um"]
    tau_r = base.terminal_velocity / STANDARD_GRAVITY
    common = dataclasses.replace(
        base, width=width, height=height, ny=ny, nz=nz, parcels=int(round(parcels_per_cell * ny * nz)),
        max_collision_probability=MAX_COLLISION_PROBABILITY,
        end_time=round(relaxation_times * tau_r, 4), write_interval=round(min(10, relaxation_times) * tau_r, 4),
        max_delta_t=min(2e-3, round(tau_r / 10, 6)))
    snapshot = round(tau_r / 2, 5)

    def spec(name: str, nx: int, seed: int) -> RunSpec:
        params: RiserParameters = dataclasses.replace(common, nx=nx, seed=seed,
                                                      parcels=int(round(parcels_per_cell * nx * ny * nz)))
        return RunSpec(name, params, snapshot)

    return [spec("2d-seed1", 1, 1), spec("2d-seed2", 1, 2), spec("3d", ny, 1), spec("3d-seed2", ny, 2)]


def _value(result: dict[str, Any], key: str) -> tuple[float, float]:
    entry = result["statistics"][key]

    def number(name: str) -> float:
        value = entry.get(name)
        return math.nan if value is None else float(value)  # NaN is stored as null

    return number("value"), number("ci95")


def _mean_of(results: Sequence[dict[str, Any]], key: str) -> dict[str, float]:
    """The mean of the seeds' values and its 95 % interval (theirs in quadrature, over their count)."""
    values = np.array([_value(r, key) for r in results])
    return {"value": float(values[:, 0].mean()), "ci95": float(np.sqrt(np.sum(values[:, 1] ** 2)) / len(values))}


def _comparison(per_run: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """The 3D seeds' mean against the 2D seeds', each with its 95 % interval."""
    two_d = [r for name, r in per_run.items() if name.startswith("2d")]
    three_d = [r for name, r in per_run.items() if name.startswith("3d")]
    out: dict[str, Any] = {}
    for key in COMPARED:
        row: dict[str, Any] = {"runs": {name: dict(zip(("value", "ci95"), _value(r, key), strict=True))
                                        for name, r in per_run.items()}}
        if two_d:
            row["2d_mean"] = _mean_of(two_d, key)
        if three_d:
            row["3d_mean"] = _mean_of(three_d, key)
        if two_d and three_d:
            two, three = row["2d_mean"], row["3d_mean"]
            diff, diff_ci = three["value"] - two["value"], math.hypot(three["ci95"], two["ci95"])
            row["3d_minus_2d"] = {"value": diff, "ci95": diff_ci,
                                  "ratio": three["value"] / two["value"] if two["value"] else math.nan,
                                  "significant": bool(abs(diff) > diff_ci)}  # False when either is NaN
        out[key] = row
    return out


def _plot(comparison: dict[str, Any], path: Path) -> Path:
    figure = _figure((1400, 420), 100)
    axes = figure.subplots(1, len(COMPARED))
    for ax, (key, label) in zip(axes, COMPARED.items(), strict=True):
        runs = comparison[key]["runs"]
        names = list(runs)
        ax.errorbar(range(len(names)), [runs[n]["value"] for n in names], yerr=[runs[n]["ci95"] for n in names],
                    fmt="o", capsize=4)
        ax.set_xticks(range(len(names)), names, rotation=30, fontsize=8)
        ax.set_title(label, fontsize=9)
    figure.suptitle("61.3 um, 60 x 75 mm, 2.5 mm cells, 12 parcels a cell: 2D against 3D (95 % intervals)",
                    fontsize=10)
    return _save(figure, path, 100)


def _verdict(comparison: dict[str, Any]) -> list[str]:
    lines = []
    for key, label in COMPARED.items():
        d = comparison[key].get("3d_minus_2d")
        if d is None:
            continue
        two, three = comparison[key]["2d_mean"], comparison[key]["3d_mean"]
        if not (math.isfinite(d["value"]) and math.isfinite(d["ci95"])):
            word = "not measured in both (no V clusters, or too few batches)"
        elif d["significant"]:
            word = "3D above 2D" if d["value"] > 0 else "3D below 2D"
        else:
            word = "no difference beyond the intervals"
        lines.append(f"| {label} | {two['value']:.4g} ± {two['ci95']:.2g} | "
                     f"{three['value']:.4g} ± {three['ci95']:.2g} | "
                     f"{d['value']:+.3g} ± {d['ci95']:.2g} ({d['ratio']:.3g}x) | {word} |")
    return lines


def write_results(specs: Sequence[RunSpec], runs: Path, results: Path,
                  say: Callable[[str], None] = print) -> dict[str, Any]:
    """Analyse the finished runs; write record.json, README.md and the plot into ``results``."""
    per_run: dict[str, dict[str, Any]] = {}
    for spec in specs:
        try:
            analysed = analyse_finished_run(spec, runs / spec.name, committed_result_path(results, spec.name))
        except StatisticsError as error:
            say(f"{STUDY}: {spec.name}: not analysed: {error}")
            continue
        if analysed is not None:
            per_run[spec.name] = analysed
    comparison = _comparison(per_run)
    results.mkdir(parents=True, exist_ok=True)
    figures = [_plot(comparison, results / "dimension_comparison.png").name] if per_run else []
    document = {
        "study": STUDY,
        "runs_finished": sorted(per_run),
        "runs_missing": [s.name for s in specs if s.name not in per_run],
        "comparison": comparison,
        "runs": {name: {"wall_time": r["wall_time"], "window": r["window"], "cells": r["record"]["spec"]["params"]}
                 for name, r in per_run.items()},
        "total_wall_time": sum(r["wall_time"] for r in per_run.values()),
        "figures": figures,
    }
    (results / "record.json").write_text(json.dumps(json_safe(document), indent=1, allow_nan=False) + "\n")
    lines = [
        "# 2D against 3D at 61.3 um (issue 18)", "",
        "Written by `studies/dimension_study.py` (dsmcparcel.dimension_study, whose docstring gives the matrix). "
        "Each run's numbers are in `runs/<name>.json`, with its parameters, seed, commit and wall time.", "",
        f"Runs finished: {', '.join(sorted(per_run)) or 'none'}; missing: "
        f"{', '.join(document['runs_missing']) or 'none'}.", "",
        "| statistic | 2D (mean of the seeds) | 3D (mean of the seeds) | 3D - 2D | verdict |",
        "|---|---|---|---|---|",
        *_verdict(comparison), "",
        "| run | wall time (h) | window (tau_R) |", "|---|---|---|",
        *[f"| {name} | {r['wall_time'] / 3600:.2f} | {r['window']['length_tau_R']:.0f} |"
          for name, r in per_run.items()], "",
        *[f"![{name}]({name})" for name in figures], "",
    ]
    (results / "README.md").write_text("\n".join(lines))
    say(f"{STUDY}: {len(per_run)} of {len(specs)} runs analysed; results in {results}")
    return document


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="studies/dimension_study.py", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--relaxation-times", type=float, default=200.0, help="run length in tau_R (default 200)")
    p.add_argument("--cell", type=float, default=CELL, help=f"cell size [m] (default {CELL:g})")
    p.add_argument("--width", type=float, default=WIDTH, help=f"box width and depth [m] (default {WIDTH:g})")
    p.add_argument("--height", type=float, default=HEIGHT, help=f"box height [m] (default {HEIGHT:g})")
    p.add_argument("--parcels-per-cell", type=float, default=PARCELS_PER_CELL,
                   help=f"parcels per cell (default {PARCELS_PER_CELL})")
    add_matrix_arguments(p, RUNS, RESULTS)
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)

    def say(line: str) -> None:
        print(line, flush=True)

    try:
        specs = dimension_specs(args.relaxation_times, args.cell, args.width, args.height, args.parcels_per_cell)
        if not args.analyse:
            run_matrix(STUDY, specs, args.results, args.runs, ranks=args.ranks, jobs=args.jobs,
                       cheapest_first=args.cheapest_first, only=args.only,
                       progress_interval=args.progress_interval, say=say)
    except KeyboardInterrupt:
        return interrupted(STUDY)
    except (SweepError, ValueError) as error:
        print(error, file=sys.stderr)
        return 2
    write_results(specs, args.runs, args.results, say=say)
    return 0
