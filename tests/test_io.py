"""Reading cases: a real OpenFOAM case written by the test (blockMesh mesh, fields
and a lagrangian cloud with known content) round-trips, in ASCII and in the
binary form OpenFOAM itself writes; missing fields are derived or named."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from _synthetic import cell_numbers, write_cell_field, write_cloud, write_mesh
from conftest import run_foam
from dsmcparcel.io import CaseError, Parcels, bin_parcels, open_case

pytestmark = pytest.mark.skipif(shutil.which("blockMesh") is None, reason="needs OpenFOAM's blockMesh")

NY, NZ = 6, 5
WIDTH, HEIGHT, THICKNESS = 0.12, 0.1, 0.01
N_PARCELS = 40


def _parcels(rng: np.random.Generator) -> dict[str, np.ndarray]:
    positions = np.column_stack([
        np.full(N_PARCELS, THICKNESS / 2), rng.uniform(0, WIDTH, N_PARCELS), rng.uniform(0, HEIGHT, N_PARCELS)
    ])  # fmt: skip
    return {
        "positions": positions,
        "U": rng.normal(0.0, 0.3, (N_PARCELS, 3)),
        "d": rng.uniform(50e-6, 70e-6, N_PARCELS),
        "nParticle": rng.uniform(10.0, 30.0, N_PARCELS),
        "omega": rng.normal(0.0, 100.0, (N_PARCELS, 3)),
        "origId": np.arange(N_PARCELS, dtype=np.int64),
        "origProcId": np.zeros(N_PARCELS, dtype=np.int64),
    }


def _write_parcels(case: Path, time: str, parcels: dict[str, np.ndarray]) -> None:
    cells = cell_numbers(parcels["positions"], NY, NZ, WIDTH, HEIGHT)
    write_cloud(case, time, parcels["positions"], cells, {k: v for k, v in parcels.items() if k != "positions"})


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    """The case and what was written into it.

    0     initial condition (uniform U, p)
    0.1   alphac, alphap, U, Up, p and the cloud
    0.25  alphac, U and the cloud (alphap and Up must be derived)
    0.4   U and the cloud only (alphap from the parcels, Eq. 16)
    """
    case = tmp_path_factory.mktemp("io") / "case"
    write_mesh(case, NY, NZ, WIDTH, HEIGHT, THICKNESS)
    rng = np.random.default_rng(42)
    n = NY * NZ
    write_cell_field(case, "0", "U", (0.0, 0.0, 0.6))
    write_cell_field(case, "0", "p", 0.0)
    fields = {
        "alphac": 1.0 - rng.uniform(0.001, 0.02, n),
        "alphap": rng.uniform(0.001, 0.02, n),
        "U": rng.normal(0.0, 1.0, (n, 3)),
        "Up": rng.normal(0.0, 1.0, (n, 3)),
    }
    for name, values in fields.items():
        write_cell_field(case, "0.1", name, values)
    write_cell_field(case, "0.1", "p", 1.5)  # uniform
    parcels = {t: _parcels(rng) for t in ("0.1", "0.25", "0.4")}
    _write_parcels(case, "0.1", parcels["0.1"])
    write_cell_field(case, "0.25", "alphac", fields["alphac"][::-1].copy())
    write_cell_field(case, "0.25", "U", fields["U"])
    _write_parcels(case, "0.25", parcels["0.25"])
    write_cell_field(case, "0.4", "U", fields["U"])
    _write_parcels(case, "0.4", parcels["0.4"])
    return case, fields, parcels


def _grid(values: np.ndarray) -> np.ndarray:
    """blockMesh numbers cells y fastest, then z: a cell list is a (nz, ny) grid row by row."""
    return values.reshape(NZ, NY, *values.shape[1:])


def _binned(parcels: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Eq. 16 and the solids-weighted parcel velocity, cell by cell, the plain way."""
    volume = WIDTH / NY * HEIGHT / NZ * THICKNESS
    solids = np.zeros((NZ, NY))
    momentum = np.zeros((NZ, NY, 3))
    for p, u, d, n in zip(parcels["positions"], parcels["U"], parcels["d"], parcels["nParticle"]):
        iy, iz = int(p[1] // (WIDTH / NY)), int(p[2] // (HEIGHT / NZ))
        w = n * np.pi * d**3 / 6
        solids[iz, iy] += w
        momentum[iz, iy] += w * u
    with np.errstate(invalid="ignore"):
        return solids / volume, momentum / solids[..., None]


def test_times_and_grid(written):
    case_dir, _, _ = written
    case = open_case(case_dir)
    assert case.times == (0.0, 0.1, 0.25, 0.4)
    assert case.written_times() == ["0.1", "0.25", "0.4"]
    assert case.written_times(with_zero=True) == ["0", "0.1", "0.25", "0.4"]
    grid = case.grid
    assert (grid.ny, grid.nz) == (NY, NZ)
    assert grid.dy == pytest.approx(WIDTH / NY, rel=1e-12) and grid.dz == pytest.approx(HEIGHT / NZ, rel=1e-12)
    assert grid.thickness == pytest.approx(THICKNESS, rel=1e-12)
    assert grid.extent == pytest.approx((0.0, WIDTH, 0.0, HEIGHT))
    assert np.array_equal(grid.cell_index, np.arange(NY * NZ).reshape(NZ, NY))


def test_cell_fields_round_trip_exactly(written):
    case_dir, fields, _ = written
    case = open_case(case_dir)
    for name, values in fields.items():
        read = case.cell_field("0.1", name)
        assert read.dtype == np.float64 and read.shape == _grid(values).shape
        assert np.array_equal(read, _grid(values)), name
    assert np.array_equal(case.cell_field(0.1, "p"), np.full((NZ, NY), 1.5))  # uniform, by time value
    assert np.array_equal(case.cell_field("0", "U"), np.broadcast_to([0.0, 0.0, 0.6], (NZ, NY, 3)))


def test_parcels_round_trip(written):
    case_dir, _, parcels = written
    case = open_case(case_dir)
    expected = parcels["0.1"]
    read = case.parcels("0.1", extra_fields=("omega", "origId", "origProcId"))
    assert len(read) == N_PARCELS == case.parcel_count("0.1")
    for name, values in (("U", read.U), ("d", read.d), ("nParticle", read.n_particle)):
        assert np.array_equal(values, expected[name]), name
    assert np.array_equal(read.extra["omega"], expected["omega"])
    assert np.array_equal(read.extra["origId"], expected["origId"])
    assert np.array_equal(read.extra["origProcId"], expected["origProcId"])
    # VTK holds points in float32: exact to float32 rounding.
    assert np.allclose(read.positions, expected["positions"], rtol=2e-7, atol=0)
    assert np.array_equal(read.positions.astype(np.float32), expected["positions"].astype(np.float32))


def test_missing_fields_are_derived(written):
    case_dir, fields, parcels = written
    case = open_case(case_dir)
    # 0.25: alphap = 1 - alphac, Up binned from the parcels.
    alphac = _grid(fields["alphac"][::-1].copy())
    assert np.array_equal(case.solid_fraction("0.25"), 1.0 - alphac)
    _, velocity = _binned(parcels["0.25"])
    assert np.allclose(case.particle_velocity("0.25"), velocity, rtol=1e-12, equal_nan=True)
    # 0.4: no alphac nor alphap: Eq. 16 from the parcels.
    solids, velocity = _binned(parcels["0.4"])
    snapshot = case.snapshot("0.4")
    assert np.allclose(snapshot.alphap, solids, rtol=1e-12, atol=0)
    assert np.allclose(snapshot.alphac, 1.0 - solids, rtol=1e-12)
    assert np.allclose(snapshot.Up, velocity, rtol=1e-12, equal_nan=True)
    assert np.isnan(snapshot.Up).any() == bool((solids == 0).any())  # empty cells: NaN
    # 0.1 has everything: the written fields are used as they are.
    snapshot = case.snapshot("0.1")
    assert np.array_equal(snapshot.alphap, _grid(fields["alphap"]))
    assert np.array_equal(snapshot.Up, _grid(fields["Up"]))


def test_bin_parcels_wraps_points_on_the_far_faces(written):
    case = open_case(written[0])
    grid = case.grid
    parcels = Parcels(
        positions=np.array([[0.005, grid.y0 + grid.width, grid.z0 + grid.height], [0.005, 0.0, 0.0]]),
        U=np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 3.0]]),
        d=np.array([1e-4, 1e-4]),
        n_particle=np.array([1.0, 1.0]),
    )
    solids, velocity = bin_parcels(parcels, grid)
    assert solids[0, 0] == pytest.approx(2 * np.pi * 1e-12 / 6 / grid.cell_volume)
    assert velocity[0, 0, 2] == pytest.approx(2.0)
    assert np.count_nonzero(solids) == 1


