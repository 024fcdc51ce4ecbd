"""The periodic box of Tanaka et al. (their Fig. 1) as a blockMesh case: 2D or 3D.

y is the horizontal and z the vertical direction; the y and z sides are
paired ``cyclic``.  x is the depth: one cell with ``empty`` front and back
in their 2D box, or ``nx`` cells with a third cyclic pair (front and
back) in the triply periodic 3D box.  blockMesh numbers the
cells of its single block x fastest, then y, then z, so the cell holding a
point follows from its (x, y, z) indices.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .casetemplate import TEMPLATE, render
from .foamdicts import write_dict
from .openfoam import run_application

_PATCH_FIELD = """    {name}
    {{
        type            {type};
    }}"""


@dataclass(frozen=True)
class PeriodicBox:
    """Width W (y), height L (z), cells ny x nz; in x, nx cells (1: the 2D
    box) over ``thickness`` (default: cells as wide as the horizontal ones)."""

    width: float
    height: float
    ny: int
    nz: int
    thickness: float | None = None
    nx: int = 1

    def __post_init__(self) -> None:
        for name in ("width", "height"):
            if not getattr(self, name) > 0:
                raise ValueError(f"PeriodicBox: {name} must be positive")
        if self.thickness is not None and not self.thickness > 0:
            raise ValueError("PeriodicBox: thickness (the depth in x) must be positive")
        for name in ("nx", "ny", "nz"):
            if getattr(self, name) < 1:
                raise ValueError(f"PeriodicBox: {name} must be at least 1")

    @property
    def is_3d(self) -> bool:
        """More than one cell in x: periodic in x too (front and back cyclic)."""
        return self.nx > 1

    @property
    def depth(self) -> float:
        """The extent in x."""
        return self.thickness if self.thickness is not None else self.nx * self.width / self.ny

    @property
    def dx(self) -> float:
        """The cell size in x (the 2D box's one cell layer)."""
        return self.depth / self.nx

    @property
    def cell_volume(self) -> float:
        return self.dx * (self.width / self.ny) * (self.height / self.nz)

    @property
    def volume(self) -> float:
        return self.depth * self.width * self.height

    @property
    def n_cells(self) -> int:
        return self.nx * self.ny * self.nz

    def cell_of(self, y: np.ndarray, z: np.ndarray, x: np.ndarray | None = None) -> np.ndarray:
        """Cell index of points (x, y, z) inside the box (x only in 3D)."""
        iy = np.clip((np.asarray(y) / self.width * self.ny).astype(np.int64), 0, self.ny - 1)
        iz = np.clip((np.asarray(z) / self.height * self.nz).astype(np.int64), 0, self.nz - 1)
        if x is None:
            if self.is_3d:
                raise ValueError("PeriodicBox.cell_of: a 3D box needs the points' x")
            return iy + self.ny * iz
        ix = np.clip((np.asarray(x) / self.depth * self.nx).astype(np.int64), 0, self.nx - 1)
        return ix + self.nx * (iy + self.ny * iz)

    def block_mesh_dict(self) -> str:
        """system/blockMeshDict of this box (templates/riser's, commented)."""
        return render(TEMPLATE / "system" / "blockMeshDict", self.template_values())

    def template_values(self) -> dict[str, float | int | str]:
        """What goes into the box's @name@ of templates/riser (blockMeshDict and the 0/ fields)."""
        if self.is_3d:
            description = (f"and {self.nx} cells deep in x, periodic in all three\n"
                           "// directions (triply periodic)")
            patches = ("front  { type cyclic; neighbourPatch back;   faces ((0 3 7 4)); }\n"
                       "    back   { type cyclic; neighbourPatch front;  faces ((1 5 6 2)); }")
            fields = _PATCH_FIELD.format(name="front", type="cyclic") + "\n" + \
                _PATCH_FIELD.format(name="back", type="cyclic")
            cells = "nx x ny x nz cells, periodic in x (front/back) too"
        else:
            description = "one cell of thickness in x.  The parcels still move in 3D"
            patches = "frontAndBack { type empty; faces ((0 3 7 4) (1 5 6 2)); }"
            fields = _PATCH_FIELD.format(name="frontAndBack", type="empty")
            cells = "1 x ny x nz cells; the thickness is one horizontal cell"
        return {"thickness": self.depth, "width": self.width, "height": self.height,
                "nx": self.nx, "ny": self.ny, "nz": self.nz, "depthDescription": description,
                "blockCells": cells, "depthPatches": patches, "depthPatchFields": fields}

    def write(self, case_dir: str | Path, mesh: bool = True) -> None:
        """Write system/blockMeshDict and (by default) mesh it with blockMesh."""
        case = Path(case_dir)
        (case / "system").mkdir(parents=True, exist_ok=True)
        (case / "system" / "blockMeshDict").write_text(self.block_mesh_dict())
        control = case / "system" / "controlDict"
        if not control.exists():
            # blockMesh needs a controlDict; the case writer replaces it
            write_dict(control, {"application": "blockMesh", "startTime": 0, "endTime": 0, "deltaT": 1,
                                 "writeControl": "timeStep", "writeInterval": 1})
        if mesh:
            run_block_mesh(case)


def run_block_mesh(case_dir: str | Path) -> None:
    """blockMesh on the case's system/blockMeshDict (log in log.blockMesh)."""
    run_application(Path(case_dir), "blockMesh")
