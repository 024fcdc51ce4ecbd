"""The riser's error against its run time, the study's matrix: parcels per cell, cells,
the collision time-step limit, the random seed and the box, one axis at a
time around a reference run.

The reference is Tanaka et al.'s 61.3 um riser at its mean solid fraction 0.004
(Table 1) in half of Fig. 2's box each way (0.1 x 0.125 m, 40 x 40 cells:
Fig. 2's cell size), 25 parcels per cell, ``maxCollisionProbability`` 0.2,
seed 1.  The ``box`` axis doubles the box (Fig. 2's own, 80 x 80 cells) at
the same cells and parcels per cell, to show whether the half box changes
the statistics.  A run is named for its setting, so the reference is one
run shared by every axis.

The statistics do depend on the box (the box axis: Fig. 2's box clusters
more than its half), so the parcels-per-cell and cells axes are swept a
second time around Fig. 2's box itself (``FIG2_BOX``: 80 x 80 cells at the
reference's cell size, the box axis's run as its reference), as far as
runs of about an hour on 2 cores reach (50 parcels per cell, 320,000
parcels; 400 there would be 2.6 million).  These axes are named
``<axis>@box2``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass

from dsmcparcel.riser import PRESETS, RiserParameters
from dsmcparcel.runs import RunSpec
from dsmcparcel.sweep import SweepError, estimated_cost

__all__ = ["AXES", "DEFAULT_VALUES", "FIG2_BOX", "FIG2_BOX_VALUES", "STUDY", "Setting", "base_axis", "study_specs"]

STUDY = "riser_resolution"

#: Sweep axes and the reference value of each
AXES: dict[str, float] = {
    "parcels_per_cell": 25,
    "cells": 40,
    "max_collision_probability": 0.2,
    "seed": 1,
    "box": 1,
}

#: The values each axis takes by default.  No 160 cells: the box is one cell thick, so at
#: 25 parcels per cell a parcel would stand for 0.4 particles there, which the case writer
#: refuses (dsmcparcel.riser)
DEFAULT_VALUES: dict[str, tuple[float, ...]] = {
    "parcels_per_cell": (6, 12, 25, 50, 100, 200, 400),
    "cells": (20, 40, 80),
    "max_collision_probability": (0.1, 0.2, 0.4, 0.8),
    "seed": (1, 2, 3, 4),
    "box": (1, 2),
}

#: The second reference, Fig. 2's box (twice the reference each way), and the values
#: of the axes swept around it
FIG2_BOX = 2
FIG2_BOX_VALUES: dict[str, tuple[float, ...]] = {
    "parcels_per_cell": (6, 12, 25, 50),
    "cells": (20, 40),
}

#: Reference box (half of Fig. 2's each way) and its cells
REFERENCE_WIDTH = 0.1
REFERENCE_HEIGHT = 0.125


@dataclass(frozen=True)
class Setting:
    parcels_per_cell: float = AXES["parcels_per_cell"]
    cells: int = int(AXES["cells"])
    max_collision_probability: float = AXES["max_collision_probability"]
    seed: int = int(AXES["seed"])
    box: int = int(AXES["box"])

    @staticmethod
    def of(params: RiserParameters) -> Setting:
        """The setting that ``params`` were made from (the inverse of ``params``)."""
        box = round(params.width / REFERENCE_WIDTH)
        return Setting(parcels_per_cell=params.parcels / (params.ny * params.nz), cells=params.ny // box,
                       max_collision_probability=params.max_collision_probability, seed=params.seed, box=box)

    @property
    def name(self) -> str:
        return (f"ppc{self.parcels_per_cell:g}-cells{self.cells}-P{self.max_collision_probability:g}"
                f"-seed{self.seed}-box{self.box}")

    def params(self, end_time: float, write_interval: float) -> RiserParameters:
        n = self.cells * self.box
        return dataclasses.replace(
            PRESETS["d61um"],
            width=REFERENCE_WIDTH * self.box, height=REFERENCE_HEIGHT * self.box, ny=n, nz=n,
            parcels=int(round(self.parcels_per_cell * n * n)),
            max_collision_probability=self.max_collision_probability, seed=self.seed,
            end_time=end_time, write_interval=write_interval,
        )


def _check_values(axis: str, values: Sequence[float]) -> None:
    if axis not in AXES:
        raise SweepError(f"{STUDY}: unknown axis {axis!r} (axes: {', '.join(AXES)})")
    if not values:
        raise SweepError(f"{STUDY}: axis {axis} has an empty list of values")
    for v in values:
        bad = {
            "parcels_per_cell": v < 1,
            "cells": v < 2 or v != int(v),
            "max_collision_probability": not 0 < v <= 1,
            "seed": v < 0 or v != int(v),
            "box": v < 1 or v != int(v),
        }[axis]
        if bad:
            what = {"parcels_per_cell": "at least one parcel per cell",
                    "cells": "a whole number of cells, at least 2",
                    "max_collision_probability": "in (0, 1]",
                    "seed": "a non-negative whole number",
                    "box": "a whole number of reference boxes, at least 1"}[axis]
            raise SweepError(f"{STUDY}: axis {axis} value {v:g} is not {what}")


def base_axis(name: str) -> str:
    """The axis of a sweep's name: ``cells`` of ``cells@box2``."""
    return name.partition("@")[0]


def study_specs(
    axes: dict[str, Sequence[float]] | None = None,
    *,
    end_time: float = 4.0,
    write_interval: float = 0.25,
    snapshot_interval: float = 0.01,
    reference: Setting = Setting(),
    fig2_box_axes: dict[str, Sequence[float]] | None = None,
) -> tuple[list[RunSpec], dict[str, list[str]]]:
    """The runs (cheapest first) and, per sweep, the run names along it in axis order.

    ``axes`` are swept around ``reference``, ``fig2_box_axes`` (default
    FIG2_BOX_VALUES when ``axes`` is the default too, else none) around the
    same setting in Fig. 2's box, as sweeps named ``<axis>@box2``."""
    if fig2_box_axes is None:
        fig2_box_axes = FIG2_BOX_VALUES if axes is None else {}
    axes = dict(DEFAULT_VALUES if axes is None else axes)
    sweeps: list[tuple[str, str, Sequence[float], Setting]] = [(a, a, v, reference) for a, v in axes.items()]
    fig2 = dataclasses.replace(reference, box=FIG2_BOX)
    for axis, values in fig2_box_axes.items():
        if axis == "box":
            raise SweepError(f"{STUDY}: the box axis cannot be swept around Fig. 2's box")
        sweeps.append((f"{axis}@box{FIG2_BOX}", axis, values, fig2))
    for _, axis, values, _ in sweeps:
        _check_values(axis, values)
    settings: dict[str, Setting] = {}
    along: dict[str, list[str]] = {}
    for sweep, axis, values, around in sweeps:
        names = []
        for v in sorted(values):
            kind = type(getattr(around, axis))
            setting = dataclasses.replace(around, **{axis: kind(v)})
            settings[setting.name] = setting
            names.append(setting.name)
        along[sweep] = names
    try:
        specs = [RunSpec(name, s.params(end_time, write_interval), snapshot_interval) for name, s in settings.items()]
    except ValueError as error:
        raise SweepError(f"{STUDY}: {error}") from error
    specs.sort(key=estimated_cost)
    return specs, along
