"""dsmcParcelFoam on the triply periodic 3D riser: real coupled runs.

The box is the 2D tests' 10 x 10 cells (tests/test_riser.py) made 4 cells
deep in x, with a cyclic front/back pair in place of the empty one.
"""

from __future__ import annotations

import shutil
import time

import numpy as np
import pytest
from foamlib import FoamFile

from conftest import assert_restart_continues, mixture_weight, momentum_balance, read_riser, report, run_foam
from dsmcparcel.cloudcase import parcel_positions
from dsmcparcel.initcloud import write_initial_cloud
from dsmcparcel.lagrangian import read_parcel_field
from dsmcparcel.mesh import run_block_mesh
from dsmcparcel.physics import STANDARD_GRAVITY
from dsmcparcel.riser import TANAKA_FORCES, write_riser_case
from test_riser import small_riser

NX = 4


def riser_3d(**overrides):
    """small_riser 4 cells deep: 400 cells, 60 parcels a cell as in 2D."""
    settings = dict(nx=NX, parcels=24000)
    settings.update(overrides)
    return small_riser(**settings)


def in_equilibrium(**overrides):
    """The particles start at the gas velocity less the terminal velocity:
    the uniform suspension's state from the first step.  Started from rest
    instead, the approach to it leaves (0.597 - v_t) exp(-t/tau_R), 1.5 % of
    v_t at 5 tau_R, while the noise of random positions has begun to
    cluster the suspension (slip 2.2 % above v_t at 0.15 s in 3D, growing)."""
    params = riser_3d(**overrides)
    gas = params.superficial_velocity / (1 - params.solid_fraction)
    return riser_3d(mean_particle_velocity=gas - params.terminal_velocity, **overrides)


@pytest.fixture(scope="module")
def uniform_3d(tmp_path_factory):
    params = in_equilibrium(end_time=0.06, write_interval=0.06)
    case = tmp_path_factory.mktemp("riser3d") / "uniform"
    write_riser_case(case, params)
    result = run_foam(case, "dsmcParcelFoam", timeout=600)
    return case, params, read_riser(case), result


def test_the_box_is_triply_periodic(uniform_3d):
    case = uniform_3d[0]
    patches = dict(FoamFile(case / "constant" / "polyMesh" / "boundary")[None])
    assert {name: patches[name]["type"] for name in patches} == {
        name: "cyclic" for name in ("left", "right", "bottom", "top", "front", "back")}
    assert patches["front"]["nFaces"] == 10 * 10 and patches["left"]["nFaces"] == NX * 10
    assert "empty" not in (case / "0" / "U").read_text()


def test_3d_driving_gradient_carries_the_mixture_weight(uniform_3d):
    case, params, data, result = uniform_3d
    weight = mixture_weight(params)
    late = data["time"] > params.terminal_velocity / STANDARD_GRAVITY
    measured = -data["dpdz"][late].mean()
    error = abs(measured - weight) / weight
    report("3D riser mixture weight", error, result.wall_time, measured=measured, exact=weight)
    assert error < 0.01
    np.testing.assert_allclose(data["Us"], params.superficial_velocity, rtol=1e-6)
    assert np.all(data["parcels"] == params.parcels)


def test_3d_slip_is_the_terminal_velocity(uniform_3d):
    """Started at the uniform state's slip: a drag, buoyancy or coupling
    error drifts it within a relaxation time (tau_R = 0.019 s), and the
    window is the last two of the run's three."""
    case, params, data, result = uniform_3d
    late = data["time"] > params.terminal_velocity / STANDARD_GRAVITY
    slip = -data["slip"][late]
    error = abs(slip.mean() - params.terminal_velocity) / params.terminal_velocity
    report("3D riser slip", error, result.wall_time, slip=slip.mean(), terminal=params.terminal_velocity,
           drift=slip.max() - slip.min())
    assert error < 0.02


