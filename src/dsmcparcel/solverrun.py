"""``dsmcparcel run``: a case's solver as its Allrun runs it, with its progress shown.

The solver is started through :func:`dsmcparcel.openfoam.foam_process`, its
output added to ``log.dsmcParcelFoam`` as RunFunctions' ``runApplication -a``
does (serial) or ``runParallel -a`` (on the ranks of
``system/decomposeParDict``).  While it runs, the simulated time is shown
against ``endTime`` with an estimate of the wall time left: one line that
updates in place on a terminal, a new line every few seconds otherwise (a
log).  The exit code is the solver's; on a failure the end of the log is
printed.  :func:`read_solver_log` gives a log's sessions and wall time to
the report.
"""

from __future__ import annotations

import argparse
import math
import re
import signal
import subprocess
import sys
import threading
import time
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, TextIO

from foamlib import FoamFile

from .openfoam import foam_process

__all__ = ["LOG_NAME", "ProgressDisplay", "SolverLog", "add_parser", "format_duration", "read_solver_log",
           "run_solver"]

APPLICATION = "dsmcParcelFoam"
LOG_NAME = f"log.{APPLICATION}"

#: A time step's line in an OpenFOAM solver's log (the banner's "Time   : 01:33:17" is not one)
_TIME = re.compile(rb"^Time = (\S+)\s*$", re.M)
_TIME_TEXT = re.compile(_TIME.pattern.decode(), re.M)
#: Each start of an application prints its banner with this line
_SESSION = re.compile(r"^Exec   :", re.M)
_WALL = re.compile(rf"^{APPLICATION}: wall time (\S+) s", re.M)
_CLOCK = re.compile(r"ClockTime = (\S+) s")
_FINISHED = "the run is finished, nothing to do"


def format_duration(seconds: float) -> str:
    """``seconds`` as a person reads it: 42 s, 3 min 41 s, 1 h 05 min."""
    if not math.isfinite(seconds):
        return "?"
    seconds = max(0.0, seconds)
    if seconds < 60:
        return f"{seconds:.0f} s"
    minutes, rest = divmod(round(seconds), 60)
    if minutes < 60:
        return f"{minutes} min {rest:02d} s"
    hours, minutes = divmod(minutes, 60)
    return f"{hours} h {minutes:02d} min"


@dataclass(frozen=True)
class SolverLog:
    """What a solver log, appended to by each start, says of its runs."""

    sessions: int  # starts that advanced the time
    wall_time: float  # s, summed over them
    last_time: float  # the latest time step it logged (nan: none)
    finished_already: bool  # its last start found the run at its end time


def read_solver_log(path: Path) -> SolverLog | None:
    """The sessions and wall time of ``path`` (None if there is no such log).

    A session's wall time is the solver's own closing line ("dsmcParcelFoam:
    wall time"), or for a session that was cut off its last ClockTime."""
    try:
        text = Path(path).read_text(errors="replace")
    except FileNotFoundError:
        return None
    sessions, wall, last = 0, 0.0, math.nan
    chunks = _SESSION.split(text)[1:] or [text]
    for chunk in chunks:
        steps = _TIME_TEXT.findall(chunk)
        if not steps:
            continue
        sessions += 1
        last = _number(steps[-1])
        closing = _WALL.findall(chunk) or _CLOCK.findall(chunk)
        if closing:
            wall += float(closing[-1])
    return SolverLog(sessions, wall, last, _FINISHED in chunks[-1])


def _number(text: bytes | str) -> float:
    try:
        return float(text)
    except ValueError:
        return math.nan


