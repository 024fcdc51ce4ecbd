"""``dsmcparcel export``: the analysis as VTU cell fields with a .pvd, read back with meshio
and pyvista, on real 2D and 3D case directories holding planted clusters; the labels are
those of the report's cluster table (report.json) and of the clusters planted. Bad input:
one line, a non-zero exit, nothing written."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import meshio
import numpy as np
import pytest
import pyvista as pv

from _synthetic import (
    GAS_VELOCITY, INVERSE_V_VELOCITY, NY, NZ, OTHER_VELOCITY, V_VELOCITY, _header, paint, planted_scene, v_cells,
    write_cell_field, write_cluster_case,
)  # fmt: skip
from dsmcparcel.cli import main
from dsmcparcel.export import EXPORT_DIR, SHAPE_CODES
from dsmcparcel.mesh import run_block_mesh
from dsmcparcel.report import REPORT_DIR
from dsmcparcel.writes import mark_complete

pytestmark = pytest.mark.skipif(shutil.which("blockMesh") is None, reason="needs OpenFOAM's blockMesh")

TIMES = ("0.1", "0.2", "0.3")
WIDTH, HEIGHT = 0.24, 0.16  # the cluster case's box (tests/_synthetic.write_cluster_case)


def _state(folder: Path) -> dict[str, tuple[int, int]]:
    return {str(p.relative_to(folder)): (p.stat().st_size, p.stat().st_mtime_ns) for p in folder.rglob("*")}


def _read_series(case: Path) -> tuple[list[float], list[dict[str, np.ndarray]], list[dict[str, np.ndarray]]]:
    """The export of ``case`` through pyvista's .pvd reader and through meshio, file by file:
    the times, and each time's cell fields by each reader (pyvista's with the cell centres)."""
    reader = pv.PVDReader(str(case / EXPORT_DIR / f"{case.name}.pvd"))
    times = [float(t) for t in reader.time_values]
    by_pyvista, by_meshio = [], []
    for index, dataset in enumerate(reader.datasets):
        reader.set_active_time_point(index)
        mesh = reader.read()[0]
        fields = {name: np.asarray(mesh.cell_data[name]) for name in mesh.cell_data.keys()}
        fields["centres"] = np.asarray(mesh.cell_centers().points, dtype=np.float64)
        fields["volumes"] = np.asarray(mesh.compute_cell_sizes()["Volume"])
        by_pyvista.append(fields)
        read = meshio.read(case / EXPORT_DIR / dataset.path)
        assert [block.type for block in read.cells] == ["hexahedron"]
        by_meshio.append({name: values[0] for name, values in read.cell_data.items()})
    return times, by_pyvista, by_meshio


def _check_labels_against_table(fields: dict[str, np.ndarray], table: list[dict]) -> None:
    """Every cluster of the report's table has its label on exactly its n_cells cells, with its
    shape's code, and every other cell is 0."""
    labels, shapes = fields["clusterLabel"], fields["clusterShape"]
    assert sorted(set(np.unique(labels)) - {0}) == sorted(c["label"] for c in table)
    for cluster in table:
        cells = labels == cluster["label"]
        assert int(cells.sum()) == cluster["n_cells"]
        assert set(np.unique(shapes[cells])) == {SHAPE_CODES[cluster["shape"]]}
    assert np.all(shapes[labels == 0] == 0)


# ----- 2D ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def exported_2d(tmp_path_factory):
    """The planted cluster scene at three times, the coupling filter's fields at the last two,
    reported and exported."""
    case = write_cluster_case(tmp_path_factory.mktemp("export") / "d61um")
    field, _ = planted_scene()
    for k, time in enumerate(TIMES[1:], start=1):
        write_cell_field(case, time, "alphapFiltered", (0.5 * field + 0.001 * k).ravel())
        write_cell_field(case, time, "UFiltered", np.tile([0.0, 0.01 * k, GAS_VELOCITY], (NY * NZ, 1)))
    assert main(["report", str(case), "--no-progress"]) == 0
    assert main(["export", str(case)]) == 0
    return case


