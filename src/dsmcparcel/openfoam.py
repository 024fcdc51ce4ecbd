"""Running OpenFOAM (Debian's v1912 binaries and the project's own): the one
place that builds an application's command line and launches it, for the
package, the tests, the studies and the benchmark.  An application runs
serially or under mpirun, and optionally pinned to a core (taskset), timed
per rank (/usr/bin/time -v) or under a tool such as valgrind or perf.

The project's binaries and scripts are found from the environment, never
from where this package is installed: ``DSMCPARCEL_DIR`` (exported by the
project's ``etc/bashrc`` and by ``./Allrun``) names the dsmcParcelFoam
checkout whose ``platforms/<WM_OPTIONS>`` holds the solver, utilities and
libraries, and whose ``cases/`` and ``tutorials/`` hold the presets' scripts.
"""

from __future__ import annotations

import os
import shlex
import subprocess
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

__all__ = ["PROJECT_VARIABLE", "FoamError", "FoamProcess", "FoamRun", "foam_command", "foam_env", "foam_process",
           "project_dir", "run_application"]

#: The environment variable that names the dsmcParcelFoam checkout
PROJECT_VARIABLE = "DSMCPARCEL_DIR"

_SOURCE_BASHRC = "source the dsmcParcelFoam checkout's etc/bashrc (. etc/bashrc in it)"


class FoamError(RuntimeError):
    """An application that could not start or exited non-zero, or no project environment;
    the message says which, and for a failed run names the case and its log's end."""


def project_dir() -> Path:
    """The dsmcParcelFoam checkout named by ``DSMCPARCEL_DIR``; FoamError when it is unset
    or not a folder."""
    value = os.environ.get(PROJECT_VARIABLE)
    if not value:
        raise FoamError(f"{PROJECT_VARIABLE} is not set: {_SOURCE_BASHRC}")
    path = Path(value)
    if not path.is_dir():
        raise FoamError(f"{PROJECT_VARIABLE}={value} is not a folder: {_SOURCE_BASHRC}")
    return path


def foam_env() -> dict[str, str]:
    """The environment OpenFOAM's binaries need.

    The caller's environment, with what Debian's binaries need when no
    OpenFOAM environment is set (WM_PROJECT_DIR), and the platform folders
    of the checkout that ``DSMCPARCEL_DIR`` names first on the paths (its
    solver before any other on PATH, as ``./Allrun`` runs this checkout's).
    """
    env = dict(os.environ)
    if "WM_PROJECT_DIR" not in env:
        env["WM_PROJECT_DIR"] = "/usr/share/openfoam"
    root = env.get(PROJECT_VARIABLE)
    if root:
        platform = Path(root) / "platforms" / env.get("WM_OPTIONS", "linux64GccDPInt32Opt")
        env["PATH"] = f"{platform / 'bin'}:{env.get('PATH', '')}"
        env["LD_LIBRARY_PATH"] = f"{platform / 'lib'}:{env.get('LD_LIBRARY_PATH', '')}"
    return env


def foam_command(case: Path, args: list[str] | tuple[str, ...], ranks: int = 1,
                 wrapper: Sequence[str] = (), *, core: int | None = None,
                 time_report: Path | None = None) -> list[str]:
    """The command line of application ``args[0]`` on ``case``.

    ``ranks`` > 1: under mpirun with -parallel (as root, and on more ranks
    than cores where a test asks for it).  ``wrapper`` (a tool such as
    valgrind or perf with its options) goes before the application.
    ``time_report``: each rank under ``/usr/bin/time -v``, its report (peak
    memory, CPU time) in ``<time_report>.<rank>``.  ``core``: a serial run
    pinned to that core with taskset (mpirun places its ranks itself).
    """
    command = [*wrapper, args[0], "-case", str(case), *args[1:]]
    if time_report is not None:
        if ranks > 1:
            report = shlex.quote(str(time_report))
            command = ["sh", "-c", f'exec /usr/bin/time -v -o {report}.$OMPI_COMM_WORLD_RANK "$0" "$@"', *command]
        else:
            command = ["/usr/bin/time", "-v", "-o", f"{time_report}.0", *command]
    if core is not None:
        if ranks > 1:
            raise ValueError("foam_command: core pins a serial run; under mpirun the ranks are placed by mpirun")
        command = ["taskset", "-c", str(core), *command]
    if ranks > 1:
        command = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), *command, "-parallel"]
    return command


@dataclass(frozen=True)
class FoamRun:
    command: list[str]
    returncode: int
    log: str
    wall_time: float


class FoamProcess(subprocess.Popen):
    """A started application (from :func:`foam_process`): a Popen that knows its log and
    when it started, and :meth:`finish` waits for it as :func:`run_application` does."""

    log: Path
    started: float

    def finish(self, timeout: float | None = None, check: bool = True) -> FoamRun:
        """Wait for the end (killed past ``timeout``, and TimeoutExpired raised); with
        ``check`` a non-zero exit raises FoamError with the log's last lines."""
        try:
            self.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.kill()
            self.wait()
            raise
        wall = time.perf_counter() - self.started
        run = FoamRun(list(self.args), self.returncode, self.log.read_text(errors="replace"), wall)
        if check and run.returncode != 0:
            raise FoamError(f"{' '.join(run.command)} failed ({run.returncode}), see {self.log}:\n{run.log[-4000:]}")
        return run


def foam_process(case: Path, args: list[str] | tuple[str, ...], log: Path, ranks: int = 1,
                 wrapper: Sequence[str] = (), append: bool = False, *, core: int | None = None,
                 time_report: Path | None = None, new_session: bool = False) -> FoamProcess:
    """Start application ``args[0]`` on ``case`` (:func:`foam_command`) with its output in
    ``log`` (added to its end with ``append``, as RunFunctions' ``runApplication -a``).
    ``new_session``: in a session of its own, so that a kill of its process group ends
    mpirun's ranks too.  An application that is not found raises FoamError."""
    command = foam_command(case, args, ranks, wrapper, core=core, time_report=time_report)
    env = foam_env()
    started = time.perf_counter()
    with log.open("ab" if append else "wb") as out:  # the child keeps its own copy of the descriptor
        try:
            process = FoamProcess(command, stdout=out, stderr=subprocess.STDOUT, env=env,
                                  start_new_session=new_session)
        except FileNotFoundError as error:
            hint = "" if env.get(PROJECT_VARIABLE) else f" ({PROJECT_VARIABLE} is not set: {_SOURCE_BASHRC})"
            raise FoamError(f"cannot run {command[0]}: not found on PATH{hint}") from error
    process.log, process.started = log, started
    return process


def run_application(case: Path, *args: str, ranks: int = 1, log: Path | None = None,
                    timeout: float | None = None, check: bool = True, wrapper: Sequence[str] = (),
                    core: int | None = None, time_report: Path | None = None) -> FoamRun:
    """Run application ``args[0]`` on ``case`` to its end (:func:`foam_process`, then
    :meth:`FoamProcess.finish`), its output in ``log`` (``case/log.<application>`` by
    default); with ``check`` a non-zero exit raises FoamError with the log's last lines."""
    case = Path(case)
    log = log if log is not None else case / f"log.{Path(args[0]).name}"
    process = foam_process(case, args, log, ranks, wrapper, core=core, time_report=time_report)
    return process.finish(timeout, check)
