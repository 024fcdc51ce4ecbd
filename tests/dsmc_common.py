"""Shared helpers of the DSMC collision tests (tests/test_dsmc_*.py): running
the granular gas of dsmcparcel.granular (its case, Haff's law and the
segmented cooling run live there, shared with studies/haff_convergence.py),
the per-step statistics the collision model writes to
postProcessing/<cloud>/<model>/<startTime>/collisions.dat, and the
statistics of the cooling curve.
"""

from __future__ import annotations

import math
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from dsmcparcel.granular import (  # noqa: F401  (the tests import them from here)
    GasSpec, collision_frequency, cpu_time, haff_tau, haff_temperature, run_segments, set_control, write_gas_case)
from conftest import run_foam
from dsmcparcel.foamdicts import write_dict
from dsmcparcel.openfoam import FoamProcess, foam_process
from dsmcparcel.series import COLLISION_COLUMNS

COLUMNS = COLLISION_COLUMNS


@dataclass
class Run:
    case: Path
    log: str
    wall_time: float
    returncode: int

    @property
    def cpu_time(self) -> float:
        """The master's CPU time (OpenFOAM's last ExecutionTime)."""
        return cpu_time(self.log)


def run(case: Path, *args: str, parallel: int = 0, check: bool = True, timeout: float = 900) -> Run:
    """Run dsmcCloudFoam (or another application given as args[0])."""
    app = args[0] if args else "dsmcCloudFoam"
    log = case / f"log.{Path(app).name}{'.par' if parallel > 1 else ''}"
    result = run_foam(case, app, *args[1:], parallel=parallel, log=log, timeout=timeout, check=check)
    return Run(case, result.log, result.wall_time, result.returncode)


def start(case: Path, *args: str, parallel: int = 0) -> FoamProcess:
    """Start a run in the background (the machine has two cores)."""
    app = args[0] if args else "dsmcCloudFoam"
    log = case / f"log.{Path(app).name}{'.par' if parallel > 1 else ''}"
    return foam_process(case, (app, *args[1:]), log, max(parallel, 1))


def finish(job: FoamProcess, timeout: float = 900) -> Run:
    result = job.finish(timeout, check=False)
    if result.returncode != 0:
        raise AssertionError(f"{result.command} failed ({result.returncode}):\n{result.log[-4000:]}")
    return Run(job.log.parent, result.log, result.wall_time, result.returncode)


def statistics(case: Path, model: str, start_time: str = "0", cloud: str = "cloud") -> dict[str, np.ndarray]:
    """The collision model's per-step statistics as named columns."""
    path = case / "postProcessing" / cloud / model / start_time / "collisions.dat"
    data = np.loadtxt(path, comments="#", ndmin=2)
    return {name: data[:, k] for k, name in enumerate(COLUMNS)}


def decompose(case: Path, n: int = 2, direction: str = "y") -> None:
    """decomposeParDict with method simple split along one axis, and run it."""
    counts = {"x": [n, 1, 1], "y": [1, n, 1], "z": [1, 1, n]}[direction]
    coeffs = {"n": counts, "delta": 0.001}
    write_dict(case / "system" / "decomposeParDict",
               {"numberOfSubdomains": n, "method": "simple", "coeffs": coeffs, "simpleCoeffs": coeffs})
    run(case, "decomposePar", "-force")


def clone_case(src: Path, dst: Path) -> Path:
    if dst.exists():
        shutil.rmtree(dst)
    shutil.copytree(src, dst)
    return dst


# ---------------------------------------------------------------------------
# Statistics of the cooling curve (Haff's law tests)
#
# Per velocity replacement (an "event", nEvents in collisions.dat) the sum
# 3 N T = sum |c|^2 changes by delta.  For hard spheres of equal mass in a
# Maxwellian of temperature T (pairs weighted by g, cos^2 of the angle
# between g and the contact normal uniform over the cross-section; so
# <(g.n)^2> = 4T, <(g.n)^4> = 32T^2; centre-of-mass velocity independent of
# g with one-component variance T/2):
#   modifiedNanbu (only i replaced): delta = -(1+e)(g.n)(V.n) - (1-e^2)(g.n)^2/4
#       <delta> = -(1-e^2) T,  Var = [2(1+e)^2 + (1-e^2)^2] T^2;
#     replacing only i also moves the mean velocity by J/(m N) and takes
#     |J/m|^2/N (mean (1+e)^2 T/N) from the peculiar energy;
#   noTimeCounter (pair, two events): delta_pair = -(1-e^2)(g.n)^2/2
#       <delta_pair> = -2(1-e^2) T, Var = 4(1-e^2)^2 T^2, <delta_pair^2> = 8(1-e^2)^2 T^2.
# Linearised about Haff's law, a relative deviation x = T/T_H - 1 decays
# like 1/(1 + t/tau) (a hotter gas cools faster), so with
# s = t/tau the variance of x obeys, step by step,
#   v_k = v_{k-1} ((1+s_{k-1})/(1+s_k))^2 + nEvents_k m2/(3 N)^2
# with m2 T^2 the second moment per event (<delta^2> for Nanbu,
# <delta_pair^2>/2 for the pair scheme): an Ornstein-Uhlenbeck process in
# ln(1 + s) (unit rate; nu0 tau = 6/(1-e^2) events per parcel per unit)
# with stationary variance m2/(3 N (1-e^2)), i.e. [2(1+e)^2 + 2(1-e^2)^2]/
# (3 N (1-e^2)) for Nanbu and 4(1-e^2)/(3N) for the pair scheme: 2.5 %
# against 0.36 % at N = 20000, e = 0.9.
# ---------------------------------------------------------------------------

