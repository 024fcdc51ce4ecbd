"""Batch means, the MSER truncation and the steadiness check (dsmcparcel.batchmeans)
against synthetic series whose answers are known.

- The 95 % batch-means interval covers the true mean of AR(1) series
  (phi = 0.9, integrated correlation time (1 + phi)/(1 - phi) = 19 samples,
  20,000 samples in 10 batches of 2,000) at its nominal rate over 400
  independent series, while the naive interval that treats the samples as
  independent covers it far less often (it is too narrow by about
  sqrt(19) = 4.4); the lag-1 correlation of the batch averages is near its
  independent-batch value -1/B for 10 batches and clearly positive for
  batches of one correlation time.
- Unevenly spaced samples are weighted by the time they stand for: a step
  sampled densely in one half and sparsely in the other gives its time
  average, where the plain sample mean gives the dense half's value.
- MSER finds the end of a planted exponential transient; steadiness() passes
  stationary series at about its nominal rate and fails linear trends.
- NaN batch averages are left out of the mean of batches.
"""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
from scipy import stats
from scipy.signal import lfilter

from conftest import report
from dsmcparcel.batchmeans import batch_mean, mean_of_batches, mser_start, steadiness

PHI = 0.9
SAMPLES = 20_000
SERIES = 400
TRUE_MEAN = 5.0
# Binomial scatter of an observed coverage of 0.95 over 400 series:
# sqrt(0.95 * 0.05 / 400) = 0.011; three of them: 0.033.
COVERAGE_TOLERANCE = 0.035


def ar1(rng: np.random.Generator, n_series: int, n: int, phi: float, burn_in: int = 300) -> np.ndarray:
    """``n_series`` stationary AR(1) series of unit innovations (the burn-in leaves phi^300 = 2e-14
    of the zero start)."""
    e = rng.normal(size=(n_series, n + burn_in))
    return lfilter([1.0], [1.0, -phi], e, axis=1)[:, burn_in:]


@pytest.fixture(scope="module")
def ar1_series() -> np.ndarray:
    return TRUE_MEAN + ar1(np.random.default_rng(20240614), SERIES, SAMPLES, PHI)


def test_batch_means_interval_covers_the_mean_at_its_nominal_rate(ar1_series):
    start = time.perf_counter()
    t = np.arange(SAMPLES, dtype=float)
    results = [batch_mean(t, x, 10) for x in ar1_series]
    coverage = np.mean([abs(b.mean - TRUE_MEAN) <= b.half_width for b in results])
    # the naive interval: 1.96 s / sqrt(N), as if the samples were independent
    naive = np.mean([abs(x.mean() - TRUE_MEAN) <= 1.96 * x.std(ddof=1) / math.sqrt(SAMPLES)
                     for x in ar1_series])
    lag1 = float(np.mean([b.lag1 for b in results]))
    report("batch-means 95 % coverage, AR(1) phi 0.9", abs(coverage - 0.95), time.perf_counter() - start,
           coverage=coverage, naive_coverage=naive, mean_lag1=lag1)
    assert all(b.n_batches == 10 for b in results)
    assert coverage == pytest.approx(0.95, abs=COVERAGE_TOLERANCE)
    # The naive interval is sqrt(19) too narrow: it covers P(|Z| < 1.96/4.36) = 0.35 of the time.
    # Anything below 0.95 - 0.035 would fail the check above, so the check can fail.
    assert naive < 0.6
    assert naive < 0.95 - COVERAGE_TOLERANCE
    # Independent batches: E[lag1] is about -1/B = -0.1, with a spread of about 1/sqrt(B) = 0.3 per
    # series, so 0.3/sqrt(400) = 0.016 for the mean over the series (0.05: three of them).
    assert lag1 == pytest.approx(-0.1, abs=0.05)


@pytest.mark.parametrize("batches_per_correlation_time, plain_at_most, widened_at_least", [
    (1.0, 0.82, 0.84),  # measured 0.77 plain, 0.89 widened (the scatter of 400 series: 0.02)
    (0.5, 0.68, 0.77),  # measured 0.61 and 0.82
])
def test_correlated_batches_widen_the_interval(batches_per_correlation_time, plain_at_most, widened_at_least):
    """Batches no longer than the correlation time (2,000 samples in 10
    batches, AR(1) of correlation time 200 and 400 samples): the plain
    Student-t interval covers the mean far less often than 95 %; widened by
    the batches' lag-1 correlation it covers it more often, still below 95 %
    (so the README calls such intervals optimistic)."""
    n, b = 2000, 10
    tau = n / b / batches_per_correlation_time
    series = TRUE_MEAN + ar1(np.random.default_rng(7), SERIES, n, math.exp(-1 / tau), burn_in=int(20 * tau))
    t = np.arange(n, dtype=float)
    results = [batch_mean(t, x, b) for x in series]
    widened = np.mean([abs(r.mean - TRUE_MEAN) <= r.half_width for r in results])
    plain = np.mean([abs(r.mean - TRUE_MEAN) <= batch_mean(t, x, b, widen=False).half_width
                     for r, x in zip(results, series)])
    report(f"batch-means coverage, correlation time {1 / batches_per_correlation_time:g} batches", 0.95 - widened,
           0.0, plain=plain, widened=widened)
    assert plain <= plain_at_most
    assert widened >= widened_at_least and widened > plain + 0.05
    assert widened < 0.95 - COVERAGE_TOLERANCE


def test_lag1_flags_batches_shorter_than_the_correlation(ar1_series):
    # 1000 batches of 20 samples, about one correlation time each: successive batch averages
    # share the correlated stretch across their boundary (a measured mean of 0.3), well above
    # the -0.1 +- 0.05 of long batches.
    t = np.arange(SAMPLES, dtype=float)
    short = [batch_mean(t, x, 1000) for x in ar1_series[:100]]
    assert np.mean([b.lag1 for b in short]) > 0.2


