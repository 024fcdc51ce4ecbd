"""How far a statistic moves when a campaign run is made again: the
calibration of the campaign's intervals.

Four of the campaign's 61.3 um runs were made before the coupling fixes of
commit f1d8286 (their folders set aside in ``run/set_aside/campaign-before-f1d8286``)
and made again after them, same parameters and seed.  The runs are chaotic,
so a rerun with any change is a new realisation: the shift of each statistic
is the fixes' effect plus the run-to-run scatter.  If the fixes did nothing
and each 95 % interval were right, shift / hypot(ci_old, ci_new) would
scatter as N(0, 1/1.96), a root mean square of 0.51.  This module analyses
both sets of runs with the same code and reports that ratio, for the
intervals as published (widened for correlated batches) and as if the
batches were independent.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

from dsmcparcel.runstats import analyse_finished_run

from .matrix import campaign_specs

__all__ = ["EXPECTED_RMS", "STATISTICS", "compare", "write_results"]

STATISTICS = ("slip_velocity", "normalised_variance", "clustering_degree", "clusters_per_area", "log_d_cl",
              "driving_gradient", "velocity_V", "velocity_inverse_V")

#: The root mean square of shift / hypot(ci_old, ci_new) for right intervals and no effect
EXPECTED_RMS = 1 / 1.96


def compare(old: dict[str, Any], new: dict[str, Any]) -> list[dict[str, Any]]:
    rows = []
    for key in STATISTICS:
        a, b = old["statistics"][key], new["statistics"][key]
        shift = b["value"] - a["value"]
        rows.append({
            "statistic": key, "before": a["value"], "before_ci95": a["ci95"], "after": b["value"],
            "after_ci95": b["ci95"], "shift": shift,
            "shift_over_ci95": shift / math.hypot(a["ci95"], b["ci95"]),
            "shift_over_independent_ci95": shift / math.hypot(a["ci95_independent"], b["ci95_independent"]),
        })
    return rows


def _rms(values: list[float]) -> float:
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else math.nan


def write_results(before: Path, after: Path, results: Path, say: Callable[[str], None] = print) -> dict[str, Any]:
    """Analyse the campaign's runs found in ``before`` and their reruns in ``after``; write
    shift.json and README.md into ``results`` and say the summary."""
    specs, _ = campaign_specs()
    per_run: dict[str, list[dict[str, Any]]] = {}
    for spec in specs:
        if not (before / spec.name).is_dir():
            continue
        old = analyse_finished_run(spec, before / spec.name, results / "runs" / f"{spec.name}.json")
        new = analyse_finished_run(spec, after / spec.name, results / "after" / f"{spec.name}.json")
        if old is None or new is None:
            say(f"campaign_rerun_shift: {spec.name}: not finished in both folders, left out")
            continue
        per_run[spec.name] = compare(old, new)
    ratios = [r["shift_over_ci95"] for rows in per_run.values() for r in rows]
    independent = [r["shift_over_independent_ci95"] for rows in per_run.values() for r in rows]
    summary = {"runs": len(per_run), "statistics": len(ratios), "expected_rms": EXPECTED_RMS,
               "rms_shift_over_ci95": _rms(ratios), "rms_shift_over_independent_ci95": _rms(independent),
               "beyond_1": sum(abs(v) > 1 for v in ratios)}
    results.mkdir(parents=True, exist_ok=True)
    document = {"summary": summary, "runs": per_run}
    (results / "shift.json").write_text(json.dumps(document, indent=1) + "\n")
    lines = [
        "# The campaign's runs made again after the coupling fixes",
        "",
        *(["What these results show, in words: [findings.md](findings.md).", ""]
          if (results / "findings.md").is_file() else []),
        "Made by `studies/campaign_rerun_shift.py` (`cluster_campaign_study.rerun_shift`): the runs of "
        "`run/set_aside/campaign-before-f1d8286` (before commit f1d8286's fixes) against the same runs of the "
        "campaign made after them, both analysed by the same code. Each rerun is a new realisation of a "
        "chaotic flow, so a shift is the fixes' effect plus the run-to-run scatter.",
        "",
        f"- {summary['runs']} runs, {summary['statistics']} statistics.",
        f"- Root mean square of shift / hypot(ci_before, ci_after): {summary['rms_shift_over_ci95']:.2f} with the "
        f"published intervals (widened for correlated batches), {summary['rms_shift_over_independent_ci95']:.2f} with "
        f"intervals as if the batches were independent; {EXPECTED_RMS:.2f} for right intervals and no effect.",
        f"- Shifts beyond the combined interval: {summary['beyond_1']} of {summary['statistics']} "
        "(about 5 % for right intervals and no effect).",
        "",
        "| run | statistic | before | after | shift / combined 95 % | the same, batches as independent |",
        "|---|---|---|---|---|---|",
    ]
    for name, rows in per_run.items():
        for r in rows:
            lines.append(f"| {name} | {r['statistic']} | {r['before']:.4g} ± {r['before_ci95']:.2g} | "
                         f"{r['after']:.4g} ± {r['after_ci95']:.2g} | {r['shift_over_ci95']:+.2f} | "
                         f"{r['shift_over_independent_ci95']:+.2f} |")
    (results / "README.md").write_text("\n".join(lines) + "\n")
    say("\n".join(lines[6:9]))
    return document
