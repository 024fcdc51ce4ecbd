"""bench/riser at a tiny size: every run it offers works and its
record holds what it prints (the benchmark itself is a script, not a test)."""

from __future__ import annotations

import json
import re
import statistics
import subprocess
import sys

import pytest

from conftest import ROOT
from dsmcparcel.riser import read_riser_parameters

RUNS = ("same", "mppic", "parallel", "halves", "mppic_parallel")


@pytest.fixture(scope="module")
def record(tmp_path_factory):
    work = tmp_path_factory.mktemp("bench")
    command = [sys.executable, str(ROOT / "bench" / "riser"), "--ny", "20", "--nz", "20", "--parcels", "20000",
               "--warmup", "2", "--steps", "20", "--repeat", "2", "--runs", ",".join(RUNS), "--work", str(work), "--keep"]
    result = subprocess.run(command, capture_output=True, text=True, timeout=900)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    path = re.search(r"^record: (\S+)$", result.stdout, re.M).group(1)
    data = json.loads(open(path).read())
    yield data, result.stdout, work
    # a tiny run's record says nothing about performance: do not keep it
    (ROOT / "bench" / "results" / path.rsplit("/", 1)[-1]).unlink(missing_ok=True)


def test_every_run_reports_its_steps(record):
    data, _, _ = record
    assert set(data["runs"]) == set(RUNS)
    for name, run in data["runs"].items():
        assert run["parcels"] == 20000, name
        assert run["per_step_s"] > 0 and len(run["repeats_per_step_s"]) == 2, name
        assert run["ranks"] == (2 if name in ("parallel", "halves", "mppic_parallel") else 1), name


def test_ratios_are_the_quotients_of_the_runs(record):
    data, out, _ = record
    runs, ratios = data["runs"], data["ratios"]
    assert ratios["two_ranks_vs_serial"] == pytest.approx(
        runs["parallel"]["wall_parcel_steps_per_s"] / runs["same"]["wall_parcel_steps_per_s"], rel=1e-12)
    assert ratios["two_halves_vs_serial"] == pytest.approx(
        runs["halves"]["wall_parcel_steps_per_s"] / runs["same"]["wall_parcel_steps_per_s"], rel=1e-12)
    assert ratios["two_ranks_vs_two_halves"] == pytest.approx(
        ratios["two_ranks_vs_serial"] / ratios["two_halves_vs_serial"], rel=1e-12)
    assert ratios["mppic_two_ranks_vs_serial"] == pytest.approx(
        runs["mppic_parallel"]["parcel_steps_per_s"] / runs["mppic"]["parcel_steps_per_s"], rel=1e-12)
    # the slower half sets the pace of the pair
    halves = runs["halves"]
    assert halves["wall_per_step_s"] == max(halves["halves_per_step_s"])
    assert len(ratios["two_ranks_vs_serial_per_round"]) == 2
    # the 2-rank ratio split into the cloud and the rest of the step
    par, same = runs["parallel"], runs["same"]
    assert ratios["two_ranks_cloud_vs_serial"] == pytest.approx(
        same["cloud_wall_per_step_s"] / par["cloud_wall_per_step_s"], rel=1e-12)
    assert ratios["two_ranks_gas_vs_serial"] == pytest.approx(
        (same["wall_per_step_s"] - same["cloud_wall_per_step_s"])
        / (par["wall_per_step_s"] - par["cloud_wall_per_step_s"]), rel=1e-12)
    assert "two_halves_gas_vs_serial" in ratios
    # round by round: each round's runs against each other
    assert ratios["same_physics_vs_mppic_per_round"] == pytest.approx(
        [m / s for m, s in zip(runs["mppic"]["repeats_per_step_s"], runs["same"]["repeats_per_step_s"])], rel=1e-12)
    assert "two_halves_vs_serial" in out and "mppic_two_ranks_vs_serial" in out


