"""A matrix of riser runs: checked before anything runs, run serial or
decomposed, resumed after an interruption, with progress and the time left.

The runs' case folders go to a *runs folder* (large, never committed); what
is committed goes to a *results folder*, which ``matrix.json`` ties to one
study.  A results or runs folder that belongs to another study, or that
holds a run of the same name with other parameters, stops the invocation
before anything runs; finished runs are never rerun or deleted.  A run
whose case folder is not on this machine but whose result is committed
(``runs/<name>.json`` in the results folder, finished on another machine
or in another checkout) counts as finished.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import threading
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .runs import (Progress, RunError, RunSpec, committed_record, committed_result_path, execute_run, read_record,
                   run_state, same_run)

__all__ = ["MATRIX_RECORD", "SweepError", "add_matrix_arguments", "check_matrix", "estimated_cost", "interrupted",
           "recorded_specs", "run_matrix_as_asked", "run_matrix"]

MATRIX_RECORD = "matrix.json"


class SweepError(Exception):
    """A matrix that cannot be run as asked; the message is one line that says why."""


def interrupted(study: str) -> int:
    """What a study's command says and returns on Ctrl-C (after run_matrix stopped its solvers):
    one line, no traceback, the shell's code for SIGINT."""
    print(f"{study}: interrupted; every unfinished run keeps its latest complete write, "
          "and the same command resumes from there", file=sys.stderr, flush=True)
    return 130


def add_matrix_arguments(parser: argparse.ArgumentParser, runs: Path, results: Path) -> None:
    """The options every matrix script takes: where runs and results go, ranks, jobs, analysis only."""
    parser.add_argument("--np", type=int, default=1, dest="ranks", help="ranks per run (decomposed when > 1)")
    parser.add_argument("--jobs", type=int, default=1, help="runs at once (default 1)")
    parser.add_argument("--runs", type=Path, default=runs, help=f"case folders (default {runs})")
    parser.add_argument("--results", type=Path, default=results, help=f"committed results (default {results})")
    parser.add_argument("--analyse", action="store_true",
                        help="do not run: (re)write the results of the finished runs")
    parser.add_argument("--progress-interval", type=float, default=60.0, help="seconds between progress lines")
    parser.add_argument("--cheapest-first", action="store_true",
                        help="with --jobs > 1, still start the cheapest runs first (default: the dearest)")
    parser.add_argument("--only", type=lambda text: [n.strip() for n in text.split(",") if n.strip()],
                        default=None, metavar="NAME[,NAME...]",
                        help="run only these runs of the matrix now (the results still cover all of it): "
                        "to fit what is left into the time a machine has")


def _recorded_runs(study: str, results: Path) -> dict[str, Any]:
    """The runs (fingerprints by name) of the study's matrix record; none without one.
    SweepError for a record that is not one, or is another study's."""
    record = results / MATRIX_RECORD
    if not record.is_file():
        return {}
    try:
        known = json.loads(record.read_text())
    except json.JSONDecodeError as error:
        raise SweepError(f"{record}: not a matrix record ({error})") from error
    if known.get("study") != study:
        raise SweepError(f"{results}: belongs to the study {known.get('study')!r}, not {study!r}")
    return known.get("runs", {})


def check_matrix(study: str, specs: Sequence[RunSpec], results: Path, runs: Path) -> None:
    """Refuse, before anything runs, what would mix this matrix with another."""
    names = [s.name for s in specs]
    if not specs:
        raise SweepError(f"{study}: the matrix has no runs")
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise SweepError(f"{study}: run names given twice: {', '.join(duplicates)}")
    known = _recorded_runs(study, results)
    for spec in specs:
        old = known.get(spec.name)
        if old is not None and same_run(old) != spec.identity():
            raise SweepError(f"{results}: run {spec.name} was recorded with other parameters "
                             "(a different matrix); choose another results folder")
    for spec in specs:
        try:
            if (runs / spec.name).exists():
                run_state(runs / spec.name, spec, find_restart=False)
        except RunError as error:
            raise SweepError(str(error)) from error


