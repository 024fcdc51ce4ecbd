#!/usr/bin/env python3
"""What sets a cluster's size: the grid, the coupling filter's width b, or the
particles (studies/cluster_size_study/matrix.py gives the matrix and the box).

    studies/cluster_size.py                          # the grid-by-width matrix (resumable)
    studies/cluster_size.py --cells 80,160 --filter-widths none
    studies/cluster_size.py --cells 80 --filter-widths none,5 --parcels-per-cell 2,4
    studies/cluster_size.py --particles d200um --cells 40 --filter-widths none,28.9
    studies/cluster_size.py --analyse                # only (re)write the results

Runs go to run/cluster_size/ (not committed), results to
studies/results/cluster_size/ (committed).  Interrupted, it resumes from each
run's latest complete write.  The results cover every run any invocation
asked for (the matrix record, matrix.json), whichever part one runs.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "src"))

from cluster_size_study.results import write_results  # noqa: E402
from cluster_size_study.matrix import (CELLS, END_TIME, FILTER_WIDTHS, HEIGHT, PARCELS_PER_CELL,  # noqa: E402
                                      PARTICLES, REFERENCE_PARTICLES, STUDY, WIDTH, filter_label,
                                      parse_widths, study_specs)
from dsmcparcel.sweep import (SweepError, add_matrix_arguments, interrupted, recorded_specs,  # noqa: E402
                              run_matrix_as_asked)

RUNS = HERE.parent / "run" / STUDY
RESULTS = HERE / "results" / STUDY


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="studies/cluster_size.py", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cells", type=lambda t: [int(c) for c in t.split(",") if c.strip()], default=list(CELLS),
                   help="cells across the box (default " + ",".join(map(str, CELLS)) + ")")
    p.add_argument("--filter-widths", type=parse_widths, default=list(FILTER_WIDTHS),
                   help="filter widths b in mm, or none (default "
                        + ",".join(filter_label(b) for b in FILTER_WIDTHS) + ")")
    p.add_argument("--parcels-per-cell", type=lambda t: [float(c) for c in t.split(",") if c.strip()],
                   default=[PARCELS_PER_CELL], metavar="N[,N...]",
                   help=f"parcels per cell (default {PARCELS_PER_CELL:g})")
    p.add_argument("--particles", type=lambda t: [c.strip() for c in t.split(",") if c.strip()],
                   default=[REFERENCE_PARTICLES], metavar="PRESET[,PRESET...]",
                   help=f"particle sizes, {' or '.join(PARTICLES)}: the others in Fig. 2's box scaled with "
                        f"sqrt(l_R), for as many tau_R (default {REFERENCE_PARTICLES})")
    p.add_argument("--end-time", type=float, default=END_TIME,
                   help=f"simulated time of the 61.3 um runs [s] (default {END_TIME:g})")
    p.add_argument("--box", type=lambda t: tuple(float(x) for x in t.split(",")), default=(WIDTH, HEIGHT),
                   metavar="W,L", help=f"the box's width and height [m] (default {WIDTH:g},{HEIGHT:g}: Fig. 2's)")
    add_matrix_arguments(p, RUNS, RESULTS)
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)

    def say(line: str) -> None:
        print(line, flush=True)

    try:
        specs = study_specs(args.cells, args.filter_widths, args.end_time, args.box, args.parcels_per_cell,
                            args.particles)
        run_matrix_as_asked(STUDY, specs, args, say=say)
        specs = recorded_specs(STUDY, args.results, specs)
    except KeyboardInterrupt:
        return interrupted(STUDY)
    except SweepError as error:
        print(error, file=sys.stderr)
        return 2
    write_results(specs, args.runs, args.results, say=say)
    return 0


if __name__ == "__main__":
    sys.exit(main())
