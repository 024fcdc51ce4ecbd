"""Reading dsmcParcelFoam cases: written times, cell fields and the parcel cloud.

The case layout (Tanaka et al., Fig. 1): a 2D mesh one cell thick in x (front and
back ``empty``), y horizontal, z vertical with gravity along -z, ``cyclic``
pairs in y and z. Cell fields come back as numpy arrays on the ``(nz, ny)``
grid (row 0 at the bottom), vectors as ``(nz, ny, 3)``.

Which reader reads what, and why (see the toolchain note):

* cell fields and per-parcel scalar/vector files: foamlib, which parses
  OpenFOAM's ASCII and binary formats into float64 arrays, so values come back
  exactly as written;
* the mesh geometry: VTK's OpenFOAM reader (through pyvista);
* the parcel positions: :func:`read_positions`, the one reader of the
  package.  The ``positions`` file (``(x y z) celli`` per parcel, ASCII or
  binary) is parsed here into float64, exactly as written (foamlib cannot
  parse those lines in reasonable time); a cloud that has only barycentric
  ``coordinates`` goes through Debian's ``foamToVTK``, run on a temporary
  copy made of symbolic links so nothing is written into the case, whose
  points are float32 (about 1e-8 m in a 0.25 m box, far below a cell).

Missing cell fields are derived where the physics allows: ``alphap`` from
``1 - alphac`` or, failing both, from the parcels (Eq. 16: solid volume
n pi d^3/6 per cell volume); ``alphac`` from ``1 - alphap``; ``Up`` from the
parcel velocities, solids-volume weighted per cell (NaN in empty cells).
"""

from __future__ import annotations

import contextlib
import gzip
import math
import os
import re
import shutil
import tempfile
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np
import pyvista as pv
import vtk
from foamlib import FoamCase, FoamFieldFile, FoamFile

from .openfoam import foam_env, run_application
from .physics import STANDARD_GRAVITY, relaxation_distance, terminal_velocity
from .writes import split_times

__all__ = [
    "CLOUD_NAME",
    "CaseError",
    "Case",
    "Grid",
    "ParticleProperties",
    "Parcels",
    "Snapshot",
    "bin_parcels",
    "dictionary_entry",
    "entry_number",
    "open_case",
    "read_particle_properties",
    "read_positions",
    "read_positions_file",
]

CLOUD_NAME = "cloud"
PARCEL_FIELDS = ("U", "d", "nParticle")
_MESH_FILES = ("points", "faces", "owner", "neighbour", "boundary")


class CaseError(Exception):
    """Bad or incomplete case input; the message names the path (and field)."""

    def __init__(self, path: os.PathLike[str] | str, message: str, field: str | None = None) -> None:
        self.path = Path(path)
        self.field = field
        # One line, always: parser messages from foamlib or VTK span several.
        self.message = " ".join(message.split())
        super().__init__(f"{self.path}: {self.message}")


def _exists(path: Path) -> bool:
    """OpenFOAM may compress any file it writes (writeCompression on)."""
    return path.is_file() or path.with_name(path.name + ".gz").is_file()


def _actual(path: Path) -> Path:
    return path if path.is_file() else path.with_name(path.name + ".gz")


@contextlib.contextmanager
def _quiet_vtk() -> Iterator[pv.VtkErrorCatcher]:
    """Collect VTK errors instead of letting VTK print them to stderr."""
    previous = vtk.vtkLogger.GetCurrentVerbosityCutoff()
    vtk.vtkLogger.SetStderrVerbosity(vtk.vtkLogger.VERBOSITY_OFF)
    try:
        with pv.VtkErrorCatcher(raise_errors=False, send_to_logging=False) as catcher:
            yield catcher
    finally:
        vtk.vtkLogger.SetStderrVerbosity(previous)


def _first_vtk_error(catcher: pv.VtkErrorCatcher) -> str | None:
    if not catcher.error_events:
        return None
    return " ".join(str(catcher.error_events[0].alert).split())