class ProgressDisplay:
    """The simulated time against the end time, and the wall time left at
    the recent pace (over the last quarter of the time since the first step
    seen, at least ``window`` seconds: the riser's steps slow down as its
    clusters form): rewritten in place on a terminal, one line each
    ``interval`` seconds otherwise."""

    def __init__(self, stream: TextIO, end_time: float, *, interval: float = 5.0, terminal: bool | None = None,
                 window: float = 30.0, clock: Callable[[], float] = time.monotonic) -> None:
        self.stream, self.end_time, self.interval, self.window, self.clock = stream, end_time, interval, window, clock
        self.terminal = _is_terminal(stream) if terminal is None else terminal
        self.started = clock()
        self.samples: deque[tuple[float, float]] = deque()  # (wall, simulated) of the steps seen, recent ones
        self.first_step = math.nan  # wall clock of the first step seen
        self.simulated = math.nan
        self._shown = -math.inf
        self._width = 0

    def left(self, now: float) -> float:
        """Wall time to the end time at the recent pace (nan until two steps are seen)."""
        if len(self.samples) < 2:
            return math.nan
        (wall0, simulated0), (wall1, simulated1) = self.samples[0], self.samples[-1]
        if not simulated1 > simulated0:
            return math.nan
        rate = (simulated1 - simulated0) / max(wall1 - wall0, 1e-9)
        return (self.end_time - self.simulated) / rate

    def text(self, now: float) -> str:
        elapsed = format_duration(now - self.started)
        if not math.isfinite(self.simulated):
            return f"{APPLICATION}: starting (end time {self.end_time:g} s), {elapsed} so far"
        percent = 100 * min(max(self.simulated / self.end_time, 0.0), 1.0) if self.end_time > 0 else math.nan
        left = self.left(now)
        estimate = f"about {format_duration(left)} left" if math.isfinite(left) else "estimating the time left"
        return (f"{APPLICATION}: t = {self.simulated:.4g} of {self.end_time:g} s ({percent:.0f} %), "
                f"{elapsed} so far, {estimate}")

    def update(self, simulated: float | None) -> None:
        now = self.clock()
        if simulated is not None and math.isfinite(simulated):
            self.simulated = simulated
            self.samples.append((now, simulated))
            if not math.isfinite(self.first_step):
                self.first_step = now
            window = max(self.window, (now - self.first_step) / 4)
            while len(self.samples) > 2 and self.samples[1][0] <= now - window:
                self.samples.popleft()
        if self.terminal:
            self._rewrite(self.text(now))
        elif now - self._shown >= self.interval and math.isfinite(self.simulated):
            self._shown = now
            print(self.text(now), file=self.stream, flush=True)

    def finish(self, line: str) -> None:
        """End the display with ``line`` (on a terminal in place of the updating one)."""
        if self.terminal:
            self._rewrite(line)
            self.stream.write("\n")
            self.stream.flush()
        else:
            print(line, file=self.stream, flush=True)

    def _rewrite(self, line: str) -> None:
        pad = max(0, self._width - len(line))
        self.stream.write("\r" + line + " " * pad)
        self.stream.flush()
        self._width = len(line)


def _is_terminal(stream: TextIO) -> bool:
    try:
        return stream.isatty()
    except (AttributeError, ValueError):
        return False


