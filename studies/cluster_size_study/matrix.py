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

Every run of the grid-by-width matrix has the same parcels per cell
(PARCELS_PER_CELL), so the DSMC noise of a cell is the same on every grid.
The parcels-per-cell axis (``--parcels-per-cell``) measures, at one grid
with the filter off and on, what fewer parcels per cell cost.

The 200 um particles (``--particles d200um``) run in Fig. 2's box scaled
with sqrt(l_R), as Tanaka et al. scale their boxes (the factor
v_t(200 um)/v_t(61.3 um) = 5.77), at the same cells across, depth in
cells and parcels per cell, for the same number of relaxation times
tau_R; a filter width b is given for them in metres as for any run.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Sequence

import math

from dsmcparcel.physics import relaxation_time
from dsmcparcel.riser import PRESETS, RiserParameters
from dsmcparcel.runs import RunSpec
from dsmcparcel.sweep import SweepError, estimated_cost

STUDY = "cluster_size"

WIDTH, HEIGHT, DEPTH = 0.2, 0.25, 2.5e-3
CELLS: tuple[int, ...] = (20, 40, 80, 160)
#: None: no filter (Eq. 16-17 as Tanaka et al. write them); else b [m]
FILTER_WIDTHS: tuple[float | None, ...] = (None, 2.5e-3, 5e-3)
PARCELS_PER_CELL = 8
#: The particles of Fig. 2 (the d61um preset); the others are scaled from them
REFERENCE_PARTICLES = "d61um"
PARTICLES: tuple[str, ...] = ("d61um", "d200um")
#: The simulated time of the 61.3 um runs [s]; the other sizes run as many tau_R
END_TIME = 3.0
WRITE_INTERVAL = 0.25
SNAPSHOT_INTERVAL = 0.01


def filter_label(width: float | None) -> str:
    return "none" if width is None else f"b{width * 1e3:g}mm"


def run_name(cells: int, width: float | None, parcels_per_cell: float = PARCELS_PER_CELL,
             particles: str = REFERENCE_PARTICLES) -> str:
    prefix = "" if particles == REFERENCE_PARTICLES else f"{particles}-"
    return f"{prefix}cells{cells}-{filter_label(width)}-ppc{parcels_per_cell:g}"


def _rounded(value: float, unit: float) -> float:
    """A scaled length or time to a round number of ``unit`` (the reference size's are exact)."""
    return round(round(value / unit) * unit, 12)


def _terminal_velocity(particles: str) -> float:
    """The terminal velocity of one of the study's sizes; SweepError naming them for another."""
    if particles not in PRESETS or particles not in PARTICLES:
        raise SweepError(f"{STUDY}: particles {particles!r}: one of {', '.join(PARTICLES)}")
    return PRESETS[particles].terminal_velocity


def box_scale(particles: str) -> float:
    """The factor of a size's box over Fig. 2's: sqrt(l_R / l_R(61.3 um)) = v_t / v_t(61.3 um)."""
    return _terminal_velocity(particles) / _terminal_velocity(REFERENCE_PARTICLES)


def time_scale(particles: str) -> float:
    """The factor of a size's simulated time over the 61.3 um runs': tau_R / tau_R(61.3 um)."""
    return relaxation_time(_terminal_velocity(particles)) / relaxation_time(_terminal_velocity(REFERENCE_PARTICLES))


def run_params(cells: int, width: float | None, parcels_per_cell: float = PARCELS_PER_CELL,
               end_time: float = END_TIME, box: tuple[float, float] = (WIDTH, HEIGHT),
               particles: str = REFERENCE_PARTICLES) -> RiserParameters:
    length, duration = box_scale(particles), time_scale(particles)
    end = _rounded(end_time * duration, 1e-3)
    base = dataclasses.replace(
        PRESETS[particles], width=_rounded(box[0] * length, 1e-4), height=_rounded(box[1] * length, 1e-4),
        depth=_rounded(DEPTH * length, 1e-4), ny=cells, nz=cells,
        parcels=int(round(parcels_per_cell * cells * cells)), end_time=end,
        write_interval=min(_rounded(WRITE_INTERVAL * duration, 1e-3), end))
    if width is None:
        return base
    fields = {f.name for f in dataclasses.fields(RiserParameters)}
    if "filter_width" not in fields:
        raise SweepError(f"{STUDY}: this build's case writer has no coupling filter; "
                         f"run the filter-off runs only (--filter-widths none)")
    return dataclasses.replace(base, filter_width=width)


def study_specs(cells: Iterable[int] = CELLS, widths: Iterable[float | None] = FILTER_WIDTHS,
                end_time: float = END_TIME, box: tuple[float, float] = (WIDTH, HEIGHT),
                parcels_per_cell: Iterable[float] = (PARCELS_PER_CELL,),
                particles: Iterable[str] = (REFERENCE_PARTICLES,)) -> list[RunSpec]:
    """The runs, cheapest first: every size, grid, filter width (None: the filter off) and
    parcels per cell asked for."""
    if not end_time > 0 or not all(x > 0 for x in box):
        raise SweepError(f"{STUDY}: the end time and the box must be positive")
    specs = []
    for size in particles:
        duration = time_scale(size)
        snapshot = _rounded(min(SNAPSHOT_INTERVAL, end_time / 20) * duration, 1e-3)
        for n in cells:
            if n < 2:
                raise SweepError(f"{STUDY}: {n} cells across: at least 2")
            for b in widths:
                if b is not None and not (b > 0 and math.isfinite(b)):
                    raise SweepError(f"{STUDY}: a filter width must be positive, not {b:g} m")
                for ppc in parcels_per_cell:
                    if not (ppc > 0 and math.isfinite(ppc)):
                        raise SweepError(f"{STUDY}: parcels per cell must be positive, not {ppc:g}")
                    try:
                        specs.append(RunSpec(run_name(n, b, ppc, size),
                                             run_params(n, b, ppc, end_time, box, size), snapshot))
                    except ValueError as error:
                        raise SweepError(f"{STUDY}: {error}") from error
    return sorted(specs, key=estimated_cost)


def parse_widths(text: str) -> Sequence[float | None]:
    return [None if w.strip() == "none" else float(w) * 1e-3 for w in text.split(",") if w.strip()]
