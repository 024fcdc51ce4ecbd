"""``bench/riser``: benchmark dsmcParcelFoam against Debian's MPPICFoam on Tanaka et al.'s riser.

Builds the doubly periodic riser (default: the paper's 80x80 cells and
640,000 parcels of 61.3 um at alpha_p = 0.004; ``--quick``: 40x40 cells,
64,000 parcels on the same box) and runs, in one invocation:

  same     dsmcParcelFoam, the physics MPPICFoam also has: Morsi-Alexander
           drag, pressure gradient, weight; no lift, torque or collisions
  mppic    /usr/bin/MPPICFoam on the same mesh and the same initial parcels:
           sphereDrag, pressureGradient, gravity; no packing, damping,
           isotropy or collision models; the mean flow held by a fixedJump
           of the mixture weight on the z cyclic
  all      dsmcParcelFoam with every force of Tanaka et al., the viscous torque and
           the modified Nanbu DSMC collisions
  parallel "same" decomposed on 2 ranks (decomposePar, method simple,
           n (1 2 1): the cut is across y, the driving gradient of
           dsmcParcelFoam is a volume force, so no cyclic jump is lost)
  mppic_parallel
           "mppic" decomposed the same way: the peer's own 2-rank ratio on
           this machine (its fixed jump is on the z cyclic, which the cut
           leaves whole)
  halves   the machine's own ceiling for "parallel": two independent
           serial runs of one rank's share (half the width, ny/2 cells,
           half the parcels, cyclic where the rank has a processor patch),
           started together, one pinned to each core as mpirun pins the
           ranks; the slower of the two sets the pace, as it would in a
           decomposed run.  No communication at all: what two cores of
           this machine give when the code adds nothing

each for --warmup steps and --steps measured steps at a fixed dt of 2e-4 s
(one more step is run and left out so that the final write is not timed).
Per-step figures come from the ExecutionTime lines of the logs (CPU time of
the master, robust on a shared machine; MPPICFoam prints nothing finer) and,
for dsmcParcelFoam, from its per-step WallClock lines (wall clock of the run
and of cloud.evolve()); the 2-rank ratio uses wall clock, since a rank's CPU
time includes MPI's busy waiting, and is also given by the runs' typical
(median) step, which a spell of another process on the machine, stalling
the decomposed run at its next exchange, does not lengthen.  The cloud/gas split is OpenFOAM's own
profiling (``cloud::solve`` over the time loop, all steps) for both solvers
and, for dsmcParcelFoam, also the exact wall clock of cloud.evolve();
start-up (reading and locating the parcels, building the case) is reported
separately.  Peak memory is /usr/bin/time's maximum resident set size (per
rank for the 2-rank run).  A JSON record goes to bench/results/.

    bench/riser --quick                 # about 2 minutes
    bench/riser                         # the paper's size, about 4 minutes
    bench/riser --quick --runs same,mppic
    bench/riser --repeat 5              # each run 5 times round-robin, medians (14 minutes)
    bench/riser --quick --runs same --profile same   # where the time goes (perf)
    bench/riser --runs same,parallel,halves --repeat 5   # the 2-rank ratio and its ceiling
"""

from __future__ import annotations

import argparse
import datetime as _dt
import json
import os
import platform
import shutil
import time
from pathlib import Path
from typing import Any

from dsmcparcel.openfoam import run_application
from dsmcparcel.riser import TANAKA_FORCES, RiserParameters, write_riser_case
from dsmcparcel.runs import project_commit

from .cases import DT, fix_time_step, riser_params, write_mppic_case
from .ratios import TARGETS, medians, ratios_of
from .runner import Run, profile_run, run_solver

__all__ = ["RUNS", "main", "parser"]

RUNS = ("same", "mppic", "all", "parallel", "halves", "mppic_parallel")
RESULTS = Path(__file__).resolve().parents[1] / "results"


def parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="bench/riser", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="40x40 cells, 64,000 parcels")
    parser.add_argument("--ny", type=int)
    parser.add_argument("--nz", type=int)
    parser.add_argument("--parcels", type=int)
    parser.add_argument("--warmup", type=int, default=5, help="steps left out at the start (default 5)")
    parser.add_argument("--steps", type=int, help="measured steps (default 50, --quick 40)")
    parser.add_argument("--runs", default=",".join(RUNS), help="comma-separated subset of " + ",".join(RUNS))
    parser.add_argument("--work", type=Path, help="folder for the cases (default bench/results/cases-<time>)")
    parser.add_argument("--keep", action="store_true", help="keep the cases")
    parser.add_argument("--cloud-max-co", type=float,
                        help="the cloud's maxCo for the dsmcParcelFoam runs (default: the template's, "
                        "RiserParameters.cloud_max_co; MPPICFoam keeps its 0.3); it sets the parcel "
                        "sub-steps per step (at least 1/maxCo)")
    parser.add_argument("--repeat", type=int, default=1,
                        help="run every case this many times, round-robin, and report each run's "
                        "median (default 1; 3 gives ratios that a change of the machine's load "
                        "during the benchmark does not bias)")
    parser.add_argument("--profile", choices=("same", "all", "mppic"),
                        help="afterwards run this case once more under perf record and print where "
                        "the time goes (functions above 1%% of the samples; also written to "
                        "bench/results/profile-<run>-<time>.txt)")
    parser.add_argument("--mppic-max-co", type=float, default=0.3,
                        help="the cloud's maxCo for MPPICFoam (default its usual 0.3; 1 for the same "
                        "sub-stepping as the dsmcParcelFoam template)")
    return parser


