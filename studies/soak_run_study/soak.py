"""The soak run: a small riser for 10^5 steps or more, watched from outside.

Every second the solver's resident memory (VmRSS, summed over its ranks) and
its open file descriptors are read from /proc.  At the end the run must show:

* the parcel count exact at every step (riser.dat);
* resident memory flat, in all and on each rank: the mean of the last tenth
  of the samples within 5 % of the mean of the first tenth after start-up (the first 5 % of the wall
  time, when the mesh, the cloud and the first write allocate);
* no growth of open files: the same count after start-up as at the end.

``studies/soak_run.py`` runs it and writes ``studies/results/soak/`` (JSON,
Markdown and one PNG of memory and open files against the step; ``soak-np<N>.*``
for N ranks).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from foamlib import FoamFile

from dsmcparcel.openfoam import foam_process, run_application
from dsmcparcel.report import json_safe
from dsmcparcel.riser import TANAKA_FORCES, RiserParameters, write_riser_case
from dsmcparcel.runs import project_commit
from dsmcparcel.series import read_riser_series

STUDY = "soak"
STUDIES = Path(__file__).resolve().parents[1]
RUNS = STUDIES.parent / "run" / STUDY
RESULTS = STUDIES / "results" / STUDY

#: Tolerances of the verdicts
MEMORY_TOLERANCE = 0.05
STARTUP_FRACTION = 0.05


@dataclass(frozen=True)
class Sample:
    wall: float  # s since start
    rss: float  # MiB, over all ranks
    files: int  # open descriptors, over all ranks
    rss_ranks: tuple[float, ...] = ()  # MiB, each rank's, in the order of the ranks' process ids


def _solver_pids(case: Path) -> list[int]:
    """The dsmcParcelFoam processes (one per rank) working on ``case``."""
    pids = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            command = (entry / "cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if command and command[0].endswith(b"dsmcParcelFoam") and str(case).encode() in command:
            pids.append(int(entry.name))
    return pids


def _sample(pids: list[int], wall: float) -> Sample | None:
    per_rank = []
    files = 0
    try:
        for pid in sorted(pids):
            for line in Path(f"/proc/{pid}/status").read_text().splitlines():
                if line.startswith("VmRSS:"):
                    per_rank.append(float(line.split()[1]) / 1024.0)
            files += len(os.listdir(f"/proc/{pid}/fd"))
    except (OSError, ValueError):
        return None  # a rank ended between the listing and the read
    return Sample(wall, sum(per_rank), files, tuple(per_rank))


def soak_case(case: Path, steps: int, delta_t: float, write_every: int) -> RiserParameters:
    """Every force of Tanaka et al., the torque and modified Nanbu collisions on 10x10 cells, 1000 parcels;
    a fixed step, a write every ``write_every`` steps (the last two kept)."""
    params = RiserParameters(
        ny=10, nz=10, parcels=1000, width=0.025, height=0.03125, solid_fraction=0.004,
        fluctuation_velocity=0.05, end_time=steps * delta_t, write_interval=write_every * delta_t,
        forces=TANAKA_FORCES, torque_model="viscousTorque", collision_model="modifiedNanbu",
    )
    write_riser_case(case, params)
    with FoamFile(case / "system" / "controlDict") as control:
        control["adjustTimeStep"] = False
        control["deltaT"] = delta_t
        control["writeControl"] = "timeStep"
        control["writeInterval"] = write_every
        control["purgeWrite"] = 2
    return params


def watch(case: Path, ranks: int, interval: float = 1.0) -> tuple[list[Sample], float, int]:
    log = case / "log.dsmcParcelFoam"
    start = time.monotonic()
    process = foam_process(case, ["dsmcParcelFoam"], log, ranks)
    samples: list[Sample] = []
    pids: list[int] = []
    while process.poll() is None:
        # every rank found, so that each sample holds the same ranks
        pids = pids if len(pids) == ranks else _solver_pids(case)
        if len(pids) != ranks:
            time.sleep(interval)
            continue
        sample = _sample(pids, time.monotonic() - start) if pids else None
        if sample is not None:
            samples.append(sample)
        time.sleep(interval)
    return samples, time.monotonic() - start, process.returncode


def verdicts(samples: list[Sample], parcels: np.ndarray, expected_parcels: int, steps: int,
             wall: float) -> dict[str, object]:
    after = [s for s in samples if s.wall >= STARTUP_FRACTION * wall]
    tenth = max(1, len(after) // 10)
    first = float(np.mean([s.rss for s in after[:tenth]])) if after else float("nan")
    last = float(np.mean([s.rss for s in after[-tenth:]])) if after else float("nan")
    files = [s.files for s in after]
    ranks = min((len(s.rss_ranks) for s in after), default=0)
    per_rank = []
    for r in range(ranks):
        rank_first = float(np.mean([s.rss_ranks[r] for s in after[:tenth]]))
        rank_last = float(np.mean([s.rss_ranks[r] for s in after[-tenth:]]))
        per_rank.append({"rss_first_tenth_mib": rank_first, "rss_last_tenth_mib": rank_last,
                         "rss_change": rank_last / rank_first - 1,
                         "rss_flat": bool(abs(rank_last / rank_first - 1) <= MEMORY_TOLERANCE)})
    total_flat = bool(abs(last / first - 1) <= MEMORY_TOLERANCE) if first > 0 else False
    return {
        "steps": int(len(parcels)),
        "steps_expected": steps,
        "parcel_count_exact": bool(len(parcels) > 0 and np.all(parcels == expected_parcels)),
        "rss_first_tenth_mib": first,
        "rss_last_tenth_mib": last,
        "rss_change": last / first - 1 if first > 0 else float("nan"),
        "rss_flat": total_flat and all(r["rss_flat"] for r in per_rank),
        "rss_per_rank": per_rank,
        "open_files_after_startup": files[0] if files else None,
        "open_files_max": max(files) if files else None,
        "open_files_at_end": files[-1] if files else None,
        "open_files_flat": bool(files) and max(files) == files[0] == files[-1],
        "samples": len(samples),
    }


def plot(samples: list[Sample], wall: float, steps: int, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = np.array([s.wall for s in samples])
    step = t / wall * steps  # the fixed step makes wall time nearly proportional to the step
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6, 4.5), sharex=True)
    top.plot(step, [s.rss for s in samples])
    top.set_ylabel("resident memory [MiB]")
    bottom.plot(step, [s.files for s in samples])
    bottom.set_ylabel("open files")
    bottom.set_xlabel("step (from the wall time)")
    top.set_title(f"Soak run: {steps} steps, {wall / 60:.1f} min")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def markdown(record: dict[str, object], picture: str, findings: bool = False) -> str:
    v = record["verdicts"]
    assert isinstance(v, dict)
    rows = [
        ("steps", f"{v['steps']} (asked {v['steps_expected']})"),
        ("parcel count exact at every step", str(v["parcel_count_exact"])),
        ("resident memory, first tenth after start-up", f"{v['rss_first_tenth_mib']:.1f} MiB"),
        ("resident memory, last tenth", f"{v['rss_last_tenth_mib']:.1f} MiB"),
        ("change", f"{100 * v['rss_change']:+.2f} % (limit ±{100 * MEMORY_TOLERANCE:.0f} %)"),
        *[(f"rank {r}: resident memory, first / last tenth",
           f"{x['rss_first_tenth_mib']:.1f} / {x['rss_last_tenth_mib']:.1f} MiB ({100 * x['rss_change']:+.2f} %)")
          for r, x in enumerate(v.get("rss_per_rank", []))],
        ("open files after start-up / max / at end",
         f"{v['open_files_after_startup']} / {v['open_files_max']} / {v['open_files_at_end']}"),
        ("wall time", f"{record['wall_time']:.0f} s on {record['ranks']} rank(s)"),
    ]
    lines = ["# Soak run", "",
             *(["What these results show, in words: [findings.md](findings.md).", ""] if findings else []),
             f"`studies/soak_run.py`, commit `{record['commit']}`, host `{record['host']}`: "
             f"{record['case']}.", "", "| check | value |", "|---|---|"]
    lines += [f"| {a} | {b} |" for a, b in rows]
    lines += ["", f"![memory and open files]({picture})", ""]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="studies/soak_run.py", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--steps", type=int, default=100_000, help="steps (default 100000)")
    p.add_argument("--delta-t", type=float, default=1e-4, help="fixed step [s] (default 1e-4)")
    p.add_argument("--write-every", type=int, default=10_000, help="steps between writes (default 10000)")
    p.add_argument("--np", dest="ranks", type=int, default=1, help="ranks (default 1)")
    p.add_argument("--runs", type=Path, default=RUNS, help=f"case folder (default {RUNS})")
    p.add_argument("--results", type=Path, default=RESULTS, help=f"results folder (default {RESULTS})")
    args = p.parse_args(argv)
    if args.steps < 1 or args.delta_t <= 0 or args.write_every < 1 or args.ranks < 1:
        p.error("--steps, --delta-t, --write-every and --np must be positive")
    case = args.runs / ("case" if args.ranks == 1 else f"case-np{args.ranks}")
    if case.exists():
        shutil.rmtree(case)  # the soak is one uninterrupted process: a restart would reset its memory
    params = soak_case(case, args.steps, args.delta_t, args.write_every)
    if args.ranks > 1:
        with FoamFile(case / "system" / "decomposeParDict") as decompose:
            decompose["numberOfSubdomains"] = args.ranks
            decompose["coeffs"] = {"n": [1, args.ranks, 1]}
        if run_application(case, "decomposePar", check=False).returncode != 0:
            print(f"{case}: decomposePar failed; see {case / 'log.decomposePar'}", file=sys.stderr)
            return 1
    print(f"soak: {args.steps} steps of {params.parcels} parcels on {params.ny}x{params.nz} cells, "
          f"{args.ranks} rank(s), in {case}", flush=True)
    samples, wall, code = watch(case, args.ranks)
    if code != 0:
        print(f"{case}: dsmcParcelFoam failed (exit {code}); see {case / 'log.dsmcParcelFoam'}", file=sys.stderr)
        return 1
    riser = read_riser_series(case)
    record = {
        "case": f"{params.parcels} parcels, {params.ny}x{params.nz} cells, every force of Tanaka et al., the torque and "
                f"modified Nanbu DSMC, fixed step {args.delta_t:g} s, a write every {args.write_every} steps",
        "commit": project_commit(), "host": os.uname().nodename, "ranks": args.ranks, "wall_time": wall,
        "verdicts": verdicts(samples, riser["parcels"], params.parcels, args.steps, wall),
        "samples": [[s.wall, s.rss, s.files, *s.rss_ranks] for s in samples[:: max(1, len(samples) // 400)]],
    }
    args.results.mkdir(parents=True, exist_ok=True)
    stem = "soak" if args.ranks == 1 else f"soak-np{args.ranks}"
    (args.results / f"{stem}.json").write_text(json.dumps(json_safe(record), indent=1) + "\n")
    (args.results / f"{stem}.md").write_text(markdown(record, f"{stem}.png", (args.results / "findings.md").is_file()))
    plot(samples, wall, args.steps, args.results / f"{stem}.png")
    v = record["verdicts"]
    print(f"soak: {v['steps']} steps in {wall:.0f} s; parcels exact {v['parcel_count_exact']}, memory "
          f"{v['rss_first_tenth_mib']:.1f} -> {v['rss_last_tenth_mib']:.1f} MiB ({100 * v['rss_change']:+.2f} %), "
          f"open files {v['open_files_after_startup']} -> {v['open_files_at_end']}; results in {args.results}")
    ok = v["parcel_count_exact"] and v["rss_flat"] and v["open_files_flat"] and v["steps"] >= args.steps
    return 0 if ok else 1
