"""The riser's global momentum balance, step by step.

The gas momentum of the periodic box is pinned by the constant superficial
velocity (rho_f U_s V), so per step the particles' momentum changes by the
driving force minus the weight of the mixture:

    M dv/dt = -dp/dz V - W,   W = (rho_f (1 - alpha) + rho_p alpha) g V

with M the particles' mass and v their mean vertical velocity.  The residual
|M dv/dt - (-dp/dz V - W)| / W is zero to round-off for momentum-conserving
collisions (noTimeCounter); modifiedNanbu replaces only one partner's
velocity, so its residual is the DSMC momentum noise.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from .physics import STANDARD_GRAVITY

__all__ = ["STANDARD_GRAVITY", "mixture_weight", "momentum_residual", "series_residual"]



def mixture_weight(params: Any, g: float = STANDARD_GRAVITY) -> float:
    """Weight per unit volume of the riser's gas-solid mixture [Pa/m] (RiserParameters)."""
    alpha = params.solid_fraction
    return (params.gas_density * (1 - alpha) + params.particle_density * alpha) * g


def momentum_residual(params: Any, particle_u: np.ndarray, dpdz: np.ndarray, delta_t: np.ndarray,
                      g: float = STANDARD_GRAVITY) -> tuple[np.ndarray, float]:
    """Per step from the second on: (|M dv/dt - forces| / W, max |M dv/dt| / W)."""
    volume = params.box.volume
    weight = mixture_weight(params, g) * volume
    particle_mass = params.particle_density * params.solid_fraction * volume
    rate = particle_mass * np.diff(particle_u) / delta_t[1:]
    forces = -dpdz[1:] * volume - weight
    return np.abs(rate - forces) / weight, float(np.abs(rate).max() / weight) if len(rate) else 0.0


def series_residual(params: Any, series: Mapping[str, np.ndarray]) -> tuple[np.ndarray, float]:
    """momentum_residual of a riser.dat series (dsmcparcel.series.read_riser_series)."""
    return momentum_residual(params, series["particleMeanU"], series["dpdz"], series["deltaT"])
