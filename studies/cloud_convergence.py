"""Convergence of the cloud's time integration.

A particle accelerating from rest toward its terminal velocity in still air
(Tanaka et al.'s Table 1 gas and particle density; Morsi-Alexander drag, weight,
hydrostatic pressure gradient), run through dsmcCloudFoam with the
"analytical" and the (implicit) "Euler" velocity integration, against the
exact solution (solve_ivp, rtol 1e-12).  For each time step: the relative
error of the velocity and of the distance fallen at the end time, the
observed order between successive rows, and the wall time (the cloud loop
that dsmcCloudFoam times, and the whole run).

Cells are far larger than the distance fallen and maxCo = 1, so one time
step is exactly one integration step (the cloud otherwise sub-steps at
maxCo of the step).  N_PARCELS identical parcels make the wall time
measurable; they all follow the same path.

    .venv/bin/python studies/cloud_convergence.py        # writes studies/results/

Writes studies/results/cloud_convergence.csv and cloud_convergence.md.
"""

from __future__ import annotations

import csv
import sys
import tempfile
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "src"))

from dsmcparcel.cloudcase import (  # noqa: E402  (the single-particle references and the cloud run)
    FORCES_FALL,
    CloudSettings,
    buoyant_gravity,
    cloud_wall_time,
    drag_rate,
    mid_plane,
    parcel_field,
    parcel_positions,
    run_cloud,
    written_times,
)
from dsmcparcel.cloudcase import terminal_velocity_in_air as terminal_velocity  # noqa: E402
from dsmcparcel.mesh import PeriodicBox  # noqa: E402

RESULTS = HERE / "results"
BOX = PeriodicBox(width=200.0, height=200.0, ny=2, nz=2, thickness=100.0)
N_PARCELS = 2000
CASES = {
    # diameter [m]: end time [s] (about 2 relaxation times v_t/g')
    200e-6: 0.2,
    61.3e-6: 0.04,
}
STEPS = (2, 4, 8, 16, 32, 64, 128, 256, 512, 1024)
SCHEMES = ("analytical", "Euler")


def exact(d: float, end_time: float) -> tuple[float, float]:
    """Speed and distance fallen at end_time."""
    sol = solve_ivp(lambda _, y: [buoyant_gravity() - drag_rate(d, y[0]) * y[0], y[0]], (0, end_time),
                    [0.0, 0.0], rtol=1e-12, atol=1e-15)
    return sol.y[0, -1], sol.y[1, -1]


def run(case: Path, d: float, end_time: float, n_steps: int, scheme: str) -> dict:
    settings = CloudSettings(forces=FORCES_FALL, integration=scheme, max_co=1.0)
    y = np.linspace(40.0, 60.0, N_PARCELS)
    start = mid_plane(N_PARCELS, BOX, y, 150.0)
    result = run_cloud(case, BOX, settings, start, np.zeros((N_PARCELS, 3)), d, end_time=end_time,
                       delta_t=end_time / n_steps)
    time_name = written_times(case)[-1]
    U = parcel_field(case, time_name, "U")
    X = parcel_positions(case, time_name)
    assert np.ptp(U[:, 2]) == 0, "identical parcels must follow the same path"
    v_exact, z_exact = exact(d, end_time)
    v, fallen = -U[0, 2], 150.0 - X[0, 2]
    return {
        "d_um": d * 1e6,
        "scheme": scheme,
        "n_steps": n_steps,
        "dt": end_time / n_steps,
        "dt_over_tau": end_time / n_steps / (terminal_velocity(d) / buoyant_gravity()),
        "velocity_error": abs(v - v_exact) / v_exact,
        "position_error": abs(fallen - z_exact) / z_exact,
        "cloud_wall_s": cloud_wall_time(result.log),
        "run_wall_s": result.wall_time,
    }


def main() -> None:
    RESULTS.mkdir(parents=True, exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for d, end_time in CASES.items():
            for scheme in SCHEMES:
                previous = None
                for n in STEPS:
                    row = run(Path(tmp) / f"{scheme}_{d}_{n}", d, end_time, n, scheme)
                    for key in ("velocity", "position"):
                        row[f"{key}_order"] = (
                            np.log2(previous[f"{key}_error"] / row[f"{key}_error"]) if previous else float("nan")
                        )
                    rows.append(row)
                    previous = row
                    print(f"d={row['d_um']:.1f}um {scheme:10s} N={n:5d} dt/tau={row['dt_over_tau']:.4f} "
                          f"err_v={row['velocity_error']:.3e} (order {row['velocity_order']:.2f}) "
                          f"err_z={row['position_error']:.3e} (order {row['position_order']:.2f}) "
                          f"cloud {row['cloud_wall_s']:.3f}s run {row['run_wall_s']:.2f}s", flush=True)

    columns = list(rows[0])
    with (RESULTS / "cloud_convergence.csv").open("w", newline="") as out:
        writer = csv.DictWriter(out, fieldnames=columns)
        writer.writeheader()
        writer.writerows(rows)

    lines = [
        "# Cloud integration: error vs time step and wall time",
        "",
        "Written by `studies/cloud_convergence.py`. A particle accelerating from rest in still air",
        "(rho_f 1.205, mu 1.81e-5, rho_p 1780; Morsi-Alexander drag, weight, hydrostatic pressure",
        "gradient), velocity and distance fallen at the end time against solve_ivp (rtol 1e-12).",
        f"One time step is one integration step (maxCo 1, cells larger than the fall); {N_PARCELS} identical",
        "parcels per run; wall times on this machine (cloud loop as dsmcCloudFoam times it, and the whole run).",
        "Both schemes are first order: the drag coefficient (Re) is frozen over a step; the analytical",
        "scheme is exact for a frozen coefficient (so exact in the Stokes range), implicit Euler is not.",
        "The position is advanced with the velocity of the start of each step (first order).",
        "",
    ]
    for d, end_time in CASES.items():
        lines += [
            f"## d = {d * 1e6:.1f} um, end time {end_time} s "
            f"(tau = v_t/g' = {terminal_velocity(d) / buoyant_gravity():.4g} s)",
            "",
            "| scheme | steps | dt [s] | dt/tau | velocity error | order | position error | order "
            "| cloud wall [s] | run wall [s] |",
            "|---|---|---|---|---|---|---|---|---|---|",
        ]
        for row in rows:
            if row["d_um"] != d * 1e6:
                continue
            lines.append(
                f"| {row['scheme']} | {row['n_steps']} | {row['dt']:.3g} | {row['dt_over_tau']:.3g} "
                f"| {row['velocity_error']:.3e} | {row['velocity_order']:.2f} "
                f"| {row['position_error']:.3e} | {row['position_order']:.2f} "
                f"| {row['cloud_wall_s']:.3f} | {row['run_wall_s']:.2f} |"
            )
        lines.append("")
    (RESULTS / "cloud_convergence.md").write_text("\n".join(lines))
    print(f"wrote {RESULTS / 'cloud_convergence.md'}")


if __name__ == "__main__":
    main()
