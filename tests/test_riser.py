"""dsmcParcelFoam on the doubly periodic riser: real coupled runs."""

from __future__ import annotations

import re
import shutil

import numpy as np
import pytest

from callgrind import OPTIONAL_MODELS, callgrind_wrapper, read_callgrind
from dsmcparcel.riser import TANAKA_FORCES, RiserParameters, write_riser_case
from conftest import (assert_restart_continues, mixture_weight, momentum_balance, read_lagrangian, read_riser, report,
                      run_foam, run_riser, tree_digest)

G = 9.81


def small_riser(**overrides) -> RiserParameters:
    """A dilute 61.3 um suspension, 10x10 cells, no collisions or lift:
    a uniform state long enough for the particles to reach their slip."""
    settings = dict(
        ny=10, nz=10, parcels=6000, width=0.025, height=0.03125,
        solid_fraction=0.0005, end_time=0.15, write_interval=0.15, fluctuation_velocity=0.0,
        forces=("MorsiAlexanderDrag", "totalPressureGradient", "weight"),
        torque_model="none", collision_model="none",
    )
    settings.update(overrides)
    return RiserParameters(**settings)


@pytest.fixture(scope="module")
def uniform_run(tmp_path_factory):
    return run_riser(tmp_path_factory.mktemp("riser") / "uniform", small_riser())


def test_driving_gradient_carries_the_mixture_weight(uniform_run):
    case, params, data, result = uniform_run
    weight = mixture_weight(params)
    late = data["time"] > 5 * params.terminal_velocity / G  # five relaxation times
    measured = -data["dpdz"][late].mean()
    error = abs(measured - weight) / weight
    report("riser mixture weight", error, result.wall_time, measured=measured, exact=weight)
    assert error < 0.01


def test_slip_is_the_terminal_velocity(uniform_run):
    case, params, data, result = uniform_run
    late = data["time"] > 5 * params.terminal_velocity / G
    slip = -data["slip"][late].mean()
    error = abs(slip - params.terminal_velocity) / params.terminal_velocity
    report("riser slip", error, result.wall_time, slip=slip, terminal=params.terminal_velocity)
    assert error < 0.02


def test_superficial_velocity_held_every_step(uniform_run):
    case, params, data, _ = uniform_run
    deviation = np.abs(data["Us"] / params.superficial_velocity - 1).max()
    assert deviation < 1e-6


def test_no_parcel_lost_through_both_cyclic_directions(tmp_path):
    params = small_riser(fluctuation_velocity=0.2, end_time=0.3, write_interval=0.3)
    write_riser_case(tmp_path, params)
    run_foam(tmp_path, "dsmcParcelFoam", timeout=600)
    data = read_riser(tmp_path)
    assert np.all(data["parcels"] == params.parcels)
    # Parcels rise ~0.4 m/s through a 3 cm box and spread sideways at
    # 0.2 m/s: both cyclic pairs were crossed many times
    assert data["particle"][-1] * data["time"][-1] > 3 * params.height


@pytest.mark.parametrize("split", [(1, 2, 1), (1, 1, 2)], ids=["across-y", "across-z"])
def test_serial_and_parallel_give_the_same_driving_gradient(tmp_path, split):
    """Both cuts pass through a cyclic pair (the box is doubly periodic);
    the cut across z, the flow direction, must not lose the mean driving
    gradient (a volume force with global sums, not a cyclic jump)."""
    from foamlib import FoamFile

    params = small_riser(end_time=0.05, write_interval=0.05, parcels=4000)
    serial = tmp_path / "serial"
    parallel = tmp_path / "parallel"
    write_riser_case(serial, params)
    shutil.copytree(serial, parallel)
    with FoamFile(parallel / "system" / "decomposeParDict") as decomposition:
        assert decomposition["method"] == "simple"
        decomposition["coeffs", "n"] = list(split)
    run_foam(serial, "dsmcParcelFoam", timeout=600)
    run_foam(parallel, "decomposePar", timeout=300)
    run_foam(parallel, "dsmcParcelFoam", timeout=600, parallel=2)
    a, b = read_riser(serial), read_riser(parallel)
    assert len(a) == len(b)
    assert np.all(b["parcels"] == params.parcels)
    # No collisions and no randomness after the start: identical up to
    # round-off of the reductions and the linear solvers
    np.testing.assert_allclose(b["dpdz"], a["dpdz"], rtol=1e-3)
    np.testing.assert_allclose(b["Us"], params.superficial_velocity, rtol=1e-6)


