"""Synthetic inputs for the tests: solid-fraction fields with planted clusters,
and real OpenFOAM case directories written in OpenFOAM's own ASCII format."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path

import numpy as np

from dsmcparcel.mesh import run_block_mesh

Cell = tuple[int, int]  # (iz, iy) before wrapping

BACKGROUND = 0.002
DENSE = 0.05


def v_cells(apex_z: int, apex_y: int, rows: int, thickness: int = 1, inverted: bool = False) -> list[Cell]:
    """A V (or inverse V when ``inverted``) with its apex at (apex_z, apex_y).

    Row k above the apex (below, inverted) holds two arms reaching out to
    apex_y - k - (thickness - 1) and apex_y + k + (thickness - 1), so the
    widest row spans ``v_width(rows, thickness)`` cells.
    """
    # Right arm of row k: apex_y+k .. apex_y+k+thickness-1; left arm mirrored.
    cells = []
    for k in range(rows):
        z = apex_z - k if inverted else apex_z + k
        for t in range(thickness):
            cells.append((z, apex_y + k + t))
            cells.append((z, apex_y - k - t))
    return sorted(set(cells))


def v_width(rows: int, thickness: int = 1) -> int:
    return 2 * (rows - 1) + 2 * thickness - 1


def disk_cells(centre_z: int, centre_y: int, radius: float) -> list[Cell]:
    r = int(np.ceil(radius))
    return [
        (centre_z + dz, centre_y + dy)
        for dz in range(-r, r + 1)
        for dy in range(-r, r + 1)
        if dz * dz + dy * dy <= radius * radius
    ]


def rectangle_cells(z0: int, y0: int, rows: int, columns: int) -> list[Cell]:
    return [(z0 + i, y0 + j) for i in range(rows) for j in range(columns)]


def paint(shape: tuple[int, int], groups: Iterable[Iterable[Cell]],
          background: float = BACKGROUND, dense: float = DENSE) -> np.ndarray:
    """A (nz, ny) solid-fraction field: ``background`` with ``dense`` cells, indices wrapped."""
    nz, ny = shape
    field = np.full(shape, background)
    for cells in groups:
        for iz, iy in cells:
            field[iz % nz, iy % ny] = dense
    return field


NZ, NY = 40, 48  # the planted scene's grid


def planted_scene() -> tuple[np.ndarray, list[dict]]:
    """A (NZ, NY) field with nine clusters (three wrap, one across the corner) and one
    speck too small to count; with the list of what was planted (sizes in cells)."""
    expected = [
        dict(cells=v_cells(4, 10, 6), shape="V", width=v_width(6), height=6, wraps=(False, False)),
        dict(cells=v_cells(30, 30, 5, inverted=True), shape="inverse-V", width=v_width(5), height=5,
             wraps=(False, False)),
        # arms cross the y = 0 boundary
        dict(cells=v_cells(15, 1, 5), shape="V", width=v_width(5), height=5, wraps=(True, False)),
        # arms hang down through z = 0 into the top rows
        dict(cells=v_cells(1, 22, 6, inverted=True), shape="inverse-V", width=v_width(6), height=6,
             wraps=(False, True)),
        # across the corner: both boundaries at once
        dict(cells=v_cells(37, 46, 6), shape="V", width=v_width(6), height=6, wraps=(True, True)),
        dict(cells=disk_cells(22, 40, 2.5), shape="other", width=5, height=5, wraps=(False, False)),
        # a horizontal band closing on itself round the width
        dict(cells=rectangle_cells(12, 0, 2, NY), shape="other", width=NY, height=2, wraps=(False, False),
             spans_y=True),
        dict(cells=rectangle_cells(26, 12, 8, 2), shape="other", width=2, height=8, wraps=(False, False)),
        # a straight tilted strand: constant span, not a V
        dict(cells=[(16 + k, 20 + k + t) for k in range(7) for t in range(2)], shape="other", width=8,
             height=7, wraps=(False, False)),
    ]  # fmt: skip
    speck = [(35, 5), (35, 6)]
    field = paint((NZ, NY), [e["cells"] for e in expected] + [speck])
    return field, expected



# ----- OpenFOAM case directories ----------------------------------------------

PATCHES = {"front": "empty", "back": "empty", "left": "cyclic", "right": "cyclic",
           "bottom": "cyclic", "top": "cyclic"}

def _header(cls: str, obj: str, location: str) -> str:
    return (
        "FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
        f"    class       {cls};\n    location    \"{location}\";\n    object      {obj};\n}}\n\n"
    )


def write_mesh(case: Path, ny: int, nz: int, width: float, height: float, thickness: float) -> None:
    """system/ and a blockMesh-made 1 x ny x nz mesh with cyclic y and z pairs."""
    (case / "system").mkdir(parents=True, exist_ok=True)
    (case / "constant").mkdir(exist_ok=True)
    (case / "system" / "controlDict").write_text(
        _header("dictionary", "controlDict", "system")
        + "application dsmcParcelFoam;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\n"
        "endTime 1;\ndeltaT 0.001;\nwriteControl adjustable;\nwriteInterval 0.1;\n"
        "writeFormat ascii;\nwritePrecision 17;\ntimeFormat general;\ntimePrecision 6;\n"
    )
    (case / "system" / "fvSchemes").write_text(
        _header("dictionary", "fvSchemes", "system")
        + "ddtSchemes { default Euler; }\ngradSchemes { default Gauss linear; }\n"
        "divSchemes { default none; }\nlaplacianSchemes { default Gauss linear corrected; }\n"
        "interpolationSchemes { default linear; }\nsnGradSchemes { default corrected; }\n"
    )
    (case / "system" / "fvSolution").write_text(_header("dictionary", "fvSolution", "system"))
    x, y, z = thickness, width, height
    (case / "system" / "blockMeshDict").write_text(
        _header("dictionary", "blockMeshDict", "system")
        + "scale 1;\n"
        f"vertices ( (0 0 0) ({x} 0 0) ({x} {y} 0) (0 {y} 0) (0 0 {z}) ({x} 0 {z}) ({x} {y} {z}) (0 {y} {z}) );\n"
        f"blocks ( hex (0 1 2 3 4 5 6 7) (1 {ny} {nz}) simpleGrading (1 1 1) );\n"
        "boundary (\n"
        "  front  { type empty; faces ((0 4 7 3)); }\n"
        "  back   { type empty; faces ((1 2 6 5)); }\n"
        "  left   { type cyclic; neighbourPatch right; faces ((0 1 5 4)); }\n"
        "  right  { type cyclic; neighbourPatch left; faces ((3 7 6 2)); }\n"
        "  bottom { type cyclic; neighbourPatch top; faces ((0 3 2 1)); }\n"
        "  top    { type cyclic; neighbourPatch bottom; faces ((4 5 6 7)); }\n"
        ");\n"
    )
    run_block_mesh(case)


def _values(values: np.ndarray) -> str:
    values = np.asarray(values, dtype=np.float64)
    if values.ndim == 1:
        return "\n".join(repr(float(v)) for v in values)
    return "\n".join("(" + " ".join(repr(float(c)) for c in row) + ")" for row in values)


def write_cell_field(case: Path, time: str, name: str, cell_values: np.ndarray | float | tuple) -> None:
    """A vol field in OpenFOAM's ASCII layout; a scalar or 3-tuple writes a uniform field."""
    directory = case / time
    directory.mkdir(parents=True, exist_ok=True)
    values = np.asarray(cell_values, dtype=np.float64)
    vector = values.ndim == 2 or values.shape == (3,)
    kind = "Vector" if vector else "Scalar"
    dims = {"U": "[0 1 -1 0 0 0 0]", "Up": "[0 1 -1 0 0 0 0]", "p": "[0 2 -2 0 0 0 0]"}.get(
        name, "[0 0 0 0 0 0 0]")
    if values.ndim == 0 or values.shape == (3,):
        text = "uniform " + (repr(float(values)) if values.ndim == 0
                             else "(" + " ".join(repr(float(v)) for v in values) + ")")
    else:
        text = f"nonuniform List<{kind.lower()}> \n{len(values)}\n(\n{_values(values)}\n)\n"
    boundary = "".join(f"    {patch}\n    {{\n        type            {kind_};\n    }}\n"
                       for patch, kind_ in PATCHES.items())
    (directory / name).write_text(
        _header(f"vol{kind}Field", name, time)
        + f"dimensions      {dims};\n\ninternalField   {text};\n\nboundaryField\n{{\n{boundary}}}\n"
    )


