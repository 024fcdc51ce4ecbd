"""The cluster-size campaign of Tanaka et al. end to end (studies/cluster_campaign.py's
main, cluster_campaign_study.results) on a tiny matrix, and its power-law fit on synthetic points.

- The tiny campaign: the 61.3 and 200 um risers at solid fraction 0.004 on
  12 x 12 cells, 4 parcels per cell, 10 relaxation times (a few seconds a
  run), and one grid variant (4 x 4 cells).  Every stage's output is checked
  against the runs it came from: record.json (power laws, every run's d_cl
  distribution and wall time), README.md, the four figures, each run's own
  JSON (spec, seed, commit, wall time); a second invocation reruns nothing;
  bad input, and a results folder of another matrix, stop with exit code 2
  and one line before anything runs.
- power_law_of: an exponent planted in points d = C l_R^k exp(noise) at the
  three relaxation distances of Tanaka et al. (3.61e-3, 0.120, 0.920 m) is inside
  the 95 % interval at its nominal rate, and a planted 0.3 is told apart
  from the 0.5 of Tanaka et al.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from scipy import stats

from conftest import report
from conftest import ROOT
from dsmcparcel.runs import read_record
from dsmcparcel.sweep import SweepError, run_matrix

sys.path.insert(0, str(ROOT / "studies"))

from cluster_campaign import main  # noqa: E402  (studies/cluster_campaign.py, the driver)
from cluster_campaign_study import results as campaign_results  # noqa: E402
from cluster_campaign_study.matrix import SIZES, STUDY, campaign_specs, relaxation_distance_of  # noqa: E402
from cluster_campaign_study.results import power_law_of, write_results  # noqa: E402

CELLS, PPC, RELAXATION_TIMES = 12, 4, 30  # 30 tau_R: V clusters in at least two batches of each run (20 gave one in a realisation)
TINY = ["--sizes", "d61um,d200um", "--fractions", "0.004", "--no-grid-variants", "--no-box-variants",
        "--cells", str(CELLS),
        "--parcels-per-cell", str(PPC), "--relaxation-times", str(RELAXATION_TIMES), "--progress-interval", "600"]
FIGURES = ("fig5_size_vs_solid_fraction.png", "fig6_size_vs_relaxation_distance.png",
           "fig3_V_inverse_V_velocities.png", "slip_vs_clustering_degree.png")
PNG = b"\x89PNG\r\n\x1a\n"
TANAKA_L_R = {"d61um": 3.61e-3, "d200um": 0.120, "d500um": 0.920}


def files_state(folder: Path) -> dict[str, tuple[int, int]]:
    """Every file of a folder with its size and modification time (ns)."""
    return {str(p.relative_to(folder)): (p.stat().st_size, p.stat().st_mtime_ns)
            for p in sorted(folder.rglob("*")) if p.is_file()}


def head_commit() -> str:
    return subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True, text=True,
                          check=True).stdout.strip()


def call(argv: list[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(argv)
    return code, out.getvalue(), err.getvalue()


@contextlib.contextmanager
def reference_grid(cells: int):
    """campaign_results takes the reference grid to be matrix.REFERENCE_CELLS (40) whatever
    --cells says; the tiny campaign's reference grid is ``cells``.  (The test around the bug of
    test_results_of_a_campaign_on_other_cells.)"""
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(campaign_results, "REFERENCE_CELLS", cells)
        yield


@pytest.fixture(scope="module")
def tiny_campaign(tmp_path_factory):
    base = tmp_path_factory.mktemp("campaign")
    runs, results = base / "runs", base / "results"
    start = time.perf_counter()
    with reference_grid(CELLS):
        code, out, err = call([*TINY, "--runs", str(runs), "--results", str(results)])
    assert code == 0, err
    specs, what = campaign_specs(["d61um", "d200um"], {"d61um": [0.004], "d200um": [0.004]}, {}, {},
                                 relaxation_times=RELAXATION_TIMES, parcels_per_cell=PPC, cells=CELLS)
    return runs, results, specs, what, out, time.perf_counter() - start


def test_tiny_campaign_writes_every_stage(tiny_campaign):
    runs, results, specs, what, out, wall = tiny_campaign
    names = sorted(s.name for s in specs)
    assert names == ["d200um-alpha0.004-cells12", "d61um-alpha0.004-cells12"]
    assert "2 runs, 0 finished, 2 to run" in out
    document = json.loads((results / "record.json").read_text())
    assert document["study"] == STUDY
    assert document["runs_finished"] == names and document["runs_missing"] == []

    walls = 0.0
    for spec in specs:
        run = document["runs"][spec.name]
        record = read_record(runs / spec.name)
        assert record["status"] == "finished"
        assert run["wall_time"] == pytest.approx(record["wall_time"]) and run["wall_time"] > 0
        walls += record["wall_time"]
        assert run["size"] == what[spec.name].size and run["cells"] == CELLS and run["solid_fraction"] == 0.004
        assert run["relaxation_distance"] == pytest.approx(TANAKA_L_R[run["size"]], rel=3e-3)
        dist = run["d_cl_distribution"]
        assert dist["n_V"] == len(dist["values"]) > 0
        values = np.array(dist["values"])
        assert dist["median"] == pytest.approx(np.median(values), rel=1e-12)
        assert dist["p10"] <= dist["median"] <= dist["p90"]
        cell = spec.params.width / spec.params.ny
        assert dist["median_cells"] == pytest.approx(dist["median"] / cell, rel=1e-12)
        # every run as long as asked, its window within it
        # (the solver stops within half a step of endTime: Time::run)
        assert run["window"]["end"] == pytest.approx(spec.params.end_time, abs=spec.params.max_delta_t)
        assert 0 <= run["window"]["start"] < run["window"]["end"]
        # each run's own file traces it: its spec, seed, commit and wall time
        own = json.loads((results / "runs" / f"{spec.name}.json").read_text())
        assert own["record"]["spec"] == spec.fingerprint()
        assert own["record"]["spec"]["params"]["seed"] == spec.params.seed == 1
        assert all(s["commit"].startswith(head_commit()) for s in own["record"]["segments"])
        assert own["wall_time"] == pytest.approx(record["wall_time"])
        assert own["d_cl_distribution"] == dist
    assert document["total_wall_time"] == pytest.approx(walls)

    fits = document["power_laws"]
    assert {"reference grid, every valid run", "reference grid, every run", "reference grid, alpha 0.004"} <= set(fits)
    fit = fits["reference grid, every run"]
    assert fit is not None and fit["points"] == 2 and fit["method"].endswith("absolute sigma")
    assert fit["exponent_ci95_low"] < fit["exponent"] < fit["exponent_ci95_high"]
    # two points: the exponent is the slope between the runs' geometric-mean widths
    d = {s.name: math.exp(document["runs"][s.name]["statistics"]["log_d_cl"]["value"]) for s in specs}
    slope = math.log(d["d200um-alpha0.004-cells12"] / d["d61um-alpha0.004-cells12"]) / math.log(
        relaxation_distance_of("d200um") / relaxation_distance_of("d61um"))
    assert fit["exponent"] == pytest.approx(slope, rel=1e-9)

    assert document["figures"] == list(FIGURES)
    readme = (results / "README.md").read_text()
    for figure in FIGURES:
        assert (results / figure).read_bytes()[:8] == PNG
        assert figure in readme
    assert all(name in readme for name in names)
    report(f"tiny campaign (2 runs, {RELAXATION_TIMES} tau_R)", 0.0, wall, run_walls=walls, exponent=fit["exponent"])


def test_second_invocation_reruns_nothing(tiny_campaign):
    runs, results, specs, _, _, _ = tiny_campaign
    before = {s.name: files_state(runs / s.name) for s in specs}
    with reference_grid(CELLS):
        code, out, err = call([*TINY, "--runs", str(runs), "--results", str(results)])
    assert code == 0, err
    assert "2 runs, 2 finished, 0 to run" in out
    assert {s.name: files_state(runs / s.name) for s in specs} == before


def test_grid_variant_is_run_and_analysed(tiny_campaign, tmp_path):
    runs, _, _, _, _, _ = tiny_campaign
    specs, what = campaign_specs(["d61um"], {"d61um": [0.004]}, {"d61um": (0.004, (4,))}, {},
                                 relaxation_times=RELAXATION_TIMES, parcels_per_cell=PPC, cells=CELLS)
    assert sorted(s.name for s in specs) == ["d61um-alpha0.004-cells12", "d61um-alpha0.004-cells4"]
    reference = runs / "d61um-alpha0.004-cells12"
    before = files_state(reference)
    results = tmp_path / "results"
    records = run_matrix(STUDY, specs, results, runs, say=lambda _: None)
    assert files_state(reference) == before  # the reference-grid run is shared, not rerun
    variant = records["d61um-alpha0.004-cells4"]
    assert variant["status"] == "finished" and variant["spec"]["params"]["ny"] == 4
    assert variant["spec"]["params"]["width"] == pytest.approx(read_record(reference)["spec"]["params"]["width"])
    with reference_grid(CELLS):
        document = write_results(specs, what, runs, results, say=lambda _: None)
    assert document["runs_finished"] == sorted(what)
    run = document["runs"]["d61um-alpha0.004-cells4"]
    assert run["metric_thresholds"] is not None and run["common_grid"] is not None
    assert (results / "runs" / "d61um-alpha0.004-cells4.metric.json").is_file()
    # the reference-grid run beside it is analysed on the variant's grid too (12 = 3 x 4 cells)
    assert document["runs"]["d61um-alpha0.004-cells12"]["common_grid"]["analysis_grid"]["coarsen"] == 3
    assert {"4 x 4 cells (thresholds in cells)", "4 x 4 cells (thresholds in metres)",
            f"{CELLS} x {CELLS} cells (thresholds in cells)"} <= set(document["power_laws"])
    assert json.loads((results / "record.json").read_text())["runs_finished"] == sorted(what)


def test_box_variant_is_run_and_set_beside_its_reference_box(tiny_campaign, tmp_path):
    """The box twice as wide and high at the same cell size and parcels per cell: its own run,
    kept out of the fits and the grid variants, compared statistic by statistic with the run
    in the size's own box."""
    runs, _, _, _, _, _ = tiny_campaign
    specs, what = campaign_specs(["d61um"], {"d61um": [0.004]}, {}, {"d61um": (0.004, 2)},
                                 relaxation_times=RELAXATION_TIMES, parcels_per_cell=PPC, cells=CELLS)
    names = sorted(s.name for s in specs)
    assert names == ["d61um-alpha0.004-cells12", f"d61um-alpha0.004-cells{2 * CELLS}-box2"]
    box, own = (next(s.params for s in specs if s.name == n) for n in (names[1], names[0]))
    assert (box.width, box.height) == pytest.approx((2 * own.width, 2 * own.height))
    assert box.width / box.ny == pytest.approx(own.width / own.ny) and box.parcels == 4 * own.parcels
    assert what[names[1]].is_box_variant and not what[names[1]].is_variant
    results = tmp_path / "results"
    run_matrix(STUDY, specs, results, runs, say=lambda _: None)
    with reference_grid(CELLS):
        document = write_results(specs, what, runs, results, say=lambda _: None)
    comparison = document["box_variants"][names[1]]
    assert comparison["reference_run"] == names[0] and comparison["box"] == 2
    for key, row in comparison["statistics"].items():
        assert row["box_variant"] == document["runs"][names[1]]["statistics"][key]["value"]
        assert row["reference_box"] == document["runs"][names[0]]["statistics"][key]["value"]
    # kept out of the fits: one reference-grid run, so no fit
    assert document["power_laws"]["reference grid, every run"] is None
    assert "## Box variants" in (results / "README.md").read_text()


