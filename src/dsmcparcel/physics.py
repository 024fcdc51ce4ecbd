"""Closed-form physics of Tanaka et al. used by the case templates and checks."""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

#: Gravity [m/s2] (Table 1's)
STANDARD_GRAVITY = 9.81

#: Morsi & Alexander (1972): upper Re of each range and (a1, a2, a3)
_MORSI_ALEXANDER = (
    (0.1, 0.0, 24.0, 0.0),
    (1.0, 3.69, 22.73, 0.0903),
    (10.0, 1.222, 29.1667, -3.8889),
    (100.0, 0.6167, 46.5, -116.67),
    (1000.0, 0.3644, 98.33, -2778.0),
    (5000.0, 0.357, 148.62, -47500.0),
    (10000.0, 0.46, -490.546, 578700.0),
    (np.inf, 0.5191, -1662.5, 5416700.0),
)


def drag_coefficient(reynolds: float) -> float:
    """Morsi-Alexander C_D = a1 + a2/Re + a3/Re^2 (Eq. 4's C_D)."""
    for upper, a1, a2, a3 in _MORSI_ALEXANDER:
        if reynolds <= upper:
            return a1 + a2 / reynolds + a3 / reynolds**2
    raise AssertionError("unreachable")


def terminal_velocity(d: float, rho_p: float, rho_f: float, mu: float, g: float = STANDARD_GRAVITY) -> float:
    """Speed at which drag balances weight minus buoyancy."""

    def residual(v: float) -> float:
        reynolds = rho_f * v * d / mu
        drag = 0.5 * rho_f * v**2 * np.pi * d**2 / 4 * drag_coefficient(reynolds)
        return drag - (rho_p - rho_f) * np.pi * d**3 / 6 * g

    return brentq(residual, 1e-9, 1e3, xtol=1e-14, rtol=1e-13)


def uniform_suspension_slip(d: float, rho_p: float, rho_f: float, mu: float, alpha: float,
                            g: float = STANDARD_GRAVITY) -> float:
    """Slip of a uniform fluidised suspension of solid fraction ``alpha``.

    The mean pressure gradient carries the mixture (rho_m = alpha rho_p +
    (1 - alpha) rho_f), so each particle feels the buoyancy of the mixture,
    not of the gas (Eq. 3's pressure-gradient force): drag balances
    (rho_p - rho_m) V_p g.  At alpha -> 0 this is the terminal velocity.
    """
    if not 0 <= alpha < 1:
        raise ValueError(f"uniform_suspension_slip: alpha must be in [0, 1), not {alpha}")
    rho_m = alpha * rho_p + (1 - alpha) * rho_f
    return terminal_velocity(d, rho_p - rho_m + rho_f, rho_f, mu, g)


def relaxation_time(v_t: float, g: float = STANDARD_GRAVITY) -> float:
    """tau_R = v_t / g (Eq. 19)."""
    return v_t / g


def relaxation_distance(v_t: float, g: float = STANDARD_GRAVITY) -> float:
    """Eq. 18-19: l_R = v_t tau_R with tau_R = v_t/g."""
    return v_t * relaxation_time(v_t, g)
