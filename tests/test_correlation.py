"""Correlation lengths (dsmcparcel.correlation) on fields whose lengths are known:
single waves (exact), uncorrelated cell noise (the grid's floor), and Gaussian
random fields planted with an exponential or a Gaussian covariance of known
length, isotropic and anisotropic, on two grids, in 2D and on the y-z slices
of a 3D field; and the report's use of them."""

from __future__ import annotations

import json
import math
import shutil
from collections.abc import Callable

import numpy as np
import pytest

from dsmcparcel.correlation import (
    Autocorrelation,
    autocorrelation,
    correlation_length_series,
    correlation_lengths,
    integral_scale,
)

Covariance = Callable[..., np.ndarray]

BOX = 0.256  # m, the planted fields' box both ways
GRIDS = {"256 x 256, 1 mm": (256, 256), "512 across x 384 along": (512, 384)}  # (ny, nz)
MEAN, SPREAD = 0.01, 0.002  # solid fraction: mean and standard deviation of the planted fluctuation


def planted_fields(shape: tuple[int, ...], spacing: tuple[float, ...], covariance: Covariance,
                   count: int, seed: int) -> list[np.ndarray]:
    """``count`` independent Gaussian random fields on the periodic grid ``shape`` whose
    covariance is ``covariance`` of the (minimum-image) separations, exactly: the spectral
    amplitudes are the square root of the transform of the covariance (circulant embedding)."""
    axes = [np.minimum(np.arange(n), n - np.arange(n)) * h for n, h in zip(shape, spacing, strict=True)]
    spectrum = np.fft.fftn(covariance(*np.meshgrid(*axes, indexing="ij"))).real
    amplitude = np.sqrt(np.clip(spectrum, 0.0, None))
    rng = np.random.default_rng(seed)
    return [MEAN + SPREAD * np.fft.ifftn(amplitude * np.fft.fftn(rng.standard_normal(shape))).real
            for _ in range(count)]


def exponential(*lengths: float) -> Covariance:
    """exp(-|r|) in units of the lengths: its integral scale along each axis is that axis's length."""
    return lambda *r: np.exp(-np.sqrt(sum((x / h) ** 2 for x, h in zip(r, lengths, strict=True))))


def gaussian(*lengths: float) -> Covariance:
    """exp(-r^2/2) in units of the lengths: its integral scale is the length times sqrt(pi/2)."""
    return lambda *r: np.exp(-0.5 * sum((x / h) ** 2 for x, h in zip(r, lengths, strict=True)))


INTEGRAL = {"exponential": 1.0, "gaussian": math.sqrt(math.pi / 2)}  # integral scale / covariance length


# ----- exact cases ------------------------------------------------------------------


def test_a_single_wave_has_its_wavelength_over_two_pi():
    """R of a cos wave is cos(2 pi r / lambda), whose integral to its zero (lambda/4) is
    lambda/(2 pi); the trapezoidal rule over 8 lags to the zero reads it 0.32 % short (its
    error -h^2/12 f' at the ends, here (pi/16)^2/12 of the integral). A field constant along
    a direction has R = 1 there and no zero: that length is NaN."""
    ny, nz, width, height = 96, 40, 0.24, 0.16
    wavelength = width / 3  # 32 cells: the zero is at lag 8
    y = (np.arange(ny) + 0.5) * width / ny
    across = np.tile(MEAN + SPREAD * np.cos(2 * np.pi * y / wavelength), (nz, 1))
    lengths = correlation_lengths(across, width / ny, height / nz)
    assert lengths.across == pytest.approx(wavelength / (2 * np.pi) * (1 - (np.pi / 16) ** 2 / 12), rel=1e-3)
    assert math.isnan(lengths.along)

    z = (np.arange(nz) + 0.5) * height / nz
    along = np.tile((MEAN + SPREAD * np.sin(2 * np.pi * z / (height / 2)))[:, None], (1, ny))
    lengths = correlation_lengths(along, width / ny, height / nz)
    assert math.isnan(lengths.across)
    # lambda = 20 cells: the zero at lag 5, the trapezoid's (pi/10)^2/12 short
    assert lengths.along == pytest.approx(height / 2 / (2 * np.pi) * (1 - (np.pi / 10) ** 2 / 12), rel=1e-3)


def test_integral_scale_stops_at_the_first_zero():
    # 1, 0.5, then the zero halfway to the next lag: h (1/2 + 1/2 0.5) + h/2 0.5/2
    assert integral_scale(np.array([1.0, 0.5, -0.5, 0.4]), 2.0) == pytest.approx(2.0 * (0.75 + 0.125))
    assert integral_scale(np.array([1.0, 0.0, 0.9]), 1.0) == pytest.approx(0.5)
    assert math.isnan(integral_scale(np.array([1.0, 0.5, 0.1]), 1.0))


