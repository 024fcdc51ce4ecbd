#!/usr/bin/env python3
"""The campaign's runs made before the coupling fixes against the same runs made after them.

    studies/campaign_rerun_shift.py     # a minute: analyses both sets, writes the comparison

Results in studies/results/cluster_campaign_before_fixes/ (committed): how
far each statistic moved, against its interval
(studies/cluster_campaign_study/rerun_shift.py).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "src"))

from cluster_campaign_study.rerun_shift import write_results  # noqa: E402

RUN = HERE.parent / "run"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="studies/campaign_rerun_shift.py", description=__doc__.split("\n\n")[0])
    parser.add_argument("--before", type=Path, default=RUN / "set_aside" / "campaign-before-f1d8286",
                        help="the runs made before the fixes")
    parser.add_argument("--after", type=Path, default=RUN / "cluster_campaign", help="the campaign's runs folder")
    parser.add_argument("--results", type=Path, default=HERE / "results" / "cluster_campaign_before_fixes")
    args = parser.parse_args(argv)
    write_results(args.before, args.after, args.results)
    return 0


if __name__ == "__main__":
    sys.exit(main())
