"""The cluster-size study on a tiny matrix: every run is made and analysed,
each statistic gets a table of grid by filter width and the convergence
verdict compares the two finest grids, and a second invocation runs
nothing."""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import pytest

from conftest import report

STUDIES = Path(__file__).resolve().parents[1] / "studies"
sys.path.insert(0, str(STUDIES))

from cluster_size_study.matrix import DEPTH, run_name, study_specs  # noqa: E402
from cluster_size_study.results import STATISTICS, agreement  # noqa: E402

sys.path.insert(0, str(STUDIES))
import cluster_size  # noqa: E402  (studies/cluster_size.py, the driver)

TINY = ["--cells", "4,8", "--filter-widths", "none", "--box", "0.01,0.0125", "--end-time", "0.23"]


def test_the_matrix_fixes_the_depth_and_the_parcels_per_cell():
    specs = {s.name: s for s in study_specs(widths=[None])}
    assert set(specs) == {run_name(n, None) for n in (20, 40, 80, 160)}
    for s in specs.values():
        assert s.params.box.dx == DEPTH and s.params.nx == 1
        assert s.params.parcels == 8 * s.params.ny * s.params.nz
    fine, coarse = specs[run_name(160, None)].params, specs[run_name(80, None)].params
    assert fine.particles_per_parcel == pytest.approx(coarse.particles_per_parcel / 4, rel=1e-12)


def test_agreement_is_within_the_combined_interval():
    assert agreement((1.0, 0.3), (1.4, 0.3))["agree"]  # 0.4 <= 0.42
    assert not agreement((1.0, 0.2), (1.4, 0.2))["agree"]  # 0.4 > 0.28


def test_the_study_runs_and_analyses_a_tiny_matrix(tmp_path, capsys):
    runs, results = tmp_path / "runs", tmp_path / "results"
    args = [*TINY, "--runs", str(runs), "--results", str(results), "--progress-interval", "1000"]
    start = time.perf_counter()
    assert cluster_size.main(args) == 0
    wall = time.perf_counter() - start
    record = json.loads((results / "record.json").read_text())
    assert record["runs_missing"] == [] and len(record["runs_finished"]) == 2
    entry = record["convergence"]["none"]
    assert entry["compared"] == [4, 8] and set(entry["statistics"]) == set(STATISTICS)
    for name in record["runs_finished"]:
        values = record["values"][name]
        assert values["slip_velocity"]["value"] is not None
        length = values["correlation_length_y"]["value"]
        assert length is None or 0 < length < 0.01  # within the box, or too long for it to measure
    text = (results / "README.md").read_text()
    assert "### correlation length across the flow (m)" in text and "**(a)" in text
    report("cluster-size study, tiny matrix", 0.0, wall)
    capsys.readouterr()
    assert cluster_size.main(args) == 0
    assert "2 finished, 0 to run" in capsys.readouterr().out
