#!/usr/bin/env python3
"""The stability map of issue 16: the coupled solver on the corners a user will try.

    studies/stability_map.py                      # every corner, about 10-20 minutes on one core
    studies/stability_map.py --corner e0 --corner Us50

Cases go to run/stability_map/ (not committed), the table and record to
studies/results/stability_map/ (committed); a rerun of some corners keeps
the others' rows.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from dsmcparcel.stability import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