def event_energy_moments(model: str, e: float) -> tuple[float, float, float]:
    """Per event, in units of T and T^2: the mean change of 3 N T, its
    variance given the number of events, and its contribution to the
    variance of the sum when the number of events is random too (Poisson;
    for the pair scheme the pairs, two events each, are the Poisson units)."""
    if model == "modifiedNanbu":
        mean = -(1 - e**2)
        var = 2 * (1 + e) ** 2 + (1 - e**2) ** 2
        return mean, var, var + mean**2
    if model == "noTimeCounter":
        # pair: <delta_pair> = -2 (1-e^2), Var = 4 (1-e^2)^2, <delta_pair^2> = 8 (1-e^2)^2
        return -(1 - e**2), 2 * (1 - e**2) ** 2, 4 * (1 - e**2) ** 2
    raise ValueError(model)


def sonine_a2(e: float) -> float:
    """Second Sonine coefficient of the homogeneous cooling state of smooth
    hard spheres, 3D (van Noije & Ernst, Granular Matter 1, 57, 1998)."""
    return 16 * (1 - e) * (1 - 2 * e**2) / (81 - 17 * e + 30 * e**2 * (1 - e))


def cooling_prediction(s: dict[str, np.ndarray], spec: GasSpec) -> dict[str, np.ndarray]:
    """Expected deviation from Haff's law and its statistical spread at each
    output time of a cooling run (columns of collisions.dat).

    mean: deterministic offsets not in Haff's law: the Sonine correction of
    the cooling rate (1 + 3 a2/16) for both schemes; for modifiedNanbu also
    its explicit Euler step (the expected energy loss of a step is taken at
    the start-of-step temperature, computed here with the run's own time
    steps) and the peculiar energy moved into the mean velocity.
    sigma: the random walk of the total energy (see above)."""
    e = spec.e
    N = float(s["nParcels"][0])
    tau = haff_tau(spec)
    t = s["time"]
    dt = s["dt"]
    events = s["nEvents"]
    _, _, m2 = event_energy_moments(spec.model, e)
    rate = 1 + 3 * sonine_a2(e) / 16
    n = spec.number_density
    v = np.empty_like(t)
    bias = np.empty_like(t)
    T_expected = np.empty_like(t)
    v_prev, b_prev, s_prev, T_prev = 0.0, 0.0, 0.0, spec.theta0
    for k in range(len(t)):
        s_k = t[k] / tau
        r = (1 + s_prev) / (1 + s_k)
        v_prev = v_prev * r**2 + events[k] * m2 / (3 * N) ** 2
        if spec.model == "modifiedNanbu":
            # Euler step of dT/dt = -(1 - e^2) nu(T) T/3 (times the Sonine factor)
            T_prev = T_prev * (1 - rate * (1 - e**2) / 3 * collision_frequency(n, spec.d, T_prev) * dt[k])
            b_prev = b_prev * r - events[k] * (1 + e) ** 2 / (3 * N**2)
        else:
            # continuous-time: Haff's law with the Sonine-corrected rate
            T_prev = spec.theta0 / (1 + rate * s_k) ** 2
        v[k] = v_prev
        bias[k] = b_prev
        T_expected[k] = T_prev
        s_prev = s_k
    mean = T_expected / haff_temperature(t, spec) - 1 + bias
    return {"mean": mean, "sigma": np.sqrt(v)}