def test_uneven_sample_times_give_the_time_average():
    """A step from 1 to 3 at t = 0.5: 1000 samples in the first half, 50 in the second.
    The time average is 2; the plain sample mean is (1000 + 3 * 51)/1051 = 1.1."""
    t = np.concatenate([np.linspace(0.0, 0.5, 1000, endpoint=False), np.linspace(0.5, 1.0, 51)])
    x = np.where(t < 0.5, 1.0, 3.0)
    # Batch edges aligned with the step: every batch is constant, the answer exact.
    assert batch_mean(t, x, 10).mean == pytest.approx(2.0, abs=1e-12)
    for n_batches in (3, 7):
        # Batches that straddle the step (3 batches: [1/3, 2/3) holds both levels).  Each
        # sample stands for half the gaps on its sides, so at a batch edge in the sparse half
        # up to one sparse gap (0.01) of a batch of 1/n is misattributed: an error of at most
        # 2 (the jump) * 0.01 * n per batch, over n batches: 0.02 in the mean.
        weighted = batch_mean(t, x, n_batches)
        plain = batch_mean(t, x, n_batches, weighted=False)
        assert weighted.mean == pytest.approx(2.0, abs=0.02), n_batches
        # without the weights the straddling batch is the dense half's: the check can fail
        assert abs(plain.mean - 2.0) > 0.1, n_batches


def test_a_batch_without_samples_is_left_out():
    t = np.concatenate([np.linspace(0.0, 0.4, 400, endpoint=False), np.linspace(0.5, 1.0, 500)])  # no sample in [0.4, 0.5)
    x = np.sin(7 * t)
    result = batch_mean(t, x, 10)
    assert result.n_batches == 9
    assert math.isfinite(result.half_width)


def test_mser_finds_the_end_of_a_planted_transient():
    """3 + 10 exp(-t) + white noise of unit sd, 2000 samples 0.01 apart."""
    rng = np.random.default_rng(5)
    t = np.arange(2000) * 0.01
    amplitude, tau = 10.0, 1.0
    found = []
    for _ in range(20):
        x = 3.0 + amplitude * np.exp(-t / tau) + rng.normal(size=len(t))
        start = mser_start(t, x)
        found.append(start)
        window = t >= start
        # what is left is the level: within 3 standard errors (white noise: 1/sqrt(n)) plus the
        # remaining transient's area over the window
        leftover = amplitude * tau * math.exp(-start / tau) / (t[-1] - start)
        assert abs(x[window].mean() - 3.0) < 3 / math.sqrt(window.sum()) + leftover
    # MSER-5 truncates where the transient sinks into the noise of a 5-sample batch average
    # (1/sqrt(5) = 0.45 sd): the transient at the cut is between 1 and 0.1 noise sd, i.e.
    # t between tau ln(10) = 2.30 and tau ln(100) = 4.61 (measured over 200 series: 2.4-4.4).
    assert min(found) >= tau * math.log(amplitude / 1.0)
    assert max(found) <= tau * math.log(amplitude / 0.1)
    # A stationary series has nothing to cut: the start stays in the first tenth (measured 0-0.05)
    stationary = 3.0 + rng.normal(size=len(t))
    assert mser_start(t, stationary) < 0.1 * t[-1]


def test_steadiness_passes_stationary_series_and_fails_trends():
    """AR(1) noise (phi 0.5, sd 1.15), 2000 samples; 400 series each."""
    rng = np.random.default_rng(11)
    t = np.arange(2000) * 0.01
    noise = ar1(rng, 400, len(t), 0.5)
    flat = [steadiness(t, 3.0 + x).steady for x in noise]
    # a linear rise of 2 innovation sd (1.7 sd of the series) over the window
    trend = [steadiness(t, 3.0 + x + 2.0 * t / t[-1]).steady for x in noise]
    # |z| < 2 with z the difference of the halves over its standard error from 5 + 5 batches:
    # about Student t with 8 dof, P(|t_8| < 2) = 0.92; 400 series scatter by 0.014 (0.045: 3 of it)
    expected = 2 * stats.t.cdf(2.0, 8) - 1
    assert np.mean(flat) == pytest.approx(expected, abs=0.045)
    # A linear trend moves the halves apart by half the rise, and the rise within each half
    # widens its batch spread: z tends to 5 for a pure trend, about 4 with this noise.
    assert np.mean(trend) < 0.05
    example = steadiness(t, 3.0 + noise[0] + 2.0 * t / t[-1])
    assert example.z > 2 and not example.steady
    assert example.as_dict()["steady"] is False


def test_mean_of_batches_ignores_nan_batches():
    result = mean_of_batches([1.0, math.nan, 3.0, math.nan, 2.0])
    assert result.n_batches == 3
    assert result.mean == pytest.approx(2.0)
    # sample sd 1 over 3 batches, t(0.975, 2) = 4.303
    assert result.half_width == pytest.approx(stats.t.ppf(0.975, 2) / math.sqrt(3), rel=1e-12)
    assert math.isfinite(result.lag1)
    one = mean_of_batches([math.nan, 4.0, math.nan])
    assert one.mean == 4.0 and one.n_batches == 1 and math.isnan(one.half_width)
    empty = mean_of_batches([math.nan, math.nan])
    assert empty.n_batches == 0 and math.isnan(empty.mean)
    # the dictionary the run statistics store
    assert set(result.as_dict()) == {"value", "ci95", "ci95_independent", "n_batches", "lag1"}
