"""A homogeneous granular gas in the periodic box, for the DSMC checks (the
tests/test_dsmc_*.py and studies/haff_convergence.py): the gas switched off
(no particle forces, one-way), run through dsmcCloudFoam.  The collision
model's per-step statistics go to postProcessing/<cloud>/<model>/<startTime>/
collisions.dat (dsmcparcel.series.read_collision_series).

Kinetic theory used (hard spheres of diameter d, physical number density n,
one-component velocity variance theta = granular temperature T):
  - collision frequency per particle  nu = n pi d^2 <g> = 4 n d^2 sqrt(pi T)
    (mean relative speed <g> = 4 sqrt(T/pi) in a Maxwellian);
  - Haff's law  T(t) = T0/(1 + t/tau)^2,  1/tau = (1 - e^2) nu0/6
    (smooth spheres lose (1 - e^2)/3 of T per collision time on average).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from foamlib import FoamFile

from .cloudcase import RHO_PARTICLE, CloudSettings, write_cloud_case
from .lagrangian import convert_to_coordinates, write_cloud
from .mesh import PeriodicBox
from .openfoam import run_application

__all__ = ["GasSpec", "collision_frequency", "haff_tau", "haff_temperature", "run_segments", "set_control",
           "cpu_time", "write_gas_case"]


@dataclass
class GasSpec:
    """A homogeneous granular gas in the periodic box (gas off)."""

    n_parcels: int = 4000
    ny: int = 2
    nz: int = 2
    width: float = 0.02            # box side (y and z) [m]
    d: float = 1e-3                # particle diameter [m]
    theta0: float = 1.0            # initial one-component variance [m^2/s^2]
    nu0: float = 10.0              # initial collision frequency [1/s]
    anisotropy: tuple[float, float, float] | None = None  # Txx:Tyy:Tzz ratios
    spin_scale: float = 0.0        # initial |omega| scale [rad/s]
    model: str = "modifiedNanbu"
    e: float = 1.0
    muF: float = 0.0
    seed: int = 1
    delta_t: float = 1e-3
    end_time: float = 0.1
    write_interval: float | None = None
    rng_seed: int = 12345
    all_in_one_cell: bool = False
    extra_coeffs: dict[str, Any] = field(default_factory=dict)

    @property
    def box(self) -> PeriodicBox:
        return PeriodicBox(self.width, self.width, self.ny, self.nz)

    @property
    def n_particle(self) -> float:
        """nParticle giving the collision frequency nu0 at theta0."""
        n = self.nu0 / (4 * self.d**2 * math.sqrt(math.pi * self.theta0))
        return n * self.box.volume / self.n_parcels

    @property
    def number_density(self) -> float:
        return self.n_particle * self.n_parcels / self.box.volume


def collision_frequency(n: float, d: float, theta: float) -> float:
    """Hard-sphere collision frequency per particle, 4 n d^2 sqrt(pi theta)."""
    return 4 * n * d**2 * np.sqrt(np.pi * np.asarray(theta))


def write_gas_case(case: Path, spec: GasSpec) -> Path:
    """Write the case: mesh, dictionaries and the initial parcels at 0."""
    coeffs = {"e": spec.e, "muF": spec.muF, "seed": spec.seed, **spec.extra_coeffs}
    settings = CloudSettings(forces={}, collision_model=spec.model, collision_coeffs=coeffs)
    box = spec.box
    write_cloud_case(
        case, box, settings, end_time=spec.end_time, delta_t=spec.delta_t,
        write_interval=spec.write_interval or spec.end_time, gravity=(0.0, 0.0, 0.0),
    )
    rng = np.random.default_rng(spec.rng_seed)
    n = spec.n_parcels
    if spec.all_in_one_cell:
        dy = box.width / box.ny
        y = rng.uniform(0.2 * dy, 0.8 * dy, n)
        z = rng.uniform(0.2 * dy, 0.8 * dy, n)
    else:
        y = rng.uniform(0, box.width, n)
        z = rng.uniform(0, box.height, n)
    pos = np.column_stack([np.full(n, 0.5 * box.dx), y, z])
    cells = box.cell_of(y, z)
    U = rng.standard_normal((n, 3))
    U -= U.mean(axis=0)
    # exact initial moments: variance theta0 (times the anisotropy ratios)
    ratios = np.ones(3) if spec.anisotropy is None else np.asarray(spec.anisotropy, float)
    ratios = ratios * 3 / ratios.sum()
    U *= np.sqrt(spec.theta0 * ratios / (U**2).mean(axis=0))
    omega = spec.spin_scale * rng.standard_normal((n, 3))
    write_cloud(case, "0", pos, cells, U, spec.d, RHO_PARTICLE, spec.n_particle, omega)
    # current (barycentric 'coordinates') format, so that decomposePar and
    # restarts see one consistent cloud (decomposePar would otherwise copy
    # the 'geometry positions' flag while writing 'coordinates')
    convert_to_coordinates(case, "0")
    return case


def set_control(case: Path, **entries: Any) -> None:
    """Set entries of system/controlDict (added where missing)."""
    with FoamFile(case / "system" / "controlDict") as control:
        for key, value in entries.items():
            control[key] = value


def haff_tau(spec: GasSpec) -> float:
    """Haff time tau: 1/tau = (1 - e^2) nu0/6."""
    nu0 = collision_frequency(spec.number_density, spec.d, spec.theta0)
    return 6.0 / ((1.0 - spec.e**2) * nu0)


def haff_temperature(t: np.ndarray, spec: GasSpec) -> np.ndarray:
    return spec.theta0 / (1.0 + np.asarray(t) / haff_tau(spec)) ** 2


def run_segments(case: Path, spec: GasSpec, edges: list[float], c: float, parallel: int = 0,
                 timing: dict[str, float] | None = None) -> float:
    """Run a cooling gas in segments [edges[k], edges[k+1]] (units of tau),
    each with dt = c/nu(t_k), nu(t) = nu0/(1 + t/tau) the Haff collision
    frequency: nu dt stays at or below c although the gas cools. Each
    segment restarts from the time the previous one wrote at its last step
    (which also exercises the random-state restart). Returns the total wall
    time of the runs.

    The restarted run continues OpenFOAM's time index, so the write of
    writeControl timeStep falls on multiples of the index: writeInterval is
    the cumulative step count at the end of the segment, which writes that
    last step and nothing before it (a shorter interval would write inside
    the segment but not at its end, and the next segment would restart from
    there and overlap it). `timing`, when given, receives the summed
    "wall" and (master) "cpu" times."""
    tau = haff_tau(spec)
    nu0 = collision_frequency(spec.number_density, spec.d, spec.theta0)
    t = 0.0
    index = 0
    wall = cpu = 0.0
    set_control(case, writeFormat="binary")
    for k in range(len(edges) - 1):
        dt = c * (1.0 + edges[k]) / nu0
        n = max(1, int(round((edges[k + 1] - edges[k]) * tau / dt)))
        index += n
        end = t + n * dt
        set_control(case, startFrom="latestTime", deltaT=float(dt), endTime=float(end),
                    writeControl="timeStep", writeInterval=index)
        r = run_application(case, "dsmcCloudFoam", ranks=max(parallel, 1),
                            log=case / f"log.dsmcCloudFoam{'.par' if parallel > 1 else ''}", timeout=900)
        wall += r.wall_time
        cpu += cpu_time(r.log)
        t = end
    if timing is not None:
        timing.update(wall=wall, cpu=cpu)
    return wall


def cpu_time(log: str) -> float:
    """The master's CPU time (OpenFOAM's last ExecutionTime)."""
    found = re.findall(r"^ExecutionTime = (\S+) s", log, flags=re.M)
    return float(found[-1]) if found else 0.0