def test_2d_export_holds_the_fields_and_the_report_s_clusters(exported_2d, capsys):
    case = exported_2d
    assert main(["export", str(case)]) == 0  # again: replaces the folder
    assert capsys.readouterr().out.strip() == str(case / EXPORT_DIR / f"{case.name}.pvd")
    assert sorted(p.name for p in (case / EXPORT_DIR).iterdir()) == sorted(
        [f"{case.name}.pvd"] + [f"{case.name}_{t}.vtu" for t in TIMES])
    times, by_pyvista, by_meshio = _read_series(case)
    assert times == [0.1, 0.2, 0.3]
    report = json.loads((case / REPORT_DIR / "report.json").read_text())
    field, expected = planted_scene()
    dy, dz = WIDTH / NY, HEIGHT / NZ
    for k, (row, seen, read) in enumerate(zip(report["times"], by_pyvista, by_meshio, strict=True)):
        assert row["time"] == times[k]
        filtered = {"alphapFiltered", "UFiltered"} if k else set()
        assert set(read) == {"alphap", "clusterLabel", "clusterShape", "Up", "U"} | filtered
        assert set(seen) - {"centres", "volumes"} == set(read)
        # VTK's corner order: every hexahedron turned the right way round
        np.testing.assert_allclose(seen["volumes"], dy * dz * WIDTH / NY, rtol=1e-12)
        for name in read:  # both readers read the same numbers
            np.testing.assert_array_equal(seen[name], read[name])
        # cell c is OpenFOAM's cell c: blockMesh numbers the 1 x NY x NZ block y fastest
        iy = np.floor(seen["centres"][:, 1] / dy).astype(int)
        iz = np.floor(seen["centres"][:, 2] / dz).astype(int)
        np.testing.assert_array_equal(iy + NY * iz, np.arange(NY * NZ))
        np.testing.assert_array_equal(read["alphap"], field[iz, iy])
        if filtered:
            np.testing.assert_array_equal(read["alphapFiltered"], 0.5 * field[iz, iy] + 0.001 * k)
            np.testing.assert_array_equal(read["UFiltered"][:, 1], np.full(NY * NZ, 0.01 * k))
        np.testing.assert_array_equal(read["U"], np.tile([0.0, 0.0, GAS_VELOCITY], (NY * NZ, 1)))
        _check_labels_against_table(read, row["clusters"])
        grid_labels = np.zeros((NZ, NY), dtype=int)
        grid_labels[iz, iy] = read["clusterLabel"]
        grid_shapes = np.zeros((NZ, NY), dtype=int)
        grid_shapes[iz, iy] = read["clusterShape"]
        up_z = np.zeros((NZ, NY))
        up_z[iz, iy] = read["Up"][:, 2]
        # the planted clusters: one label each, their shape, their velocity; the speck none
        seen_labels = set()
        for planted in expected:
            wrapped = tuple(np.array([(z % NZ, y % NY) for z, y in planted["cells"]]).T)
            assert len(set(grid_labels[wrapped])) == 1 and grid_labels[wrapped][0] > 0
            seen_labels.add(int(grid_labels[wrapped][0]))
            assert set(grid_shapes[wrapped]) == {SHAPE_CODES[planted["shape"]]}
            velocity = {"V": V_VELOCITY, "inverse-V": INVERSE_V_VELOCITY}.get(planted["shape"], OTHER_VELOCITY)
            assert set(up_z[wrapped]) == {velocity}
        assert len(seen_labels) == len(expected) == len(row["clusters"])
        assert grid_labels[35, 5] == grid_labels[35, 6] == 0


def test_the_cells_follow_openfoam_s_numbering_whatever_it_is():
    """A grid whose cells are numbered in a random order (as gmsh or renumberMesh leave
    them): VTU cell c is the hexahedron of the grid position that OpenFOAM's cell c holds."""
    from dsmcparcel.export import box_cells
    from dsmcparcel.io import Grid

    nz, ny, nx = 5, 6, 3
    cell_index = np.random.default_rng(5).permutation(nx * ny * nz).reshape(nz, ny, nx)
    grid = Grid(ny, nz, 0.1, -0.2, 0.6, 1.0, 0.3, cell_index, nx=nx, x0=0.05)
    points, corners, order = box_cells(grid)
    centres = points[corners].mean(axis=1)
    iz, iy, ix = np.unravel_index(order, grid.shape)
    np.testing.assert_array_equal(cell_index[iz, iy, ix], np.arange(grid.n_cells))
    np.testing.assert_allclose(centres, np.column_stack([grid.x_centres[ix], grid.y_centres[iy],
                                                         grid.z_centres[iz]]), rtol=0, atol=1e-12)
    volumes = pv.UnstructuredGrid({pv.CellType.HEXAHEDRON: corners}, points).compute_cell_sizes()["Volume"]
    np.testing.assert_allclose(volumes, grid.cell_volume, rtol=1e-12)


