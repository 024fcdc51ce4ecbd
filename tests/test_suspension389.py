"""The 389-particle scene of Ma et al. 2009 (a 7.7 mm doubly periodic box):
the staggered "regular" start, the preset against their Table 1, and the
uniform dense suspension's slip against its force balance."""

from __future__ import annotations

import dataclasses
import re

import numpy as np
import pytest
from foamlib import FoamFile
from scipy.spatial import cKDTree

from dsmcparcel.io import Case
from dsmcparcel.physics import terminal_velocity, uniform_suspension_slip
from dsmcparcel.report import analyse_case
from dsmcparcel.initcloud import staggered_lattice
from dsmcparcel.riser import PRESETS, read_riser_parameters, write_riser_case
from conftest import mixture_weight, momentum_balance, read_lagrangian, report, run_foam, run_riser

G = 9.81
#: Ma et al. 2009, Table 1
WIDTH, HEIGHT, PARTICLES, RADIUS = 7.72e-3, 7.68e-3, 389, 1.09e-4


def test_lattice_of_the_scene_is_a_staggered_packing():
    y, z = staggered_lattice(PARTICLES, WIDTH, HEIGHT)
    assert len(y) == PARTICLES
    assert np.all((0 <= y) & (y < WIDTH) & (0 <= z) & (z < HEIGHT))
    rows, counts = np.unique(z, return_counts=True)
    assert len(rows) % 2 == 0, "the half-spacing shift must repeat across the z period"
    assert counts.max() - counts.min() <= 1
    # periodic nearest neighbours: none closer than the row spacing or the
    # in-row spacing (a random start has pairs far closer), none farther
    # than the gaps of a row
    tree = cKDTree(np.column_stack([y, z]), boxsize=[WIDTH, HEIGHT])
    distance = tree.query(np.column_stack([y, z]), k=2)[0][:, 1]
    row_spacing, widest_gap = HEIGHT / len(rows), WIDTH / counts.min()
    assert distance.min() >= min(row_spacing, WIDTH / counts.max()) * (1 - 1e-12)
    assert distance.max() <= widest_gap * (1 + 1e-12)


def commensurate_scene(**overrides):
    """The scene's physics on 4x4 cells with 96 parcels in 8 rows of 12:
    H/W = 8^2/(2/sqrt(3) 96) puts 2 rows x 3 points in every cell."""
    height = WIDTH * 64 / (2 / np.sqrt(3) * 96)
    settings = dict(ny=4, nz=4, parcels=96, height=height, end_time=0.2, write_interval=0.2)
    settings.update(overrides)
    return dataclasses.replace(PRESETS["suspension389-regular"], **settings)


def test_commensurate_lattice_puts_the_same_count_in_every_cell():
    params = commensurate_scene()
    y, z = staggered_lattice(params.parcels, params.width, params.height)
    counts = np.bincount(params.box.cell_of(y, z), minlength=params.box.n_cells)
    assert np.all(counts == 6)


def test_preset_matches_seed_001_table_1(tmp_path):
    case = write_riser_case(tmp_path / "scene", PRESETS["suspension389-regular"])
    params = dataclasses.asdict(read_riser_parameters(case))
    d = read_lagrangian(case, "0", "d")
    n_particle = read_lagrangian(case, "0", "nParticle")
    rho = read_lagrangian(case, "0", "rho")
    assert len(d) == PARTICLES
    box_volume = params["width"] * params["height"] * params["width"] / params["ny"]
    solid_fraction = np.sum(n_particle * np.pi / 6 * d**3) / box_volume
    areal = PARTICLES * np.pi * RADIUS**2 / (WIDTH * HEIGHT)
    assert solid_fraction == pytest.approx(areal, rel=1e-9)
    assert np.allclose(d, 2 * RADIUS) and np.allclose(rho / params["gas_density"], 160.49 / 1.225)
    assert params["gas_viscosity"] / params["gas_density"] == pytest.approx(1.46e-5, rel=1e-12)
    coeffs = FoamFile(case / "constant" / "cloudProperties")["subModels", "modifiedNanbuCoeffs"]
    assert coeffs["e"] == pytest.approx(0.8) and coeffs["muF"] == 0


@pytest.fixture(scope="module")
def uniform_dense_run(tmp_path_factory):
    return run_riser(tmp_path_factory.mktemp("suspension389") / "uniform", commensurate_scene())


