"""Resumable riser runs and run matrices (dsmcparcel.runs, dsmcparcel.sweep) on the
real solver, on tiny cases (8 x 8 cells, 640 parcels: about a second a run).

Checked against:
- a run made in one go: a run killed with SIGKILL (runner and solver) and
  resumed, a run set aside from an incomplete write and resumed, a run
  extended to a later end time, give its riser series (every step once) to
  the round-off of the restart (1e-8, the tolerance of test_riser.py's
  restart test: writePrecision 12) and its cell-field snapshots;
- the serial run: a decomposed run on 2 ranks (collisions off, so the two
  are the same computation up to the reductions and the linear solvers'
  tolerances);
- what the records must say: run.json's status, segments, wall time, commit;
  what a finished run and a refused matrix must leave untouched.
"""

from __future__ import annotations

import dataclasses
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from conftest import report
from conftest import ROOT
from dsmcparcel.riser import PRESETS, RiserParameters
from dsmcparcel.runs import (RUN_RECORD, RunError, RunSpec, core_time, execute_run, latest_complete_time,
                             read_record, run_state)
from dsmcparcel.runstats import read_riser_series, read_snapshots
from dsmcparcel.writes import MARKER, processor_folders
from dsmcparcel.sweep import MATRIX_RECORD, SweepError, run_matrix

SNAPSHOT_INTERVAL = 0.005
# The restart reproduces the run to its written precision (12 digits): test_riser.py's restart tolerance
RESTART_RTOL = 1e-8
# vtkWrite stores the cell fields as float32: 6e-8 relative per value
SNAPSHOT_RTOL = 1e-6
DETERMINISTIC = dict(collision_model="none", torque_model="none",
                     forces=("MorsiAlexanderDrag", "totalPressureGradient", "weight"))


def tiny(**overrides) -> RiserParameters:
    settings = dict(ny=8, nz=8, parcels=640, width=0.02, height=0.025, end_time=0.1, write_interval=0.025)
    settings.update(overrides)
    return dataclasses.replace(PRESETS["tutorial"], **settings)


def tiny_spec(name: str = "tiny", snapshot_interval: float = SNAPSHOT_INTERVAL, **overrides) -> RunSpec:
    return RunSpec(name, tiny(**overrides), snapshot_interval)


def head_commit() -> str:
    return subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True, text=True,
                          check=True).stdout.strip()


def files_state(case: Path) -> dict[str, tuple[int, int]]:
    """Every file of a case with its size and modification time (ns)."""
    return {str(p.relative_to(case)): (p.stat().st_size, p.stat().st_mtime_ns)
            for p in sorted(case.rglob("*")) if p.is_file()}


def times_of(case: Path) -> list[str]:
    out = []
    for p in case.iterdir():
        try:
            float(p.name)
        except ValueError:
            continue
        out.append(p.name)
    return sorted(out, key=float)


def assert_same_series(a: dict[str, np.ndarray], b: dict[str, np.ndarray]) -> float:
    """Every step once in both, at the same times; dpdz and slip to the restart's round-off."""
    assert len(a["time"]) == len(b["time"])
    assert np.all(np.diff(b["time"]) > 0), "a step appears twice or out of order"
    # riser.dat prints 12 digits: a restart's round-off can flip the last one (1e-11 relative at 0.09)
    np.testing.assert_allclose(b["time"], a["time"], rtol=1e-11)
    worst = 0.0
    for name in ("dpdz", "slip", "particleMeanU"):
        np.testing.assert_allclose(b[name], a[name], rtol=RESTART_RTOL, atol=1e-14, err_msg=name)
        worst = max(worst, float(np.max(np.abs(b[name] / a[name] - 1))))
    assert np.all(b["parcels"] == a["parcels"])
    return worst


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    """A tiny run brought to its end in one go: (case, spec, record, announced lines, wall time)."""
    spec = tiny_spec()
    case = tmp_path_factory.mktemp("finished") / "run"
    lines: list[str] = []
    start = time.perf_counter()
    record = execute_run(case, spec, announce=lines.append)
    return case, spec, record, lines, time.perf_counter() - start


# ----- a new run ------------------------------------------------------------------------


