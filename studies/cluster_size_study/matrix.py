"""The runs of the cluster-size study: what sets a cluster's size once the
coupling has a length of its own (the coupling filter's width b, in metres).

The box is Fig. 2's of Tanaka et al. (0.2 x 0.25 m) at their 61.3 um
particles and mean solid fraction 0.004, one cell deep with the depth fixed
at 2.5 mm (the d61um preset's, Fig. 2's cell width), so that refining the
grid does not change how many particles a parcel stands for.  Fig. 2's box
rather than its half: at the finest grid (160 cells across, 1.25 mm cells)
the half box's 0.6 mm cells would need about twice the steps of the
collision-bound step for the same simulated time, and the clusters of the
coarse grids (15-30 mm across) fill the half box two or three times only.

Every run has the same parcels per cell (PARCELS_PER_CELL), so the DSMC
noise of a cell is the same on every grid; the ``ppc`` axis measures, at
one grid and filter, what fewer parcels per cell cost in accuracy.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Sequence

from dsmcparcel.riser import PRESETS, RiserParameters
from dsmcparcel.runs import RunSpec
from dsmcparcel.sweep import SweepError, estimated_cost

STUDY = "cluster_size"

WIDTH, HEIGHT, DEPTH = 0.2, 0.25, 2.5e-3
CELLS: tuple[int, ...] = (20, 40, 80, 160)
#: None: no filter (Eq. 16-17 as Tanaka et al. write them); else b [m]
FILTER_WIDTHS: tuple[float | None, ...] = (None, 2.5e-3, 5e-3)
PARCELS_PER_CELL = 8
END_TIME = 3.0
WRITE_INTERVAL = 0.25
SNAPSHOT_INTERVAL = 0.01


def filter_label(width: float | None) -> str:
    return "none" if width is None else f"b{width * 1e3:g}mm"


def run_name(cells: int, width: float | None, parcels_per_cell: float = PARCELS_PER_CELL) -> str:
    return f"cells{cells}-{filter_label(width)}-ppc{parcels_per_cell:g}"


def run_params(cells: int, width: float | None, parcels_per_cell: float = PARCELS_PER_CELL,
               end_time: float = END_TIME, box: tuple[float, float] = (WIDTH, HEIGHT)) -> RiserParameters:
    base = dataclasses.replace(
        PRESETS["d61um"], width=box[0], height=box[1], depth=DEPTH, ny=cells, nz=cells,
        parcels=int(round(parcels_per_cell * cells * cells)), end_time=end_time,
        write_interval=min(WRITE_INTERVAL, end_time))
    if width is None:
        return base
    fields = {f.name for f in dataclasses.fields(RiserParameters)}
    if "filter_width" not in fields:
        raise SweepError(f"{STUDY}: this build's case writer has no coupling filter; "
                         f"run the filter-off runs only (--filter-widths none)")
    return dataclasses.replace(base, filter_width=width)


def study_specs(cells: Iterable[int] = CELLS, widths: Iterable[float | None] = FILTER_WIDTHS,
                end_time: float = END_TIME, box: tuple[float, float] = (WIDTH, HEIGHT)) -> list[RunSpec]:
    """The runs, cheapest first: every grid at every filter width (None: the filter off)."""
    if not end_time > 0 or not all(x > 0 for x in box):
        raise SweepError(f"{STUDY}: the end time and the box must be positive")
    snapshot = min(SNAPSHOT_INTERVAL, end_time / 20)
    specs = []
    for n in cells:
        if n < 2:
            raise SweepError(f"{STUDY}: {n} cells across: at least 2")
        for b in widths:
            if b is not None and not b > 0:
                raise SweepError(f"{STUDY}: a filter width must be positive, not {b:g} m")
            try:
                specs.append(RunSpec(run_name(n, b), run_params(n, b, end_time=end_time, box=box), snapshot))
            except ValueError as error:
                raise SweepError(f"{STUDY}: {error}") from error
    return sorted(specs, key=estimated_cost)


def parse_widths(text: str) -> Sequence[float | None]:
    return [None if w.strip() == "none" else float(w) * 1e-3 for w in text.split(",") if w.strip()]
