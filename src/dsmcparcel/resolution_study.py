"""``studies/riser_resolution.py``: run the sweep of dsmcparcel.resolution and write its results."""

from __future__ import annotations

import argparse
import sys

from .openfoam import PROJECT_DIR
from .resolution import AXES, DEFAULT_VALUES, FIG2_BOX_VALUES, STUDY, study_specs
from .resolution_results import write_results
from .sweep import SweepError, add_matrix_arguments, interrupted, run_matrix

RUNS = PROJECT_DIR / "run" / STUDY
RESULTS = PROJECT_DIR / "studies" / "results" / STUDY


def _axis(text: str) -> tuple[str, list[float]]:
    if "=" not in text:
        raise argparse.ArgumentTypeError(f"--axis {text!r}: write AXIS=v1,v2,... (axes: {', '.join(AXES)})")
    axis, _, values = text.partition("=")
    try:
        numbers = [float(v) for v in values.split(",") if v.strip()]
    except ValueError as error:
        raise argparse.ArgumentTypeError(f"--axis {text!r}: {error}") from error
    return axis.strip(), numbers


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="studies/riser_resolution.py", description=__doc__)
    defaults = "; ".join(f"{a}=" + ",".join(f"{v:g}" for v in vs) for a, vs in DEFAULT_VALUES.items())
    p.add_argument("--axis", type=_axis, action="append", default=None,
                   help=f"AXIS=v1,v2,...: sweep only these axes, with these values (default: {defaults})")
    fig2 = "; ".join(f"{a}=" + ",".join(f"{v:g}" for v in vs) for a, vs in FIG2_BOX_VALUES.items())
    p.add_argument("--fig2-box-axis", type=_axis, action="append", default=None,
                   help="AXIS=v1,v2,...: sweep these axes again around the reference in Fig. 2's box "
                        f"(default, when no --axis is given: {fig2})")
    p.add_argument("--end-time", type=float, default=4.0, help="simulated time of every run [s] (default 4, about 210 tau_R)")
    p.add_argument("--write-interval", type=float, default=0.25, help="restart writes [s] (default 0.25)")
    p.add_argument("--snapshot-interval", type=float, default=0.01,
                   help="cluster-analysis samples [s] (default 0.01, about tau_R/2)")
    add_matrix_arguments(p, RUNS, RESULTS)
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        axes = dict(args.axis) if args.axis else None
        fig2_box_axes = dict(args.fig2_box_axis) if args.fig2_box_axis else None
        specs, along = study_specs(axes, end_time=args.end_time, write_interval=args.write_interval,
                                   snapshot_interval=args.snapshot_interval, fig2_box_axes=fig2_box_axes)
        if not args.analyse:
            run_matrix(STUDY, specs, args.results, args.runs, ranks=args.ranks, jobs=args.jobs,
                       cheapest_first=args.cheapest_first, only=args.only,
                       progress_interval=args.progress_interval,
                       say=lambda line: print(line, flush=True))
    except KeyboardInterrupt:
        return interrupted(STUDY)
    except SweepError as error:
        print(error, file=sys.stderr)
        return 2
    write_results(specs, along, args.runs, args.results, say=lambda line: print(line, flush=True))
    return 0
