"""The committed case directories: the Python template writes
exactly them, `dsmcparcel case` copies them with the changes asked for,
Allrun/Allclean run and clean them, and a foamDictionary edit of their
dictionaries shows in the run.  Each test works on a copy of the committed
files (conftest.copy_committed_case), so that results an Allrun left in
the checkout cannot change what it tests."""

from __future__ import annotations

import difflib
import subprocess
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFile

from dsmcparcel.casetemplate import TEMPLATE_FILES
from dsmcparcel.cli import main
from dsmcparcel.openfoam import foam_env
from dsmcparcel.riser import GENERATED, PRESET_DIRECTORIES, PRESETS, read_riser_parameters, write_riser_case
from dsmcparcel.series import read_riser_series
from conftest import copy_committed_case, foam_dictionary, tree_digest

SCRIPTS = {"Allrun", "Allclean"}


def committed_files(folder: Path) -> set[str]:
    return {str(p.relative_to(folder)) for p in folder.rglob("*") if p.is_file()}


@pytest.mark.parametrize("preset", sorted(PRESETS))
def test_template_writes_the_committed_case(tmp_path, preset):
    """For every preset, the template's dictionaries and gas fields are the
    committed directory's, byte for byte, and the directory holds nothing
    else but its Allrun and Allclean."""
    committed = copy_committed_case(PRESET_DIRECTORIES[preset], tmp_path / "committed")
    written = write_riser_case(tmp_path / preset, PRESETS[preset], generate=False)
    assert committed_files(committed) == {str(p) for p in TEMPLATE_FILES} | SCRIPTS
    for name in TEMPLATE_FILES:
        assert (written / name).read_bytes() == (committed / name).read_bytes(), (
            f"{committed / name} differs from what the template writes for {preset}: run "
            f"`dsmcparcel case {preset} {PRESET_DIRECTORIES[preset]} --dictionaries-only --force`")


def test_dictionaries_read_back_to_the_preset(tmp_path):
    """read_riser_parameters inverts the writer (the initial fluctuation
    resolved to its number)."""
    for name, params in PRESETS.items():
        back = read_riser_parameters(copy_committed_case(PRESET_DIRECTORIES[name], tmp_path / name))
        fluctuation = params.fluctuation_velocity
        if fluctuation is None:
            fluctuation = 0.1 * params.terminal_velocity
        assert back == type(params)(**(vars(params) | {"fluctuation_velocity": fluctuation})), name


def test_case_command_copies_the_preset_and_changes_one_keyword(tmp_path, capsys):
    """A variant differs from its preset only in the keyword that changed;
    it gets the preset's scripts; without --dictionaries-only it also holds
    the mesh and parcels, and nothing else."""
    committed = copy_committed_case(PRESET_DIRECTORIES["tutorial"], tmp_path / "committed")
    variant = tmp_path / "variant"
    assert main(["case", "tutorial", str(variant), "--restitution", "0.5", "--dictionaries-only"]) == 0
    assert committed_files(variant) == committed_files(committed)
    changed = {}
    for name in committed_files(committed):
        old, new = (committed / name).read_text().splitlines(), (variant / name).read_text().splitlines()
        if old != new:
            changed[name] = [line for line in difflib.unified_diff(old, new, lineterm="", n=0)
                             if line[:1] in "+-" and line[:3] not in ("+++", "---")]
    assert changed == {"constant/cloudProperties": ["-        e               0.9;",
                                                    "+        e               0.5;"]}

    ready = tmp_path / "ready"
    assert main(["case", "tutorial", str(ready)]) == 0
    extra = {name for name in committed_files(ready) - committed_files(committed)
             if not name.startswith("log.")}
    assert extra and all(any(Path(name).is_relative_to(part) for part in GENERATED) for name in extra)
    for name in committed_files(committed):
        assert (ready / name).read_bytes() == (committed / name).read_bytes(), name