def step_increment_z(s: dict[str, np.ndarray], spec: GasSpec) -> np.ndarray:
    """Per-step change of 3 N T minus its expectation given the number of
    events, in units of its predicted standard deviation (should have unit
    variance when the energy random walk is the one assumed above)."""
    e = spec.e
    N = float(s["nParcels"][0])
    mean, var, _ = event_energy_moments(spec.model, e)
    if spec.model == "modifiedNanbu":
        mean -= (1 + e) ** 2 / N
    T = np.concatenate([[spec.theta0], s["T"]])
    dE = 3 * N * np.diff(T)
    ev = s["nEvents"]
    ok = ev > 0
    return (dE[ok] - mean * T[:-1][ok] * ev[ok]) / (T[:-1][ok] * np.sqrt(var * ev[ok]))


# ---------------------------------------------------------------------------
# Cooling runs shared between test modules (Haff's law, parallel)
# ---------------------------------------------------------------------------

#: segment edges in units of tau and nu dt at the start of each segment
COOLING_EDGES = [0, 0.5, 1, 1.5, 2, 3, 4, 5.5, 7.5, 10]
COOLING_NU_DT = 0.05

#: 99.73 % quantile of the time average (over ln(1 + t/tau) in [0, ln 11],
#: i.e. over the output steps of COOLING_EDGES) of |x|/sigma_inf for the
#: Ornstein-Uhlenbeck deviation x above started at zero (1.81-1.88 in
#: simulations of 2e4-4e4 paths)
TIME_AVERAGE_Q3SIGMA = 1.85


def stationary_sigma(model: str, e: float, n_parcels: float) -> float:
    """Stationary relative spread of T about Haff's law (see above)."""
    _, _, m2 = event_energy_moments(model, e)
    return math.sqrt(m2 / (3 * n_parcels * (1 - e**2)))


def parcels_for_time_average(model: str, e: float, target: float = 0.02) -> int:
    """Parcels for which `target` on the time-averaged |T/T_H - 1| is the
    99.73 % (3 sigma) bound of the random walk (rounded up to 2000s)."""
    n = (TIME_AVERAGE_Q3SIGMA / target) ** 2 * stationary_sigma(model, e, 1.0) ** 2
    return int(math.ceil(n / 2000.0)) * 2000


def cooling_spec(model: str, e: float, n_parcels: int, replica: int = 0) -> GasSpec:
    """The cooling box: 4 x 4 cells, 0.1 m (0.6 mean free paths, which for
    hard spheres do not change as the gas cools: far below the clustering
    instability's scale), nu0 = 10/s."""
    return GasSpec(n_parcels=n_parcels, nu0=10.0, e=e, model=model, seed=11 + replica,
                   rng_seed=12345 + replica, ny=4, nz=4, width=0.1, delta_t=0.01, end_time=1.0)


_COOLING_RUNS: dict[tuple, tuple[Path, GasSpec, dict[str, float]]] = {}


def cooling_runs(factory, keys: list[tuple[str, float, int, int]], workers: int = 2,
                 ) -> dict[tuple, tuple[Path, GasSpec, dict[str, float]]]:
    """Cooling runs (model, e, n_parcels, replica) up to t = 10 tau, run once
    per pytest session (two at a time, longest first) and shared between
    the test modules that ask for the same key. Returns (case, spec, timing)
    with timing {"wall", "cpu"} of the run's segments."""
    from concurrent.futures import ThreadPoolExecutor

    missing = [k for k in dict.fromkeys(keys) if k not in _COOLING_RUNS]
    missing.sort(key=lambda k: -k[2] / (1 - k[1] ** 2))

    def one(key):
        model, e, n, replica = key
        spec = cooling_spec(model, e, n, replica)
        root = factory.mktemp(f"cooling_{model}_{e}_{n}_{replica}")
        case = write_gas_case(root / "case", spec)
        timing: dict[str, float] = {}
        run_segments(case, spec, COOLING_EDGES, COOLING_NU_DT, timing=timing)
        return key, (case, spec, timing)

    if missing:
        with ThreadPoolExecutor(workers) as pool:
            _COOLING_RUNS.update(pool.map(one, missing))
    return {k: _COOLING_RUNS[k] for k in keys}


def time_average_sigma(s: dict[str, np.ndarray], spec: GasSpec, sigma: np.ndarray) -> float:
    """Standard deviation of the average over the output steps of the
    deviation x (covariance of the linearised walk: Cov(x_i, x_j) =
    v_i (1 + s_i)/(1 + s_j) for i <= j)."""
    g = 1 + s["time"] / haff_tau(spec)
    v = sigma**2
    cov = np.triu(np.outer(v * g, 1 / g))
    total = 2 * cov.sum() - np.trace(cov)
    return math.sqrt(total) / len(v)
