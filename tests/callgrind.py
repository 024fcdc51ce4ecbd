"""Instruction counts of the cloud's steps, by valgrind's callgrind.

Seconds on a shared machine follow the other jobs; instructions executed do
not: the same binary on the same inputs counts the same on a loaded machine.
The tests use this where they claim that a model a case leaves out costs
nothing."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

__all__ = ["CLOUD_STEPS", "OPTIONAL_MODELS", "InstructionCount", "callgrind_wrapper", "read_callgrind"]

# Collect only inside the cloud's evolve (one call per time step), so the
# start-up, the gas solution and the writes are left out.
CLOUD_STEPS = "Foam::SpinningCloud<*>::evolve()"

#: The models a case can leave out (their dictionary names) and the prefix
#: of the functions callgrind reports for them.  The fast path inlines
#: Magnus's and Saffman's calcCoupled, but their force objects' other
#: members still run for every parcel.
OPTIONAL_MODELS = {
    "MagnusLift": "Foam::MagnusLiftForce<",
    "SaffmanLift": "Foam::SaffmanLiftForce<",
    "viscousTorque": "Foam::ViscousTorque<",
    "modifiedNanbu": "Foam::DSMCCollision<",
}


@dataclass(frozen=True)
class InstructionCount:
    total: int
    functions: frozenset[str]  # every function that ran inside the collected part

    def ran(self, prefix: str) -> bool:
        """Whether any function whose (demangled) name starts with ``prefix`` ran."""
        return any(name.startswith(prefix) for name in self.functions)

    def models_run(self) -> set[str]:
        """The optional models (OPTIONAL_MODELS) whose code ran."""
        return {model for model, prefix in OPTIONAL_MODELS.items() if self.ran(prefix)}


def callgrind_wrapper(output: Path, collect: str = CLOUD_STEPS) -> list[str]:
    """The valgrind command that goes before an application (openfoam.run_application's ``wrapper``)."""
    return ["valgrind", "--tool=callgrind", f"--callgrind-out-file={output}", f"--toggle-collect={collect}"]


def read_callgrind(output: Path) -> InstructionCount:
    """The total and the function names of a callgrind output file."""
    text = Path(output).read_text(errors="replace")
    summary = re.search(r"^summary:\s*(\d+)", text, re.M)
    if summary is None:
        raise ValueError(f"{output}: no 'summary:' line (callgrind did not finish)")
    return InstructionCount(int(summary.group(1)), frozenset(re.findall(r"^c?fn=\(\d+\) (.*)$", text, re.M)))