def test_new_run_is_written_run_and_recorded(finished):
    case, spec, record, lines, wall = finished
    assert record == read_record(case)
    assert record["status"] == "finished" and record["ranks"] == 1
    assert record["spec"] == spec.fingerprint()
    assert RunSpec.from_fingerprint(record["spec"]) == spec
    (segment,) = record["segments"]
    assert segment["status"] == "ended" and segment["exit_code"] == 0
    assert segment["wall_time"] > 0 and record["wall_time"] == pytest.approx(segment["wall_time"])
    assert segment["start_time"] == 0.0 and segment["end_time"] == pytest.approx(spec.params.end_time)
    assert segment["commit"].startswith(head_commit())  # "-dirty" when the checkout has edits
    assert segment["ranks"] == 1 and (case / segment["log"]).is_file()
    assert "End" in (case / segment["log"]).read_text()
    assert lines == []  # nothing set aside
    assert times_of(case) == ["0", "0.025", "0.05", "0.075", "0.1"]
    assert not (case.parent / "run.writing").exists()

    # the snapshot index lists every sample, each file present, one per interval
    (series,) = (case / "postProcessing" / "snapshots").glob("*.series")
    entries = json.loads(series.read_text())["files"]
    times = np.array([float(e["time"]) for e in entries])
    assert all((series.parent / e["name"]).is_file() for e in entries)
    assert np.all(np.diff(times) > 0)
    # vtkWrite samples at the first step past each interval; steps are at most 2 ms
    assert np.diff(times).max() < SNAPSHOT_INTERVAL + spec.params.max_delta_t
    assert len(entries) >= round(spec.params.end_time / SNAPSHOT_INTERVAL) - 1
    assert times[-1] == pytest.approx(spec.params.end_time)

    snaps = read_snapshots(case, spec.params.ny, spec.params.nz, spec.params.width, spec.params.height)
    assert [s.time for s in snaps] == pytest.approx(list(times))
    for snap in snaps:
        assert snap.alphap.shape == snap.alphac.shape == (spec.params.nz, spec.params.ny)
        assert snap.Up.shape == snap.U.shape == (spec.params.nz, spec.params.ny, 3)
        # every parcel is in the box: the mean cell fraction is the solid fraction (float32 fields)
        assert snap.alphap.mean() == pytest.approx(spec.params.solid_fraction, rel=1e-5)
        np.testing.assert_allclose(snap.alphap + snap.alphac, 1.0, atol=1e-6)
    later = read_snapshots(case, spec.params.ny, spec.params.nz, spec.params.width, spec.params.height, t_min=0.05)
    assert [s.time for s in later] == pytest.approx([t for t in times if t >= 0.05])

    riser = read_riser_series(case)
    assert riser["time"][-1] == pytest.approx(spec.params.end_time)
    assert np.all(np.diff(riser["time"]) > 0)
    assert np.all(riser["parcels"] == spec.params.parcels)
    report("new tiny run", 0.0, wall, steps=len(riser["time"]), snapshots=len(snaps),
           solver_wall=segment["wall_time"])


def test_finished_run_is_not_rerun(finished):
    case, spec, record, _, _ = finished
    before = files_state(case)
    lines: list[str] = []
    again = execute_run(case, spec, announce=lines.append)
    assert again == record
    assert len(again["segments"]) == 1
    assert files_state(case) == before  # no log written, no record rewritten, no time added
    assert lines == []
    assert run_state(case, spec).status == "finished"
    # a shorter end time is finished too
    shorter = dataclasses.replace(spec, params=dataclasses.replace(spec.params, end_time=0.05))
    assert execute_run(case, shorter) == record and files_state(case) == before


# ----- killed and resumed ----------------------------------------------------------------

KILLED_END = 0.4  # 16 restart writes: the kill comes early in the run

_RUNNER = """
import json, sys
from pathlib import Path
from dsmcparcel.runs import RunSpec, execute_run
execute_run(Path(sys.argv[1]), RunSpec.from_fingerprint(json.loads(sys.argv[2])))
"""


