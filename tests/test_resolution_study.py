"""The riser resolution study end to end (studies/riser_resolution.py's main) on a tiny sweep:
two parcels-per-cell values and two seeds around the reference, 0.2 s each (about 10 tau_R).

Checked against what the study promises: every run's statistics with their
intervals and wall time in record.json, README.md and the error plots; a
second invocation reruns nothing; a run left partial is completed without
touching the finished one, and then equals the same run made in one go (to
the restart's round-off, 1e-8 as in test_riser.py); bad input stops with exit
code 2 and one line before any run folder exists.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import shutil
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from conftest import mixture_weight, report
from dsmcparcel.batchmeans import batch_mean
from dsmcparcel.runs import execute_run, read_record
from dsmcparcel.runstats import read_riser_series

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "studies"))

from riser_resolution import main  # noqa: E402  (studies/riser_resolution.py, the driver)
from riser_resolution_study.matrix import study_specs  # noqa: E402
from riser_resolution_study.results import STATISTICS  # noqa: E402

END_TIME, WRITE_INTERVAL, SNAPSHOT_INTERVAL = 0.2, 0.1, 0.01
TIMES = ["--end-time", str(END_TIME), "--write-interval", str(WRITE_INTERVAL),
         "--snapshot-interval", str(SNAPSHOT_INTERVAL), "--progress-interval", "600"]
AXES = ["--axis", "parcels_per_cell=1,2", "--axis", "seed=1,2"]
PNG = b"\x89PNG\r\n\x1a\n"
# Riser statistics every run has (the cluster ones can be undefined in so short a run)
RISER_STATISTICS = ("slip_velocity", "normalised_variance", "relative_variance", "driving_gradient")


def call(argv: list[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(argv)
    return code, out.getvalue(), err.getvalue()


def files_state(folder: Path) -> dict[str, tuple[int, int]]:
    return {str(p.relative_to(folder)): (p.stat().st_size, p.stat().st_mtime_ns)
            for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    base = tmp_path_factory.mktemp("resolution")
    runs, results = base / "runs", base / "results"
    start = time.perf_counter()
    code, out, err = call([*AXES, *TIMES, "--runs", str(runs), "--results", str(results)])
    assert code == 0, err
    specs, along = study_specs({"parcels_per_cell": [1, 2], "seed": [1, 2]}, end_time=END_TIME,
                               write_interval=WRITE_INTERVAL, snapshot_interval=SNAPSHOT_INTERVAL)
    return runs, results, specs, along, out, time.perf_counter() - start


def test_sweep_records_every_run_with_its_statistics(sweep):
    runs, results, specs, along, out, wall = sweep
    names = sorted(s.name for s in specs)
    # the seed axis varies the seed around the reference (25 parcels per cell)
    assert names == sorted(["ppc1-cells40-P0.2-seed1-box1", "ppc2-cells40-P0.2-seed1-box1",
                            "ppc25-cells40-P0.2-seed1-box1", "ppc25-cells40-P0.2-seed2-box1"])
    document = json.loads((results / "record.json").read_text())
    assert document["study"] == "riser_resolution"
    assert document["runs_finished"] == names and document["runs_missing"] == []
    assert document["axes"] == along
    assert set(document["errors"]) == {"parcels_per_cell", "seed"}
    for spec in specs:
        run = document["runs"][spec.name]
        record = read_record(runs / spec.name)
        assert record["status"] == "finished"
        assert run["wall_time"] == pytest.approx(record["wall_time"]) and run["wall_time"] > 0
        for stat in STATISTICS:
            assert {"value", "ci95"} <= set(run["statistics"][stat]), (spec.name, stat)
        for stat in RISER_STATISTICS:
            value, ci = run["statistics"][stat]["value"], run["statistics"][stat]["ci95"]
            assert math.isfinite(value) and math.isfinite(ci) and ci > 0, (spec.name, stat)
        # the run's own file traces it: spec, seed, commit, wall time
        own = json.loads((results / "runs" / f"{spec.name}.json").read_text())
        assert own["record"]["spec"] == spec.fingerprint()
        assert own["record"]["spec"]["params"]["seed"] == spec.params.seed
        assert all(s["commit"] not in ("", "unknown") for s in own["record"]["segments"])
        assert own["wall_time"] == pytest.approx(record["wall_time"])
        # the recorded values are the batch means of the run's own riser series over the recorded
        # window (10 batches): the same numbers to round-off
        series = read_riser_series(runs / spec.name)
        window = series["time"] >= run["window"]["start"]
        assert series["time"][-1] == pytest.approx(run["window"]["end"])
        for stat, column in (("slip_velocity", "slip"), ("driving_gradient", "dpdz"),
                             ("normalised_variance", "normalisedVariance")):
            expected = batch_mean(series["time"][window], series[column][window], 10)
            assert run["statistics"][stat]["value"] == pytest.approx(expected.mean, rel=1e-12), stat
            assert run["statistics"][stat]["ci95"] == pytest.approx(expected.half_width, rel=1e-12), stat
        # the driving gradient is of the mixture's weight (81.6 Pa/m): after 10 tau_R the particles
        # still settle into clusters (measured 78-80 Pa/m, batch lag-1 correlation 0.5-0.9), so
        # only within 10 %
        weight = mixture_weight(spec.params)
        assert abs(-run["statistics"]["driving_gradient"]["value"] / weight - 1) < 0.1, spec.name
    # each cheapest setting carries its cost per second of simulated time
    by_name = {s.name: s for s in specs}
    for table in ("cheapest_within_5_percent", "cheapest_within_statistical_error"):
        for by_axis in document[table].values():
            for v in by_axis.values():
                if v and "run" in v:
                    assert v["wall_per_simulated_second"] == pytest.approx(
                        document["runs"][v["run"]]["wall_time"] / by_name[v["run"]].params.end_time)
    readme = (results / "README.md").read_text()
    assert all(name in readme for name in names)
    assert "per simulated s" in readme
    for stat in STATISTICS:
        assert f"error_{stat}.png" in document["plots"]
    for plot in document["plots"]:
        assert (results / plot).read_bytes()[:8] == PNG
        assert plot in readme
    assert "4 runs, 0 finished, 4 to run" in out
    report("resolution sweep (4 runs, 0.2 s)", 0.0, wall,
           run_walls=sum(document["runs"][n]["wall_time"] for n in names))


def test_second_invocation_reruns_nothing(sweep):
    runs, results, specs, _, _, _ = sweep
    cases = {s.name: files_state(runs / s.name) for s in specs}
    analyses = files_state(results / "runs")
    code, out, err = call([*AXES, *TIMES, "--runs", str(runs), "--results", str(results)])
    assert code == 0, err
    assert "4 runs, 4 finished, 0 to run" in out
    assert {s.name: files_state(runs / s.name) for s in specs} == cases
    assert files_state(results / "runs") == analyses  # the cached analyses are reused
    assert all(len(read_record(runs / s.name)["segments"]) == 1 for s in specs)


def test_analyse_writes_results_without_running(sweep):
    runs, results, specs, _, _, _ = sweep
    cases = {s.name: files_state(runs / s.name) for s in specs}
    (results / "record.json").unlink()
    code, _, err = call([*AXES, *TIMES, "--runs", str(runs), "--results", str(results), "--analyse"])
    assert code == 0, err
    document = json.loads((results / "record.json").read_text())
    assert len(document["runs_finished"]) == 4
    assert {s.name: files_state(runs / s.name) for s in specs} == cases


def test_partial_run_is_completed_without_rerunning_the_finished_one(sweep, tmp_path):
    source, _, _, _, _, _ = sweep
    specs, _ = study_specs({"parcels_per_cell": [1, 2]}, end_time=END_TIME, write_interval=WRITE_INTERVAL,
                           snapshot_interval=SNAPSHOT_INTERVAL)
    by_ppc = {round(s.params.parcels / (s.params.ny * s.params.nz)): s for s in specs}
    runs, results = tmp_path / "runs", tmp_path / "results"
    done, left = by_ppc[1], by_ppc[2]  # the cheaper run (fewer, longer steps) is the one left partial
    shutil.copytree(source / done.name, runs / done.name)
    finished_before = files_state(runs / done.name)
    start = time.perf_counter()
    partial = execute_run(runs / left.name, left, stop_at=0.1)
    assert partial["status"] == "partial"

    code, out, err = call(["--axis", "parcels_per_cell=1,2", *TIMES, "--runs", str(runs), "--results", str(results)])
    assert code == 0, err
    assert "2 runs, 1 finished, 1 to run" in out
    assert files_state(runs / done.name) == finished_before
    completed = read_record(runs / left.name)
    assert completed["status"] == "finished" and len(completed["segments"]) == 2
    assert completed["segments"][1]["start_time"] == pytest.approx(0.1)
    document = json.loads((results / "record.json").read_text())
    assert document["runs_finished"] == sorted(s.name for s in specs)
    # the run completed from its partial state is the run made in one go by the sweep
    a = read_riser_series(source / left.name)
    b = read_riser_series(runs / left.name)
    assert len(a["time"]) == len(b["time"]) and np.all(np.diff(b["time"]) > 0)
    np.testing.assert_allclose(b["time"], a["time"], rtol=1e-12)
    for name in ("dpdz", "slip", "normalisedVariance"):
        np.testing.assert_allclose(b[name], a[name], rtol=1e-8, err_msg=name)
    report("resolution run completed from partial vs in one go",
           float(np.max(np.abs(b["dpdz"] / a["dpdz"] - 1))), time.perf_counter() - start)


def test_default_study_sweeps_again_in_fig2_box():
    """The statistics follow the box, so the parcels-per-cell and cells axes are swept again in
    Fig. 2's box (0.2 x 0.25 m, same cell size): around the box axis's own Fig. 2 box run, each
    run there with Fig. 2's cells and four times the reference box's parcels at the same setting."""
    specs, along = study_specs()
    by_name = {s.name: s.params for s in specs}
    fig2_reference = along["box"][-1]
    assert set(along) >= {"parcels_per_cell@box2", "cells@box2"}
    for sweep in ("parcels_per_cell@box2", "cells@box2"):
        assert fig2_reference in along[sweep]
        for name in along[sweep]:
            params = by_name[name]
            assert (params.width, params.height) == pytest.approx((0.2, 0.25))
    assert len(along["parcels_per_cell@box2"]) >= 4
    half = by_name[along["parcels_per_cell"][0]]   # 6 parcels per cell, half box
    fig2 = by_name[along["parcels_per_cell@box2"][0]]
    assert fig2.parcels == 4 * half.parcels and (fig2.ny, fig2.nz) == (2 * half.ny, 2 * half.nz)
    # an explicit --axis sweeps only what it names
    assert not any("@" in sweep for sweep in study_specs({"seed": [1, 2]})[1])


def test_errors_of_a_fig2_box_sweep_against_its_own_finest_run():
    """axis_errors on planted statistics: a sweep named <axis>@box2 is ordered and judged by its
    axis (more parcels per cell is finer) and kept apart from the half box's sweep of that axis."""
    from riser_resolution_study.results import axis_errors

    names = {"parcels_per_cell": ["a6", "a25"], "parcels_per_cell@box2": ["b25", "b6"]}
    values = {"a6": 6, "a25": 25, "b6": 6, "b25": 25}
    planted = {"a6": 1.0, "a25": 2.0, "b6": 3.0, "b25": 4.0}
    per_run = {n: {"statistics": {stat: {"value": planted[n], "ci95": 0.01} for stat in STATISTICS}}
               for n in values}
    axis_values = {n: {"parcels_per_cell": v} for n, v in values.items()}
    errors = axis_errors(names, per_run, axis_values)
    half, fig2 = errors["parcels_per_cell"]["slip_velocity"], errors["parcels_per_cell@box2"]["slip_velocity"]
    assert half["converged"] == 2.0 and fig2["converged"] == 4.0
    assert [r["run"] for r in fig2["runs"]] == ["b6", "b25"]
    assert fig2["runs"][0]["error"] == pytest.approx(0.25)