class _LogFollower:
    """The new complete lines of a growing log, from where it ended when the run began."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.start = self.offset = path.stat().st_size if path.exists() else 0

    def latest_time(self) -> float | None:
        try:
            with self.path.open("rb") as f:
                f.seek(self.offset)
                data = f.read()
        except FileNotFoundError:
            return None
        end = data.rfind(b"\n") + 1
        self.offset += end
        steps = _TIME.findall(data[:end])
        return _number(steps[-1]) if steps else None

    def session_text(self) -> str:
        """Everything this run added to the log."""
        with self.path.open("rb") as f:
            f.seek(self.start)
            return f.read().decode(errors="replace")


def decomposed_ranks(case: Path) -> int:
    """numberOfSubdomains of ``system/decomposeParDict``."""
    return int(FoamFile(Path(case) / "system" / "decomposeParDict")["numberOfSubdomains"])


def run_solver(case: Path, ranks: int = 1, *, stream: TextIO = sys.stdout, interval: float = 5.0,
               poll: float = 0.5, terminal: bool | None = None) -> int:
    """Run the solver on ``case`` to its end time, its output added to
    ``log.dsmcParcelFoam``, showing its progress on ``stream``; returns its exit code."""
    case = Path(case).absolute()
    log = case / LOG_NAME
    end_time = float(FoamFile(case / "system" / "controlDict")["endTime"])
    follower = _LogFollower(log)
    ran_on = f" ({ranks} processes)" if ranks > 1 else ""
    print(f"Running {APPLICATION}{ran_on} on {case}, its log in {LOG_NAME}", file=stream, flush=True)
    display = ProgressDisplay(stream, end_time, interval=interval, terminal=terminal)
    process = foam_process(case, [APPLICATION], log, ranks, append=True)
    previous = _stop_on_sigterm()
    try:
        while True:
            try:
                code = process.wait(timeout=poll)
                break
            except subprocess.TimeoutExpired:
                display.update(follower.latest_time())
    except KeyboardInterrupt:
        _end(process)
        display.finish(f"{APPLICATION}: interrupted at {_at(display.simulated)}; run again to continue "
                       "from the latest complete write")
        return 130
    except BaseException:
        _end(process)
        raise
    finally:
        _restore(previous)
    display.update(follower.latest_time())
    wall = format_duration(display.clock() - display.started)
    session = follower.session_text()
    if code != 0:
        display.finish(f"{APPLICATION}: failed (exit code {code}) at {_at(display.simulated)} after {wall}")
        tail = "\n".join(session.rstrip().splitlines()[-20:])
        print(f"dsmcparcel run: the end of {log}:\n{tail}", file=sys.stderr, flush=True)
        return code
    if _FINISHED in session:
        display.finish(f"{APPLICATION}: the run had reached its end time {end_time:g} s already, nothing to do")
    else:
        display.finish(f"{APPLICATION}: t = {display.simulated:.4g} of {end_time:g} s, done in {wall}")
    return 0


def _at(simulated: float) -> str:
    return f"t = {simulated:.4g} s" if math.isfinite(simulated) else "the start, before its first step"


def _end(process: subprocess.Popen[bytes]) -> None:
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


def _stop_on_sigterm() -> object:
    """A SIGTERM (a batch system's, a test's timeout) ends the solver too."""
    if threading.current_thread() is not threading.main_thread():
        return None

    def stop(signum: int, frame: object) -> None:
        raise SystemExit(128 + signum)

    return signal.signal(signal.SIGTERM, stop)


def _restore(previous: object) -> None:
    if previous is not None:
        signal.signal(signal.SIGTERM, previous)  # type: ignore[arg-type]


# ----- dsmcparcel run ------------------------------------------------------------


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "run",
        help=f"run a case's {APPLICATION}, showing the simulated time and the time left",
        description=f"Run {APPLICATION} on CASE to its endTime (continuing from the latest write when "
        f"controlDict says startFrom latestTime), its output added to CASE/{LOG_NAME} as RunFunctions' "
        "runApplication -a does. Its progress is shown: the simulated time against endTime and an estimate "
        "of the wall time left, on one updating line on a terminal, on a new line every --interval seconds "
        "otherwise. The exit code is the solver's.",
    )
    parser.add_argument("case", nargs="?", default=".", type=Path, help="the case folder (default: .)")
    parser.add_argument("-parallel", "--parallel", action="store_true",
                        help="run the decomposed case under mpirun on the ranks of system/decomposeParDict")
    parser.add_argument("--np", type=int, default=None, metavar="N", help="with -parallel: N ranks instead")
    parser.add_argument("--interval", type=float, default=5.0, metavar="S",
                        help="seconds between progress lines when the output is not a terminal (default %(default)s)")
    parser.set_defaults(run=_run_command)


def _run_command(args: argparse.Namespace) -> int:
    case: Path = args.case
    if not (case / "system" / "controlDict").is_file():
        print(f"dsmcparcel run: {case}: not an OpenFOAM case (no system/controlDict)", file=sys.stderr)
        return 1
    ranks = 1
    if args.parallel:
        ranks = args.np or decomposed_ranks(case)
        if ranks > 1 and not (case / "processor0").is_dir():
            print(f"dsmcparcel run: {case}: not decomposed (no processor0): run decomposePar first", file=sys.stderr)
            return 1
    return run_solver(case, ranks, interval=args.interval)
