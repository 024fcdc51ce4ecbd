#!/usr/bin/env python3
"""What the coupling filter costs on the seed's 80x80 riser (d61um preset:
640,000 parcels, every force, the torque and modified Nanbu collisions):
the same case at a fixed step with and without the filter, run one after
the other in turns, in one command.

    studies/coupling_filter_cost.py                       # widths 5 and 20 mm, 2 turns, ~6 minutes
    studies/coupling_filter_cost.py --widths 0.01 --repeat 3 --steps 30

Each run reports its wall time per step (the solver's WallClock lines,
after --warmup steps) and, with the filter, the filter's own wall time
(its solves, from the log's "Coupling filter: ... in X s" lines).  The
ratio of the means of the turns, and the spread of the turns, go to
studies/results/coupling_filter_cost/ (committed); the case to
run/coupling_filter_cost/ (not committed).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import re
import shutil
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from foamlib import FoamFile  # noqa: E402

from dsmcparcel.openfoam import run_application  # noqa: E402
from dsmcparcel.riser import PRESETS, write_riser_case  # noqa: E402

DT = 2e-4


def step_times(log: str) -> list[float]:
    """Wall time of each step from the cumulative WallClock lines."""
    clocks = [float(x) for x in re.findall(r"^WallClock = (\S+) s", log, re.M)]
    return [b - a for a, b in zip(clocks, clocks[1:])]


def cloud_step_times(log: str) -> list[float]:
    """The cloud's share of each step (the cumulative CloudWallClock)."""
    clocks = [float(x) for x in re.findall(r"CloudWallClock = (\S+) s", log)]
    return [b - a for a, b in zip(clocks, clocks[1:])]


def filter_times(log: str) -> list[float]:
    return [float(x) for x in re.findall(r"^Coupling filter: \d+ diffusion solves in (\S+) s", log, re.M)]


def write_readme(summary: dict, results: Path) -> str:
    """The results' README from cost.json's runs: per variant the mean of
    its turns' s/step, the turns, the ratio to none, the spread of the turns
    and the filter's own time per step over none's step."""
    variants = summary["variants"]
    none = [r["step_mean"] for r in variants["none"]["runs"]]
    base = statistics.mean(none)
    lines = ["| variant | s/step (mean of turns) | turns | ratio to none | spread of turns | cloud s/step | "
             "rest but the filter s/step | filter's own s/step | its share of none's step |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name, variant in variants.items():
        steps = [r["step_mean"] for r in variant["runs"]]
        mean = statistics.mean(steps)
        own = statistics.mean(r["filter_mean"] for r in variant["runs"])
        clouds = [r["cloud_mean"] for r in variant["runs"] if "cloud_mean" in r]
        cloud = f"{statistics.mean(clouds):.4f}" if clouds else "-"
        rest = f"{mean - statistics.mean(clouds) - own:.4f}" if clouds else "-"
        label = "none" if variant["width"] is None else f"width {variant['width'] * 1e3:g} mm"
        lines.append(f"| {label} | {mean:.4f} | {', '.join(f'{x:.4f}' for x in steps)} | {mean / base:.3f} | "
                     f"{(max(steps) - min(steps)) / mean:.1%} | {cloud} | {rest} | "
                     + ("- | - |" if variant["width"] is None else f"{own:.4f} | {own / base:.1%} |"))
    table = "\n".join(lines)
    (results / "README.md").write_text(
        "# What the coupling filter costs\n\n"
        f"`studies/coupling_filter_cost.py {summary.get('command', '')}`: {summary['case']}; "
        f"{summary['steps']} timed steps after {summary['warmup']}, the variants in turns one after the other "
        f"({summary['repeat']} turns), on a 2-core machine shared with other work, so the step times carry its "
        "load: read the spread of the turns as the noise. The filter's own time is that of its solves, timed "
        "inside the solver (the log's `Coupling filter: ... in X s`), which the load inflates as it does "
        "the step.\n\n" + table + "\n")
    return table


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--widths", default="0.005,0.02", help="filter widths [m], comma-separated")
    parser.add_argument("--steps", type=int, default=20, help="timed steps per run")
    parser.add_argument("--warmup", type=int, default=3, help="steps before the timed ones")
    parser.add_argument("--repeat", type=int, default=2, help="turns of every variant")
    parser.add_argument("--run-dir", type=Path, default=ROOT / "run" / "coupling_filter_cost")
    parser.add_argument("--results", type=Path, default=ROOT / "studies" / "results" / "coupling_filter_cost")
    parser.add_argument("--analyse", action="store_true", help="rewrite the README from cost.json only")
    args = parser.parse_args()
    if args.analyse:
        print(write_readme(json.loads((args.results / "cost.json").read_text()), args.results))
        return 0
    widths = [float(w) for w in args.widths.split(",")]

    n_steps = args.warmup + args.steps + 1
    params = dataclasses.replace(PRESETS["d61um"], delta_t=DT, end_time=round(n_steps * DT, 10),
                                 write_interval=round(n_steps * DT, 10))
    base = args.run_dir / "base"
    if not (base / "0" / "lagrangian").is_dir():
        shutil.rmtree(base, ignore_errors=True)
        print(f"writing {base} (80x80 cells, {params.parcels} parcels)", flush=True)
        write_riser_case(base, params)
    with FoamFile(base / "system" / "controlDict") as control:
        control["startFrom"] = "startTime"
        control["adjustTimeStep"] = False
        control["deltaT"] = DT
        control["writeControl"] = "timeStep"
        control["writeInterval"] = 100 * n_steps  # nothing written: the timed steps hold no write

    variants: list[tuple[str, float | None]] = [("none", None)] + [(f"width{w:g}", w) for w in widths]
    runs: dict[str, list[dict]] = {name: [] for name, _ in variants}
    for turn in range(args.repeat):
        for name, width in variants:
            case = args.run_dir / name
            shutil.rmtree(case, ignore_errors=True)
            shutil.copytree(base, case, ignore=shutil.ignore_patterns("log.*", "postProcessing"))
            with FoamFile(case / "constant" / "gasProperties") as gas:
                gas["couplingFilter"] = {"type": "none"} if width is None else {"type": "diffusion", "width": width}
            start = time.perf_counter()
            result = run_application(case, "dsmcParcelFoam", timeout=3600)
            steps = step_times(result.log)[args.warmup:]
            filtering = filter_times(result.log)[args.warmup + 1:]
            cloud = cloud_step_times(result.log)[args.warmup:]
            row = {"turn": turn, "wall": time.perf_counter() - start, "steps": len(steps),
                   "step_mean": statistics.mean(steps), "step_median": statistics.median(steps),
                   "cloud_mean": statistics.mean(cloud),
                   "filter_mean": statistics.mean(filtering) if filtering else 0.0}
            runs[name].append(row)
            print(f"turn {turn} {name}: {row['step_mean']:.4f} s/step (median {row['step_median']:.4f}), "
                  f"cloud {row['cloud_mean']:.4f}, filter {row['filter_mean']:.4f} s/step", flush=True)

    summary = {"case": "d61um preset at a fixed step 2e-4 s: 80x80 cells, 640,000 parcels, every seed force, "
                       "viscousTorque, modifiedNanbu", "command": " ".join(sys.argv[1:]), "warmup": args.warmup,
               "steps": args.steps, "repeat": args.repeat,
               "variants": {name: {"width": width, "runs": runs[name]} for name, width in variants}}
    args.results.mkdir(parents=True, exist_ok=True)
    (args.results / "cost.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(write_readme(summary, args.results))
    return 0


if __name__ == "__main__":
    sys.exit(main())
