"""Each run's correlation lengths of the solid-fraction fluctuations over its
steady window (dsmcparcel.correlation: the integral scale of the two-point
autocorrelation to its first zero, batch means with 95 % intervals), cached
beside the run's other results."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from dsmcparcel.correlation import correlation_length_series
from dsmcparcel.report import json_safe
from dsmcparcel.runs import RunSpec, read_record
from dsmcparcel.runstats import read_snapshots

#: Bumped when what is computed changes, so that caches are redone
VERSION = 1
N_BATCHES = 10


def run_correlation_lengths(spec: RunSpec, case: Path, t_start: float, cache: Path) -> dict[str, Any]:
    """{"correlation_length_y": {value, ci95, ...}, "correlation_length_z": {...}} over t >= t_start."""
    record = read_record(case) if case.exists() else None
    if cache.is_file():
        cached = json.loads(cache.read_text())
        if cached.get("version") == VERSION and (record is None or cached.get("segments") == record.get("segments")):
            return cached["statistics"]
    if record is None:
        return {}
    p = spec.params
    box = p.box
    snaps = read_snapshots(case, p.ny, p.nz, p.width, p.height, t_min=t_start, nx=box.nx, depth=box.depth)
    found = correlation_length_series([s.time for s in snaps], [s.alphap for s in snaps], p.width / p.ny,
                                      p.height / p.nz, N_BATCHES)
    summary = found.as_dict()
    stats: dict[str, Any] = {"correlation_length_y": summary["across"], "correlation_length_z": summary["along"],
                             "definition": summary["definition"], "n_snapshots": summary["n_snapshots"]}
    cache.parent.mkdir(parents=True, exist_ok=True)
    cache.write_text(json.dumps(json_safe({"version": VERSION, "segments": record.get("segments"),
                                           "statistics": stats}), indent=1) + "\n")
    return stats
