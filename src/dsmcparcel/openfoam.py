"""Running OpenFOAM (Debian's v1912 binaries and the project's own)."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

PROJECT_DIR = Path(__file__).resolve().parents[2]


def foam_env() -> dict[str, str]:
    """The environment OpenFOAM's binaries need.

    Uses the caller's environment when ``etc/bashrc`` was sourced (or any
    OpenFOAM environment is set); otherwise adds what Debian's binaries need
    (WM_PROJECT_DIR) and the project's platform folders.
    """
    env = dict(os.environ)
    if "WM_PROJECT_DIR" not in env:
        env["WM_PROJECT_DIR"] = "/usr/share/openfoam"
    platform = PROJECT_DIR / "platforms" / env.get("WM_OPTIONS", "linux64GccDPInt32Opt")
    env["PATH"] = f"{platform / 'bin'}:{env.get('PATH', '')}"
    env["LD_LIBRARY_PATH"] = f"{platform / 'lib'}:{env.get('LD_LIBRARY_PATH', '')}"
    return env


def foam_process(case: Path, args: list[str], log: Path, ranks: int = 1) -> subprocess.Popen[bytes]:
    """Start OpenFOAM application ``args[0]`` on ``case`` with its output in ``log``;
    under mpirun with -parallel on more than one rank."""
    command = [args[0], "-case", str(case), *args[1:]]
    if ranks > 1:
        command = ["mpirun", "--allow-run-as-root", "-np", str(ranks), *command, "-parallel"]
    with log.open("wb") as out:  # the child keeps its own copy of the descriptor
        return subprocess.Popen(command, stdout=out, stderr=subprocess.STDOUT, env=foam_env())