def test_results_of_a_campaign_on_other_cells(tiny_campaign, tmp_path):
    """--cells sets the grid of every run of the matrix; its results must treat that grid as
    the campaign's reference grid (fits, Fig. 6) rather than matrix.REFERENCE_CELLS."""
    runs, _, specs, what, _, _ = tiny_campaign
    document = write_results(specs, what, runs, tmp_path / "results", say=lambda _: None)
    assert document["power_laws"]["reference grid, every run"] is not None


def test_results_before_any_run_has_finished(tmp_path):
    """--analyse while nothing has finished yet: every run missing, the figures empty."""
    runs, results = tmp_path / "runs", tmp_path / "results"
    code, _, err = call(["--sizes", "d61um", "--fractions", "0.004", "--no-grid-variants", "--no-box-variants", "--analyse",
                         "--runs", str(runs), "--results", str(results)])
    assert code == 0, err
    document = json.loads((results / "record.json").read_text())
    assert document["runs_finished"] == [] and document["runs_missing"] == ["d61um-alpha0.004-cells40"]


def test_runs_shorter_than_the_restart_interval(tmp_path):
    """A campaign of 4 tau_R (restarts are written every 10 tau_R): either run with a write at the
    end or refused with a SweepError (one line, exit code 2), never a traceback."""
    try:
        specs, _ = campaign_specs(["d61um"], {"d61um": [0.004]}, {}, {}, relaxation_times=4, parcels_per_cell=PPC,
                                  cells=8)
    except SweepError:
        return
    assert all(s.params.write_interval <= s.params.end_time for s in specs)


