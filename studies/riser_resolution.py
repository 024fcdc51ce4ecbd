#!/usr/bin/env python3
"""Error against run time for the riser's own outputs (issue 14).

Sweeps parcels per cell, cells, maxCollisionProbability, the random seed and
the box, one axis at a time around a reference 61.3 um riser
(dsmcparcel.resolution), then writes for every run and statistic the
steady-window value with its batch-means interval, the error against the
finest run of each axis, and plots of error against wall time.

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

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from dsmcparcel.resolution_study import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
