"""The coupling filter (constant/gasProperties couplingFilter): real runs of
Test-couplingFilter (the library's filter on a point source) and of
dsmcParcelFoam with the filter selected.

The diffusion filter solves (I - kappa L) phi_{k+1} = phi_k nSteps times with
kappa = width^2/(2 nSteps).  On a uniform periodic mesh its kernel is known
exactly: its Fourier symbol is prod_d 1/(1 + kappa k_h,d^2)^nSteps with
k_h,d^2 = (2 - 2 cos(k_d h_d))/h_d^2 over the solution directions, so its
second moment along each direction is width^2 and its fourth
3 width^4 (1 + 1/nSteps) + width^2 h^2, on the discrete mesh too.  The tests
compare the filtered fields with that kernel, computed here by FFT,
independently of OpenFOAM.
"""

from __future__ import annotations

import dataclasses
import difflib
import os
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFieldFile, FoamFile

from conftest import (assert_restart_continues, copy_committed_case, momentum_balance, read_riser, report, run_foam,
                      tree_digest)
from dsmcparcel.cli import main
from dsmcparcel.riser import PRESET_DIRECTORIES, RiserParameters, read_riser_parameters, write_riser_case
from dsmcparcel.writes import time_names

N_STEPS = 2              # the diffusion filter's default nSteps
SOLVE_TOLERANCE = 1e-6   # its default solver tolerance
TIGHT = 1e-12            # a tolerance that shows the operator, not the solve
ROUND_OFF = 1e-12      # domain sums, relative
MOMENTUM = 1e-6        # the riser's per-step momentum residual, of the mixture weight


# * * * * * * * * * * * * * * * the exact kernel * * * * * * * * * * * * * * #

def exact_kernel(shape: tuple[int, ...], spacing: tuple[float, ...], width: float,
                 n_steps: int = N_STEPS) -> np.ndarray:
    """The diffusion filter's kernel on a uniform periodic grid (weights
    summing to 1, the source at index 0), by FFT of its symbol."""
    kappa = width**2 / (2 * n_steps)
    k_h2 = np.zeros(shape)
    for axis, (n, h) in enumerate(zip(shape, spacing)):
        k = 2 * np.pi * np.fft.fftfreq(n, d=h)
        along = (2 - 2 * np.cos(k * h)) / h**2
        k_h2 = k_h2 + along.reshape([-1 if a == axis else 1 for a in range(len(shape))])
    return np.real(np.fft.ifftn((1 / (1 + kappa * k_h2)) ** n_steps))


def on_grid(values: np.ndarray, centres: np.ndarray, source: np.ndarray, box: np.ndarray,
            axes: list[int]) -> tuple[np.ndarray, list[float]]:
    """Cell values on the grid of the solution directions ``axes``, rolled
    so that the cell at ``source`` is at index 0; and the spacings."""
    indices, shape, spacing = [], [], []
    for d in axes:
        n = len(np.unique(np.round(centres[:, d] / box[d], 9)))
        h = box[d] / n
        i = np.rint((centres[:, d] - source[d]) / h).astype(int) % n
        indices.append(i)
        shape.append(n)
        spacing.append(h)
    grid = np.zeros(shape)
    grid[tuple(indices)] = values
    return grid, spacing


def moments(weights: np.ndarray, spacing: list[float]) -> list[tuple[float, float]]:
    """Second and fourth moment along each axis, about index 0 (minimum image)."""
    out = []
    for axis, h in enumerate(spacing):
        n = weights.shape[axis]
        x = (np.arange(n) - n * np.round(np.arange(n) / n)) * h
        marginal = weights.sum(axis=tuple(a for a in range(weights.ndim) if a != axis))
        out.append((float((marginal * x**2).sum()), float((marginal * x**4).sum())))
    return out


def read_cells(case: Path, time: str, name: str) -> np.ndarray:
    return np.asarray(FoamFieldFile(case / time / name).internal_field, dtype=float)


# * * * * * * * * * * * * * * * * the cases * * * * * * * * * * * * * * * * * #