def test_3d_momentum_balance_every_step(tmp_path):
    """Every force of Tanaka et al., the torque and momentum-conserving collisions, in 3D."""
    params = riser_3d(solid_fraction=0.004, fluctuation_velocity=0.05, end_time=0.05, write_interval=0.05,
                      forces=TANAKA_FORCES, torque_model="viscousTorque", collision_model="noTimeCounter")
    write_riser_case(tmp_path, params)
    result = run_foam(tmp_path, "dsmcParcelFoam", timeout=600)
    data = read_riser(tmp_path)
    residual, rate_max = momentum_balance(params, data)
    report("3D riser momentum balance", residual.max(), result.wall_time, rms=np.sqrt(np.mean(residual**2)))
    assert rate_max > 1
    assert residual.max() < 1e-4
    assert np.all(data["parcels"] == params.parcels)


def test_parcels_cross_all_three_cyclic_pairs_exactly(tmp_path):
    """Weight alone, no drag: each parcel keeps its x and y velocity and
    falls freely in z, so where it ends is known exactly, modulo the box.
    Over 0.3 s at 0.2 m/s rms a parcel crosses the 1 cm depth and the
    2.5 cm width several times, and falls 0.44 m through the 3.1 cm height."""
    params = riser_3d(fluctuation_velocity=0.2, end_time=0.3, write_interval=0.3, forces=("weight",),
                      torque_model="none", collision_model="none")
    write_riser_case(tmp_path, params, generate=False)
    with FoamFile(tmp_path / "system" / "controlDict") as control:
        control["writeFormat"] = "ascii"  # positions read back as text
    run_block_mesh(tmp_path)
    write_initial_cloud(tmp_path)
    start = parcel_positions(tmp_path, "0")
    depth = params.box.depth
    assert start[:, 0].min() < 0.05 * depth and start[:, 0].max() > 0.95 * depth  # spread through the depth
    u0 = read_parcel_field(tmp_path, "0", "U")[np.argsort(read_parcel_field(tmp_path, "0", "origId").ravel())]
    result = run_foam(tmp_path, "dsmcParcelFoam", timeout=600)
    data = read_riser(tmp_path)
    assert np.all(data["parcels"] == params.parcels)
    t = float(data["time"][-1])
    end = parcel_positions(tmp_path, f"{t:g}")
    assert len(end) == params.parcels
    box = params.box
    period = np.array([box.depth, box.width, box.height])
    travelled = u0 * t + np.array([0.0, 0.0, -0.5 * STANDARD_GRAVITY * t**2])
    crossings = np.abs(np.floor((start + travelled) / period))
    assert np.all(crossings.max(axis=0) >= 5) and np.all(crossings.mean(axis=0) >= 1)
    # the distance to the exact position, the shorter way round the box
    offset = (end - start - travelled + 0.5 * period) % period - 0.5 * period
    in_plane = np.abs(offset[:, :2]).max()
    # z: a parcel moves at its velocity at the start of each sub-step and
    # the velocity is updated at its end (OpenFOAM's KinematicParcel::move),
    # so after steps dt_i it has fallen g sum(dt_i^2)/2 less than in free
    # fall; less than that where face crossings split a step into sub-steps
    lag = 0.5 * STANDARD_GRAVITY * np.sum(data["deltaT"] ** 2)
    report("3D cyclic crossings, x/y position", in_plane, result.wall_time, z_offset_min=offset[:, 2].min(),
           z_offset_max=offset[:, 2].max(), z_first_order_lag=lag, max_crossings_x=crossings[:, 0].max())
    assert in_plane < 1e-9
    assert np.all(offset[:, 2] >= -1e-9) and np.all(offset[:, 2] <= lag * (1 + 1e-9))


