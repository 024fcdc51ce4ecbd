"""Running the benchmark's cases and reading their per-step costs: CPU time
(ExecutionTime), wall clock of the run and of the cloud (dsmcParcelFoam's
WallClock lines), OpenFOAM's profiling, peak memory (/usr/bin/time)."""

from __future__ import annotations

import dataclasses
import re
import statistics
import subprocess
import time
from pathlib import Path

from dsmcparcel.openfoam import foam_process, run_application

__all__ = ["Run", "profile_entries", "profile_run", "run_solver"]


@dataclasses.dataclass
class Run:
    name: str
    solver: str
    case: Path
    parcels: int
    ranks: int = 1
    result: dict = dataclasses.field(default_factory=dict)
    #: "halves": case/a and case/b run at once, one per core
    pair: bool = False


def run_solver(run: Run, warmup: int, steps: int) -> dict:
    """The solver on the case, each rank under /usr/bin/time (time.<rank>: its peak memory)."""
    if run.pair:
        return run_pair(run, warmup, steps)
    log = run.case / f"log.{Path(run.solver).name}"
    done = run_application(run.case, run.solver, ranks=run.ranks, log=log, check=False,
                           time_report=run.case / "time")
    if done.returncode != 0:
        raise RuntimeError(f"{run.name}: {' '.join(done.command)} failed ({done.returncode}): see {log}\n"
                           f"{done.log[-3000:]}")
    return parse_run(run, run.case, run.ranks, run.parcels, log, done.wall_time, warmup, steps)


