"""The build produced every library and application, and each answers -help."""

from __future__ import annotations

from pathlib import Path

import pytest

from dsmcparcel.cloudcase import write_system
from dsmcparcel.mesh import PeriodicBox
from conftest import ROOT
from conftest import run_foam

PLATFORM = ROOT / "platforms" / "linux64GccDPInt32Opt"


def _targets(kind: str) -> list[str]:
    """Names the Make/files of every wmake target under applications/ or src/ declare."""
    names = []
    root = ROOT / ("applications" if kind == "EXE" else "src")
    for make_files in root.rglob("Make/files"):
        for line in make_files.read_text().splitlines():
            if line.replace(" ", "").startswith(f"{kind}="):
                names.append(Path(line.split("=", 1)[1].strip()).name)
    return sorted(names)


def test_every_library_was_built():
    libraries = _targets("LIB")
    assert libraries, "no library targets found"
    for name in libraries:
        assert (PLATFORM / "lib" / f"{name}.so").is_file(), name


@pytest.mark.parametrize("application", _targets("EXE"))
def test_application_answers_help(application, tmp_path):
    binary = PLATFORM / "bin" / application
    assert binary.is_file(), f"{application} was not built"
    result = run_foam(tmp_path, str(binary), "-help")
    assert "Usage" in result.log


def test_periodic_box_passes_checkMesh(tmp_case):
    box = PeriodicBox(width=0.2, height=0.25, ny=8, nz=10)
    write_system(tmp_case, end_time=1, delta_t=1, write_interval=1)
    box.write(tmp_case)
    result = run_foam(tmp_case, "checkMesh")
    assert "Mesh OK." in result.log
    assert "Mesh has 2 solution (non-empty) directions (0 1 1)" in result.log
    assert "Coupled point location match" in result.log  # the cyclic pairs matched
    boundary = (tmp_case / "constant" / "polyMesh" / "boundary").read_text()
    assert boundary.count("cyclic;") == 4 and "empty;" in boundary
    # blockMesh numbers cells y fastest then z: the cell lookup must agree
    centres = [(0.5 * box.dx, (iy + 0.5) * box.width / box.ny, (iz + 0.5) * box.height / box.nz)
               for iz in range(box.nz) for iy in range(box.ny)]
    cells = box.cell_of([c[1] for c in centres], [c[2] for c in centres])
    assert list(cells) == list(range(box.n_cells))


def test_allwmake_rebuilds_a_target_whose_dependencies_name_a_removed_header():
    """After a header is renamed or removed, the dependency files of the targets that used it
    still name it and make stops ('No rule to make target'); Allwmake cleans such a target
    and builds it again instead of stopping (it did stop when the tracking layer moved headers)."""
    import os
    import subprocess
    import time

    target = ROOT / "applications" / "test" / "hardSphereImpulse"
    (dep,) = (target / "Make" / PLATFORM.name).glob("*.C.dep")
    text = dep.read_text()
    first, rest = text.split("\n", 1)
    dep.write_text(first + "\n" + str(ROOT / "src" / "noLongerThere.H") + " \\\n" + rest)
    binary = PLATFORM / "bin" / "Test-hardSphereImpulse"
    start = time.perf_counter()
    result = subprocess.run([str(ROOT / "Allwmake"), "-j", "1"], capture_output=True, text=True,
                            env=os.environ.copy(), timeout=900)
    wall = time.perf_counter() - start
    assert result.returncode == 0, result.stdout + result.stderr
    assert "stale dependencies in applications/test/hardSphereImpulse" in result.stdout
    assert "noLongerThere.H" not in dep.read_text()
    assert binary.is_file() and binary.stat().st_mtime > time.time() - wall - 1
    from conftest import report
    report("Allwmake after a removed header", 0.0, wall)
