"""Homogeneous cooling of smooth inelastic spheres (Haff's law), gas off.

T(t) = T0/(1 + t/tau)^2,  1/tau = (1 - e^2) nu0/6,  nu0 = 4 n d^2 sqrt(pi T0),
checked up to t = 10 tau on a 2D mesh (4 x 4 cells, one cell thick, x out of
plane) with 3D particle velocities: the out-of-plane component T_xx must
cool like the others (T_xx/T stays 1).

The box (0.1 m) is 0.6 mean free paths wide (for hard spheres the mean free
path, 0.16 m here, does not change as the gas cools), far below the scale
of the clustering instability of the homogeneous cooling state. The time
step follows the collision frequency in segments (restarts, which also
exercise the random-state restart), so nu dt stays at or below 0.05 while
the gas cools by a factor 121.

Statistics (derivation in dsmc_common.py): the total energy random-walks
about its mean; linearised about Haff's law the relative deviation
x = T/T_H - 1 is an Ornstein-Uhlenbeck process in ln(1 + t/tau) with unit
rate, driven by the energy change per velocity replacement, whose second
moment in a Maxwellian is computed from e:
  - noTimeCounter (both partners, energy changes only by the loss
    (1-e^2)(g.n)^2/2 of a pair): stationary spread sqrt(4 (1-e^2)/(3N)),
    0.3-0.4 % at the N used; the issue's 2 % at every output is checked as
    it is (a correct run leaves it with probability ~0.1-0.3 %, OU
    simulation with the Sonine offset below: this sets N, 15000 for e = 0.9
    and 25000 for e = 0.8; the former 10000 failed ~9 % of seeds at e = 0.8);
  - modifiedNanbu (only particle i replaced, the energy also takes the
    zero-mean part -(1+e)(g.n)(V.n) of the change of |v_i|^2):
    sigma_inf = sqrt([2(1+e)^2 + 2(1-e^2)^2] / (3N(1-e^2))), 2.5 % at e = 0.9
    and N = 20000, so 2 % at every output would need ~4e5 parcels. Its
    criteria are
      (a) at every output |x - m| <= 4 sigma(t) + 0.25 %, with sigma(t) the
          spread from the recursion of dsmc_common.cooling_prediction (run's
          own event counts) and m the deterministic offsets (explicit Euler
          step with the run's time steps, Sonine correction of the cooling
          rate, peculiar energy moved into the drifting mean velocity; net
          below 0.8 %). A pointwise 3 sigma band over ~1750 correlated
          outputs is left by ~3.6 % of correct runs; 4 sigma + 0.25 % by
          ~0.1 %, what 3 sigma means for a single number;
      (b) the issue's 2 % on the time-averaged |x|: N is chosen
          (dsmc_common.parcels_for_time_average) so that 2 % is the
          99.73 % quantile of that average, 1.85 sigma_inf: 110000 parcels
          for e = 0.9 and 54000 for e = 0.8, run as two independent boxes
          of half the parcels (one per core; T is their mean, which is the
          temperature of the two boxes as one gas);
      (c) the variance of the per-step energy change, given the step's
          event count, is the predicted one within 20 % (the estimate from
          923-1749 steps has a 3.4-4.7 % spread; measured 0.91-1.02 here
          and 0.96 in an elastic equilibrium run, so the predicted spread
          is right to a few per cent, if anything slightly wide): the
          spread used in (a)-(b) is measured, not only assumed.
Checked once by hand that the criteria can fail: a run with e = 0.895 in
the dictionary checked against the e = 0.9 law (cooling rate 4.7 % fast)
fails (a) and (b) for modifiedNanbu (7.7 % against a 4.5 % band; time
average 4.9 %) and the 2 % for noTimeCounter (7.4 %); e = 0.85 against
0.8 fails by 60 %; this run's curves against a law with the rate off by
+-3 % or +-5 % fail all four cases; each run passes against its own e.
The resolution is about a 3 % error in the cooling rate (e = 0.805 against
0.8, 2.2 %, passes).
"""

from __future__ import annotations

import numpy as np
import pytest

from conftest import report
from dsmc_common import (cooling_prediction, cooling_runs, haff_tau, haff_temperature,
                         parcels_for_time_average, stationary_sigma, step_increment_z, time_average_sigma)
from dsmcparcel.series import read_collision_series

#: (model, e) -> (total parcels, independent boxes)
CASES = {
    ("modifiedNanbu", 0.9): (parcels_for_time_average("modifiedNanbu", 0.9), 2),
    ("modifiedNanbu", 0.8): (parcels_for_time_average("modifiedNanbu", 0.8), 2),
    ("noTimeCounter", 0.9): (15000, 1),
    ("noTimeCounter", 0.8): (25000, 1),
}