def _run(script: Path, *args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    result = subprocess.run([str(script), *args], capture_output=True, text=True, timeout=timeout,
                            env=foam_env())
    assert result.returncode == 0, f"{script} failed:\n{result.stdout}\n{result.stderr}"
    return result


def _set(path: Path, entry: str, value: str) -> None:
    foam_dictionary(path, "-entry", entry, "-set", value)


def test_foam_dictionary_edits_take_effect(copy_case):
    """One keyword of each of controlDict, cloudProperties, gasProperties
    and initialCloudProperties, changed with foamDictionary in the committed
    tutorial, shows in the run that Allrun makes; Allclean then leaves only
    the edited dictionaries beside the committed files."""
    case = copy_case("tutorials/riser61um")
    committed = tree_digest(case)
    cloud = case / "constant" / "cloudProperties"
    gas = case / "constant" / "gasProperties"
    initial = case / "constant" / "initialCloudProperties"
    control = case / "system" / "controlDict"
    # the committed values, so that each change below is a change
    assert FoamFile(cloud)["subModels", "modifiedNanbuCoeffs", "e"] == 0.9
    assert FoamFile(gas)["superficialVelocity"] == 0.6
    assert FoamFile(initial)["parcels"] == 40000
    assert FoamFile(control)["endTime"] == 1.0

    _set(control, "endTime", "0.003")
    _set(control, "writeInterval", "0.001")
    _set(cloud, "subModels/modifiedNanbuCoeffs/e", "0.5")
    _set(gas, "superficialVelocity", "0.8")
    _set(initial, "parcels", "4000")
    edited = tree_digest(case)
    _run(case / "Allrun")

    series = read_riser_series(case)
    np.testing.assert_allclose(series["superficialVelocity"], 0.8, rtol=1e-6)
    assert np.all(series["parcels"] == 4000)
    assert series["time"][-1] == pytest.approx(0.003)
    log = (case / "log.dsmcParcelFoam").read_text()
    assert "modifiedNanbu: e = 0.5" in log
    assert (case / "postProcessing" / "report").is_dir()

    _run(case / "Allclean")
    assert tree_digest(case) == edited
    assert {k for k in committed if committed[k] != edited[k]} == {
        "system/controlDict", "constant/cloudProperties", "constant/gasProperties",
        "constant/initialCloudProperties"}


def test_parallel_allrun_then_rerun_continues(copy_case):
    """./Allrun -parallel decomposes, runs and reconstructs; run again, it
    continues from the latest complete write (here: finished, so nothing to
    do); Allclean removes the processor folders too."""
    case = copy_case("tutorials/riser61um")
    _set(case / "system" / "controlDict", "endTime", "0.002")
    _set(case / "system" / "controlDict", "writeInterval", "0.001")
    _set(case / "constant" / "initialCloudProperties", "parcels", "4000")
    edited = tree_digest(case)
    _run(case / "Allrun", "-parallel")
    assert (case / "processor1").is_dir() and (case / "0.002" / "lagrangian" / "cloud").is_dir()
    _run(case / "Allrun", "-parallel")
    assert "the run is finished, nothing to do" in (case / "log.dsmcParcelFoam").read_text()
    _run(case / "Allclean")
    assert tree_digest(case) == edited


def test_suspension389_case_runs_and_cleans(copy_case):
    """The 389-particle scene's case directory: both starts run through their Allrun
    (short end time here) and are reported; Allclean leaves
    the committed files."""
    case = copy_case("cases/suspension389")
    for start in ("regular", "random"):
        _set(case / start / "system" / "controlDict", "endTime", "0.04")
    edited = tree_digest(case)
    _run(case / "Allrun")
    for start in ("regular", "random"):
        assert read_riser_series(case / start)["time"][-1] == pytest.approx(0.04)
        assert (case / start / "postProcessing" / "report").is_dir()
    _run(case / "Allclean")
    assert tree_digest(case) == edited


def test_allrun_without_the_environment_says_so(tmp_path):
    """A case copied away from the checkout, run without etc/bashrc, stops
    with one line that says what to do."""
    case = copy_committed_case("tutorials/riser61um", tmp_path / "riser")
    before = committed_files(case)
    env = {k: v for k, v in foam_env().items() if k != "DSMCPARCEL_DIR"}
    result = subprocess.run([str(case / "Allrun")], capture_output=True, text=True, env=env)
    assert result.returncode != 0
    assert "source its etc/bashrc first" in result.stderr
    assert committed_files(case) == before
