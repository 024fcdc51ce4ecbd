"""Two builds of the project side by side (``bench/compare-builds``): whether
a change that should leave the results alone does, bit for bit, and what it
does to the step time.

A build is a platform folder with ``bin/`` and ``lib/`` (``platforms/<WM_OPTIONS>``
of a checkout, or a copy of it): its dsmcParcelFoam runs with its own
libdsmcParcels.  The cases are written once, by this checkout's package, and
run by both builds.

bitwise
    The tutorial riser (``dsmcparcel case tutorial``) with each collision
    model asked for, about 100 steps and two writes, serial and
    decomposed as the case's ``Allrun -parallel`` does.  Every file the runs
    write (fields, parcels, ``uniform/``, ``postProcessing``: riser.dat,
    collisions.dat), rank by rank, must be byte for byte the same; the
    fields are written in binary, so the same bytes are the same doubles.
speed
    bench/riser's "same" and "all" cases (``--quick`` for its small ones),
    run by the two builds in turn, ``--repeat`` rounds with the order
    alternated; each round gives the ratio new/old of the wall-clock step
    and of the CPU time a step (ExecutionTime).
instructions
    The same cases at a small size under valgrind's callgrind: the
    instructions of the cloud's steps (SpinningCloud::evolve), which a
    loaded machine does not change, new/old.
"""

from __future__ import annotations

import argparse
import dataclasses
import filecmp
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from dsmcparcel.openfoam import foam_command, foam_env, project_dir
from dsmcparcel.riser import TANAKA_FORCES, write_riser_case

from .cases import fix_time_step, riser_params
from .runner import Run, parse_run

__all__ = ["Build", "compare_outputs", "main"]

#: written by a run but not its result: logs, timings, the decomposition's
#: own files (the same input for both builds)
VOLATILE = ("log.", "time.", "profiling")

#: what a run reads, the same for both builds
INPUTS = ("0", "constant", "system")


@dataclasses.dataclass(frozen=True)
class Build:
    """A platform folder: its bin/ and lib/ go before everything else."""

    path: Path

    def __post_init__(self) -> None:
        for sub in ("bin/dsmcParcelFoam", "lib/libdsmcParcels.so"):
            if not (self.path / sub).exists():
                raise SystemExit(f"compare-builds: {self.path} holds no {sub}: give a platform folder "
                                 "(platforms/<WM_OPTIONS> of a built checkout, or a copy of it)")

    def env(self) -> dict[str, str]:
        env = foam_env()
        env["FOAM_USER_APPBIN"] = str(self.path / "bin")
        env["FOAM_USER_LIBBIN"] = str(self.path / "lib")
        env["PATH"] = f"{self.path / 'bin'}:{env['PATH']}"
        env["LD_LIBRARY_PATH"] = f"{self.path / 'lib'}:{env.get('LD_LIBRARY_PATH', '')}"
        return env


def _run(build: Build, case: Path, args: list[str], ranks: int = 1) -> float:
    log = case / f"log.{args[0]}"
    start = time.perf_counter()
    with log.open("w") as out:
        code = subprocess.run(foam_command(case, args, ranks), stdout=out, stderr=subprocess.STDOUT,
                              env=build.env()).returncode
    if code != 0:
        raise RuntimeError(f"{' '.join(args)} on {case} failed ({code}): see {log}\n{log.read_text()[-3000:]}")
    return time.perf_counter() - start


def _written(case: Path) -> list[Path]:
    """The files a finished run wrote, relative to the case: its time folders
    (each processor's too) and postProcessing, not its inputs or logs."""
    files = []
    for path in sorted(case.rglob("*")):
        rel = path.relative_to(case)
        if not path.is_file() or len(rel.parts) == 1 or any(p.startswith(VOLATILE) for p in rel.parts):
            continue
        inner = rel.parts[1:] if rel.parts[0].startswith("processor") else rel.parts
        if len(inner) > 1 and inner[0] not in INPUTS:
            files.append(rel)
    return files


def compare_outputs(a: Path, b: Path) -> tuple[list[Path], list[str]]:
    """The result files of two runs of one case: those compared, and what differs."""
    files_a, files_b = _written(a), _written(b)
    problems = [f"only in {a.name}: {f}" for f in sorted(set(files_a) - set(files_b))]
    problems += [f"only in {b.name}: {f}" for f in sorted(set(files_b) - set(files_a))]
    for rel in sorted(set(files_a) & set(files_b)):
        if not filecmp.cmp(a / rel, b / rel, shallow=False):
            problems.append(f"differs: {rel}")
    return files_a, problems