@dataclass(frozen=True)
class Grid:
    """The uniform grid of a periodic box: ``ny`` x ``nz`` cells one cell thick
    (2D), or ``nx`` x ``ny`` x ``nz`` (3D).

    ``cell_index[iz, iy]`` (2D) or ``cell_index[iz, iy, ix]`` (3D) is the
    OpenFOAM cell number of a grid cell, so any cell list ``values`` becomes
    a grid by ``values[cell_index]``.  The grid is recovered from the cell
    centres, so any mesh of the box's uniform cells will do, whatever order
    its cells are numbered in.
    """

    ny: int
    nz: int
    y0: float
    z0: float
    width: float  # W, along y
    height: float  # L, along z
    thickness: float  # along x: the depth
    cell_index: np.ndarray = field(repr=False)
    nx: int = 1
    x0: float = 0.0

    @property
    def is_3d(self) -> bool:
        return self.nx > 1

    @property
    def dx(self) -> float:
        return self.thickness / self.nx

    @property
    def dy(self) -> float:
        return self.width / self.ny

    @property
    def dz(self) -> float:
        return self.height / self.nz

    @property
    def n_cells(self) -> int:
        return self.nx * self.ny * self.nz

    @property
    def shape(self) -> tuple[int, ...]:
        """The shape of a scalar field on the grid: (nz, ny), or (nz, ny, nx) in 3D."""
        return (self.nz, self.ny, self.nx) if self.is_3d else (self.nz, self.ny)

    @property
    def cell_volume(self) -> float:
        return self.dx * self.dy * self.dz

    @property
    def x_centres(self) -> np.ndarray:
        return self.x0 + (np.arange(self.nx) + 0.5) * self.dx

    @property
    def y_centres(self) -> np.ndarray:
        return self.y0 + (np.arange(self.ny) + 0.5) * self.dy

    @property
    def z_centres(self) -> np.ndarray:
        return self.z0 + (np.arange(self.nz) + 0.5) * self.dz

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """(left, right, bottom, top) of the y-z plane, for matplotlib's imshow."""
        return (self.y0, self.y0 + self.width, self.z0, self.z0 + self.height)

    def to_grid(self, cell_values: np.ndarray) -> np.ndarray:
        return np.asarray(cell_values)[self.cell_index]

    def locate(self, y: np.ndarray, z: np.ndarray, x: np.ndarray | None = None) -> tuple[np.ndarray, ...]:
        """Grid indices (iz, iy), in 3D (iz, iy, ix), of points, wrapped into the periodic box."""
        # Scaled by the box, not the cell, so a point on the far face maps to exactly n.
        iy = np.floor((np.asarray(y) - self.y0) / self.width * self.ny).astype(np.int64) % self.ny
        iz = np.floor((np.asarray(z) - self.z0) / self.height * self.nz).astype(np.int64) % self.nz
        if not self.is_3d:
            return iz, iy
        if x is None:
            raise ValueError("Grid.locate: a 3D grid needs the points' x")
        ix = np.floor((np.asarray(x) - self.x0) / self.thickness * self.nx).astype(np.int64) % self.nx
        return iz, iy, ix

    def flat_index(self, positions: np.ndarray) -> np.ndarray:
        """The grid cell of each point (n, 3) as one index into the flattened grid."""
        where = self.locate(positions[:, 1], positions[:, 2], positions[:, 0] if self.is_3d else None)
        return np.ravel_multi_index(where, self.shape)

    @classmethod
    def from_cell_centres(
        cls, centres: np.ndarray, bounds: Sequence[float], where: Path
    ) -> Grid:
        """Recover the grid from cell centres; refuse anything but a uniform nx x ny x nz mesh."""
        xmin, xmax, ymin, ymax, zmin, zmax = (float(b) for b in bounds)
        n_cells = len(centres)

        def count_distinct(values: np.ndarray, extent: float) -> int:
            # Centres of a uniform grid are (i + 1/2) extent / n: distinct to 1e-6 of the box.
            return len(np.unique(np.round((values - values.min()) / extent * 1e6)))

        ny = count_distinct(centres[:, 1], ymax - ymin)
        nz = count_distinct(centres[:, 2], zmax - zmin)
        nx = count_distinct(centres[:, 0], xmax - xmin)
        if nx * ny * nz != n_cells:
            raise CaseError(
                where,
                f"mesh is not a uniform nx x ny x nz grid ({n_cells} cells, "
                f"{nx} x {ny} x {nz} distinct centres)",
            )
        spacing = [(xmax - xmin) / nx, (ymax - ymin) / ny, (zmax - zmin) / nz]
        lower = [xmin, ymin, zmin]
        index = [np.floor((centres[:, k] - lower[k]) / spacing[k]).astype(np.int64) for k in range(3)]
        off_centre = max(np.max(np.abs(centres[:, k] - lower[k] - (index[k] + 0.5) * spacing[k])) / spacing[k]
                         for k in range(3) if (nx, ny, nz)[k] > 1)
        shape = (nz, ny, nx) if nx > 1 else (nz, ny)
        cell_index = np.full(shape, -1, dtype=np.int64)
        cell_index[(index[2], index[1], index[0]) if nx > 1 else (index[2], index[1])] = np.arange(n_cells)
        if off_centre > 1e-3 or np.any(cell_index < 0):
            raise CaseError(where, "mesh cells are not evenly spaced in x, y and z")
        return cls(ny, nz, ymin, zmin, ymax - ymin, zmax - zmin, xmax - xmin, cell_index, nx=nx, x0=xmin)


