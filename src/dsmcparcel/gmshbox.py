"""The periodic box meshed by gmsh instead of blockMesh.

gmsh meshes the box with structured hexahedra, its opposite faces meshed
alike (periodic constraints: each face's mesh is its partner's,
translated), and writes it in its MSH 2.2 format.  OpenFOAM's ``gmshToFoam`` converts it,
and ``createPatch`` makes the three face pairs ``cyclic``, ordering their
faces so that partners match.  The patch names are the blockMesh box's,
so the template's fields and dictionaries serve both.

The solver and cloud take any such mesh; the initial parcels' cell numbers
(``dsmcparcel init-cloud``, computed for blockMesh's cell order) are only
a starting guess there: OpenFOAM locates each parcel from it when it
converts the cloud to its barycentric form.  The analysis recovers the
regular grid from the cell centres, whatever order the cells are in.

``dsmcparcel case PRESET DIR --nx N --mesher gmsh`` writes a riser case
on such a mesh.  (meshio is not needed: gmsh writes the format gmshToFoam
reads.)
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from .foamdicts import write_dict
from .mesh import PeriodicBox
from .openfoam import run_application

__all__ = ["CREATE_PATCH_DICT", "GmshError", "write_gmsh_box"]

#: The cyclic pairs (the patch at 0, its partner at the far end, the axis): the blockMesh box's names
_PAIRS = (("front", "back", 0), ("left", "right", 1), ("bottom", "top", 2))

CREATE_PATCH_DICT = Path("system") / "createPatchDict"


class GmshError(RuntimeError):
    """gmsh or the conversion failed; the message says which step."""


def _create_patch_dict(box: PeriodicBox) -> dict[str, Any]:
    extent = (box.depth, box.width, box.height)
    patches = []
    for lower, upper, axis in _PAIRS:
        if axis == 0 and not box.is_3d:
            continue
        for name, partner, sign in ((lower, upper, 1), (upper, lower, -1)):
            separation = [0.0, 0.0, 0.0]
            separation[axis] = sign * extent[axis]  # createPatch's sign: the lower patch's is +extent
            patches.append({
                "name": name,
                "patchInfo": {"type": "cyclic", "neighbourPatch": partner, "transform": "translational",
                              "separationVector": separation},
                "constructFrom": "patches", "patches": [f"{name}Faces"],
            })
    return {"pointSync": False, "patches": patches}


def write_gmsh_box(case_dir: str | Path, box: PeriodicBox) -> Path:
    """Mesh ``box`` with gmsh into ``case_dir/constant/polyMesh``: its
    nx x ny x nz cells as transfinite (structured) hexahedra, the face
    pairs cyclic.  The case needs its system/controlDict.  Returns the .msh
    file.

    Tetrahedra are not offered: on a periodic tetrahedral box the gas
    solver's pressure and driving-gradient correctors diverge in the first
    step (seen with the cloud uncoupled too, and with upwind convection or
    limited non-orthogonal correction; dsmcParcelFoam stops with its
    divergence message), an open problem."""
    import gmsh

    if not box.is_3d:
        raise GmshError("write_gmsh_box: the gmsh box is 3D (nx > 1); a 2D box has one cell of thickness")
    case = Path(case_dir)
    extent = (box.depth, box.width, box.height)
    msh = case / "constant" / "box.msh"
    msh.parent.mkdir(parents=True, exist_ok=True)
    gmsh.initialize(["-noenv"], readConfigFiles=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("periodicBox")
        volume = gmsh.model.occ.addBox(0, 0, 0, *extent)
        gmsh.model.occ.synchronize()
        faces = {}
        for _, tag in gmsh.model.getBoundary([(3, volume)], oriented=False):
            centre = gmsh.model.occ.getCenterOfMass(2, tag)
            for lower, upper, axis in _PAIRS:
                if abs(centre[axis]) < 1e-9 * extent[axis]:
                    faces[lower] = tag
                elif abs(centre[axis] - extent[axis]) < 1e-9 * extent[axis]:
                    faces[upper] = tag
        for lower, upper, axis in _PAIRS:
            shift = [0.0, 0.0, 0.0]
            shift[axis] = extent[axis]
            affine = [1, 0, 0, shift[0], 0, 1, 0, shift[1], 0, 0, 1, shift[2], 0, 0, 0, 1]
            gmsh.model.mesh.setPeriodic(2, [faces[upper]], [faces[lower]], affine)
        for name, tag in faces.items():
            # named apart from the cyclic patch createPatch makes of it (it keeps a patch's type)
            gmsh.model.setPhysicalName(2, gmsh.model.addPhysicalGroup(2, [tag]), f"{name}Faces")
        gmsh.model.setPhysicalName(3, gmsh.model.addPhysicalGroup(3, [volume]), "internal")
        cells = (box.nx, box.ny, box.nz)
        for _, curve in gmsh.model.getEntities(1):
            low = gmsh.model.getBoundingBox(1, curve)
            along = max(range(3), key=lambda k: low[k + 3] - low[k])
            gmsh.model.mesh.setTransfiniteCurve(curve, cells[along] + 1)
        for _, surface in gmsh.model.getEntities(2):
            gmsh.model.mesh.setTransfiniteSurface(surface)
            gmsh.model.mesh.setRecombine(2, surface)
        gmsh.model.mesh.setTransfiniteVolume(volume)
        gmsh.option.setNumber("Mesh.MshFileVersion", 2.2)
        gmsh.model.mesh.generate(3)
        gmsh.write(str(msh))
    except Exception as error:  # gmsh raises plain Exceptions with its own message
        raise GmshError(f"gmsh could not mesh the box: {error}") from error
    finally:
        gmsh.finalize()
    run_application(case, "gmshToFoam", str(msh))
    write_dict(case / CREATE_PATCH_DICT, _create_patch_dict(box),
               comment="The gmsh box's opposite faces made cyclic (dsmcparcel.gmshbox)")
    run_application(case, "createPatch", "-overwrite")
    return msh
