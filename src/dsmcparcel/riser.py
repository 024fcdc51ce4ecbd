"""Case template for dsmcParcelFoam: the doubly periodic riser of Tanaka et al.,
"Effects of particle properties on the structure of clusters" (the Table,
Figure, Section and Eq. numbers below are theirs unless another paper is named).

``RiserParameters`` holds the physical parameters (defaults: Table 1 and
Fig. 2); ``write_riser_case`` writes a complete case: mesh, dictionaries,
gas fields and the initial parcels (uniform mean velocity plus a Gaussian
fluctuation per parcel, Sec. 3.1) at random positions or, for the "regular"
start of Ma et al. 2009's 389-particle scene (their Fig. 1a), on a
staggered lattice.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from foamlib import FoamFile

from .casetemplate import dictionary_block, write_template
from .initcloud import ARRANGEMENTS, box_of, read_initial_cloud, write_initial_cloud
from .mesh import PeriodicBox, run_block_mesh
from .physics import terminal_velocity, uniform_suspension_slip

#: The particle forces of Tanaka et al. (Eq. 3-7)
TANAKA_FORCES = ("MorsiAlexanderDrag", "totalPressureGradient", "weight", "MagnusLift", "SaffmanLift")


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
    #: cells in x, the depth: 1 is the 2D box of Tanaka et al. (one cell,
    #: empty front and back); more make the triply periodic 3D box
    nx: int = 1
    #: the depth in x [m]; None: cells as wide in x as across (2D: one cell)
    depth: float | None = None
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
    #: initial positions: "random" (uniform, Sec. 3.1; Fig. 1b of Ma et al.
    #: 2009) or "regular" (staggered rows, Fig. 1a of Ma et al. 2009)
    arrangement: str = "random"
    forces: tuple[str, ...] = TANAKA_FORCES
    #: particleStress force (packing stress for dense scenes, not in Tanaka
    #: et al.): the coefficients of its particleStressModel, or None for none
    particle_stress: dict[str, Any] | None = None
    torque_model: str = "viscousTorque"
    collision_model: str = "modifiedNanbu"
    #: the coupling filter's width [m] (gasProperties couplingFilter: the
    #: diffusion filter's kernel standard deviation); None: no filter, Eq.
    #: 16-17 as written
    filter_width: float | None = None

    def __post_init__(self) -> None:
        # Every number first: inf and nan pass comparisons such as > 0
        for entry in dataclasses.fields(self):
            value = getattr(self, entry.name)
            if isinstance(value, (int, float)) and not isinstance(value, bool) and not math.isfinite(value):
                raise ValueError(f"RiserParameters: {entry.name} must be a finite number, not {value}")
        positive = ("diameter", "particle_density", "gas_density", "gas_viscosity", "width",
                    "height", "superficial_velocity", "end_time", "write_interval", "delta_t",
                    "max_delta_t", "max_co", "max_collision_probability", "cloud_max_co")
        for name in positive:
            if not getattr(self, name) > 0:
                raise ValueError(f"RiserParameters: {name} must be positive, not {getattr(self, name)}")
        if not 0 < self.solid_fraction < 0.64:
            raise ValueError("RiserParameters: solid_fraction must be in (0, 0.64) (random close packing)")
        if not 0 <= self.restitution <= 1:
            raise ValueError("RiserParameters: restitution must be in [0, 1]")
        if self.friction < 0:
            raise ValueError("RiserParameters: friction must be non-negative")
        if self.fluctuation_velocity is not None and self.fluctuation_velocity < 0:
            raise ValueError(f"RiserParameters: fluctuation_velocity must be non-negative, not "
                             f"{self.fluctuation_velocity}")
        if self.seed < 0:
            raise ValueError(f"RiserParameters: seed must be non-negative, not {self.seed}")
        if self.parcels < 1 or self.nx < 1 or self.ny < 1 or self.nz < 1:
            raise ValueError("RiserParameters: parcels, nx, ny and nz must be at least 1")
        if self.depth is not None and not self.depth > 0:
            raise ValueError(f"RiserParameters: depth must be positive, not {self.depth}")
        if self.nx > 1 and self.arrangement == "regular":
            raise ValueError("RiserParameters: the regular arrangement (staggered rows) is 2D only; "
                             "use arrangement random with nx > 1")
        if self.arrangement not in ARRANGEMENTS:
            raise ValueError(f"RiserParameters: arrangement must be one of {', '.join(ARRANGEMENTS)}, "
                             f"not {self.arrangement!r}")
        if self.filter_width is not None:
            if not self.filter_width > 0:
                raise ValueError(f"RiserParameters: filter_width must be positive, not {self.filter_width} "
                                 "(None: no coupling filter)")
            extents = (self.width, self.height, *((self.box.depth,) if self.nx > 1 else ()))
            if self.filter_width > 0.5 * min(extents):
                raise ValueError(f"RiserParameters: filter_width {self.filter_width:g} m is larger than half the "
                                 f"box ({0.5 * min(extents):g} m): the kernel would wrap onto itself")
        if self.write_interval > self.end_time:
            raise ValueError("RiserParameters: write_interval is longer than end_time: nothing would be written")
        # The model's validity: a point particle well inside its cell, at least one particle a parcel
        cell = min(self.width / self.ny, self.height / self.nz, *((self.box.dx,) if self.nx > 1 else ()))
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
        return PeriodicBox(self.width, self.height, self.ny, self.nz, thickness=self.depth, nx=self.nx)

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
    # The triply periodic 3D box: the tutorial's 2.5 mm cells,
    # 20 x 20 x 25 of them, 10 parcels a cell
    "tutorial3d": RiserParameters(nx=20, ny=20, nz=25, parcels=100_000, width=0.05, height=0.0625,
                                  end_time=1.0, write_interval=0.1),
}


def _suspension389(arrangement: str) -> RiserParameters:
    """The 389-particle scene of Ma et al. 2009 (their Table 1): a 7.72 x
    7.68 mm doubly periodic box of air, e = 0.8, from the "regular" (Fig.
    1a, at rest) or "random" (Fig. 1b-c, a velocity per particle) start.

    Their particle radius R_2 = 1.09e-4 m (5 in their units; R_1 = 5.5 is
    taken as the reach of the solid boundary) gives d = 0.218 mm and the
    areal solid fraction 389 pi R_2^2 / (W H) = 0.245, taken here as the
    volume fraction of the one-cell-thick slab; rho_s = 160.49 kg/m3 keeps
    their density ratio 131.  They drive the gas with a body force equal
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