@dataclass(frozen=True)
class Parcels:
    """The parcels of the cloud at one time, one row per parcel."""

    positions: np.ndarray  # (n, 3) m, float32 precision (see module docstring)
    U: np.ndarray  # (n, 3) m/s
    d: np.ndarray  # (n,) m
    n_particle: np.ndarray  # (n,) physical particles per parcel (alpha of Eq. 16 of Tanaka et al.)
    extra: dict[str, np.ndarray] = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.d)

    @property
    def solid_volume(self) -> np.ndarray:
        """Volume of solid each parcel carries, n pi d^3 / 6."""
        return self.n_particle * np.pi * self.d**3 / 6.0


def bin_parcels(parcels: Parcels, grid: Grid) -> tuple[np.ndarray, np.ndarray]:
    """Solid fraction (Eq. 16) and solids-volume-weighted mean parcel velocity per cell.

    Cells without parcels get NaN velocity.
    """
    flat = grid.flat_index(parcels.positions)
    weight = parcels.solid_volume
    solids = np.bincount(flat, weights=weight, minlength=grid.n_cells)
    velocity = np.stack(
        [np.bincount(flat, weights=weight * parcels.U[:, k], minlength=grid.n_cells) for k in range(3)],
        axis=-1,
    )
    with np.errstate(invalid="ignore", divide="ignore"):
        velocity = np.where(solids[:, None] > 0, velocity / solids[:, None], np.nan)
    return (solids / grid.cell_volume).reshape(grid.shape), velocity.reshape(*grid.shape, 3)


@dataclass(frozen=True)
class Snapshot:
    """Everything the cluster and slip analyses need at one written time."""

    time: float
    time_name: str
    alphap: np.ndarray  # (nz, ny) solid volume fraction 1 - epsilon
    alphac: np.ndarray  # (nz, ny) void fraction epsilon
    U: np.ndarray  # (nz, ny, 3) gas velocity
    Up: np.ndarray  # (nz, ny, 3) cell-averaged particle velocity (NaN where empty)
    parcels: Parcels | None = None


