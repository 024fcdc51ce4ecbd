"""The cluster campaign's matrix: the V-cluster width against the mean solid
fraction (Fig. 5) and the relaxation distance (Fig. 6), V against inverse-V
velocities (Fig. 3), and whether the answer follows the box and the grid.

The matrix: Table 1's three particle sizes (61.3, 200, 500 um at superficial
velocities 0.6, 2 and 5 m/s), each at several mean solid fractions, in a
box scaled with sqrt(l_R) from half of Fig. 2's (0.1 x 0.125 m for 61.3 um;
the presets' boxes halved each way) at 40 x 40 cells: the cell size of the
presets and of Fig. 2, a quarter of their cells.  Every run lasts the same
number of relaxation times tau_R = v_t/g (200: the 61.3 um riser needs about 70 to settle, studies/results/riser_resolution), samples its cell fields every
tau_R/2 and writes a restart every 10 tau_R.

The grid variants break the coupling between the cell size and sqrt(l_R)
that the scaled boxes impose: for two sizes the same box at half and at
twice the cells (20 x 20 and 80 x 80), at the same parcels per cell.  The
box variants ask whether the answer follows the box (the resolution study
found Fig. 2's box clusters more than its half): a box twice as wide and
high at the same cell size and parcels per cell, by default for 61.3 um
only (DEFAULT_BOX_VARIANTS; the 200 um one is offered, not run by default).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

from dsmcparcel.physics import STANDARD_GRAVITY, relaxation_distance, terminal_velocity
from dsmcparcel.riser import PRESETS, RiserParameters
from dsmcparcel.runs import RunSpec
from dsmcparcel.sweep import SweepError, estimated_cost

__all__ = ["BOX_VARIANTS", "DEFAULT_BOX_VARIANTS", "DEFAULT_FRACTIONS", "MAX_COLLISION_PROBABILITY", "PARCELS_PER_CELL",
           "REFERENCE_CELLS", "SIZES", "STUDY", "CampaignRun", "campaign_specs", "relaxation_distance_of",
           "terminal_velocity_of"]

STUDY = "cluster_campaign"

#: Table 1: diameter [m] and superficial gas velocity [m/s] by name
SIZES: dict[str, tuple[float, float]] = {"d61um": (61.3e-6, 0.6), "d200um": (200e-6, 2.0), "d500um": (500e-6, 5.0)}

#: Mean solid fractions by default (Fig. 2 is at 0.004)
DEFAULT_FRACTIONS: tuple[float, ...] = (0.002, 0.004, 0.01)

#: Extra fractions for the cheapest size: where the model stops being valid
EXTRA_FRACTIONS: dict[str, tuple[float, ...]] = {"d61um": (0.02,)}

#: Sizes and the fraction at which the grid variants run, and their cells
GRID_VARIANTS: dict[str, tuple[float, tuple[int, ...]]] = {"d61um": (0.004, (20, 80)), "d200um": (0.004, (20, 80))}

#: Sizes and the fraction at which a box variant can run, and the box's factor (each way)
BOX_VARIANTS: dict[str, tuple[float, int]] = {"d61um": (0.004, 2), "d200um": (0.004, 2)}

#: The box variants run by default: the 200 um one (80 x 80 cells, 76,800
#: parcels for 22 s) costs about 4.8 h of one core, more than the rest of
#: the campaign's 200 um runs together; ``--box-variants d61um,d200um`` adds it
DEFAULT_BOX_VARIANTS: tuple[str, ...] = ("d61um",)

REFERENCE_BOX = (0.1, 0.125)  # m, 61.3 um: half of Fig. 2's box each way
REFERENCE_CELLS = 40
PARCELS_PER_CELL = 12
MAX_COLLISION_PROBABILITY = 0.2


@dataclass(frozen=True)
class CampaignRun:
    size: str
    solid_fraction: float
    cells: int = REFERENCE_CELLS
    reference: int = REFERENCE_CELLS  # the campaign's main grid
    box: int = 1  # the box's factor each way over the size's scaled box (same cell size)

    @property
    def is_variant(self) -> bool:
        """A grid variant: another cell size in the same box."""
        return self.cells != self.reference * self.box

    @property
    def is_box_variant(self) -> bool:
        return self.box != 1

    @property
    def name(self) -> str:
        return f"{self.size}-alpha{self.solid_fraction:g}-cells{self.cells}" + (f"-box{self.box}" if self.box != 1 else "")


def terminal_velocity_of(size: str) -> float:
    """Morsi-Alexander terminal velocity of a Table 1 size [m/s]."""
    base = PRESETS["d61um"]
    return terminal_velocity(SIZES[size][0], base.particle_density, base.gas_density, base.gas_viscosity)


def relaxation_distance_of(size: str) -> float:
    """l_R = v_t^2/g (Eq. 18-19) of a Table 1 size [m]."""
    return relaxation_distance(terminal_velocity_of(size), STANDARD_GRAVITY)


def params_for(run: CampaignRun, relaxation_times: float, parcels_per_cell: float,
               max_collision_probability: float) -> tuple[RiserParameters, float]:
    """The riser parameters of ``run`` and its snapshot interval [s]."""
    diameter, superficial = SIZES[run.size]
    scale = math.sqrt(relaxation_distance_of(run.size) / relaxation_distance_of("d61um"))
    base = PRESETS["d61um"]
    tau_r = terminal_velocity_of(run.size) / STANDARD_GRAVITY
    params = dataclasses.replace(
        base, diameter=diameter, superficial_velocity=superficial, solid_fraction=run.solid_fraction,
        width=round(REFERENCE_BOX[0] * scale, 4) * run.box, height=round(REFERENCE_BOX[1] * scale, 4) * run.box,
        ny=run.cells, nz=run.cells, parcels=int(round(parcels_per_cell * run.cells**2)),
        max_collision_probability=max_collision_probability,
        end_time=round(relaxation_times * tau_r, 4),
        write_interval=round(min(10, relaxation_times) * tau_r, 4),
        max_delta_t=min(2e-3, round(tau_r / 10, 6)),
    )
    return params, round(tau_r / 2, 5)


def _fraction(alpha: float) -> float:
    """A mean solid fraction of the matrix, refused where no suspension can have it."""
    if not 0 < alpha < 0.64:
        raise SweepError(f"{STUDY}: mean solid fraction {alpha:g} is impossible (it must be in (0, 0.64))")
    return float(alpha)


def _variant_size(size: str, variants: str) -> str:
    if size not in SIZES:
        raise SweepError(f"{STUDY}: unknown particle size {size!r} in the {variants}")
    return size


def campaign_specs(
    sizes: Sequence[str] = tuple(SIZES),
    fractions: dict[str, Sequence[float]] | None = None,
    grid_variants: dict[str, tuple[float, Sequence[int]]] | None = None,
    box_variants: dict[str, tuple[float, int]] | None = None,
    *,
    relaxation_times: float = 200.0,
    parcels_per_cell: float = PARCELS_PER_CELL,
    max_collision_probability: float = MAX_COLLISION_PROBABILITY,
    cells: int = REFERENCE_CELLS,
) -> tuple[list[RunSpec], dict[str, CampaignRun]]:
    """The campaign's runs, cheapest first, and what each one is."""
    unknown = [s for s in sizes if s not in SIZES]
    if unknown:
        raise SweepError(f"{STUDY}: unknown particle size {unknown[0]!r} (sizes: {', '.join(SIZES)})")
    if not sizes:
        raise SweepError(f"{STUDY}: no particle sizes")
    if parcels_per_cell < 1:
        raise SweepError(f"{STUDY}: {parcels_per_cell:g} parcels per cell is below one")
    if not relaxation_times > 0:
        raise SweepError(f"{STUDY}: the run length must be positive, not {relaxation_times:g} tau_R")
    if cells < 2:
        raise SweepError(f"{STUDY}: {cells} cells is too few (at least 2 across and along the box)")
    if not 0 < max_collision_probability <= 1:
        raise SweepError(f"{STUDY}: maxCollisionProbability {max_collision_probability:g} is not in (0, 1]")
    if fractions is None:
        fractions = {s: DEFAULT_FRACTIONS + EXTRA_FRACTIONS.get(s, ()) for s in sizes}
    if grid_variants is None:
        grid_variants = {s: v for s, v in GRID_VARIANTS.items() if s in sizes}
    if box_variants is None:
        box_variants = {s: BOX_VARIANTS[s] for s in DEFAULT_BOX_VARIANTS if s in sizes}
    runs: dict[str, CampaignRun] = {}
    for size in sizes:
        for alpha in fractions.get(size, ()):
            run = CampaignRun(size, _fraction(alpha), cells, cells)
            runs[run.name] = run
    for size, (alpha, variant_cells) in grid_variants.items():
        size, alpha = _variant_size(size, "grid variants"), _fraction(alpha)
        for n in variant_cells:
            if n < 2:
                raise SweepError(f"{STUDY}: {n} cells is too few")
            run = CampaignRun(size, alpha, int(n), cells)
            runs[run.name] = run
    for size, (alpha, factor) in box_variants.items():
        size, alpha = _variant_size(size, "box variants"), _fraction(alpha)
        if factor < 2:
            raise SweepError(f"{STUDY}: a box variant's factor must be at least 2, not {factor}")
        run = CampaignRun(size, alpha, cells * int(factor), cells, int(factor))
        runs[run.name] = run
    specs = []
    try:
        for name, run in runs.items():
            params, snapshot = params_for(run, relaxation_times, parcels_per_cell, max_collision_probability)
            specs.append(RunSpec(name, params, snapshot))
    except ValueError as error:
        raise SweepError(f"{STUDY}: {error}") from error
    specs.sort(key=estimated_cost)
    return specs, runs
