"""Shared fixtures: temporary cases, running OpenFOAM with a time limit,
reading results back as numpy arrays."""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from dsmcparcel.balance import mixture_weight, momentum_residual
from dsmcparcel.lagrangian import read_parcel_field
from dsmcparcel.openfoam import PROJECT_VARIABLE, FoamRun, foam_env, run_application

#: The checkout under test: its binaries, scripts and committed cases, whatever another
#: checkout's etc/bashrc set (as ./Allrun does); the library finds them from DSMCPARCEL_DIR
ROOT = Path(__file__).resolve().parents[1]
os.environ[PROJECT_VARIABLE] = str(ROOT)


def run_foam(case: Path, *args: str, timeout: float = 600, check: bool = True,
             parallel: int = 0, log: Path | None = None, wrapper: tuple[str, ...] | list[str] = ()) -> FoamRun:
    """Run an OpenFOAM application (Debian's or the project's) on ``case``
    (dsmcparcel.openfoam.run_application; the log in ``case/log.<application>``).

    ``args[0]`` is the application.  With ``parallel`` > 1 it runs under
    mpirun with -parallel.  A failure fails the test with the log's end.
    """
    result = run_application(case, *args, ranks=max(parallel, 1), log=log, timeout=timeout, check=False,
                             wrapper=wrapper)
    if check and result.returncode != 0:
        raise AssertionError(f"{' '.join(result.command)} failed ({result.returncode}):\n{result.log[-4000:]}")
    return result


def foam_dictionary(path: Path, *args: str, timeout: float = 60) -> FoamRun:
    """OpenFOAM's foamDictionary on the dictionary ``path`` of a case (``<case>/system/...``,
    ``<case>/constant/...``), e.g. ``-entry endTime -set 0.07``; its log in the case's
    log.foamDictionary, as RunFunctions' runApplication puts it."""
    return run_foam(path.parents[1], "foamDictionary", str(path), *args, timeout=timeout)


@pytest.fixture
def foam_run():
    return run_foam


def read_lagrangian(case: Path, time_name: str, field: str, cloud: str = "cloud") -> np.ndarray:
    """A per-parcel field (scalar or vector) as a float64 array."""
    return read_parcel_field(case, time_name, field, cloud)


@pytest.fixture
def lagrangian():
    return read_lagrangian


def latest_time(case: Path) -> str:
    times = [p.name for p in case.iterdir() if p.is_dir() and _is_number(p.name)]
    return max(times, key=float)


def _is_number(name: str) -> bool:
    try:
        float(name)
    except ValueError:
        return False
    return True


@pytest.fixture
def tmp_case(tmp_path):
    """A fresh folder for a case; the caller writes it."""
    case = tmp_path / "case"
    case.mkdir()
    return case


def committed_files(relative: str | Path) -> list[Path]:
    """The files git tracks in the checkout's folder ``relative`` (a committed
    case directory), relative to it: what a fresh clone holds there, whatever
    runs have left beside them."""
    listing = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z", "--", str(relative)],
                             capture_output=True, check=True)
    names = [Path(name).relative_to(relative) for name in listing.stdout.decode().split("\0") if name]
    if not names:
        raise AssertionError(f"git tracks no files in {relative}")
    return names