class Case:
    """A dsmcParcelFoam case directory, read-only.

    Construction checks that the path is an OpenFOAM case with a mesh and at
    least one written time; every later read raises :class:`CaseError` naming
    the file and field that is missing or unreadable.
    """

    def __init__(self, path: os.PathLike[str] | str, cloud: str = CLOUD_NAME) -> None:
        self.path = Path(path).absolute()
        self.cloud = cloud
        if not self.path.is_dir():
            raise CaseError(self.path, "not a directory (expected an OpenFOAM case)")
        if not _exists(self.path / "system" / "controlDict"):
            raise CaseError(self.path, "not an OpenFOAM case: no system/controlDict")
        mesh_dir = self.path / "constant" / "polyMesh"
        missing = [name for name in _MESH_FILES if not _exists(mesh_dir / name)]
        if missing:
            raise CaseError(mesh_dir, f"no mesh: missing {', '.join(missing)} (run blockMesh)")
        # Only complete writes (dsmcparcel.writes): a time cut off by a kill is skipped, and said
        split = self._split = split_times([self.path])
        self.incomplete_times: tuple[str, ...] = split.incomplete
        directories = [t for t in FoamCase(self.path) if math.isfinite(t.time) and t.name in split.complete]
        self._time_dirs: dict[str, Path] = {t.name: t.path for t in directories}
        self.time_names: tuple[str, ...] = tuple(t.name for t in directories)
        self.times: tuple[float, ...] = tuple(t.time for t in directories)
        if not self.times:
            if any(self.path.glob("processor*")):
                raise CaseError(self.path, "no written times (decomposed case: run reconstructPar)")
            raise CaseError(self.path, "no written times")

    def __repr__(self) -> str:
        return f"Case('{self.path}', {len(self.times)} times)"

    @property
    def incomplete_note(self) -> str | None:
        """One line naming the incomplete times skipped, or None."""
        return self._split.announcement(self.path)

    @property
    def name(self) -> str:
        return self.path.name

    # ----- times -------------------------------------------------------------

    def written_times(self, *, with_zero: bool = False) -> list[str]:
        """Names of the written times; time 0 (the initial condition) only if asked."""
        names = [n for n, t in zip(self.time_names, self.times, strict=True) if with_zero or t != 0.0]
        if not names:
            raise CaseError(self.path, "no written times after the initial time 0")
        return names

    def time_name(self, time: float | str) -> str:
        if isinstance(time, str):
            if time in self._time_dirs:
                return time
            raise CaseError(self.path / time, f"no time folder '{time}'")
        for name, value in zip(self.time_names, self.times, strict=True):
            if math.isclose(value, time, rel_tol=1e-9, abs_tol=1e-12):
                return name
        raise CaseError(self.path, f"no written time {time:g}")

    def time_dir(self, time: float | str) -> Path:
        return self._time_dirs[self.time_name(time)]

    def cloud_dir(self, time: float | str) -> Path:
        return self.time_dir(time) / "lagrangian" / self.cloud

    # ----- mesh --------------------------------------------------------------

    def _vtk_reader(self) -> pv.POpenFOAMReader:
        reader = pv.POpenFOAMReader(str(self.path / "system" / "controlDict"))
        reader.cell_to_point_creation = False
        reader.reader.DisableAllCellArrays()
        reader.reader.DisableAllPointArrays()
        reader.reader.DisableAllLagrangianArrays()
        return reader

    @cached_property
    def grid(self) -> Grid:
        mesh_dir = self.path / "constant" / "polyMesh"
        with _quiet_vtk() as catcher:
            reader = self._vtk_reader()
            for patch in reader.patch_array_names:
                if patch == "internalMesh":
                    reader.enable_patch_array(patch)
                else:
                    reader.disable_patch_array(patch)
            data = reader.read()
        error = _first_vtk_error(catcher)
        mesh = data["internalMesh"] if "internalMesh" in data.keys() else None
        if error or mesh is None or mesh.n_cells == 0:
            raise CaseError(mesh_dir, f"mesh unreadable: {error or 'no cells'}")
        centres = np.asarray(mesh.cell_centers().points, dtype=np.float64)
        # VTK holds points in float32; the box size comes from the points file itself.
        points_file = _actual(mesh_dir / "points")
        try:
            points = np.asarray(FoamFile(points_file)[None], dtype=np.float64).reshape(-1, 3)
        except Exception as exc:
            raise CaseError(points_file, f"mesh points unreadable: {exc}") from exc
        bounds = np.column_stack([points.min(axis=0), points.max(axis=0)]).ravel()
        return Grid.from_cell_centres(centres, bounds, mesh_dir)

    # ----- cell fields -------------------------------------------------------

    def has_field(self, time: float | str, name: str) -> bool:
        return _exists(self.time_dir(time) / name)

    def cell_field(self, time: float | str, name: str) -> np.ndarray:
        """A volScalarField on the grid, (nz, ny) or in 3D (nz, ny, nx), or a
        volVectorField with a last axis of 3; float64."""
        tname = self.time_name(time)
        path = self.time_dir(tname) / name
        if not _exists(path):
            raise CaseError(path, f"field '{name}' missing at time {tname}", field=name)
        path = _actual(path)
        try:
            field_file = FoamFieldFile(path)
            class_name = str(field_file.class_ or "")
            values = np.asarray(field_file.internal_field, dtype=np.float64)
        except Exception as exc:  # foamlib raises several parse error types
            raise CaseError(path, f"field '{name}' unreadable: {exc}", field=name) from exc
        n_cells = self.grid.n_cells
        is_vector = "Vector" in class_name or (values.ndim == 2 and values.shape[1] == 3)
        if values.ndim == 0 or (is_vector and values.shape == (3,)):
            # A uniform internalField: one value for every cell.
            values = np.broadcast_to(values, (n_cells, 3) if is_vector else (n_cells,)).copy()
        if len(values) != n_cells:
            raise CaseError(path, f"field '{name}' has {len(values)} values, the mesh {n_cells} cells", field=name)
        return self.grid.to_grid(values)

    def _derived_from_cloud(self, time: float | str, name: str, source: str) -> Parcels:
        """The parcels a missing cell field is binned from, or the error naming both."""
        missing = self.missing_parcel_fields(time)
        if missing:
            raise CaseError(
                self.time_dir(time) / name,
                f"field '{name}' missing at time {self.time_name(time)}, and no {source}complete "
                f"cloud '{self.cloud}' (lacks {', '.join(missing)}) to derive it from",
                field=name,
            )
        return self.parcels(time)

    def solid_fraction(self, time: float | str, parcels: Parcels | None = None) -> np.ndarray:
        """alphap; else 1 - alphac; else the parcels binned per cell (Eq. 16)."""
        if self.has_field(time, "alphap"):
            return self.cell_field(time, "alphap")
        if self.has_field(time, "alphac"):
            return 1.0 - self.cell_field(time, "alphac")
        parcels = parcels if parcels is not None else self._derived_from_cloud(time, "alphap", "'alphac' or ")
        return bin_parcels(parcels, self.grid)[0]

    def void_fraction(self, time: float | str, parcels: Parcels | None = None) -> np.ndarray:
        """alphac; else 1 - the solid fraction."""
        if self.has_field(time, "alphac"):
            return self.cell_field(time, "alphac")
        return 1.0 - self.solid_fraction(time, parcels)

    def particle_velocity(self, time: float | str, parcels: Parcels | None = None) -> np.ndarray:
        """Up; else the parcel velocities binned per cell, solids-volume weighted (NaN in empty cells)."""
        if self.has_field(time, "Up"):
            return self.cell_field(time, "Up")
        parcels = parcels if parcels is not None else self._derived_from_cloud(time, "Up", "")
        return bin_parcels(parcels, self.grid)[1]

    # ----- the cloud ---------------------------------------------------------

    def has_cloud(self, time: float | str) -> bool:
        cloud = self.cloud_dir(time)
        return cloud.is_dir() and (_exists(cloud / "positions") or _exists(cloud / "coordinates"))

    def missing_parcel_fields(self, time: float | str, fields: Sequence[str] = PARCEL_FIELDS) -> list[str]:
        cloud = self.cloud_dir(time)
        missing = [] if self.has_cloud(time) else ["positions"]
        return missing + [name for name in fields if not _exists(cloud / name)]

    def parcel_count(self, time: float | str) -> int:
        """Number of parcels, from the diameters file (cheap compared with positions)."""
        return len(self.parcel_field(time, "d"))

    def parcel_field(self, time: float | str, name: str) -> np.ndarray:
        """One per-parcel file of the cloud (U, d, nParticle, omega, origId, ...) as an array."""
        path = self.cloud_dir(time) / name
        if not _exists(path):
            raise CaseError(path, f"parcel field '{name}' missing at time {self.time_name(time)}", field=name)
        try:
            values = FoamFile(_actual(path))[None]
        except Exception as exc:
            raise CaseError(path, f"parcel field '{name}' unreadable: {exc}", field=name) from exc
        if values is None or (isinstance(values, (list, tuple)) and len(values) == 0):
            return np.empty(0)
        return np.asarray(values)

    def parcels(self, time: float | str, extra_fields: Sequence[str] = ()) -> Parcels:
        """The cloud at ``time`` (its positions by :func:`read_positions`)."""
        tname = self.time_name(time)
        cloud = self.cloud_dir(tname)
        if not self.has_cloud(tname):
            raise CaseError(cloud / "positions", f"no cloud '{self.cloud}' at time {tname}", field="positions")
        arrays = {name: self.parcel_field(tname, name) for name in (*PARCEL_FIELDS, *extra_fields)}
        n = len(arrays["d"])
        positions = np.empty((0, 3)) if n == 0 else read_positions(self.path, tname, self.cloud)
        for name, values in {"positions": positions, **arrays}.items():
            if len(values) != n:
                raise CaseError(
                    cloud / name, f"parcel field '{name}' has {len(values)} entries, 'd' has {n}", field=name
                )
        return Parcels(
            positions=np.asarray(positions, dtype=np.float64).reshape(n, 3),
            U=np.asarray(arrays["U"], dtype=np.float64).reshape(n, 3),
            d=np.asarray(arrays["d"], dtype=np.float64).reshape(n),
            n_particle=np.asarray(arrays["nParticle"], dtype=np.float64).reshape(n),
            extra={name: arrays[name] for name in extra_fields},
        )

    # ----- everything at one time -------------------------------------------

    def _needs_parcels(self, time: float | str) -> bool:
        no_solid_fraction = not (self.has_field(time, "alphap") or self.has_field(time, "alphac"))
        return no_solid_fraction or not self.has_field(time, "Up")

    def snapshot(self, time: float | str, *, with_parcels: bool = False) -> Snapshot:
        """The cell fields at ``time``, each missing one derived as documented (parcels read once)."""
        tname = self.time_name(time)
        parcels = None
        if with_parcels or (self._needs_parcels(tname) and not self.missing_parcel_fields(tname)):
            parcels = self.parcels(tname)
        return Snapshot(
            time=float(tname),
            time_name=tname,
            alphap=self.solid_fraction(tname, parcels),
            alphac=self.void_fraction(tname, parcels),
            U=self.cell_field(tname, "U"),
            Up=self.particle_velocity(tname, parcels),
            parcels=parcels if with_parcels else None,
        )

    def check_inputs(self, times: Sequence[str]) -> None:
        """Raise the first missing input of a snapshot at any of ``times``; reads no data."""
        for tname in times:
            directory = self.time_dir(tname)
            if not self.has_field(tname, "U"):
                raise CaseError(directory / "U", f"field 'U' missing at time {tname}", field="U")
            if not self._needs_parcels(tname):
                continue
            missing = self.missing_parcel_fields(tname)
            if missing:
                name = "Up" if self.has_field(tname, "alphap") or self.has_field(tname, "alphac") else "alphap"
                source = "" if name == "Up" else "'alphac' or "
                raise CaseError(
                    directory / name,
                    f"field '{name}' missing at time {tname}, and no {source}complete cloud "
                    f"'{self.cloud}' (lacks {', '.join(missing)}) to derive it from",
                    field=name,
                )


