"""The cluster-size study on a tiny matrix: every run is made and analysed,
each statistic gets a table of grid by filter width and the convergence
verdict compares the two finest grids, and a second invocation runs
nothing."""

from __future__ import annotations

import json
import math
import sys
import time
from pathlib import Path

import pytest

from conftest import report

STUDIES = Path(__file__).resolve().parents[1] / "studies"
sys.path.insert(0, str(STUDIES))

from cluster_size_study.matrix import DEPTH, run_name, study_specs  # noqa: E402
from cluster_size_study.results import STATISTICS, agreement, convergence, statistic_tables  # noqa: E402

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


def test_an_unknown_particle_size_is_refused_with_the_known_ones():
    from dsmcparcel.sweep import SweepError

    with pytest.raises(SweepError, match="particles 'd100um': one of d61um, d200um"):
        study_specs(particles=["d100um"])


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
    assert record["total_core_time"] == pytest.approx(record["total_wall_time"], rel=1e-9)  # serial runs
    text = (results / "README.md").read_text()
    assert "### correlation length across the flow (m)" in text and "**(a)" in text
    assert "| window (tau_R) | ranks | wall time (h) | core time (h) |" in text
    report("cluster-size study, tiny matrix", 0.0, wall)
    capsys.readouterr()
    assert cluster_size.main(args) == 0
    assert "2 finished, 0 to run" in capsys.readouterr().out


def test_the_200um_box_and_time_are_scaled_from_fig2s():
    """The 200 um runs: Fig. 2's box and depth times v_t(200)/v_t(61.3) = sqrt(l_R ratio), as many tau_R."""
    from dsmcparcel.physics import relaxation_distance, relaxation_time
    from dsmcparcel.riser import PRESETS

    (small,) = study_specs(cells=[80], widths=[None])
    (large,) = study_specs(cells=[80], widths=[None], particles=["d200um"])
    assert large.name == "d200um-" + small.name
    v61, v200 = PRESETS["d61um"].terminal_velocity, PRESETS["d200um"].terminal_velocity
    scale = (relaxation_distance(v200) / relaxation_distance(v61)) ** 0.5
    for attr in ("width", "height"):
        assert getattr(large.params, attr) == pytest.approx(getattr(small.params, attr) * scale, abs=1e-4)
    assert large.params.box.dx == pytest.approx(DEPTH * scale, abs=1e-4)
    assert large.params.end_time == pytest.approx(small.params.end_time * relaxation_time(v200)
                                                  / relaxation_time(v61), abs=1e-3)
    assert large.params.parcels == small.params.parcels and large.params.diameter == PRESETS["d200um"].diameter


def test_the_parcels_per_cell_axis_and_the_200um_exponent_on_a_tiny_matrix(tmp_path):
    """Fewer parcels per cell set against the 8-parcel run of the grid, the 200 um runs
    against their 61.3 um counterparts through a two-point C l_R^k, and the results of a
    later invocation still cover every run the matrix record names."""
    runs, results = tmp_path / "runs", tmp_path / "results"
    common = ["--box", "0.01,0.0125", "--end-time", "0.23", "--runs", str(runs), "--results", str(results),
              "--progress-interval", "1000", "--cells", "4", "--filter-widths", "none"]
    start = time.perf_counter()
    assert cluster_size.main([*common, "--parcels-per-cell", "4,8", "--particles", "d61um,d200um"]) == 0
    wall = time.perf_counter() - start
    assert cluster_size.main([*common, "--analyse"]) == 0  # asks for one run, covers the four
    record = json.loads((results / "record.json").read_text())
    assert sorted(record["runs_finished"]) == sorted(
        ["cells4-none-ppc4", "cells4-none-ppc8", "d200um-cells4-none-ppc4", "d200um-cells4-none-ppc8"])
    (axis,) = record["parcels_per_cell_axis"]
    assert axis["run"] == "cells4-none-ppc4" and axis["reference"] == "cells4-none-ppc8"
    assert set(axis["statistics"]) == set(STATISTICS)
    sizes = {e["run"]: e for e in record["size_exponents"]}
    assert {e["reference"] for e in sizes.values()} == {"cells4-none-ppc4", "cells4-none-ppc8"}
    entry = sizes["d200um-cells4-none-ppc8"]
    l_small, l_large = entry["l_R"]
    assert any(fit is not None for fit in entry["fits"].values())
    for key, fit in entry["fits"].items():
        if fit is None:
            continue
        small = record["values"]["cells4-none-ppc8"][key]["value"]
        large = record["values"]["d200um-cells4-none-ppc8"][key]["value"]
        assert fit["exponent"] == pytest.approx(math.log(large / small) / math.log(l_large / l_small), rel=1e-9)
        assert fit["exponent_ci95_low"] < fit["exponent"] < fit["exponent_ci95_high"]
    text = (results / "README.md").read_text()
    assert "## Fewer parcels per cell" in text and "**(d) The exponent against l_R:** each run" in text
    report("cluster-size study, parcels-per-cell axis and 200 um on a tiny matrix", 0.0, wall)


def test_the_grid_verdict_pairs_the_finest_grids_of_each_width_and_parcels_per_cell():
    """Verdict (a) at the matrix's parcels per cell compares the two finest grids of each width
    (40 and 80 at b = 5 mm when 160 has only fewer parcels), and at fewer parcels per cell only
    where two grids ran with them (160 against 80 at 4 parcels per cell; 2 has one grid)."""
    specs = [*study_specs(cells=(40, 80), widths=(None, 0.005)),
             *study_specs(cells=(80, 160), widths=(0.005,), parcels_per_cell=(4,)),
             *study_specs(cells=(80,), widths=(0.005,), parcels_per_cell=(2,))]

    def result(value: float) -> dict:
        stats = {key: {"value": value, "ci95": 0.1} for key in STATISTICS}
        return {"statistics": stats, "correlation": stats}

    values = {run_name(40, None): 1.0, run_name(80, None): 1.05, run_name(40, 0.005): 1.0,
              run_name(80, 0.005): 2.0, run_name(80, 0.005, 4): 2.0, run_name(160, 0.005, 4): 2.05,
              run_name(80, 0.005, 2): 3.0}
    verdicts = convergence(specs, {name: result(v) for name, v in values.items()})
    assert list(verdicts) == ["none", "b5mm", "b5mm at 4 parcels per cell"]
    assert verdicts["b5mm"]["compared"] == [40, 80] and verdicts["b5mm at 4 parcels per cell"]["compared"] == [80, 160]
    assert all(a["agree"] for a in verdicts["none"]["statistics"].values())
    assert not any(a["agree"] for a in verdicts["b5mm"]["statistics"].values())
    assert all(a["agree"] for a in verdicts["b5mm at 4 parcels per cell"]["statistics"].values())
    assert verdicts["b5mm at 4 parcels per cell"]["statistics"]["d_cl"]["relative"] == pytest.approx(0.05 / 2.0)
    table = statistic_tables(specs, {name: result(v) for name, v in values.items()})
    rows = [line.split(" | ")[0].lstrip("| ") for line in table[:table.index("", 2)] if line.startswith("| ")]
    assert rows == ["filter", "none", "b5mm", "b5mm at 4 parcels per cell"]  # no row for 2: one grid
    assert table[6] == "| b5mm at 4 parcels per cell | not run | 2 ± 0.1 | 2.05 ± 0.1 |"
