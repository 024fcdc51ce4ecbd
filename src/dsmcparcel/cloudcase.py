"""Cases for ``dsmcCloudFoam``: the spinning cloud alone in a prescribed gas.

Used by the verification tests of the forces, the torque and the DSMC
collisions and by their convergence studies: the gas is frozen (still,
uniform or sheared), one-way coupled.  Also the single-particle references
they compare with (drag per unit mass and slip, Table 1's terminal
velocity), and running the cloud on given parcels and reading them back.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np
from foamlib import FoamFile
from numpy.typing import ArrayLike

from .foamdicts import PERIODIC_BOX_BOUNDARY, write_dict, write_vol_field
from .io import read_positions
from .lagrangian import read_parcel_field, write_cloud
from .mesh import PeriodicBox
from .openfoam import FoamRun, run_application
from .physics import STANDARD_GRAVITY, drag_coefficient, terminal_velocity

#: Tanaka et al., Table 1
RHO_GAS = 1.205
MU_GAS = 1.81e-5
RHO_PARTICLE = 1780.0
GRAVITY = (0.0, 0.0, -STANDARD_GRAVITY)

DIM_VELOCITY = (0, 1, -1, 0, 0, 0, 0)
DIM_PRESSURE_GRADIENT = (1, -2, -2, 0, 0, 0, 0)


@dataclass
class CloudSettings:
    """What goes into constant/cloudProperties."""

    forces: Mapping[str, Any] = field(default_factory=dict)
    torque_model: str = "none"
    torque_coeffs: Mapping[str, Any] | None = None
    collision_model: str = "none"
    collision_coeffs: Mapping[str, Any] | None = None
    coupled: bool = False
    rho0: float = RHO_PARTICLE
    integration: str = "analytical"
    interpolation: str = "cell"
    max_co: float = 0.3

    def dictionary(self) -> dict[str, Any]:
        sub_models: dict[str, Any] = {
            "particleForces": {name: (dict(c) if c else None) for name, c in self.forces.items()},
            "injectionModels": {},
            "dispersionModel": "none",
            "patchInteractionModel": "none",
            "stochasticCollisionModel": self.collision_model,
            "surfaceFilmModel": "none",
            "torqueModel": self.torque_model,
        }
        if self.collision_coeffs is not None:
            sub_models[f"{self.collision_model}Coeffs"] = dict(self.collision_coeffs)
        if self.torque_model != "none":
            sub_models[f"{self.torque_model}Coeffs"] = dict(self.torque_coeffs or {})
        return {
            "solution": {
                "active": True,
                "coupled": self.coupled,
                "transient": True,
                "cellValueSourceCorrection": False,
                "maxCo": self.max_co,
                "interpolationSchemes": {
                    name: self.interpolation for name in ("rho", "U", "mu", "gradp", "curlUc", "gradUc")
                },
                "integrationSchemes": {"U": self.integration},
                "sourceTerms": {"schemes": {"U": ("semiImplicit", 1)}},
            },
            "constantProperties": {
                "parcelTypeId": 0,
                "rhoMin": 1e-15,
                "minParcelMass": 1e-30,
                "rho0": self.rho0,
            },
            "subModels": sub_models,
            "cloudFunctions": {},
        }


def write_system(case: Path, *, end_time: float, delta_t: float, write_interval: float,
                 application: str = "dsmcCloudFoam") -> None:
    """controlDict, fvSchemes and fvSolution for a cloud-only run."""
    write_dict(
        case / "system" / "controlDict",
        {
            "application": application,
            "startFrom": "startTime",
            "startTime": 0,
            "stopAt": "endTime",
            "endTime": end_time,
            "deltaT": delta_t,
            "writeControl": "adjustable" if application != "dsmcCloudFoam" else "runTime",
            "writeInterval": write_interval,
            "purgeWrite": 0,
            "writeFormat": "ascii",
            "writePrecision": 12,
            "writeCompression": False,
            "timeFormat": "general",
            "timePrecision": 8,
            "runTimeModifiable": False,
        },
    )
    write_dict(
        case / "system" / "fvSchemes",
        {
            "ddtSchemes": {"default": "Euler"},
            "gradSchemes": {"default": ("Gauss", "linear")},
            "divSchemes": {"default": "none"},
            "laplacianSchemes": {"default": ("Gauss", "linear", "corrected")},
            "interpolationSchemes": {"default": "linear"},
            "snGradSchemes": {"default": "corrected"},
        },
    )
    write_dict(case / "system" / "fvSolution", {"solvers": {}})


def write_cloud_case(
    case_dir: str | Path,
    box: PeriodicBox,
    settings: CloudSettings,
    *,
    end_time: float,
    delta_t: float,
    write_interval: float | None = None,
    gas_velocity: ArrayLike = (0.0, 0.0, 0.0),
    gradp: ArrayLike | None = None,
    rho_gas: float = RHO_GAS,
    mu_gas: float = MU_GAS,
    gravity: Sequence[float] = GRAVITY,
) -> Path:
    """Write a complete dsmcCloudFoam case (mesh included, no parcels).

    ``gas_velocity`` is a vector or one per cell; ``gradp`` [Pa/m] likewise,
    or None for the hydrostatic gradient of a still gas.
    """
    case = Path(case_dir)
    case.mkdir(parents=True, exist_ok=True)
    write_system(case, end_time=end_time, delta_t=delta_t, write_interval=write_interval or end_time)
    box.write(case)
    write_gravity(case, gravity)
    write_dict(case / "constant" / "gasProperties", {"rhoGas": rho_gas, "muGas": mu_gas})
    write_dict(case / "constant" / "cloudProperties", settings.dictionary())
    write_vol_field(case / "0" / "U", gas_velocity, DIM_VELOCITY, PERIODIC_BOX_BOUNDARY)
    if gradp is not None:
        write_vol_field(case / "0" / "gradp", gradp, DIM_PRESSURE_GRADIENT, PERIODIC_BOX_BOUNDARY)
    return case


def write_gravity(case: Path, gravity: Sequence[float] = GRAVITY) -> None:
    """constant/g (gravity along -z by default: z is the vertical)."""
    write_dict(
        case / "constant" / "g",
        {"dimensions": FoamFile.DimensionSet(length=1, time=-2), "value": list(gravity)},
        cls="uniformDimensionedVectorField",
    )


def uniform_parcels(box: PeriodicBox, n: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """n positions uniformly in the box (mid-plane in x) and their cells."""
    y = rng.uniform(0, box.width, n)
    z = rng.uniform(0, box.height, n)
    x = np.full(n, 0.5 * box.dx)
    return np.column_stack([x, y, z]), box.cell_of(y, z)


# ----- single-particle references (Table 1's gas and particles) ----------------

G = STANDARD_GRAVITY

#: The forces of a particle falling through the gas (Eq. 3-4 without the lifts)
FORCES_FALL = {"MorsiAlexanderDrag": None, "weight": None, "totalPressureGradient": None}


def drag_rate(d: float, slip: float) -> float:
    """Drag force per unit mass and unit slip velocity [1/s]:
    (1/2 rho_f |u_R| A C_D)/m = (3/4) mu C_D Re/(rho_p d^2) (Eq. 4)."""
    reynolds = RHO_GAS * slip * d / MU_GAS
    cd_re = 24.0 if reynolds <= 0 else drag_coefficient(reynolds) * reynolds
    return 0.75 * MU_GAS * cd_re / (RHO_PARTICLE * d * d)


def buoyant_gravity() -> float:
    """Weight minus buoyancy (the hydrostatic pressure gradient) per unit mass."""
    return G * (1 - RHO_GAS / RHO_PARTICLE)


def terminal_velocity_in_air(d: float) -> float:
    """Table 1's terminal velocity of a particle of diameter ``d``."""
    return terminal_velocity(d, RHO_PARTICLE, RHO_GAS, MU_GAS, G)


