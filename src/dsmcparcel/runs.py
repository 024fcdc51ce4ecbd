"""One riser run of a study or campaign: written once, resumed from its latest
complete write, run serial or decomposed, and recorded with what made it.

A run lives in its own case folder.  Its ``run.json`` says what it is (the
riser parameters and the snapshot interval: its *spec*), how far it got and
what each invocation of the solver cost (a *segment*: start and end time,
ranks, wall time, the project's commit).  A folder whose ``run.json`` holds
another spec belongs to another run and is never touched.

Besides the time directories that a restart needs, every run samples the
cell fields the cluster analysis reads (alphap, Up, U, alphac) at a fixed
interval with OpenFOAM's ``vtkWrite`` function object into
``postProcessing/snapshots/`` (a ``.vtm``/``.vtu`` per sample, named by
the time index and holding its time): a few hundred samples of a
6,400-cell field cost megabytes, where writing the cloud as often would
cost gigabytes.

Resuming: the latest time directory is used only when it is complete
(every file written to its end divider, the cloud's files all present and of
one length, ``uniform/time`` there); an incomplete one, left by a run killed
while writing, is renamed ``<time>.incomplete`` (OpenFOAM then ignores it)
and said so in one line; nothing is deleted.  A run whose solver reached
its end time is finished and is skipped.
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import Any

from foamlib import FoamFile

from .openfoam import FoamError, foam_process, project_dir
from .riser import RiserParameters, write_riser_case
from .writes import MARKER, SET_ASIDE_SUFFIX, processor_folders, split_times

__all__ = [
    "RUN_RECORD",
    "RunError",
    "RunSpec",
    "RunState",
    "RunStopped",
    "committed_record",
    "committed_result_path",
    "core_time",
    "execute_run",
    "latest_complete_time",
    "project_commit",
    "read_record",
    "run_state",
]

RUN_RECORD = "run.json"
SNAPSHOT_DIR = Path("postProcessing") / "snapshots"
SNAPSHOT_FIELDS = ("alphap", "Up", "U", "alphac")
REQUIRED_FIELDS = ("U", "p", "phi", "alphap", "alphac", "Up")
_DIVIDER = b"// ************************************************************************* //"


class RunError(Exception):
    """A run that cannot be written, resumed or completed; the message names the folder."""


@dataclass(frozen=True)
class RunSpec:
    """What a run is: its name, riser parameters and snapshot interval [s]."""

    name: str
    params: RiserParameters
    snapshot_interval: float

    def __post_init__(self) -> None:
        if not self.snapshot_interval > 0:
            raise ValueError(f"run {self.name}: snapshot_interval must be positive, not {self.snapshot_interval}")
        if self.snapshot_interval > self.params.end_time:
            raise ValueError(f"run {self.name}: snapshot_interval is longer than end_time")

    def fingerprint(self) -> dict[str, Any]:
        """The spec as JSON data."""
        params = asdict(self.params)
        params["forces"] = list(params["forces"])
        return {"name": self.name, "params": params, "snapshot_interval": self.snapshot_interval}

    def identity(self) -> dict[str, Any]:
        """What makes two specs the same run: all but the end time (a run can be extended)."""
        return same_run(self.fingerprint())

    @staticmethod
    def from_fingerprint(data: dict[str, Any]) -> RunSpec:
        params = dict(data["params"])
        params["forces"] = tuple(params["forces"])
        return RunSpec(data["name"], RiserParameters(**params), float(data["snapshot_interval"]))


class RunStopped(RunError):
    """A run stopped from outside (its matrix was interrupted); it resumes at the next start."""


@dataclass(frozen=True)
class RunState:
    """Where a run stands: ``new`` (no case), ``partial`` (from ``restart_time``) or ``finished``."""

    status: str
    restart_time: str | None = None
    ranks: int | None = None


def same_run(fingerprint: dict[str, Any]) -> dict[str, Any]:
    """A recorded fingerprint without its end time.  A parameter missing from it was
    recorded before the parameter existed (as nx and depth): it had its default."""
    recorded = {**_PARAMETER_DEFAULTS, **fingerprint.get("params", {})}
    params = {k: v for k, v in recorded.items() if k != "end_time"}
    return {**fingerprint, "params": params}


_PARAMETER_DEFAULTS = {f.name: f.default for f in fields(RiserParameters)}


def project_commit() -> str:
    """The commit of the checkout whose binaries run (DSMCPARCEL_DIR), with ``-dirty`` when
    tracked files differ from it; "unknown" without the environment or outside git."""
    try:
        root = str(project_dir())
        head = subprocess.run(["git", "-C", root, "rev-parse", "HEAD"], capture_output=True,
                              text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", root, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, check=True).stdout.strip()
        return head + ("-dirty" if dirty else "")
    except (FoamError, OSError, subprocess.CalledProcessError):
        return "unknown"


def read_record(case: Path) -> dict[str, Any] | None:
    path = case / RUN_RECORD
    if not path.is_file():
        return None
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as error:
        raise RunError(f"{path}: not a run record ({error})") from error


def core_time(record: dict[str, Any]) -> float:
    """A run's core seconds: each segment's wall time times its ranks (its ``wall_time`` is the sum
    of the segments' wall times)."""
    return sum((s["wall_time"] or 0.0) * s["ranks"] for s in record.get("segments", []))


def committed_result_path(results: Path, name: str) -> Path:
    """Where a study's results folder keeps a run's analysed statistics (committed, with the run record)."""
    return results / "runs" / f"{name}.json"


def committed_record(result: Path, spec: RunSpec) -> dict[str, Any] | None:
    """The run record inside a committed result, when it is this spec's run finished to at least
    its end time; None otherwise.  It stands for a run whose case folder is not on this machine
    (finished elsewhere): the folder's fields are never committed."""
    if not result.is_file():
        return None
    try:
        record = json.loads(result.read_text()).get("record", {})
    except json.JSONDecodeError as error:
        raise RunError(f"{result}: not a committed run result ({error})") from error
    fingerprint = record.get("spec", {})
    if (record.get("status") != "finished" or same_run(fingerprint) != spec.identity()
            or fingerprint.get("params", {}).get("end_time", 0.0) < spec.params.end_time):
        return None
    return record


def _write_record(case: Path, record: dict[str, Any]) -> None:
    """Atomically: a kill leaves the old record or the new one, never half of one."""
    tmp = case / (RUN_RECORD + ".tmp")
    tmp.write_text(json.dumps(record, indent=2) + "\n")
    os.replace(tmp, case / RUN_RECORD)


# ----- complete and incomplete time directories ------------------------------------


_COUNT = re.compile(rb"\n(\d+)\s*\n?\(")


def _list_length(path: Path) -> int | None:
    """The length of the list in an OpenFOAM list file (ASCII or binary), from its first bytes."""
    with path.open("rb") as f:
        head = f.read(4096)
    end = head.find(b"}")
    match = _COUNT.search(head, end if end >= 0 else 0)
    return int(match.group(1)) if match else None


def _ends_with_divider(path: Path) -> bool:
    size = path.stat().st_size
    with path.open("rb") as f:
        f.seek(max(0, size - 200))
        return _DIVIDER in f.read()


def incomplete_reason(time_dir: Path, reference: set[str] | None = None) -> str | None:
    """Why ``time_dir`` is not a complete write, or None when it is.

    ``reference`` is the set of relative file paths an earlier complete
    write of the same run held (the time directories of one run hold the
    same files).
    """
    if not (time_dir / "uniform" / "time").is_file():
        return "no uniform/time"
    files = {str(p.relative_to(time_dir)) for p in time_dir.rglob("*") if p.is_file()}
    if reference is not None:
        missing = sorted(reference - files)
        if missing:
            return f"{len(missing)} files missing ({', '.join(missing[:3])}{', ...' if len(missing) > 3 else ''})"
    for name in sorted(files - {MARKER.as_posix()}):  # the marker is one line, not a dictionary
        if not _ends_with_divider(time_dir / name):
            return f"{name} ends before its end divider"
    cloud = [name for name in files if name.startswith("lagrangian/")]
    lengths = {name: _list_length(time_dir / name) for name in cloud if not name.endswith("cloudProperties")}
    known = {n for n in lengths.values() if n is not None}
    if len(known) > 1:
        return f"cloud files of different lengths ({sorted(known)})"
    return None


def latest_complete_time(folder: Path, announce: Callable[[str], None] = print) -> str | None:
    """The latest complete time of a case (or processor) folder after its first.

    Incomplete later times are renamed ``<time>.incomplete`` and announced in
    one line each; the initial time is never judged (it is the template's).
    A time is complete when it carries the solver's write marker
    (dsmcparcel.writes; not needed in a folder whose times carry none, an
    older solver's) and its files are whole: every file to its end divider,
    the cloud's files all there and of one length, uniform/time.
    """
    split = split_times([folder])
    times = split.names
    if len(times) < 2:
        return None
    # Until a complete write is seen, a write must hold at least what the
    # solver always writes: the initial cloud's files and the gas fields
    initial = folder / times[0]
    reference: set[str] | None = {str(p.relative_to(initial)) for p in (initial / "lagrangian").rglob("*")
                                  if p.is_file()} | set(REQUIRED_FIELDS) | {"uniform/time"}
    complete: list[str] = []
    for name in times[1:]:
        cut = split.marked and name not in split.complete
        reason = f"no {MARKER.as_posix()}" if cut else incomplete_reason(folder / name, reference)
        if reason is None:
            complete.append(name)
            reference = {str(p.relative_to(folder / name)) for p in (folder / name).rglob("*") if p.is_file()}
            continue
        if name != times[-1] and complete:
            # an earlier hole is left alone: only the latest writes can be cut short by a kill
            continue
        _set_aside(folder / name, reason, announce)
    return complete[-1] if complete else None


def _set_aside(time_dir: Path, reason: str, announce: Callable[[str], None]) -> None:
    """Rename an incomplete time ``<time>.incomplete`` (never deleted), as the solver does."""
    target = time_dir.with_name(time_dir.name + SET_ASIDE_SUFFIX)
    suffix = 1
    while target.exists():
        suffix += 1
        target = time_dir.with_name(f"{time_dir.name}{SET_ASIDE_SUFFIX}-{suffix}")
    time_dir.rename(target)
    announce(f"{time_dir}: incomplete write ({reason}); set aside as {target.name}")


# ----- state, writing, running --------------------------------------------------------


def run_state(case: Path, spec: RunSpec, announce: Callable[[str], None] = print, *,
              find_restart: bool = True) -> RunState:
    """Where the run in ``case`` stands; a RunError when the folder holds another run.

    With ``find_restart`` false a partial run's restart time is not looked
    for (nothing is read beyond run.json and nothing set aside).
    """
    record = read_record(case)
    if record is None:
        if case.exists() and any(case.iterdir()):
            raise RunError(f"{case}: holds files but no {RUN_RECORD}; not a run of this study: move it away")
        return RunState("new")
    if same_run(record.get("spec", {})) != spec.identity():
        raise RunError(f"{case}: {RUN_RECORD} records another run (spec differs); it belongs to a different matrix")
    reached = record.get("spec", {}).get("params", {}).get("end_time", math.nan)
    if record.get("status") == "finished" and reached >= spec.params.end_time:
        return RunState("finished", ranks=record.get("ranks"))
    ranks = int(record.get("ranks", 1))
    if not find_restart:
        return RunState("partial", ranks=ranks)
    if ranks > 1:
        latest = [latest_complete_time(p, announce) for p in processor_folders(case)]
        restart = None if not latest or None in latest else min(latest, key=float)  # type: ignore[arg-type]
    else:
        restart = latest_complete_time(case, announce)
    return RunState("partial", restart_time=restart, ranks=ranks)


def _write_case(case: Path, spec: RunSpec, ranks: int) -> None:
    """The case, written beside its folder and renamed into place, so a kill leaves none or all of it."""
    tmp = case.with_name(case.name + ".writing")
    if tmp.exists():
        shutil.rmtree(tmp)  # a case write cut short: only the runner writes here
    write_riser_case(tmp, spec.params)
    with FoamFile(tmp / "system" / "controlDict") as control:
        control["functions"] = {
            "snapshots": {
                "type": "vtkWrite",
                "libs": ['"libutilityFunctionObjects.so"'],
                "writeControl": "runTime",
                "writeInterval": spec.snapshot_interval,
                "fields": list(SNAPSHOT_FIELDS),
                "boundary": False,
                "format": "binary",
                "directory": f'"{SNAPSHOT_DIR}"',
            }
        }
    if ranks > 1:
        _set_decomposition(tmp, ranks)
    _write_record(tmp, {"spec": spec.fingerprint(), "status": "new", "ranks": ranks, "segments": []})
    if case.exists():
        case.rmdir()  # empty (run_state refuses a folder with files)
    tmp.rename(case)


def _set_decomposition(case: Path, ranks: int) -> None:
    """Split across y into ``ranks`` (the driving gradient is a volume force: any split works)."""
    with FoamFile(case / "system" / "decomposeParDict") as decompose:
        decompose["numberOfSubdomains"] = ranks
        decompose["coeffs"] = {"n": [1, ranks, 1]}


def _change_ranks(case: Path, state: RunState, ranks: int, announce: Callable[[str], None]) -> None:
    """Continue a partial run on another number of ranks from its latest complete write.

    From a decomposed run the restart time is reconstructed into the case
    (reconstructPar copies processor 0's ``uniform/`` last, so the time is
    complete only when all of it is there) and the processor folders are
    removed once the record says the run is serial; to a decomposed run
    the restart time is decomposed.  The DSMC random streams were stored for
    the old number of ranks, so the collision model starts new ones (its log
    says so): the run continues statistically, not to the bit.
    """
    if state.restart_time is None:
        raise RunError(f"{case}: began on {state.ranks} ranks and has no complete write to continue from "
                       f"on {ranks}; resume it with {state.ranks}")
    restart = state.restart_time
    if state.ranks > 1:
        _check(case, ["reconstructPar", "-time", restart])
        if latest_complete_time(case, announce) != restart:
            raise RunError(f"{case}: reconstructPar did not give a complete time {restart}; see {case / 'log.reconstructPar'}")
    if ranks > 1:
        _set_decomposition(case, ranks)
        _check(case, ["decomposePar", "-force", "-time", restart])
    record = read_record(case) or {}
    record["ranks"] = ranks
    _write_record(case, record)
    if ranks == 1:
        for folder in processor_folders(case):
            shutil.rmtree(folder)
    announce(f"{case.name}: began on {state.ranks} rank(s), continues from t = {restart} on {ranks}")


def _check(case: Path, args: list[str]) -> None:
    log = case / f"log.{args[0]}"
    process = foam_process(case, args, log)
    if process.wait() != 0:
        raise RunError(f"{case}: {args[0]} failed (exit {process.returncode}); see {log}")


def _last_riser_time(case: Path) -> float:
    """The latest time any riser.dat piece of the run reached (for progress)."""
    latest = math.nan
    for path in (case / "postProcessing" / "dsmcParcelFoam").glob("*/riser.dat"):
        try:
            with path.open("rb") as f:
                f.seek(max(0, path.stat().st_size - 400))
                lines = f.read().splitlines()
            for line in reversed(lines):
                if line and not line.startswith(b"#"):
                    value = float(line.split()[0])
                    latest = value if not math.isfinite(latest) else max(latest, value)
                    break
        except (OSError, ValueError, IndexError):
            continue
    return latest


def _close_killed_segment(case: Path, segments: list[dict[str, Any]]) -> None:
    """A segment still marked running belongs to a runner that was killed: its wall time
    is the time from its start to its log's last write, and its end the latest riser.dat time."""
    for segment in segments:
        if segment.get("status") != "running":
            continue
        log = case / segment.get("log", "")
        last = log.stat().st_mtime if log.is_file() else segment["started_at"]
        segment.update(status="killed", wall_time=max(last - segment["started_at"], 0.0),
                       end_time=_last_riser_time(case), exit_code=None)


@dataclass
class Progress:
    """What the runner reports while a run's solver is going."""

    name: str
    simulated: float
    end_time: float
    wall: float  # of this segment
    start_time: float = 0.0  # of this segment

    @property
    def fraction(self) -> float:
        return self.simulated / self.end_time if self.end_time > 0 else math.nan

    @property
    def left(self) -> float:
        """Wall time to the end at this segment's pace so far."""
        done = self.simulated - self.start_time
        return self.wall * (self.end_time - self.simulated) / done if done > 0 else math.nan


def execute_run(
    case: Path,
    spec: RunSpec,
    ranks: int = 1,
    *,
    on_progress: Callable[[Progress], None] | None = None,
    progress_interval: float = 30.0,
    announce: Callable[[str], None] = print,
    stop_at: float | None = None,
    stop: threading.Event | None = None,
) -> dict[str, Any]:
    """Bring the run in ``case`` to its end time (or to ``stop_at``, for tests); returns its record.

    A new run is written and, on more than one rank, decomposed; a partial
    one continues from its latest complete write, on other ranks than it
    began with if asked (``_change_ranks``); a finished one is returned as
    it is.  When ``stop`` is set (another thread was
    interrupted) the solver is terminated as a kill would end it, and
    RunStopped is raised: the next start resumes the run.
    """
    case = Path(case)
    state = run_state(case, spec, announce)
    if state.status == "finished":
        return read_record(case) or {}
    record = read_record(case) or {}
    if state.status == "partial" and state.restart_time is None and record.get("status") == "finished":
        raise RunError(f"{case}: finished at an earlier end time but has no complete write to extend from")
    if state.status == "new":
        _write_case(case, spec, ranks)
        if ranks > 1:
            _check(case, ["decomposePar", "-force"])
    elif state.ranks != ranks:
        _change_ranks(case, state, ranks, announce)
    record = read_record(case) or {}
    record["spec"] = spec.fingerprint()  # an extended run records its new end time
    with FoamFile(case / "system" / "controlDict") as control:
        # the restart time by name: in parallel latestTime would be processor0's
        control["startFrom"] = "startTime"
        control["startTime"] = float(state.restart_time) if state.restart_time else 0.0
        control["endTime"] = spec.params.end_time if stop_at is None else stop_at
    start_time = float(state.restart_time) if state.restart_time else 0.0
    segments = record.setdefault("segments", [])
    _close_killed_segment(case, segments)
    log = case / f"log.dsmcParcelFoam.{len(segments)}"
    segment: dict[str, Any] = {
        "start_time": start_time, "end_time": None, "ranks": ranks, "wall_time": None,
        "exit_code": None, "status": "running", "started_at": time.time(), "commit": project_commit(),
        "host": socket.gethostname(), "command": " ".join(sys.argv), "log": log.name,
    }
    segments.append(segment)
    record["ranks"] = ranks
    record["status"] = "running"  # not finished until this segment says so, also when extending
    _write_record(case, record)  # a kill from here on leaves a segment that the next start closes
    started = time.perf_counter()
    process = foam_process(case, ["dsmcParcelFoam"], log, ranks)
    watching = threading.Event()

    def watch() -> None:
        while not watching.wait(progress_interval):
            if on_progress is not None:
                reached = _last_riser_time(case)
                on_progress(Progress(spec.name, reached if math.isfinite(reached) else start_time,
                                     spec.params.end_time, time.perf_counter() - started, start_time))

    watcher = threading.Thread(target=watch, daemon=True)
    watcher.start()
    try:
        while True:
            try:
                code = process.wait(timeout=1.0)
                break
            except subprocess.TimeoutExpired:
                if stop is not None and stop.is_set():
                    raise RunStopped(f"{case}: stopped (the segment is closed as killed at the next start)")
    except BaseException:
        process.terminate()
        process.wait()
        raise
    finally:
        watching.set()
        watcher.join()
    reached = _last_riser_time(case)
    segment.update(end_time=reached, wall_time=time.perf_counter() - started, exit_code=code,
                   status="ended", finished_at=time.strftime("%Y-%m-%dT%H:%M:%S%z"))
    # OpenFOAM ends its time loop within half a step of endTime, and exits 0 only then
    target = spec.params.end_time if stop_at is None else stop_at
    done = code == 0 and math.isfinite(reached) and reached >= target - spec.params.max_delta_t
    record["status"] = "finished" if done and stop_at is None else "partial"
    record["wall_time"] = sum(s["wall_time"] or 0.0 for s in segments)
    _write_record(case, record)
    if code != 0:
        raise RunError(f"{case}: dsmcParcelFoam failed (exit {code}); see {log}")
    return record
