"""The benchmark's figures from its runs: each run's median repeat, and the
ratios against MPPICFoam, of 2 ranks against 1 (whole step, cloud, gas and
the rest) and against the machine's ceiling (two independent halves), per
round where the runs were repeated, and the 2-rank ratios also by the
runs' typical (median) step."""

from __future__ import annotations

import statistics
from typing import Any

__all__ = ["TARGETS", "medians", "ratios_of"]

#: What the ratios should reach (every force of Tanaka et al., the torque and DSMC at 6x
#: MPPICFoam, the same physics at 7x, 2 ranks at 1.85x serial, memory at most MPPICFoam's)
TARGETS = {"same_physics_vs_mppic": 7.0, "all_physics_vs_mppic": 6.0, "two_ranks_vs_serial": 1.85,
           "peak_rss_same_over_mppic": 1.0}


def medians(repeats: dict[str, list[dict[str, Any]]]) -> dict[str, dict[str, Any]]:
    """Each run's repeat with the median per-step time, with every repeat's time beside it."""
    results = {}
    for name, rs in repeats.items():
        key = "wall_per_step_s" if "wall_per_step_s" in rs[0] else "per_step_s"
        ordered = sorted(rs, key=lambda r: r[key])
        results[name] = dict(ordered[len(ordered) // 2])
        if len(rs) > 1:
            results[name]["repeats_per_step_s"] = [r[key] for r in rs]
        if "wall_step_median_s" in rs[0]:
            results[name]["repeats_wall_step_median_s"] = [r["wall_step_median_s"] for r in rs]
    return results


def ratios_of(results: dict[str, dict[str, Any]], repeat: int) -> dict[str, Any]:
    """The ratios of the runs that are there (see the module docstring)."""
    def pss(name):
        return results[name]["parcel_steps_per_s"] if name in results else None

    ratios = {}
    if pss("same") and pss("mppic"):
        ratios["same_physics_vs_mppic"] = pss("same") / pss("mppic")
    if pss("all") and pss("mppic"):
        ratios["all_physics_vs_mppic"] = pss("all") / pss("mppic")
    # the same with the reordering's cost per step added
    for name, key in (("same", "same_physics_vs_mppic"), ("all", "all_physics_vs_mppic")):
        if key in ratios and results[name].get("reorder_per_step_s"):
            r = results[name]
            ratios[key + "_with_reorder"] = (results["mppic"]["per_step_s"]
                                             / (r["per_step_s"] + r["reorder_per_step_s"]))
    if "parallel" in results and "same" in results:
        # wall clock: the CPU time of a rank includes MPI's busy waiting
        a, b = results["parallel"], results["same"]
        ratios["two_ranks_vs_serial"] = (a.get("wall_parcel_steps_per_s", a["parcel_steps_per_s"])
                                         / b.get("wall_parcel_steps_per_s", b["parcel_steps_per_s"]))
        ratios["two_ranks_vs_serial_cpu"] = pss("parallel") / pss("same")
    # the 2-rank ratio split into the cloud (cloud.evolve) and the gas and
    # the rest of the step, both by wall clock: which part loses; and by the
    # typical (median) step of each run, the median over the repeats: what
    # the code gives when nothing else on the machine interrupts either run
    for key, name in (("two_ranks", "parallel"), ("two_halves", "halves")):
        if name in results and "same" in results and "cloud_wall_per_step_s" in results[name] \
                and "cloud_wall_per_step_s" in results["same"]:
            a, b = results[name], results["same"]
            ratios[key + "_cloud_vs_serial"] = b["cloud_wall_per_step_s"] / a["cloud_wall_per_step_s"]
            ratios[key + "_gas_vs_serial"] = ((b["wall_per_step_s"] - b["cloud_wall_per_step_s"])
                                              / (a["wall_per_step_s"] - a["cloud_wall_per_step_s"]))
            ratios[key + "_vs_serial_typical_step"] = (statistics.median(b["repeats_wall_step_median_s"])
                                                       / statistics.median(a["repeats_wall_step_median_s"]))
    if "mppic_parallel" in results and "mppic" in results:
        # MPPICFoam prints no wall clock per step: both from ExecutionTime
        # (the master's CPU time, busy waiting included)
        ratios["mppic_two_ranks_vs_serial"] = pss("mppic_parallel") / pss("mppic")
    if "halves" in results and "same" in results:
        a, b = results["halves"], results["same"]
        ratios["two_halves_vs_serial"] = (a.get("wall_parcel_steps_per_s", a["parcel_steps_per_s"])
                                          / b.get("wall_parcel_steps_per_s", b["parcel_steps_per_s"]))
        if "two_ranks_vs_serial" in ratios:
            # the decomposed run against what the machine gives two
            # independent halves: the cost of the communication itself
            ratios["two_ranks_vs_two_halves"] = ratios["two_ranks_vs_serial"] / ratios["two_halves_vs_serial"]
    # per repeat (the runs of one round follow each other within a minute,
    # so a slow spell of the machine hits the runs of one round alike)
    if repeat > 1:
        def per_round(num, den):
            return [x / y for x, y in zip(results[den]["repeats_per_step_s"], results[num]["repeats_per_step_s"])]
        for key, num, den in (("same_physics_vs_mppic", "same", "mppic"),
                              ("all_physics_vs_mppic", "all", "mppic"),
                              ("two_ranks_vs_serial", "parallel", "same"),
                              ("two_halves_vs_serial", "halves", "same"),
                              ("mppic_two_ranks_vs_serial", "mppic_parallel", "mppic")):
            if key in ratios:
                ratios[key + "_per_round"] = per_round(num, den)
    if "same" in results and "mppic" in results:
        ratios["peak_rss_same_over_mppic"] = results["same"]["peak_rss_mib"] / results["mppic"]["peak_rss_mib"]
    if "all" in results and "mppic" in results:
        ratios["peak_rss_all_over_mppic"] = results["all"]["peak_rss_mib"] / results["mppic"]["peak_rss_mib"]

    return ratios