def test_uncorrelated_cell_noise_is_half_a_cell():
    """Independent cells: R = 1 at lag 0 and noise of 1/sqrt(cells) beyond, so the length is
    h/2 (the triangle to a zero one lag out), within a few times 1/sqrt(cells)."""
    rng = np.random.default_rng(3)
    dy, dz = 0.002, 0.005
    fields = [MEAN + SPREAD * rng.standard_normal((200, 300)) for _ in range(4)]
    found = correlation_length_series(np.arange(4.0), fields, dy, dz)
    assert found.across.mean == pytest.approx(dy / 2, rel=0.02)
    assert found.along.mean == pytest.approx(dz / 2, rel=0.02)


def test_a_uniform_field_has_no_length_and_is_left_out():
    uniform = np.full((32, 48), 0.01)
    assert autocorrelation(uniform) is None
    assert math.isnan(correlation_lengths(uniform, 0.005, 0.005).across)
    wave = np.tile(MEAN + SPREAD * np.cos(2 * np.pi * np.arange(48) / 16), (32, 1))
    found = correlation_length_series([0.1, 0.2, 0.3], [uniform, wave, wave], 0.005, 0.005)
    assert found.n_snapshots == 2
    assert found.across.mean == pytest.approx(correlation_lengths(wave, 0.005, 0.005).across, rel=1e-12)
    assert found.across.half_width == 0.0  # the two batches alike


def test_a_batch_without_a_zero_leaves_the_interval_unknown():
    """Structures longer than half the box: a field constant along z (R_z = 1) among two
    waves of 10 cells along z (R_z = cos). Its batch has no zero, so the interval is unknown;
    the average R_z = (2 cos + 1)/3 still reaches zero, at a third of the wave, and its
    integral there is lambda (sqrt(3)/(6 pi) + 1/9). Across, the average of R_y = 1, 1
    and cos never reaches zero."""
    nz, ny, h = 40, 40, 0.01
    wave_z = np.tile((MEAN + SPREAD * np.cos(2 * np.pi * np.arange(nz) / 10))[:, None], (1, ny))
    streamer = np.tile((MEAN + SPREAD * np.cos(2 * np.pi * np.arange(ny) / 10))[None, :], (nz, 1))
    found = correlation_length_series([0.0, 1.0, 2.0], [wave_z, streamer, wave_z], h, h, n_batches=3)
    assert (found.unresolved_along, found.unresolved_across) == (1, 2)
    assert math.isnan(found.along.half_width) and math.isnan(found.across.half_width)
    assert found.along.mean == pytest.approx(10 * h * (math.sqrt(3) / (6 * math.pi) + 1 / 9), rel=0.03)
    assert math.isnan(found.across.mean)


# ----- planted random fields ------------------------------------------------------


@pytest.mark.parametrize("grid", list(GRIDS), ids=list(GRIDS))
@pytest.mark.parametrize("kind", list(INTEGRAL))
def test_planted_isotropic_length_on_two_grids(kind, grid):
    """A covariance of length 4 mm, 16 snapshots: the integral scale is recovered within 5 %
    on the 1 mm grid (4 cells) and on the finer, non-square one, across and along, and the
    batches' 95 % interval holds it."""
    ny, nz = GRIDS[grid]
    length = 0.004
    covariance = exponential(length, length) if kind == "exponential" else gaussian(length, length)
    fields = planted_fields((nz, ny), (BOX / nz, BOX / ny), covariance, count=16, seed=ny + nz)
    found = correlation_length_series(np.linspace(0, 1.5, 16), fields, BOX / ny, BOX / nz)
    expected = INTEGRAL[kind] * length
    assert found.n_snapshots == 16 and found.across.n_batches == 10
    for measured in (found.across, found.along):
        assert measured.mean == pytest.approx(expected, rel=0.05)
        assert abs(measured.mean - expected) <= measured.half_width < 0.1 * expected


@pytest.mark.parametrize("grid", list(GRIDS), ids=list(GRIDS))
def test_planted_anisotropic_lengths(grid):
    """Exponential covariance 2 mm across and 6 mm along the flow: each recovered within 5 %."""
    ny, nz = GRIDS[grid]
    across, along = 0.002, 0.006
    fields = planted_fields((nz, ny), (BOX / nz, BOX / ny), exponential(along, across), count=16, seed=7 * ny)
    found = correlation_length_series(np.arange(16.0), fields, BOX / ny, BOX / nz)
    assert found.across.mean == pytest.approx(across, rel=0.05)
    assert found.along.mean == pytest.approx(along, rel=0.05)