BAND_SIGMAS = 4.0
BAND_FLOOR = 0.0025
TIME_AVERAGE_MAX = 0.02
POINTWISE_MAX = 0.02


def run_keys(model, e):
    total, boxes = CASES[(model, e)]
    return [(model, e, total // boxes, r) for r in range(boxes)]


@pytest.fixture(scope="module")
def haff_runs(tmp_path_factory):
    keys = [k for case in CASES for k in run_keys(*case)]
    return cooling_runs(tmp_path_factory, keys)


def combine(runs):
    """Statistics, prediction and wall time of independent boxes as one gas."""
    stats = [read_collision_series(case, spec.model) for case, spec, _ in runs]
    preds = [cooling_prediction(s, spec) for s, (_, spec, _) in zip(stats, runs)]
    t = stats[0]["time"]
    for s in stats[1:]:
        assert np.allclose(s["time"], t, rtol=1e-12)
    R = len(runs)
    out = {name: sum(s[name] for s in stats) / R for name in ("T", "Txx", "Tyy", "Tzz")}
    out["time"] = t
    mean = sum(p["mean"] for p in preds) / R
    sigma = np.sqrt(sum(p["sigma"] ** 2 for p in preds)) / R
    return stats, out, mean, sigma, {k: sum(w[k] for _, _, w in runs) for k in ("wall", "cpu")}


def haff_failures(model, x, mean, sigma):
    """The criteria of the module docstring; returns what failed."""
    failed = []
    if model == "noTimeCounter":
        if np.abs(x).max() >= POINTWISE_MAX:
            failed.append(f"max |T/T_H - 1| = {np.abs(x).max():.4f} >= {POINTWISE_MAX}")
    else:
        band = BAND_SIGMAS * sigma + BAND_FLOOR
        use = np.abs(x - mean) / band
        if use.max() > 1:
            k = int(np.argmax(use))
            failed.append(f"output {k}: |x - m| = {abs(x[k] - mean[k]):.4f} > {band[k]:.4f}"
                          f" ({BAND_SIGMAS:g} sigma + {BAND_FLOOR})")
    if np.abs(x).mean() >= TIME_AVERAGE_MAX:
        failed.append(f"time-averaged |T/T_H - 1| = {np.abs(x).mean():.4f} >= {TIME_AVERAGE_MAX}")
    return failed


@pytest.mark.parametrize("key", list(CASES), ids=[f"{m}-e{e}" for m, e in CASES])
def test_haff_law(haff_runs, key):
    model, e = key
    runs = [haff_runs[k] for k in run_keys(model, e)]
    spec = runs[0][1]
    stats, s, mean, sigma, timing = combine(runs)
    tau = haff_tau(spec)
    t = s["time"]
    assert t[-1] >= 9.99 * tau
    assert np.all(np.isfinite(s["T"]))
    Th = haff_temperature(t, spec)
    x = s["T"] / Th - 1
    ratio_x = s["Txx"] / s["T"]
    z_inc = [step_increment_z(st, sp) for st, (_, sp, _) in zip(stats, runs)]
    var_inc = [float(z.var()) for z in z_inc]
    n_total = CASES[key][0]
    report(f"Haff {model} e={e} N={n_total} ({len(runs)} box{'es' if len(runs) > 1 else ''})",
           np.abs(x).max(), timing["wall"], cpu=timing["cpu"], mean_err=np.abs(x).mean(), final_err=x[-1],
           sigma_end=sigma[-1], sigma_inf=stationary_sigma(model, e, n_total),
           sigma_time_average=time_average_sigma(s, spec, sigma), offset_end=mean[-1],
           band_use=float(np.max(np.abs(x - mean) / (BAND_SIGMAS * sigma + BAND_FLOOR))),
           max_z=float(np.max(np.abs(x - mean) / sigma)), step_var_ratio=max(var_inc, key=lambda v: abs(v - 1)),
           Txx_over_T_mean=ratio_x.mean(), Txx_over_T_maxdev=np.abs(ratio_x - 1).max(),
           cooled_by=s["T"][0] / s["T"][-1], steps=len(t))
    assert haff_failures(model, x, mean, sigma) == []
    if model == "modifiedNanbu":
        for v in var_inc:
            assert abs(v - 1) < 0.2, f"per-step energy-change variance / predicted = {v:.3f}"
    # the out-of-plane (x) component cools like the in-plane ones: its
    # share of T stays 1 (equilibrium fluctuation of T_xx/T: sqrt(4/(3N)),
    # 0.9 % at N = 15000)
    assert abs(ratio_x.mean() - 1) < 0.01
    assert np.abs(ratio_x - 1).max() < 0.05
