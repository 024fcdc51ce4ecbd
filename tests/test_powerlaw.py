"""d_cl = C l_R^k (Tanaka et al., Fig. 6 and Eq. 18-19): a power law planted in noisy
synthetic data is recovered, and the quoted 1-sigma interval covers the true
exponent as often as it claims."""

from __future__ import annotations

import numpy as np
import pytest

from dsmcparcel.powerlaw import (
    ONE_SIGMA,
    fit_power_law,
    fit_power_law_to_runs,
    relaxation_distance,
    relaxation_time,
    terminal_velocity,
)

TRUE_C, TRUE_K = 0.35, 0.5
DRAWS = 1000
# With 1000 draws the observed coverage scatters by sqrt(0.68 * 0.32 / 1000) = 0.015.
COVERAGE_TOLERANCE = 0.045


@pytest.mark.parametrize(
    ("diameter", "v_t", "l_r"),
    [(61.3e-6, 0.1881, 3.61e-3), (200e-6, 1.0860, 0.120), (500e-6, 3.0036, 0.920)],
)
def test_relaxation_distance_of_the_seed_particles(diameter, v_t, l_r):
    # Table 1 gas and particles; terminal velocities 0.188, 1.09, 3.00 m/s in Tanaka et al. §3.1.
    velocity = terminal_velocity(diameter, 1780.0, 1.205, 1.81e-5)
    assert velocity == pytest.approx(v_t, abs=1e-4)
    assert relaxation_time(velocity) == pytest.approx(velocity / 9.81)
    assert relaxation_distance(velocity) == pytest.approx(l_r, rel=3e-3)


def test_exact_power_law_is_recovered_exactly():
    x = np.geomspace(3e-3, 1.0, 7)
    fit = fit_power_law(x, TRUE_C * x**TRUE_K * np.exp(1e-9 * np.sin(np.arange(7))))
    assert fit.exponent == pytest.approx(TRUE_K, abs=1e-8)
    assert fit.prefactor == pytest.approx(TRUE_C, rel=1e-8)
    assert fit(x) == pytest.approx(TRUE_C * x**TRUE_K, rel=1e-8)


def _coverage(n_points: int, noise: float, weighted: bool, seed: int) -> tuple[float, float, float]:
    rng = np.random.default_rng(seed)
    x = np.geomspace(3.6e-3, 0.92, n_points)  # the range of l_R of Tanaka et al.
    inside68 = inside95 = 0
    errors = []
    for _ in range(DRAWS):
        sigma = rng.uniform(0.5, 1.5, n_points) * noise if weighted else None
        scatter = sigma if weighted else noise
        y = TRUE_C * x**TRUE_K * np.exp(rng.normal(0.0, scatter, n_points))
        fit = fit_power_law(x, y, sigma)
        inside68 += abs(fit.exponent - TRUE_K) <= fit.exponent_error
        inside95 += fit.exponent_ci95[0] <= TRUE_K <= fit.exponent_ci95[1]
        errors.append(fit.exponent - TRUE_K)
    return inside68 / DRAWS, inside95 / DRAWS, float(np.mean(errors))


@pytest.mark.parametrize("n_points", [4, 12])
def test_one_sigma_interval_covers_the_true_exponent_68_percent_of_the_time(n_points):
    # Scatter estimated from the residuals: with 4 points the plain standard error
    # would cover only ~58 %, Student's t brings it back to 68 %.
    inside68, inside95, bias = _coverage(n_points, noise=0.25, weighted=False, seed=n_points)
    assert inside68 == pytest.approx(ONE_SIGMA, abs=COVERAGE_TOLERANCE)
    assert inside95 == pytest.approx(0.95, abs=0.025)
    assert abs(bias) < 0.01  # unbiased exponent


def test_known_uncertainties_give_honest_intervals_too():
    inside68, inside95, bias = _coverage(6, noise=0.2, weighted=True, seed=99)
    assert inside68 == pytest.approx(ONE_SIGMA, abs=COVERAGE_TOLERANCE)
    assert inside95 == pytest.approx(0.95, abs=0.025)
    assert abs(bias) < 0.01


def test_error_shrinks_with_more_data_and_band_brackets_the_line():
    rng = np.random.default_rng(3)
    few = np.geomspace(3.6e-3, 0.92, 5)
    many = np.geomspace(3.6e-3, 0.92, 80)
    fit_few = fit_power_law(few, TRUE_C * few**TRUE_K * np.exp(rng.normal(0, 0.2, 5)))
    fit_many = fit_power_law(many, TRUE_C * many**TRUE_K * np.exp(rng.normal(0, 0.2, 80)))
    assert fit_many.exponent_error < fit_few.exponent_error / 3
    low, high = fit_many.band(many)
    assert np.all(low < fit_many(many)) and np.all(fit_many(many) < high)


def test_runs_enter_as_one_point_each():
    """Clusters of one run are correlated, so each run is one point: its geometric mean."""
    rng = np.random.default_rng(7)
    l_r = np.array([3.61e-3, 0.120, 0.920])
    true_sizes = TRUE_C * l_r**TRUE_K
    inside = 0
    for _ in range(400):
        runs = [s * np.exp(rng.normal(0.0, 0.3, rng.integers(5, 40))) for s in true_sizes]
        fit = fit_power_law_to_runs(l_r, runs)
        inside += abs(fit.exponent - TRUE_K) <= fit.exponent_error
        assert fit.n_points == 3 and fit.dof == 1
    # Coverage of a 1-dof t interval over 400 draws: 0.68 +- 0.07 (3 sigma).
    assert inside / 400 == pytest.approx(ONE_SIGMA, abs=0.07)


def test_two_runs_use_the_within_run_spread():
    rng = np.random.default_rng(8)
    runs = [0.02 * np.exp(rng.normal(0, 0.2, 30)), 0.1 * np.exp(rng.normal(0, 0.2, 30))]
    fit = fit_power_law_to_runs([0.004, 0.1], runs)
    assert fit is not None and fit.method.endswith("absolute sigma")
    expected = np.log(np.exp(np.mean(np.log(runs[1]))) / np.exp(np.mean(np.log(runs[0])))) / np.log(25)
    assert fit.exponent == pytest.approx(expected, rel=1e-9)
    # One run, or runs without clusters, give no fit.
    assert fit_power_law_to_runs([0.004], [runs[0]]) is None
    assert fit_power_law_to_runs([0.004, 0.1], [runs[0], []]) is None


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="3 or more"):
        fit_power_law([1.0, 2.0], [1.0, 2.0])
    with pytest.raises(ValueError, match="positive"):
        fit_power_law([1.0, 2.0, -3.0], [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="sigma"):
        fit_power_law([1.0, 2.0, 3.0], [1.0, 2.0, 3.0], [0.1, 0.0, 0.1])