def run_pair(run: Run, warmup: int, steps: int) -> dict:
    """The two halves at once, case/a on core 0 and case/b on core 1; the
    result is that of the slower one (per step), with the parcels of both."""
    cases = [run.case / "a", run.case / "b"]
    logs = [c / f"log.{Path(run.solver).name}" for c in cases]
    start = time.perf_counter()
    processes = [foam_process(c, [run.solver], log, core=core, time_report=c / "time")
                 for core, (c, log) in enumerate(zip(cases, logs))]
    codes = [process.finish(check=False).returncode for process in processes]
    wall = time.perf_counter() - start
    for case, log, code in zip(cases, logs, codes):
        if code != 0:
            raise RuntimeError(f"{run.name}: {case} failed ({code}): see {log}\n{log.read_text()[-3000:]}")
    halves = [parse_run(run, c, 1, run.parcels // 2, log, wall, warmup, steps) for c, log in zip(cases, logs)]
    key = "wall_per_step_s" if "wall_per_step_s" in halves[0] else "per_step_s"
    slower = dict(max(halves, key=lambda r: r[key]))
    slower["parcels"] = run.parcels
    slower["ranks"] = 2
    slower["parcel_steps_per_s"] = run.parcels / slower["per_step_s"]
    if "wall_per_step_s" in slower:
        slower["wall_parcel_steps_per_s"] = run.parcels / slower["wall_per_step_s"]
    slower["halves_per_step_s"] = [r[key] for r in halves]
    if "wall_step_median_s" in slower:
        slower["wall_step_median_s"] = max(r["wall_step_median_s"] for r in halves)
    slower["peak_rss_mib_per_rank"] = [r["peak_rss_mib"] for r in halves]
    return slower


def parse_run(run: Run, case: Path, ranks: int, parcels: int, log: Path, wall: float,
               warmup: int, steps: int) -> dict:
    text = log.read_text()
    times = [float(x) for x in re.findall(r"^ExecutionTime = (\S+) s", text, re.M)]
    n_total = warmup + steps + 1
    if len(times) < n_total:
        raise RuntimeError(f"{run.name}: {len(times)} steps in {log}, expected {n_total}")
    per_step = (times[warmup + steps - 1] - times[warmup - 1]) / steps
    if per_step <= 0:
        raise RuntimeError(f"{run.name}: the measured steps took less than the 0.01 s resolution of "
                           f"ExecutionTime in {log}: raise --steps")
    # dsmcParcelFoam also prints wall-clock totals of the run and of the cloud
    walls = re.findall(r"^WallClock = (\S+) s  CloudWallClock = (\S+) s", text, re.M)
    wall_step = cloud_wall_step = None
    if len(walls) >= n_total:
        w = [float(a) for a, _ in walls]
        c = [float(b) for _, b in walls]
        wall_step = (w[warmup + steps - 1] - w[warmup - 1]) / steps
        cloud_wall_step = (c[warmup + steps - 1] - c[warmup - 1]) / steps
        # the typical step: a spell of another process on the machine
        # lengthens a few steps, which the mean carries and the median not
        wall_step_median = statistics.median(
            b - a for a, b in zip(w[warmup - 1:warmup + steps - 1], w[warmup:warmup + steps]))
    first = times[0]
    rss = []
    for rank in range(ranks):
        timing = (case / f"time.{rank}").read_text()
        rss.append(int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", timing).group(1)) / 1024)
    profile = profile_entries(case)
    cloud = profile.get("cloud::solve")
    loop = next((v for k, v in profile.items() if k.startswith("time.run()")), None)
    result = {
        "solver": run.solver, "ranks": ranks, "parcels": parcels,
        "steps_measured": steps, "warmup_steps": warmup,
        "per_step_s": per_step,
        "parcel_steps_per_s": parcels / per_step,
        "first_step_and_startup_s": first,
        "startup_s": max(first - per_step, 0.0),
        "process_wall_s": wall,
        "peak_rss_mib": max(rss), "peak_rss_mib_per_rank": rss,
    }
    if cloud and loop:
        # share of the time loop (all steps) spent in cloud::solve (motion,
        # collisions, coupling sources), applied to the measured steps
        share = cloud["totalTime"] / loop["totalTime"]
        result["cloud_share"] = share
        result["cloud_per_step_s"] = share * per_step
        result["gas_and_rest_per_step_s"] = (1 - share) * per_step
    match = re.search(r"dsmcParcelFoam: wall time (\S+) s, of which cloud (\S+) s", text)
    if match:
        result["solver_reported_wall_s"] = float(match.group(1))
        result["solver_reported_cloud_s"] = float(match.group(2))
    # the parcel reordering (every reorderInterval steps, default 100): its
    # cost per step, spread over the interval, whether or not one fell in
    # the measured steps
    reorders = [float(t) for t in re.findall(r"parcels put in cell order \(\d+ moved, (\S+) s\)", text)]
    if reorders:
        interval = _reorder_interval(case)
        result["reorder_s"] = reorders
        result["reorder_interval"] = interval
        result["reorder_per_step_s"] = sum(reorders) / len(reorders) / interval if interval else 0.0
    gas = _final_mean_gas_velocity(case)
    if gas is not None:
        result["final_mean_gas_velocity_z"] = gas
    if wall_step:
        result["wall_per_step_s"] = wall_step
        result["wall_parcel_steps_per_s"] = parcels / wall_step
        result["cloud_wall_per_step_s"] = cloud_wall_step
        result["cloud_wall_share"] = cloud_wall_step / wall_step
        result["wall_step_median_s"] = wall_step_median
    return result


def profile_run(run: Run, out: Path) -> str:
    """Run the case once more under perf (sampling, 999 Hz) and return the
    flat profile (functions above 1 % of the samples, templates shortened)."""
    data = run.case / "perf.data"
    run_application(run.case, run.solver, log=run.case / "log.perf",
                    wrapper=["perf", "record", "-F", "999", "-o", str(data), "--"])
    report = subprocess.run(["perf", "report", "-i", str(data), "--no-children", "--percent-limit", "1",
                             "--stdio", "-F", "overhead,dso,sym"],
                            capture_output=True, text=True, check=True).stdout
    lines = [line for line in report.splitlines() if re.match(r"^\s+\d+\.\d+%", line)]
    # the instantiation names, innermost first
    short = [
        ("Foam::SpinningParcel<Foam::KinematicParcel<Foam::particle> >", "SpinningParcel"),
        ("Foam::KinematicCloud<Foam::Cloud<SpinningParcel > >", "KinematicCloud"),
        ("Foam::SpinningCloud<KinematicCloud >", "SpinningCloud"),
    ]
    text = "\n".join(lines)
    for full, name in short:
        text = text.replace(full, name)
    out.write_text(f"perf profile of {run.name} ({run.solver}, {run.case.name})\n{text}\n")
    return text


def _reorder_interval(case: Path) -> int:
    """The cloud's reorderInterval (its default when not set)."""
    text = (case / "constant" / "cloudProperties").read_text()
    match = re.search(r"^\s*reorderInterval\s+(\d+)\s*;", text, re.M)
    return int(match.group(1)) if match else 100


def _final_mean_gas_velocity(case: Path) -> float | None:
    """Vertical mean of the gas velocity at the last time (sanity check of
    the matching mean flow; serial cases only)."""
    import numpy as np
    from foamlib import FoamFieldFile

    times = [p for p in case.iterdir() if p.is_dir() and re.fullmatch(r"[\d.eE+-]+", p.name) and p.name != "0"]
    for name in ("U", "U.air"):
        if times and (max(times, key=lambda p: float(p.name)) / name).exists():
            field = FoamFieldFile(max(times, key=lambda p: float(p.name)) / name).internal_field
            return float(np.asarray(field).reshape(-1, 3)[:, 2].mean())
    return None


def profile_entries(case: Path) -> dict[str, dict]:
    """Totals of OpenFOAM's profiling output at the last time, by description."""
    candidates = sorted(case.glob("*/uniform/profiling")) + sorted(case.glob("processor0/*/uniform/profiling"))
    candidates = [c for c in candidates if c.parts[-3] != "0"]
    if not candidates:
        return {}
    text = max(candidates, key=lambda p: float(p.parts[-3])).read_text()
    entries = {}
    for block in re.findall(r"\{([^{}]*)\}", text):
        description = re.search(r'description\s+"([^"]*)"', block)
        if description:
            values = dict(re.findall(r"(\w+)\s+([-+\d.eE]+);", block))
            entries[description.group(1)] = {"calls": int(values["calls"]),
                                             "totalTime": float(values["totalTime"])}
    return entries