@pytest.mark.parametrize("split", [(2, 1, 1), (1, 1, 2)], ids=["across-x", "across-z"])
def test_3d_serial_and_parallel_agree(tmp_path, split):
    """2 ranks cut across the front/back cyclic pair (x) or the flow (z):
    no collisions and no randomness after the start, so the serial run to
    the round-off of the reductions and the linear solvers."""
    params = in_equilibrium(end_time=0.03, write_interval=0.03, fluctuation_velocity=0.05)
    serial, parallel = tmp_path / "serial", tmp_path / "parallel"
    write_riser_case(serial, params)
    shutil.copytree(serial, parallel)
    with FoamFile(parallel / "system" / "decomposeParDict") as decomposition:
        decomposition["coeffs", "n"] = list(split)
    start = time.perf_counter()
    run_foam(serial, "dsmcParcelFoam", timeout=600)
    run_foam(parallel, "decomposePar", timeout=300)
    run_foam(parallel, "dsmcParcelFoam", timeout=600, parallel=2)
    a, b = read_riser(serial), read_riser(parallel)
    assert len(a) == len(b) and np.all(b["parcels"] == params.parcels)
    worst = max(np.max(np.abs(b[name] / a[name] - 1)) for name in ("dpdz", "particle", "slip"))
    report(f"3D serial vs 2 ranks {split}", worst, time.perf_counter() - start)
    for name in ("dpdz", "particle", "slip"):
        np.testing.assert_allclose(b[name], a[name], rtol=1e-6, err_msg=name)


def test_3d_restart_continues_the_run(tmp_path):
    """With every force of Tanaka et al., the torque and modified Nanbu collisions, a
    restart from a written time continues the run to round-off."""
    params = riser_3d(solid_fraction=0.004, fluctuation_velocity=0.05, end_time=0.04, write_interval=0.02,
                      forces=TANAKA_FORCES, torque_model="viscousTorque", collision_model="modifiedNanbu")
    assert_restart_continues(tmp_path, params)


def test_report_reads_a_3d_case_and_says_so(uniform_3d):
    """`dsmcparcel report` on the 3D run: it says 3D, draws the isosurface
    and the cluster volumes, and its numbers are the run's: the slip is
    riser.dat's at the written time, and the random start's normalised
    variance (60 parcels a cell, no velocity spread, three relaxation
    times) is the Poisson value 1 within its sampling error (400 cells:
    sqrt(2/400) = 7 %, taken four times)."""
    import json

    from dsmcparcel.cli import main

    case, params, data, _ = uniform_3d
    start = time.perf_counter()
    assert main(["report", str(case), "--no-progress"]) == 0
    out = case / "postProcessing" / "report"
    record = json.loads((out / "report.json").read_text())
    assert record["dimensions"] == 3 and record["grid"]["nx"] == NX
    assert {"clusters_3d.png", "cluster_volumes.png", "fig2_solid_fraction.png"} <= set(record["figures"])
    assert all((out / name).stat().st_size > 10_000 for name in record["figures"])
    assert "3D, grid 4 x 10 x 10 cells" in (out / "report.md").read_text()
    (row,) = record["times"]
    assert row["n_regions"] >= 0
    report("3D report: normalised variance against Poisson", abs(row["normalised_variance"] - 1),
           time.perf_counter() - start, slip=row["slip_velocity"], riser_slip=float(data["slip"][-1]))
    assert row["normalised_variance"] == pytest.approx(1, abs=4 * np.sqrt(2 / 400))
    assert row["slip_velocity"] == pytest.approx(float(data["slip"][-1]), rel=1e-3)


def test_clusters_form_in_the_3d_tutorial(copy_case):
    """tutorials/riser3d on 2 ranks, as its Allrun -parallel runs it: started
    uniform, it ends with a solid-fraction variance at least 5 times its
    Poisson value, and its report finds 3D clusters at the last time."""
    import json
    import subprocess

    from dsmcparcel.openfoam import foam_env
    from conftest import tree_digest

    case = copy_case("tutorials/riser3d")
    committed = tree_digest(case)
    start = time.perf_counter()
    result = subprocess.run([str(case / "Allrun"), "-parallel"], capture_output=True, text=True, timeout=1500,
                            env=foam_env())
    wall = time.perf_counter() - start
    assert result.returncode == 0, result.stdout + result.stderr
    data = read_riser(case)
    initial, final = data["variance"][0], data["variance"][-1]
    record = json.loads((case / "postProcessing" / "report" / "report.json").read_text())
    last = record["times"][-1]
    report("3D tutorial cluster growth", 0.0, wall, initial=initial, final=final, regions=last["n_regions"],
           V=last["n_V"], inverse_V=last["n_inverse_V"])
    assert data["time"][-1] == pytest.approx(1.0)
    assert np.all(data["parcels"] == 100_000)
    assert final / initial >= 5
    assert record["dimensions"] == 3 and last["n_regions"] >= 1
    subprocess.run([str(case / "Allclean")], capture_output=True, check=True, env=foam_env())
    assert tree_digest(case) == committed