# ----- the cloud's positions --------------------------------------------------

#: The list of a lagrangian file: its length, then its opening bracket (after the header and comments)
_LIST_START = re.compile(rb"(?:\s|//[^\n]*\n)*(\d+)\s*\(")


def read_positions_file(path: os.PathLike[str] | str) -> tuple[np.ndarray, np.ndarray]:
    """The parcels of a cloud's ``positions`` file (``(x y z) celli`` each, as OpenFOAM
    writes it beside ``coordinates``, and as the package's initial clouds are written):
    their positions as an (N, 3) float64 array, exactly as written, and their cells.
    ASCII or binary (the header's ``format`` and ``arch``), gzipped or not; a file that
    does not parse raises CaseError."""
    path = Path(path)
    actual = _actual(path)
    try:
        raw = gzip.decompress(actual.read_bytes()) if actual.name.endswith(".gz") else actual.read_bytes()
        header_start = raw.index(b"FoamFile")
        header_end = raw.index(b"}", header_start) + 1
        header = raw[header_start:header_end].decode(errors="replace")
        listing = _LIST_START.match(raw, header_end)
        if listing is None:
            raise ValueError("no list of parcels after the header")
        n = int(listing.group(1))
        if re.search(r"\bformat\s+binary\s*;", header):
            positions, cells = _binary_positions(raw, listing.end(), n, header)
        else:
            positions, cells = _ascii_positions(raw[listing.end():], n)
    except (OSError, EOFError, ValueError, IndexError) as exc:
        raise CaseError(path, f"parcel positions unreadable: {exc}", field="positions") from exc
    return positions, cells