@pytest.mark.parametrize("ranks", [1, 2], ids=["serial", "2-ranks"])
def test_restart_continues_the_run(tmp_path, ranks):
    """A restart from a written time continues the continuous run: with
    every force of Tanaka et al., the torque and modified Nanbu collisions, the riser
    statistics after the restart agree to round-off (the template's
    writePrecision 12 for the driving gradient and the time value).  Two
    defects made restarts differ at once: the void fraction's old time was
    lost at every start (ddt(alphac) = 0 in the first step; 7.5e-4), and
    in parallel every processor read processor 0's random state, since the
    cloud's output properties are a global dictionary (8e-5)."""
    params = small_riser(solid_fraction=0.004, fluctuation_velocity=0.05, end_time=0.06, write_interval=0.03,
                         forces=TANAKA_FORCES, torque_model="viscousTorque", collision_model="modifiedNanbu")
    assert_restart_continues(tmp_path, params, ranks)


def test_parcels_crossing_several_processor_faces_in_one_step(tmp_path):
    """Parcels at 3 m/s across a subdomain of two 2.5 mm cells per rank,
    dt = 2 ms: many cross two or more processor faces per step, so a rank
    receives parcels in several exchanges of one step.  (v1912's
    DLListBase::removeHead leaves a one-parcel list pointing at the parcel
    it removed; a later exchange of the step then splices parcels into
    the cloud's own list.)  The cloud
    checks every step that each parcel it counts is in its list; the run
    writes mid-way (and reorders after it) and must give the serial
    driving gradient with every parcel reconstructed."""
    params = small_riser(ny=4, nz=10, width=0.01, parcels=2000, fluctuation_velocity=3.0, delta_t=2e-3,
                         end_time=0.02, write_interval=0.01)
    serial, parallel = tmp_path / "serial", tmp_path / "parallel"
    write_riser_case(serial, params)
    shutil.copytree(serial, parallel)
    run_foam(serial, "dsmcParcelFoam", timeout=300)
    run_foam(parallel, "decomposePar", timeout=300)
    run_foam(parallel, "dsmcParcelFoam", timeout=300, parallel=2)
    a, b = read_riser(serial), read_riser(parallel)
    assert len(a) == len(b) == 10
    assert np.all(b["parcels"] == params.parcels)
    # the parcels cover 2.4 cells per step at the start
    assert params.fluctuation_velocity * params.delta_t > 2 * params.width / params.ny
    np.testing.assert_allclose(b["dpdz"], a["dpdz"], rtol=1e-3)
    run_foam(parallel, "reconstructPar", "-latestTime", timeout=300)
    diameters = read_lagrangian(parallel, "0.02", "d")
    assert diameters.shape == (params.parcels,)
    np.testing.assert_allclose(diameters, params.diameter, rtol=1e-12)


@pytest.mark.parametrize(
    "change, message",
    [
        ({"superficialVelocity": -1.0}, "superficialVelocity must be positive"),
        ({"superficialVelocity": None}, "Missing keyword superficialVelocity"),
        ({"alphacMin": 1.5}, "alphacMin must be in (0, 1)"),
    ],
)
def test_bad_gas_properties_stop_before_output(tmp_path, change, message):
    from foamlib import FoamFile

    write_riser_case(tmp_path, small_riser(end_time=0.01, write_interval=0.01))
    with FoamFile(tmp_path / "constant" / "gasProperties") as gas:
        for key, value in change.items():
            if value is None:
                del gas[key]
            else:
                gas[key] = value
    result = run_foam(tmp_path, "dsmcParcelFoam", check=False, timeout=120)
    assert result.returncode != 0
    assert message in result.log
    assert not (tmp_path / "postProcessing").exists()


def test_mesh_without_cyclic_pairs_is_refused(tmp_path):
    write_riser_case(tmp_path, small_riser(end_time=0.01, write_interval=0.01))
    boundary = tmp_path / "constant" / "polyMesh" / "boundary"
    text = boundary.read_text().replace("cyclic", "patch")
    boundary.write_text(text)
    for field in ("U", "p"):
        path = tmp_path / "0" / field
        path.write_text(path.read_text().replace("cyclic", "zeroGradient"))
    result = run_foam(tmp_path, "dsmcParcelFoam", check=False, timeout=120)
    assert result.returncode != 0
    assert "no cyclic patch pair" in result.log
    assert not (tmp_path / "postProcessing").exists()


