"""Writing OpenFOAM dictionaries and cell fields with foamlib."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

import numpy as np
from foamlib import FoamFieldFile, FoamFile


def write_dict(
    path: str | Path, content: Mapping[str, Any], cls: str = "dictionary", comment: str | None = None
) -> Path:
    """Write ``content`` (nested dicts; ``None`` for a bare keyword) as an
    OpenFOAM dictionary file, replacing any previous file; ``comment``
    (lines of text) goes after the header as // comments, for the user who
    opens the file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.unlink(missing_ok=True)
    foam_file = FoamFile(path)
    with foam_file:
        foam_file["FoamFile"] = {"version": 2.0, "format": "ascii", "class": cls, "object": path.name}
        for key, value in content.items():
            foam_file[key] = value
    if comment:
        text = path.read_text()
        header_end = text.index("}", text.index("FoamFile")) + 1
        lines = "".join(f"// {line}".rstrip() + "\n" for line in comment.splitlines())
        path.write_text(text[:header_end] + "\n\n" + lines + text[header_end:])
    return path


def write_vol_field(
    path: str | Path,
    value: Any,
    dimensions: tuple[int, ...],
    boundary: Mapping[str, Mapping[str, Any]],
) -> Path:
    """Write a volScalarField or volVectorField; ``value`` is a uniform
    scalar/vector or a per-cell array ((n,) or (n, 3))."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.unlink(missing_ok=True)
    array = np.asarray(value, dtype=float)
    is_vector = array.shape[-1:] == (3,)
    field = FoamFieldFile(path)
    with field:
        field["FoamFile"] = {
            "version": 2.0,
            "format": "ascii",
            "class": "volVectorField" if is_vector else "volScalarField",
            "object": path.name,
        }
        field["dimensions"] = FoamFile.DimensionSet(*dimensions)
        if array.ndim == (1 if is_vector else 0):
            field["internalField"] = array.tolist() if is_vector else float(array)
        else:
            field["internalField"] = array
        field["boundaryField"] = {name: dict(entry) for name, entry in boundary.items()}
    return path


#: Boundary conditions of every field on the periodic box
PERIODIC_BOX_BOUNDARY: dict[str, dict[str, Any]] = {
    "left": {"type": "cyclic"},
    "right": {"type": "cyclic"},
    "bottom": {"type": "cyclic"},
    "top": {"type": "cyclic"},
    "frontAndBack": {"type": "empty"},
}
