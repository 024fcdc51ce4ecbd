"""Edge cases, bad input, reproducibility and restart of the DSMC collision
models (gas off, periodic box)."""

from __future__ import annotations

import re
import time

import numpy as np
import pytest

from conftest import read_lagrangian, report
from dsmc_common import (GasSpec, collision_frequency, finish, run, set_control, start, statistics,
                         write_gas_case)

MODELS = ["modifiedNanbu", "noTimeCounter"]


def _finite(case, spec):
    s = statistics(case, spec.model)
    U = read_lagrangian(case, f"{spec.end_time:g}", "U")
    w = read_lagrangian(case, f"{spec.end_time:g}", "omega")
    assert len(U) == spec.n_parcels
    return s, bool(np.all(np.isfinite(U)) and np.all(np.isfinite(w)) and np.all(np.isfinite(s["T"])))


@pytest.mark.parametrize("model", MODELS)
def test_edge_cases_do_not_crash(tmp_path, model):
    """Cells with 0 or 1 parcel, every parcel in one cell, e = 0, e = 1,
    a very large friction coefficient with spinning parcels."""
    cases = {
        "sparse": GasSpec(n_parcels=30, ny=16, nz=16, model=model, e=0.9, delta_t=0.005, end_time=0.1),
        # slow parcels (theta0 1e-5) so that they stay in their cell
        "one_cell": GasSpec(n_parcels=2000, ny=4, nz=4, all_in_one_cell=True, model=model, e=0.5,
                            muF=0.3, spin_scale=1.0, nu0=2.0, theta0=1e-5, delta_t=0.005,
                            end_time=0.05),
        "e0": GasSpec(n_parcels=2000, model=model, e=0.0, delta_t=0.005, end_time=0.1),
        "e1": GasSpec(n_parcels=2000, model=model, e=1.0, delta_t=0.005, end_time=0.1),
        "bigMu": GasSpec(n_parcels=2000, model=model, e=0.9, muF=1e6, spin_scale=500.0,
                         delta_t=0.005, end_time=0.1),
    }
    t0 = time.perf_counter()
    jobs = {}
    for name, spec in cases.items():
        case = write_gas_case(tmp_path / name, spec)
        jobs[name] = (case, spec, start(case))
    results = {}
    for name, (case, spec, job) in jobs.items():
        finish(job)
        results[name] = _finite(case, spec)
    wall = time.perf_counter() - t0
    for name, (s, ok) in results.items():
        assert ok, name
    # sparse: (almost) no pairs, nothing breaks
    s = results["sparse"][0]
    assert s["nParcels"][-1] == 30
    # every parcel in one cell: the local density is 16 times the mean, the
    # frequency follows it: (N-1)/N * 4 n_cell d^2 sqrt(pi T)
    spec = cases["one_cell"]
    s = results["one_cell"][0]
    n_cell = spec.number_density * spec.ny * spec.nz
    T_start = np.concatenate([[spec.theta0], s["T"][:-1]])
    expected = np.sum(s["nParcels"] * s["dt"] * collision_frequency(n_cell, spec.d, T_start))
    expected *= (spec.n_parcels - 1) / spec.n_parcels
    err_one = np.sum(s["nEvents"]) / expected - 1
    # e = 0: cools; e = 1 with NTC: energy conserved to round-off
    s0, s1 = results["e0"][0], results["e1"][0]
    assert s0["T"][-1] < 0.9 * cases["e0"].theta0
    E1 = s1["Etrans"] + s1["Erot"]
    if model == "noTimeCounter":
        assert np.abs(E1 / E1[0] - 1).max() < 1e-12
    # huge friction: always the sticking branch; energy (translation + spin)
    # of the pair scheme never grows
    sb = results["bigMu"][0]
    Eb = sb["Etrans"] + sb["Erot"]
    if model == "noTimeCounter":
        assert np.all(np.diff(Eb) <= 1e-12 * Eb[0])
    report(f"edge cases {model}", abs(err_one), wall, one_cell_freq_err=err_one,
           e0_T_end=s0["T"][-1], bigMu_Erot_end=sb["Erot"][-1])
    # statistical error of ~3000 events is ~2 %
    assert abs(err_one) < 0.08


@pytest.mark.parametrize("model", MODELS)
def test_time_step_with_P_above_one(tmp_path, model):
    """nu dt = 2: N*P_ij reaches ~6. modifiedNanbu sub-cycles (reported in
    the log and in collisions.dat), NTC needs none; neither loses collisions:
    the frequency stays at 4 n d^2 sqrt(pi theta)."""
    spec = GasSpec(n_parcels=4000, nu0=10.0, e=1.0, model=model, delta_t=0.2, end_time=2.0)
    case = write_gas_case(tmp_path / "bigdt", spec)
    r = finish(start(case))
    s = statistics(case, model)
    T_start = np.concatenate([[spec.theta0], s["T"][:-1]])
    expected = np.sum(s["nParcels"] * s["dt"] * collision_frequency(spec.number_density, spec.d, T_start))
    err = np.sum(s["nEvents"]) / expected - 1
    report(f"P_i > 1 step {model}", abs(err), r.wall_time, max_Ppair=s["maxPpair"].max(),
           max_Pi_bound=s["maxPi"].max(), nSubMax=s["nSubMax"].max(), mean_P=s["meanP"].mean())
    assert s["maxPpair"].max() > 2
    assert np.all(np.isfinite(s["T"]))
    if model == "modifiedNanbu":
        assert s["nSubMax"].max() >= 3
        assert s["nSubCells"].min() > 0
        assert "sub-cycled" in r.log
        assert "exceeds 1" in r.log  # the one-time warning
    assert abs(err) < 0.03


