"""Stiff and extreme cases of the coupled solver: each corner class of
studies/stability_map.py either stays bounded and balanced, with the parcel count exact, or
is refused with one line before anything is written.  Bad input stops with a FatalIOError
naming the file and keyword, never a signal or a stack trace.
"""

from __future__ import annotations

import dataclasses
import re
import sys
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFile

from conftest import run_foam, short_riser
from dsmcparcel.riser import RiserParameters
from dsmcparcel.writes import time_names

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "studies"))

from stability_map_study.corners import CORNERS, run_corner  # noqa: E402

BALANCE = 1e-3  # of the mixture weight, at every step


def corner(name: str):
    (found,) = [c for c in CORNERS if c.name == name]
    return found


def short_case(case, **changes) -> RiserParameters:
    return short_riser(case, **({"collision_model": "noTimeCounter"} | changes))


def assert_clean_failure(result, *phrases: str) -> None:
    """Exit 1 (OpenFOAM's FatalError), not a signal (negative, or 128 + n from a shell)."""
    assert result.returncode == 1, f"exit {result.returncode}:\n{result.log[-2000:]}"
    assert "FOAM FATAL" in result.log and "#0  Foam::error::printStack" not in result.log
    for phrase in phrases:
        assert phrase in result.log, result.log[-2000:]


def written_times(case) -> list[str]:
    """The times after the initial one."""
    return time_names(case)[1:]


def test_negative_deltaT_is_refused(tmp_path):
    short_case(tmp_path)
    with FoamFile(tmp_path / "system" / "controlDict") as control:
        control["deltaT"] = -1e-4
    result = run_foam(tmp_path, "dsmcParcelFoam", timeout=120, check=False)
    assert_clean_failure(result, "deltaT must be positive", "controlDict")
    assert written_times(tmp_path) == []


def test_mesh_with_walls_for_cyclics_is_refused_before_the_fields(tmp_path):
    short_case(tmp_path)
    boundary = tmp_path / "constant" / "polyMesh" / "boundary"
    text = boundary.read_text().replace("type            cyclic;", "type            wall;")
    text = re.sub(r"\n\s*(inGroups\s+1 \( cyclic \)|matchTolerance.*|transform.*|neighbourPatch.*);", "", text)
    boundary.write_text(text)
    result = run_foam(tmp_path, "dsmcParcelFoam", timeout=120, check=False)
    assert_clean_failure(result, "must be periodic in every solution direction", "constant/polyMesh/boundary")


def test_diverging_coupling_stops_with_a_message_and_writes_nothing(tmp_path):
    """1 um particles at mass loading 15 with the explicit momentum source: the coupling
    diverges within a few steps; the run stops naming maxGasVelocity before any write."""
    short_case(tmp_path, diameter=1e-6, solid_fraction=0.01, collision_model="none", max_delta_t=2e-5)
    with FoamFile(tmp_path / "constant" / "cloudProperties") as cloud:
        cloud["solution", "sourceTerms", "schemes", "U"] = ("explicit", 1)
    result = run_foam(tmp_path, "dsmcParcelFoam", timeout=300, check=False)
    assert_clean_failure(result, "the coupled solution diverged", "maxGasVelocity", "controlDict")
    assert written_times(tmp_path) == []


@pytest.mark.parametrize("changes, phrase", [
    ({"diameter": 0.02, "width": 0.05, "height": 0.06, "ny": 20, "nz": 20}, "not well below the cell size"),
    ({"solid_fraction": 1e-5}, "fewer than one"),
    ({"ny": 3000, "nz": 3000, "diameter": 5e-4, "width": 3.2, "height": 4.0}, "more than this machine's"),
], ids=["particle-larger-than-cell", "parcel-below-one-particle", "memory"])
def test_case_writer_refuses_what_the_method_or_machine_cannot_run(tmp_path, capsys, changes, phrase):
    from dsmcparcel.cli import main

    argv = ["case", "tutorial", str(tmp_path / "case")]
    for key, value in changes.items():
        argv += ["--" + key.replace("_", "-"), str(value)]
    with pytest.raises(SystemExit) as refusal:
        main(argv)
    message = str(refusal.value.code)
    assert refusal.value.code != 0 and phrase in message and "\n" not in message
    assert not (tmp_path / "case").exists()


def test_fewer_than_one_parcel_per_cell_is_warned_with_its_error(tmp_path, capsys):
    from dsmcparcel.cli import main

    assert main(["case", "tutorial", str(tmp_path / "case"), "--parcels", "400"]) == 0
    err = capsys.readouterr().err
    assert "0.25 parcels per cell" in err and "200 %" in err


@pytest.mark.parametrize("name", ["base", "d1um-loading15-fixed-dt1e-3", "alpha0.1", "alpha0.3-packing-stress",
                                  "Us50", "e0", "e1", "muF1e6", "ppc1", "fixed-dt1.5e-3-alpha0.05"])
def test_corner_stays_bounded_and_balanced(tmp_path, name):
    row = run_corner(corner(name), tmp_path)
    print(f"\n{name}: {row}")
    assert row["outcome"] == "completed", row
    assert row["parcels_exact"]
    assert row["residual_max"] < BALANCE, row


def test_fixed_step_above_the_courant_limit_stops_before_any_write(tmp_path):
    row = run_corner(corner("fixed-dt1e-2"), tmp_path)
    assert row["outcome"] == "stopped" and row["exit_code"] == 1
    assert "gas Courant number" in row["message"] and "adjustTimeStep yes" in row["message"]
    assert written_times(tmp_path / "fixed-dt1e-2") == []


@pytest.mark.parametrize("name", ["d2cm-in-2.5mm-cells", "alpha1e-5-1000-parcels"])
def test_corner_outside_the_method_is_refused_before_anything_is_written(tmp_path, name):
    row = run_corner(corner(name), tmp_path)
    assert row["outcome"] == "refused" and not row["written"]
    assert not (tmp_path / name).exists()


def test_corners_change_one_thing_each():
    """The map's corners differ from its base only in what their names say."""
    base = dataclasses.asdict(corner("base").params())
    for c in CORNERS:
        if c.what == "refused":
            continue
        changed = {k for k, v in dataclasses.asdict(c.params()).items() if v != base[k]}
        assert changed <= set(c.changes) | {"end_time", "write_interval"}, (c.name, changed)
        assert np.isfinite(c.params().end_time)
