#!/usr/bin/env python3
"""2D against 3D at Tanaka et al.'s 61.3 um conditions: slip, normalised and
relative variance, clustering degree and d_cl of the same box one cell thick
and as deep as it is wide (the matrix in
studies/dimension_comparison_study/matrix.py, the comparison in its results.py).

    studies/dimension_study.py              # the four runs (resumable)
    studies/dimension_study.py --np 2       # each run on 2 ranks
    studies/dimension_study.py --analyse    # only (re)write the results

Runs go to run/dimension_study/ (not committed), results to
studies/results/dimension_study/ (committed).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "src"))

from dimension_comparison_study.matrix import CELL, HEIGHT, PARCELS_PER_CELL, STUDY, WIDTH, dimension_specs  # noqa: E402
from dimension_comparison_study.results import write_results  # noqa: E402
from dsmcparcel.sweep import SweepError, add_matrix_arguments, interrupted, run_matrix_as_asked  # noqa: E402

RUNS = HERE.parent / "run" / STUDY
RESULTS = HERE / "results" / STUDY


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
        run_matrix_as_asked(STUDY, specs, args, say=say)
    except KeyboardInterrupt:
        return interrupted(STUDY)
    except (SweepError, ValueError) as error:
        print(error, file=sys.stderr)
        return 2
    write_results(specs, args.runs, args.results, say=say)
    return 0


if __name__ == "__main__":
    sys.exit(main())
