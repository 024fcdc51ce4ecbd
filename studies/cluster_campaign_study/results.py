"""Results of the cluster campaign: Figs. 5 and 6 with the fitted exponent, the
grid variants, V against inverse-V velocities, slip against clustering
degree, and every run's cost.

Each run is one point: its V-cluster width as the geometric mean over the
steady window (the batch mean of ln d_cl, 10 batches) with its 95 %
interval, and the median and 10-90 % range of all its V clusters for
Tanaka et al.'s ranges.  The exponent k of d_cl = C l_R^k is the weighted
least-squares line in log-log through the runs at the reference grid, with
the scatter between runs estimated from the residuals (runs at different
solid fractions scatter about the law), so its interval covers both.

Cluster thresholds are in cells by default (``ClusterOptions``: at least 4
cells, at least 3 rows for a shape).  For the grid variants the clusters are
found a second time with the same thresholds in metres, i.e. scaled to the
reference grid's cell (4 reference cells of area, 3 reference rows), so a
change of d_cl with the grid can be told apart from a change of what the
detection drops.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from dsmcparcel.clusters import metric_options
from dsmcparcel.figures import new_figure, save_figure
from dsmcparcel.powerlaw import fit_power_law
from dsmcparcel.report import json_safe
from dsmcparcel.runs import RunSpec
from dsmcparcel.runstats import StatisticsError, analyse_finished_run

from .matrix import REFERENCE_CELLS, SIZES, CampaignRun, relaxation_distance_of, terminal_velocity_of

__all__ = ["power_law_of", "v_minus_inverse_v", "write_results"]

TANAKA_EXPONENT = 0.5
COLOURS = {"d61um": "tab:blue", "d200um": "tab:red", "d500um": "tab:green"}


def _point(result: dict[str, Any]) -> tuple[float, float]:
    """(geometric mean d_cl, sigma of its log) of one run, from the batch mean of ln d_cl."""
    s = result["statistics"]["log_d_cl"]
    value, ci = s.get("value"), s.get("ci95")
    if value is None or ci is None:
        return math.nan, math.nan
    return math.exp(value), ci / 1.96


def power_law_of(points: Sequence[tuple[float, float, float]]) -> dict[str, Any] | None:
    """Fit d_cl = C l_R^k to (l_R, d_cl, sigma of ln d_cl) points; None when too few.

    With three or more points the scatter comes from the residuals; with two,
    from the points' own intervals (absolute sigma).
    """
    pts = [(l, d, s) for l, d, s in points if all(math.isfinite(v) and v > 0 for v in (l, d, s))]
    if len({l for l, _, _ in pts}) < 2:
        return None
    x, y, sigma = (np.array(v) for v in zip(*pts, strict=True))
    fit = fit_power_law(x, y, sigma, absolute_sigma=len(pts) < 3)
    summary = fit.summary()
    summary["points"] = len(pts)
    summary["seed_exponent_inside_ci95"] = bool(fit.exponent_ci95[0] <= TANAKA_EXPONENT <= fit.exponent_ci95[1])
    return summary


def _analyse(specs: Sequence[RunSpec], runs: dict[str, CampaignRun], runs_dir: Path, results: Path,
             say: Callable[[str], None]) -> tuple[dict[str, Any], dict[str, Any], dict[str, Any]]:
    """Every finished run's statistics; for the grid variants and the reference-grid runs beside
    them, the same with the thresholds in metres and on the coarsest variant's analysis grid."""
    per_run: dict[str, Any] = {}
    metric: dict[str, Any] = {}
    common: dict[str, Any] = {}
    coarsest: dict[tuple[str, float], int] = {}
    for run in runs.values():
        if run.is_variant and not run.is_box_variant:
            key = (run.size, run.solid_fraction)
            coarsest[key] = min(coarsest.get(key, run.reference), run.cells)
    for spec in specs:
        run = runs[spec.name]
        try:
            r = analyse_finished_run(spec, runs_dir / spec.name, results / "runs" / f"{spec.name}.json")
            if r is None:
                continue
            per_run[spec.name] = r
            if run.is_variant:
                m = analyse_finished_run(spec, runs_dir / spec.name, results / "runs" / f"{spec.name}.metric.json",
                                         options=metric_options(run.cells, run.reference))
                if m is not None:
                    metric[spec.name] = m
            target = None if run.is_box_variant else coarsest.get((run.size, run.solid_fraction))
            if target is not None:
                k = run.cells // target
                common[spec.name] = r if k == 1 else analyse_finished_run(
                    spec, runs_dir / spec.name, results / "runs" / f"{spec.name}.common-grid.json", coarsen=k)
        except StatisticsError as error:
            say(f"cluster_campaign: {spec.name}: not analysed: {error}")
    return per_run, metric, common