def test_too_many_subcycles_is_fatal(tmp_path):
    spec = GasSpec(n_parcels=2000, nu0=10.0, model="modifiedNanbu", delta_t=0.2, end_time=0.4,
                   extra_coeffs={"maxSubCycles": 2})
    case = write_gas_case(tmp_path / "fatal", spec)
    r = run(case, check=False)
    assert r.returncode != 0
    assert "maxSubCycles" in r.log and "FOAM FATAL ERROR" in r.log


BAD = {
    "e_above_one": ({"e": 1.5}, "e"),
    "e_negative": ({"e": -0.1}, "e"),
    "muF_negative": ({"muF": -1.0}, "muF"),
    "seed_missing": ({"seed": None}, "seed"),
    "e_missing": ({"e": None}, "e"),
    "muF_missing": ({"muF": None}, "muF"),
}


@pytest.mark.parametrize("name", list(BAD))
@pytest.mark.parametrize("model", MODELS)
def test_bad_input_is_fatal_io_error(tmp_path, name, model):
    change, keyword = BAD[name]
    spec = GasSpec(n_parcels=50, model=model, delta_t=0.005, end_time=0.01)
    case = write_gas_case(tmp_path / name, spec)
    props = case / "constant" / "cloudProperties"
    text = props.read_text()
    for key, value in change.items():
        pattern = rf"(^\s*{key}\s+)[^;]*;"
        if value is None:
            text = re.sub(pattern + r"\n", "", text, count=1, flags=re.M)
        else:
            text = re.sub(pattern, rf"\g<1>{value};", text, count=1, flags=re.M)
    props.write_text(text)
    r = run(case, check=False)
    assert r.returncode != 0
    assert "FOAM FATAL IO ERROR" in r.log
    assert f"{model}Coeffs" in r.log  # the dictionary is named
    assert re.search(rf"\b{keyword}\b", r.log.split("FOAM FATAL IO ERROR", 1)[1])


@pytest.mark.parametrize("model", MODELS)
def test_same_seed_same_result_and_restart_continues(tmp_path, model):
    """Same seed: identical runs; another seed: different. A restart from a
    written time continues the same random sequence: the restarted run is
    identical to the continuous one (binary write format, so the restart
    reads exactly the parcels the continuous run had in memory)."""
    t0 = time.perf_counter()
    base = GasSpec(n_parcels=3000, model=model, e=0.8, muF=0.2, spin_scale=100.0, delta_t=0.005,
                   end_time=0.2, write_interval=0.1, seed=5)
    cases = {}
    for name, seed in (("a", 5), ("b", 5), ("c", 6), ("restart", 5)):
        spec = GasSpec(**{**base.__dict__, "seed": seed})
        case = write_gas_case(tmp_path / name, spec)
        set_control(case, writeFormat="binary", writePrecision=17)
        cases[name] = case
    set_control(cases["restart"], endTime=0.1)
    jobs = {k: start(c) for k, c in cases.items() if k in ("a", "b")}
    for j in jobs.values():
        finish(j)
    jobs = {k: start(c) for k, c in cases.items() if k in ("c", "restart")}
    for j in jobs.values():
        finish(j)
    # restart from 0.1 to 0.2 (dsmcCloudFoam wrote its frozen gas field U)
    assert (cases["restart"] / "0.1" / "U").is_file()
    set_control(cases["restart"], startFrom="latestTime", endTime=0.2)
    rr = run(cases["restart"])
    assert "continuing the stored random sequence" in rr.log
    wall = time.perf_counter() - t0

    sa = statistics(cases["a"], model)
    sb = statistics(cases["b"], model)
    sc = statistics(cases["c"], model)
    assert np.array_equal(sa["T"], sb["T"]) and np.array_equal(sa["nColl"], sb["nColl"])
    assert not np.array_equal(sa["nColl"], sc["nColl"])
    s1 = statistics(cases["restart"], model, "0.1")
    tail = sa["time"] > 0.1 + 1e-9
    diff = np.abs(s1["T"] - sa["T"][tail]).max() / sa["T"][0]
    same_coll = np.array_equal(s1["nColl"], sa["nColl"][tail])
    report(f"restart continues the random sequence {model}", diff, wall, same_collision_counts=same_coll)
    assert same_coll
    assert diff < 1e-12