def set_tolerance(case: Path, tolerance: float) -> None:
    """The filter's solves to ``tolerance`` (its solver sub-dictionary)."""
    with FoamFile(case / "constant" / "gasProperties") as gas:
        gas["couplingFilter", "solver"] = {"tolerance": tolerance}


def filter_box(case: Path, filter_width: float, tolerance: float | None = None, **changes) -> RiserParameters:
    """A riser case's dictionaries and mesh (no parcels) with the filter of
    ``filter_width`` selected; ``changes`` go to RiserParameters."""
    settings = dict(parcels=1, filter_width=filter_width, end_time=0.01, write_interval=0.01) | changes
    params = RiserParameters(**settings)
    write_riser_case(case, params, generate=False)
    if tolerance is not None:
        set_tolerance(case, tolerance)
    run_foam(case, "blockMesh", timeout=120)
    return params


def filter_point_source(case: Path, point: tuple[float, float, float], parallel: int = 0):
    """Test-couplingFilter on ``case``: the log's numbers and the fields."""
    result = run_foam(case, "Test-couplingFilter", "-point", "({} {} {})".format(*point),
                      parallel=parallel, timeout=120)
    numbers = {key: float(value) for key, value in re.findall(r"^(integral\w+|minFiltered) (\S+)$",
                                                                   result.log, re.M)}
    return result, numbers


GRIDS = {
    # Fig. 2's half box, 2.5 mm square cells; the same width on twice the cells
    "40x50": dict(ny=40, nz=50, width=0.1, height=0.125),
    "80x100": dict(ny=80, nz=100, width=0.1, height=0.125),
    # odd counts and cells of different sizes in y and z
    "23x29": dict(ny=23, nz=29, width=0.08, height=0.1),
    # triply periodic: the filter acts along x too
    "3D-16x16x16": dict(nx=16, ny=16, nz=16, width=0.08, height=0.08, depth=0.08),
}


@pytest.mark.parametrize("grid", list(GRIDS))
def test_point_source_takes_the_kernel_of_width_b(tmp_path, grid):
    """A unit point source filtered in the periodic box, solved to 1e-12: the
    field equals the exact kernel (FFT), its second moment along each
    solution direction is b^2 (within 2 %; only the periodic box's wrapping
    of the tails separates them), the fourth moment that of the exact
    kernel, and the domain integral is 1 to round-off."""
    width = 0.0075
    params = filter_box(tmp_path, width, tolerance=TIGHT, **GRIDS[grid])
    box = np.array([params.box.depth, params.width, params.height])
    result, numbers = filter_point_source(tmp_path, (0.6 * box[0], 0.31 * box[1], 0.77 * box[2]))
    axes = [0, 1, 2] if params.nx > 1 else [1, 2]

    centres = read_cells(tmp_path, "0", "C")
    source = read_cells(tmp_path, "0", "phi")
    filtered = read_cells(tmp_path, "0", "phiFiltered")
    cell_volume = np.prod(box) / len(filtered)
    grid_values, spacing = on_grid(filtered * cell_volume, centres, centres[np.argmax(source)], box, axes)
    kernel = exact_kernel(grid_values.shape, tuple(spacing), width)

    kernel_error = np.abs(grid_values - kernel).max() / kernel.max()
    integral_error = abs(numbers["integralAfter"] - numbers["integralBefore"]) / numbers["integralBefore"]
    measured, exact = moments(grid_values, spacing), moments(kernel, spacing)
    second = max(abs(m2 / width**2 - 1) for m2, _ in measured)
    fourth_exact = max(abs(m4 / e4 - 1) for (_, m4), (_, e4) in zip(measured, exact))
    fourth_formula = max(abs(m4 / (3 * width**4 * (1 + 1 / N_STEPS) + width**2 * h**2) - 1)
                         for (_, m4), h in zip(measured, spacing))
    report(f"coupling filter point source {grid}", second, result.wall_time, kernel=kernel_error,
           integral=integral_error, fourth_vs_exact_kernel=fourth_exact, fourth_vs_formula=fourth_formula,
           cells_per_width=width / min(spacing))
    assert second < 0.02
    assert kernel_error < 1e-9
    assert fourth_exact < 1e-8
    assert fourth_formula < 0.05  # the box wraps the tails, which the fourth moment weighs
    assert integral_error < ROUND_OFF
    assert numbers["minFiltered"] >= 0