@pytest.fixture(scope="module")
def binary_case(written, tmp_path_factory):
    """The same case rewritten by OpenFOAM itself in binary (foamFormatConvert), as the
    solver writes it with writeFormat binary; the cloud then also has coordinates."""
    if shutil.which("foamFormatConvert") is None:
        pytest.skip("needs OpenFOAM's foamFormatConvert")
    case = tmp_path_factory.mktemp("binary") / "case"
    shutil.copytree(written[0], case)
    control = case / "system" / "controlDict"
    control.write_text(control.read_text().replace("writeFormat ascii", "writeFormat binary"))
    run_foam(case, "foamFormatConvert", "-time", "0.1")
    assert b"format      binary" in (case / "0.1" / "alphap").read_bytes()
    assert (case / "0.1" / "lagrangian" / "cloud" / "coordinates").is_file()
    return case


def test_binary_files_written_by_openfoam_round_trip(written, binary_case):
    _, fields, parcels = written
    case = open_case(binary_case)
    assert case.grid.ny == NY and case.grid.dy == pytest.approx(WIDTH / NY, rel=1e-12)  # binary mesh
    for name, values in fields.items():
        assert np.array_equal(case.cell_field("0.1", name), _grid(values)), name
    read = case.parcels("0.1", extra_fields=("omega",))
    expected = parcels["0.1"]
    assert np.array_equal(read.U, expected["U"]) and np.array_equal(read.d, expected["d"])
    assert np.array_equal(read.n_particle, expected["nParticle"])
    assert np.array_equal(read.extra["omega"], expected["omega"])
    assert np.allclose(read.positions, expected["positions"], rtol=2e-7, atol=0)