def test_typical_step_is_the_median_step_of_the_log(record):
    """The 2-rank ratio by the typical step: each run's median step, from
    the WallClock lines of its log, the median over the repeats."""
    data, _, work = record
    runs, ratios = data["runs"], data["ratios"]
    warmup, steps = runs["same"]["warmup_steps"], runs["same"]["steps_measured"]

    def median_step(log):
        wall = [float(x) for x in re.findall(r"^WallClock = (\S+) s", log.read_text(), re.M)]
        steps_s = sorted(b - a for a, b in zip(wall[warmup - 1:warmup + steps - 1], wall[warmup:warmup + steps]))
        return (steps_s[steps // 2 - 1] + steps_s[steps // 2]) / 2  # steps is even

    # the logs are the last repeat's; the pair's typical step is its slower half's
    assert runs["same"]["repeats_wall_step_median_s"][-1] == pytest.approx(
        median_step(work / "same" / "log.dsmcParcelFoam"), rel=1e-12)
    assert runs["halves"]["repeats_wall_step_median_s"][-1] == pytest.approx(
        max(median_step(work / "halves" / h / "log.dsmcParcelFoam") for h in "ab"), rel=1e-12)
    for key, name in (("two_ranks", "parallel"), ("two_halves", "halves")):
        assert ratios[key + "_vs_serial_typical_step"] == pytest.approx(
            statistics.median(runs["same"]["repeats_wall_step_median_s"])
            / statistics.median(runs[name]["repeats_wall_step_median_s"]),
            rel=1e-12)


def test_halves_are_one_ranks_share(record):
    """Each half is the subdomain a rank gets from the (1 2 1) split: half
    the width and the cells across it, half the parcels, so the same cell
    size and parcels per cell; dsmcParcelFoam holds the same superficial
    velocity in it, so it carries the same mean flow as the full box."""
    data, _, work = record
    full = read_riser_parameters(work / "same")
    for name in ("a", "b"):
        half = read_riser_parameters(work / "halves" / name)
        assert half.width == full.width / 2 and half.ny == full.ny // 2
        assert half.height == full.height and half.nz == full.nz
        assert half.parcels == full.parcels // 2
        assert half.solid_fraction == full.solid_fraction
    same, halves = data["runs"]["same"], data["runs"]["halves"]
    # the cell-mean gas velocity, set by the held superficial velocity
    assert halves["final_mean_gas_velocity_z"] == pytest.approx(same["final_mean_gas_velocity_z"], rel=1e-3)
    # MPPICFoam carries the mixture weight by a fixed jump but does not hold
    # the superficial velocity: close to it over a few steps only
    assert data["runs"]["mppic"]["final_mean_gas_velocity_z"] == pytest.approx(
        same["final_mean_gas_velocity_z"], rel=0.03)


def test_compare_builds_finds_the_same_bytes_and_a_changed_one(tmp_path):
    """bench/compare-builds bitwise: a build against itself is bitwise the
    same on every file its runs write (serial and 2 ranks); a file changed
    in one run's output is named."""
    sys.path.insert(0, str(ROOT / "bench"))
    from riser_bench.compare import compare_outputs

    build = ROOT / "platforms" / "linux64GccDPInt32Opt"
    work = tmp_path / "work"
    command = [sys.executable, str(ROOT / "bench" / "compare-builds"), "bitwise", str(build), str(build),
               "--models", "none", "--end-time-none", "0.01", "--work", str(work), "--keep"]
    result = subprocess.run(command, capture_output=True, text=True, timeout=900)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    assert re.search(r"^none +1 rank\(s\): \d+ steps, \d+ files compared: bitwise the same", result.stdout, re.M)
    assert re.search(r"^none +2 rank\(s\): \d+ steps, \d+ files compared: bitwise the same", result.stdout, re.M)

    old, new = work / "none" / "old-1", work / "none" / "new-1"
    files, problems = compare_outputs(old, new)
    assert any(f.parts[0] == "postProcessing" for f in files) and any(f.name == "U" for f in files)
    assert problems == []
    changed = next(f for f in files if f.name == "riser.dat")
    (new / changed).write_text((new / changed).read_text() + "# one more line\n")
    assert compare_outputs(old, new)[1] == [f"differs: {changed}"]