def test_point_source_at_the_processor_cut_equals_serial(tmp_path):
    """The filter decomposed on 2 ranks, the source next to the cut across y
    (and the kernel across the cyclic pairs too), at the default tolerance:
    the reconstructed field equals the serial one to the solve's tolerance,
    the domain integral is 1 to round-off on both."""
    serial, parallel = tmp_path / "serial", tmp_path / "parallel"
    params = filter_box(serial, 0.005, ny=24, nz=30, width=0.06, height=0.075)
    shutil.copytree(serial, parallel)
    point = (0.5 * params.box.depth, 0.49 * params.width, 0.97 * params.height)
    _, one = filter_point_source(serial, point)
    run_foam(parallel, "decomposePar", timeout=120)
    result, two = filter_point_source(parallel, point, parallel=2)
    run_foam(parallel, "reconstructPar", "-withZero", timeout=120)
    a, b = read_cells(serial, "0", "phiFiltered"), read_cells(parallel, "0", "phiFiltered")
    difference = np.abs(a - b).max() / a.max()
    report("coupling filter serial = 2 ranks", difference, result.wall_time,
           integral_serial=one["integralAfter"] - 1, integral_parallel=two["integralAfter"] - 1)
    assert difference < 10 * SOLVE_TOLERANCE
    assert abs(one["integralAfter"] - 1) < ROUND_OFF and abs(two["integralAfter"] - 1) < ROUND_OFF


# * * * * * * * * * * * * * * * * the solver * * * * * * * * * * * * * * * * #

def filtered_riser(case: Path, **changes) -> RiserParameters:
    """A 10x10-cell riser of 1000 parcels with every seed force, the torque
    and pair-conserving noTimeCounter collisions, a filter of 2 cells."""
    settings = dict(ny=10, nz=10, parcels=1000, width=0.025, height=0.03125, solid_fraction=0.004,
                    end_time=0.02, write_interval=0.01, fluctuation_velocity=0.05,
                    collision_model="noTimeCounter", filter_width=0.005)
    params = RiserParameters(**(settings | changes))
    write_riser_case(case, params)
    return params


def test_one_parcel_is_spread_over_the_kernel(tmp_path):
    """dsmcParcelFoam with a single parcel: the solid fraction the gas sees
    (alphapFiltered) is the parcel's own (alphap, one cell) filtered by the
    exact kernel, with the same domain sum; the parcels see the gas
    velocity filtered by the same kernel (UFiltered)."""
    width = 0.005
    params = filtered_riser(tmp_path, ny=20, nz=24, width=0.05, height=0.06, parcels=1, solid_fraction=1e-4,
                            end_time=0.004, write_interval=0.004, collision_model="none", filter_width=width)
    result = run_foam(tmp_path, "dsmcParcelFoam", timeout=120)
    run_foam(tmp_path, "postProcess", "-func", "writeCellCentres", "-latestTime", timeout=120)
    time = time_names(tmp_path)[-1]
    alphap, filtered = read_cells(tmp_path, time, "alphap"), read_cells(tmp_path, time, "alphapFiltered")
    centres = read_cells(tmp_path, time, "C")
    box = np.array([params.box.depth, params.width, params.height])
    grid_values, spacing = on_grid(filtered / alphap.sum(), centres, centres[np.argmax(alphap)], box, [1, 2])
    kernel = exact_kernel(grid_values.shape, tuple(spacing), width)
    kernel_error = np.abs(grid_values - kernel).max() / kernel.max()
    sum_error = abs(filtered.sum() / alphap.sum() - 1)
    second = max(abs(m2 / width**2 - 1) for m2, _ in moments(grid_values, spacing))
    assert (alphap > 0).sum() == 1

    # UFiltered: the in-plane components of U through the same kernel
    U, UFiltered = read_cells(tmp_path, time, "U"), read_cells(tmp_path, time, "UFiltered")
    velocity_error = 0.0
    for d in (1, 2):
        u, _ = on_grid(U[:, d], centres, centres[0], box, [1, 2])
        uf, _ = on_grid(UFiltered[:, d], centres, centres[0], box, [1, 2])
        exact = np.real(np.fft.ifftn(np.fft.fftn(u) * np.fft.fftn(exact_kernel(u.shape, tuple(spacing), width))))
        velocity_error = max(velocity_error, np.abs(uf - exact).max() / max(np.abs(u - u.mean()).max(), 1e-300))
    report("coupling filter one parcel", second, result.wall_time, kernel=kernel_error, sum=sum_error,
           velocity=velocity_error)
    assert second < 0.02
    assert kernel_error < 100 * SOLVE_TOLERANCE
    assert velocity_error < 100 * SOLVE_TOLERANCE
    assert sum_error < ROUND_OFF