#: Where each preset's committed case directory is, relative to the project's checkout
PRESET_DIRECTORIES: dict[str, Path] = {
    "d61um": Path("cases/d61um"),
    "d200um": Path("cases/d200um"),
    "d500um": Path("cases/d500um"),
    "tutorial": Path("tutorials/riser61um"),
    "tutorial3d": Path("tutorials/riser3d"),
    "suspension389-regular": Path("cases/suspension389/regular"),
    "suspension389-random": Path("cases/suspension389/random"),
}

#: The files that generate a case's mesh and parcels: blockMesh writes constant/polyMesh,
#: the initialiser 0/lagrangian and 0/uniform (its complete-write marker)
GENERATED = (Path("constant/polyMesh"), Path("0/lagrangian"), Path("0/uniform"))


#: What makes the mesh: blockMesh (from system/blockMeshDict, as Allrun does) or gmsh (3D only)
MESHERS = ("blockMesh", "gmsh")


def write_riser_case(case_dir: str | Path, params: RiserParameters, generate: bool = True,
                     mesher: str = "blockMesh") -> Path:
    """Write the dictionaries and gas fields of a riser case for ``params``
    (templates/riser, as committed in cases/ and tutorials/); with
    ``generate`` also its mesh (blockMesh, as Allrun makes it, or gmsh:
    dsmcparcel.gmshbox) and initial parcels (the initialiser)."""
    if mesher not in MESHERS:
        raise ValueError(f"write_riser_case: mesher must be one of {', '.join(MESHERS)}, not {mesher!r}")
    if mesher == "gmsh" and (not generate or params.nx < 2):
        raise ValueError("write_riser_case: the gmsh mesh is made here, for a 3D box (nx > 1): "
                         "not with the dictionaries only, nor for a 2D box")
    case = Path(case_dir)
    case.mkdir(parents=True, exist_ok=True)
    write_template(case, template_values(params))
    if generate:
        if mesher == "gmsh":
            from .gmshbox import write_gmsh_box

            write_gmsh_box(case, params.box)
        else:
            run_block_mesh(case)
        write_initial_cloud(case)
    return case


