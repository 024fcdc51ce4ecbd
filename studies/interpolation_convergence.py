#!/usr/bin/env python3
"""Gas values at the parcels: error against the cell count and wall time.

The "cells" axis of the resolution studies.  The case of
tests/test_gas_interpolation.py: a frozen gas velocity u_z(y) = U0 sin(2 pi
y/W) across the width, 61.3 um parcels at fixed y settling for ten
relaxation times to u_z(y_p) - v_t; the error is what the interpolation
scheme gives a parcel of the gas at its position (RMS and largest over the
parcels, relative to U0).  Sweeps ny for the "cell" (the riser template's
choice) and "cellPoint" schemes and prints the observed order and the wall
time of the cloud loop, so the cost of a finer mesh or a higher-order
interpolation can be read off.

Usage (from the repository, after `. etc/bashrc`):
  python studies/interpolation_convergence.py             # ny 4 ... 256, 20,000 parcels
  python studies/interpolation_convergence.py --parcels 2000 --ny 8 16 32

Writes studies/results/interpolation_convergence.json and .md.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from dsmcparcel.settling import D, STEPS, U0, WIDTH, settled_velocity_error  # noqa: E402

RESULTS = ROOT / "studies" / "results"
SCHEMES = ("cell", "cellPoint")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ny", type=int, nargs="+", default=[4, 8, 16, 32, 64, 128, 256])
    parser.add_argument("--parcels", type=int, default=20_000)
    args = parser.parse_args()
    if min(args.ny) < 2 or args.parcels < 1:
        parser.error("--ny must be at least 2 and --parcels at least 1")

    RESULTS.mkdir(parents=True, exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for scheme in SCHEMES:
            previous = None
            for ny in sorted(args.ny):
                row = settled_velocity_error(Path(tmp) / f"{scheme}_{ny}", ny, scheme, args.parcels)
                row["order"] = (float(np.log(previous["rms_error"] / row["rms_error"])
                                      / np.log(row["ny"] / previous["ny"])) if previous else float("nan"))
                row["cloud_us_per_parcel_step"] = row["cloud_wall_s"] / (args.parcels * STEPS) * 1e6
                rows.append(row)
                previous = row
                print(f"{scheme:9s} ny={ny:4d} rms={row['rms_error']:.3e} max={row['max_error']:.3e} "
                      f"order={row['order']:.2f} cloud {row['cloud_wall_s']:.3f} s "
                      f"({row['cloud_us_per_parcel_step']:.3f} us/parcel-step) run {row['run_wall_s']:.2f} s",
                      flush=True)

    (RESULTS / "interpolation_convergence.json").write_text(json.dumps(rows, indent=1))
    lines = [
        "# Gas velocity at the parcels: error against cells and wall time",
        "",
        "Written by `studies/interpolation_convergence.py`: a frozen gas velocity",
        f"U0 sin(2 pi y/W) (U0 = {U0} m/s, W = {WIDTH} m), {args.parcels} parcels of {D * 1e6:.1f} um at",
        "fixed y settled for fifteen relaxation times; the error is |v_p - (u_z(y_p) - v_t)|/U0.",
        "The 'cell' scheme's RMS error is pi/(sqrt(6) ny) to leading order.",
        "",
        "| scheme | ny | cell size [m] | RMS error | max error | order | cloud wall [s] | us/parcel-step | run wall [s] |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(f"| {r['interpolation']} | {r['ny']} | {r['cell_size']:.3g} | {r['rms_error']:.3e} "
                     f"| {r['max_error']:.3e} | {r['order']:.2f} | {r['cloud_wall_s']:.3f} "
                     f"| {r['cloud_us_per_parcel_step']:.3f} | {r['run_wall_s']:.2f} |")
    (RESULTS / "interpolation_convergence.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {RESULTS / 'interpolation_convergence.md'}")


if __name__ == "__main__":
    main()