@pytest.mark.parametrize("dimension", ["2D", "3D"])
def test_filtered_riser_conserves_momentum_every_step(tmp_path, dimension):
    """Every seed force, the torque and noTimeCounter (pair-conserving)
    collisions: with the filter the per-step momentum residual stays below
    1e-6 of the mixture weight, as it does without it; the superficial
    velocity is held; the filtered solid fraction keeps the particles' volume
    at every write; no parcel is lost."""
    changes = {"nx": 5, "depth": 0.0125} if dimension == "3D" else {}
    residuals = {}
    for name, width in (("filter", 0.005), ("none", None)):
        case = tmp_path / name
        params = filtered_riser(case, filter_width=width, **changes)
        result = run_foam(case, "dsmcParcelFoam", timeout=300)
        data = read_riser(case)
        residuals[name] = float(momentum_balance(params, data)[0].max())
        assert np.all(data["parcels"] == params.parcels)
        assert np.abs(data["Us"] / params.superficial_velocity - 1).max() < 1e-6
    volume_error = 0.0
    for time in time_names(tmp_path / "filter")[1:]:
        alphap = read_cells(tmp_path / "filter", time, "alphap")
        filtered = read_cells(tmp_path / "filter", time, "alphapFiltered")
        volume_error = max(volume_error, abs(filtered.sum() / alphap.sum() - 1))
    report(f"coupling filter riser momentum {dimension}", residuals["filter"], result.wall_time,
           without_filter=residuals["none"], particle_volume=volume_error)
    assert residuals["filter"] < MOMENTUM and residuals["none"] < MOMENTUM
    assert volume_error < ROUND_OFF


@pytest.mark.parametrize("split", [(1, 2, 1), (1, 1, 2)], ids=["across-y", "across-z"])
def test_filtered_riser_serial_equals_two_ranks(tmp_path, split):
    """No collisions (no random streams): the decomposed run with the filter
    solving across the processor cut gives the serial riser statistics and
    fields to the solves' tolerances, the domain sums to round-off."""
    serial, parallel = tmp_path / "serial", tmp_path / "parallel"
    params = filtered_riser(serial, collision_model="none", end_time=0.01, write_interval=0.01)
    shutil.copytree(serial, parallel)
    with FoamFile(parallel / "system" / "decomposeParDict") as decomposition:
        decomposition["coeffs", "n"] = list(split)
    run_foam(serial, "dsmcParcelFoam", timeout=300)
    run_foam(parallel, "decomposePar", timeout=120)
    result = run_foam(parallel, "dsmcParcelFoam", timeout=300, parallel=2)
    run_foam(parallel, "reconstructPar", timeout=120)
    a, b = read_riser(serial), read_riser(parallel)
    assert len(a) == len(b) and np.all(b["parcels"] == params.parcels)
    statistics = max(np.abs(b[name] - a[name]).max() / np.abs(a[name]).max() for name in ("dpdz", "particle", "slip"))
    time = time_names(serial)[-1]
    fields = {}
    for name in ("alphapFiltered", "UFiltered", "alphap"):
        x, y = read_cells(serial, time, name), read_cells(parallel, time, name)
        fields[name] = float(np.abs(x - y).max() / np.abs(x).max())
    sums = abs(read_cells(parallel, time, "alphapFiltered").sum() / read_cells(serial, time, "alphapFiltered").sum() - 1)
    report(f"coupling filter riser serial = 2 ranks {split}", statistics, result.wall_time, sums=sums,
           **{f"field_{k}": v for k, v in fields.items()})
    assert statistics < 100 * SOLVE_TOLERANCE
    assert max(fields.values()) < 100 * SOLVE_TOLERANCE
    assert sums < ROUND_OFF