# ----- 3D ---------------------------------------------------------------------------

NX3, NY3, NZ3 = 4, 24, 20
DEPTH3, WIDTH3, HEIGHT3 = 0.04, 0.24, 0.2


def write_case_3d(case: Path) -> tuple[np.ndarray, dict[str, list[tuple[int, int, int]]]]:
    """A triply periodic NX3 x NY3 x NZ3 blockMesh box holding a V through every x slice, an
    inverse V through slices 1 and 2 and a blob in slice 3, at TIMES, with the filter's fields;
    returns the (nz, ny, nx) field and the planted cells."""
    (case / "system").mkdir(parents=True)
    (case / "constant").mkdir()
    (case / "system" / "controlDict").write_text(
        _header("dictionary", "controlDict", "system")
        + "application dsmcParcelFoam;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\nendTime 1;\n"
        "deltaT 0.001;\nwriteControl adjustable;\nwriteInterval 0.1;\nwriteFormat ascii;\nwritePrecision 17;\n")
    (case / "system" / "fvSchemes").write_text(_header("dictionary", "fvSchemes", "system"))
    (case / "system" / "fvSolution").write_text(_header("dictionary", "fvSolution", "system"))
    x, y, z = DEPTH3, WIDTH3, HEIGHT3
    (case / "system" / "blockMeshDict").write_text(
        _header("dictionary", "blockMeshDict", "system") + "scale 1;\n"
        f"vertices ( (0 0 0) ({x} 0 0) ({x} {y} 0) (0 {y} 0) (0 0 {z}) ({x} 0 {z}) ({x} {y} {z}) (0 {y} {z}) );\n"
        f"blocks ( hex (0 1 2 3 4 5 6 7) ({NX3} {NY3} {NZ3}) simpleGrading (1 1 1) );\n"
        "boundary (\n"
        "  front  { type cyclic; neighbourPatch back; faces ((0 4 7 3)); }\n"
        "  back   { type cyclic; neighbourPatch front; faces ((1 2 6 5)); }\n"
        "  left   { type cyclic; neighbourPatch right; faces ((0 1 5 4)); }\n"
        "  right  { type cyclic; neighbourPatch left; faces ((3 7 6 2)); }\n"
        "  bottom { type cyclic; neighbourPatch top; faces ((0 3 2 1)); }\n"
        "  top    { type cyclic; neighbourPatch bottom; faces ((4 5 6 7)); }\n);\n")
    run_block_mesh(case)
    v = [(iz, iy, ix) for iz, iy in v_cells(3, 8, 6) for ix in range(NX3)]
    inverse_v = [(iz, iy, ix) for iz, iy in v_cells(17, 18, 5, inverted=True) for ix in (1, 2)]
    blob = [(iz, iy, 3) for iz in range(8, 11) for iy in range(18, 21)]
    planted = {"V": v, "inverse-V": inverse_v, "other": blob}
    field = np.stack([paint((NZ3, NY3), []) for _ in range(NX3)], axis=-1)
    for cells in planted.values():
        for iz, iy, ix in cells:
            field[iz % NZ3, iy % NY3, ix] = 0.05
    n = NX3 * NY3 * NZ3
    # blockMesh numbers the cells x fastest, then y, then z: the (nz, ny, nx) field ravelled
    for k, time in enumerate(TIMES):
        write_cell_field(case, time, "alphap", field.ravel())
        write_cell_field(case, time, "alphac", 1.0 - field.ravel())
        write_cell_field(case, time, "U", np.tile([0.0, 0.0, GAS_VELOCITY], (n, 1)))
        write_cell_field(case, time, "Up", np.tile([0.0, 0.0, OTHER_VELOCITY], (n, 1)))
        write_cell_field(case, time, "alphapFiltered", np.full(n, 0.01 + k))
        write_cell_field(case, time, "UFiltered", np.tile([0.0, 0.0, 0.5 + k], (n, 1)))
    return field, planted


