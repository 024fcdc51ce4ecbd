"""Momentum conservation of the two DSMC schemes (gas off, periodic box).

- noTimeCounter updates both partners with +J and -J: total momentum is
  conserved to round-off, also with friction, spin and e < 1.
- modifiedNanbu changes only particle i: the mean velocity random-walks.
  Each collision changes U_i by J/m = (1 + e)/2 (n.g) n; for elastic smooth
  spheres <(n.g)^2> over collisions is 4 theta (hard-sphere weighting g,
  <cos^2> = 1/2 over the cross-section, <g^3>/<g> = 8 theta), so after K
  collisions each component of the mass-weighted mean velocity has the
  standard deviation sqrt(K 4 theta/3)/N: its drift must be of that size
  (z-scores of order one) and shrink like 1/sqrt(N) at fixed time.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import read_lagrangian, report
from dsmc_common import GasSpec, finish, set_control, start, statistics, write_gas_case


def initial_momentum(case, spec):
    U = read_lagrangian(case, "0", "U")
    m = spec.n_particle * 1780.0 * math.pi / 6 * spec.d**3
    return m * U.sum(axis=0), m * np.linalg.norm(U, axis=1).sum()


def test_ntc_conserves_momentum_to_roundoff(tmp_path):
    spec = GasSpec(n_parcels=4000, nu0=10.0, e=0.7, muF=0.3, spin_scale=200.0, model="noTimeCounter",
                   delta_t=0.005, end_time=0.5)
    case = write_gas_case(tmp_path / "ntc", spec)
    r = finish(start(case))
    s = statistics(case, spec.model)
    P0, scale = initial_momentum(case, spec)
    P = np.column_stack([s["Px"], s["Py"], s["Pz"]])
    drift = np.abs(P - P0).max() / scale
    report("NTC momentum conservation (e=0.7, muF=0.3, spin)", drift, r.wall_time,
           collisions=s["nColl"].sum(), final_T_over_T0=s["T"][-1] / spec.theta0)
    assert s["nColl"].sum() > 5000
    assert drift < 1e-12


def test_nanbu_momentum_drift_statistical(tmp_path):
    sizes = [2000, 8000, 32000]
    jobs = {}
    specs = {}
    for N in sizes:
        spec = GasSpec(n_parcels=N, nu0=10.0, e=1.0, model="modifiedNanbu", delta_t=0.005,
                       end_time=0.3, seed=100 + N)
        case = write_gas_case(tmp_path / f"nanbu_{N}", spec)
        specs[N] = (case, spec)
    for N in sizes[:2]:
        jobs[N] = start(specs[N][0])
    runs = {N: finish(jobs[N]) for N in sizes[:2]}
    runs[sizes[2]] = finish(start(specs[sizes[2]][0]))
    wall = sum(r.wall_time for r in runs.values())

    z_all, rms = [], []
    for N in sizes:
        case, spec = specs[N]
        s = statistics(case, spec.model)
        M = s["M"][-1]
        P0, _ = initial_momentum(case, spec)
        dU = np.array([s["Ux"][-1], s["Uy"][-1], s["Uz"][-1]]) - P0 / M
        K = s["nColl"].sum()
        sigma = math.sqrt(K * 4 * spec.theta0 / 3) / N
        z = dU / sigma
        z_all.extend(z)
        rms.append(np.sqrt(np.mean(dU**2)))
        print(f"  N={N}: drift {dU} m/s, predicted sigma {sigma:.3e}, z {z}")
    slope = np.polyfit(np.log(sizes), np.log(rms), 1)[0]
    z_all = np.array(z_all)
    report("Nanbu momentum drift (elastic)", float(np.abs(z_all).max()), wall,
           rms_z=float(np.sqrt(np.mean(z_all**2))), slope_logdrift_logN=slope)
    assert np.abs(z_all).max() < 4.5
    assert 0.2 < np.sqrt(np.mean(z_all**2)) < 2.5
    # shrinks like 1/sqrt(N): slope -0.5 within its (3-dof) noise
    assert -1.0 < slope < -0.1


@pytest.mark.parametrize("model", ["modifiedNanbu", "noTimeCounter"])
def test_cloud_moments_after_the_collisions_are_those_of_the_parcels(tmp_path, model):
    """The step's sums are taken in the tracking pass, before the collisions, and corrected for
    each parcel a collision changes (the accumulators' changedParcel): the cloud moments collisions.dat
    gives for the last step must be those of the parcels written at its end, to round-off.  A
    missing or wrong correction is of the size of one step's collisions: here about 1e-2 of the
    translational energy (e = 0.7) and of the rotational one (friction)."""
    spec = GasSpec(n_parcels=4000, nu0=10.0, e=0.7, muF=0.3, spin_scale=200.0, model=model,
                   delta_t=0.005, end_time=0.05)
    case = write_gas_case(tmp_path / model, spec)
    set_control(case, writePrecision=17)
    r = finish(start(case))
    s = statistics(case, spec.model)
    end = f"{spec.end_time:g}"

    U, omega = read_lagrangian(case, end, "U"), read_lagrangian(case, end, "omega")
    d, rho, n = (read_lagrangian(case, end, f) for f in ("d", "rho", "nParticle"))
    m = n * rho * math.pi / 6 * d**3                     # nParticle times the particle mass
    expected = {
        "M": m.sum(),
        "Px": (m * U[:, 0]).sum(), "Py": (m * U[:, 1]).sum(), "Pz": (m * U[:, 2]).sum(),
        "Pscale": (m * np.linalg.norm(U, axis=1)).sum(),
        "Etrans": 0.5 * (m * (U**2).sum(axis=1)).sum(),
        "Erot": 0.5 * (0.1 * m * d**2 * (omega**2).sum(axis=1)).sum(),
    }
    # momentum: relative to the momentum scale (the mean is near zero)
    scale = {"Px": expected["Pscale"], "Py": expected["Pscale"], "Pz": expected["Pscale"]}
    errors = {k: abs(s[k][-1] - v) / scale.get(k, abs(v)) for k, v in expected.items()}
    last_change = {k: abs(s[k][-1] - s[k][-2]) / abs(s[k][-1]) for k in ("Etrans", "Erot")}
    report(f"{model}: cloud moments after the collisions vs the parcels", max(errors.values()),
           r.wall_time, collisions_last_step=s["nColl"][-1], **{f"change_{k}": v for k, v in last_change.items()})
    assert s["nColl"][-1] > 100
    assert min(last_change.values()) > 1e-4      # the last step's collisions change what is compared
    for k, err in errors.items():
        assert err < 1e-12, f"{k}: collisions.dat {s[k][-1]!r}, parcels {expected[k]!r}"