def kill_after_first_restart_write(case: Path, spec: RunSpec, timeout: float = 120.0) -> None:
    """Run ``execute_run`` in a python subprocess and SIGKILL it and its solver (one process
    group) once the first restart write is complete: the second write has begun."""
    process = subprocess.Popen([sys.executable, "-c", _RUNNER, str(case), json.dumps(spec.fingerprint())],
                               start_new_session=True, env=os.environ.copy())
    second = case / "0.05" / "uniform" / "time"
    deadline = time.monotonic() + timeout
    try:
        while not second.is_file():
            assert process.poll() is None, f"the runner ended ({process.returncode}) before its second write"
            assert time.monotonic() < deadline, "no restart write in time"
            time.sleep(0.002)
    finally:
        try:
            os.killpg(process.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        process.wait()


@pytest.fixture(scope="module")
def interrupted(tmp_path_factory):
    """Run A in one go; run B killed (runner and solver) after its first restart write and
    resumed: (A, B, spec, B's record after the kill, announced lines of the resume, wall)."""
    base = tmp_path_factory.mktemp("interrupted")
    spec = tiny_spec("killed", end_time=KILLED_END)
    start = time.perf_counter()
    execute_run(base / "A", spec)
    kill_after_first_restart_write(base / "B", spec)
    after_kill = read_record(base / "B")
    (index,) = (base / "B" / "postProcessing" / "snapshots").glob("*.series")
    try:
        after_kill["snapshot_index_entries"] = len(json.loads(index.read_text())["files"])
    except json.JSONDecodeError:
        after_kill["snapshot_index_entries"] = f"unreadable ({index.stat().st_size} bytes)"
    lines: list[str] = []
    execute_run(base / "B", spec, announce=lines.append)
    return base / "A", base / "B", spec, after_kill, lines, time.perf_counter() - start


def test_killed_run_resumes_and_records_both_segments(interrupted):
    a, b, spec, after_kill, lines, _ = interrupted
    # the kill left the segment open, and the run marked running (not finished)
    assert after_kill["status"] == "running"
    (open_segment,) = after_kill["segments"]
    assert open_segment["status"] == "running" and open_segment["wall_time"] is None
    record = read_record(b)
    assert record["status"] == "finished"
    killed, resumed = record["segments"]
    assert killed["status"] == "killed" and killed["exit_code"] is None
    assert killed["wall_time"] > 0
    assert killed["end_time"] >= 0.025
    assert resumed["status"] == "ended" and resumed["exit_code"] == 0
    assert resumed["start_time"] >= 0.025  # from a restart write, not from the start
    assert resumed["end_time"] == pytest.approx(KILLED_END)
    assert record["wall_time"] == pytest.approx(killed["wall_time"] + resumed["wall_time"])
    assert killed["log"] != resumed["log"] and (b / killed["log"]).is_file() and (b / resumed["log"]).is_file()
    # a write cut short by the kill is set aside, one line each, nothing deleted
    for line in lines:
        assert ".incomplete" in line
    set_aside = sorted(p.name for p in b.iterdir() if ".incomplete" in p.name)
    assert len(set_aside) == len(lines) <= 1
    assert all(any(p.iterdir()) for p in b.iterdir() if ".incomplete" in p.name)


def test_killed_and_resumed_run_equals_the_run_in_one_go(interrupted):
    a, b, spec, _, _, wall = interrupted
    worst = assert_same_series(read_riser_series(a), read_riser_series(b))
    p = spec.params
    last_a = read_snapshots(a, p.ny, p.nz, p.width, p.height)[-1]
    last_b = read_snapshots(b, p.ny, p.nz, p.width, p.height)[-1]
    assert last_b.time == pytest.approx(last_a.time, rel=1e-12)
    np.testing.assert_allclose(last_b.alphap, last_a.alphap, rtol=SNAPSHOT_RTOL, atol=1e-12)
    np.testing.assert_allclose(last_b.Up, last_a.Up, rtol=SNAPSHOT_RTOL, atol=1e-9)
    report("killed and resumed run vs run in one go", worst, wall,
           resumed_from=read_record(b)["segments"][1]["start_time"])


# ----- incomplete latest time -------------------------------------------------------------


def _truncate(path: Path) -> None:
    data = path.read_bytes()
    path.write_bytes(data[:-120])  # the end divider and the list's last bytes


def _miscount(path: Path) -> None:
    data = path.read_bytes()
    assert b"\n640\n(" in data
    path.write_bytes(data.replace(b"\n640\n(", b"\n639\n(", 1))


def partial_copy(source: Path, case: Path) -> Path:
    """A copy of a finished run recorded as partial, as if it had been stopped after its last write."""
    shutil.copytree(source, case)
    record = read_record(case)
    record["status"] = "partial"
    (case / RUN_RECORD).write_text(json.dumps(record))
    return case


BREAKS = {
    "truncated lagrangian file": (lambda t: _truncate(t / "lagrangian" / "cloud" / "d"), "ends before its end divider"),
    "missing lagrangian file": (lambda t: (t / "lagrangian" / "cloud" / "U").unlink(), "missing"),
    "missing gas field": (lambda t: (t / "p").unlink(), "missing"),
    "cloud files of different lengths": (lambda t: _miscount(t / "lagrangian" / "cloud" / "age"), "different lengths"),
}


@pytest.mark.parametrize("how", list(BREAKS))
def test_incomplete_latest_time_is_set_aside(finished, tmp_path, how):
    source, spec, _, _, _ = finished
    case = partial_copy(source, tmp_path / "run")
    breaker, reason = BREAKS[how]
    breaker(case / "0.1")
    kept = files_state(case / "0.1")

    lines: list[str] = []
    state = run_state(case, spec, announce=lines.append)
    assert state.status == "partial" and state.restart_time == "0.075" and state.ranks == 1
    assert not (case / "0.1").exists()
    assert files_state(case / "0.1.incomplete") == kept  # renamed, nothing deleted
    assert len(lines) == 1
    assert "0.1" in lines[0] and "0.1.incomplete" in lines[0] and reason in lines[0]
    # judged once: the next look finds the same restart and says nothing
    assert latest_complete_time(case, announce=lines.append) == "0.075" and len(lines) == 1
    assert times_of(case) == ["0", "0.025", "0.05", "0.075"]


def test_run_resumed_from_a_set_aside_write_equals_the_run_in_one_go(finished, tmp_path):
    source, spec, _, _, _ = finished
    case = partial_copy(source, tmp_path / "run")
    _truncate(case / "0.1" / "lagrangian" / "cloud" / "positions")
    lines: list[str] = []
    start = time.perf_counter()
    resumed = execute_run(case, spec, announce=lines.append)
    assert len(lines) == 1 and resumed["status"] == "finished"
    assert len(resumed["segments"]) == 2 and resumed["segments"][1]["start_time"] == pytest.approx(0.075)
    worst = assert_same_series(read_riser_series(source), read_riser_series(case))
    report("run resumed from a set-aside write vs in one go", worst, time.perf_counter() - start)


# ----- refusals and extension ---------------------------------------------------------------


def test_folder_of_another_run_is_refused(finished):
    case, spec, _, _, _ = finished
    before = files_state(case)
    other = tiny_spec(seed=2)
    with pytest.raises(RunError, match="another run"):
        execute_run(case, other)
    renamed = dataclasses.replace(spec, name="other-name")
    with pytest.raises(RunError, match=re.escape(str(case))):
        run_state(case, renamed)
    assert files_state(case) == before


def test_folder_without_record_is_refused(tmp_path):
    case = tmp_path / "stranger"
    case.mkdir()
    (case / "notes.txt").write_text("someone's files\n")
    with pytest.raises(RunError, match="no run.json"):
        execute_run(case, tiny_spec())
    assert [p.name for p in case.iterdir()] == ["notes.txt"]
    assert not (tmp_path / "stranger.writing").exists()


@pytest.fixture(scope="module")
def extended(tmp_path_factory):
    """A run finished at 0.05 s (into an existing empty folder), then asked for 0.1 s."""
    case = tmp_path_factory.mktemp("extended") / "run"
    case.mkdir()
    short, long = tiny_spec(end_time=0.05), tiny_spec(end_time=0.1)
    first = execute_run(case, short)
    state = run_state(case, long)
    second = execute_run(case, long)
    return case, first, state, second


def test_finished_run_is_extended_to_a_later_end_time(extended, finished):
    case, first, state, second = extended
    assert first["status"] == "finished" and len(first["segments"]) == 1
    assert state.status == "partial" and state.restart_time == "0.05"
    assert second["status"] == "finished" and second["spec"]["params"]["end_time"] == 0.1
    assert len(second["segments"]) == 2
    assert second["segments"][0] == first["segments"][0]
    assert second["segments"][1]["start_time"] == pytest.approx(0.05)
    assert second["segments"][1]["end_time"] == pytest.approx(0.1)
    series = read_riser_series(case)
    assert series["time"][-1] == pytest.approx(0.1)
    # the write at 0.05 s is a write of the 0.1 s run too: the extension is the run in one go
    assert_same_series(read_riser_series(finished[0]), series)


@pytest.mark.parametrize("which", ["killed", "extended"])
def test_snapshots_of_every_segment_are_listed(which, request):
    """read_snapshots reads the .series index: after a restart it must still list the samples
    written before the restart (their .vtm files are still there), like the run in one go.
    (The killed run fails when the kill lands while vtkWrite rewrites its index: about half the
    kills; see test_snapshot_index_emptied_by_a_kill_loses_no_sample for the same, made certain.)"""
    if which == "killed":
        reference, case, spec, after_kill = request.getfixturevalue("interrupted")[:4]
        left = f"; the kill left an index of {after_kill['snapshot_index_entries']} entries"
    else:
        reference, spec = request.getfixturevalue("finished")[:2]
        case = request.getfixturevalue("extended")[0]
        left = ""
    p = spec.params
    expected = [s.time for s in read_snapshots(reference, p.ny, p.nz, p.width, p.height)]
    got = [s.time for s in read_snapshots(case, p.ny, p.nz, p.width, p.height)]
    on_disk = len(list((case / "postProcessing" / "snapshots").glob("*.vtm")))
    assert on_disk >= len(expected)
    assert got == pytest.approx(expected, rel=1e-10), (
        f"{len(got)} snapshots listed of {len(expected)} ({on_disk} .vtm files on disk); "
        f"first listed {got[:1]}, expected from {expected[:1]}{left}")


def test_snapshot_index_emptied_by_a_kill_loses_no_sample(finished, tmp_path):
    """vtkWrite rewrites its whole .series index at every sample; a SIGKILL during the rewrite
    leaves it empty (3 of 6 kills at the second restart write did, with the kill pattern above).
    The resumed run must still list the samples before the restart: their .vtm files are there."""
    source, spec = finished[:2]
    p = spec.params
    case = tmp_path / "run"
    execute_run(case, spec, stop_at=0.05)
    (series,) = (case / "postProcessing" / "snapshots").glob("*.series")
    before_restart = [e for e in json.loads(series.read_text())["files"] if float(e["time"]) <= 0.05]
    series.write_text("")
    execute_run(case, spec)
    expected = [s.time for s in read_snapshots(source, p.ny, p.nz, p.width, p.height)]
    got = [s.time for s in read_snapshots(case, p.ny, p.nz, p.width, p.height)]
    assert all((series.parent / e["name"]).is_file() for e in before_restart)
    assert got == pytest.approx(expected, rel=1e-10), (
        f"{len(got)} snapshots listed of {len(expected)}: the {len(before_restart)} before the restart "
        "at 0.05 s are gone from the index")


# ----- decomposed runs ---------------------------------------------------------------------


@pytest.fixture(scope="module")
def serial_and_parallel(tmp_path_factory):
    """The tiny run without collisions (no random numbers after the start), on 1 and on 2 ranks.
    Parcels at 0.2 m/s rms sideways cross the 1 cm halves (and the cyclic pair) in 0.1 s."""
    base = tmp_path_factory.mktemp("parallel")
    spec = tiny_spec("par", fluctuation_velocity=0.2, **DETERMINISTIC)
    start = time.perf_counter()
    serial = execute_run(base / "serial", spec)
    parallel = execute_run(base / "two", spec, ranks=2)
    return base / "serial", base / "two", spec, serial, parallel, time.perf_counter() - start


def test_decomposed_run_matches_the_serial_run(serial_and_parallel):
    serial_case, case, spec, serial, record, wall = serial_and_parallel
    assert record["status"] == "finished" and record["ranks"] == 2
    assert record["segments"][0]["ranks"] == 2 and record["segments"][0]["exit_code"] == 0
    assert (case / "log.decomposePar").is_file()
    for processor in ("processor0", "processor1"):
        assert times_of(case / processor) == ["0", "0.025", "0.05", "0.075", "0.1"]
    assert times_of(case) == ["0"]  # nothing reconstructed: the run lives in the processors
    a, b = read_riser_series(serial_case), read_riser_series(case)
    assert len(a["time"]) == len(b["time"])
    np.testing.assert_allclose(b["time"], a["time"], rtol=1e-12)
    assert np.all(b["parcels"] == spec.params.parcels)  # none lost at the processor faces
    relative = np.abs(b["dpdz"] / a["dpdz"] - 1)
    report("2 ranks vs serial driving gradient (tiny riser, no collisions)", float(relative.max()), wall,
           first_5_steps=float(relative[:5].max()), first_20_steps=float(relative[:20].max()),
           steps=len(relative))
    # The first steps differ by the linear solvers' tolerances only (pFinal 1e-7 absolute)
    assert relative[:5].max() < 1e-7
    # Over the run the parcels' face crossings amplify that difference (test_riser.py's
    # serial-vs-2-ranks tolerance for the same physics is 1e-3)
    assert relative.max() < 1e-3
    # the run's snapshots on 2 ranks hold the whole grid
    p = spec.params
    snaps = read_snapshots(case, p.ny, p.nz, p.width, p.height)
    assert snaps[-1].alphap.shape == (p.nz, p.ny)
    assert snaps[-1].alphap.mean() == pytest.approx(p.solid_fraction, rel=1e-5)


def test_decomposed_run_resumes_from_the_latest_write_of_every_rank(serial_and_parallel, tmp_path):
    _, reference, spec, _, _, _ = serial_and_parallel
    case = tmp_path / "two"
    start = time.perf_counter()
    partial = execute_run(case, spec, ranks=2, stop_at=0.05)
    assert partial["status"] == "partial"
    # processor1's latest write cut short: the restart is the latest time complete on every rank
    _truncate(case / "processor1" / "0.05" / "lagrangian" / "cloud" / "d")
    lines: list[str] = []
    state = run_state(case, spec, announce=lines.append)
    assert state.restart_time == "0.025" and state.ranks == 2
    assert len(lines) == 1 and "processor1" in lines[0]
    resumed = execute_run(case, spec, ranks=2, announce=lines.append)
    assert resumed["status"] == "finished" and len(resumed["segments"]) == 2
    assert resumed["segments"][1]["start_time"] == pytest.approx(0.025)
    # same decomposition, no random numbers: the resumed run is the uninterrupted 2-rank run
    worst = assert_same_series(read_riser_series(reference), read_riser_series(case))
    report("2-rank run resumed from a rank's earlier write vs in one go", worst, time.perf_counter() - start)


@pytest.mark.parametrize("first, then", [(2, 1), (1, 2)], ids=["2-ranks-then-serial", "serial-then-2-ranks"])
def test_partial_run_continues_on_other_ranks(serial_and_parallel, tmp_path, first, then):
    """A campaign can move a run to the cores a later session has: the restart time is
    reconstructed (or decomposed) and the run goes on from it."""
    serial_case, _, spec, _, _, _ = serial_and_parallel
    case = tmp_path / "moved"
    start = time.perf_counter()
    assert execute_run(case, spec, ranks=first, stop_at=0.05)["status"] == "partial"
    lines: list[str] = []
    resumed = execute_run(case, spec, ranks=then, announce=lines.append)
    assert resumed["status"] == "finished" and resumed["ranks"] == then
    assert [s["ranks"] for s in resumed["segments"]] == [first, then]
    assert resumed["segments"][1]["start_time"] == pytest.approx(0.05)
    assert any(f"continues from t = 0.05 on {then}" in line for line in lines)
    assert len(processor_folders(case)) == (then if then > 1 else 0)
    series = read_riser_series(case)
    assert np.all(series["parcels"] == spec.params.parcels)
    # no random numbers after the start: the moved run is the run in one go, to the
    # serial-vs-2-ranks tolerance of test_decomposed_run_matches_the_serial_run
    reference = read_riser_series(serial_case)
    np.testing.assert_allclose(series["time"], reference["time"], rtol=1e-12)
    relative = np.abs(series["dpdz"] / reference["dpdz"] - 1)
    report(f"run moved from {first} to {then} rank(s) at t = 0.05 vs serial in one go", float(relative.max()),
           time.perf_counter() - start)
    assert relative.max() < 1e-3


# ----- run matrices --------------------------------------------------------------------------

_MATRIX_RUNNER = """
import json, sys
from pathlib import Path
from dsmcparcel.runs import RunSpec
from dsmcparcel.sweep import run_matrix
specs = [RunSpec.from_fingerprint(f) for f in json.loads(sys.argv[2])]
run_matrix("interrupted", specs, Path(sys.argv[1]) / "results", Path(sys.argv[1]) / "runs", jobs=2,
           progress_interval=0.5)
"""


def test_interrupted_matrix_of_two_jobs_stops_its_runs_and_resumes(tmp_path):
    """Ctrl-C reaches only the matrix's main thread: it must stop the solvers of the other
    threads too (they ran on to their end before) and leave both runs resumable."""
    specs = [tiny_spec(f"job{i}", end_time=2.0, seed=i + 1) for i in (1, 2)]
    # SIGINT as at a terminal, also where the suite was started in the background with it ignored
    process = subprocess.Popen([sys.executable, "-c", _MATRIX_RUNNER, str(tmp_path),
                                json.dumps([s.fingerprint() for s in specs])], env=os.environ.copy(),
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    first_writes = [tmp_path / "runs" / s.name / "0.025" / MARKER for s in specs]
    deadline = time.monotonic() + 120
    while not all(w.is_file() for w in first_writes):
        assert process.poll() is None, f"the matrix ended ({process.returncode}) before both runs wrote"
        assert time.monotonic() < deadline, "no write in time"
        time.sleep(0.05)
    start = time.monotonic()
    process.send_signal(signal.SIGINT)
    try:
        code = process.wait(timeout=30)
    finally:
        process.kill()
    stopped_in = time.monotonic() - start
    assert code != 0
    solvers = subprocess.run(["pgrep", "-f", f"dsmcParcelFoam -case {tmp_path}"], capture_output=True, text=True)
    assert solvers.stdout == "", f"solvers left running: {solvers.stdout}"
    for spec in specs:
        state = run_state(tmp_path / "runs" / spec.name, spec)
        assert state.status == "partial" and state.restart_time is not None
        assert float(state.restart_time) < spec.params.end_time
    report("interrupted 2-job matrix: solvers stopped", 0.0, stopped_in)
    assert stopped_in < 10




def test_run_matrix_runs_each_run_once(tmp_path):
    results, runs = tmp_path / "results", tmp_path / "runs"
    specs = [tiny_spec("m1", end_time=0.05), tiny_spec("m2", end_time=0.05, seed=2)]
    said: list[str] = []
    done: list[str] = []
    records = run_matrix("test_study", specs, results, runs, say=said.append,
                         on_finished=lambda spec, record: done.append(spec.name))
    assert sorted(done) == ["m1", "m2"] and list(records) == ["m1", "m2"]
    assert all(r["status"] == "finished" and len(r["segments"]) == 1 for r in records.values())
    matrix = json.loads((results / MATRIX_RECORD).read_text())
    assert matrix["study"] == "test_study" and set(matrix["runs"]) == {"m1", "m2"}
    assert matrix["runs"]["m2"] == specs[1].fingerprint()
    before = {name: files_state(runs / name) for name in ("m1", "m2")}

    said.clear()
    again = run_matrix("test_study", specs, results, runs, say=said.append,
                       on_finished=lambda spec, record: done.append(spec.name))
    assert again == records
    assert sorted(done) == ["m1", "m2"]  # nothing finished a second time
    assert {name: files_state(runs / name) for name in ("m1", "m2")} == before
    assert any("2 finished, 0 to run" in line for line in said)


def test_a_run_committed_in_an_earlier_session_is_not_rerun(tmp_path):
    """On a new machine the runs folder is gone and only the results folder
    (committed) is there: a run whose committed result holds its finished
    record counts as finished, and its committed statistics stand while they
    are the current analysis's."""
    from dsmcparcel.runs import committed_result_path
    from dsmcparcel.runstats import ANALYSIS_VERSION, StatisticsError, analyse_finished_run

    results, runs = tmp_path / "results", tmp_path / "runs"
    specs = [tiny_spec("m1", end_time=0.05), tiny_spec("m2", end_time=0.05, seed=2)]
    records = run_matrix("test_study", specs, results, runs, say=lambda _: None)
    committed = committed_result_path(results, "m1")
    committed.parent.mkdir(parents=True)
    statistics = {"name": "m1", "analysis_version": ANALYSIS_VERSION, "record": records["m1"], "slip": 1.5}
    committed.write_text(json.dumps(statistics))
    shutil.rmtree(runs)  # the new machine: m1 committed, m2 not

    said: list[str] = []
    again = run_matrix("test_study", specs, results, runs, say=said.append)
    assert any("1 finished, 1 to run" in line for line in said), said
    assert not (runs / "m1").exists() and (runs / "m2").is_dir()
    assert again["m1"] == records["m1"] and again["m2"]["status"] == "finished"
    assert analyse_finished_run(specs[0], runs / "m1", committed) == statistics

    # an older analysis cannot be redone without the fields: said, not used
    committed.write_text(json.dumps({**statistics, "analysis_version": ANALYSIS_VERSION - 1}))
    with pytest.raises(StatisticsError, match="rerun it"):
        analyse_finished_run(specs[0], runs / "m1", committed)
    # a committed result of a shorter run is not this run finished: it runs
    longer = [tiny_spec("m1", end_time=0.1), specs[1]]
    said.clear()
    run_matrix("test_study", longer, results, runs, say=said.append)
    assert any("1 finished, 1 to run" in line for line in said) and (runs / "m1").is_dir()


def test_only_runs_the_named_runs(tmp_path):
    """--only: the named runs are run now, the others left for later and said;
    a name the matrix does not have stops before anything runs."""
    results, runs = tmp_path / "results", tmp_path / "runs"
    specs = [tiny_spec("m1", end_time=0.05), tiny_spec("m2", end_time=0.05, seed=2)]
    with pytest.raises(SweepError, match="does not have: m3"):
        run_matrix("test_study", specs, results, runs, only=["m3"], say=lambda _: None)
    assert _nothing_written(runs, ["m1", "m2"])
    said: list[str] = []
    records = run_matrix("test_study", specs, results, runs, only=["m2"], say=said.append)
    assert list(records) == ["m2"] and not (runs / "m1").exists()
    assert any("0 finished, 1 to run" in line and "1 left for later (--only)" in line for line in said), said
    assert set(json.loads((results / MATRIX_RECORD).read_text())["runs"]) == {"m1", "m2"}


def _nothing_written(runs: Path, names: list[str]) -> bool:
    return not any((runs / n).exists() or (runs / f"{n}.writing").exists() for n in names)


def test_run_matrix_refuses_before_anything_runs(tmp_path):
    results, runs = tmp_path / "results", tmp_path / "runs"
    fresh = tiny_spec("fresh", end_time=0.05)
    with pytest.raises(SweepError, match="given twice: twin"):
        run_matrix("s", [fresh, tiny_spec("twin", end_time=0.05), tiny_spec("twin", end_time=0.05)], results, runs)
    assert _nothing_written(runs, ["fresh", "twin"]) and not (results / MATRIX_RECORD).exists()

    other = tmp_path / "other_results"
    other.mkdir()
    (other / MATRIX_RECORD).write_text(json.dumps({"study": "another_study", "runs": {}}))
    with pytest.raises(SweepError, match="another_study"):
        run_matrix("s", [fresh], other, runs)
    assert _nothing_written(runs, ["fresh"])
    assert json.loads((other / MATRIX_RECORD).read_text()) == {"study": "another_study", "runs": {}}

    with pytest.raises(SweepError, match="no runs"):
        run_matrix("s", [], results, runs)


def test_run_matrix_refuses_a_run_of_the_same_name_with_other_parameters(tmp_path):
    results, runs = tmp_path / "results", tmp_path / "runs"
    original = tiny_spec("m", end_time=0.05)
    run_matrix("s", [original], results, runs, say=lambda _: None)
    before = files_state(runs / "m")
    matrix = (results / MATRIX_RECORD).read_text()
    changed = tiny_spec("m", end_time=0.05, seed=5)
    fresh = tiny_spec("fresh", end_time=0.05)

    # recorded in the results folder (a new runs folder)
    new_runs = tmp_path / "new_runs"
    with pytest.raises(SweepError, match="other parameters"):
        run_matrix("s", [fresh, changed], results, new_runs)
    assert _nothing_written(new_runs, ["fresh", "m"])
    # recorded in the runs folder (a new results folder)
    new_results = tmp_path / "new_results"
    with pytest.raises(SweepError, match="another run"):
        run_matrix("s", [fresh, changed], new_results, runs)
    assert _nothing_written(runs, ["fresh"]) and not (new_results / MATRIX_RECORD).exists()
    assert files_state(runs / "m") == before and (results / MATRIX_RECORD).read_text() == matrix

    # a longer end time is the same run, extended
    longer = tiny_spec("m", end_time=0.1)
    records = run_matrix("s", [longer], results, runs, say=lambda _: None)
    assert len(records["m"]["segments"]) == 2 and records["m"]["status"] == "finished"


def test_run_matrix_announces_a_write_it_sets_aside(finished, tmp_path):
    """The one line that names a set-aside write reaches the matrix's output."""
    source, spec, _, _, _ = finished
    runs = tmp_path / "runs"
    case = runs / spec.name
    shutil.copytree(source, case)
    record = read_record(case)
    record["status"] = "partial"
    (case / RUN_RECORD).write_text(json.dumps(record))
    _truncate(case / "0.1" / "lagrangian" / "cloud" / "d")
    said: list[str] = []
    records = run_matrix("s", [spec], tmp_path / "results", runs, say=said.append)
    assert records[spec.name]["status"] == "finished"
    named = [line for line in said if "0.1.incomplete" in line]
    assert len(named) == 1, said
    assert (case / "0.1.incomplete").is_dir()


def test_time_left_is_measured_per_particle_size_and_shared_among_jobs():
    """The matrix's forecast: a waiting run costs its estimated cost at the
    wall time per unit cost measured on the finished runs of its particle
    size (the median of all finished runs where its size has none), a
    running run what its own pace leaves, and the jobs share the sum."""
    from dsmcparcel.runs import Progress
    from dsmcparcel.sweep import _Forecast

    cost = {"a1": 10.0, "a2": 20.0, "b1": 10.0, "b2": 40.0, "c1": 5.0, "c2": 10.0}
    size = {"a1": 1.0, "a2": 1.0, "b1": 2.0, "b2": 2.0, "c1": 3.0, "c2": 3.0}
    forecast = _Forecast(cost, size, jobs=2)
    # before anything has finished, the running runs' pace: 60 s for half of c1's 5 units
    running = [Progress("c1", simulated=0.5, end_time=1.0, wall=60.0)]
    assert forecast.left(["a2"], running) == pytest.approx((20 * 60 / 2.5 + 60) / 2)
    forecast.finished("a1", 100.0)  # 10 s a unit for size 1
    forecast.finished("b1", 30.0)   # 3 s a unit for size 2
    # a2: 20 x 10 s; b2: 40 x 3 s; c2 (no finished run of its size): 10 x median(10, 3) s; c1: 60 s left
    assert forecast.left(["a2", "b2", "c2"], running) == pytest.approx((200 + 120 + 65 + 60) / 2)


def test_a_runs_core_time_counts_each_segment_on_its_ranks():
    """A run resumed on 2 ranks costs two cores for that segment; a segment still open counts nothing."""
    record = {"segments": [{"wall_time": 100.0, "ranks": 1}, {"wall_time": 50.0, "ranks": 2},
                           {"wall_time": None, "ranks": 2}]}
    assert core_time(record) == 200.0
