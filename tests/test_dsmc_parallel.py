"""Decomposed runs of the DSMC collision stage (2 ranks, method simple,
the processor boundary cuts the cyclic box).

- Cooling (Haff, e = 0.8, pair scheme, 25000 parcels, up to 10 tau) on 2
  ranks matches the serial curve of test_dsmc_haff.py (the same run, shared)
  within statistical error. Same seed and initial parcels, but each
  processor has its own random stream, so the two runs are independent
  realisations: their relative difference has twice the variance of one
  run's random walk (dsmc_common.cooling_prediction, whose size the Haff
  tests check). Required: within 4 sigma + 0.1 % at every output (the band
  a correct pair of runs leaves with probability ~0.1 %), the mean difference
  within 3 sigma of its own spread, and the parallel run's Haff error below
  2 % like the serial one's.
- The diagnostics are global sums (parcel counts equal the serial ones).
- Same seed and decomposition give identical results; the restarts between
  segments continue each processor's random stream.
"""

from __future__ import annotations

import time

import numpy as np

from conftest import report
from dsmc_common import (COOLING_EDGES, COOLING_NU_DT, cooling_prediction, cooling_runs,
                         cooling_spec, decompose, haff_temperature, run_segments, time_average_sigma,
                         write_gas_case)
from dsmcparcel.series import read_collision_series

KEY = ("noTimeCounter", 0.8, 25000, 0)   # the serial run of test_dsmc_haff.py


def test_parallel_cooling_matches_serial(tmp_path, tmp_path_factory):
    t0 = time.perf_counter()
    serial, spec, timing_ser = cooling_runs(tmp_path_factory, [KEY])[KEY]
    par = write_gas_case(tmp_path / "par", spec)
    decompose(par, 2, "y")
    timing_par: dict[str, float] = {}
    run_segments(par, spec, COOLING_EDGES, COOLING_NU_DT, parallel=2, timing=timing_par)
    wall = time.perf_counter() - t0

    s = read_collision_series(serial, spec.model)
    p = read_collision_series(par, spec.model)
    assert np.array_equal(p["nParcels"], s["nParcels"])
    assert len(p["time"]) == len(s["time"]) and np.allclose(p["time"], s["time"], rtol=1e-12)
    d = p["T"] / s["T"] - 1
    sigma = np.sqrt(cooling_prediction(s, spec)["sigma"] ** 2 + cooling_prediction(p, spec)["sigma"] ** 2)
    band = 4 * sigma + 0.001
    sigma_mean = time_average_sigma(s, spec, sigma)
    Th = haff_temperature(s["time"], spec)
    err_par = np.abs(p["T"] / Th - 1).max()
    report("parallel (2 ranks) vs serial cooling", np.abs(d).max(), wall, band_use=np.max(np.abs(d) / band),
           sigma_diff_end=sigma[-1], mean_diff=d.mean(), mean_diff_sigma=sigma_mean,
           haff_err_parallel=err_par, haff_err_serial=np.abs(s["T"] / Th - 1).max(),
           wall_parallel=timing_par["wall"], cpu_parallel_master=timing_par["cpu"],
           wall_serial=timing_ser["wall"], cpu_serial=timing_ser["cpu"])
    assert np.all(np.abs(d) <= band)
    assert abs(d.mean()) <= 3 * sigma_mean
    assert err_par < 0.02
    # a processor boundary was in use
    log = (par / "log.dsmcCloudFoam.par").read_text()
    assert "nProcs : 2" in log


def test_parallel_same_seed_reproducible(tmp_path):
    t0 = time.perf_counter()
    runs = []
    for name in ("a", "b"):
        spec = cooling_spec("modifiedNanbu", 0.8, 4000, replica=3)
        case = write_gas_case(tmp_path / name, spec)
        decompose(case, 2, "y")
        run_segments(case, spec, [0, 0.2, 0.4], 0.1, parallel=2)
        runs.append(read_collision_series(case, "modifiedNanbu"))
    wall = time.perf_counter() - t0
    assert runs[0]["nParcels"].min() == 4000
    same = np.array_equal(runs[0]["T"], runs[1]["T"]) and np.array_equal(runs[0]["nColl"], runs[1]["nColl"])
    report("parallel same seed reproducible (modifiedNanbu)", 0.0 if same else 1.0, wall)
    assert same
