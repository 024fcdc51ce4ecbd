#!/usr/bin/env python3
"""The campaign's runs made before the coupling fixes against the same runs made after them.

    studies/campaign_rerun_shift.py     # a minute: analyses both sets, writes the comparison

Results in studies/results/cluster_campaign_before_fixes/ (committed): how
far each statistic moved, against its interval (dsmcparcel.rerun_shift).
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from dsmcparcel.rerun_shift import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
