"""The solver's per-step time series, joined across restarts.

Every start of dsmcParcelFoam opens its series in a folder named for its
start time: ``postProcessing/dsmcParcelFoam/<start>/riser.dat`` and, with
collisions, ``postProcessing/<cloud>/<model>/<start>/collisions.dat``.  A
run killed and restarted from its latest complete write at time T computes
the steps after T again, so the piece before holds steps the next piece
repeats.  Joined, each piece keeps its steps up to the next piece's start:
every step appears once, none is lost.  A line cut short by the kill (fewer
columns than the header) is dropped.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

__all__ = ["COLLISION_COLUMNS", "RISER_COLUMNS", "SeriesError", "read_collision_series", "read_riser_series"]

RISER_COLUMNS = ("time", "deltaT", "superficialVelocity", "dpdz", "gasMeanU", "particleMeanU", "slip",
                 "normalisedVariance", "parcels", "deltaTLimit", "clippedCells")

#: collisions.dat of the DSMC models (DSMCCollision::writeStatistics)
COLLISION_COLUMNS = tuple(
    "time dt nParcels nColl nEvents collFreq meanP maxPi maxPpair nSubMax nSubCells nOverflow "
    "T Txx Tyy Tzz Ux Uy Uz Px Py Pz Pscale M Etrans Erot".split()
)


class SeriesError(Exception):
    """A run without the series asked for; the message names the folder."""


def _pieces(root: Path, file_name: str) -> list[Path]:
    pieces = []
    for path in root.glob(f"*/{file_name}"):
        try:
            float(path.parent.name)
        except ValueError:
            continue
        pieces.append(path)
    if not pieces:
        raise SeriesError(f"{root}: no */{file_name}")
    return sorted(pieces, key=lambda p: float(p.parent.name))


def _joined_rows(pieces: Sequence[Path], n_columns: int) -> list[list[str]]:
    rows: list[list[str]] = []
    for k, path in enumerate(pieces):
        upto = float(pieces[k + 1].parent.name) if k + 1 < len(pieces) else math.inf
        for line in path.read_text().splitlines():
            fields = line.split()
            if not fields or line.startswith("#") or len(fields) != n_columns:
                continue
            if float(fields[0]) <= upto * (1 + 1e-12):
                rows.append(fields)
    return rows


def read_riser_series(case: Path) -> dict[str, np.ndarray]:
    """riser.dat of every start of a run, joined; deltaTLimit is text, the rest float."""
    rows = _joined_rows(_pieces(case / "postProcessing" / "dsmcParcelFoam", "riser.dat"), len(RISER_COLUMNS))
    series: dict[str, np.ndarray] = {}
    for j, name in enumerate(RISER_COLUMNS):
        values = [r[j] for r in rows]
        series[name] = np.array(values, dtype=str if name == "deltaTLimit" else float)
    return series


def read_collision_series(case: Path, model: str, cloud: str = "cloud") -> dict[str, np.ndarray]:
    """collisions.dat of every start of a run, joined."""
    root = case / "postProcessing" / cloud / model
    rows = _joined_rows(_pieces(root, "collisions.dat"), len(COLLISION_COLUMNS))
    data = np.array(rows, dtype=float).reshape(-1, len(COLLISION_COLUMNS))
    return {name: data[:, k] for k, name in enumerate(COLLISION_COLUMNS)}
