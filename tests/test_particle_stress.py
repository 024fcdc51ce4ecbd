"""The particleStress force (packing stress for dense scenes, not part of
Tanaka et al.): a dense blob of parcels at rest in still gas, nothing but the
stress selected, through dsmcCloudFoam."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import report, run_foam
from dsmc_common import decompose
from dsmcparcel.cloudcase import CloudSettings, write_cloud_case
from dsmcparcel.lagrangian import convert_to_coordinates, write_cloud
from dsmcparcel.mesh import PeriodicBox
from dsmcparcel.cloudcase import RHO_PARTICLE as RHO_P, mid_plane, parcel_field, run_cloud, written_times

BOX = PeriodicBox(width=8e-3, height=8e-3, ny=8, nz=8, thickness=1e-3)
D = 2e-4
#: exponential stress: e-fold per 0.02 of solid fraction, bounded slope g0 expMax
STRESS = {"type": "exponential", "alphaPacked": 0.64, "preExp": 50, "expMax": 20, "g0": 400}
DT = 1e-4


def blob(n: int = 1000, seed: int = 3) -> np.ndarray:
    """A Gaussian blob (sigma one cell) at the box centre: about 0.65 solid in its middle cells."""
    rng = np.random.default_rng(seed)
    yz = np.mod(rng.normal(4e-3, 1e-3, (n, 2)), 8e-3)
    return mid_plane(n, BOX, yz[:, 0], yz[:, 1])


def stress_settings(**coeffs) -> CloudSettings:
    return CloudSettings(forces={"particleStress": {"particleStressModel": dict(STRESS), **coeffs}}, max_co=1.0)


def test_stress_pushes_a_dense_blob_apart_and_conserves_momentum(tmp_path):
    start = blob()
    n = len(start)
    result = run_cloud(tmp_path / "blob", BOX, stress_settings(), start, np.zeros((n, 3)), D,
                       end_time=DT, delta_t=DT)
    U = parcel_field(tmp_path / "blob", written_times(tmp_path / "blob")[-1], "U")
    # at rest, the parcels do not move in the step: the force is the one at
    # the start positions, whose mean acceleration the force removes
    momentum = U.sum(axis=0)
    scale = np.abs(U).sum()
    error = np.linalg.norm(momentum) / scale
    report("particle stress: net momentum of the cloud", error, result.wall_time, scale=scale)
    assert scale > 0
    assert error < 1e-10
    # the blob spreads: the parcels' velocities point away from its centre
    # on the whole (the rate of change of its second moment is positive)
    outward = start[:, 1:] - 4e-3
    assert np.sum(np.einsum("ij,ij->i", U[:, 1:], outward)) > 0
    # nothing out of the flow plane
    assert np.all(U[:, 0] == 0)


def test_stress_is_the_same_on_two_ranks(tmp_path):
    """The dual averages are synced across the processor faces and the
    mean is a global sum: split across y through the blob, two ranks give
    the serial velocities to round-off."""
    start = blob()
    n = len(start)
    serial = tmp_path / "serial"
    run_cloud(serial, BOX, stress_settings(), start, np.zeros((n, 3)), D, end_time=DT, delta_t=DT)
    parallel = tmp_path / "parallel"
    write_cloud_case(parallel, BOX, stress_settings(), end_time=DT, delta_t=DT)
    write_cloud(parallel, "0", start, BOX.cell_of(start[:, 1], start[:, 2]), np.zeros((n, 3)), D, RHO_P, 1.0)
    convert_to_coordinates(parallel, "0")  # the form decomposePar splits
    decompose(parallel, 2, "y")
    result = run_foam(parallel, "dsmcCloudFoam", timeout=300, parallel=2)
    run_foam(parallel, "reconstructPar", timeout=300)
    a = parcel_field(serial, written_times(serial)[-1], "U")
    b = parcel_field(parallel, written_times(parallel)[-1], "U")
    error = np.abs(b - a).max() / np.abs(a).max()
    report("particle stress, 2 ranks vs serial", error, result.wall_time)
    assert error < 1e-9


def test_stress_stops_when_its_wave_crosses_a_cell_per_step(tmp_path):
    """c = sqrt(g0 expMax/rho_p) = 2.1 m/s at the cap: dt = 1e-3 s is 2.1
    cells per step, beyond maxWaveCourant 1."""
    start = blob()
    c = np.sqrt(STRESS["g0"] * STRESS["expMax"] / RHO_P)
    assert c * 1e-3 / 1e-3 > 1
    result = run_cloud(tmp_path / "coarse", BOX, stress_settings(), start, np.zeros((len(start), 3)), D,
                       end_time=1e-3, delta_t=1e-3, check=False)
    assert result.returncode != 0
    assert "particle-phase wave crosses" in result.log and "maxWaveCourant 1" in result.log
    assert not written_times(tmp_path / "coarse")


@pytest.mark.parametrize(
    "coeffs, message",
    [
        ({"particleStressModel": None}, "needs its own dictionary with a sub-dictionary particleStressModel"),
        ({"maxWaveCourant": -1}, "maxWaveCourant must be positive"),
        ({"pSolid": 10}, "Unknown keyword pSolid for the particleStress particle force"),
    ],
)
def test_bad_stress_input_is_refused(tmp_path, coeffs, message):
    settings = stress_settings()
    entry = dict(settings.forces["particleStress"])
    for key, value in coeffs.items():
        if value is None:
            del entry[key]
        else:
            entry[key] = value
    settings.forces = {"particleStress": entry}
    start = blob(50)
    result = run_cloud(tmp_path / "bad", BOX, settings, start, np.zeros((len(start), 3)), D,
                       end_time=DT, delta_t=DT, check=False)
    assert result.returncode != 0
    assert message in result.log
