#!/usr/bin/env python3
"""2D against 3D at seed 000's 61.3 um conditions (issue 18): slip, normalised
and relative variance, clustering degree and d_cl of the same box one cell
thick and as deep as it is wide (dsmcparcel.dimension_study).

    studies/dimension_study.py              # the three runs (resumable)
    studies/dimension_study.py --np 2       # each run on 2 ranks
    studies/dimension_study.py --analyse    # only (re)write the results

Runs go to run/dimension_study/ (not committed), results to
studies/results/dimension_study/ (committed).
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from dsmcparcel.dimension_study import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