def test_a_gmsh_box_gives_the_blockmesh_result(uniform_3d, tmp_path, capsys):
    """`dsmcparcel case --mesher gmsh`: the same box meshed by gmsh (its cells
    numbered otherwise), converted by gmshToFoam, its pairs made cyclic by
    createPatch: the mixture weight and the slip are the blockMesh box's
    within 1 %, also with the cells renumbered (renumberMesh), and the
    report recovers the grid from the cell centres."""
    import json

    from foamlib import FoamFieldFile

    from dsmcparcel.cli import main

    reference, params, expected, _ = uniform_3d
    case = tmp_path / "gmsh"
    gas = params.superficial_velocity / (1 - params.solid_fraction)
    assert main(["case", "tutorial", str(case), "--mesher", "gmsh", "--nx", str(NX), "--ny", "10", "--nz", "10",
                 "--width", "0.025", "--height", "0.03125", "--parcels", str(params.parcels),
                 "--solid-fraction", "0.0005", "--end-time", "0.06", "--write-interval", "0.06",
                 "--fluctuation-velocity", "0", "--collision-model", "none", "--torque-model", "none"]) == 0
    capsys.readouterr()
    # the same forces and start as the blockMesh run
    with FoamFile(case / "constant" / "cloudProperties") as cloud:
        cloud["subModels", "particleForces"] = {name: None for name in params.forces}
    with FoamFile(case / "constant" / "initialCloudProperties") as initial:
        initial["meanVelocity"] = [0.0, 0.0, gas - params.terminal_velocity]
    # a mesh's cells in another order than blockMesh's (gmsh's transfinite box has blockMesh's)
    run_foam(case, "renumberMesh", "-overwrite", timeout=300)
    assert main(["init-cloud", str(case)]) == 0
    boundary = dict(FoamFile(case / "constant" / "polyMesh" / "boundary")[None])
    assert {name: boundary[name]["type"] for name in boundary} == {
        name: "cyclic" for name in ("front", "back", "left", "right", "bottom", "top")}
    centres = []
    for folder in (reference, case):
        run_foam(folder, "postProcess", "-func", "writeCellCentres", "-time", "0")
        centres.append(np.asarray(FoamFieldFile(folder / "0" / "C").internal_field, dtype=float))
    assert len(centres[1]) == len(centres[0]) == NX * 100
    assert not np.allclose(centres[1], centres[0])  # another cell order
    result = run_foam(case, "dsmcParcelFoam", timeout=600)
    data = read_riser(case)
    late = data["time"] > params.terminal_velocity / STANDARD_GRAVITY
    weight = mixture_weight(params)
    measured = -data["dpdz"][late].mean()
    slip = -data["slip"][late].mean()
    blockmesh_slip = -expected["slip"][expected["time"] > params.terminal_velocity / STANDARD_GRAVITY].mean()
    report("gmsh box against the blockMesh box: slip", abs(slip / blockmesh_slip - 1), result.wall_time,
           weight_error=abs(measured / weight - 1))
    assert np.all(data["parcels"] == params.parcels)
    assert abs(measured / weight - 1) < 0.01
    assert abs(slip / blockmesh_slip - 1) < 0.01
    assert main(["report", str(case), "--no-progress"]) == 0
    record = json.loads((case / "postProcessing" / "report" / "report.json").read_text())
    assert record["dimensions"] == 3 and record["grid"]["nx"] == NX