def test_write_interval_longer_than_run_is_refused(tmp_path):
    from foamlib import FoamFile

    write_riser_case(tmp_path, small_riser(end_time=0.01, write_interval=0.01))
    with FoamFile(tmp_path / "system" / "controlDict") as cd:
        cd["writeInterval"] = 1.0
    result = run_foam(tmp_path, "dsmcParcelFoam", check=False, timeout=120)
    assert result.returncode != 0
    assert "nothing would be written" in result.log


def test_template_refuses_close_packing():
    with pytest.raises(ValueError, match="random close packing"):
        RiserParameters(solid_fraction=0.7)


def test_models_left_out_cost_nothing(tmp_path):
    """A case that leaves out lift, torque and collisions never runs their
    code in the cloud's steps, and its steps execute fewer instructions."""
    from foamlib import FoamFile

    counts, ran = {}, {}
    wall = 0.0
    for name, overrides in {
        "all": {},
        "none": dict(forces=("MorsiAlexanderDrag", "totalPressureGradient", "weight"),
                     torque_model="none", collision_model="none"),
    }.items():
        base = dict(forces=("MorsiAlexanderDrag", "totalPressureGradient", "weight", "MagnusLift", "SaffmanLift"),
                    torque_model="viscousTorque", collision_model="modifiedNanbu",
                    fluctuation_velocity=0.02, parcels=4000, end_time=0.002, write_interval=0.002,
                    solid_fraction=0.004)  # 16 particles a parcel
        base.update(overrides)
        case = tmp_path / name
        write_riser_case(case, small_riser(**base))
        with FoamFile(case / "system" / "controlDict") as cd:
            cd["adjustTimeStep"] = False
            cd["deltaT"] = 2e-4
        wall += run_foam(case, "dsmcParcelFoam", timeout=900,
                         wrapper=callgrind_wrapper(case / "callgrind.out")).wall_time
        steps = read_callgrind(case / "callgrind.out")
        counts[name] = steps.total
        ran[name] = steps.models_run()
    ratio = counts["all"] / counts["none"]
    report("models left out", 0.0, wall, instructions_all=counts["all"],
           instructions_none=counts["none"], ratio=ratio)
    assert ran["all"] == set(OPTIONAL_MODELS), "a selected model did not run: the name check cannot fail"
    assert not ran["none"], f"models left out still ran in the cloud's steps: {sorted(ran['none'])}"
    assert ratio > 1.2


def test_clusters_grow_in_the_tutorial(copy_case):
    """The physics Tanaka et al. are about: the 61.3 um tutorial, started
    uniform, ends with a solid-fraction variance at least 5 times its
    Poisson (random) value."""
    import subprocess
    import time

    from dsmcparcel.openfoam import foam_env

    case = copy_case("tutorials/riser61um")
    committed = tree_digest(case)
    subprocess.run([str(case / "Allclean")], capture_output=True, check=True, env=foam_env())
    start = time.perf_counter()
    result = subprocess.run([str(case / "Allrun")], capture_output=True, text=True, timeout=900, env=foam_env())
    wall = time.perf_counter() - start
    assert result.returncode == 0, result.stdout + result.stderr
    data = read_riser(case)
    initial, final = data["variance"][0], data["variance"][-1]
    report("tutorial cluster growth", 0.0, wall, initial=initial, final=final)
    assert data["time"][-1] == pytest.approx(1.0)
    assert np.all(data["parcels"] == 40000)
    assert final / initial >= 5
    # Allrun showed the solver's progress and ended with what formed
    out = result.stdout.splitlines()
    assert any(line.startswith("dsmcParcelFoam: t = ") and line.endswith(" left") for line in out), result.stdout
    assert any(line.startswith("dsmcParcelFoam: t = 1 of 1 s, done in ") for line in out), result.stdout
    assert out[-2:] == [f"Report: {case / 'postProcessing' / 'report' / 'report.md'}",
                        f"Fig. 2 (solid fraction maps): {case / 'postProcessing' / 'report' / 'fig2_solid_fraction.png'}"]
    assert any(line.startswith("Solid-fraction variance: ") for line in out[-7:]), result.stdout
    # Allclean returns the directory to the committed files
    subprocess.run([str(case / "Allclean")], capture_output=True, check=True, env=foam_env())
    assert tree_digest(case) == committed


