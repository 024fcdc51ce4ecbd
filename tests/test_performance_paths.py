"""The fast paths of the cloud against OpenFOAM's general ones.

By default the cloud takes its fast paths: on a static mesh it moves the
parcels in one pass, giving each its start-of-step change (the last step's
drag-momentum return) just before its move and adding it to the sums the
layers register (the cloud's, the DSMC stage's) just after, while it also
fills the cell occupancy the collisions read; it tracks with the stored tet
geometry; it calls this library's forces directly and reads the gas values
of a parcel's cell directly where they are interpolated by cell.
``generalPaths true`` in the cloud's solution dictionary takes OpenFOAM's
paths instead: Cloud::move with a pass of its own for the change and for
the sums (the path of a moving mesh), particle::trackToFace everywhere,
ParticleForceList's virtual calls and the interpolations.  Same case, all
of Tanaka et al.'s forces, torque and DSMC collisions, parcels crossing
faces and both cyclic pairs: the two must agree to round-off.  Parcels are
also put in cell order (``reorderInterval``): that changes only the order
of the cell sums.  Modified Nanbu skips the partner of a draw that cannot
collide (``skipDrawsAboveBound`` in its coefficients, default on): bitwise
the collisions of testing every draw.
"""

from __future__ import annotations

import dataclasses
import shutil

import numpy as np
import pytest
from foamlib import FoamFile

from dsmcparcel.io import read_positions_file
from dsmcparcel.riser import TANAKA_FORCES, RiserParameters, write_riser_case
from dsmcparcel.series import read_collision_series
from conftest import read_lagrangian, report, run_foam

END = "0.02"


def _positions(case, time_name):
    return read_positions_file(case / time_name / "lagrangian" / "cloud" / "positions")


def _write_exact_case(case, params: RiserParameters) -> None:
    """The riser case at a fixed time step, written in full precision: two
    runs of it can be compared bit for bit."""
    write_riser_case(case, params)
    with FoamFile(case / "system" / "controlDict") as cd:
        cd["adjustTimeStep"] = False
        cd["writeFormat"] = "ascii"
        cd["writePrecision"] = 17


#: all of Tanaka et al.'s forces, the torque and DSMC collisions; parcels
#: cross faces and both cyclic pairs in its 100 steps
FAST_PATH_CASE = RiserParameters(
    ny=10, nz=10, parcels=3000, width=0.025, height=0.03125, end_time=float(END),
    write_interval=float(END), delta_t=2e-4, fluctuation_velocity=0.3,
    forces=TANAKA_FORCES, torque_model="viscousTorque", collision_model="modifiedNanbu",
)


def _run_fast_and_general(tmp_path, ranks: int, collision_model: str = "modifiedNanbu"):
    """FAST_PATH_CASE (with ``collision_model``) run on the fast paths (the
    default) and on the general ones, on ``ranks`` ranks (decomposePar's
    simple split across y, so parcels change processor as well)."""
    fast, general = tmp_path / "fast", tmp_path / "general"
    _write_exact_case(fast, dataclasses.replace(FAST_PATH_CASE, collision_model=collision_model))
    if ranks > 1:
        run_foam(fast, "decomposePar", timeout=300)
    shutil.copytree(fast, general)
    with FoamFile(general / "constant" / "cloudProperties") as cp:
        cp["solution", "generalPaths"] = True

    a = run_foam(fast, "dsmcParcelFoam", timeout=600, parallel=ranks)
    b = run_foam(general, "dsmcParcelFoam", timeout=600, parallel=ranks)
    assert "stored tet geometry" in a.log and "stored tet geometry" not in b.log
    assert "forces called directly" in a.log and "through ParticleForceList" in b.log
    assert "moved and summed in one pass" in a.log and "moved by Cloud::move" in b.log
    assert all(f"Selecting stochastic collision model {collision_model}" in run.log for run in (a, b))
    return fast, general, a, b


