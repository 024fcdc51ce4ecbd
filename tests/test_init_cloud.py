"""The initial parcels from constant/initialCloudProperties (issue 19): the case writer and
`dsmcparcel init-cloud` are one path, the output is reproducible, foamDictionary edits of the
dictionary take effect, and a missing or impossible entry is named with nothing written."""

from __future__ import annotations

import subprocess

import numpy as np
import pytest

from conftest import read_lagrangian, tree_digest
from dsmcparcel.cli import main
from dsmcparcel.initcloud import DICTIONARY, read_initial_cloud
from dsmcparcel.openfoam import foam_env
from dsmcparcel.riser import RiserParameters, write_riser_case

PARAMS = RiserParameters(ny=6, nz=6, parcels=500, width=0.015, height=0.01875, solid_fraction=0.004,
                         end_time=0.01, write_interval=0.01, seed=3)


def cloud_digest(case) -> dict[str, str]:
    return tree_digest(case / "0" / "lagrangian" / "cloud")


def foam_dictionary(path, *args: str) -> None:
    subprocess.run(["foamDictionary", str(path), *args], check=True, capture_output=True, env=foam_env())


def test_case_writer_and_init_cloud_write_the_same_parcels(tmp_path, capsys):
    case = tmp_path / "case"
    write_riser_case(case, PARAMS)
    spec = read_initial_cloud(case)
    assert (spec.parcels, spec.seed, spec.solid_fraction, spec.diameter) == (500, 3, 0.004, PARAMS.diameter)
    written = cloud_digest(case)
    assert main(["init-cloud", str(case)]) == 0
    assert cloud_digest(case) == written  # reproducible, byte for byte
    assert "wrote 500 parcels" in capsys.readouterr().out


def test_foam_dictionary_edits_take_effect(tmp_path):
    case = tmp_path / "case"
    write_riser_case(case, PARAMS)
    before = read_lagrangian(case, "0", "U")
    foam_dictionary(case / DICTIONARY, "-entry", "seed", "-set", "4")
    foam_dictionary(case / DICTIONARY, "-entry", "parcels", "-set", "400")
    foam_dictionary(case / DICTIONARY, "-entry", "meanVelocity", "-set", "(0 0 0.25)")
    assert main(["init-cloud", str(case)]) == 0
    after = read_lagrangian(case, "0", "U")
    assert len(before) == 500 and len(after) == 400
    fluctuation = read_initial_cloud(case).fluctuation_velocity
    # the mean of 400 normal draws about 0.25, within 4 standard errors
    assert abs(after[:, 2].mean() - 0.25) < 4 * fluctuation / np.sqrt(400)
    assert abs(before[:, 2].mean()) < 4 * fluctuation / np.sqrt(500)


@pytest.mark.parametrize("keyword, value, phrase", [
    ("solidFraction", None, "missing"),
    ("solidFraction", "0.7", "is not in (0, 0.64)"),
    ("parcels", "2.5", "whole number"),
    ("parcels", "1e9", "fewer than one"),
    ("arrangement", "hexagonal", "is not one of random, regular"),
    ("meanVelocity", "(0 1)", "expected a vector"),
    ("fluctuationVelocity", "-1", "negative"),
])
def test_bad_entry_is_named_and_nothing_is_written(tmp_path, capsys, keyword, value, phrase):
    case = tmp_path / "case"
    write_riser_case(case, PARAMS)
    written = cloud_digest(case)
    if value is None:
        foam_dictionary(case / DICTIONARY, "-entry", keyword, "-remove")
    else:
        foam_dictionary(case / DICTIONARY, "-entry", keyword, "-set", value)
    assert main(["init-cloud", str(case)]) == 1
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and str(case / DICTIONARY) in err and keyword in err and phrase in err, err
    assert cloud_digest(case) == written