def test_global_momentum_balance(tmp_path):
    """Particle momentum changes by the driving force minus the weight of
    the mixture at every step (the gas momentum is pinned by the constant
    superficial velocity), with every force of Tanaka et al., the torque and
    momentum-conserving collisions (noTimeCounter)."""
    params = small_riser(
        solid_fraction=0.004, fluctuation_velocity=0.05, end_time=0.1, write_interval=0.1,
        forces=("MorsiAlexanderDrag", "totalPressureGradient", "weight", "MagnusLift", "SaffmanLift"),
        torque_model="viscousTorque", collision_model="noTimeCounter",
    )
    write_riser_case(tmp_path, params)
    result = run_foam(tmp_path, "dsmcParcelFoam", timeout=600)
    data = read_riser(tmp_path)
    # gas momentum rho_f sum(alphac U_z V) = rho_f Us V: constant, checked
    np.testing.assert_allclose(data["Us"], params.superficial_velocity, rtol=1e-6)
    residual, rate_max = momentum_balance(params, data)
    report("riser momentum balance", residual.max(), result.wall_time, rms=np.sqrt(np.mean(residual**2)))
    # The particles accelerate from rest: the balance is tested while the
    # rate of change is of the order of the weight itself
    assert rate_max > 1
    assert residual.max() < 1e-4


def test_only_correctors_that_may_end_the_step_solve_to_pFinal(tmp_path):
    """The driving gradient's extra correctors (beyond nCorrectors, until its
    last two corrections are below drivingGradientTolerance): the pressure
    solve of a corrector that may end the step takes pFinal, one that is
    certainly followed by another takes p.  Here p is PCG and pFinal GAMG,
    so the log names the solver of each solve."""
    from foamlib import FoamFile

    params = small_riser(solid_fraction=0.004, fluctuation_velocity=0.05, end_time=0.01, write_interval=0.01)
    write_riser_case(tmp_path, params)
    with FoamFile(tmp_path / "system" / "fvSolution") as fv:
        fv["solvers"]["p"] = {"solver": "PCG", "preconditioner": "DIC", "tolerance": 1e-9, "relTol": 0.01}
        fv["solvers"]["pFinal"] = {"solver": "GAMG", "smoother": "DIC", "tolerance": 1e-7, "relTol": 0}
        n_correctors = fv["PIMPLE"]["nCorrectors"]
    result = run_foam(tmp_path, "dsmcParcelFoam", timeout=600)
    steps = re.split(r"^Time = ", result.log, flags=re.M)[1:]
    solves = [re.findall(r"^(\w+):  Solving for p,", step, re.M) for step in steps]
    assert len(solves) > 10 and all(len(s) >= n_correctors for s in solves)
    # the step's last solve is tight, the correctors before the nCorrectors-th not
    wrong = [s for s in solves if s[-1] != "GAMG" or set(s[:n_correctors - 1]) != {"DICPCG"}]
    report("steps whose last pressure solve is not pFinal's", len(wrong), result.wall_time, steps=len(solves),
           extra_correctors_per_step=sum(len(s) - n_correctors for s in solves) / len(solves))
    assert not wrong, wrong[:3]
    # the rule is exercised: steps whose nCorrectors-th corrector was certainly
    # followed by another (the driving gradient still settling)
    followed = [s for s in solves if s[n_correctors - 1] == "DICPCG"]
    assert followed and all(len(s) > n_correctors for s in followed)


def test_cloud_substeps_do_not_change_the_riser(tmp_path):
    """The template's cloud maxCo of 1 (one parcel sub-step per step unless
    a face is crossed) against OpenFOAM's usual 0.3: the same mixture weight
    and slip to well within the checks above."""
    from foamlib import FoamFile

    results = {}
    for max_co in (0.3, 1.0):
        case = tmp_path / f"maxCo{max_co}"
        params = small_riser()
        write_riser_case(case, params)
        with FoamFile(case / "constant" / "cloudProperties") as cloud:
            cloud["solution"]["maxCo"] = max_co
        run_foam(case, "dsmcParcelFoam", timeout=600)
        data = read_riser(case)
        late = data["time"] > 5 * params.terminal_velocity / G
        results[max_co] = (-data["dpdz"][late].mean(), -data["slip"][late].mean())
    for a, b in zip(results[0.3], results[1.0]):
        assert abs(a - b) / abs(a) < 1e-3