def _ascii_positions(body: bytes, n: int) -> tuple[np.ndarray, np.ndarray]:
    end = body.rfind(b")")
    if end < 0:
        raise ValueError("the list of parcels does not end")
    tokens = body[:end].translate(None, b"()").split()
    if len(tokens) != 4 * n:
        raise ValueError(f"{len(tokens)} numbers where {n} parcels need {4 * n}")
    values = np.array(tokens, dtype=np.float64).reshape(n, 4)  # float() of each: exact as written
    cells = values[:, 3].astype(np.int64)
    if not np.array_equal(cells, values[:, 3]):
        raise ValueError("a parcel's cell is not a whole number")
    return values[:, :3].copy(), cells


def _binary_positions(raw: bytes, offset: int, n: int, header: str) -> tuple[np.ndarray, np.ndarray]:
    """Each parcel as OpenFOAM's particle::writePosition writes it in binary: '(', its
    position (three scalars) and cell (a label) as raw bytes, ')', a newline."""
    arch = re.search(r'arch\s+"([^"]*)"', header)
    arch_text = arch.group(1) if arch else "LSB;label=32;scalar=64"
    sizes = dict(re.findall(r"(label|scalar)=(\d+)", arch_text))
    order = ">" if "MSB" in arch_text else "<"
    scalar, label = int(sizes.get("scalar", 64)) // 8, int(sizes.get("label", 32)) // 8
    record = np.dtype([("open", "S1"), ("position", f"{order}f{scalar}", (3,)), ("cell", f"{order}i{label}"),
                       ("close", "S1"), ("newline", "S1")])
    offset += len(raw[offset:]) - len(raw[offset:].lstrip())
    data = np.frombuffer(raw, dtype=record, count=n, offset=offset)
    if n and not (np.all(data["open"] == b"(") and np.all(data["close"] == b")")):
        raise ValueError(f"not {n} binary records of {scalar}-byte scalars and {label}-byte labels")
    if not raw[offset + n * record.itemsize:].lstrip().startswith(b")"):
        raise ValueError("the list of parcels does not end after its last parcel")
    return data["position"].astype(np.float64), data["cell"].astype(np.int64)


