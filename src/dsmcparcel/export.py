"""``dsmcparcel export``: the cluster analysis as cell fields that ParaView opens.

For every analysed time of a case (those ``dsmcparcel report`` analyses:
the complete written times, 0 only with ``--with-zero``) one VTU file,
written through meshio, and a ParaView collection (``.pvd``) listing them
with their times, in ``CASE/postProcessing/export/``::

    <case>.pvd              open this one: the times in order
    <case>_<time>.vtu       one per time: the box's hexahedral cells, in OpenFOAM's cell order

Cell fields of each VTU file:

* ``alphap``: the solid fraction (read, or derived as the report derives it);
* ``clusterLabel``: the cluster a cell belongs to, 0 outside clusters; the
  labels are those of the ``clusters`` (2D) or ``regions`` (3D: the
  connected 3D clusters) of the same time in the report's ``report.json``;
* ``clusterShape``: that cluster's shape, 0 none, 1 V, 2 inverse V, 3 other;
* 3D only, ``sectionShape``: the shape of the cluster of the cell's own y-z
  section (the sections give V and inverse V and d_cl as in 2D);
* ``Up`` and ``U``: the particle and gas velocities (Up NaN in empty cells);
* ``alphapFiltered`` and ``UFiltered``: the coupling filter's fields, at each
  time that holds them (a case that selects a filter writes them).

The times are the .pvd's (meshio's VTU writer keeps no field data); each
file's name holds its time folder's name too.  The clusters come from the
report's own analysis (:func:`dsmcparcel.report.snapshot_clusters`), so the
labels are the report's when both are given the same ``--threshold-factor``
or ``--threshold``, ``--min-cells`` and ``--connectivity``.

VTU files with a collection rather than XDMF: ParaView and pyvista open the
``.pvd`` as a time series, meshio reads each file back, and nothing beyond
meshio's own dependencies is needed (meshio's XDMF keeps its data in HDF5
through h5py).  A separate command rather than a report option: the export
reads, analyses and writes one time at a time, where the report holds
everything until it writes, and it needs no figures.

Nothing is written until every time of every case given is read and
written into a temporary folder inside its case, and these then replace
the ``postProcessing/export/`` folders: a bad input (not a case, no
complete written time, a missing or unreadable field) leaves every case
as it was.
"""

from __future__ import annotations

import argparse
import os
import shutil
import tempfile
import xml.etree.ElementTree as ElementTree
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import meshio
import numpy as np

from .cliargs import add_cluster_arguments, cluster_options
from .clusters import ClusterOptions, SnapshotClusters
from .io import Case, CaseError, Grid, open_case

__all__ = ["EXPORT_DIR", "FILTERED_FIELDS", "SHAPE_CODES", "ExportOptions", "add_parser", "box_cells",
           "cluster_fields", "export_case", "export_cases"]

EXPORT_DIR = Path("postProcessing") / "export"

#: clusterShape and sectionShape: 0 where a cell is in no cluster
SHAPE_CODES = {"V": 1, "inverse-V": 2, "other": 3}

#: The coupling filter's cell fields, exported at the times that hold them
FILTERED_FIELDS = ("alphapFiltered", "UFiltered")


@dataclass(frozen=True)
class ExportOptions:
    clusters: ClusterOptions = ClusterOptions()
    with_zero: bool = False  # include the initial time 0


def box_cells(grid: Grid) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The box as hexahedra: the points (n_points, 3), each cell's eight corners in VTK's
    order (n_cells, 8), cell c being OpenFOAM's cell c, and the flat grid index of each cell
    (so a field on the grid, flattened, is ``values[order]`` in cell order)."""
    nx, ny, nz = grid.nx, grid.ny, grid.nz
    x = grid.x0 + np.arange(nx + 1) * grid.dx
    y = grid.y0 + np.arange(ny + 1) * grid.dy
    z = grid.z0 + np.arange(nz + 1) * grid.dz
    zz, yy, xx = np.meshgrid(z, y, x, indexing="ij")
    points = np.column_stack([xx.ravel(), yy.ravel(), zz.ravel()])

    def point(i: np.ndarray, j: np.ndarray, k: np.ndarray) -> np.ndarray:
        return (k * (ny + 1) + j) * (nx + 1) + i

    where = np.unravel_index(np.arange(grid.n_cells), grid.shape)
    iz, iy = where[0], where[1]
    ix = where[2] if grid.is_3d else np.zeros_like(iz)
    corners = np.column_stack([
        point(ix, iy, iz), point(ix + 1, iy, iz), point(ix + 1, iy + 1, iz), point(ix, iy + 1, iz),
        point(ix, iy, iz + 1), point(ix + 1, iy, iz + 1), point(ix + 1, iy + 1, iz + 1), point(ix, iy + 1, iz + 1),
    ])  # fmt: skip
    order = np.empty(grid.n_cells, dtype=np.int64)
    order[np.asarray(grid.cell_index).ravel()] = np.arange(grid.n_cells)
    return points, corners[order], order


def cluster_fields(found: SnapshotClusters, shape: tuple[int, ...]) -> dict[str, np.ndarray]:
    """clusterLabel and clusterShape on the grid ``shape`` (and sectionShape in 3D) of one
    snapshot's clusters: in 2D its clusters, in 3D its regions."""
    label = np.zeros(shape, dtype=np.int32)
    kind = np.zeros(shape, dtype=np.int32)
    for cluster in found.regions if found.is_3d else found.clusters:
        label[cluster.cells] = cluster.label
        kind[cluster.cells] = SHAPE_CODES[cluster.shape]
    fields = {"clusterLabel": label, "clusterShape": kind}
    if found.is_3d:
        section = np.zeros(shape, dtype=np.int32)
        for cluster in found.clusters:
            iz, iy = cluster.cells
            section[iz, iy, cluster.slice_x] = SHAPE_CODES[cluster.shape]
        fields["sectionShape"] = section
    return fields


