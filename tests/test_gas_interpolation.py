"""Gas values at the parcels against the cell count (the "cells" axis of the
resolution studies; studies/interpolation_convergence.py sweeps it).

A frozen vertical gas velocity that varies across the width,
u_z(y) = U0 sin(2 pi y / W), each cell holding its centre's value; parcels
of 61.3 um at fixed y settle, after fifteen relaxation times, to u_z(y_p) - v_t
(drag, weight and the hydrostatic pressure gradient; no lift, so they stay
at their y).  What a parcel sees of the gas is the interpolation scheme's
value at its position: the cell value ("cell", first order in the cell
size) or the cell-point interpolation ("cellPoint", second order).
"""

from __future__ import annotations


import numpy as np
import pytest

from conftest import report
from dsmcparcel.settling import settled_velocity_error

@pytest.mark.parametrize("interpolation, order", [("cell", 1), ("cellPoint", 2)])
def test_gas_velocity_at_the_parcels_converges_with_cells(tmp_path, interpolation, order):
    coarse = settled_velocity_error(tmp_path / "coarse", 16, interpolation)
    fine = settled_velocity_error(tmp_path / "fine", 32, interpolation)
    observed = np.log2(coarse["rms_error"] / fine["rms_error"])
    report(f"gas velocity at the parcels, {interpolation}, 32 cells", fine["rms_error"],
           fine["run_wall_s"], observed_order=observed, coarse_error=coarse["rms_error"])
    assert abs(observed - order) < 0.25
    # the size of the error: half a cell's change of the profile for "cell"
    # (RMS over uniformly spread parcels: pi/sqrt(6)/ny), a small fraction of it for cellPoint
    cell_rms = np.pi / np.sqrt(6) / 32
    if order == 1:
        assert fine["rms_error"] == pytest.approx(cell_rms, rel=0.05)
    else:
        assert fine["rms_error"] < 0.2 * cell_rms
    assert fine["lateral_drift"] == 0