def read_positions(case: os.PathLike[str] | str, time_name: str, cloud: str = CLOUD_NAME) -> np.ndarray:
    """The positions of the parcels of ``cloud`` at ``time_name`` of ``case``, (N, 3) float64,
    in the order of the cloud's files: from its ``positions`` file (:func:`read_positions_file`,
    exact), or for a cloud that has only barycentric ``coordinates`` through foamToVTK (float32)."""
    case = Path(case).absolute()
    folder = case / time_name / "lagrangian" / cloud
    if _exists(folder / "positions"):
        return read_positions_file(folder / "positions")[0]
    if _exists(folder / "coordinates"):
        return _positions_through_foam_to_vtk(case, time_name, cloud)
    raise CaseError(folder / "positions", f"no cloud '{cloud}' at time {time_name}", field="positions")


def _positions_through_foam_to_vtk(case: Path, time_name: str, cloud: str) -> np.ndarray:
    """Positions through foamToVTK, in a throw-away case of symbolic links."""
    path = case / time_name / "lagrangian" / cloud / "coordinates"
    if shutil.which("foamToVTK", path=foam_env()["PATH"]) is None:
        raise CaseError(path, "cloud has no 'positions' file and foamToVTK is not on PATH", field="positions")
    with tempfile.TemporaryDirectory(prefix="dsmcparcel-") as scratch:
        shadow = Path(scratch) / case.name
        shadow.mkdir()
        for entry in ("system", "constant", time_name):
            (shadow / entry).symlink_to(case / entry)
        run = run_application(shadow, "foamToVTK", "-time", time_name, "-no-internal", "-no-boundary",
                              log=Path(scratch) / "log.foamToVTK", check=False)
        outputs = sorted((shadow / "VTK" / "lagrangian" / cloud).glob("*.vtp"))
        if run.returncode != 0 or not outputs:
            lines = [line.strip() for line in run.log.splitlines() if line.strip()]
            reason = lines[-1] if lines else f"exit code {run.returncode}"
            raise CaseError(path, f"foamToVTK failed: {reason}", field="positions")
        return np.asarray(pv.read(outputs[-1]).points, dtype=np.float64)


# ----- the case's dictionaries --------------------------------------------------