def test_filtered_riser_restart_continues_the_run(tmp_path):
    """A restart with the filter continues the run: UFiltered, the one
    filtered field carried from step to step, is rebuilt from the written U
    (riser.dat after the restart equals the continuous run's, as
    conftest.assert_restart_continues asks of every restart)."""
    params = RiserParameters(ny=10, nz=10, parcels=1000, width=0.025, height=0.03125, solid_fraction=0.004,
                             fluctuation_velocity=0.05, end_time=0.03, write_interval=0.015,
                             collision_model="modifiedNanbu", filter_width=0.005)
    assert_restart_continues(tmp_path, params)


def test_none_writes_nothing_new_and_equals_no_keyword(tmp_path):
    """couplingFilter { type none; } (what the template writes) and no
    couplingFilter at all give bitwise the same fields, parcels and
    riser.dat, and neither writes alphapFiltered or UFiltered."""
    explicit, absent = tmp_path / "explicit", tmp_path / "absent"
    filtered_riser(explicit, filter_width=None)
    assert FoamFile(explicit / "constant" / "gasProperties")["couplingFilter", "type"] == "none"
    shutil.copytree(explicit, absent)
    with FoamFile(absent / "constant" / "gasProperties") as gas:
        del gas["couplingFilter"]
    for case in (explicit, absent):
        run_foam(case, "dsmcParcelFoam", timeout=300)
    one, other = tree_digest(explicit), tree_digest(absent)
    assert {k for k in one if one[k] != other.get(k)} == {"constant/gasProperties"}
    assert one.keys() == other.keys()
    written = {p.name for p in explicit.rglob("*") if p.is_file()}
    assert not {"alphapFiltered", "UFiltered"} & written


REFERENCE = os.environ.get("DSMCPARCEL_REFERENCE_PLATFORM")


@pytest.mark.skipif(not REFERENCE, reason="DSMCPARCEL_REFERENCE_PLATFORM (a build without the coupling "
                    "filter: its platforms/linux64GccDPInt32Opt) not given")
def test_none_is_bitwise_the_build_without_the_filter(tmp_path):
    """The tutorial's dictionaries as the template writes them now (with
    couplingFilter none) run by this build, and the tutorial's dictionaries
    without the keyword run by a build that has no filter: the same fields,
    parcels and riser.dat, bit for bit (a 20-step prefix of the tutorial)."""
    ours, theirs = tmp_path / "ours", tmp_path / "theirs"
    copy_committed_case(PRESET_DIRECTORIES["tutorial"], ours)
    with FoamFile(ours / "system" / "controlDict") as control:
        control["endTime"] = 0.02
        control["writeInterval"] = 0.01
    shutil.copytree(ours, theirs)
    with FoamFile(theirs / "constant" / "gasProperties") as gas:
        del gas["couplingFilter"]
    for case in (ours, theirs):
        run_foam(case, "blockMesh", timeout=120)
        assert main(["init-cloud", str(case)]) == 0
    run_foam(ours, "dsmcParcelFoam", timeout=600)
    reference = Path(REFERENCE)
    run_foam(theirs, str(reference / "bin" / "dsmcParcelFoam"), timeout=600, wrapper=(
        "env", f"LD_LIBRARY_PATH={reference / 'lib'}:{os.environ.get('LD_LIBRARY_PATH', '')}"))
    digest = {k: v for k, v in tree_digest(ours).items() if not k.startswith("constant/")}
    assert digest == {k: v for k, v in tree_digest(theirs).items() if not k.startswith("constant/")}


# * * * * * * * * * * * * * * * * bad input * * * * * * * * * * * * * * * * * #

