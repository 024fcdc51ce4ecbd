#!/usr/bin/env python3
"""The cluster campaign of Tanaka et al.: d_cl against the mean solid fraction
(Fig. 5) and the relaxation distance (Fig. 6), V against inverse-V velocities
(Fig. 3), and its dependence on box and grid (the matrix in
studies/cluster_campaign_study/matrix.py, the results in its results.py).

    studies/cluster_campaign.py                     # the whole campaign (resumable)
    studies/cluster_campaign.py --np 2              # each run on 2 ranks
    studies/cluster_campaign.py --jobs 2            # two serial runs at a time
    studies/cluster_campaign.py --sizes d61um,d200um --fractions 0.002,0.004
    studies/cluster_campaign.py --analyse           # only (re)write the results

Runs go to run/cluster_campaign/ (not committed), results to
studies/results/cluster_campaign/ (committed).  Interrupted, it resumes:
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

from cluster_campaign_study.matrix import (BOX_VARIANTS, DEFAULT_BOX_VARIANTS, DEFAULT_FRACTIONS,  # noqa: E402
                                           MAX_COLLISION_PROBABILITY, PARCELS_PER_CELL, SIZES, STUDY, campaign_specs)
from cluster_campaign_study.results import write_results  # noqa: E402
from dsmcparcel.sweep import SweepError, add_matrix_arguments, interrupted, run_matrix_as_asked  # noqa: E402

RUNS = HERE.parent / "run" / STUDY
RESULTS = HERE / "results" / STUDY


def _numbers(text: str) -> list[float]:
    try:
        return [float(v) for v in text.split(",") if v.strip()]
    except ValueError as error:
        raise argparse.ArgumentTypeError(f"{text!r}: {error}") from error


def _box_variants(args: argparse.Namespace, sizes: list[str]) -> dict[str, tuple[float, int]]:
    """The box variants asked for, of the sizes that run."""
    if args.no_box_variants or args.box_variants.strip() == "none":
        return {}
    asked = [s.strip() for s in args.box_variants.split(",") if s.strip()]
    unknown = [s for s in asked if s not in BOX_VARIANTS]
    if unknown:
        raise SweepError(f"{STUDY}: no box variant for particle size {unknown[0]!r} "
                         f"(--box-variants takes {', '.join(BOX_VARIANTS)} or none)")
    return {s: BOX_VARIANTS[s] for s in asked if s in sizes}


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="studies/cluster_campaign.py", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--sizes", default=",".join(SIZES), help=f"particle sizes (default {','.join(SIZES)})")
    p.add_argument("--fractions", type=_numbers, default=None,
                   help="mean solid fractions for every size (default "
                        f"{','.join(f'{a:g}' for a in DEFAULT_FRACTIONS)}, and 0.02 for d61um)")
    p.add_argument("--no-grid-variants", action="store_true", help="leave out the 20x20 and 80x80 variants")
    p.add_argument("--box-variants", default=",".join(DEFAULT_BOX_VARIANTS),
                   help="sizes that also run in a box twice as wide and high at the same cells' size "
                        f"(default {','.join(DEFAULT_BOX_VARIANTS)}; offered: {','.join(BOX_VARIANTS)}; "
                        "'none' for none)")
    p.add_argument("--no-box-variants", action="store_true", help="the same as --box-variants none")
    p.add_argument("--relaxation-times", type=float, default=200.0, help="run length in tau_R (default 200)")
    p.add_argument("--parcels-per-cell", type=float, default=PARCELS_PER_CELL,
                   help=f"parcels per cell (default {PARCELS_PER_CELL})")
    p.add_argument("--max-collision-probability", type=float, default=MAX_COLLISION_PROBABILITY,
                   help=f"collision time-step limit (default {MAX_COLLISION_PROBABILITY})")
    p.add_argument("--cells", type=int, default=40, help="cells across and along the box (default 40)")
    add_matrix_arguments(p, RUNS, RESULTS)
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        sizes = [s.strip() for s in args.sizes.split(",") if s.strip()]
        fractions = {s: args.fractions for s in sizes} if args.fractions is not None else None
        specs, runs = campaign_specs(
            sizes, fractions, {} if args.no_grid_variants else None, _box_variants(args, sizes),
            relaxation_times=args.relaxation_times, parcels_per_cell=args.parcels_per_cell,
            max_collision_probability=args.max_collision_probability, cells=args.cells)
        run_matrix_as_asked(STUDY, specs, args, say=lambda line: print(line, flush=True))
    except KeyboardInterrupt:
        return interrupted(STUDY)
    except SweepError as error:
        print(error, file=sys.stderr)
        return 2
    write_results(specs, runs, args.runs, args.results, say=lambda line: print(line, flush=True))
    return 0


if __name__ == "__main__":
    sys.exit(main())
