"""Every number a riser case is written from is finite: inf and
nan pass comparisons such as ``> 0``, so each check is a finiteness check
first.  Tested as families, over every numeric option of ``dsmcparcel
case`` (found in its parser), every numeric field of RiserParameters and
every numeric entry of the initial-cloud dictionary (found in their
dataclasses), not over a list kept by hand."""

from __future__ import annotations

import argparse
import dataclasses
import math
import re

import pytest

from dsmcparcel.cli import build_parser, main
from dsmcparcel.initcloud import DICTIONARY, InitialCloud
from dsmcparcel.riser import PRESETS, RiserParameters, write_riser_case

NON_FINITE = ("inf", "-inf", "nan")


def _case_parser() -> argparse.ArgumentParser:
    subparsers = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    return subparsers.choices["case"]


#: The options of `dsmcparcel case` that take a number (a type other than text; flags and choices have none)
NUMERIC_OPTIONS = [action for action in _case_parser()._actions
                   if action.option_strings and action.type not in (None, str)]


def _is_numeric(annotation: object) -> bool:
    return bool(re.search(r"\b(float|int)\b", str(annotation)))


NUMERIC_FIELDS = [f.name for f in dataclasses.fields(RiserParameters) if _is_numeric(f.type)]


def test_the_families_are_found():
    """The discovery finds the options and fields it is meant to (a guard against an empty family)."""
    flags = {action.option_strings[0] for action in NUMERIC_OPTIONS}
    assert {"--superficial-velocity", "--diameter", "--parcels", "--seed", "--end-time", "--depth"} <= flags
    assert len(flags) >= 18 and not {"--arrangement", "--collision-model", "--mesher", "--force"} & flags
    assert {"superficial_velocity", "parcels", "delta_t", "mean_particle_velocity"} <= set(NUMERIC_FIELDS)


@pytest.mark.parametrize("option", NUMERIC_OPTIONS, ids=lambda action: action.option_strings[0])
def test_every_numeric_option_refuses_inf_and_nan_as_it_refuses_a_negative_value(tmp_path, option):
    """inf, -inf and nan get the refusal a negative value gets: one line,
    `dsmcparcel case: RiserParameters: <parameter> ...`, exit code 1, and
    no case written."""
    flag = option.option_strings[0]
    refusals = {}
    for value in ("-1", *NON_FINITE):
        target = tmp_path / f"case{value}"
        with pytest.raises(SystemExit) as exit_info:
            main(["case", "tutorial", str(target), f"{flag}={value}", "--dictionaries-only"])
        message = exit_info.value.code
        assert isinstance(message, str) and "\n" not in message, f"{flag}={value}: {message!r}"
        assert message.startswith("dsmcparcel case: RiserParameters: ") and option.dest in message, message
        assert not target.exists(), f"{flag}={value} wrote {target}"
        refusals[value] = message
    for value in NON_FINITE:
        assert refusals[value] == (f"dsmcparcel case: RiserParameters: {option.dest} must be a finite number, "
                                   f"not {float(value)}")


@pytest.mark.parametrize("value", [math.inf, -math.inf, math.nan], ids=str)
@pytest.mark.parametrize("name", NUMERIC_FIELDS)
def test_riser_parameters_refuse_every_non_finite_number(name, value):
    with pytest.raises(ValueError) as error:
        dataclasses.replace(PRESETS["tutorial"], **{name: value})
    assert str(error.value) == f"RiserParameters: {name} must be a finite number, not {value}"


def _keyword(field_name: str) -> str:
    """The dictionary keyword of an InitialCloud field: solid_fraction is solidFraction."""
    head, *rest = field_name.split("_")
    return head + "".join(word.capitalize() for word in rest)


INITIAL_CLOUD_KEYWORDS = [_keyword(f.name) for f in dataclasses.fields(InitialCloud) if _is_numeric(f.type)]


@pytest.fixture(scope="module")
def dictionaries(tmp_path_factory):
    return write_riser_case(tmp_path_factory.mktemp("finite") / "case", PRESETS["tutorial"], generate=False)


@pytest.mark.parametrize("value", NON_FINITE)
@pytest.mark.parametrize("keyword", INITIAL_CLOUD_KEYWORDS)
def test_initial_cloud_reader_refuses_every_non_finite_entry(dictionaries, tmp_path, capsys, keyword, value):
    """`dsmcparcel init-cloud` names the entry in one line and writes nothing
    (a vector entry with one component not finite)."""
    assert {"solidFraction", "parcels", "diameter", "meanVelocity", "fluctuationVelocity", "seed"} == set(
        INITIAL_CLOUD_KEYWORDS)
    case = tmp_path / "case"
    (case / DICTIONARY).parent.mkdir(parents=True)
    for folder in ("system", "constant"):
        for path in (dictionaries / folder).iterdir():
            if path.is_file():
                (case / folder / path.name).parent.mkdir(parents=True, exist_ok=True)
                (case / folder / path.name).write_text(path.read_text())
    text = (case / DICTIONARY).read_text()
    entry = f"(0 0 {value})" if keyword == "meanVelocity" else value
    edited, count = re.subn(rf"^({keyword}\s+)[^;]*;", rf"\g<1>{entry};", text, flags=re.M)
    assert count == 1
    (case / DICTIONARY).write_text(edited)
    assert main(["init-cloud", str(case)]) == 1
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and f"{case / DICTIONARY}: {keyword}: " in err and "finite" in err, err
    assert not (case / "0").exists()
