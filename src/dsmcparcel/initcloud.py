"""The initial parcels of a riser case, from a dictionary.

``constant/initialCloudProperties`` says what the initial cloud is; this
module (``dsmcparcel init-cloud CASE``) writes it into ``0/lagrangian/cloud``
in OpenFOAM's coordinates form.  For a given dictionary the output is the
same, byte for byte.  Its keywords::

    solidFraction        mean solid volume fraction, in (0, 0.64)
    parcels              simulated particles (each stands for at least one particle)
    diameter             particle diameter [m]
    arrangement          random (uniform) or regular (staggered rows, Fig. 1a of Ma et al. 2009)
    meanVelocity         mean parcel velocity (x y z) [m/s]
    fluctuationVelocity  standard deviation of each velocity component [m/s]
    seed                 random seed of the positions and velocities

The box comes from ``system/blockMeshDict`` (one block, cells nx x ny x nz:
nx = 1 is the 2D box of Tanaka et al., more the triply periodic 3D box),
the particle density from ``constant/cloudProperties``
(``constantProperties/rho0``).  Every entry is checked before anything is
written; a missing or impossible one raises :class:`InitialCloudError`
naming the file and the keyword.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from foamlib import FoamFile

from .lagrangian import convert_to_coordinates, write_cloud
from .mesh import PeriodicBox
from .writes import mark_complete

__all__ = ["ARRANGEMENTS", "DICTIONARY", "InitialCloud", "InitialCloudError", "box_of", "read_initial_cloud",
           "staggered_lattice", "write_initial_cloud"]

DICTIONARY = Path("constant") / "initialCloudProperties"
ARRANGEMENTS = ("random", "regular")

#: Random close packing of spheres: the mean solid fraction must stay below it
CLOSE_PACKING = 0.64


class InitialCloudError(ValueError):
    """A missing or impossible entry; the message names the file and keyword."""

    def __init__(self, path: Path, keyword: str, message: str) -> None:
        super().__init__(f"{path}: {keyword}: {message}")
        self.path, self.keyword = path, keyword


@dataclass(frozen=True)
class InitialCloud:
    solid_fraction: float
    parcels: int
    diameter: float
    arrangement: str
    mean_velocity: tuple[float, float, float]
    fluctuation_velocity: float
    seed: int


def _number(path: Path, data: Any, key: str, kind: type = float) -> Any:
    if key not in data:
        raise InitialCloudError(path, key, "missing")
    value = data[key]
    try:
        # finite first: int() of an infinity raises OverflowError, of a nan ValueError
        finite = math.isfinite(float(value))
        number = kind(value) if finite else None
    except (TypeError, ValueError):
        raise InitialCloudError(path, key, f"expected a {'whole ' if kind is int else ''}number, not {value!r}")
    if not finite:
        raise InitialCloudError(path, key, f"not finite: {value!r}")
    if kind is int and number != value:
        raise InitialCloudError(path, key, f"expected a whole number, not {value!r}")
    return number


def read_initial_cloud(case: Path) -> InitialCloud:
    path = Path(case) / DICTIONARY
    if not path.is_file():
        raise InitialCloudError(path, "(file)", "missing: the initial cloud's dictionary")
    try:
        keys = FoamFile(path).as_dict()
    except Exception as error:  # foamlib's parse errors
        raise InitialCloudError(path, "(file)", f"unreadable: {error}") from error
    alpha = _number(path, keys, "solidFraction")
    if not 0 < alpha < CLOSE_PACKING:
        raise InitialCloudError(path, "solidFraction", f"{alpha:g} is not in (0, {CLOSE_PACKING})")
    parcels = _number(path, keys, "parcels", int)
    if parcels < 1:
        raise InitialCloudError(path, "parcels", f"{parcels} is not at least 1")
    diameter = _number(path, keys, "diameter")
    if not diameter > 0:
        raise InitialCloudError(path, "diameter", f"{diameter:g} m is not positive")
    arrangement = keys.get("arrangement")
    if arrangement not in ARRANGEMENTS:
        raise InitialCloudError(path, "arrangement", f"{arrangement!r} is not one of {', '.join(ARRANGEMENTS)}")
    if "meanVelocity" not in keys:
        raise InitialCloudError(path, "meanVelocity", "missing")
    mean = keys["meanVelocity"]
    try:
        mean_velocity = tuple(float(v) for v in mean)
    except (TypeError, ValueError):
        mean_velocity = ()
    if len(mean_velocity) != 3 or not all(math.isfinite(v) for v in mean_velocity):
        raise InitialCloudError(path, "meanVelocity", f"expected a vector (x y z) of finite numbers, not {mean!r}")
    fluctuation = _number(path, keys, "fluctuationVelocity")
    if fluctuation < 0:
        raise InitialCloudError(path, "fluctuationVelocity", f"{fluctuation:g} m/s is negative")
    seed = _number(path, keys, "seed", int)
    if seed < 0:
        raise InitialCloudError(path, "seed", f"{seed} is negative")
    return InitialCloud(alpha, parcels, diameter, arrangement, mean_velocity, fluctuation, seed)  # type: ignore[arg-type]


def box_of(case: Path) -> PeriodicBox:
    """The periodic box of ``system/blockMeshDict``: one hex block of nx x ny x nz cells."""
    path = Path(case) / "system" / "blockMeshDict"
    try:
        data = FoamFile(path)
        points = np.asarray(data["vertices"], dtype=float) * float(data.get("scale", 1))
        block = data["blocks"]
        counts = [int(c) for c in block[2]]
    except Exception as error:
        raise InitialCloudError(path, "vertices/blocks", f"not a one-block box: {error}") from error
    if not np.all(np.isfinite(points)):
        raise InitialCloudError(path, "vertices", "not finite: the box's corners must be finite numbers")
    extent = points.max(axis=0) - points.min(axis=0)
    if len(counts) != 3 or min(counts) < 1:
        raise InitialCloudError(path, "blocks", f"expected one block of nx x ny x nz cells, not {counts}")
    return PeriodicBox(float(extent[1]), float(extent[2]), counts[1], counts[2], thickness=float(extent[0]),
                       nx=counts[0])


def _particle_density(case: Path) -> float:
    path = Path(case) / "constant" / "cloudProperties"
    try:
        rho = float(FoamFile(path)["constantProperties", "rho0"])
    except Exception as error:
        raise InitialCloudError(path, "constantProperties/rho0", f"missing or unreadable: {error}") from error
    if not math.isfinite(rho):
        raise InitialCloudError(path, "constantProperties/rho0", f"not finite: {rho}")
    if not rho > 0:
        raise InitialCloudError(path, "constantProperties/rho0", f"{rho:g} is not positive")
    return rho


def staggered_lattice(n: int, width: float, height: float) -> tuple[np.ndarray, np.ndarray]:
    """``n`` points (y, z) in rows across a periodic ``width`` x ``height``.

    Rows are equally spaced in z, their points equally spaced in y, and
    every other row is shifted by half a spacing: a hexagonal packing where
    the row count allows it (rows about sqrt(2/sqrt(3) n H/W), rounded to an
    even number so that the shift repeats across the z period).  When n is
    not a multiple of the rows, n mod rows rows, spread evenly, hold one
    point more.  Points sit a quarter spacing off the row's grid lines, so
    a lattice commensurate with the cells puts the same count in each cell.
    """
    if n < 1:
        raise ValueError(f"staggered_lattice: n must be at least 1, not {n}")
    rows = round(np.sqrt(2 / np.sqrt(3) * n * height / width))
    rows = min(n, max(1, rows + rows % 2)) if n > 1 else 1
    base, extra = divmod(n, rows)
    ys, zs = [], []
    for i in range(rows):
        count = base + ((i + 1) * extra // rows - i * extra // rows)
        spacing = width / count
        ys.append((np.arange(count) + 0.25 + 0.5 * (i % 2)) * spacing)
        zs.append(np.full(count, (i + 0.5) * height / rows))
    return np.concatenate(ys), np.concatenate(zs)


def write_initial_cloud(case: Path, time_name: str = "0") -> Path:
    """Write the cloud of ``constant/initialCloudProperties`` into ``<time_name>/lagrangian/cloud``.

    Everything is read and checked first: a bad entry writes nothing.
    """
    case = Path(case)
    spec = read_initial_cloud(case)
    box = box_of(case)
    rho = _particle_density(case)
    particles_per_parcel = spec.solid_fraction * box.volume / (math.pi / 6 * spec.diameter**3) / spec.parcels
    if particles_per_parcel < 1:
        raise InitialCloudError(case / DICTIONARY, "parcels",
                                f"a parcel would stand for {particles_per_parcel:.3g} particles, fewer than one")
    if spec.arrangement == "regular" and box.is_3d:
        raise InitialCloudError(case / DICTIONARY, "arrangement",
                                f"regular (staggered rows) is 2D only, and the box has {box.nx} cells in x; use random")
    rng = np.random.default_rng(spec.seed)
    n = spec.parcels
    if spec.arrangement == "regular":
        y, z = staggered_lattice(n, box.width, box.height)
    else:
        y = rng.uniform(0, box.width, n)
        z = rng.uniform(0, box.height, n)
    # 2D: the mid-plane of the one cell layer (and the same random sequence as before 3D existed)
    x = rng.uniform(0, box.depth, n) if box.is_3d else np.full(n, 0.5 * box.dx)
    positions = np.column_stack([x, y, z])
    velocity = rng.normal(0.0, spec.fluctuation_velocity, (n, 3)) + np.asarray(spec.mean_velocity)
    write_cloud(case, time_name, positions, box.cell_of(y, z, x), velocity, spec.diameter, rho, particles_per_parcel)
    convert_to_coordinates(case, time_name)
    mark_complete(case / time_name)
    return case / time_name / "lagrangian" / "cloud"