def test_3d_export_labels_the_connected_clusters(tmp_path):
    case = tmp_path / "box3d"
    field, planted = write_case_3d(case)
    assert main(["report", str(case), "--no-progress"]) == 0
    assert main(["export", str(case)]) == 0
    report = json.loads((case / REPORT_DIR / "report.json").read_text())
    assert report["dimensions"] == 3
    times, by_pyvista, by_meshio = _read_series(case)
    assert times == [0.1, 0.2, 0.3]
    for k, (row, seen, read) in enumerate(zip(report["times"], by_pyvista, by_meshio, strict=True)):
        assert set(read) == {"alphap", "clusterLabel", "clusterShape", "sectionShape", "Up", "U", "alphapFiltered",
                             "UFiltered"}
        for name in read:
            np.testing.assert_array_equal(seen[name], read[name])
        np.testing.assert_allclose(seen["volumes"], DEPTH3 * WIDTH3 * HEIGHT3 / (NX3 * NY3 * NZ3), rtol=1e-12)
        ix = np.floor(seen["centres"][:, 0] / (DEPTH3 / NX3)).astype(int)
        iy = np.floor(seen["centres"][:, 1] / (WIDTH3 / NY3)).astype(int)
        iz = np.floor(seen["centres"][:, 2] / (HEIGHT3 / NZ3)).astype(int)
        np.testing.assert_array_equal(ix + NX3 * (iy + NY3 * iz), np.arange(NX3 * NY3 * NZ3))
        np.testing.assert_array_equal(read["alphap"], field[iz, iy, ix])
        np.testing.assert_array_equal(read["alphapFiltered"], np.full(len(ix), 0.01 + k))
        assert len(row["regions"]) == 3
        _check_labels_against_table(read, row["regions"])
        labels = np.zeros(field.shape, dtype=int)
        labels[iz, iy, ix] = read["clusterLabel"]
        shapes = np.zeros(field.shape, dtype=int)
        shapes[iz, iy, ix] = read["clusterShape"]
        sections = np.zeros(field.shape, dtype=int)
        sections[iz, iy, ix] = read["sectionShape"]
        for shape, cells in planted.items():
            where = tuple(np.array([(z % NZ3, y % NY3, x) for z, y, x in cells]).T)
            assert len(set(labels[where])) == 1 and labels[where][0] > 0
            assert set(shapes[where]) == {SHAPE_CODES[shape]}
            # each y-z section of a planted V or inverse V is one too; the 3 x 3 blob is "other"
            assert set(sections[where]) == {SHAPE_CODES[shape]}
        assert np.all(labels[field < 0.05] == 0)


# ----- bad input ------------------------------------------------------------------


def _fails(args: list[str], capsys, *expected: str) -> None:
    assert main(["export", *args]) == 1
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1, captured.err
    assert lines[0].startswith("dsmcparcel: error: ")
    for text in expected:
        assert text in lines[0], lines[0]
    assert captured.out == ""


def test_not_a_case_is_refused(tmp_path, capsys):
    folder = tmp_path / "plain"
    folder.mkdir()
    (folder / "notes.txt").write_text("hello")
    before = _state(folder)
    _fails([str(folder)], capsys, str(folder), "not an OpenFOAM case")
    assert _state(folder) == before


def test_a_case_with_no_complete_time_is_refused(exported_2d, tmp_path, capsys):
    """The times after 0 carry no writeComplete marker while 0 does: each was cut off."""
    case = tmp_path / "cut"
    shutil.copytree(exported_2d, case, ignore=shutil.ignore_patterns("postProcessing"))
    write_cell_field(case, "0", "U", (0.0, 0.0, GAS_VELOCITY))
    mark_complete(case / "0")
    before = _state(case)
    _fails([str(case)], capsys, str(case), "no complete written time", "0.1, 0.2, 0.3")
    assert _state(case) == before


def test_an_unreadable_last_time_leaves_every_case_as_it_was(exported_2d, tmp_path, capsys):
    """The bad field is found only when its time is read, after the good case and the bad
    case's first times were written (into temporary folders, removed)."""
    good, bad = tmp_path / "good", tmp_path / "bad"
    for case in (good, bad):
        shutil.copytree(exported_2d, case, ignore=shutil.ignore_patterns("postProcessing"))
    (bad / "0.3" / "alphap").write_text("FoamFile { class volScalarField; }\ninternalField nonuniform 3(1;\n")
    before = _state(good), _state(bad)
    _fails([str(good), str(bad)], capsys, str(bad / "0.3" / "alphap"), "unreadable")
    assert (_state(good), _state(bad)) == before
