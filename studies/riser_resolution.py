#!/usr/bin/env python3
"""Error against run time for the riser's own outputs.

Sweeps parcels per cell, cells, maxCollisionProbability, the random seed and
the box, one axis at a time around a reference 61.3 um riser
(studies/riser_resolution_study/matrix.py), then writes for every run and
statistic the steady-window value with its batch-means interval, the error
against the finest run of each axis, and plots of error against wall time
(its results.py).

    studies/riser_resolution.py                       # the whole sweep (resumable)
    studies/riser_resolution.py --np 2 --jobs 1       # each run on 2 ranks
    studies/riser_resolution.py --axis parcels_per_cell=6,25,100 --axis seed=1,2,3
    studies/riser_resolution.py --analyse             # only (re)write the results

Runs go to run/riser_resolution/ (not committed), results to
studies/results/riser_resolution/ (committed).  Interrupted, it resumes:
finished runs are skipped, unfinished ones continue from their latest
complete write.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "src"))

from dsmcparcel.sweep import SweepError, add_matrix_arguments, interrupted, run_matrix_as_asked  # noqa: E402
from riser_resolution_study.matrix import AXES, DEFAULT_VALUES, FIG2_BOX_VALUES, STUDY, study_specs  # noqa: E402
from riser_resolution_study.results import write_results  # noqa: E402

RUNS = HERE.parent / "run" / STUDY
RESULTS = HERE / "results" / STUDY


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
    p = argparse.ArgumentParser(prog="studies/riser_resolution.py", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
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
        run_matrix_as_asked(STUDY, specs, args, say=lambda line: print(line, flush=True))
    except KeyboardInterrupt:
        return interrupted(STUDY)
    except SweepError as error:
        print(error, file=sys.stderr)
        return 2
    write_results(specs, along, args.runs, args.results, say=lambda line: print(line, flush=True))
    return 0


if __name__ == "__main__":
    sys.exit(main())
