"""Case template for dsmcParcelFoam: seed 000's doubly periodic riser.

``RiserParameters`` holds the physical parameters (defaults: Table 1 and
Fig. 2); ``write_riser_case`` writes a complete case: mesh, dictionaries,
gas fields and the initial parcels (uniform mean velocity plus a Gaussian
fluctuation per parcel, Sec. 3.1) at random positions or, for seed 001's
"regular" start (its Fig. 1a), on a staggered lattice.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
from foamlib import FoamFile

from .cloudcase import DIM_VELOCITY, CloudSettings, write_gravity, write_system
from .foamdicts import PERIODIC_BOX_BOUNDARY, write_dict, write_vol_field
from .initcloud import InitialCloud, write_initial_cloud, write_initial_cloud_dict
from .mesh import PeriodicBox
from .physics import terminal_velocity, uniform_suspension_slip

#: Kinematic pressure p/rho [m2/s2]
DIM_KINEMATIC_PRESSURE = (0, 2, -2, 0, 0, 0, 0)

#: Initial parcel positions the template writes
ARRANGEMENTS = ("random", "regular")

SEED_FORCES = ("MorsiAlexanderDrag", "totalPressureGradient", "weight", "MagnusLift", "SaffmanLift")


#: Largest particle diameter over the cell size: the void fraction of Eq. 16 puts each particle
#: into the cell that holds its centre; at d = cell/2 one particle already fills 6.5 % of a
#: cubic cell, and larger ones straddle cells the model does not spread them over
MAX_DIAMETER_PER_CELL = 0.5


@dataclass
class RiserParameters:
    """Physical and numerical parameters of one riser case (SI units)."""

    diameter: float = 61.3e-6
    particle_density: float = 1780.0
    gas_density: float = 1.205
    gas_viscosity: float = 1.81e-5
    solid_fraction: float = 0.004
    width: float = 0.2
    height: float = 0.25
    ny: int = 80
    nz: int = 80
    parcels: int = 640_000
    superficial_velocity: float = 0.6
    restitution: float = 0.9
    friction: float = 0.0
    mean_particle_velocity: float = 0.0
    fluctuation_velocity: float | None = None  # default: 10% of v_t
    end_time: float = 1.0
    write_interval: float = 0.1
    delta_t: float = 1e-4
    max_delta_t: float = 2e-3
    max_co: float = 0.5
    max_collision_probability: float = 0.2
    # The cloud's maxCo bounds each parcel sub-step to this fraction of the
    # step and of a cell.  The step is already bounded by the gas Courant
    # number and the mean free time, and a parcel moves a few per cent of a
    # cell per step, so OpenFOAM's usual 0.3 (at least 4 sub-steps, each a
    # full force evaluation) buys nothing: the riser's mixture weight and
    # slip agree to 1e-4 between 0.3 and 1 (tests/test_riser.py checks 1).
    # Face crossings still end a sub-step.
    cloud_max_co: float = 1.0
    seed: int = 1
    #: initial positions: "random" (uniform, seed 000 Sec. 3.1 and seed 001
    #: Fig. 1b) or "regular" (staggered rows, seed 001 Fig. 1a)
    arrangement: str = "random"
    forces: tuple[str, ...] = SEED_FORCES
    #: particleStress force (packing stress for dense scenes, not in seed
    #: 000): the coefficients of its particleStressModel, or None for none
    particle_stress: dict[str, Any] | None = None
    torque_model: str = "viscousTorque"
    collision_model: str = "modifiedNanbu"

    def __post_init__(self) -> None:
        positive = ("diameter", "particle_density", "gas_density", "gas_viscosity", "width",
                    "height", "superficial_velocity", "end_time", "write_interval", "delta_t")
        for name in positive:
            if not getattr(self, name) > 0:
                raise ValueError(f"RiserParameters: {name} must be positive, not {getattr(self, name)}")
        if not 0 < self.solid_fraction < 0.64:
            raise ValueError("RiserParameters: solid_fraction must be in (0, 0.64) (random close packing)")
        if not 0 <= self.restitution <= 1:
            raise ValueError("RiserParameters: restitution must be in [0, 1]")
        if self.friction < 0:
            raise ValueError("RiserParameters: friction must be non-negative")
        if self.parcels < 1 or self.ny < 1 or self.nz < 1:
            raise ValueError("RiserParameters: parcels, ny and nz must be at least 1")
        if self.arrangement not in ARRANGEMENTS:
            raise ValueError(f"RiserParameters: arrangement must be one of {', '.join(ARRANGEMENTS)}, "
                             f"not {self.arrangement!r}")
        if self.write_interval > self.end_time:
            raise ValueError("RiserParameters: write_interval is longer than end_time: nothing would be written")
        # The model's validity (issue 16)
        cell = min(self.width / self.ny, self.height / self.nz)
        if self.diameter > MAX_DIAMETER_PER_CELL * cell:
            raise ValueError(
                f"RiserParameters: diameter {self.diameter:g} m is not well below the cell size {cell:g} m "
                f"(d/cell {self.diameter / cell:.3g} > {MAX_DIAMETER_PER_CELL}): the point-particle model spreads "
                "each particle over the cell it is in (Eq. 16); use fewer cells or smaller particles")
        if self.particles_per_parcel < 1:
            raise ValueError(
                f"RiserParameters: a parcel would stand for {self.particles_per_parcel:.3g} particles, fewer than "
                "one (Eq. 16's alpha); use fewer parcels, a larger box or a higher solid fraction")

    @property
    def box(self) -> PeriodicBox:
        return PeriodicBox(self.width, self.height, self.ny, self.nz)

    @property
    def terminal_velocity(self) -> float:
        return terminal_velocity(self.diameter, self.particle_density, self.gas_density, self.gas_viscosity)

    @property
    def particles_per_parcel(self) -> float:
        """alpha of Eq. 16: physical particles per simulated particle."""
        particle_volume = np.pi / 6 * self.diameter**3
        return self.solid_fraction * self.box.volume / particle_volume / self.parcels


#: Ready-made instances for the three particle sizes of Table 1.  The
#: 61.3 um box is Fig. 2's; the larger particles form larger clusters
#: (the cluster size grows roughly as l_R^0.5, Fig. 6), so their boxes are
#: scaled to hold several clusters each.
PRESETS: dict[str, RiserParameters] = {
    "d61um": RiserParameters(),
    "d200um": RiserParameters(diameter=200e-6, superficial_velocity=2.0, width=1.2, height=1.5,
                              end_time=3.0, write_interval=0.2),
    "d500um": RiserParameters(diameter=500e-6, superficial_velocity=5.0, width=3.2, height=4.0,
                              end_time=6.0, write_interval=0.5),
    "tutorial": RiserParameters(ny=40, nz=40, parcels=40_000, width=0.1, height=0.125,
                                end_time=1.0, write_interval=0.1),
}


def _suspension389(arrangement: str) -> RiserParameters:
    """Seed 001's scene (its Table 1): 389 particles in a 7.72 x 7.68 mm
    doubly periodic box of air, e = 0.8, from the "regular" (Fig. 1a, at
    rest) or "random" (Fig. 1b-c, with a velocity per particle) start.

    The seed's particle radius R_2 = 1.09e-4 m (5 in its units; R_1 = 5.5 is
    taken as the reach of the solid boundary) gives d = 0.218 mm and the
    areal solid fraction 389 pi R_2^2 / (W H) = 0.245, taken here as the
    volume fraction of the one-cell-thick slab; rho_s = 160.49 kg/m3 keeps
    its density ratio 131.  The seed drives the gas with a body force equal
    to the weight of the mixture, so the mixture's mean momentum stays
    zero: the solids start about at rest with the gas passing them at the
    slip of the uniform suspension.  Here the superficial velocity is that
    slip times the void fraction, which starts the solids at rest too.  A
    point-particle model needs cells larger than the particles: 8 x 8 cells
    of 4.4 d, about six simulated particles per cell.

    At this solid fraction DSMC alone lets clusters pack beyond what
    spheres can (up to twice the cell volume), so the scene adds the
    particleStress force: OpenFOAM's exponential MPPIC stress, random close
    packing 0.64, rising e-fold per 0.02 of solid fraction (negligible below
    0.5: 0.007 Pa), g0/preExp = 8 Pa at packing (20 times the mixture
    weight's pressure change over a cell, 0.4 Pa), its slope capped at
    expMax 20, which bounds the particle-phase wave speed at
    sqrt(g0 expMax/rho_s) = 7.1 m/s; maxDeltaT 1e-4 s keeps that wave
    below 0.73 cells per step (the force stops the run beyond 1).
    """
    radius = 1.09e-4
    width, height, n = 7.72e-3, 7.68e-3, 389
    alpha = n * np.pi * radius**2 / (width * height)
    d, rho_p, rho_f, mu = 2 * radius, 160.49, 1.225, 1.225 * 1.46e-5
    slip = uniform_suspension_slip(d, rho_p, rho_f, mu, alpha)
    return RiserParameters(
        diameter=d, particle_density=rho_p, gas_density=rho_f, gas_viscosity=mu,
        solid_fraction=alpha, width=width, height=height, ny=8, nz=8, parcels=n,
        superficial_velocity=(1 - alpha) * slip, restitution=0.8, friction=0.0,
        fluctuation_velocity=0.0 if arrangement == "regular" else None,
        end_time=2.0, write_interval=0.02, delta_t=1e-4, max_delta_t=1e-4, arrangement=arrangement,
        particle_stress={"type": "exponential", "alphaPacked": 0.64, "preExp": 50.0, "expMax": 20.0,
                         "g0": 400.0},
    )


PRESETS["suspension389-regular"] = _suspension389("regular")
PRESETS["suspension389-random"] = _suspension389("random")


def write_riser_case(case_dir: str | Path, params: RiserParameters) -> Path:
    """Write a complete dsmcParcelFoam case for ``params``."""
    case = Path(case_dir)
    case.mkdir(parents=True, exist_ok=True)
    box = params.box
    box.write(case)
    write_system(case, end_time=params.end_time, delta_t=params.delta_t,
                 write_interval=params.write_interval, application="dsmcParcelFoam")
    _write_solver_controls(case, params)

    write_gravity(case)
    write_dict(case / "constant" / "gasProperties", {
        "rhoGas": params.gas_density,
        "muGas": params.gas_viscosity,
        "superficialVelocity": params.superficial_velocity,
        "alphacMin": 0.36,
    })
    forces: dict[str, Any] = {name: None for name in params.forces}
    if params.particle_stress is not None:
        forces["particleStress"] = {"particleStressModel": dict(params.particle_stress)}
    settings = CloudSettings(
        forces=forces,
        torque_model=params.torque_model,
        collision_model=params.collision_model,
        collision_coeffs=None if params.collision_model == "none" else
        {"e": params.restitution, "muF": params.friction, "seed": params.seed},
        coupled=True,
        rho0=params.particle_density,
        max_co=params.cloud_max_co,
    )
    write_dict(case / "constant" / "cloudProperties", settings.dictionary())

    gas_velocity = (0.0, 0.0, params.superficial_velocity / (1 - params.solid_fraction))
    write_vol_field(case / "0" / "U", gas_velocity, DIM_VELOCITY, PERIODIC_BOX_BOUNDARY)
    write_vol_field(case / "0" / "p", 0.0, DIM_KINEMATIC_PRESSURE, PERIODIC_BOX_BOUNDARY)

    # The initial parcels: constant/initialCloudProperties, read back by the initialiser
    # (dsmcparcel.initcloud; `dsmcparcel init-cloud CASE` does the same)
    fluctuation = (params.fluctuation_velocity if params.fluctuation_velocity is not None
                   else 0.1 * params.terminal_velocity)
    write_initial_cloud_dict(case, InitialCloud(
        solid_fraction=params.solid_fraction, parcels=params.parcels, diameter=params.diameter,
        arrangement=params.arrangement, mean_velocity=(0.0, 0.0, params.mean_particle_velocity),
        fluctuation_velocity=fluctuation, seed=params.seed))
    write_initial_cloud(case)

    (case / "riserParameters.json").write_text(_json(params))
    return case


def _write_solver_controls(case: Path, params: RiserParameters) -> None:
    control = case / "system" / "controlDict"
    with FoamFile(control) as cd:
        # A rerun continues from the latest complete write (issue 15), not from 0 over the results
        cd["startFrom"] = "latestTime"
        cd["writeControl"] = "adjustableRunTime"
        cd["adjustTimeStep"] = True
        cd["maxCo"] = params.max_co
        cd["maxCollisionProbability"] = params.max_collision_probability
        cd["maxDeltaT"] = params.max_delta_t
        cd["writeFormat"] = "binary"
    write_dict(case / "system" / "fvSchemes", {
        "ddtSchemes": {"default": "Euler"},
        "gradSchemes": {"default": ("Gauss", "linear")},
        "divSchemes": {"default": "none", "div(alphaPhic,U)": ("Gauss", "limitedLinearV", 1)},
        "laplacianSchemes": {"default": ("Gauss", "linear", "corrected")},
        "interpolationSchemes": {"default": "linear"},
        "snGradSchemes": {"default": "corrected"},
    })
    # pFinal to 1e-7: the riser checks (mixture weight, momentum balance to
    # 1e-5 of the weight, serial = 2 ranks) give the same figures to 1e-10
    # as with 1e-9, in half the pressure iterations (6 instead of 12)
    write_dict(case / "system" / "fvSolution", {
        "solvers": {
            "p": {"solver": "GAMG", "smoother": "DIC", "tolerance": 1e-9, "relTol": 0.01},
            "pFinal": {"solver": "GAMG", "smoother": "DIC", "tolerance": 1e-7, "relTol": 0},
            "U": {"solver": "smoothSolver", "smoother": "symGaussSeidel", "tolerance": 1e-9, "relTol": 0},
            "UFinal": {"solver": "smoothSolver", "smoother": "symGaussSeidel", "tolerance": 1e-9, "relTol": 0},
        },
        "PIMPLE": {"nOuterCorrectors": 1, "nCorrectors": 3, "nNonOrthogonalCorrectors": 0,
                   "momentumPredictor": True, "pRefCell": 0, "pRefValue": 0},
    })
    write_dict(case / "system" / "decomposeParDict", {
        "numberOfSubdomains": 2, "method": "simple",
        "coeffs": {"n": [1, 2, 1]},
    }, comment=DECOMPOSITION_NOTE)


#: Written at the top of the case's decomposeParDict
DECOMPOSITION_NOTE = """\
Debian's libscotchDecomp is a stub (its serial scotch is not packaged):
use method simple.  The split (1 N 1) cuts across y, where the parcels
move slowly, so few cross a processor face per step.  Any split works,
also (1 1 N) across the z cyclic: the mean driving pressure gradient is a
volume force with global sums, not a jump on the cyclic, so no cut loses
it (tests/test_riser.py runs both against the serial case).
    decomposePar
    mpirun -np N dsmcParcelFoam -parallel > log.dsmcParcelFoam
    reconstructPar"""


def _json(params: RiserParameters) -> str:
    import json

    data: dict[str, Any] = asdict(params)
    data["terminal_velocity"] = params.terminal_velocity
    data["particles_per_parcel"] = params.particles_per_parcel
    return json.dumps(data, indent=2)