def template_values(params: RiserParameters) -> dict[str, Any]:
    """What goes into each @name@ of templates/riser for ``params``."""
    fluctuation = (params.fluctuation_velocity if params.fluctuation_velocity is not None
                   else 0.1 * params.terminal_velocity)
    forces: dict[str, Any] = {name: None for name in params.forces}
    if params.particle_stress is not None:
        forces["particleStress"] = {"particleStressModel": dict(params.particle_stress)}
    collisions = params.collision_model
    return {
        # system/controlDict
        "endTime": params.end_time, "deltaT": params.delta_t, "writeInterval": params.write_interval,
        "maxCo": params.max_co, "maxCollisionProbability": params.max_collision_probability,
        "maxDeltaT": params.max_delta_t,
        # system/blockMeshDict
        **params.box.template_values(),
        # constant/gasProperties
        "rhoGas": params.gas_density, "muGas": params.gas_viscosity,
        "superficialVelocity": params.superficial_velocity,
        "couplingFilterType": "none" if params.filter_width is None else "diffusion",
        "couplingFilterWidth": "" if params.filter_width is None else f"\n    width           {params.filter_width};",
        # constant/initialCloudProperties
        "solidFraction": params.solid_fraction, "parcels": params.parcels, "diameter": params.diameter,
        "arrangement": params.arrangement, "meanVelocityZ": params.mean_particle_velocity,
        "fluctuationVelocity": fluctuation, "seed": params.seed,
        # 0/U
        "Uz": params.superficial_velocity / (1 - params.solid_fraction),
        # constant/cloudProperties
        "cloudMaxCo": params.cloud_max_co, "rho0": params.particle_density,
        "particleForces": dictionary_block(forces, 8),
        "stochasticCollisionModel": collisions,
        "collisionCoeffs": "" if collisions == "none" else _COLLISION_COEFFS.format(
            model=collisions, e=params.restitution, muF=params.friction, seed=params.seed),
        "torqueModel": params.torque_model,
        "torqueCoeffs": "" if params.torque_model == "none" else f"\n    {params.torque_model}Coeffs\n    {{\n    }}\n",
    }


_COLLISION_COEFFS = """
    {model}Coeffs
    {{
        // Coefficient of restitution (Eq. 9)
        e               {e};

        // Coefficient of Coulomb friction (Eq. 10-13)
        muF             {muF};

        // Random seed of the pair selection; its state is written with
        // each time, so a restart continues the same sequence
        seed            {seed};
    }}
"""


def _given_depth(box: PeriodicBox) -> float | None:
    """The depth as a parameter: None where it is the default (cells as wide in x as across)."""
    default = box.nx * box.width / box.ny
    return None if box.thickness is None or math.isclose(box.thickness, default, rel_tol=1e-9) else box.thickness


def read_riser_parameters(case_dir: str | Path) -> RiserParameters:
    """The parameters of a riser case, read back from its dictionaries (the
    inverse of write_riser_case; the seed is the initial cloud's)."""
    case = Path(case_dir)
    control = FoamFile(case / "system" / "controlDict")
    gas = FoamFile(case / "constant" / "gasProperties")
    cloud = FoamFile(case / "constant" / "cloudProperties").as_dict()
    initial = read_initial_cloud(case)
    box = box_of(case)
    sub_models = cloud["subModels"]
    forces = dict(sub_models["particleForces"] or {})
    stress = forces.pop("particleStress", None)
    collisions = str(sub_models["stochasticCollisionModel"])
    coeffs = sub_models.get(f"{collisions}Coeffs", {}) if collisions != "none" else {}
    coupling_filter = gas["couplingFilter"] if "couplingFilter" in gas else {}
    filter_type = str(coupling_filter.get("type", "none"))
    if filter_type not in ("none", "diffusion"):
        raise ValueError(f"{case / 'constant' / 'gasProperties'}: couplingFilter type {filter_type!r} is not one the "
                         "case writer writes (none, diffusion)")
    return RiserParameters(
        diameter=initial.diameter, particle_density=float(cloud["constantProperties"]["rho0"]),
        gas_density=float(gas["rhoGas"]), gas_viscosity=float(gas["muGas"]),
        solid_fraction=initial.solid_fraction, width=box.width, height=box.height, ny=box.ny, nz=box.nz,
        nx=box.nx, depth=_given_depth(box),
        parcels=initial.parcels, superficial_velocity=float(gas["superficialVelocity"]),
        restitution=float(coeffs.get("e", RiserParameters.restitution)),
        friction=float(coeffs.get("muF", RiserParameters.friction)),
        mean_particle_velocity=initial.mean_velocity[2], fluctuation_velocity=initial.fluctuation_velocity,
        end_time=float(control["endTime"]), write_interval=float(control["writeInterval"]),
        delta_t=float(control["deltaT"]), max_delta_t=float(control["maxDeltaT"]), max_co=float(control["maxCo"]),
        max_collision_probability=float(control["maxCollisionProbability"]),
        cloud_max_co=float(cloud["solution"]["maxCo"]), seed=initial.seed, arrangement=initial.arrangement,
        forces=tuple(forces), particle_stress=None if stress is None else dict(stress["particleStressModel"]),
        torque_model=str(sub_models["torqueModel"]), collision_model=collisions,
        filter_width=float(coupling_filter["width"]) if filter_type == "diffusion" else None,
    )
