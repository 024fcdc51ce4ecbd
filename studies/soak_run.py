#!/usr/bin/env python3
"""The soak run: a small riser for 10^5 steps with its memory and open files watched.

    studies/soak_run.py               # 10^5 steps serial, a few minutes
    studies/soak_run.py --np 2        # decomposed

The case goes to run/soak/ (not committed), the results to studies/results/soak/
(committed).  Exit status 0 when the parcel count is exact at every step,
resident memory is flat within 5 % and the open files do not grow.
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "src"))

from soak_run_study.soak import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
