"""2D against 3D at Tanaka et al.'s 61.3 um conditions, the study's matrix: how
much of the paper's picture is two-dimensional.

The matrix: the same box in the y-z plane, 60 mm wide and 75 mm high, in
the cells of Fig. 2 and of the campaign (2.5 mm) and at the campaign's 12
parcels per cell and collision time-step limit, run for 200 relaxation
times tau_R and sampled every tau_R/2:

* ``2d-seed1``, ``2d-seed2``: the paper's one-cell-thick box (24 x 30 cells);
* ``3d``, ``3d-seed2``: the same box 60 mm deep (24 x 24 x 30 cells),
  triply periodic.
"""

from __future__ import annotations

import dataclasses

from dsmcparcel.physics import STANDARD_GRAVITY
from dsmcparcel.riser import PRESETS, RiserParameters
from dsmcparcel.runs import RunSpec
from dsmcparcel.sweep import SweepError

__all__ = ["CELL", "HEIGHT", "PARCELS_PER_CELL", "STUDY", "WIDTH", "dimension_specs"]

STUDY = "dimension_study"

WIDTH, HEIGHT, CELL = 0.06, 0.075, 2.5e-3
PARCELS_PER_CELL = 12
MAX_COLLISION_PROBABILITY = 0.2


def dimension_specs(relaxation_times: float = 200.0, cell: float = CELL, width: float = WIDTH,
                    height: float = HEIGHT, parcels_per_cell: float = PARCELS_PER_CELL) -> list[RunSpec]:
    """The study's runs: two 2D seeds and two 3D ones, the 3D box as deep as it is wide."""
    if not relaxation_times > 0:
        raise SweepError(f"{STUDY}: the run length must be positive, not {relaxation_times:g} tau_R")
    ny, nz = round(width / cell), round(height / cell)
    if ny < 2 or nz < 2:
        raise SweepError(f"{STUDY}: a {width:g} x {height:g} m box holds fewer than 2 cells of {cell:g} m")
    base = PRESETS["d61um"]
    tau_r = base.terminal_velocity / STANDARD_GRAVITY
    common = dataclasses.replace(
        base, width=width, height=height, ny=ny, nz=nz, parcels=int(round(parcels_per_cell * ny * nz)),
        max_collision_probability=MAX_COLLISION_PROBABILITY,
        end_time=round(relaxation_times * tau_r, 4), write_interval=round(min(10, relaxation_times) * tau_r, 4),
        max_delta_t=min(2e-3, round(tau_r / 10, 6)))
    snapshot = round(tau_r / 2, 5)

    def spec(name: str, nx: int, seed: int) -> RunSpec:
        params: RiserParameters = dataclasses.replace(common, nx=nx, seed=seed,
                                                      parcels=int(round(parcels_per_cell * nx * ny * nz)))
        return RunSpec(name, params, snapshot)

    return [spec("2d-seed1", 1, 1), spec("2d-seed2", 1, 2), spec("3d", ny, 1), spec("3d-seed2", ny, 2)]