def _tutorial(case: Path, model: str, end_time: float, fluctuation: float, filter_width: float | None) -> None:
    """The tutorial riser with collision model ``model`` (and the coupling
    filter of width ``filter_width`` [m] when given), written twice (at half
    the end time and at the end: the write steps give the parcels' pending
    drag momentum outside the tracking pass)."""
    command = [sys.executable, "-c", "import sys; from dsmcparcel.cli import main; sys.exit(main())",
               "case", "tutorial", str(case), "--end-time", repr(end_time), "--write-interval",
               repr(end_time / 2), "--collision-model", model]
    if model != "none":
        command += ["--fluctuation-velocity", repr(fluctuation)]
    if filter_width is not None:
        command += ["--filter-width", repr(filter_width)]
    subprocess.run(command, check=True, env=foam_env(), stdout=subprocess.DEVNULL)


def bitwise(args: argparse.Namespace, old: Build, new: Build) -> int:
    work = Path(args.work or tempfile.mkdtemp(prefix="compare-builds-"))
    failed = 0
    for model in args.models.split(","):
        source = work / model / "case"
        if source.exists():
            shutil.rmtree(source.parent)
        end_time = args.end_time_none if model == "none" else args.end_time
        _tutorial(source, model, end_time, args.fluctuation, args.filter_width)
        for ranks in (int(r) for r in args.ranks.split(",")):
            runs = {}
            for name, build in (("old", old), ("new", new)):
                case = work / model / f"{name}-{ranks}"
                shutil.copytree(source, case)
                if ranks > 1:
                    _run(build, case, ["decomposePar"])
                wall = _run(build, case, ["dsmcParcelFoam"], ranks)
                runs[name] = (case, wall)
            files, problems = compare_outputs(runs["old"][0], runs["new"][0])
            steps = (runs["new"][0] / "log.dsmcParcelFoam").read_text().count("\nTime = ")
            verdict = "bitwise the same" if not problems else f"{len(problems)} DIFFER"
            print(f"{model:14s} {ranks} rank(s): {steps} steps, {len(files)} files compared: {verdict}"
                  f" (old {runs['old'][1]:.1f} s, new {runs['new'][1]:.1f} s)", flush=True)
            for problem in problems[:20]:
                print(f"    {problem}")
            failed += bool(problems)
    if not args.keep and not failed:
        shutil.rmtree(work, ignore_errors=True)
    else:
        print(f"cases kept in {work}")
    return 1 if failed else 0


def _bench_cases(args: argparse.Namespace, work: Path) -> dict[str, Path]:
    """bench/riser's cases ``args.runs`` (same, all) at the size of ``args``."""
    cases = {}
    for name in args.runs.split(","):
        if name not in ("same", "all"):
            raise SystemExit(f"compare-builds: unknown run {name} (same, all)")
        changes = {} if name == "same" else dict(forces=TANAKA_FORCES, torque_model="viscousTorque",
                                                 collision_model="modifiedNanbu")
        case = work / name
        write_riser_case(case, riser_params(args, **changes))
        fix_time_step(case)
        cases[name] = case
    return cases


def instructions(args: argparse.Namespace, old: Build, new: Build) -> int:
    # The instruction counter of the tests' callgrind checks (tests/callgrind.py)
    sys.path.insert(0, str(project_dir() / "tests"))
    from callgrind import callgrind_wrapper, read_callgrind

    work = Path(args.work or tempfile.mkdtemp(prefix="compare-instructions-"))
    cases = _bench_cases(args, work)
    print(f"riser {args.ny}x{args.nz}, {args.parcels} parcels, {args.warmup + args.steps + 1} steps, "
          f"instructions of SpinningCloud::evolve\n  old {old.path}\n  new {new.path}")
    for name, case in cases.items():
        counts = {}
        for label, build in (("old", old), ("new", new)):
            out = case / f"callgrind.{label}"
            with (case / f"log.{label}").open("w") as log:
                subprocess.run(foam_command(case, ["dsmcParcelFoam"], 1, callgrind_wrapper(out)), stdout=log,
                               stderr=subprocess.STDOUT, env=build.env(), check=True)
            counts[label] = read_callgrind(out).total
        print(f"  {name}: old {counts['old']:,}, new {counts['new']:,}, new/old {counts['new'] / counts['old']:.4f}",
              flush=True)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    return 0