def _parcel_errors(fast, general) -> dict[str, float]:
    """The written parcels of two runs, in list order: the same parcels in
    the same cells, and the largest differences of position, U, omega."""
    xa, ca = _positions(fast, END)
    xb, cb = _positions(general, END)
    np.testing.assert_array_equal(read_lagrangian(fast, END, "origId"), read_lagrangian(general, END, "origId"))
    np.testing.assert_array_equal(ca, cb)
    errors = {"position": np.abs(xa - xb).max() / FAST_PATH_CASE.height}
    for field in ("U", "omega"):
        fa, fb = read_lagrangian(fast, END, field), read_lagrangian(general, END, field)
        errors[field] = np.abs(fa - fb).max() / max(np.abs(fb).max(), 1e-300)
    return errors


@pytest.mark.parametrize("collision_model", ["modifiedNanbu", "noTimeCounter"])
def test_fast_paths_match_general_ones(tmp_path, collision_model):
    params = FAST_PATH_CASE
    fast, general, a, b = _run_fast_and_general(tmp_path, ranks=1, collision_model=collision_model)
    _, ca = _positions(fast, END)
    assert len(ca) == params.parcels
    # most parcels changed cell (faces and cyclic pairs crossed): the
    # initial cells as write_riser_case drew them, parcel i has origId i
    rng = np.random.default_rng(params.seed)
    y0, z0 = rng.uniform(0, params.width, params.parcels), rng.uniform(0, params.height, params.parcels)
    c0 = params.box.cell_of(y0, z0)[read_lagrangian(fast, END, "origId").astype(int)]
    assert np.mean(ca != c0) > 0.5

    errors = _parcel_errors(fast, general)
    report(f"fast paths (stored tets, direct forces, one pass) vs general, {collision_model}", max(errors.values()),
           a.wall_time,
           general_wall=b.wall_time, **errors)
    assert max(errors.values()) < 1e-10


def test_fast_paths_match_general_ones_on_two_ranks(tmp_path):
    """As above, decomposed: the move loop's processor transfers (parcels
    received are tracked on and join the list where Cloud::move appends
    them) and the sums and cell occupancy taken in its pass, against
    Cloud::move and the passes of their own, rank by rank."""
    fast, general, a, b = _run_fast_and_general(tmp_path, ranks=2)
    errors, crossed = {}, 0
    for rank in range(2):
        processor = f"processor{rank}"
        for name, error in _parcel_errors(fast / processor, general / processor).items():
            errors[name] = max(errors.get(name, 0.0), error)
        start = set(read_lagrangian(fast / processor, "0", "origId").astype(int))
        crossed += sum(int(i) not in start for i in read_lagrangian(fast / processor, END, "origId"))
    assert crossed > 50, f"only {crossed} parcels changed processor: the case does not test the transfers"
    report("fast paths vs general on 2 ranks", max(errors.values()), a.wall_time,
           general_wall=b.wall_time, parcels_moved_between_ranks=crossed, **errors)
    assert max(errors.values()) < 1e-10


def test_nanbu_draws_above_the_bound_skip_only_what_cannot_collide(tmp_path):
    """Modified Nanbu reads a partner only for a draw R N - j below the
    cell's bound of N P_ij (``skipDrawsAboveBound``, default on): the same
    collisions, bitwise, as testing every draw.  A small riser with a
    strong fluctuation (many collisions a step) at a time step large
    enough that some cells are sub-cycled."""
    params = RiserParameters(
        ny=6, nz=6, parcels=4000, width=0.025, height=0.03125, end_time=0.01,
        write_interval=0.01, delta_t=5e-4, fluctuation_velocity=1.0,
        forces=TANAKA_FORCES, torque_model="viscousTorque", collision_model="modifiedNanbu",
    )
    skip, every = tmp_path / "skip", tmp_path / "every"
    _write_exact_case(skip, params)
    shutil.copytree(skip, every)
    with FoamFile(every / "constant" / "cloudProperties") as cp:
        cp["subModels", "modifiedNanbuCoeffs", "skipDrawsAboveBound"] = False

    a = run_foam(skip, "dsmcParcelFoam", timeout=600)
    b = run_foam(every, "dsmcParcelFoam", timeout=600)
    assert "skip their partner" in a.log and "every draw computes" in b.log

    stats, stats_every = (read_collision_series(case, "modifiedNanbu") for case in (skip, every))
    for name, column in stats.items():
        np.testing.assert_array_equal(column, stats_every[name], err_msg=f"collisions.dat {name}")
    n_coll = stats["nColl"]
    assert n_coll.min() > 0 and n_coll.mean() / stats["nParcels"].mean() > 0.01
    assert stats["nSubMax"].max() > 1, "no cell was sub-cycled: the case does not reach the sub-cycled path"
    for field in ("U", "omega", "origId"):
        np.testing.assert_array_equal(read_lagrangian(skip, "0.01", field), read_lagrangian(every, "0.01", field))
    report("modified Nanbu, draws above the bound skipped vs every draw tested", 0.0, a.wall_time,
           every_draw_wall=b.wall_time, collisions_per_step=float(n_coll.mean()))