def recorded_specs(study: str, results: Path, specs: Sequence[RunSpec] = ()) -> list[RunSpec]:
    """Every run the study's matrix record names (each run some invocation asked for), with
    ``specs`` in place of the recorded runs of their names: what a study's results cover,
    whichever part of it one invocation runs."""
    known = {name: RunSpec.from_fingerprint(run) for name, run in _recorded_runs(study, results).items()}
    known.update({s.name: s for s in specs})
    return list(known.values())


def _claim(study: str, specs: Sequence[RunSpec], results: Path) -> None:
    record = results / MATRIX_RECORD
    known: dict[str, Any] = json.loads(record.read_text()) if record.is_file() else {"study": study, "runs": {}}
    known["runs"].update({s.name: s.fingerprint() for s in specs})
    results.mkdir(parents=True, exist_ok=True)
    tmp = record.with_suffix(".tmp")
    tmp.write_text(json.dumps(known, indent=1) + "\n")
    tmp.replace(record)


def estimated_cost(spec: RunSpec) -> float:
    """Relative cost of a run, for the time left: parcel-and-cell steps over the run.

    Steps per simulated second scale as v_t/d (the collision-bound step,
    shared/notes/physics-checks.md) times the solid fraction over the
    collision-probability limit; the gas costs about as much as 30 parcels
    per cell.
    """
    p = spec.params
    steps_per_second = p.terminal_velocity / p.diameter * max(p.solid_fraction / 0.004, 0.5) \
        / p.max_collision_probability
    return (p.parcels + 30 * p.ny * p.nz) * p.end_time * steps_per_second


@dataclass
class _Forecast:
    """The matrix's time left.  A run not started costs its estimated_cost
    times the wall time per unit cost measured on the finished runs of its
    particle size (of all finished runs while its size has none; of the
    running runs while none has finished); a running run costs what its own
    pace says is left; the sum is shared among the jobs.  The cost model
    alone misses the particle size's share by up to 4 times (the collision
    rate of clustered cells), the measured rates do not."""

    cost: dict[str, float]
    size: dict[str, float]
    jobs: int
    rates: dict[str, float] = field(default_factory=dict)

    def finished(self, name: str, wall: float) -> None:
        if wall > 0:
            self.rates[name] = wall / self.cost[name]

    def left(self, waiting: Sequence[str], running: Sequence[Progress]) -> float:
        rates = dict(self.rates)
        if not rates:
            rates = {p.name: p.wall / (self.cost[p.name] * p.fraction) for p in running
                     if p.fraction > 0.02 and p.start_time == 0 and p.wall > 0}

        def rate(name: str) -> float:
            alike = [r for n, r in rates.items() if self.size[n] == self.size[name]] or list(rates.values())
            return statistics.median(alike) if alike else math.nan

        serial = sum(self.cost[n] * rate(n) for n in waiting) + sum(p.left for p in running)
        return serial / self.jobs


def _minutes(seconds: float) -> str:
    if not math.isfinite(seconds):
        return "?"
    return f"{seconds / 60:.1f} min" if seconds < 5400 else f"{seconds / 3600:.1f} h"