def test_cloud_with_only_coordinates_goes_through_foam_to_vtk(written, binary_case, tmp_path):
    case_dir = tmp_path / "coordinates_only"
    shutil.copytree(binary_case, case_dir)
    (case_dir / "0.1" / "lagrangian" / "cloud" / "positions").unlink()
    before = sorted(p.relative_to(case_dir) for p in case_dir.rglob("*"))
    case = open_case(case_dir)
    read = case.parcels("0.1")
    assert np.allclose(read.positions, written[2]["0.1"]["positions"], rtol=2e-7, atol=1e-12)
    assert np.array_equal(read.U, written[2]["0.1"]["U"])
    assert sorted(p.relative_to(case_dir) for p in case_dir.rglob("*")) == before  # nothing written


# ----- bad input: one clear error naming the path and the field ---------------------


def test_not_a_case(tmp_path):
    with pytest.raises(CaseError, match="not a directory") as error:
        open_case(tmp_path / "nowhere")
    assert error.value.path == tmp_path / "nowhere"
    with pytest.raises(CaseError, match="no system/controlDict"):
        open_case(tmp_path)


def test_case_without_mesh_or_times(written, tmp_path):
    bare = tmp_path / "bare"
    shutil.copytree(written[0] / "system", bare / "system")
    with pytest.raises(CaseError, match="no mesh"):
        open_case(bare)
    shutil.copytree(written[0] / "constant", bare / "constant")
    with pytest.raises(CaseError, match="no written times") as error:
        open_case(bare)
    assert str(bare) in str(error.value)
    shutil.copytree(written[0] / "0", bare / "0")
    with pytest.raises(CaseError, match="no written times after the initial time"):
        open_case(bare).written_times()


def test_missing_and_broken_fields_are_named(written, tmp_path):
    case_dir = tmp_path / "broken"
    shutil.copytree(written[0], case_dir)
    case = open_case(case_dir)
    with pytest.raises(CaseError) as error:
        case.cell_field("0.1", "nothere")
    assert error.value.field == "nothere" and error.value.path == case_dir / "0.1" / "nothere"
    assert "field 'nothere' missing at time 0.1" in str(error.value)

    short = case_dir / "0.1" / "alphap"
    write_cell_field(case_dir, "0.1", "alphap", np.zeros(NY * NZ - 1))
    with pytest.raises(CaseError, match="29 values, the mesh 30 cells"):
        case.cell_field("0.1", "alphap")
    short.write_text("FoamFile { version 2.0; format ascii; class volScalarField; object alphap; }\n"
                     "internalField nonuniform List<scalar> 3(1 2;\n")  # fmt: skip
    with pytest.raises(CaseError, match="field 'alphap' unreadable") as error:
        case.cell_field("0.1", "alphap")
    assert error.value.path == short

    (case_dir / "0.4" / "lagrangian" / "cloud" / "nParticle").unlink()
    with pytest.raises(CaseError, match="'alphap' missing at time 0.4.*lacks nParticle"):
        case.snapshot("0.4")
    with pytest.raises(CaseError, match="'alphap' missing at time 0.4"):
        case.check_inputs(["0.1", "0.4"])
    (case_dir / "0.25" / "lagrangian" / "cloud" / "positions").unlink()
    with pytest.raises(CaseError, match="'Up' missing at time 0.25.*lacks positions"):
        case.check_inputs(["0.25"])
    (case_dir / "0.1" / "U").unlink()
    with pytest.raises(CaseError, match="field 'U' missing at time 0.1"):
        case.check_inputs(["0.1"])

    d = case_dir / "0.1" / "lagrangian" / "cloud" / "d"
    d.write_text("FoamFile { version 2.0; format ascii; class scalarField; object d; }\n"
                 f"{N_PARCELS - 1}\n(\n" + "6e-05\n" * (N_PARCELS - 1) + ")\n")  # fmt: skip
    with pytest.raises(CaseError, match="entries"):
        case.parcels("0.1")
    with pytest.raises(CaseError, match="no time folder '0.7'"):
        case.time_dir("0.7")


def test_broken_positions_give_one_quiet_error(written, tmp_path, capfd):
    case_dir = tmp_path / "bad_positions"
    shutil.copytree(written[0], case_dir)
    positions = case_dir / "0.1" / "lagrangian" / "cloud" / "positions"
    positions.write_text("FoamFile { version 2.0; format ascii; class Cloud<x>; object positions; }\n"
                         f"{N_PARCELS}\n(\n(0.1 0.2 garbage) 3\n)\n")  # fmt: skip
    capfd.readouterr()
    with pytest.raises(CaseError, match="parcel positions unreadable") as error:
        open_case(case_dir).parcels("0.1")
    assert error.value.path == positions and "\n" not in str(error.value)
    assert capfd.readouterr().err == ""  # VTK's own messages are caught, not printed
