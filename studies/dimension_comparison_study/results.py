"""The 2D-against-3D study's results.

Each run's statistics come from its steady window (dsmcparcel.runstats:
batch means, the transient cut by MSER and at least 70 tau_R), the 3D
run's clusters from its y-z sections as in 2D (dsmcparcel.clusters3d).
The comparison is of slip, normalised and relative variance, clustering
degree and d_cl, the mean of the 3D seeds against the mean of the 2D
seeds, each difference with its 95 % interval (the intervals combined in
quadrature).  The normalised
variance compares like for like at equal parcels per cell; the relative
variance var(alpha_p)/mean^2 does not depend on them once clusters form.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from dsmcparcel.figures import new_figure, save_figure
from dsmcparcel.report import json_safe
from dsmcparcel.runs import RunSpec, committed_result_path
from dsmcparcel.runstats import StatisticsError, analyse_finished_run

from .matrix import STUDY

__all__ = ["COMPARED", "write_results"]

#: What is compared, by the key of runstats' statistics, and its label
COMPARED = {"slip_velocity": "slip velocity (m/s)", "normalised_variance": "normalised variance",
            "relative_variance": "relative variance var/mean^2", "clustering_degree": "clustering degree",
            "d_cl": "d_cl of V clusters (m)"}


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
    figure = new_figure((1400, 420), 100)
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
    return save_figure(figure, path, 100)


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
        "# 2D against 3D at 61.3 um", "",
        *(["What these results show, in words: [findings.md](findings.md).", ""]
          if (results / "findings.md").is_file() else []),
        "Written by `studies/dimension_study.py` (dimension_comparison_study.matrix, whose docstring gives the matrix). "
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