def test_3d_lengths_are_the_mean_over_the_y_z_slices():
    """A 3D field planted 3 mm across, 6 mm along and 1 mm in the depth: its y-z slices give
    the across and along lengths within 5 %. A field the same in every slice gives exactly
    what its one slice gives."""
    shape, h = (256, 256, 6), 0.001  # (nz, ny, nx)
    fields = planted_fields(shape, (h, h, h), exponential(0.006, 0.003, 0.001), count=12, seed=18)
    found = correlation_length_series(np.arange(12.0), fields, h, h)
    assert found.across.mean == pytest.approx(0.003, rel=0.05)
    assert found.along.mean == pytest.approx(0.006, rel=0.05)

    plane = fields[0][:, :, 0]
    extruded = np.repeat(plane[:, :, None], 4, axis=2)
    one, every = autocorrelation(plane), autocorrelation(extruded)
    assert isinstance(one, Autocorrelation) and isinstance(every, Autocorrelation)
    np.testing.assert_allclose(every.across, one.across, rtol=0, atol=1e-12)
    np.testing.assert_allclose(every.along, one.along, rtol=0, atol=1e-12)


# ----- in the report ------------------------------------------------------------


@pytest.mark.skipif(shutil.which("blockMesh") is None, reason="needs OpenFOAM's blockMesh")
def test_the_report_gives_the_lengths_beside_d_cl(tmp_path):
    """report.json and report.md carry the lengths per time and over the run.

    The planted cluster scene holds a band across the whole width, so R_y keeps a floor
    (0.42) and never reaches zero: across is beyond half the box, along is the field's.
    Then each time is rewritten as a product of waves cos(2 pi y/lambda_y) cos(2 pi z/lambda_z),
    whose R_y and R_z are cosines: each time's length is lambda/(2 pi) times the trapezoidal
    rule's (pi/m) cot(pi/m) for a wave of m cells, and the run's is that of the three
    cosines averaged, with an interval from the three times.
    """
    from _synthetic import NY, NZ, planted_scene, write_cell_field, write_cluster_case
    from dsmcparcel.cli import main
    from dsmcparcel.report import REPORT_DIR

    case = write_cluster_case(tmp_path / "d61um")
    width, height = 0.24, 0.16
    dy, dz = width / NY, height / NZ
    assert main(["report", str(case), "--no-progress"]) == 0
    report = json.loads((case / REPORT_DIR / "report.json").read_text())
    field, _ = planted_scene()
    expected = correlation_lengths(field, dy, dz)
    assert math.isnan(expected.across) and math.isfinite(expected.along)
    summary = report["summary"]["correlation_length"]
    assert summary["across"]["value"] is None and summary["across"]["unresolved_batches"] == 3
    assert summary["along"]["value"] == pytest.approx(expected.along, rel=1e-12)
    assert summary["along"]["ci95"] == pytest.approx(0.0, abs=1e-15) and summary["n_snapshots"] == 3
    assert [row["correlation_length_along"] for row in report["times"]] == pytest.approx([expected.along] * 3)
    markdown = (case / REPORT_DIR / "report.md").read_text()
    assert f"| beyond half the box / {expected.along:.4g} ± 0 |" in markdown

    times, waves = ("0.1", "0.2", "0.3"), ((16, 40), (12, 20), (8, 8))  # (lambda_y, lambda_z) in cells
    iz, iy = np.meshgrid(np.arange(NZ), np.arange(NY), indexing="ij")
    fields = []
    for time, (m_y, m_z) in zip(times, waves, strict=True):
        alphap = MEAN + SPREAD * np.cos(2 * np.pi * iy / m_y) * np.cos(2 * np.pi * iz / m_z)
        write_cell_field(case, time, "alphap", alphap.ravel())
        write_cell_field(case, time, "alphac", 1.0 - alphap.ravel())
        fields.append(alphap)
    assert main(["report", str(case), "--no-progress"]) == 0
    report = json.loads((case / REPORT_DIR / "report.json").read_text())
    for row, (m_y, m_z) in zip(report["times"], waves, strict=True):
        for key, m, h in (("correlation_length_across", m_y, dy), ("correlation_length_along", m_z, dz)):
            assert row[key] == pytest.approx(m * h / (2 * np.pi) * (np.pi / m) / np.tan(np.pi / m), rel=1e-9)
    run = correlation_length_series([0.1, 0.2, 0.3], fields, dy, dz)
    summary = report["summary"]["correlation_length"]
    for direction in ("across", "along"):
        measured = getattr(run, direction)
        assert summary[direction]["value"] == pytest.approx(measured.mean, rel=1e-12)
        assert summary[direction]["ci95"] == pytest.approx(measured.half_width, rel=1e-12)
        assert summary[direction]["ci95"] > 0 and summary[direction]["n_batches"] == 3
    markdown = (case / REPORT_DIR / "report.md").read_text()
    assert f"| {run.across.mean:.4g} ± {run.across.half_width:.2g} / {run.along.mean:.4g} ±" in markdown
