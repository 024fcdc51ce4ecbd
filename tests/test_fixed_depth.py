"""A 2D box whose depth is fixed in metres: refining the grid keeps the
particles a parcel stands for (Eq. 16's alpha), and the case writer, its
refusals and read_riser_parameters all use the depth."""

from __future__ import annotations

import dataclasses
import math
import subprocess
import sys

import numpy as np
import pytest
from foamlib import FoamFile

from dsmcparcel.initcloud import write_initial_cloud
from dsmcparcel.mesh import run_block_mesh
from dsmcparcel.riser import PRESETS, RiserParameters, read_riser_parameters, write_riser_case

HALF_BOX = dict(width=0.1, height=0.125)


def particles_per_parcel(params: RiserParameters) -> float:
    """Eq. 16's alpha from first principles: particles in the box over parcels."""
    depth = params.depth if params.depth is not None else params.width / params.ny
    volume = depth * params.width * params.height
    return params.solid_fraction * volume / (math.pi / 6 * params.diameter**3) / params.parcels


@pytest.mark.parametrize("cells", [40, 80, 160])
def test_a_fixed_depth_keeps_the_particles_per_parcel(cells: int) -> None:
    params = dataclasses.replace(PRESETS["tutorial"], **HALF_BOX, ny=cells, nz=cells, depth=2.5e-3,
                                 parcels=25 * cells * cells)
    assert params.box.dx == pytest.approx(2.5e-3, rel=1e-15)
    assert params.particles_per_parcel == pytest.approx(particles_per_parcel(params), rel=1e-12)
    # 25 parcels a cell at 2.5 mm depth: the particles a parcel stands for scale with the cell's area only
    reference = dataclasses.replace(params, ny=40, nz=40, parcels=25 * 40 * 40)
    assert params.particles_per_parcel == pytest.approx(reference.particles_per_parcel * (40 / cells) ** 2,
                                                        rel=1e-12)


def test_one_cell_deep_at_160_cells_is_refused_and_a_fixed_depth_accepted() -> None:
    base = dict(**HALF_BOX, ny=160, nz=160, parcels=25 * 160 * 160)
    with pytest.raises(ValueError, match="fewer than one"):
        dataclasses.replace(PRESETS["tutorial"], **base)  # 0.625 mm deep: 0.4 particles a parcel
    params = dataclasses.replace(PRESETS["tutorial"], **base, depth=2.5e-3)
    assert params.particles_per_parcel == pytest.approx(1.62, rel=0.01)


def test_the_depth_is_written_and_read_back(tmp_path) -> None:
    params = dataclasses.replace(PRESETS["tutorial"], **HALF_BOX, ny=80, nz=80, depth=2.5e-3,
                                 parcels=8 * 80 * 80, end_time=0.01, write_interval=0.01,
                                 fluctuation_velocity=0.02)
    case = write_riser_case(tmp_path / "case", params, generate=False)
    assert read_riser_parameters(case) == params
    points = (case / "system" / "blockMeshDict").read_text()
    assert "0.0025" in points
    # one cell deep by default: the depth is not a parameter then
    default = dataclasses.replace(params, depth=None, parcels=1000)
    case = write_riser_case(tmp_path / "default", default, generate=False)
    assert read_riser_parameters(case).depth is None


def test_the_mesh_and_parcels_use_the_depth(tmp_path) -> None:
    params = dataclasses.replace(PRESETS["tutorial"], **HALF_BOX, ny=20, nz=20, depth=4e-3, parcels=4000,
                                 end_time=0.01, write_interval=0.01)
    case = write_riser_case(tmp_path / "case", params, generate=False)
    with FoamFile(case / "system" / "controlDict") as control:
        control["writeFormat"] = "ascii"  # positions read back as text
    run_block_mesh(case)
    write_initial_cloud(case)
    from dsmcparcel.cloudcase import parcel_positions
    from dsmcparcel.lagrangian import read_parcel_field

    positions = parcel_positions(case, "0")
    assert len(positions) == params.parcels
    assert np.allclose(positions[:, 0], 2e-3, rtol=0, atol=1e-12)  # the middle of the 4 mm layer
    n_particle = read_parcel_field(case, "0", "nParticle")
    assert n_particle == pytest.approx(np.full(len(n_particle), params.particles_per_parcel), rel=1e-9)


def test_the_case_command_takes_a_2d_depth(tmp_path) -> None:
    target = tmp_path / "fine"
    done = subprocess.run([sys.executable, "-m", "dsmcparcel.cli", "case", "tutorial", str(target),
                           "--ny", "160", "--nz", "160", "--width", "0.1", "--height", "0.125",
                           "--parcels", "204800", "--depth", "0.0025", "--dictionaries-only"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert read_riser_parameters(target).depth == pytest.approx(2.5e-3, rel=1e-12)
