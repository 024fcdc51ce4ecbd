"""The coupled solver on the corners a user will try: the stability map's corners.

Each corner is a small riser (10x10 cells unless said) changed in one thing
from a base that is Tanaka et al.'s 61.3 um riser at alpha 0.004: the particle
diameter (1 um at mass loading above 10, where tau_p is far below any step,
up to 2 mm), the mean solid fraction (1e-5 to 0.3, with and without the
packing stress), the superficial velocity (up to 50 m/s), e = 0 and 1, mu_F
up to 1e6, 1 to 1000 parcels per cell, and fixed steps far above each
physical limit.  The base collides with noTimeCounter, which conserves
momentum pair by pair, so the momentum residual measures the coupling and
not the DSMC noise; one corner runs modified Nanbu to show that noise.

Every corner runs to max(5 tau_R, 0.05 s) of simulated time.  A corner
outside the method is refused by the case writer before anything is
written (dsmcparcel.riser's limits); the record keeps the message.  For
each run the record has whether it completed without NaN, the largest
momentum residual |M dv/dt - (-dp/dz V - W)| / W over its steps (and its
RMS), whether the parcel count stayed exact, the time-step limit that bound
most often, the step count and the wall time.
"""

from __future__ import annotations

import dataclasses
import math
import shutil
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from foamlib import FoamFile

from dsmcparcel.balance import series_residual
from dsmcparcel.openfoam import run_application
from dsmcparcel.physics import STANDARD_GRAVITY
from dsmcparcel.riser import TANAKA_FORCES, RiserParameters, write_riser_case
from dsmcparcel.series import SeriesError, read_riser_series

__all__ = ["BASE", "CORNERS", "STUDY", "Corner", "markdown", "run_corner"]

STUDY = "stability_map"

#: The packing stress of the 389-particle scene (dsmcparcel.riser's suspension389 presets)
PACKING_STRESS = {"type": "exponential", "alphaPacked": 0.64, "preExp": 50.0, "expMax": 20.0, "g0": 400.0}

BASE = RiserParameters(
    ny=10, nz=10, parcels=1000, width=0.025, height=0.03125, solid_fraction=0.004,
    fluctuation_velocity=0.05, forces=TANAKA_FORCES, torque_model="viscousTorque",
    collision_model="noTimeCounter", end_time=0.05, write_interval=0.05,
)


@dataclass(frozen=True)
class Corner:
    name: str
    what: str  # the class of corner (one test per class)
    changes: dict[str, Any] = field(default_factory=dict)  # RiserParameters fields
    controls: dict[str, Any] = field(default_factory=dict)  # controlDict entries (fixed steps)
    source_schemes: dict[str, Any] = field(default_factory=dict)  # cloudProperties solution/sourceTerms/schemes

    def params(self) -> RiserParameters:
        """The corner's parameters; a ValueError names what the case writer refuses."""
        params = dataclasses.replace(BASE, **self.changes)
        tau_r = params.terminal_velocity / STANDARD_GRAVITY
        end = max(5 * tau_r, 0.05)
        return dataclasses.replace(params, end_time=end, write_interval=end)


CORNERS: tuple[Corner, ...] = (
    Corner("base", "base"),
    Corner("modifiedNanbu", "base", {"collision_model": "modifiedNanbu"}),
    Corner("d1um-loading15", "stiff coupling", {"diameter": 1e-6, "solid_fraction": 0.01}),
    Corner("d1um-loading15-fixed-dt1e-3", "stiff coupling", {"diameter": 1e-6, "solid_fraction": 0.01},
           {"adjustTimeStep": False, "deltaT": 1e-3}),
    Corner("d1um-loading15-explicit-source", "diverging coupling", {"diameter": 1e-6, "solid_fraction": 0.01,
                                                                    "collision_model": "none", "max_delta_t": 2e-5},
           {}, {"U": ("explicit", 1)}),
    Corner("d2mm", "large particles", {"diameter": 2e-3, "width": 0.1, "height": 0.125, "superficial_velocity": 10.0,
                                        "parcels": 100}),
    Corner("d2cm-in-2.5mm-cells", "refused", {"diameter": 0.02}),
    Corner("alpha1e-5", "dilute", {"solid_fraction": 1e-5, "parcels": 100}),
    Corner("alpha1e-5-1000-parcels", "refused", {"solid_fraction": 1e-5}),
    Corner("alpha0.1", "dense", {"solid_fraction": 0.1}),
    Corner("alpha0.3", "dense", {"solid_fraction": 0.3}),
    Corner("alpha0.3-packing-stress", "dense", {"solid_fraction": 0.3, "particle_stress": PACKING_STRESS}),
    Corner("Us50", "fast gas", {"superficial_velocity": 50.0}),
    Corner("Us50-tolerance1e-5", "fast gas", {"superficial_velocity": 50.0}, {"drivingGradientTolerance": 1e-5}),
    Corner("Us50-no-extra-correctors", "fast gas", {"superficial_velocity": 50.0}, {"drivingGradientTolerance": 0}),
    Corner("e0", "inelastic", {"restitution": 0.0, "solid_fraction": 0.05}),
    Corner("e1", "elastic", {"restitution": 1.0, "solid_fraction": 0.05}),
    Corner("muF1e6", "huge friction", {"friction": 1e6, "solid_fraction": 0.05}),
    Corner("ppc1", "parcels per cell", {"parcels": 100}),
    Corner("ppc1000", "refused", {"parcels": 100_000}),
    Corner("ppc1000-alpha0.01", "parcels per cell", {"parcels": 100_000, "solid_fraction": 0.01}),
    Corner("fixed-dt1.5e-3-alpha0.05", "fixed oversize step", {"solid_fraction": 0.05},
           {"adjustTimeStep": False, "deltaT": 1.5e-3}),
    Corner("fixed-dt1e-2", "fixed oversize step", {}, {"adjustTimeStep": False, "deltaT": 1e-2}),
    Corner("fixed-dt1e-2-alpha0.05", "fixed oversize step", {"solid_fraction": 0.05},
           {"adjustTimeStep": False, "deltaT": 1e-2}),
    Corner("fixed-dt5e-2-Us50", "fixed oversize step", {"superficial_velocity": 50.0},
           {"adjustTimeStep": False, "deltaT": 5e-2}),
)


