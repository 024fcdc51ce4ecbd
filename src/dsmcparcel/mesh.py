"""The doubly periodic 2D box of seed 000 (Fig. 1) as a blockMesh case.

x is the out-of-plane direction (one cell, ``empty`` front and back), y the
horizontal and z the vertical; the y and z sides are paired ``cyclic``.
blockMesh numbers the cells of its single block x fastest, then y, then z,
so the cell holding a point follows from its (y, z) indices.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .casetemplate import TEMPLATE, render
from .openfoam import run_application


@dataclass(frozen=True)
class PeriodicBox:
    """Width W (y), height L (z), thickness (x) and cells ny x nz."""

    width: float
    height: float
    ny: int
    nz: int
    thickness: float | None = None

    def __post_init__(self) -> None:
        for name in ("width", "height"):
            if not getattr(self, name) > 0:
                raise ValueError(f"PeriodicBox: {name} must be positive")
        for name in ("ny", "nz"):
            if getattr(self, name) < 1:
                raise ValueError(f"PeriodicBox: {name} must be at least 1")

    @property
    def dx(self) -> float:
        """Thickness of the one cell layer (default: the horizontal cell size)."""
        return self.thickness if self.thickness is not None else self.width / self.ny

    @property
    def cell_volume(self) -> float:
        return self.dx * (self.width / self.ny) * (self.height / self.nz)

    @property
    def volume(self) -> float:
        return self.dx * self.width * self.height

    @property
    def n_cells(self) -> int:
        return self.ny * self.nz

    def cell_of(self, y: np.ndarray, z: np.ndarray) -> np.ndarray:
        """Cell index of points (y, z) inside the box."""
        iy = np.clip((np.asarray(y) / self.width * self.ny).astype(np.int64), 0, self.ny - 1)
        iz = np.clip((np.asarray(z) / self.height * self.nz).astype(np.int64), 0, self.nz - 1)
        return iy + self.ny * iz

    def block_mesh_dict(self) -> str:
        """system/blockMeshDict of this box (templates/riser's, commented)."""
        return render(TEMPLATE / "system" / "blockMeshDict", self.template_values())

    def template_values(self) -> dict[str, float | int]:
        """What goes into the @name@ of templates/riser/system/blockMeshDict."""
        return {"thickness": self.dx, "width": self.width, "height": self.height, "ny": self.ny, "nz": self.nz}

    def write(self, case_dir: str | Path, mesh: bool = True) -> None:
        """Write system/blockMeshDict and (by default) mesh it with blockMesh."""
        case = Path(case_dir)
        (case / "system").mkdir(parents=True, exist_ok=True)
        (case / "system" / "blockMeshDict").write_text(self.block_mesh_dict())
        control = case / "system" / "controlDict"
        if not control.exists():
            # blockMesh needs a controlDict; the case writer replaces it
            control.write_text(
                "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
                "application blockMesh;\nstartTime 0;\nendTime 0;\ndeltaT 1;\n"
                "writeControl timeStep;\nwriteInterval 1;\n"
            )
        if mesh:
            run_block_mesh(case)


def run_block_mesh(case_dir: str | Path) -> None:
    """blockMesh on the case's system/blockMeshDict (log in log.blockMesh)."""
    run_application(Path(case_dir), "blockMesh")