# ----- running the cloud on given parcels ----------------------------------------


def cloud_wall_time(log: str) -> float:
    """The cloud time loop's own wall time that dsmcCloudFoam prints."""
    match = re.search(r"dsmcCloudFoam: wall time (\S+) s", log)
    if not match:
        raise ValueError("dsmcCloudFoam did not print its wall time")
    return float(match.group(1))


def run_cloud(case: Path, box: PeriodicBox, settings: CloudSettings, positions: ArrayLike, U: ArrayLike, d: float,
              *, omega: ArrayLike | None = None, end_time: float, delta_t: float,
              write_interval: float | None = None, gas_velocity: ArrayLike = (0.0, 0.0, 0.0),
              debug_switches: Mapping[str, Any] | None = None, check: bool = True,
              wrapper: Sequence[str] = (), timeout: float = 300) -> FoamRun:
    """Write a dsmcCloudFoam case with these parcels (one particle each) and
    run it (under ``wrapper``, such as callgrind, if given)."""
    write_cloud_case(case, box, settings, end_time=end_time, delta_t=delta_t,
                     write_interval=write_interval or end_time, gas_velocity=gas_velocity)
    if debug_switches:
        with FoamFile(case / "system" / "controlDict") as control:
            control["DebugSwitches"] = dict(debug_switches)
    points = np.asarray(positions, dtype=float).reshape(-1, 3)
    write_cloud(case, "0", points, box.cell_of(points[:, 1], points[:, 2]), U, d, RHO_PARTICLE, 1.0, omega=omega)
    return run_application(case, "dsmcCloudFoam", timeout=timeout, check=check, wrapper=wrapper)


def written_times(case: Path) -> list[str]:
    """The time folders holding the cloud, after 0, in order."""
    names = [p.name for p in case.iterdir() if p.is_dir() and (p / "lagrangian" / "cloud").is_dir()]
    return sorted((n for n in names if float(n) > 0), key=float)


def parcel_field(case: Path, time_name: str, field: str) -> np.ndarray:
    """A per-parcel field in origId order."""
    order = np.argsort(read_parcel_field(case, time_name, "origId").astype(int).ravel())
    return read_parcel_field(case, time_name, field)[order]


def parcel_positions(case: Path, time_name: str) -> np.ndarray:
    """Positions (dsmcparcel.io.read_positions) in origId order."""
    order = np.argsort(read_parcel_field(case, time_name, "origId").astype(int).ravel())
    return read_positions(case, time_name)[order]


def mid_plane(n: int, box: PeriodicBox, y: ArrayLike, z: ArrayLike) -> np.ndarray:
    """``n`` points in the box's mid-plane (x) at (y, z)."""
    return np.column_stack([np.full(n, 0.5 * box.dx), np.broadcast_to(y, (n,)), np.broadcast_to(z, (n,))])