def write_cloud(case: Path, time: str, positions: np.ndarray, cells: np.ndarray,
                fields: Mapping[str, np.ndarray], cloud: str = "cloud") -> None:
    """lagrangian/<cloud>/ in the layout v1912 writes: the old-style positions file
    ``(x y z) celli`` and one file per parcel property."""
    directory = case / time / "lagrangian" / cloud
    directory.mkdir(parents=True, exist_ok=True)
    n = len(positions)
    location = f"{time}/lagrangian/{cloud}"
    lines = "\n".join(
        "(" + " ".join(repr(float(c)) for c in p) + f") {int(cell)}" for p, cell in zip(positions, cells)
    )
    (directory / "positions").write_text(
        _header("Cloud<basicKinematicCollidingParcel>", "positions", location) + f"{n}\n(\n{lines}\n)\n"
    )
    # What v1912 reads to take the cloud as old-style positions (as foamFormatConvert needs).
    uniform = case / time / "uniform" / "lagrangian" / cloud
    uniform.mkdir(parents=True, exist_ok=True)
    (uniform / "cloudProperties").write_text(
        _header("dictionary", "cloudProperties", f"{time}/uniform/lagrangian/{cloud}")
        + f"geometry positions;\n\nprocessor0\n{{\n    particleCount {n};\n}}\n"
    )
    for name, values in fields.items():
        values = np.asarray(values)
        if values.dtype.kind in "iu":
            cls, text = "labelField", "\n".join(str(int(v)) for v in values)
        elif values.ndim == 2:
            cls, text = "vectorField", _values(values)
        else:
            cls, text = "scalarField", _values(values)
        (directory / name).write_text(_header(cls, name, location) + f"{n}\n(\n{text}\n)\n")