@dataclass(frozen=True)
class ParticleProperties:
    """What l_R = v_t^2/g (Eq. 18-19) needs, and where it came from."""

    diameter: float = math.nan
    particle_density: float = math.nan
    gas_density: float = math.nan
    gas_viscosity: float = math.nan
    gravity: float = STANDARD_GRAVITY
    terminal_velocity: float = math.nan
    relaxation_distance: float = math.nan
    source: str = ""


def _number(value: Any) -> float:
    """A plain or dimensioned OpenFOAM entry as a float (NaN when absent)."""
    value = getattr(value, "value", value)
    try:
        return float(value)
    except (TypeError, ValueError):
        return math.nan


def dictionary_entry(path: Path, *keys: str) -> Any:
    """First of ``keys`` (``a/b`` for a sub-dictionary) found in a dictionary file, else None."""
    if not path.is_file():
        return None
    try:
        dictionary = FoamFile(path)
        for key in keys:
            node: Any = dictionary
            for part in key.split("/"):
                node = node.get(part) if hasattr(node, "get") else None
                if node is None:
                    break
            if node is not None:
                return node
    except Exception as exc:
        raise CaseError(path, f"dictionary unreadable: {exc}") from exc
    return None


def read_particle_properties(
    case: Case, diameter: float, terminal_velocity_override: float | None = None
) -> ParticleProperties:
    """Gravity, densities and gas viscosity from the case's dictionaries, and l_R.

    Looked for, first found wins: ``constant/g`` (``value``, else 9.81);
    particle density in ``constant/<cloud>Properties`` (``constantProperties/rho0``);
    gas density and viscosity in ``constant/gasProperties`` (``rhoGas``, ``muGas``,
    as the project's riser template writes them), else
    ``constant/transportProperties`` (``rho``/``rhoInf``/``rho.<phase>``, ``mu``
    or ``nu`` times the density). v_t is the Morsi-Alexander terminal velocity
    of ``diameter`` (the parcels' mean); ``terminal_velocity_override`` replaces it.
    """
    constant = case.path / "constant"
    g_value = dictionary_entry(constant / "g", "value")
    gravity = float(np.linalg.norm(np.asarray(g_value, dtype=np.float64))) if g_value is not None else math.nan
    if not gravity > 0:
        gravity = STANDARD_GRAVITY
    rho_p = _number(dictionary_entry(constant / f"{case.cloud}Properties", "constantProperties/rho0"))
    rho_f = _number(dictionary_entry(constant / "gasProperties", "rhoGas"))
    mu = _number(dictionary_entry(constant / "gasProperties", "muGas"))
    transport = constant / "transportProperties"
    if not (math.isfinite(rho_f) and math.isfinite(mu)) and transport.is_file():
        phase = dictionary_entry(transport, "continuousPhaseName")
        suffix = [f".{phase}"] if phase else []
        rho_f = _number(dictionary_entry(transport, *[f"rho{s}" for s in suffix], "rho", "rhoInf"))
        mu = _number(dictionary_entry(transport, *[f"mu{s}" for s in suffix], "mu"))
        if not math.isfinite(mu):
            mu = _number(dictionary_entry(transport, *[f"nu{s}" for s in suffix], "nu")) * rho_f
    if terminal_velocity_override is not None:
        v_t, source = float(terminal_velocity_override), "terminal velocity given on the command line"
    elif all(math.isfinite(v) and v > 0 for v in (diameter, rho_p, rho_f, mu)):
        v_t = terminal_velocity(diameter, rho_p, rho_f, mu, gravity)
        source = "Morsi-Alexander terminal velocity of the parcels' diameter and the case's properties"
    else:
        v_t = math.nan
        source = (
            "l_R unknown: no parcel diameter, particle density (constant/cloudProperties) or gas "
            "density and viscosity (constant/gasProperties) in the case; use --terminal-velocity"
        )
    return ParticleProperties(
        diameter=diameter, particle_density=rho_p, gas_density=rho_f, gas_viscosity=mu, gravity=gravity,
        terminal_velocity=v_t,
        relaxation_distance=relaxation_distance(v_t, gravity) if math.isfinite(v_t) else math.nan,
        source=source,
    )  # fmt: skip


def entry_number(path: Path, *keys: str) -> float:
    """dictionary_entry as a float (NaN when absent)."""
    return _number(dictionary_entry(path, *keys))


def open_case(path: os.PathLike[str] | str, cloud: str = CLOUD_NAME) -> Case:
    return Case(path, cloud=cloud)
