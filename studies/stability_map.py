#!/usr/bin/env python3
"""The stability map: the coupled solver on the corners a user will try
(studies/stability_map_study/corners.py says what each corner changes and
what its row records).

    studies/stability_map.py                      # every corner, about 10-20 minutes on one core
    studies/stability_map.py --corner e0 --corner Us50

Cases go to run/stability_map/ (not committed), the table and record to
studies/results/stability_map/ (committed); a rerun of some corners keeps
the others' rows.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "src"))

from dsmcparcel.report import json_safe  # noqa: E402
from dsmcparcel.runs import project_commit  # noqa: E402
from stability_map_study.corners import CORNERS, STUDY, markdown, run_corner  # noqa: E402

RUNS = HERE.parent / "run" / STUDY
RESULTS = HERE / "results" / STUDY


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="studies/stability_map.py", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--corner", action="append", default=None, help="run only these corners (names)")
    p.add_argument("--runs", type=Path, default=RUNS, help=f"case folders (default {RUNS})")
    p.add_argument("--results", type=Path, default=RESULTS, help=f"results folder (default {RESULTS})")
    args = p.parse_args(argv)
    names = {c.name for c in CORNERS}
    unknown = sorted(set(args.corner or []) - names)
    if unknown:
        p.error(f"unknown corner(s) {', '.join(unknown)}; the corners are {', '.join(sorted(names))}")
    corners = [c for c in CORNERS if not args.corner or c.name in args.corner]
    args.results.mkdir(parents=True, exist_ok=True)
    record_path = args.results / "stability_map.json"
    kept = {r["corner"]: r for r in json.loads(record_path.read_text())["corners"]} if record_path.is_file() else {}
    # read before the first row rewrites the record, which would make every later reading "-dirty"
    commit = project_commit()
    for k, corner in enumerate(corners, 1):
        row = run_corner(corner, args.runs)
        kept[corner.name] = row
        print(f"stability_map: [{k}/{len(corners)}] {corner.name}: {row['outcome']}"
              + (f", residual {row['residual_max']:.2e}" if "residual_max" in row else "")
              + (f", {row['wall_time']:.1f} s" if "wall_time" in row else "")
              + (f" ({row['message']})" if row.get("message") else ""), flush=True)
        rows = [kept[c.name] for c in CORNERS if c.name in kept]
        record_path.write_text(json.dumps(json_safe({"commit": commit, "corners": rows}), indent=1) + "\n")
        (args.results / "stability_map.md").write_text(markdown(rows, commit, (args.results / "findings.md").is_file()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
