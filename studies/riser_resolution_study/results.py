"""Results of the riser's resolution study: per-run statistics, errors per axis, plots, tables.

For each axis the converged value of a statistic is the finest run of the
axis (most parcels per cell, most cells, smallest collision probability,
largest box) or, where its three finest runs show an order (both
differences larger than their statistical uncertainty and of one sign),
the Richardson extrapolation from them.  A run's error against it is split
into the statistical part (the 95 % interval of the difference, from the two
runs' batch-means intervals) and the rest, which is told only where the
difference exceeds the statistical part.  The seed axis has no finest run:
its spread is the run-to-run scatter that the batch-means interval of one
run should cover.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from dsmcparcel.figures import new_figure, save_figure
from dsmcparcel.report import json_safe
from dsmcparcel.runs import RunSpec
from dsmcparcel.runstats import StatisticsError, analyse_finished_run

from .matrix import FIG2_BOX, Setting, base_axis

__all__ = ["STATISTICS", "axis_errors", "cheapest_within", "write_results"]

#: What the study reports, with its label and unit
STATISTICS: dict[str, tuple[str, str]] = {
    "slip_velocity": ("slip velocity", "m/s"),
    "normalised_variance": ("normalised solid-fraction variance", "-"),
    "relative_variance": ("solid-fraction variance / mean^2", "-"),
    "driving_gradient": ("driving pressure gradient", "Pa/m"),
    "clustering_degree": ("clustering degree", "-"),
    "clusters_per_area": ("clusters per area", "1/m2"),
    "d_cl": ("V-cluster width d_cl", "m"),
    "d_cl_common_grid": ("d_cl on 5 mm analysis cells", "m"),
}

#: The analysis cell of d_cl_common_grid: the coarsest run's (20 x 20 cells in the 0.1 m box)
COMMON_ANALYSIS_CELL = 0.005

#: The direction in which each axis is finer
FINER: dict[str, Callable[[float], float]] = {
    "parcels_per_cell": lambda v: v,
    "cells": lambda v: v,
    "max_collision_probability": lambda v: -v,
    "box": lambda v: v,
}

TOLERANCE = 0.05
FLOOR = 1e-3  # errors below this are drawn at it



def _value(stats: dict[str, Any], name: str) -> tuple[float, float]:
    s = stats["statistics"].get(name, {})
    value, ci = s.get("value"), s.get("ci95")
    return (math.nan if value is None else float(value), math.nan if ci is None else float(ci))


def richardson(values: Sequence[float], cis: Sequence[float], ratios: Sequence[float]) -> dict[str, float] | None:
    """Extrapolation from three runs, coarse to fine, refined by ``ratios`` (two) each time.

    Only where both differences exceed their 95 % statistical uncertainty and
    have one sign, and the observed order is positive: else None.
    """
    a, b, c = values
    d1, d2 = b - a, c - b
    u1, u2 = math.hypot(cis[0], cis[1]), math.hypot(cis[1], cis[2])
    if not (abs(d1) > u1 and abs(d2) > u2 and d1 * d2 > 0 and abs(d2) < abs(d1)):
        return None
    r = math.sqrt(ratios[0] * ratios[1])
    order = math.log(abs(d1) / abs(d2)) / math.log(r)
    limit = c + d2 / (ratios[1] ** order - 1)
    return {"order": order, "value": limit}


def axis_errors(along: dict[str, list[str]], per_run: dict[str, dict[str, Any]],
                axis_values: dict[str, dict[str, float]]) -> dict[str, Any]:
    """For each sweep (an axis, or ``<axis>@box2`` around Fig. 2's box) and statistic: the
    converged value and every run's error against it."""
    out: dict[str, Any] = {}
    for axis, names in along.items():
        names = [n for n in names if n in per_run]
        if axis == "seed":
            out[axis] = {}
            for stat in STATISTICS:
                values = np.array([_value(per_run[n], stat)[0] for n in names])
                values = values[np.isfinite(values)]
                cis = np.array([_value(per_run[n], stat)[1] for n in names])
                mean = float(values.mean()) if len(values) else math.nan
                sd = float(values.std(ddof=1)) if len(values) > 1 else math.nan
                out[axis][stat] = {"runs": names, "mean": mean, "sd": sd,
                                   "relative_sd": sd / abs(mean) if mean else math.nan,
                                   "mean_ci95_of_one_run": float(np.nanmean(cis)) if np.isfinite(cis).any() else math.nan}
            continue
        axis_name = axis
        axis = base_axis(axis_name)
        ordered = sorted(names, key=lambda n: FINER[axis](axis_values[n][axis]))
        out[axis_name] = {}
        if not ordered:
            continue
        for stat in STATISTICS:
            vals = [_value(per_run[n], stat) for n in ordered]
            finest_value, finest_ci = vals[-1]
            converged, source, order = finest_value, "finest run", math.nan
            if len(ordered) >= 3:
                xs = [axis_values[n][axis] for n in ordered[-3:]]
                # refinement ratios, coarse over fine either way (the collision probability falls as it refines)
                ratios = [max(abs(xs[1] / xs[0]), abs(xs[0] / xs[1])), max(abs(xs[2] / xs[1]), abs(xs[1] / xs[2]))]
                rich = richardson([v for v, _ in vals[-3:]], [c for _, c in vals[-3:]], ratios)
                if rich is not None:
                    converged, source, order = rich["value"], "Richardson extrapolation", rich["order"]
            rows = []
            for n, (v, ci) in zip(ordered, vals, strict=True):
                diff = v - converged
                stat_part = math.hypot(ci, finest_ci) if n != ordered[-1] else ci
                scale = abs(converged) if converged else math.nan
                rows.append({
                    "run": n, "value": axis_values[n][axis], "statistic": v, "ci95": ci,
                    "error": abs(diff) / scale, "statistical_part": stat_part / scale,
                    "discretisation_part": abs(diff) / scale if abs(diff) > stat_part else None,
                })
            out[axis_name][stat] = {"converged": converged, "source": source, "order": order,
                               "finest_relative_ci95": finest_ci / abs(finest_value) if finest_value else math.nan,
                               "runs": rows}
    return out


def cheapest_within(errors: dict[str, Any], wall: dict[str, float], stat: str,
                    tolerance: float = TOLERANCE) -> dict[str, Any]:
    """Per axis, the cheapest run within ``tolerance`` of the converged value, if the axis can tell."""
    answer: dict[str, Any] = {}
    for axis, by_stat in errors.items():
        if axis == "seed" or stat not in by_stat:
            continue
        entry = by_stat[stat]
        if not entry["finest_relative_ci95"] < tolerance:
            answer[axis] = {"verdict": "undecided", "why": f"the finest run's own 95 % interval is "
                            f"{100 * entry['finest_relative_ci95']:.1f}% of its value"}
            continue
        ok = [r for r in entry["runs"] if r["error"] + r["statistical_part"] <= tolerance]
        if not ok:
            answer[axis] = {"verdict": "not converged", "why": "no run of the axis is within "
                            f"{100 * tolerance:.0f}% of {entry['source']}"}
            continue
        best = min(ok, key=lambda r: wall.get(r["run"], math.inf))
        answer[axis] = {"verdict": "converged", "run": best["run"], "value": best["value"],
                        "error": best["error"], "wall_time": wall.get(best["run"], math.nan)}
    return answer


def cheapest_indistinguishable(errors: dict[str, Any], wall: dict[str, float], stat: str) -> dict[str, Any]:
    """Per axis, the coarsest run that, with every finer one, differs from the finest run by no
    more than the statistical part of the difference: what the axis cannot tell apart at these windows."""
    answer: dict[str, Any] = {}
    for axis, by_stat in errors.items():
        if axis == "seed" or stat not in by_stat:
            continue
        # from the finest run towards the coarsest, as long as each is within its noise of the finest
        ok = []
        for r in reversed(by_stat[stat]["runs"]):
            if r["discretisation_part"] is not None or not math.isfinite(r["error"]):
                break
            ok.append(r)
        if by_stat[stat]["source"] != "finest run":
            ok = []  # an order shows: every run differs from the extrapolation
        if not ok:
            answer[axis] = None
            continue
        best = min(ok, key=lambda r: wall.get(r["run"], math.inf))
        answer[axis] = {"run": best["run"], "value": best["value"], "error": best["error"],
                        "statistical_part": best["statistical_part"], "wall_time": wall.get(best["run"], math.nan)}
    return answer


def _fmt(v: Any, spec: str = ".4g") -> str:
    return "–" if v is None or (isinstance(v, float) and not math.isfinite(v)) else format(v, spec)


def _plot(stat: str, errors: dict[str, Any], wall: dict[str, float], path: Path) -> Path:
    figure = new_figure((760, 520), 100)
    ax = figure.add_subplot()
    label, _ = STATISTICS[stat]
    for axis, by_stat in errors.items():
        if stat not in by_stat:
            continue
        if axis == "seed":
            entry = by_stat[stat]
            if math.isfinite(entry["relative_sd"]):
                ax.axhline(entry["relative_sd"], color="grey", ls=":", label=f"seed spread (1 sd, {len(entry['runs'])} runs)")
            continue
        entry = by_stat[stat]
        # the finest run is the reference of its axis (error 0): only the others are errors
        rows = [r for r in entry["runs"] if math.isfinite(r["error"]) and r["run"] in wall
                and not (entry["source"] == "finest run" and r is entry["runs"][-1])]
        if not rows:
            continue
        x = [wall[r["run"]] for r in rows]
        y = np.array([max(r["error"], FLOOR) for r in rows])
        yerr = np.array([r["statistical_part"] for r in rows])
        ax.errorbar(x, y, yerr=[np.minimum(yerr, y - FLOOR * 0.999), yerr], marker="o", capsize=3,
                    label=f"{axis} (against {entry['source']})")
        for xi, yi, r in zip(x, y, rows, strict=True):
            ax.annotate(f"{r['value']:g}", (xi, yi), textcoords="offset points", xytext=(4, 4), fontsize=7)
    ax.axhline(TOLERANCE, color="k", lw=0.8, ls="--", label="5%")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_ylim(bottom=FLOOR)
    ax.set_title("error bars: the statistical part (95 %)", fontsize=9)
    ax.set_xlabel("wall time of the run (s)")
    ax.set_ylabel(f"relative error of the {label}")
    ax.legend(fontsize=7)
    return save_figure(figure, path, 100)


def write_results(specs: Sequence[RunSpec], along: dict[str, list[str]], runs: Path, results: Path,
                  say: Callable[[str], None] = print) -> dict[str, Any]:
    """Analyse the finished runs and write record.json, README.md and the plots into ``results``."""
    per_run: dict[str, dict[str, Any]] = {}
    for spec in specs:
        try:
            analysed = analyse_finished_run(spec, runs / spec.name, results / "runs" / f"{spec.name}.json")
            if analysed is None:
                continue
            # the same clusters found on one analysis grid for every run: a change of d_cl with the
            # cells is then the model's, not the detection's
            k = max(1, round(COMMON_ANALYSIS_CELL / (spec.params.width / spec.params.ny)))
            common = analysed if k == 1 else analyse_finished_run(
                spec, runs / spec.name, results / "runs" / f"{spec.name}.common-grid.json", coarsen=k)
        except StatisticsError as error:
            say(f"riser_resolution: {spec.name}: not analysed: {error}")
            continue
        analysed["statistics"]["d_cl_common_grid"] = common["statistics"]["d_cl"]
        per_run[spec.name] = analysed
    axis_values = {spec.name: asdict(Setting.of(spec.params)) for spec in specs}
    wall = {n: r["wall_time"] for n, r in per_run.items()}
    errors = axis_errors(along, per_run, axis_values)
    verdicts = {stat: cheapest_within(errors, wall, stat) for stat in STATISTICS}
    alike = {stat: cheapest_indistinguishable(errors, wall, stat) for stat in STATISTICS}
    simulated = {spec.name: spec.params.end_time for spec in specs}
    for by_axis in [*verdicts.values(), *alike.values()]:
        for v in by_axis.values():
            if v and "run" in v:
                v["wall_per_simulated_second"] = v["wall_time"] / simulated[v["run"]]
    results.mkdir(parents=True, exist_ok=True)
    plots = [_plot(stat, errors, wall, results / f"error_{stat}.png").name for stat in STATISTICS]
    document = {
        "study": "riser_resolution",
        "reference": Setting().name,
        "fig2_box_reference": Setting(box=FIG2_BOX).name,
        "runs_finished": sorted(per_run),
        "runs_missing": [s.name for s in specs if s.name not in per_run],
        "axes": along,
        "errors": errors,
        "cheapest_within_5_percent": verdicts,
        "cheapest_within_statistical_error": alike,
        "runs": {n: {k: v for k, v in r.items() if k not in ("series",)} for n, r in per_run.items()},
        "plots": plots,
    }
    (results / "record.json").write_text(json.dumps(json_safe(document), indent=1, allow_nan=False) + "\n")
    (results / "README.md").write_text(_markdown(specs, per_run, errors, verdicts, alike, plots,
                                                 (results / "findings.md").is_file()))
    say(f"riser_resolution: {len(per_run)} of {len(specs)} runs analysed; results in {results}")
    return document


def _markdown(specs: Sequence[RunSpec], per_run: dict[str, dict[str, Any]], errors: dict[str, Any],
              verdicts: dict[str, Any], alike: dict[str, Any], plots: list[str], findings: bool = False) -> str:
    lines = ["# Riser resolution study: error against run time", "",
             *(["What these results show, in words: [findings.md](findings.md).", ""] if findings else []),
             "Made by `studies/riser_resolution.py` (see its docstring and `riser_resolution_study.matrix`); "
             "every number below is in `record.json`, each run's in `runs/<name>.json` with its parameters, "
             "seed, commit and wall time.", "",
             "## Runs", "",
             "| run | parcels | cells | window (s) | window / tau_R | steady (variance, slip) | "
             + " | ".join(STATISTICS[s][0] for s in STATISTICS) + " | wall (s) | parcel-steps/s |",
             "|" + "---|" * (6 + len(STATISTICS) + 2)]
    for spec in specs:
        r = per_run.get(spec.name)
        if r is None:
            lines.append(f"| {spec.name} | {spec.params.parcels} | {spec.params.ny}x{spec.params.nz} | not finished |"
                         + " |" * (3 + len(STATISTICS) + 2))
            continue
        w = r["window"]
        st = w["steady"]
        cells = [f"{_fmt(r['statistics'][s]['value'])} ± {_fmt(r['statistics'][s]['ci95'], '.2g')}" for s in STATISTICS]
        lines.append(f"| {spec.name} | {spec.params.parcels} | {spec.params.ny}x{spec.params.nz} | "
                     f"{w['start']:.2f}-{w['end']:.2f} | {w['length_tau_R']:.0f} | "
                     f"{'yes' if st['normalised_variance']['steady'] else 'no'}, "
                     f"{'yes' if st['slip_velocity']['steady'] else 'no'} | " + " | ".join(cells)
                     + f" | {r['wall_time']:.0f} | {_fmt(r['parcel_steps_per_second'], '.3g')} |")
    lines += ["", "Values are batch means over the steady window (10 batches) with their 95 % intervals.", "",
              "## Errors per axis", "",
              f"Each axis is swept around the reference {Setting().name} (half of Fig. 2's box each way); "
              f"an axis named `<axis>@box{FIG2_BOX}` is swept again around {Setting(box=FIG2_BOX).name}, "
              "Fig. 2's own box at the same cell size.", ""]
    for axis, by_stat in errors.items():
        if axis == "seed":
            lines += ["### seed (run-to-run spread)", "", "| statistic | mean | sd | sd / mean | mean 95 % interval of one run |",
                      "|---|---|---|---|---|"]
            for stat, e in by_stat.items():
                lines.append(f"| {STATISTICS[stat][0]} | {_fmt(e['mean'])} | {_fmt(e['sd'], '.3g')} | "
                             f"{_fmt(e['relative_sd'], '.2%')} | {_fmt(e['mean_ci95_of_one_run'], '.3g')} |")
            lines.append("")
            continue
        if not by_stat:
            continue
        lines += [f"### {axis}", "", "| statistic | against | " + " | ".join(
            f"{r['value']:g}" for r in next(iter(by_stat.values()))["runs"]) + " |",
                  "|---|---|" + "---|" * len(next(iter(by_stat.values()))["runs"])]
        for stat, e in by_stat.items():
            cells = []
            for r in e["runs"]:
                disc = "" if r["discretisation_part"] is None else " (disc.)"
                cells.append(f"{_fmt(r['error'], '.1%')} ± {_fmt(r['statistical_part'], '.1%')}{disc}")
            src = e["source"] + (f", order {e['order']:.2f}" if e["order"] == e["order"] else "")
            lines.append(f"| {STATISTICS[stat][0]} | {src} | " + " | ".join(cells) + " |")
        lines += ["", "Error ± its statistical part (95 %); (disc.) marks a difference larger than the "
                  "statistical part, i.e. a discretisation error that the runs resolve.", ""]
    lines += ["## Cheapest setting within 5 % of converged", "",
              "| statistic | " + " | ".join(a for a in errors if a != "seed") + " |",
              "|---|" + "---|" * len([a for a in errors if a != "seed"])]
    for stat, by_axis in verdicts.items():
        cells = []
        for axis in (a for a in errors if a != "seed"):
            v = by_axis.get(axis, {})
            if v.get("verdict") == "converged":
                cells.append(f"{v['value']:g} ({v['wall_time']:.0f} s, {v['wall_per_simulated_second']:.0f} s "
                             "per simulated s)")
            else:
                cells.append(f"{v.get('verdict', '–')}: {v.get('why', '')}")
        lines.append(f"| {STATISTICS[stat][0]} | " + " | ".join(cells) + " |")
    axes = [a for a in errors if a != "seed"]
    lines += ["", "## Cheapest setting indistinguishable from the finest at these windows", "",
              "The coarsest run of each axis that, with every finer run, differs from the axis's finest run by "
              "no more than the statistical part of the difference (95 %); none where the next coarser run "
              "already differs, or where an order shows (then every run differs from the extrapolation). "
              "Costs are the run's wall time (one core) and that per second of simulated time.", "",
              "| statistic | " + " | ".join(axes) + " |", "|---|" + "---|" * len(axes)]
    for stat, by_axis in alike.items():
        cells = []
        for axis in axes:
            v = by_axis.get(axis)
            cells.append("none" if v is None else
                         f"{v['value']:g} ({_fmt(v['error'], '.0%')} ± {_fmt(v['statistical_part'], '.0%')}, "
                         f"{v['wall_time']:.0f} s, {v['wall_per_simulated_second']:.0f} s per simulated s)")
        lines.append(f"| {STATISTICS[stat][0]} | " + " | ".join(cells) + " |")
    lines += ["", "## Plots", ""] + [f"![{p}]({p})" for p in plots] + [""]
    return "\n".join(lines)