def _fmt(v: Any, spec: str = ".3g") -> str:
    return "–" if v is None or (isinstance(v, float) and not math.isfinite(v)) else format(v, spec)


def _pm(s: dict[str, Any], spec: str = ".3g") -> str:
    return f"{_fmt(s.get('value'), spec)} ± {_fmt(s.get('ci95'), '.2g')}"


def _valid(r: dict[str, Any]) -> bool:
    """Inside the model: no cell clipped at alphacMin in the steady window."""
    return r.get("clipped_steps", 0) == 0


def _log_axes_or_note(ax: Any, has_points: bool) -> bool:
    """Log-log axes for the points, or a note where there are none (log axes need data)."""
    if has_points:
        ax.set_xscale("log")
        ax.set_yscale("log")
    else:
        ax.text(0.5, 0.5, "no run with V clusters yet", transform=ax.transAxes, ha="center")
    return has_points


def _fig5(runs: dict[str, CampaignRun], per_run: dict[str, Any], path: Path) -> Path:
    figure = new_figure((800, 560), 100)
    ax = figure.add_subplot()
    for size in SIZES:
        rows = sorted((runs[n].solid_fraction, r) for n, r in per_run.items()
                      if runs[n].size == size and not runs[n].is_variant and not runs[n].is_box_variant)
        rows = [(a, r) for a, r in rows if r["d_cl_distribution"]["n_V"] > 0]
        if not rows:
            continue
        a = np.array([x for x, _ in rows])
        med = np.array([r["d_cl_distribution"]["median"] for _, r in rows]) * 1e3
        lo = np.array([r["d_cl_distribution"]["p10"] for _, r in rows]) * 1e3
        hi = np.array([r["d_cl_distribution"]["p90"] for _, r in rows]) * 1e3
        ax.errorbar(a, med, yerr=[med - lo, hi - med], fmt="o-", capsize=4, color=COLOURS[size],
                    label=f"{size}: median, 10-90 %")
        for x, (_, r) in zip(a, rows, strict=True):
            if not _valid(r):
                ax.plot([x], [r["d_cl_distribution"]["median"] * 1e3], "x", color="k", ms=10)
    if _log_axes_or_note(ax, bool(ax.lines)):
        ax.legend(fontsize=8)
    ax.set_xlabel(r"mean solid volume fraction $\bar\alpha_p$")
    ax.set_ylabel(r"V-cluster width $d_{cl}$ (mm)")
    ax.set_title("Fig. 5 (x: clipped at alphacMin, outside the model)", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    return save_figure(figure, path, 100)


def _fig6(runs: dict[str, CampaignRun], per_run: dict[str, Any], fit: dict[str, Any] | None, path: Path) -> Path:
    figure = new_figure((800, 560), 100)
    ax = figure.add_subplot()
    xs = []
    for name, r in per_run.items():
        run = runs[name]
        if run.is_variant or run.is_box_variant:
            continue
        d, sigma = _point(r)
        if not math.isfinite(d):
            continue
        l_r = relaxation_distance_of(run.size)
        xs.append(l_r)
        jitter = l_r * (1 + 0.08 * math.log(run.solid_fraction / 0.004))
        ax.errorbar([jitter], [d], yerr=[[d - d * math.exp(-1.96 * sigma)], [d * math.exp(1.96 * sigma) - d]],
                    fmt="o", color=COLOURS[run.size], capsize=3, mfc="white" if not _valid(r) else COLOURS[run.size])
        dist = r["d_cl_distribution"]
        ax.vlines(jitter, dist["p10"], dist["p90"], color=COLOURS[run.size], alpha=0.25, lw=6)
    if xs:
        x = np.geomspace(min(xs) / 1.5, max(xs) * 1.5, 50)
        if fit is not None:
            k, c = fit["exponent"], fit["prefactor"]
            ax.plot(x, c * x**k, "k-", label=f"fit: k = {k:.2f} (95 %: {fit['exponent_ci95_low']:.2f} to "
                                             f"{fit['exponent_ci95_high']:.2f})")
            mid = math.exp(np.mean(np.log(xs)))
            ax.plot(x, c * mid**k * (x / mid) ** TANAKA_EXPONENT, "k:", label="slope 0.5 (Tanaka et al.)")
    for size, colour in COLOURS.items():
        ax.plot([], [], "o", color=colour, label=size)
    _log_axes_or_note(ax, bool(xs))
    ax.set_xlabel(r"relaxation distance $l_R = v_t^2/g$ (m)")
    ax.set_ylabel(r"V-cluster width $d_{cl}$ (m): geometric mean, 95 %; band 10-90 %")
    ax.set_title("Fig. 6 (solid fractions spread left to right; open: clipped)", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return save_figure(figure, path, 100)


def v_minus_inverse_v(runs: dict[str, CampaignRun], per_run: dict[str, Any]) -> dict[str, Any]:
    """Fig. 3's question in one number: each run's V minus inverse-V mean vertical velocity (both
    taken relative to the box mean, which cancels) with the hypotenuse of their 95 % intervals,
    and the inverse-variance weighted mean over the runs, in m/s and in units of each size's v_t.
    Tanaka et al.'s V clusters move down or slowly up and their inverse-V ones up fast: a
    negative difference."""
    rows: dict[str, dict[str, float]] = {}
    for name, r in per_run.items():
        v, inv = r["statistics"]["velocity_V_relative"], r["statistics"]["velocity_inverse_V_relative"]
        if None in (v.get("value"), inv.get("value"), v.get("ci95"), inv.get("ci95")):
            continue
        ci = math.hypot(v["ci95"], inv["ci95"])
        if not ci > 0:
            continue
        v_t = terminal_velocity_of(runs[name].size)
        rows[name] = {"difference": v["value"] - inv["value"], "ci95": ci,
                      "difference_over_v_t": (v["value"] - inv["value"]) / v_t, "ci95_over_v_t": ci / v_t}

    def pooled(key: str, ci_key: str) -> dict[str, float] | None:
        if not rows:
            return None
        w = np.array([1 / (row[ci_key] / 1.96) ** 2 for row in rows.values()])
        d = np.array([row[key] for row in rows.values()])
        return {"value": float(np.sum(w * d) / np.sum(w)), "ci95": float(1.96 / math.sqrt(np.sum(w)))}

    return {"runs": rows, "pooled": pooled("difference", "ci95"),
            "pooled_over_v_t": pooled("difference_over_v_t", "ci95_over_v_t"),
            "runs_V_slower_beyond_interval": sorted(n for n, row in rows.items() if row["difference"] < -row["ci95"]),
            "runs_V_faster_beyond_interval": sorted(n for n, row in rows.items() if row["difference"] > row["ci95"])}


def _velocities(runs: dict[str, CampaignRun], per_run: dict[str, Any], path: Path) -> Path:
    figure = new_figure((900, 500), 100)
    ax = figure.add_subplot()
    names = [n for n in sorted(per_run, key=lambda n: (list(SIZES).index(runs[n].size), runs[n].solid_fraction,
                                                        runs[n].cells))]
    labelled: set[str] = set()
    for i, name in enumerate(names):
        s = per_run[name]["statistics"]
        for shape, key, dx, colour in (("V", "velocity_V_relative", -0.15, "tab:green"),
                                       ("inverse V", "velocity_inverse_V_relative", 0.15, "tab:orange")):
            v, ci = s[key].get("value"), s[key].get("ci95")
            if v is None:
                continue
            ax.errorbar([i + dx], [v], yerr=[ci or 0], fmt="o", color=colour, capsize=3,
                        label=None if shape in labelled else shape)
            labelled.add(shape)
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xticks(range(len(names)), names, rotation=60, ha="right", fontsize=7)
    ax.set_ylabel("cluster vertical particle velocity\nminus the box mean (m/s), 95 %")
    ax.set_title("Fig. 3: V against inverse-V clusters", fontsize=9)
    if labelled:
        ax.legend(fontsize=8)
    return save_figure(figure, path, 100)


def _slip(runs: dict[str, CampaignRun], per_run: dict[str, Any], path: Path) -> Path:
    figure = new_figure((800, 560), 100)
    ax = figure.add_subplot()
    for name, r in per_run.items():
        s = r["statistics"]
        x, y = s["clustering_degree"], s["slip_velocity"]
        v_t = terminal_velocity_of(runs[name].size)
        if x.get("value") is None or y.get("value") is None:
            continue
        ax.errorbar([x["value"]], [-y["value"] / v_t], xerr=[x.get("ci95") or 0], yerr=[(y.get("ci95") or 0) / v_t],
                    fmt="s" if runs[name].is_variant else "D" if runs[name].is_box_variant else "o",
                    color=COLOURS[runs[name].size], capsize=3)
    for size, colour in COLOURS.items():
        ax.plot([], [], "o", color=colour, label=size)
    ax.axhline(1, color="k", lw=0.6, ls=":")
    ax.set_xlabel("clustering degree (share of the solids in clusters)")
    ax.set_ylabel(r"slip velocity / $v_t$ (steady-window mean, 95 %)")
    ax.set_title("slip against clustering degree (squares: grid variants, diamonds: box variants)", fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return save_figure(figure, path, 100)


def _points(names: Sequence[str], source: dict[str, Any],
            runs: dict[str, CampaignRun]) -> list[tuple[float, float, float]]:
    """(l_R, d_cl, sigma of ln d_cl) of the named runs that ``source`` has."""
    out = []
    for n in names:
        if n in source:
            d, s = _point(source[n])
            out.append((relaxation_distance_of(runs[n].size), d, s))
    return out


def _reference_fits(runs: dict[str, CampaignRun], per_run: dict[str, Any]) -> dict[str, Any]:
    """The power laws on the reference grid in each size's own box: over every valid run (no cell
    clipped at alphacMin), over every run, and over the valid runs of each mean solid fraction."""
    reference = [n for n in per_run if not runs[n].is_variant and not runs[n].is_box_variant]
    valid = [n for n in reference if _valid(per_run[n])]
    fits: dict[str, Any] = {
        "reference grid, every valid run": power_law_of(_points(valid, per_run, runs)),
        "reference grid, every run": power_law_of(_points(reference, per_run, runs)),
    }
    for alpha in sorted({runs[n].solid_fraction for n in reference}):
        fits[f"reference grid, alpha {alpha:g}"] = power_law_of(
            _points([n for n in valid if runs[n].solid_fraction == alpha], per_run, runs))
    return fits


def write_results(specs: Sequence[RunSpec], runs: dict[str, CampaignRun], runs_dir: Path, results: Path,
                  say: Callable[[str], None] = print) -> dict[str, Any]:
    """Analyse the finished runs and write record.json, README.md and the figures into ``results``."""
    per_run, metric, common = _analyse(specs, runs, runs_dir, results, say)
    results.mkdir(parents=True, exist_ok=True)

    in_own_box = {n: r for n, r in per_run.items() if not runs[n].is_box_variant}
    main_cells = next(iter(runs.values())).reference if runs else REFERENCE_CELLS
    fits: dict[str, Any] = _reference_fits(runs, per_run)
    variant_cells = sorted({runs[n].cells for n in in_own_box if runs[n].is_variant})
    variant_sizes = sorted({runs[n].size for n in in_own_box if runs[n].is_variant})
    for cells in [main_cells, *variant_cells]:
        names = [n for n in in_own_box if runs[n].cells == cells and runs[n].size in variant_sizes
                 and any(runs[m].is_variant and runs[m].solid_fraction == runs[n].solid_fraction
                         for m in in_own_box)]
        fits[f"{cells} x {cells} cells (thresholds in cells)"] = power_law_of(_points(names, per_run, runs))
        src = per_run if cells == main_cells else metric
        fits[f"{cells} x {cells} cells (thresholds in metres)"] = power_law_of(_points(names, src, runs))
        fits[f"{cells} x {cells} cells (analysed on the coarsest variant's grid)"] = power_law_of(
            _points(names, common, runs))

    figures = [
        _fig5(runs, per_run, results / "fig5_size_vs_solid_fraction.png").name,
        _fig6(runs, per_run, fits["reference grid, every valid run"],
              results / "fig6_size_vs_relaxation_distance.png").name,
        _velocities(runs, per_run, results / "fig3_V_inverse_V_velocities.png").name,
        _slip(runs, per_run, results / "slip_vs_clustering_degree.png").name,
    ]
    total_wall = sum(r["wall_time"] for r in per_run.values())
    boxes = _box_comparison(runs, per_run)
    grids = _grid_dependence(runs, per_run, common)
    velocities = v_minus_inverse_v(runs, per_run)
    document = {
        "study": "cluster_campaign",
        "runs_finished": sorted(per_run),
        "runs_missing": [s.name for s in specs if s.name not in per_run],
        "power_laws": fits,
        "box_variants": boxes,
        "grid_dependence": grids,
        "V_minus_inverse_V": velocities,
        "total_wall_time": total_wall,
        "runs": {n: {"size": runs[n].size, "solid_fraction": runs[n].solid_fraction, "cells": runs[n].cells,
                     "relaxation_distance": relaxation_distance_of(runs[n].size),
                     **{k: v for k, v in r.items() if k != "series"},
                     "metric_thresholds": ({k: metric[n][k] for k in ("statistics", "d_cl_distribution")}
                                           if n in metric else None),
                     "common_grid": ({k: common[n][k] for k in ("analysis_grid", "statistics", "d_cl_distribution")}
                                     if n in common else None)}
                 for n, r in per_run.items()},
        "figures": figures,
    }
    (results / "record.json").write_text(json.dumps(json_safe(document), indent=1, allow_nan=False) + "\n")
    (results / "README.md").write_text(_markdown(specs, runs, per_run, metric, common, fits, boxes, grids,
                                                  velocities, figures, total_wall,
                                                  (results / "findings.md").is_file()))
    say(f"cluster_campaign: {len(per_run)} of {len(specs)} runs analysed; results in {results}")
    return document


def _grid_dependence(runs: dict[str, CampaignRun], per_run: dict[str, Any], common: dict[str, Any]) -> dict[str, Any]:
    """For each size and solid fraction run on several grids of one box: the exponent p of
    d_cl = C h^p against the cell size h, of d_cl as found and of d_cl on the coarsest variant's
    analysis grid, with its 95 % interval.  p = 1: d_cl follows the grid; p = 0: it does not."""
    families: dict[tuple[str, float], list[str]] = {}
    for name in common:
        families.setdefault((runs[name].size, runs[name].solid_fraction), []).append(name)
    out: dict[str, Any] = {}
    for (size, alpha), names in sorted(families.items()):
        if len({runs[n].cells for n in names}) < 2:
            continue

        def exponent(source: dict[str, Any]) -> dict[str, Any] | None:
            points = []
            for n in names:
                params = per_run[n]["record"]["spec"]["params"]
                d, sigma = _point(source[n])
                points.append((params["width"] / params["ny"], d, sigma))
            fit = power_law_of(points)
            if fit is not None:
                fit.pop("seed_exponent_inside_ci95", None)
            return fit

        out[f"{size} alpha {alpha:g}"] = {
            "runs": sorted(names, key=lambda n: runs[n].cells),
            "cells": sorted(runs[n].cells for n in names),
            "as_found": exponent(per_run),
            "on_the_coarsest_grid": exponent(common),
        }
    return out


#: The statistics the box comparison sets side by side
BOX_STATISTICS = ("log_d_cl", "clustering_degree", "relative_variance", "slip_velocity", "clusters_per_area")


def _box_comparison(runs: dict[str, CampaignRun], per_run: dict[str, Any]) -> dict[str, Any]:
    """Each finished box variant beside the run of its size and fraction in the size's own box
    (same cells per metre): value and 95 % interval of each statistic."""
    out: dict[str, Any] = {}
    for name, run in runs.items():
        if not run.is_box_variant or name not in per_run:
            continue
        partner = next((n for n, r in runs.items() if r.size == run.size and r.solid_fraction == run.solid_fraction
                        and not r.is_box_variant and not r.is_variant), None)
        if partner is None or partner not in per_run:
            out[name] = {"box": run.box, "reference_run": partner, "statistics": None}
            continue
        rows = {}
        for key in BOX_STATISTICS:
            a = per_run[partner]["statistics"].get(key, {})
            b = per_run[name]["statistics"].get(key, {})
            rows[key] = {"reference_box": a.get("value"), "reference_ci95": a.get("ci95"),
                         "box_variant": b.get("value"), "box_variant_ci95": b.get("ci95")}
        out[name] = {"box": run.box, "reference_run": partner, "statistics": rows}
    return out


def _markdown(specs: Sequence[RunSpec], runs: dict[str, CampaignRun], per_run: dict[str, Any],
              metric: dict[str, Any], common: dict[str, Any], fits: dict[str, Any], boxes: dict[str, Any],
              grids: dict[str, Any], velocities: dict[str, Any], figures: list[str], total_wall: float,
              findings: bool = False) -> str:
    lines = ["# The campaign of Tanaka et al.: cluster size against solid fraction and relaxation distance", "",
             *(["What these results show, in words: [findings.md](findings.md).", ""] if findings else []),
             "Made by `studies/cluster_campaign.py` (`cluster_campaign_study.matrix`, `cluster_campaign_study.results`); every "
             "number is in `record.json`, each run's in `runs/<name>.json` with its parameters, seed, commit and "
             "wall time.", "",
             f"Runs finished: {len(per_run)} of {len(specs)}; their wall time {total_wall / 3600:.2f} h.", "",
             "## Power law d_cl = C l_R^k", "",
             "| runs | points | k | 95 % interval | 0.5 of Tanaka et al. inside | reduced chi2 |", "|---|---|---|---|---|---|"]
    for label, fit in fits.items():
        if fit is None:
            lines.append(f"| {label} | – | not enough runs | | | |")
            continue
        lines.append(f"| {label} | {fit['points']} | {fit['exponent']:.3f} | {fit['exponent_ci95_low']:.3f} to "
                     f"{fit['exponent_ci95_high']:.3f} | {'yes' if fit['seed_exponent_inside_ci95'] else 'no'} | "
                     f"{_fmt(fit['reduced_chi2'])} |")
    lines += ["", "The fits at one solid fraction (alpha ...) take its valid runs only, as the fit over every "
              "valid run does: a run with a cell clipped at alphacMin in its window is outside the model.", ""]
    if boxes:
        lines += ["", "## Box variants: the same cells per metre in a box twice as wide and high", "",
                  "| run | beside | " + " | ".join(BOX_STATISTICS) + " |", "|---|---|" + "---|" * len(BOX_STATISTICS)]
        for name, b in sorted(boxes.items()):
            if b["statistics"] is None:
                lines.append(f"| {name} | {b['reference_run']} (not finished) |" + " |" * len(BOX_STATISTICS))
                continue
            cells = [f"{_fmt(r['box_variant'])} ± {_fmt(r['box_variant_ci95'])} against "
                     f"{_fmt(r['reference_box'])} ± {_fmt(r['reference_ci95'])}" for r in b["statistics"].values()]
            lines.append(f"| {name} | {b['reference_run']} | " + " | ".join(cells) + " |")
        lines += ["", "log_d_cl is the batch mean of ln d_cl (d_cl in m); the intervals are 95 %."]
    lines += ["", "## Runs", "",
              "| run | parcels | window (tau_R) | steady (variance, slip) | V clusters | d_cl geometric mean (m) | "
              "d_cl median, 10-90 % (m) | d_cl median, 10-90 % (cells) | d_cl median, thresholds in metres (m) | "
              "max cell alpha_p | clipped steps | wall (h) |",
              "|" + "---|" * 12]
    for spec in specs:
        r = per_run.get(spec.name)
        if r is None:
            lines.append(f"| {spec.name} | {spec.params.parcels} | not finished |" + " |" * 9)
            continue
        d, sigma = _point(r)
        dist = r["d_cl_distribution"]
        w = r["window"]
        m = metric.get(spec.name, {}).get("d_cl_distribution", {})
        lines.append(
            f"| {spec.name} | {spec.params.parcels} | {w['length_tau_R']:.0f} | "
            f"{'yes' if w['steady']['normalised_variance']['steady'] else 'no'}, "
            f"{'yes' if w['steady']['slip_velocity']['steady'] else 'no'} | {dist['n_V']} | "
            f"{_fmt(d)} (×/÷ {_fmt(math.exp(1.96 * sigma) if math.isfinite(sigma) else math.nan)}) | "
            f"{_fmt(dist['median'])}, {_fmt(dist['p10'])}-{_fmt(dist['p90'])} | "
            f"{_fmt(dist['median_cells'])}, {_fmt(dist['p10_cells'])}-{_fmt(dist['p90_cells'])} | "
            f"{_fmt(m.get('median')) if m else '(reference grid)'} | {_fmt(r['max_cell_solid_fraction'])} | "
            f"{r['clipped_steps']} | {r['wall_time'] / 3600:.2f} |")
    lines += ["", "## Grid variants: d_cl as found, with thresholds in metres, and on one analysis grid", "",
              "| run | cells | d_cl median (m) | in cells | thresholds in metres (m) | on the coarsest variant's "
              "grid (m) | geometric mean on it (m) |", "|---|---|---|---|---|---|---|"]
    for name in sorted(common, key=lambda n: (runs[n].size, runs[n].cells)):
        r = per_run[name]
        dist, cdist = r["d_cl_distribution"], common[name]["d_cl_distribution"]
        m = metric.get(name, {}).get("d_cl_distribution", dist)
        d, sigma = _point(common[name])
        lines.append(f"| {name} | {runs[name].cells} | {_fmt(dist['median'])} | {_fmt(dist['median_cells'])} | "
                     f"{_fmt(m['median'])} | {_fmt(cdist['median'])} | {_fmt(d)} (×/÷ "
                     f"{_fmt(math.exp(1.96 * sigma) if math.isfinite(sigma) else math.nan)}) |")
    lines += ["", "Against the cell size h, d_cl = C h^p (95 %; p = 1: d_cl follows the grid, p = 0: it does not):",
              "", "| size and solid fraction | cells | p, d_cl as found | p, on the coarsest variant's grid |",
              "|---|---|---|---|"]
    for key, g in grids.items():
        def exponent(fit: dict[str, Any] | None) -> str:
            return "–" if fit is None else (f"{_fmt(fit['exponent'])} ({_fmt(fit['exponent_ci95_low'])} to "
                                            f"{_fmt(fit['exponent_ci95_high'])})")
        lines.append(f"| {key} | {', '.join(map(str, g['cells']))} | {exponent(g['as_found'])} | "
                     f"{exponent(g['on_the_coarsest_grid'])} |")
    lines += ["", "## V against inverse-V clusters (Fig. 3)", "",
              "| run | V: velocity (m/s) | V: minus box mean | V clusters | inverse V: velocity (m/s) | "
              "inverse V: minus box mean | inverse-V clusters |", "|---|---|---|---|---|---|---|"]
    for name, r in per_run.items():
        s = r["statistics"]
        lines.append(f"| {name} | {_pm(s['velocity_V'])} | {_pm(s['velocity_V_relative'])} | "
                     f"{s['velocity_V'].get('n_clusters', 0)} | {_pm(s['velocity_inverse_V'])} | "
                     f"{_pm(s['velocity_inverse_V_relative'])} | {s['velocity_inverse_V'].get('n_clusters', 0)} |")
    pooled, scaled = velocities["pooled"], velocities["pooled_over_v_t"]
    if pooled is not None:
        lines += ["", f"V minus inverse V, pooled over {len(velocities['runs'])} runs (inverse-variance weights, 95 %): "
                  f"{pooled['value']:+.3g} ± {pooled['ci95']:.2g} m/s; in units of each size's v_t "
                  f"{scaled['value']:+.3g} ± {scaled['ci95']:.2g}. Runs with V slower than inverse V beyond "
                  f"the interval: {len(velocities['runs_V_slower_beyond_interval'])}; faster: "
                  f"{len(velocities['runs_V_faster_beyond_interval'])}. Tanaka et al.'s V clusters move down or "
                  "slowly up, their inverse-V ones up fast (a negative difference)."]
    lines += ["", "## Slip against clustering degree", "",
              "| run | slip (m/s) | clustering degree | normalised variance | driving gradient (Pa/m) |",
              "|---|---|---|---|---|"]
    for name, r in per_run.items():
        s = r["statistics"]
        lines.append(f"| {name} | {_pm(s['slip_velocity'])} | {_pm(s['clustering_degree'])} | "
                     f"{_pm(s['normalised_variance'])} | {_pm(s['driving_gradient'], '.4g')} |")
    lines += ["", "Values are batch means over each run's steady window (10 batches) with 95 % intervals.", "",
              "## Figures", ""] + [f"![{f}]({f})" for f in figures] + [""]
    return "\n".join(lines)