def assert_refused(case: Path, result, *phrases: str) -> None:
    """A FatalIOError that names the dictionary and the keyword: exit 1, no
    stack trace, nothing written."""
    assert result.returncode == 1, f"exit {result.returncode}:\n{result.log[-2000:]}"
    assert "FOAM FATAL IO ERROR" in result.log and "printStack" not in result.log
    assert "constant/gasProperties" in result.log
    for phrase in phrases:
        assert phrase in result.log, result.log[-2000:]
    assert time_names(case)[1:] == [] and not (case / "postProcessing").exists()


@pytest.mark.parametrize("entries, phrases", [
    ({"type": "diffusion", "width": -0.005}, ["width", "must be positive"]),
    ({"type": "diffusion", "width": 0}, ["width", "must be positive"]),
    ({"type": "diffusion", "width": 0.02}, ["width", "larger than half the box"]),
    ({"type": "diffusion"}, ["width", "not found"]),
    ({"type": "wavelet", "width": 0.005}, ["Unknown couplingFilter type wavelet", "keyword type", "diffusion"]),
    ({"width": 0.005}, ["type", "not found"]),
    ({"type": "diffusion", "width": 0.005, "nSteps": 0}, ["nSteps", "at least 1"]),
], ids=["negative", "zero", "beyond-half-the-box", "no-width", "unknown-type", "no-type", "no-steps"])
def test_bad_filter_is_refused_before_anything_is_written(tmp_path, entries, phrases):
    filtered_riser(tmp_path, end_time=0.01, write_interval=0.01)
    with FoamFile(tmp_path / "constant" / "gasProperties") as gas:
        gas["couplingFilter"] = entries
    result = run_foam(tmp_path, "dsmcParcelFoam", timeout=120, check=False)
    assert_refused(tmp_path, result, "couplingFilter", *phrases)


def test_width_below_a_cell_is_warned_once(tmp_path):
    filtered_riser(tmp_path, end_time=0.005, write_interval=0.005, filter_width=0.001)
    result = run_foam(tmp_path, "dsmcParcelFoam", timeout=300)
    assert result.log.count("below the mean cell size") == 1
    assert "width 0.001 m is below the mean cell size 0.0027950849" in result.log


@pytest.mark.parametrize("value, phrase", [("-0.005", "must be positive"), ("0", "must be positive"),
                                           ("0.07", "larger than half the box")])
def test_case_writer_refuses_a_bad_width(tmp_path, value, phrase):
    with pytest.raises(SystemExit) as refusal:
        main(["case", "tutorial", str(tmp_path / "case"), "--filter-width", value])
    message = str(refusal.value.code)
    assert phrase in message and "filter_width" in message and "\n" not in message
    assert not (tmp_path / "case").exists()


# * * * * * * * * * * * * * * * the case writer * * * * * * * * * * * * * * * #

def test_case_writer_sets_the_filter_and_reads_it_back(tmp_path):
    """--filter-width changes the couplingFilter lines of gasProperties only;
    read_riser_parameters reads the width back; dataclasses.replace sets it."""
    committed = copy_committed_case(PRESET_DIRECTORIES["tutorial"], tmp_path / "committed")
    variant = tmp_path / "variant"
    assert main(["case", "tutorial", str(variant), "--filter-width", "0.0075", "--dictionaries-only"]) == 0
    changed = {}
    for path in committed.rglob("*"):
        if path.is_file():
            name = str(path.relative_to(committed))
            old, new = path.read_text().splitlines(), (variant / name).read_text().splitlines()
            if old != new:
                changed[name] = [line for line in difflib.unified_diff(old, new, lineterm="", n=0)
                                 if line[:1] in "+-" and line[:3] not in ("+++", "---")]
    assert changed == {"constant/gasProperties": ["-    type            none;",
                                                  "+    type            diffusion;",
                                                  "+    width           0.0075;"]}
    params = read_riser_parameters(variant)
    assert params.filter_width == 0.0075
    assert read_riser_parameters(committed).filter_width is None
    assert dataclasses.replace(params, filter_width=0.01).filter_width == 0.01
    with pytest.raises(ValueError, match="filter_width"):
        dataclasses.replace(params, filter_width=-1.0)