def speed(args: argparse.Namespace, old: Build, new: Build) -> int:
    args.ny = args.ny or (40 if args.quick else 80)
    args.nz = args.nz or (40 if args.quick else 80)
    args.parcels = args.parcels or (64_000 if args.quick else 640_000)
    args.steps = args.steps or (40 if args.quick else 50)
    work = Path(args.work or tempfile.mkdtemp(prefix="compare-speed-"))
    cases = _bench_cases(args, work)
    ratios: dict[str, list[float]] = {name: [] for name in cases}
    cpu_ratios: dict[str, list[float]] = {name: [] for name in cases}
    steps: dict[str, dict[str, list[float]]] = {name: {"old": [], "new": []} for name in cases}
    cpu: dict[str, dict[str, list[float]]] = {name: {"old": [], "new": []} for name in cases}
    for k in range(args.repeat):
        order = (("old", old), ("new", new)) if k % 2 == 0 else (("new", new), ("old", old))
        for name, case in cases.items():
            for label, build in order:
                for stale in case.glob("log.*"):
                    stale.unlink()
                log = case / "log.dsmcParcelFoam"
                timed = ["/usr/bin/time", "-v", "-o", str(case / "time.0")]
                start = time.perf_counter()
                with log.open("w") as out:
                    subprocess.run(foam_command(case, ["dsmcParcelFoam"], 1, timed), stdout=out,
                                   stderr=subprocess.STDOUT, env=build.env(), check=True)
                result = parse_run(Run(name, "dsmcParcelFoam", case, args.parcels), case, 1, args.parcels, log,
                                   time.perf_counter() - start, args.warmup, args.steps)
                steps[name][label].append(result["wall_per_step_s"])
                cpu[name][label].append(result["per_step_s"])
            ratios[name].append(steps[name]["new"][-1] / steps[name]["old"][-1])
            cpu_ratios[name].append(cpu[name]["new"][-1] / cpu[name]["old"][-1])
            print(f"round {k + 1}/{args.repeat} {name}: old {steps[name]['old'][-1] * 1e3:.1f} ms/step, "
                  f"new {steps[name]['new'][-1] * 1e3:.1f}, new/old {ratios[name][-1]:.3f} "
                  f"(CPU {cpu_ratios[name][-1]:.3f})", flush=True)
    print(f"\nriser {args.ny}x{args.nz}, {args.parcels} parcels, {args.steps} steps after {args.warmup}, "
          f"{args.repeat} rounds\n  old {old.path}\n  new {new.path}")
    for name in cases:
        for what, r, times in (("wall-clock step", ratios[name], steps[name]),
                               ("CPU time a step", cpu_ratios[name], cpu[name])):
            print(f"  {name}: new/old {what} {statistics.median(r):.3f} (median; rounds "
                  + ", ".join(f"{x:.3f}" for x in r) + f"; min {min(r):.3f}, max {max(r):.3f}); old "
                  f"{statistics.median(times['old']) * 1e3:.1f} ms, new {statistics.median(times['new']) * 1e3:.1f}")
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    return 0


def parser() -> argparse.ArgumentParser:
    cli = argparse.ArgumentParser(prog="bench/compare-builds", description=__doc__,
                                  formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = cli.add_subparsers(dest="what", required=True)
    for name in ("bitwise", "speed", "instructions"):
        p = sub.add_parser(name)
        p.add_argument("old", type=Path, help="platform folder of the reference build")
        p.add_argument("new", type=Path, help="platform folder of the build to check")
        p.add_argument("--work", type=Path, help="folder for the cases (default: a new temporary folder)")
        p.add_argument("--keep", action="store_true", help="keep the cases")
    b = sub.choices["bitwise"]
    b.add_argument("--models", default="modifiedNanbu,noTimeCounter,none",
                   help="collision models, comma-separated (default: modifiedNanbu,noTimeCounter,none)")
    b.add_argument("--ranks", default="1,2", help="serial and/or decomposed, comma-separated (default 1,2)")
    b.add_argument("--end-time", type=float, default=0.04,
                   help="end time [s] of the cases with collisions (default 0.04: about 100 steps of "
                   "the adjusted time step)")
    b.add_argument("--end-time-none", type=float, default=0.2,
                   help="end time [s] of the case without (default 0.2: about 100 steps, most at "
                   "the tutorial's maxDeltaT)")
    b.add_argument("--filter-width", type=float, metavar="B",
                   help="the coupling filter's width b [m] (couplingFilter diffusion; default: none)")
    b.add_argument("--fluctuation", type=float, default=1.0,
                   help="initial velocity fluctuation [m/s] of the cases with collisions (default 1: "
                   "thousands of collisions a step)")
    s = sub.choices["speed"]
    s.add_argument("--runs", default="same,all", help="bench/riser's runs: same, all (default both)")
    s.add_argument("--quick", action="store_true", help="40x40 cells, 64,000 parcels")
    s.add_argument("--repeat", type=int, default=5, help="rounds (default 5)")
    s.add_argument("--ny", type=int)
    s.add_argument("--nz", type=int)
    s.add_argument("--parcels", type=int)
    s.add_argument("--warmup", type=int, default=5)
    s.add_argument("--steps", type=int)
    n = sub.choices["instructions"]
    n.add_argument("--runs", default="same,all", help="bench/riser's runs: same, all (default both)")
    n.add_argument("--ny", type=int, default=20)
    n.add_argument("--nz", type=int, default=20)
    n.add_argument("--parcels", type=int, default=40_000, help="default 40,000 (100 a cell, as the riser)")
    n.add_argument("--warmup", type=int, default=2)
    n.add_argument("--steps", type=int, default=5)
    return cli


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    old, new = Build(args.old.resolve()), Build(args.new.resolve())
    os.chdir(project_dir())
    return {"bitwise": bitwise, "speed": speed, "instructions": instructions}[args.what](args, old, new)
