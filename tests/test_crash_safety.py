"""Crash-safe runs: kills at random moments, inside writes too, cost at most the
steps since the last complete write; a finished run restarted exits 0; nothing a user made
is overwritten; the readers use only complete times and say which they skipped.

The solver marks each write complete (``<time>/uniform/writeComplete``, renamed into place
after every object) and, with ``startFrom latestTime``, sets the later, incomplete times
aside as ``<time>.incomplete`` before it starts.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFile

from conftest import read_lagrangian, run_foam, short_riser, tree_digest
from dsmcparcel.io import read_positions
from dsmcparcel.openfoam import FoamProcess, foam_process
from dsmcparcel.riser import TANAKA_FORCES, RiserParameters, write_riser_case
from dsmcparcel.series import read_riser_series
from dsmcparcel.writes import MARKER, processor_folders, split_times, time_names

KILLS = 20


def crash_case(case: Path, ranks: int, end_time: float) -> RiserParameters:
    """Every force of Tanaka et al., the torque and modified Nanbu collisions on 10x10 cells; a write at
    third step (so that many kills land inside one), the last three kept; ASCII at 17 digits
    so that a restart reads back exactly what the continuous run holds in memory."""
    params = RiserParameters(
        ny=10, nz=10, parcels=4000, width=0.025, height=0.03125, solid_fraction=0.004,
        fluctuation_velocity=0.05, end_time=end_time, write_interval=end_time, forces=TANAKA_FORCES,
        torque_model="viscousTorque", collision_model="modifiedNanbu",
    )
    write_riser_case(case, params)
    with FoamFile(case / "system" / "controlDict") as control:
        assert control["startFrom"] == "latestTime"  # the template's: a rerun resumes
        control["writeControl"] = "timeStep"
        control["writeInterval"] = 3
        control["purgeWrite"] = 3
        control["writeFormat"] = "ascii"
        control["writePrecision"] = 17
        control["maxDeltaT"] = 2e-4
    if ranks > 1:
        run_foam(case, "decomposePar", timeout=300)
    return params


def start(case: Path, ranks: int, log: Path) -> FoamProcess:
    """The solver in a session of its own, for kill_session."""
    return foam_process(case, ("dsmcParcelFoam",), log, ranks, new_session=True)


def kill_session(process: FoamProcess) -> None:
    """kill -9 of the run and everything it started (mpirun's ranks share its session)."""
    try:
        os.killpg(process.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    process.wait()
    leftover = subprocess.run(["pgrep", "-s", str(process.pid)], capture_output=True, text=True).stdout.split()
    for pid in leftover:
        os.kill(int(pid), signal.SIGKILL)


def run_with_kills(case: Path, ranks: int, rng: np.random.Generator) -> tuple[int, list[str]]:
    """KILLS runs each killed a random moment after its time loop started, then one to the end.
    Returns the number of kills and the logs' set-aside lines."""
    kills = 0
    for k in range(KILLS):
        log = case / f"log.kill{k}"
        process = start(case, ranks, log)
        deadline = time.monotonic() + 120
        while b"Starting time loop" not in log.read_bytes() and process.poll() is None:
            assert time.monotonic() < deadline, f"{log}: the run did not start"
            time.sleep(0.01)
        if process.poll() is not None:
            assert process.returncode == 0, log.read_text()[-3000:]
            break  # finished before this kill
        time.sleep(rng.uniform(0.02, 0.5))
        kill_session(process)
        kills += 1
    final = run_foam(case, "dsmcParcelFoam", timeout=600, parallel=ranks)
    lines = [line for k in range(KILLS) if (case / f"log.kill{k}").is_file()
             for line in (case / f"log.kill{k}").read_text().splitlines() if "is incomplete" in line]
    lines += [line for line in final.log.splitlines() if "is incomplete" in line]
    return kills, lines


def parcels_by_identity(folder: Path, time_name: str) -> dict[str, np.ndarray]:
    """U, omega and positions of the cloud in (origProcId, origId) order."""
    order = np.lexsort((read_lagrangian(folder, time_name, "origId").astype(int).ravel(),
                        read_lagrangian(folder, time_name, "origProcId").astype(int).ravel()))
    return {
        "U": read_lagrangian(folder, time_name, "U")[order],
        "omega": read_lagrangian(folder, time_name, "omega")[order],
        "positions": read_positions(folder, time_name)[order],
    }


@pytest.mark.parametrize("ranks", [1, 2], ids=["serial", "2-ranks"])
def test_kills_at_random_moments_resume_to_the_uninterrupted_run(tmp_path, ranks):
    end_time = 0.12 if ranks == 1 else 0.1
    continuous, killed = tmp_path / "continuous", tmp_path / "killed"
    params = crash_case(continuous, ranks, end_time)
    shutil.copytree(continuous, killed)
    start_wall = time.perf_counter()
    run_foam(continuous, "dsmcParcelFoam", timeout=600, parallel=ranks)
    continuous_wall = time.perf_counter() - start_wall

    start_wall = time.perf_counter()
    kills, set_aside = run_with_kills(killed, ranks, np.random.default_rng(15))
    killed_wall = time.perf_counter() - start_wall
    print(f"\n{ranks} rank(s): {kills} kills, {len(set_aside)} incomplete writes set aside; "
          f"continuous {continuous_wall:.1f} s, killed and resumed {killed_wall:.1f} s")
    assert kills >= KILLS // 2, "the run finished before half the kills: make it longer"
    # Writes every third step: some kills cut a write, whose time was set aside, never deleted
    assert len(set_aside) >= 2, "no kill landed inside a write"
    folders = processor_folders(killed) if ranks > 1 else [killed]
    aside = [p for folder in folders for p in folder.glob("*.incomplete*")]
    assert len(aside) == len(set_aside)

    # The same end, step for step: riser.dat joined across the restarts, and the final state
    whole, joined = read_riser_series(continuous), read_riser_series(killed)
    assert len(joined["time"]) == len(whole["time"])
    np.testing.assert_allclose(joined["time"], whole["time"], rtol=1e-12)
    assert np.all(joined["parcels"] == params.parcels)
    for name in ("dpdz", "particleMeanU", "slip", "normalisedVariance"):
        np.testing.assert_allclose(joined[name], whole[name], rtol=1e-9, atol=1e-12, err_msg=name)
    for a_folder, b_folder in zip(processor_folders(continuous) if ranks > 1 else [continuous], folders,
                                  strict=True):
        final = time_names(a_folder)[-1]
        assert time_names(b_folder)[-1] == final
        a, b = parcels_by_identity(a_folder, final), parcels_by_identity(b_folder, final)
        for name in a:
            np.testing.assert_allclose(b[name], a[name], rtol=1e-10, atol=1e-14, err_msg=f"{b_folder} {name}")
        for field in ("U", "p"):
            fa = np.asarray(FoamFile(a_folder / final / field)["internalField"], dtype=float)
            fb = np.asarray(FoamFile(b_folder / final / field)["internalField"], dtype=float)
            np.testing.assert_allclose(fb, fa, rtol=1e-10, atol=1e-14, err_msg=field)


def short_case(case: Path) -> None:
    short_riser(case, collision_model="modifiedNanbu")


def test_finished_run_restarted_exits_0_and_changes_nothing(tmp_path):
    short_case(tmp_path)
    run_foam(tmp_path, "dsmcParcelFoam", timeout=300)
    before = tree_digest(tmp_path)
    again = run_foam(tmp_path, "dsmcParcelFoam", timeout=300)  # check: exit 0
    assert "the run is finished, nothing to do" in again.log
    assert tree_digest(tmp_path) == before


def test_latest_time_without_its_marker_is_set_aside_and_said(tmp_path):
    """A write cut off by hand (its marker removed, a file truncated): the restart starts from
    the time before it, says so in one line and keeps the cut one as <time>.incomplete."""
    short_case(tmp_path)
    run_foam(tmp_path, "dsmcParcelFoam", timeout=300)
    latest = time_names(tmp_path)[-1]
    cut = tmp_path / latest
    (cut / MARKER).unlink()
    coordinates = cut / "lagrangian" / "cloud" / "U"
    coordinates.write_bytes(coordinates.read_bytes()[:200])
    with FoamFile(tmp_path / "system" / "controlDict") as control:
        control["endTime"] = 0.015
    log = run_foam(tmp_path, "dsmcParcelFoam", timeout=300).log
    said = [line for line in log.splitlines() if "is incomplete" in line]
    assert len(said) == 1 and f"set aside as {latest}.incomplete" in said[0], log[-2000:]
    assert (tmp_path / f"{latest}.incomplete" / "lagrangian" / "cloud" / "U").is_file()
    assert float(time_names(tmp_path)[-1]) == pytest.approx(0.015, abs=1e-6)


def test_report_uses_the_complete_times_and_says_which_it_skipped(tmp_path, capsys):
    from dsmcparcel.cli import main

    short_case(tmp_path)
    run_foam(tmp_path, "dsmcParcelFoam", timeout=300)
    latest = time_names(tmp_path)[-1]
    (tmp_path / latest / MARKER).unlink()
    (tmp_path / latest / "U").write_text("FoamFile {}\n")  # cut off
    assert split_times([tmp_path]).incomplete == (latest,)
    assert main(["report", str(tmp_path), "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert f"skipped incomplete time {latest}" in out
    assert (tmp_path / latest).is_dir()  # the reader sets nothing aside


def test_collated_file_handler_is_refused_before_any_output(tmp_path):
    short_case(tmp_path)
    before = tree_digest(tmp_path)
    result = run_foam(tmp_path, "dsmcParcelFoam", "-fileHandler", "collated", timeout=300, check=False)
    assert result.returncode != 0
    assert "'collated' file handler is not supported" in result.log
    assert "-fileHandler uncollated" in result.log
    assert tree_digest(tmp_path) == before


def test_case_into_a_non_empty_folder_is_refused_and_left_unchanged(tmp_path, capsys):
    from dsmcparcel.cli import main

    target = tmp_path / "case"
    short_case(target)
    (target / "0.005").mkdir()
    before = tree_digest(target)
    with pytest.raises(SystemExit) as refusal:
        main(["case", "tutorial", str(target), "--ny", "6", "--nz", "6", "--parcels", "500"])
    message = str(refusal.value.code)
    assert refusal.value.code != 0 and "\n" not in message and "is not empty" in message and "--force" in message
    assert tree_digest(target) == before
    # --force rewrites the case and names what it left
    assert main(["case", "tutorial", str(target), "--ny", "6", "--nz", "6", "--parcels", "500", "--force"]) == 0
    out = capsys.readouterr().out
    assert "rewrote the initial time" in out and "0.005" in out and "startFrom latestTime" in out
    assert (target / "0.005").is_dir()