@pytest.mark.parametrize(
    ("argv", "names"),
    [
        (["--sizes", "d100um"], ["d100um"]),
        (["--fractions", "0.7"], ["0.7"]),
        (["--fractions", "0"], ["0"]),
        (["--parcels-per-cell", "0.5"], ["0.5"]),
        (["--relaxation-times", "0"], ["0"]),
        (["--np", "0"], ["ranks"]),
        (["--cells", "0"], ["cells"]),
        (["--box-variants", "d100um"], ["d100um", "--box-variants"]),
    ],
    ids=["unknown-size", "fraction-0.7", "fraction-0", "ppc-below-one", "no-time", "zero-ranks", "zero-cells",
         "unknown-box-variant"],
)
def test_bad_input_exits_2_with_one_line_before_any_run(tmp_path, argv, names):
    base = ["--sizes", "d61um", "--fractions", "0.004", "--no-grid-variants", "--cells", "8",
            "--parcels-per-cell", "4", "--relaxation-times", "10"]
    runs, results = tmp_path / "runs", tmp_path / "results"
    code, _, err = call([*base, *argv, "--runs", str(runs), "--results", str(results)])
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    for name in names:
        assert name in lines[0]
    assert not runs.exists() and not results.exists()


def test_ctrl_c_stops_the_campaign_with_one_line_and_resumes(tmp_path):
    """SIGINT to studies/cluster_campaign.py while its two runs go (long ones: 300 tau_R, stopped
    after their first restart write): exit code 130, one line on stderr that says how to resume,
    no traceback, no solver left, and both runs resumable from that write."""
    import os
    import signal
    import sys

    from dsmcparcel.runs import run_state
    from dsmcparcel.writes import MARKER

    runs, results = tmp_path / "runs", tmp_path / "results"
    argv = [*TINY, "--jobs", "2", "--runs", str(runs), "--results", str(results)]
    argv[argv.index("--relaxation-times") + 1] = "300"
    specs, _ = campaign_specs(["d61um", "d200um"], {"d61um": [0.004], "d200um": [0.004]}, {}, {},
                              relaxation_times=300, parcels_per_cell=PPC, cells=CELLS)
    # SIGINT as at a terminal, also where the suite itself was started in the background (a shell
    # without job control starts its background commands with SIGINT ignored, and they inherit it)
    process = subprocess.Popen([sys.executable, str(ROOT / "studies" / "cluster_campaign.py"), *argv],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=os.environ.copy(),
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    first_writes = [runs / s.name / f"{s.params.write_interval:g}" / MARKER for s in specs]
    deadline = time.monotonic() + 180
    while not all(w.is_file() for w in first_writes):
        assert process.poll() is None, f"the campaign ended ({process.returncode}) before its runs wrote"
        assert time.monotonic() < deadline, "no restart write in time"
        time.sleep(0.05)
    process.send_signal(signal.SIGINT)
    try:
        _, err = process.communicate(timeout=60)
    finally:
        process.kill()
    assert process.returncode == 130, err
    assert "Traceback" not in err
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and "interrupted" in lines[0] and "resumes" in lines[0], err
    solvers = subprocess.run(["pgrep", "-f", f"dsmcParcelFoam -case {runs}"], capture_output=True, text=True)
    assert solvers.stdout == ""
    for spec in specs:
        state = run_state(runs / spec.name, spec)
        assert state.status == "partial" and state.restart_time is not None
        assert float(state.restart_time) < spec.params.end_time


def test_box_variants_run_by_default_and_on_request():
    """The default matrix runs the 61.3 um box variant only; --box-variants adds the 200 um one
    (same cells' size, box twice as wide and high) and 'none' leaves both out."""
    from cluster_campaign import _box_variants, parser

    def box_runs(*argv: str) -> list[str]:
        args = parser().parse_args(list(argv))
        sizes = args.sizes.split(",")
        specs, what = campaign_specs(sizes, None, None, _box_variants(args, sizes))
        return sorted(s.name for s in specs if what[s.name].is_box_variant)

    assert box_runs() == ["d61um-alpha0.004-cells80-box2"]
    assert box_runs("--box-variants", "d61um,d200um") == ["d200um-alpha0.004-cells80-box2",
                                                          "d61um-alpha0.004-cells80-box2"]
    assert box_runs("--box-variants", "none") == box_runs("--no-box-variants") == []
    assert box_runs("--sizes", "d200um") == []


def test_results_folder_of_another_matrix_is_refused(tiny_campaign, tmp_path):
    runs, results, specs, _, _, _ = tiny_campaign
    before = {s.name: files_state(runs / s.name) for s in specs}
    matrix = (results / "matrix.json").read_text()
    other = [*TINY]
    other[other.index("--parcels-per-cell") + 1] = "5"
    for runs_dir in (runs, tmp_path / "new_runs"):
        code, out, err = call([*other, "--runs", str(runs_dir), "--results", str(results)])
        assert code == 2
        lines = err.strip().splitlines()
        assert len(lines) == 1 and "other parameters" in lines[0], err
        assert out == ""
    assert not (tmp_path / "new_runs").exists()
    assert {s.name: files_state(runs / s.name) for s in specs} == before
    assert (results / "matrix.json").read_text() == matrix
    # the runs folder of the finished runs, with a new results folder: the run folders refuse
    code, _, err = call([*other, "--runs", str(runs), "--results", str(tmp_path / "new_results")])
    assert code == 2 and len(err.strip().splitlines()) == 1 and "another run" in err
    assert {s.name: files_state(runs / s.name) for s in specs} == before


# ----- the power law on synthetic points -----------------------------------------------------

FRACTIONS_PER_SIZE = 3
DRAWS = 300
# Binomial scatter of an observed coverage of 0.95 over 300 draws: sqrt(0.95 * 0.05 / 300) = 0.0126;
# three of them: 0.038.
COVERAGE_TOLERANCE = 0.04


def _synthetic_points(rng, exponent: float, noise: tuple[float, float], prefactor: float = 0.35):
    """(l_R, d, sigma) at the three l_R of Tanaka et al., FRACTIONS_PER_SIZE runs each; ln d scatters by each
    point's own sigma (drawn in ``noise``), as the runs' batch-means intervals say."""
    points = []
    for size in SIZES:
        l_r = relaxation_distance_of(size)
        for _ in range(FRACTIONS_PER_SIZE):
            sigma = rng.uniform(*noise)
            points.append((l_r, prefactor * l_r**exponent * math.exp(rng.normal(0.0, sigma)), sigma))
    return points


def test_relaxation_distances_are_the_seeds():
    for size, l_r in TANAKA_L_R.items():
        assert relaxation_distance_of(size) == pytest.approx(l_r, rel=3e-3)  # Tanaka et al. quote 3 digits


def test_planted_exponent_is_inside_its_interval_at_the_nominal_rate():
    rng = np.random.default_rng(13)
    start = time.perf_counter()
    inside, exponents = 0, []
    for _ in range(DRAWS):
        fit = power_law_of(_synthetic_points(rng, 0.5, (0.1, 0.3)))
        assert fit["points"] == 3 * FRACTIONS_PER_SIZE and fit["dof"] == 3 * FRACTIONS_PER_SIZE - 2
        inside += fit["exponent_ci95_low"] <= 0.5 <= fit["exponent_ci95_high"]
        assert fit["seed_exponent_inside_ci95"] == (fit["exponent_ci95_low"] <= 0.5 <= fit["exponent_ci95_high"])
        exponents.append(fit["exponent"])
    coverage = inside / DRAWS
    report("campaign power law 95 % coverage (9 synthetic runs)", abs(coverage - 0.95), time.perf_counter() - start,
           coverage=coverage, mean_exponent=float(np.mean(exponents)))
    assert coverage == pytest.approx(0.95, abs=COVERAGE_TOLERANCE)
    # unbiased: the mean of 300 exponents, each with an error of about 0.03, within 0.01 of 0.5
    assert abs(np.mean(exponents) - 0.5) < 0.01


def test_planted_exponent_0_3_is_told_apart_from_0_5():
    rng = np.random.default_rng(17)
    for _ in range(20):
        fit = power_law_of(_synthetic_points(rng, 0.3, (0.02, 0.05)))
        # noise 0.02-0.05 in ln d over ln(0.92/0.0036) = 5.5: an exponent error of about 0.005
        assert fit["exponent_ci95_high"] < 0.5
        assert fit["seed_exponent_inside_ci95"] is False
        assert fit["exponent_ci95_low"] <= 0.3 + 0.05 and fit["exponent"] == pytest.approx(0.3, abs=0.03)
    fit = power_law_of(_synthetic_points(rng, 0.5, (0.02, 0.05)))
    assert fit["seed_exponent_inside_ci95"] is True or abs(fit["exponent"] - 0.5) < 0.03


def test_points_that_cannot_be_fitted_are_left_out():
    l61, l200 = relaxation_distance_of("d61um"), relaxation_distance_of("d200um")
    # runs without clusters (NaN) or without an interval (sigma 0) are no points
    assert power_law_of([(l61, 0.01, 0.1), (l61, math.nan, math.nan), (l200, 0.05, 0.0)]) is None
    # one l_R: no slope
    assert power_law_of([(l61, 0.01, 0.1), (l61, 0.012, 0.1), (l61, 0.011, 0.2)]) is None
    # two points: their own intervals (absolute sigma); the slope between them
    two = power_law_of([(l61, 0.01, 0.1), (l200, 0.05, 0.1)])
    assert two["points"] == 2 and two["method"].endswith("absolute sigma")
    assert two["exponent"] == pytest.approx(math.log(5) / math.log(l200 / l61), rel=1e-9)
    # the 95 % interval of two points of sigma 0.1: z(0.975) hypot(0.1, 0.1) / ln(l200/l61)
    half = stats.norm.ppf(0.975) * math.hypot(0.1, 0.1) / math.log(l200 / l61)
    assert two["exponent_ci95_high"] - two["exponent"] == pytest.approx(half, rel=1e-6)


def test_rerun_shift_is_measured_against_the_combined_intervals():
    """cluster_campaign_study.rerun_shift: the shift of each statistic between two
    analyses of a run, over the hypotenuse of their intervals (published and
    as if the batches were independent)."""
    from cluster_campaign_study.rerun_shift import STATISTICS, compare

    def analysis(value: float, ci: float, independent: float) -> dict:
        return {"statistics": {k: {"value": value, "ci95": ci, "ci95_independent": independent}
                               for k in STATISTICS}}

    rows = compare(analysis(1.0, 0.3, 0.15), analysis(1.5, 0.4, 0.2))
    assert [r["statistic"] for r in rows] == list(STATISTICS)
    for r in rows:
        assert r["shift"] == pytest.approx(0.5)
        assert r["shift_over_ci95"] == pytest.approx(0.5 / 0.5)          # hypot(0.3, 0.4) = 0.5
        assert r["shift_over_independent_ci95"] == pytest.approx(0.5 / 0.25)  # hypot(0.15, 0.2) = 0.25


def test_runs_clipped_at_alphac_min_are_left_out_of_the_fits_of_valid_runs():
    """_reference_fits on planted results: d_cl = 0.1 l_R^0.5 at alpha 0.01 for 61.3 and 200 um and
    a 500 um run far off the line that was clipped at alphacMin: the per-fraction fit and the fit
    over every valid run leave it out and find 0.5; the fit over every run keeps it."""
    from cluster_campaign_study.matrix import CampaignRun

    runs = {f"{size}-alpha0.01-cells40": CampaignRun(size, 0.01) for size in SIZES}

    def analysis(size: str, clipped: int) -> dict:
        d_cl = 0.1 * relaxation_distance_of(size) ** 0.5 * (3.0 if clipped else 1.0)
        return {"clipped_steps": clipped, "statistics": {"log_d_cl": {"value": math.log(d_cl), "ci95": 0.05}}}

    per_run = {n: analysis(r.size, 379 if r.size == "d500um" else 0) for n, r in runs.items()}
    fits = campaign_results._reference_fits(runs, per_run)
    for key in ("reference grid, alpha 0.01", "reference grid, every valid run"):
        assert fits[key]["points"] == 2
        assert fits[key]["exponent"] == pytest.approx(0.5, rel=1e-6)
    assert fits["reference grid, every run"]["points"] == 3
    assert fits["reference grid, every run"]["exponent"] > 0.6


def test_v_minus_inverse_v_is_pooled_with_inverse_variance_weights():
    """v_minus_inverse_v on planted results: V 0.1 m/s slower than inverse V (+-0.05 each) in one
    run and 0.3 slower (+-0.25 each) in another; the pooled difference is the inverse-variance
    weighted mean, its interval 1.96/sqrt(sum of weights), and only the first run is beyond its
    interval."""
    from cluster_campaign_study.matrix import CampaignRun, terminal_velocity_of

    runs = {"a": CampaignRun("d61um", 0.004), "b": CampaignRun("d200um", 0.004)}

    def analysis(v: float, inv: float, ci: float) -> dict:
        return {"statistics": {"velocity_V_relative": {"value": v, "ci95": ci},
                               "velocity_inverse_V_relative": {"value": inv, "ci95": ci}}}

    per_run = {"a": analysis(0.0, 0.1, 0.05), "b": analysis(-0.1, 0.2, 0.25)}
    out = campaign_results.v_minus_inverse_v(runs, per_run)
    sa, sb = math.hypot(0.05, 0.05) / 1.96, math.hypot(0.25, 0.25) / 1.96
    wa, wb = 1 / sa**2, 1 / sb**2
    assert out["pooled"]["value"] == pytest.approx((wa * -0.1 + wb * -0.3) / (wa + wb))
    assert out["pooled"]["ci95"] == pytest.approx(1.96 / math.sqrt(wa + wb))
    assert out["runs"]["b"]["difference_over_v_t"] == pytest.approx(-0.3 / terminal_velocity_of("d200um"))
    assert out["runs_V_slower_beyond_interval"] == ["a"] and out["runs_V_faster_beyond_interval"] == []


def test_grid_dependence_tells_a_width_that_follows_the_cells_from_one_that_does_not():
    """_grid_dependence on planted results: one size on 20, 40 and 80 cells of one box whose d_cl
    as found is 5 cells at every grid (p = 1) and, on the common analysis grid, 25 mm at every
    grid (p = 0), each with a 10 % interval."""
    from cluster_campaign_study.matrix import CampaignRun

    width = 0.1
    runs = {f"d61um-alpha0.004-cells{c}": CampaignRun("d61um", 0.004, cells=c) for c in (20, 40, 80)}

    def analysis(cells: int, d_cl: float) -> dict:
        return {"record": {"spec": {"params": {"width": width, "ny": cells}}},
                "statistics": {"log_d_cl": {"value": math.log(d_cl), "ci95": 0.1}}}

    scatter = dict(zip(runs, (1.0, 1.03, 0.97)))  # a few per cent, as the runs scatter
    per_run = {n: analysis(r.cells, 5 * width / r.cells * scatter[n]) for n, r in runs.items()}
    common = {n: analysis(r.cells, 0.025 / scatter[n]) for n, r in runs.items()}
    grids = campaign_results._grid_dependence(runs, per_run, common)
    g = grids["d61um alpha 0.004"]
    assert g["cells"] == [20, 40, 80]
    found, on_one_grid = g["as_found"], g["on_the_coarsest_grid"]
    assert found["exponent"] == pytest.approx(1.0, abs=0.05)
    assert found["exponent_ci95_low"] > 0.5  # told from grid-independent
    assert on_one_grid["exponent"] == pytest.approx(0.0, abs=0.05)
    assert on_one_grid["exponent_ci95_low"] < 0 < on_one_grid["exponent_ci95_high"]