def test_uniform_dense_suspension_slips_at_its_force_balance(uniform_dense_run):
    """Every cell holds the same six parcels at rest relative to each other:
    no collision (zero relative velocity), no lift (no vorticity or spin),
    so the suspension stays uniform and its slip is the one at which drag
    carries the weight less the mixture's buoyancy.  At alpha = 0.245 this
    is 21% below the terminal velocity, which a gas-only buoyancy gives."""
    case, params, data, result = uniform_dense_run
    exact = uniform_suspension_slip(params.diameter, params.particle_density, params.gas_density,
                                    params.gas_viscosity, params.solid_fraction)
    late = data["time"] > 5 * params.terminal_velocity / G
    slip = -data["slip"][late].mean()
    error = abs(slip - exact) / exact
    report("dense uniform suspension slip", error, result.wall_time, slip=slip, exact=exact,
           terminal=params.terminal_velocity)
    assert error < 0.005
    gas_buoyancy_only = terminal_velocity(params.diameter, params.particle_density, params.gas_density,
                                          params.gas_viscosity)
    assert abs(slip - gas_buoyancy_only) / gas_buoyancy_only > 0.1


def test_uniform_dense_suspension_carries_the_mixture_weight(uniform_dense_run):
    case, params, data, result = uniform_dense_run
    weight = mixture_weight(params)
    late = data["time"] > 5 * params.terminal_velocity / G
    measured = -data["dpdz"][late].mean()
    error = abs(measured - weight) / weight
    report("dense uniform suspension mixture weight", error, result.wall_time, measured=measured,
           exact=weight)
    assert error < 0.005
    # still uniform at the end: the normalised variance of the lattice
    assert data["variance"][-1] == pytest.approx(data["variance"][0], rel=1e-6)


@pytest.mark.parametrize("ranks", [1, 2], ids=["serial", "2-ranks"])
def test_clipping_of_the_void_fraction_is_told_once_and_counted(tmp_path, ranks):
    """alphacMin 0.8 puts every cell of the uniform scene (solid fraction
    0.245) above 1 - alphacMin: every step clips all 16 cells.  One warning
    at the first step, one summary per write time, a count per step (summed
    over the processors)."""
    case = write_riser_case(tmp_path / "clipped", commensurate_scene(end_time=0.02, write_interval=0.01))
    with FoamFile(case / "constant" / "gasProperties") as gas:
        gas["alphacMin"] = 0.8
    if ranks > 1:
        run_foam(case, "decomposePar", timeout=120)
    result = run_foam(case, "dsmcParcelFoam", timeout=120, parallel=ranks)
    steps = result.log.count("\nTime = ")
    path = case / "postProcessing" / "dsmcParcelFoam" / "0" / "riser.dat"
    clipped = np.genfromtxt(path, usecols=10)
    assert len(clipped) == steps and np.all(clipped == 16)
    assert result.log.count("void fraction clipped") == 1
    summaries = re.findall(r"Void fraction clipped at 1 - alphacMin = 0.2 in (\d+) of the last (\d+) steps", result.log)
    assert len(summaries) == 2
    assert sum(int(a) for a, _ in summaries) == sum(int(b) for _, b in summaries) == steps
    if ranks == 1:
        # the cluster report says which maps show clipped cells
        analysis = analyse_case(Case(case))
        assert any("clipped at alphacMin = 0.8 in up to 16 cells (2 of 2 times)" in n for n in analysis.notes)


def test_scene_with_the_stress_keeps_the_mixture_momentum_balance(tmp_path):
    """The particleStress force is internal to the solid phase: with
    pair-conserving collisions (noTimeCounter) the particles' momentum
    changes by the driving force minus the mixture's weight at every step,
    as without it (tests/test_riser.py), while clusters form and press."""
    params = dataclasses.replace(PRESETS["suspension389-random"], collision_model="noTimeCounter",
                                 end_time=0.3, write_interval=0.1)
    case, params, data, result = run_riser(tmp_path / "scene", params)
    residual, _ = momentum_balance(params, data)
    # At solid fraction 0.245 the balance holds to about 5e-3 of the weight
    # without the stress too (with no collisions and only drag, pressure
    # gradient and weight: 4.5e-3); a stress that does not sum to zero over
    # the cloud, or is not kept over the sub-steps, breaks it by 0.2-0.4
    report("dense scene momentum balance with the particle stress", residual.max(), result.wall_time,
           rms=np.sqrt(np.mean(residual**2)))
    assert residual.max() < 1e-2
    # clustering pressed cells against packing, and no cell held more
    # particle volume than its own (DSMC alone reaches twice that)
    largest = [float(x) for x in re.findall(r"largest solid fraction (\S+)\)", result.log)]
    assert largest and max(largest) < 1
