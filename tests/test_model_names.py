"""A misspelt model name in constant/cloudProperties stops the run cleanly: exit status 1, a
FatalIOError naming the file, the keyword, the wrong name and the valid names, no stack
trace, nothing written.

OpenFOAM's own selectors abort on some unknown names (particle forces, patch interaction,
cloud functions, integration schemes: SIGABRT and a stack trace, as if the solver had
crashed) and find a wrong interpolation scheme only in the first time step.  The solver and
dsmcCloudFoam check every name against its run-time selection table before the cloud is
built (CloudModelNames); each case below misspells one name of one family with
foamDictionary and runs the solver on a 6x6-cell riser.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from conftest import foam_dictionary, report, run_foam, short_riser, tree_digest

CLOUD = "constant/cloudProperties"

# family: (foamDictionary edits of constant/cloudProperties as (entry, option, value),
#          the keyword the message must name, the wrong name, a valid name it must list)
MISSPELT = {
    "particle force": ([("subModels.particleForces.NoSuchDrag", "-add", "")],
                       "subModels.particleForces.NoSuchDrag", "NoSuchDrag", "MorsiAlexanderDrag"),
    "torque model": ([("subModels.torqueModel", "-set", "viscosTorque")],
                     "subModels.torqueModel", "viscosTorque", "viscousTorque"),
    "stochastic collision model": ([("subModels.stochasticCollisionModel", "-set", "noTimeCountr")],
                                   "subModels.stochasticCollisionModel", "noTimeCountr", "noTimeCounter"),
    "interpolation scheme": ([("solution.interpolationSchemes.U", "-set", "cellPiont")],
                             "solution.interpolationSchemes.U", "cellPiont", "cellPoint"),
    "missing interpolation field": ([("solution.interpolationSchemes.gradp", "-remove", None)],
                                    "solution.interpolationSchemes.gradp", "gradp", "cell"),
    "lift force's interpolation scheme": ([("subModels.particleForces.MagnusLift", "-set",
                                            "{ interpolation cellPiont; }")],
                                          "subModels.particleForces.MagnusLift.interpolation", "cellPiont",
                                          "cellPoint"),
    "torque model's interpolation scheme": ([("subModels.viscousTorqueCoeffs.interpolation", "-add", "cellPiont")],
                                            "subModels.viscousTorqueCoeffs.interpolation", "cellPiont",
                                            "cellPoint"),
    "injection model": ([("subModels.injectionModels.model1", "-add", "{ type manualInjecton; }")],
                        "subModels.injectionModels.model1.type", "manualInjecton", "manualInjection"),
    "dispersion model": ([("subModels.dispersionModel", "-set", "nonee")],
                         "subModels.dispersionModel", "nonee", "none"),
    "patch interaction model": ([("subModels.patchInteractionModel", "-set", "rebounds")],
                                "subModels.patchInteractionModel", "rebounds", "rebound"),
    "surface film model": ([("subModels.surfaceFilmModel", "-set", "noFilm")],
                           "subModels.surfaceFilmModel", "noFilm", "none"),
    "cloud function": ([("cloudFunctions.voidFraction1", "-add", "{ type voidFractin; }")],
                       "cloudFunctions.voidFraction1.type", "voidFractin", "voidFraction"),
    "integration scheme": ([("solution.integrationSchemes.U", "-set", "analytic")],
                           "solution.integrationSchemes.U", "analytic", "analytical"),
    "source term scheme": ([("solution.sourceTerms.schemes.U", "-set", "semiImplict 1")],
                           "solution.sourceTerms.schemes.U", "semiImplict", "semiImplicit"),
    "missing source term scheme": ([("solution.sourceTerms.schemes.U", "-remove", None)],
                                   "solution.sourceTerms.schemes.U", "U", "semiImplicit"),
}


@pytest.fixture(scope="module")
def riser(tmp_path_factory) -> Path:
    """The riser with the forces of Tanaka et al., the viscous torque and DSMC collisions, its mesh and
    parcels written once for all cases."""
    case = tmp_path_factory.mktemp("model_names") / "riser"
    short_riser(case, collision_model="noTimeCounter", torque_model="viscousTorque")
    return case


def edited_copy(riser: Path, folder: Path, edits) -> Path:
    case = folder / "case"
    shutil.copytree(riser, case)
    for entry, option, value in edits:
        foam_dictionary(case / CLOUD, "-entry", entry, option, *(() if value is None else (value,)))
    return case


def assert_stops_cleanly(case: Path, application: str, keyword: str, wrong: str, valid: str) -> float:
    """Run application on case: exit 1 with the FatalIOError's text naming the file, keyword,
    wrong and valid name; no stack trace; the case unchanged but for the log.  Returns the
    run's wall time."""
    before = tree_digest(case)
    result = run_foam(case, application, timeout=120, check=False)
    log = result.log
    message = log[log.find("FOAM FATAL"):]
    assert result.returncode == 1, f"exit {result.returncode}:\n{log[-3000:]}"
    assert "FOAM FATAL IO ERROR" in log, log[-3000:]
    for text in (CLOUD, keyword, wrong, valid):
        assert text in message, f"{text!r} missing from:\n{message[:1500]}"
    assert "FOAM aborting" not in log and "printStack" not in log and "\n#0 " not in log, log[-3000:]
    assert "Constructing cloud" not in log, "the names must be checked before the cloud is built"
    assert tree_digest(case) == before, "nothing may be written"
    return result.wall_time


@pytest.mark.parametrize("family", list(MISSPELT))
def test_misspelt_name_stops_before_the_cloud_is_built(riser, tmp_path, family):
    edits, keyword, wrong, valid = MISSPELT[family]
    case = edited_copy(riser, tmp_path, edits)
    wall = assert_stops_cleanly(case, "dsmcParcelFoam", keyword, wrong, valid)
    report(f"misspelt {family}", 0.0, wall)


def test_dsmcCloudFoam_checks_the_names_too(riser, tmp_path):
    edits, keyword, wrong, valid = MISSPELT["particle force"]
    case = edited_copy(riser, tmp_path, edits)
    wall = assert_stops_cleanly(case, "dsmcCloudFoam", keyword, wrong, valid)
    report("misspelt particle force, dsmcCloudFoam", 0.0, wall)


def test_valid_names_other_than_the_template_pass(riser, tmp_path):
    """The check refuses no valid name: other schemes of each checked kind (the tensor
    scheme of SaffmanLift's grad(U) included) and a cloud function run through."""
    case = edited_copy(riser, tmp_path, [
        ("solution.interpolationSchemes.U", "-set", "cellPoint"),
        ("solution.interpolationSchemes.gradp", "-set", "cellPoint"),
        ("solution.integrationSchemes.U", "-set", "Euler"),
        ("subModels.particleForces.MagnusLift", "-set", "{ interpolation cellPoint; }"),
        ("subModels.particleForces.SaffmanLift", "-set", "{ interpolation cellPoint; }"),
        ("subModels.viscousTorqueCoeffs.interpolation", "-add", "cellPoint"),
        ("cloudFunctions.voidFraction1", "-add", "{ type voidFraction; }"),
    ])
    result = run_foam(case, "dsmcParcelFoam", timeout=300)
    assert "Constructing cloud" in result.log and "\nEnd" in result.log
    report("valid alternative names", 0.0, result.wall_time)