def copy_committed_case(relative: str | Path, destination: Path) -> Path:
    """A copy of the committed case directory ``relative`` in ``destination``:
    the files git tracks there only (results, logs and meshes an Allrun left
    in the checkout are not copied).  Outside a git checkout (an unpacked
    archive) the folder is copied and cleaned by its own Allclean."""
    source = ROOT / relative
    try:
        names = committed_files(relative)
    except (OSError, subprocess.CalledProcessError):
        shutil.copytree(source, destination)
        subprocess.run([str(destination / "Allclean")], check=True, capture_output=True, env=foam_env())
        return destination
    for name in names:
        (destination / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(source / name, destination / name)
    return destination


@pytest.fixture
def copy_case(tmp_path):
    """Copy a committed case directory of the repository into a temporary
    folder (copy_committed_case: its committed files only)."""

    def _copy(relative: str | Path) -> Path:
        destination = tmp_path / Path(relative).name
        return copy_committed_case(relative, destination)

    return _copy


def read_riser(case: Path) -> np.ndarray:
    """dsmcParcelFoam's per-step riser statistics (postProcessing/.../riser.dat)."""
    path = case / "postProcessing" / "dsmcParcelFoam" / "0" / "riser.dat"
    return np.genfromtxt(path, usecols=range(9), names=[
        "time", "deltaT", "Us", "dpdz", "gas", "particle", "slip", "variance", "parcels"])


def momentum_balance(params, data: np.ndarray) -> tuple[np.ndarray, float]:
    """Per step, |particles' rate of change of momentum - (driving force - mixture weight)| / weight,
    and the rate's max / weight (dsmcparcel.balance)."""
    return momentum_residual(params, data["particle"], data["dpdz"], data["deltaT"])


def run_riser(case: Path, params, timeout: float = 600):
    """Write the riser case of ``params`` (RiserParameters), run dsmcParcelFoam:
    (case, params, riser.dat statistics, run result)."""
    from dsmcparcel.riser import write_riser_case

    write_riser_case(case, params)
    result = run_foam(case, "dsmcParcelFoam", timeout=timeout)
    return case, params, read_riser(case), result


def assert_restart_continues(folder: Path, params, ranks: int = 1) -> None:
    """Run the riser of ``params`` to its end in one go, and again to its
    first write and restarted from it (startFrom latestTime, the random
    state read back): after the restart riser.dat is the continuous run's
    to round-off (the template's writePrecision 12)."""
    from foamlib import FoamFile

    from dsmcparcel.riser import write_riser_case

    half = params.write_interval
    continuous, restart = folder / "continuous", folder / "restart"
    write_riser_case(continuous, params)
    if ranks > 1:
        run_foam(continuous, "decomposePar", timeout=300)
    shutil.copytree(continuous, restart)
    run_foam(continuous, "dsmcParcelFoam", timeout=600, parallel=ranks)
    with FoamFile(restart / "system" / "controlDict") as control:
        control["endTime"] = half
    run_foam(restart, "dsmcParcelFoam", timeout=600, parallel=ranks)
    with FoamFile(restart / "system" / "controlDict") as control:
        control["endTime"] = params.end_time
        control["startFrom"] = "latestTime"
    log = run_foam(restart, "dsmcParcelFoam", timeout=600, parallel=ranks).log
    assert "continuing the stored random sequence" in log
    whole = read_riser(continuous)
    path = restart / "postProcessing" / "dsmcParcelFoam" / f"{half:g}" / "riser.dat"
    second = np.genfromtxt(path, usecols=range(9), names=whole.dtype.names)
    tail = whole[whole["time"] > half + 1e-9]
    assert len(second) == len(tail) >= 5
    np.testing.assert_allclose(second["time"], tail["time"], rtol=1e-12)
    for name in ("dpdz", "particle", "slip"):
        np.testing.assert_allclose(second[name], tail[name], rtol=1e-8, err_msg=name)


def report(name: str, error: float, wall_time: float, **extra: float) -> None:
    """Print a verification result: the error and the wall time it took."""
    details = "".join(f" {k}={v:.6g}" for k, v in extra.items())
    print(f"\n[verification] {name}: error={error:.3e} wall={wall_time:.3f}s{details}")


def short_riser(case: Path, **changes):
    """A 6x6-cell riser of 500 parcels for 0.01 s, written twice; ``changes`` go to RiserParameters."""
    from dsmcparcel.riser import RiserParameters, write_riser_case

    settings = dict(ny=6, nz=6, parcels=500, width=0.015, height=0.01875, solid_fraction=0.004,
                    end_time=0.01, write_interval=0.005)
    params = RiserParameters(**(settings | changes))
    write_riser_case(case, params)
    return params


def tree_digest(folder: Path) -> dict[str, str]:
    """Every file under ``folder`` but the logs, with its content hash."""
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file() and not p.name.startswith("log.")}
