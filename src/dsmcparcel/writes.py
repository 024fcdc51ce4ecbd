"""Complete and incomplete time directories.

dsmcParcelFoam finishes every write with a marker, ``<time>/uniform/writeComplete``,
renamed into place after every object of the time is written (one per
processor directory in a decomposed run; reconstructPar copies processor 0's
``uniform/`` last, so a reconstructed time carries it too).  The case writer
marks the initial time the same way.  A time directory without the marker,
in a case whose times carry markers, was cut off while it was written (a
kill, a full disk); a reader skips it and says so, and nothing deletes it.

A case in which no time carries a marker was written by hand or by an older
dsmcParcelFoam: every one of its times is taken as it is.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from foamlib import FoamCase

__all__ = ["MARKER", "SET_ASIDE_SUFFIX", "TimeSplit", "has_marker", "mark_complete", "processor_folders",
           "split_times", "time_names"]

#: Written last into every complete time directory (applications/solvers/dsmcParcelFoam/completeTimes)
MARKER = Path("uniform") / "writeComplete"

#: Suffix of a time directory the solver (or the study runner) set aside
SET_ASIDE_SUFFIX = ".incomplete"


def time_names(folder: Path) -> list[str]:
    """The time directories of a case or processor folder, in time order (foamlib's listing)."""
    return [t.name for t in FoamCase(folder) if math.isfinite(t.time)] if folder.is_dir() else []


def processor_folders(case: Path) -> list[Path]:
    """processor0, processor1, ... of a decomposed case, in rank order."""
    folders = [p for p in case.glob("processor*") if p.is_dir() and p.name[9:].isdigit()]
    return sorted(folders, key=lambda p: int(p.name[9:]))


def has_marker(time_dir: Path) -> bool:
    return (time_dir / MARKER).is_file()


def mark_complete(time_dir: Path, note: str = "written by the case writer") -> None:
    """Mark ``time_dir`` complete, as the solver does: a temporary file renamed into place."""
    marker = time_dir / MARKER
    marker.parent.mkdir(parents=True, exist_ok=True)
    partial = marker.with_name(marker.name + ".tmp")
    partial.write_text(f"// Every object of time {time_dir.name} was {note} before this file\n"
                       f"time {time_dir.name};\n")
    os.replace(partial, marker)


@dataclass(frozen=True)
class TimeSplit:
    """The times of one folder (or of every processor folder together)."""

    complete: tuple[str, ...]
    incomplete: tuple[str, ...]
    marked: bool  # whether the folder's times carry markers at all

    @property
    def names(self) -> list[str]:
        """Every time, complete or not, in time order."""
        return sorted(self.complete + self.incomplete, key=float)

    def announcement(self, where: Path) -> str | None:
        """One line naming the incomplete times, or None."""
        if not self.incomplete:
            return None
        names = ", ".join(self.incomplete)
        return (f"{where}: skipped incomplete time{'s' if len(self.incomplete) > 1 else ''} {names} "
                f"(no {MARKER.as_posix()}: cut off while writing)")


def split_times(folders: Sequence[Path]) -> TimeSplit:
    """Complete and incomplete times of one case folder, or of a decomposed run's processor
    folders (a time is complete when it is complete in each of them).

    In each folder the earliest time is the initial state and complete; when
    none of a folder's times carries a marker, all of them count as complete.
    """
    per_folder: list[tuple[list[str], set[str]]] = []
    marked = False
    for folder in folders:
        names = time_names(folder)
        marks = {name for name in names if has_marker(folder / name)}
        marked = marked or bool(marks)
        complete = set(names) if not marks else ({names[0]} if names else set()) | marks
        per_folder.append((names, complete))
    if not per_folder:
        return TimeSplit((), (), False)
    everywhere = set.intersection(*(c for _, c in per_folder))
    every_name = sorted({n for names, _ in per_folder for n in names}, key=float)
    complete = tuple(n for n in every_name if n in everywhere)
    incomplete = tuple(n for n in every_name if n not in everywhere)
    return TimeSplit(complete, incomplete, marked)