def run_matrix(
    study: str,
    specs: Sequence[RunSpec],
    results: Path,
    runs: Path,
    *,
    ranks: int = 1,
    jobs: int = 1,
    cheapest_first: bool = False,
    only: Sequence[str] | None = None,
    on_finished: Callable[[RunSpec, dict[str, Any]], None] | None = None,
    say: Callable[[str], None] = print,
    progress_interval: float = 60.0,
) -> dict[str, dict[str, Any]]:
    """Run every spec to its end (finished ones skipped); returns the run records by name.

    ``ranks`` per run (decomposed when more than one), ``jobs`` runs at once;
    with ``only``, just the runs of those names (the others are left as they
    are and are not returned unless finished).  ``on_finished`` is called as
    each run finishes (to write its results).
    """
    if ranks < 1 or jobs < 1:
        raise SweepError(f"{study}: ranks and jobs must be at least 1")
    unknown = sorted(set(only or ()) - {s.name for s in specs})
    if unknown:
        raise SweepError(f"{study}: --only names runs the matrix does not have: {', '.join(unknown)}")
    check_matrix(study, specs, results, runs)
    _claim(study, specs, results)
    runs.mkdir(parents=True, exist_ok=True)
    records: dict[str, dict[str, Any]] = {}
    todo: list[RunSpec] = []
    for spec in specs:
        case = runs / spec.name
        committed = None if case.exists() else committed_record(committed_result_path(results, spec.name), spec)
        if committed is not None:  # finished elsewhere; its case folder is not here
            records[spec.name] = committed
        elif case.exists() and run_state(case, spec, find_restart=False).status == "finished":
            records[spec.name] = read_record(case) or {}
        elif only is None or spec.name in only:
            todo.append(spec)
    # one at a time: cheapest first, so results come early; several at once: dearest first,
    # so the long runs do not end alone (longest-processing-time-first scheduling)
    todo.sort(key=estimated_cost, reverse=jobs > 1 and not cheapest_first)
    cost = {s.name: estimated_cost(s) for s in specs}
    forecast = _Forecast(cost, {s.name: s.params.diameter for s in specs}, jobs)
    for name, record in records.items():
        forecast.finished(name, record.get("wall_time", 0.0))
    left_out = len(specs) - len(records) - len(todo)
    say(f"{study}: {len(specs)} runs, {len(records)} finished, {len(todo)} to run "
        f"({ranks} rank{'s' if ranks > 1 else ''} each, {jobs} at a time)"
        + (f"; {left_out} left for later (--only)" if left_out else ""))
    lock = threading.Lock()
    running: dict[str, Progress] = {}

    def matrix_left() -> str:
        waiting = [s.name for s in todo if s.name not in records and s.name not in running]
        return _minutes(forecast.left(waiting, list(running.values())))

    def report(progress: Progress) -> None:
        with lock:
            running[progress.name] = progress
            fraction = min(max(progress.fraction, 0.0), 1.0)
            say(f"{study}: [{len(records)}/{len(specs)} done] {progress.name}: t = {progress.simulated:.4g} of "
                f"{progress.end_time:g} s ({100 * fraction:.0f}%), {_minutes(progress.wall)} so far, "
                f"about {_minutes(progress.left)} left; the matrix about {matrix_left()} left")

    stop = threading.Event()

    def one(spec: RunSpec) -> None:
        record = execute_run(runs / spec.name, spec, ranks, on_progress=report,
                             progress_interval=progress_interval, announce=say, stop=stop)
        with lock:
            running.pop(spec.name, None)
            records[spec.name] = record
            forecast.finished(spec.name, record.get("wall_time", 0.0))
            say(f"{study}: [{len(records)}/{len(specs)} done] {spec.name} finished in "
                f"{_minutes(record.get('wall_time', math.nan))}; the matrix about {matrix_left()} left")
        if on_finished is not None:
            on_finished(spec, record)

    if jobs == 1:
        for spec in todo:
            one(spec)
    else:
        # An interrupt reaches only this thread: it stops the runs of the
        # other threads (as a kill would) and starts no more
        pool = ThreadPoolExecutor(max_workers=jobs)
        try:
            for future in [pool.submit(one, s) for s in todo]:
                future.result()
        except BaseException:
            stop.set()
            pool.shutdown(wait=True, cancel_futures=True)
            raise
        pool.shutdown()
    return {s.name: records[s.name] for s in specs if s.name in records}


def run_matrix_as_asked(study: str, specs: Sequence[RunSpec], args: argparse.Namespace,
                        say: Callable[[str], None] = print) -> dict[str, dict[str, Any]]:
    """run_matrix with the options add_matrix_arguments added to a study's command;
    nothing is run with --analyse (the records are then those already finished: none here)."""
    if args.analyse:
        return {}
    return run_matrix(study, specs, args.results, args.runs, ranks=args.ranks, jobs=args.jobs,
                      cheapest_first=args.cheapest_first, only=args.only,
                      progress_interval=args.progress_interval, say=say)
