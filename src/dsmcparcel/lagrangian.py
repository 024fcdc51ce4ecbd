"""Write a cloud of spinning parcels as OpenFOAM lagrangian files.

The files are the ones ``basicSpinningCloud`` reads at start-up: the
positions in the pre-v1706 ``(x y z) celli`` form (flagged as such in
``uniform/lagrangian/<cloud>/cloudProperties`` so OpenFOAM locates each
parcel from its known cell, which is fast) and every KinematicParcel field
plus the spin ``omega``.  Writing the parcels directly rather than through
an injection model lets each parcel carry its own fluctuation velocity
(Tanaka et al., Sec. 3.1: uniform mean velocity, a fluctuation per particle).
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike

from .foamdicts import write_dict

PARCEL_CLASS = "Cloud<basicSpinningParcel>"

_HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    location    "{location}";
    object      {name};
}}

"""


def _write_list(path: Path, cls: str, location: str, rows: np.ndarray, fmt: str) -> None:
    buffer = io.StringIO()
    buffer.write(_HEADER.format(cls=cls, location=location, name=path.name))
    buffer.write(f"{len(rows)}\n(\n")
    if len(rows):
        np.savetxt(buffer, rows, fmt=fmt)
    buffer.write(")\n")
    path.write_text(buffer.getvalue())


def write_cloud(
    case_dir: str | Path,
    time_name: str,
    positions: ArrayLike,
    cells: ArrayLike,
    U: ArrayLike,
    d: ArrayLike,
    rho: ArrayLike,
    nParticle: ArrayLike,
    omega: ArrayLike | None = None,
    cloud_name: str = "cloud",
) -> Path:
    """Write parcels at ``case_dir/time_name/lagrangian/cloud_name``.

    ``positions``, ``U`` and ``omega`` are (N, 3) arrays; ``cells`` the
    owning cell of each parcel; ``d``, ``rho`` and ``nParticle`` scalars or
    (N,) arrays.  Returns the cloud folder.
    """
    pos = np.asarray(positions, dtype=float).reshape(-1, 3)
    n = len(pos)
    cell = np.asarray(cells, dtype=np.int64).reshape(n)
    vel = np.asarray(U, dtype=float).reshape(n, 3)
    spin = np.zeros((n, 3)) if omega is None else np.asarray(omega, dtype=float).reshape(n, 3)
    diameter = np.broadcast_to(np.asarray(d, dtype=float), (n,))
    density = np.broadcast_to(np.asarray(rho, dtype=float), (n,))
    number = np.broadcast_to(np.asarray(nParticle, dtype=float), (n,))

    for name, values in (("d", diameter), ("rho", density), ("nParticle", number)):
        if n and not np.all(values > 0):
            raise ValueError(f"write_cloud: {name} must be positive for every parcel")
    if n and (cell.min() < 0):
        raise ValueError("write_cloud: cells must be non-negative cell indices")

    case = Path(case_dir)
    location = f"{time_name}/lagrangian/{cloud_name}"
    folder = case / time_name / "lagrangian" / cloud_name
    folder.mkdir(parents=True, exist_ok=True)

    # Positions with their cell, read as the old format (flagged below)
    buffer = io.StringIO()
    buffer.write(_HEADER.format(cls=PARCEL_CLASS, location=location, name="positions"))
    buffer.write(f"{n}\n(\n")
    if n:
        rows = np.column_stack([pos, cell])
        np.savetxt(buffer, rows, fmt="(%.12g %.12g %.12g) %d")
    buffer.write(")\n")
    (folder / "positions").write_text(buffer.getvalue())

    zeros = np.zeros(n)
    labels = {
        "active": np.ones(n, dtype=np.int64),
        "typeId": np.zeros(n, dtype=np.int64),
        "origProcId": np.zeros(n, dtype=np.int64),
        "origId": np.arange(n, dtype=np.int64),
    }
    for name, values in labels.items():
        _write_list(folder / name, "labelField", location, values.reshape(-1, 1), "%d")
    scalars = {
        "nParticle": number,
        "d": diameter,
        "dTarget": diameter,
        "rho": density,
        "age": zeros,
        "tTurb": zeros,
    }
    for name, values in scalars.items():
        _write_list(folder / name, "scalarField", location, np.asarray(values).reshape(-1, 1), "%.12g")
    vectors = {"U": vel, "UTurb": np.zeros((n, 3)), "omega": spin}
    for name, values in vectors.items():
        _write_list(folder / name, "vectorField", location, values, "(%.12g %.12g %.12g)")

    uniform = case / time_name / "uniform" / "lagrangian" / cloud_name
    uniform.mkdir(parents=True, exist_ok=True)
    write_dict(uniform / "cloudProperties", {"geometry": "positions", "processor0": {"particleCount": n}})
    return folder


def convert_to_coordinates(case_dir: str | Path, time_name: str = "0", cloud_name: str = "cloud") -> None:
    """Rewrite a cloud written by ``write_cloud`` in OpenFOAM's current
    (barycentric ``coordinates``) form with foamFormatConvert, so that
    decomposePar and restarts see one consistent format.  Needs the mesh.

    foamFormatConvert reads the positions without their identities and
    writes origId = -1 for every parcel; the identities are written back
    (the parcel order is kept).  It converts every object of the time, so
    it runs on a scratch case that holds only the cloud (the case's mesh
    and dictionaries linked): the gas fields beside the cloud, a committed
    case's commented 0/U and 0/p, stay as they are."""
    import shutil
    import tempfile

    from .openfoam import FoamError, run_application

    case = Path(case_dir)
    log = case / "log.foamFormatConvert"
    moved = (Path(time_name) / "lagrangian", Path(time_name) / "uniform" / "lagrangian")
    with tempfile.TemporaryDirectory(prefix="cloud-conversion-", dir=case) as scratch_dir:
        scratch = Path(scratch_dir)
        for name in ("system", "constant"):
            (scratch / name).symlink_to((case / name).resolve())
        for part in moved:
            (scratch / part).parent.mkdir(parents=True, exist_ok=True)
            shutil.move(case / part, scratch / part)
        result = run_application(scratch, "foamFormatConvert", "-time", time_name, log=log, check=False)
        for part in moved:
            shutil.move(scratch / part, case / part)
    if result.returncode != 0:
        raise FoamError(f"foamFormatConvert failed for {case}: see {log}")
    folder = case / time_name / "lagrangian" / cloud_name
    count = _parcel_count(case / time_name / "uniform" / "lagrangian" / cloud_name / "cloudProperties")
    location = f"{time_name}/lagrangian/{cloud_name}"
    _write_list(folder / "origId", "labelField", location, np.arange(count).reshape(-1, 1), "%d")
    _write_list(folder / "origProcId", "labelField", location, np.zeros((count, 1), dtype=np.int64), "%d")


def _parcel_count(uniform_properties: Path) -> int:
    from foamlib import FoamFile

    return int(FoamFile(uniform_properties)["processor0"]["particleCount"])


def read_parcel_field(case: Path, time_name: str, field: str, cloud: str = "cloud") -> np.ndarray:
    """A per-parcel field (scalar or vector) of ``time_name``, as written (float64)."""
    from foamlib import FoamFieldFile

    return np.asarray(FoamFieldFile(Path(case) / time_name / "lagrangian" / cloud / field)[None], dtype=float)