@pytest.mark.parametrize(
    ("argv", "names"),
    [
        (["--axis", "foo=1,2"], ["foo"]),
        (["--axis", "seed="], ["seed", "empty"]),
        (["--axis", "parcels_per_cell=0.5"], ["parcels_per_cell", "0.5"]),
        (["--axis", "cells=2.5"], ["cells", "2.5"]),
        (["--axis", "max_collision_probability=0,0.2"], ["max_collision_probability", "0"]),
        (["--axis", "seed=1", "--end-time", "-1"], ["end_time"]),
        (["--axis", "seed=1", "--snapshot-interval", "0"], ["snapshot_interval"]),
        (["--axis", "seed=1", "--end-time", "0.3", "--write-interval", "1"], ["write_interval"]),
        (["--axis", "seed=1", "--np", "0"], ["ranks"]),
        (["--axis", "seed=1", "--fig2-box-axis", "box=1,2"], ["box", "Fig. 2"]),
        (["--axis", "seed=1", "--fig2-box-axis", "cells=1"], ["cells", "1"]),
    ],
    ids=["unknown-axis", "empty-list", "ppc-below-one", "fractional-cells", "probability-0", "negative-end-time",
         "zero-snapshot-interval", "write-after-end", "zero-ranks", "box-around-fig2-box",
         "fig2-box-one-cell"],
)
def test_bad_input_exits_2_with_one_line_before_any_run(tmp_path, argv, names):
    runs, results = tmp_path / "runs", tmp_path / "results"
    code, out, err = call([*argv, "--runs", str(runs), "--results", str(results)])
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    for name in names:
        assert name in lines[0]
    assert "Traceback" not in err
    assert not runs.exists() and not results.exists()