def _by_orig_id(case, time_name):
    """Positions, cells, U and omega of the written parcels, sorted by origId."""
    xyz, cells = _positions(case, time_name)
    order = np.argsort(read_lagrangian(case, time_name, "origId"))
    fields = {f: read_lagrangian(case, time_name, f)[order] for f in ("U", "omega")}
    return xyz[order], cells[order], fields


def test_parcel_reordering_changes_only_round_off(tmp_path):
    """Parcels put in cell order (list and memory) every step, every 100
    steps (default) or never: the same parcels end in the same cells with
    the same state to round-off (only the order of the cell sums differs).
    All of Tanaka et al.'s forces and the torque, no collisions (their pairing follows
    the list order, so they would differ statistically, not at round-off).
    """
    params = RiserParameters(
        ny=10, nz=10, parcels=3000, width=0.025, height=0.03125, end_time=float(END),
        write_interval=float(END), delta_t=2e-4, fluctuation_velocity=0.3,
        forces=TANAKA_FORCES, torque_model="viscousTorque", collision_model="none",
    )
    cases = {name: tmp_path / name for name in ("never", "every", "default")}
    _write_exact_case(cases["never"], params)
    for name in ("every", "default"):
        shutil.copytree(cases["never"], cases[name])
    for name, interval in (("never", 0), ("every", 1)):
        with FoamFile(cases[name] / "constant" / "cloudProperties") as cp:
            cp["solution", "reorderInterval"] = interval

    runs = {name: run_foam(case, "dsmcParcelFoam", timeout=600) for name, case in cases.items()}

    # Written in list order: random cells without reordering (as created),
    # nearly in cell order with it (reordered at the last step's start,
    # 100 steps = a multiple of 100)
    def descents(name):
        return np.mean(np.diff(_positions(cases[name], END)[1]) < 0)

    assert descents("never") > 0.3
    assert descents("every") < 0.05 and descents("default") < 0.05

    ref_xyz, ref_cells, ref_fields = _by_orig_id(cases["never"], END)
    for name in ("every", "default"):
        xyz, cells, fields = _by_orig_id(cases[name], END)
        np.testing.assert_array_equal(cells, ref_cells)
        errors = {"position": np.abs(xyz - ref_xyz).max() / params.height}
        for field, ref in ref_fields.items():
            errors[field] = np.abs(fields[field] - ref).max() / max(np.abs(ref).max(), 1e-300)
        report(f"reordering {name} vs never", max(errors.values()), runs[name].wall_time,
               never_wall=runs["never"].wall_time, **errors)
        assert max(errors.values()) < 1e-10


@pytest.mark.parametrize("gravity, log_line", [
    ("weight", "particle forces called directly"),
    ("gravity", "particle forces through ParticleForceList's virtual calls: gravity is not one of this "
                "library's forces, which alone are called directly"),
])
def test_the_log_says_how_the_forces_are_called(tmp_path, gravity, log_line):
    """Every force of this library is called directly; a force that is not
    one of them (OpenFOAM's gravity) sends the list through
    ParticleForceList's virtual calls, and the cloud's log says so and
    names the force."""
    params = RiserParameters(
        ny=4, nz=4, parcels=200, width=0.01, height=0.0125, end_time=1e-3, write_interval=1e-3,
        delta_t=2e-4, forces=("MorsiAlexanderDrag", "totalPressureGradient", gravity),
        torque_model="none", collision_model="none",
    )
    _write_exact_case(tmp_path / "case", params)
    run = run_foam(tmp_path / "case", "dsmcParcelFoam", timeout=300)
    assert log_line in run.log