def _plan(args: argparse.Namespace, runs: list[str], work: Path, setup: dict[str, float],
          error: Any) -> list[Run]:
    """Write the cases of ``runs`` into ``work`` (their write times into ``setup``)."""

    def build(name: str, **changes) -> Path:
        case = work / name
        if case.exists():
            shutil.rmtree(case)
        t0 = time.perf_counter()
        write_riser_case(case, riser_params(args, **changes))
        fix_time_step(case, args.cloud_max_co)
        setup[f"write_case_{name}_s"] = time.perf_counter() - t0
        return case

    plan: list[Run] = []
    same = None
    if {"same", "mppic", "parallel", "mppic_parallel"} & set(runs):
        same = build("same")
    if "same" in runs:
        plan.append(Run("same", "dsmcParcelFoam", same, args.parcels))
    if "mppic" in runs:
        t0 = time.perf_counter()
        write_mppic_case(same, work / "mppic", riser_params(args), args.mppic_max_co)
        setup["write_case_mppic_s"] = time.perf_counter() - t0
        plan.append(Run("mppic", "/usr/bin/MPPICFoam", work / "mppic", args.parcels))
    if "all" in runs:
        case = build("all", forces=TANAKA_FORCES, torque_model="viscousTorque", collision_model="modifiedNanbu")
        plan.append(Run("all", "dsmcParcelFoam", case, args.parcels))
    def decomposed(source: Path, name: str) -> Path:
        case = work / name
        if case.exists():
            shutil.rmtree(case)
        shutil.copytree(source, case, ignore=shutil.ignore_patterns("log.*", "time.*"))
        t0 = time.perf_counter()
        run_application(case, "decomposePar")
        setup[f"decomposePar_{name}_s"] = time.perf_counter() - t0
        return case

    if "parallel" in runs:
        plan.append(Run("parallel", "dsmcParcelFoam", decomposed(same, "parallel"), args.parcels, ranks=2))
    if "mppic_parallel" in runs:
        if not (work / "mppic").exists():
            write_mppic_case(same, work / "mppic", riser_params(args), args.mppic_max_co)
        plan.append(Run("mppic_parallel", "/usr/bin/MPPICFoam", decomposed(work / "mppic", "mppic_parallel"),
                        args.parcels, ranks=2))
    if "halves" in runs:
        # one rank's share of the (1 2 1) split: half the width and the cells
        # across it, half the parcels; the same cell size and parcel density
        if args.ny % 2 or args.parcels % 2:
            error("--runs halves needs an even --ny and --parcels")
        # the two halves are the same case (same seed): written once, copied
        half = build("halves/a", ny=args.ny // 2, width=RiserParameters().width / 2, parcels=args.parcels // 2)
        if (work / "halves" / "b").exists():
            shutil.rmtree(work / "halves" / "b")
        shutil.copytree(half, work / "halves" / "b")
        plan.append(Run("halves", "dsmcParcelFoam", work / "halves", args.parcels, ranks=2, pair=True))

    return plan


def _print_summary(args: argparse.Namespace, record: dict[str, Any], out: Path) -> None:
    results, ratios, setup = record["runs"], record["ratios"], record["setup"]
    print(f"\nriser {args.ny}x{args.nz}, {args.parcels} parcels, dt {DT}, {args.steps} steps after {args.warmup}")
    cpu = record["cpu"]
    print(f"on {cpu.get('name', '?')} (family {cpu.get('family', '?')} model {cpu.get('model', '?')}), "
          f"load average {record['loadavg_start'][0]:.2f} at the start, {record['loadavg_end'][0]:.2f} at the end")
    print("(CPU time per step; the '<run> wall' lines: wall clock, cloud = cloud.evolve())")
    print(f"{'run':10s} {'s/step':>9s} {'Mparcel-steps/s':>16s} {'cloud s/step':>13s} {'cloud %':>8s} "
          f"{'gas+rest s':>11s} {'start-up s':>11s} {'peak RSS MiB':>13s}")
    for name, r in results.items():
        cloud = r.get("cloud_per_step_s")
        print(f"{name:10s} {r['per_step_s']:9.4f} {r['parcel_steps_per_s'] / 1e6:16.3f} "
              f"{cloud if cloud is not None else float('nan'):13.4f} "
              f"{100 * r.get('cloud_share', float('nan')):8.1f} "
              f"{r.get('gas_and_rest_per_step_s', float('nan')):11.4f} {r['startup_s']:11.2f} "
              f"{r['peak_rss_mib']:13.1f}")
        if "wall_per_step_s" in r:
            print(f"{name + ' wall':10s} {r['wall_per_step_s']:9.4f} {r['wall_parcel_steps_per_s'] / 1e6:16.3f} "
                  f"{r['cloud_wall_per_step_s']:13.4f} {100 * r['cloud_wall_share']:8.1f} "
                  f"{r['wall_per_step_s'] - r['cloud_wall_per_step_s']:11.4f}")
    for name, r in results.items():
        if r.get("reorder_per_step_s"):
            print(f"{name + ' reorder':16s} {sum(r['reorder_s']) / len(r['reorder_s']):.3f} s every "
                  f"{r['reorder_interval']} steps = {r['reorder_per_step_s']:.4f} s/step "
                  f"({100 * r['reorder_per_step_s'] / r['per_step_s']:.1f}%, "
                  + ("in" if r["reorder_interval"] and (args.warmup + args.steps) // r["reorder_interval"]
                     > args.warmup // r["reorder_interval"] else "not in") + " the measured steps)")
    for name, r in results.items():
        if "repeats_per_step_s" in r:
            print(f"{name + ' repeats':16s} " + " ".join(f"{t:.4f}" for t in r["repeats_per_step_s"])
                  + " s/step (median above)")
    for name, r in results.items():
        if "repeats_wall_step_median_s" in r:
            print(f"{name + ' typical':16s} " + " ".join(f"{t:.4f}" for t in r["repeats_wall_step_median_s"])
                  + " s/step (the median step of each repeat, wall clock)")
    if "halves" in results:
        print(f"{'halves each':16s} " + " ".join(f"{t:.4f}" for t in results["halves"]["halves_per_step_s"])
              + " s/step (the slower one above)")
    for key, value in ratios.items():
        if isinstance(value, list):
            print(f"{key:34s} " + " ".join(f"{v:.3f}" for v in value))
            continue
        target = record["targets"].get(key)
        print(f"{key:34s} {value:7.3f}" + (f"   (target {'<=' if 'rss' in key else '>='} {target})" if target else ""))
    print("setup: " + ", ".join(f"{k} {v:.1f}" for k, v in setup.items()))
    print(f"record: {out}")


def main(argv: list[str] | None = None) -> int:
    cli = parser()
    args = cli.parse_args(argv)
    if args.repeat < 1:
        cli.error("--repeat must be at least 1")
    args.ny = args.ny or (40 if args.quick else 80)
    args.nz = args.nz or (40 if args.quick else 80)
    args.parcels = args.parcels or (64_000 if args.quick else 640_000)
    # 50 steps: about 4 s of the decomposed run (1.5 s at 20), so that a
    # slow spell of the machine of a second weighs less in its mean
    args.steps = args.steps or (40 if args.quick else 50)
    if args.profile and not shutil.which("perf"):
        cli.error("--profile needs perf (Debian package linux-perf: apt-get install linux-perf)")
    runs = [r for r in args.runs.split(",") if r]
    unknown = set(runs) - set(RUNS)
    if unknown:
        cli.error(f"unknown runs {sorted(unknown)}")

    stamp = _dt.datetime.now().strftime("%Y%m%d-%H%M%S")
    work = args.work or RESULTS / f"cases-{stamp}"
    work.mkdir(parents=True, exist_ok=True)
    setup: dict[str, float] = {}
    plan = _plan(args, runs, work, setup, cli.error)

    # --repeat: the runs round-robin, so that a change of the machine's
    # load hits every run alike; each run's result is the repeat with the
    # median per-step time
    repeats: dict[str, list[dict]] = {run.name: [] for run in plan}
    loadavg_start = os.getloadavg()
    for k in range(args.repeat):
        for run in plan:
            print(f"bench/riser: running {run.name} ({run.solver}, {run.ranks} rank(s), {run.parcels} parcels)"
                  + (f", repeat {k + 1}/{args.repeat}" if args.repeat > 1 else "") + "...", flush=True)
            repeats[run.name].append(run_solver(run, args.warmup, args.steps))
    results = medians(repeats)
    ratios = ratios_of(results, args.repeat)
    record = {
        "date": stamp, "host": platform.node(), "cpus": os.cpu_count(), "cpu": _cpu(),
        "loadavg_start": loadavg_start, "loadavg_end": os.getloadavg(),
        "git": _git(), "size": {"ny": args.ny, "nz": args.nz, "parcels": args.parcels, "dt": DT},
        "cloud_max_co": {"dsmcParcelFoam": args.cloud_max_co or RiserParameters().cloud_max_co,
                         "MPPICFoam": args.mppic_max_co},
        "setup": setup, "repeat": args.repeat, "runs": results, "ratios": ratios,
        "targets": TARGETS,
    }
    RESULTS.mkdir(parents=True, exist_ok=True)
    out = RESULTS / f"riser-{args.ny}x{args.nz}-{args.parcels}-{stamp}.json"
    out.write_text(json.dumps(record, indent=2))

    _print_summary(args, record, out)
    if args.profile:
        run = next((r for r in plan if r.name == args.profile), None)
        if run is None:
            cli.error(f"--profile {args.profile}: that run is not in --runs")
        print(f"\nbench/riser: profiling {run.name} under perf...", flush=True)
        print(profile_run(run, RESULTS / f"profile-{run.name}-{stamp}.txt"))
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    return 0


def _cpu() -> dict[str, str]:
    """The processor the runs had (its model changes the ratios: the machines
    of one kind are not all the same model): /proc/cpuinfo's first entry."""
    keys = {"model name": "name", "cpu family": "family", "model": "model"}
    try:
        first = Path("/proc/cpuinfo").read_text().split("\n\n")[0]
    except OSError:
        return {"name": platform.processor()}
    entries = (line.split(":", 1) for line in first.splitlines() if ":" in line)
    return {keys[k.strip()]: v.strip() for k, v in entries if k.strip() in keys}


def _git() -> dict[str, Any]:
    commit = project_commit()
    return {"commit": commit.removesuffix("-dirty"), "dirty": commit.endswith("-dirty")}
