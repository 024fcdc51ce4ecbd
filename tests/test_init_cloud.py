"""The initial parcels from constant/initialCloudProperties: the case writer and
`dsmcparcel init-cloud` are one path, the output is reproducible, foamDictionary edits of the
dictionary take effect, and a missing or impossible entry is named with nothing written."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import foam_dictionary, read_lagrangian, run_foam, tree_digest
from dsmcparcel.cli import main
from dsmcparcel.initcloud import DICTIONARY, read_initial_cloud
from dsmcparcel.riser import RiserParameters, write_riser_case

PARAMS = RiserParameters(ny=6, nz=6, parcels=500, width=0.015, height=0.01875, solid_fraction=0.004,
                         end_time=0.01, write_interval=0.01, seed=3)


def cloud_digest(case) -> dict[str, str]:
    return tree_digest(case / "0" / "lagrangian" / "cloud")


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


def test_3d_case_from_the_command_line(tmp_path, capsys):
    """`dsmcparcel case --nx`: the triply periodic box, its
    parameters read back from the dictionaries, and blockMesh's cell order
    as the initialiser assumes it (x fastest, then y, then z)."""
    from foamlib import FoamFieldFile, FoamFile

    from dsmcparcel.initcloud import box_of
    from dsmcparcel.riser import read_riser_parameters

    case = tmp_path / "case3d"
    assert main(["case", "tutorial", str(case), "--nx", "4", "--ny", "8", "--nz", "8", "--parcels", "5000"]) == 0
    assert "4x8x8 cells, 5000 parcels" in capsys.readouterr().out
    params = read_riser_parameters(case)
    assert (params.nx, params.ny, params.nz, params.depth) == (4, 8, 8, None)
    box = box_of(case)
    assert box.is_3d and box.depth == pytest.approx(4 * 0.1 / 8, rel=1e-12)
    patches = dict(FoamFile(case / "constant" / "polyMesh" / "boundary")[None])
    assert patches["front"]["type"] == patches["back"]["type"] == "cyclic" and "frontAndBack" not in patches
    assert len(read_lagrangian(case, "0", "U")) == 5000
    run_foam(case, "postProcess", "-func", "writeCellCentres", "-time", "0")
    centres = np.asarray(FoamFieldFile(case / "0" / "C").internal_field, dtype=float)
    assert len(centres) == box.n_cells == 256
    np.testing.assert_array_equal(box.cell_of(centres[:, 1], centres[:, 2], centres[:, 0]), np.arange(256))


def test_regular_arrangement_in_3d_is_refused(tmp_path):
    with pytest.raises(SystemExit, match="regular arrangement .* is 2D only"):
        main(["case", "suspension389-regular", str(tmp_path / "c"), "--nx", "2"])
    assert not (tmp_path / "c").exists()
    # a blockMeshDict made 3D by hand: the initialiser names the keyword, writes nothing
    case = tmp_path / "edited"
    write_riser_case(case, PARAMS)
    (case / DICTIONARY).write_text((case / DICTIONARY).read_text().replace("random;", "regular;"))
    mesh = case / "system" / "blockMeshDict"
    mesh.write_text(mesh.read_text().replace("(1 6 6)", "(2 6 6)"))
    before = cloud_digest(case)
    assert main(["init-cloud", str(case)]) != 0
    assert cloud_digest(case) == before
