"""The riser's dictionaries as an OpenFOAM user reads them.

``templates/riser/`` holds every dictionary and gas field of a riser case,
laid out and commented as in OpenFOAM's tutorials, with ``@name@`` where a
parameter goes.  The committed case directories (``tutorials/riser61um``,
``cases/*``) are these files filled in for their preset, so what the Python
template writes and what a user reads and edits are the same text.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, Mapping

__all__ = ["TEMPLATE", "TEMPLATE_FILES", "dictionary_block", "render", "write_template"]

TEMPLATE = Path(__file__).parent / "templates" / "riser"

#: Every file of a riser case that is not generated (mesh, parcels, results), relative to the case
TEMPLATE_FILES: tuple[Path, ...] = tuple(sorted(p.relative_to(TEMPLATE) for p in TEMPLATE.rglob("*") if p.is_file()))

if not TEMPLATE_FILES:
    raise ImportError(f"dsmcparcel.casetemplate: no template files in {TEMPLATE} (an install without the package data)")

_PLACEHOLDER = re.compile(r"@(\w+)@")


def render(template: Path, values: Mapping[str, Any]) -> str:
    """``template``'s text with each ``@name@`` replaced by ``values[name]``."""
    text = template.read_text()
    missing = sorted(set(_PLACEHOLDER.findall(text)) - set(values))
    if missing:
        raise KeyError(f"{template}: no value for {', '.join(missing)}")
    return _PLACEHOLDER.sub(lambda match: _format(values[match.group(1)]), text)


def write_template(case: Path, values: Mapping[str, Any], names: tuple[Path, ...] = TEMPLATE_FILES) -> list[Path]:
    """Write ``names`` (all the template's files by default) into ``case``."""
    written = []
    for name in names:
        path = Path(case) / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(render(TEMPLATE / name, values))
        written.append(path)
    return written


def dictionary_block(entries: Mapping[str, Any], indent: int) -> str:
    """Entries as OpenFOAM writes them (keyword padded to 16), one per line;
    ``None`` is a bare keyword, a mapping a sub-dictionary."""
    pad = " " * indent
    lines = []
    for key, value in entries.items():
        if value is None:
            lines.append(f"{pad}{key};")
        elif isinstance(value, Mapping):
            lines += [f"{pad}{key}", f"{pad}{{"]
            if value:
                lines.append(dictionary_block(value, indent + 4))
            lines.append(f"{pad}}}")
        else:
            lines.append(f"{pad}{key:<15} {_format(value)};")
    return "\n".join(lines)


def _format(value: Any) -> str:
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, (list, tuple)):
        return "(" + " ".join(_format(v) for v in value) + ")"
    return str(value)