def _analysed_times(case: Case, with_zero: bool) -> list[str]:
    """The report's times, or a CaseError that names the incomplete ones when none is complete."""
    try:
        times = case.written_times(with_zero=with_zero)
    except CaseError:
        names = ", ".join(case.incomplete_times)
        skipped = f"; incomplete (cut off while writing), skipped: {names}" if names else ""
        raise CaseError(case.path, f"no complete written time after the initial time 0{skipped}") from None
    case.check_inputs(times)
    return times


def _collection(entries: list[tuple[float, str]]) -> ElementTree.ElementTree:
    root = ElementTree.Element("VTKFile", type="Collection", version="1.0", byte_order="LittleEndian")
    collection = ElementTree.SubElement(root, "Collection")
    for time, name in entries:
        ElementTree.SubElement(collection, "DataSet", timestep=repr(time), part="0", file=name)
    ElementTree.indent(root)
    return ElementTree.ElementTree(root)


def _write_series(case: Case, times: list[str], options: ExportOptions, folder: Path) -> None:
    """Every time of ``times`` as a VTU file in ``folder``, and the .pvd listing them."""
    from .report import snapshot_clusters

    grid = case.grid
    points, corners, order = box_cells(grid)
    entries = []
    for tname in times:
        snapshot = case.snapshot(tname)
        found = snapshot_clusters(snapshot, grid, time=snapshot.time, options=options.clusters)
        on_grid: dict[str, np.ndarray] = {"alphap": snapshot.alphap, **cluster_fields(found, grid.shape),
                                          "Up": snapshot.Up, "U": snapshot.U}
        for name in FILTERED_FIELDS:
            if case.has_field(tname, name):
                on_grid[name] = case.cell_field(tname, name)
        cell_data = {name: [values.reshape(grid.n_cells, *values.shape[len(grid.shape):])[order]]
                     for name, values in on_grid.items()}
        file_name = f"{case.name}_{tname}.vtu"
        mesh = meshio.Mesh(points, [("hexahedron", corners)], cell_data=cell_data)
        meshio.write(folder / file_name, mesh, file_format="vtu", binary=True)
        entries.append((snapshot.time, file_name))
    _collection(entries).write(folder / f"{case.name}.pvd", encoding="utf-8", xml_declaration=True)


def export_cases(paths: Sequence[os.PathLike[str] | str], options: ExportOptions = ExportOptions(),
                 say: Callable[[str], None] = print) -> list[Path]:
    """Write each case's analysed times as VTU files and their ``.pvd`` into its
    postProcessing/export/ (replacing what is there); returns the ``.pvd`` files.

    Every case is checked, then read and written into a temporary folder of
    its own, and only when all are written do they replace the export folders:
    a bad input in any case leaves every case as it was.
    """
    cases = [open_case(path) for path in paths]
    series = [(case, _analysed_times(case, options.with_zero)) for case in cases]
    scratches: list[Path] = []
    try:
        for case, times in series:
            if case.incomplete_note:
                say(case.incomplete_note)
            scratches.append(Path(tempfile.mkdtemp(prefix=".dsmcparcel-export-", dir=case.path)))
            _write_series(case, times, options, scratches[-1])
        written = []
        for case, scratch in zip(cases, scratches, strict=True):
            final = case.path / EXPORT_DIR
            final.parent.mkdir(parents=True, exist_ok=True)
            if final.exists():
                shutil.rmtree(final)
            os.replace(scratch, final)
            written.append(final / f"{case.name}.pvd")
        return written
    finally:
        for scratch in scratches:
            shutil.rmtree(scratch, ignore_errors=True)


def export_case(path: os.PathLike[str] | str, options: ExportOptions = ExportOptions()) -> Path:
    """:func:`export_cases` of one case; returns its ``.pvd``."""
    return export_cases([path], options)[0]


# ----- the command line -----------------------------------------------------------


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "export",
        help="the cluster analysis as VTU cell fields and a .pvd time series for ParaView",
        description="Write each analysed time of each case (as dsmcparcel report analyses them) as a VTU file "
        "through meshio, and a .pvd listing them, into CASE/postProcessing/export/: alphap, clusterLabel and "
        "clusterShape (0 none, 1 V, 2 inverse V, 3 other; in 3D the connected clusters', with sectionShape "
        "of the y-z sections), Up, U, and alphapFiltered and UFiltered where the case wrote them. "
        "Open CASE/postProcessing/export/CASE.pvd in ParaView.",
    )
    parser.add_argument("cases", nargs="+", metavar="CASE", help="case directories")
    add_cluster_arguments(parser, "clusters (as dsmcparcel report takes them)")
    parser.add_argument("--with-zero", action="store_true", help="include the initial time 0")
    parser.set_defaults(run=run_export)


def run_export(args: argparse.Namespace) -> int:
    options = ExportOptions(
        clusters=cluster_options(args),
        with_zero=args.with_zero,
    )
    for pvd in export_cases(args.cases, options):
        print(pvd)
    return 0