def cell_numbers(positions: np.ndarray, ny: int, nz: int, width: float, height: float) -> np.ndarray:
    """OpenFOAM cell number of each position in a blockMesh 1 x ny x nz block (y fastest)."""
    iy = np.minimum((positions[:, 1] / width * ny).astype(int), ny - 1)
    iz = np.minimum((positions[:, 2] / height * nz).astype(int), nz - 1)
    return iy + ny * iz


# Vertical particle velocities planted in the cluster case (m/s).
V_VELOCITY, INVERSE_V_VELOCITY, OTHER_VELOCITY, GAS_VELOCITY = -0.1, 0.8, 0.3, 0.6


def write_cluster_case(case: Path, times: Iterable[str] = ("0.1", "0.2", "0.3"), width: float = 0.24,
                       height: float = 0.16, diameter: float = 61.3e-6, parcels: int = 960) -> Path:
    """A real case (blockMesh, NY x NZ cells) holding the planted scene at every time:
    alphap, alphac, U (GAS_VELOCITY up), Up (V clusters fall, inverse-V rise fast), a
    small cloud of ``parcels`` of ``diameter`` and the gas and particle properties."""
    write_mesh(case, NY, NZ, width, height, width / NY)
    (case / "constant" / "gasProperties").write_text(
        _header("dictionary", "gasProperties", "constant") + "rhoGas 1.205;\nmuGas 1.81e-05;\n")
    (case / "constant" / "cloudProperties").write_text(
        _header("dictionary", "cloudProperties", "constant")
        + "constantProperties\n{\n    rho0 1780;\n}\n")
    (case / "constant" / "g").write_text(
        _header("uniformDimensionedVectorField", "g", "constant")
        + "dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 -9.81);\n")
    field, expected = planted_scene()
    up_z = np.full(field.shape, OTHER_VELOCITY)
    for planted in expected:
        velocity = {"V": V_VELOCITY, "inverse-V": INVERSE_V_VELOCITY}.get(planted["shape"], OTHER_VELOCITY)
        for iz, iy in planted["cells"]:
            up_z[iz % NZ, iy % NY] = velocity
    gas = np.zeros((NZ * NY, 3))
    gas[:, 2] = GAS_VELOCITY
    particle = np.zeros((NZ * NY, 3))
    particle[:, 2] = up_z.ravel()
    rng = np.random.default_rng(11)
    positions = np.column_stack([np.full(parcels, width / NY / 2), rng.uniform(0, width, parcels),
                                 rng.uniform(0, height, parcels)])
    for time in times:
        write_cell_field(case, time, "alphap", field.ravel())
        write_cell_field(case, time, "alphac", 1.0 - field.ravel())
        write_cell_field(case, time, "U", gas)
        write_cell_field(case, time, "Up", particle)
        write_cloud(case, time, positions, cell_numbers(positions, NY, NZ, width, height),
                    {"U": np.zeros((parcels, 3)), "d": np.full(parcels, diameter),
                     "nParticle": np.full(parcels, 20.0)})
    return case