def _first_error(log: str) -> str:
    """The first line of OpenFOAM's FATAL message, or the signal, from a log."""
    lines = log.splitlines()
    for k, line in enumerate(lines):
        if "FOAM FATAL" in line:
            following = [t.strip() for t in lines[k + 1:k + 6] if t.strip()]
            return following[0] if following else line.strip()
    for line in reversed(lines):
        if "Floating point exception" in line or "Segmentation" in line or "sigFpe" in line:
            return line.strip()
    return lines[-1].strip() if lines else ""


def run_corner(corner: Corner, runs: Path) -> dict[str, Any]:
    case = runs / corner.name
    row: dict[str, Any] = {"corner": corner.name, "class": corner.what, "changes": corner.changes,
                           "controls": corner.controls}
    try:
        params = corner.params()
    except ValueError as error:
        row.update(outcome="refused", message=str(error), written=case.exists())
        return row
    if case.exists():
        shutil.rmtree(case)
    write_riser_case(case, params)
    if corner.controls:
        with FoamFile(case / "system" / "controlDict") as control:
            for key, value in corner.controls.items():
                control[key] = value
    if corner.source_schemes:
        with FoamFile(case / "constant" / "cloudProperties") as cloud:
            for key, value in corner.source_schemes.items():
                cloud["solution", "sourceTerms", "schemes", key] = value
    run = run_application(case, "dsmcParcelFoam", check=False)
    code, wall, text = run.returncode, run.wall_time, run.log
    row.update(end_time=params.end_time, wall_time=wall, exit_code=code,
               tau_p=params.particle_density * params.diameter**2 / (18 * params.gas_viscosity))
    try:
        series = read_riser_series(case)
    except SeriesError:
        series = None
    if series is not None and len(series["time"]) > 1:
        numbers = np.column_stack([series[k] for k in ("dpdz", "particleMeanU", "slip", "deltaT")])
        residual, rate = series_residual(params, series)
        limits = Counter(series["deltaTLimit"].tolist())
        row.update(
            steps=int(len(series["time"])), reached=float(series["time"][-1]),
            nan=bool(not np.all(np.isfinite(numbers))),
            residual_max=float(np.nanmax(residual)), residual_rms=float(np.sqrt(np.nanmean(residual**2))),
            rate_max=rate, parcels_exact=bool(np.all(series["parcels"] == params.parcels)),
            binding_limit=limits.most_common(1)[0][0], delta_t_min=float(series["deltaT"].min()),
            delta_t_max=float(series["deltaT"].max()), clipped_max=int(series["clippedCells"].max()),
        )
    if code != 0:
        row.update(outcome="stopped", message=_first_error(text))
    elif row.get("nan", True):
        row.update(outcome="NaN" if row.get("nan") else "no output")
    elif row["reached"] < params.end_time * (1 - 1e-6) - row["delta_t_max"]:
        row.update(outcome="short", message=f"reached {row['reached']:g} of {params.end_time:g} s")
    else:
        row.update(outcome="completed")
    return row


def markdown(rows: list[dict[str, Any]], commit: str, findings: bool = False) -> str:
    lines = [
        "# Stability map of the coupled solver", "",
        *(["What these results show, in words: [findings.md](findings.md).", ""] if findings else []),
        f"`studies/stability_map.py`, commit `{commit}`. Each corner changes the base (61.3 um, alpha 0.004, "
        "10x10 cells of 2.5 mm, 1000 parcels, every force of Tanaka et al., the torque, noTimeCounter collisions, "
        "adaptive step) in what its name says and runs to max(5 tau_R, 0.05 s). Residual: "
        "|M dv/dt - (-dp/dz V - W)| / W over the steps.", "",
        "| corner | outcome | binding limit | steps | residual max | residual RMS | parcels exact | clipped cells | wall [s] | message |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]

    def f(value: Any, spec: str) -> str:
        return format(value, spec) if isinstance(value, (int, float)) and math.isfinite(value) else "-"

    for r in rows:
        lines.append(
            f"| {r['corner']} | {r['outcome']} | {r.get('binding_limit', '-')} | {r.get('steps', '-')} | "
            f"{f(r.get('residual_max'), '.2e')} | {f(r.get('residual_rms'), '.2e')} | "
            f"{r.get('parcels_exact', '-')} | {r.get('clipped_max', '-')} | {f(r.get('wall_time'), '.1f')} | "
            f"{r.get('message', '')} |")
    return "\n".join(lines) + "\n"
