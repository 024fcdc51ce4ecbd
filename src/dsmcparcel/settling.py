"""Parcels settling in a frozen gas whose vertical velocity varies across the
width, u_z(y) = U0 sin(2 pi y / W), each cell holding its centre's value: the
scene of the gas-interpolation check (tests/test_gas_interpolation.py) and
its cell sweep (studies/interpolation_convergence.py).  Parcels of 61.3 um
at fixed y settle, after fifteen relaxation times, to u_z(y_p) - v_t (drag,
weight and the hydrostatic pressure gradient; no lift, so they stay at
their y); the error is what the interpolation scheme makes of the profile.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .cloudcase import (FORCES_FALL, CloudSettings, buoyant_gravity, cloud_wall_time, mid_plane, parcel_field,
                        run_cloud, written_times)
from .cloudcase import terminal_velocity_in_air as terminal_velocity
from .mesh import PeriodicBox

__all__ = ["D", "HEIGHT", "N_PARCELS", "STEPS", "U0", "WIDTH", "gas_velocity", "settled_velocity_error"]

D = 61.3e-6
WIDTH, HEIGHT = 0.02, 0.2
U0 = 0.5
N_PARCELS = 400
#: time steps over the fifteen relaxation times
STEPS = 60


def gas_velocity(y: np.ndarray) -> np.ndarray:
    return U0 * np.sin(2 * np.pi * y / WIDTH)


def settled_velocity_error(case: Path, ny: int, interpolation: str, n_parcels: int = N_PARCELS) -> dict:
    """RMS and largest |v_p - (u_z(y_p) - v_t)| / U0 over the parcels after
    fifteen relaxation times, and the run's wall times."""
    box = PeriodicBox(width=WIDTH, height=HEIGHT, ny=ny, nz=2, thickness=WIDTH / ny)
    tau = terminal_velocity(D) / buoyant_gravity()
    # parcels away from the cell centres and faces (the offsets of a
    # golden-ratio sequence), so that every resolution samples the profile alike
    y = np.mod(0.5 + np.arange(n_parcels) * 0.6180339887498949, 1.0) * WIDTH
    cells_y = (np.arange(ny) + 0.5) * WIDTH / ny
    u_cells = np.zeros((2 * ny, 3))
    u_cells[:, 2] = np.tile(gas_velocity(cells_y), 2)
    settings = CloudSettings(forces=FORCES_FALL, interpolation=interpolation, max_co=1.0)
    end_time = 15 * tau
    result = run_cloud(case, box, settings, mid_plane(n_parcels, box, y, 0.5 * HEIGHT), np.zeros((n_parcels, 3)),
                       D, end_time=end_time, delta_t=end_time / STEPS, gas_velocity=u_cells)
    U = parcel_field(case, written_times(case)[-1], "U")
    error = (U[:, 2] - (gas_velocity(y) - terminal_velocity(D))) / U0
    return {
        "ny": ny, "interpolation": interpolation, "cell_size": WIDTH / ny, "parcels": n_parcels,
        "steps": STEPS,
        "rms_error": float(np.sqrt(np.mean(error**2))), "max_error": float(np.abs(error).max()),
        "lateral_drift": float(np.abs(U[:, 1]).max()),
        "cloud_wall_s": cloud_wall_time(result.log), "run_wall_s": result.wall_time,
    }
