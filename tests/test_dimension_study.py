"""The 2D-against-3D study on a tiny matrix: every run is made and
analysed (the 3D one on its 3D grid, its clusters from its sections), the
comparison has each statistic's difference with its interval, and a second
invocation runs nothing."""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

from conftest import report

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "studies"))

from dimension_comparison_study.matrix import dimension_specs  # noqa: E402
from dimension_comparison_study.results import COMPARED  # noqa: E402
from dimension_study import main  # noqa: E402  (studies/dimension_study.py, the driver)

TINY = ["--relaxation-times", "12", "--width", "0.01", "--height", "0.0125"]


def test_the_study_runs_analyses_and_compares(tmp_path, capsys):
    runs, results = tmp_path / "runs", tmp_path / "results"
    start = time.perf_counter()
    assert main([*TINY, "--runs", str(runs), "--results", str(results), "--progress-interval", "1000"]) == 0
    wall = time.perf_counter() - start
    record = json.loads((results / "record.json").read_text())
    assert record["runs_finished"] == ["2d-seed1", "2d-seed2", "3d", "3d-seed2"] and record["runs_missing"] == []
    three_d = json.loads((results / "runs" / "3d.json").read_text())
    assert three_d["analysis_grid"]["nx"] == 4 and three_d["record"]["spec"]["params"]["nx"] == 4
    for key in COMPARED:
        difference = record["comparison"][key]["3d_minus_2d"]
        assert set(difference) == {"value", "ci95", "ratio", "significant"}
    assert (results / "dimension_comparison.png").stat().st_size > 10_000
    assert "| slip velocity (m/s) |" in (results / "README.md").read_text()
    report("dimension study, tiny matrix", 0.0, wall)
    capsys.readouterr()
    assert main([*TINY, "--runs", str(runs), "--results", str(results), "--progress-interval", "1000"]) == 0
    assert "4 finished, 0 to run" in capsys.readouterr().out


def test_the_3d_run_matches_the_2d_box_and_cells():
    two, _, three, _ = dimension_specs()
    assert (two.params.ny, two.params.nz, two.params.nx) == (24, 30, 1)
    assert (three.params.nx, three.params.ny, three.params.nz) == (24, 24, 30)
    assert three.params.box.dx == two.params.box.dx == 2.5e-3
    assert three.params.parcels / three.params.box.n_cells == two.params.parcels / two.params.box.n_cells == 12
