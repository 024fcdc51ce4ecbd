"""The figures (Figs. 2-6 of Tanaka et al., the slip history of Ma et al. 2009) are made off screen
and are non-empty PNGs of the requested pixel size."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from _synthetic import paint, v_cells
from dsmcparcel import figures
from dsmcparcel.clusters import find_clusters
from dsmcparcel.powerlaw import fit_power_law_to_runs
from dsmcparcel.slip import SlipPoint, slip_series

NZ, NY = 40, 32
EXTENT = (0.0, 0.2, 0.0, 0.25)


@pytest.fixture(autouse=True)
def no_display(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)


def _check_png(path, size_px):
    assert path.is_file() and path.stat().st_size > 5000
    with Image.open(path) as image:
        assert image.format == "PNG"
        assert image.size == tuple(size_px)
        pixels = np.asarray(image.convert("RGB"), dtype=np.int16)
    # Not blank: plenty of colours and a fair share of non-white pixels.
    assert len(np.unique(pixels.reshape(-1, 3), axis=0)) > 20
    assert np.mean(np.any(pixels < 240, axis=-1)) > 0.02


def _field(seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    field = paint((NZ, NY), [v_cells(8, 10, 7, thickness=2), v_cells(30, 22, 6, thickness=2, inverted=True)])
    return field * rng.uniform(0.7, 1.3, field.shape)


def _velocities(seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    u = np.zeros((NZ, NY, 3))
    u[..., 2] = 0.6 + 0.1 * rng.normal(size=(NZ, NY))
    up = u.copy()
    up[..., 2] -= 0.19
    up[..., 1] = 0.05 * rng.normal(size=(NZ, NY))
    up[0, 0] = np.nan  # an empty cell
    return u, up


def test_fig2_solid_fraction_maps(tmp_path):
    fields = [_field(s) for s in range(4)]
    path = figures.solid_fraction_maps(fields, [0.5, 1.0, 1.5, 2.0], EXTENT, tmp_path / "fig2.png",
                                       size_px=(1200, 500), title="61.3 µm")  # fmt: skip
    _check_png(path, (1200, 500))
    # Default size: 1600 wide, as tall as the panels need.
    path = figures.solid_fraction_maps(fields[:2], [0.5, 1.0], EXTENT, tmp_path / "auto.png")
    with Image.open(path) as image:
        assert image.size[0] == 1600 and 320 <= image.size[1] <= 1400
    with pytest.raises(ValueError):
        figures.solid_fraction_maps(fields, [0.5], EXTENT, tmp_path / "bad.png")


def test_fig3_flow_field_with_clusters_marked(tmp_path):
    field = _field(1)
    u, up = _velocities(1)
    clusters = find_clusters(field, 0.2 / NY, 0.25 / NZ, up[..., 2])
    assert {c.shape for c in clusters} == {"V", "inverse-V"}
    path = figures.flow_field(field, 1 - field, u, up, EXTENT, tmp_path / "fig3.png", clusters=clusters,
                              size_px=(800, 900), title="t = 2 s")  # fmt: skip
    _check_png(path, (800, 900))


def test_fig4_particle_sizes_side_by_side(tmp_path):
    panels = [
        figures.MapPanel("61.3 µm", _field(2), (0.0, 0.2, 0.0, 0.25)),
        figures.MapPanel("200 µm", _field(3), (0.0, 1.2, 0.0, 1.5)),
        figures.MapPanel("500 µm", _field(4), (0.0, 3.2, 0.0, 4.0)),
    ]
    path = figures.particle_size_comparison(panels, tmp_path / "fig4.png", size_px=(1400, 700))
    _check_png(path, (1400, 700))


def _runs():
    rng = np.random.default_rng(9)
    runs = []
    for d, l_r in ((61.3e-6, 3.61e-3), (200e-6, 0.120), (500e-6, 0.920)):
        for alpha in (0.002, 0.004, 0.01):
            sizes = 0.3 * l_r**0.5 * np.exp(rng.normal(0, 0.3, 12))
            runs.append(figures.RunPoint(f"{d * 1e6:.3g} µm, {alpha}", alpha, sizes, l_r, d))
    return runs


def test_fig5_size_against_solid_fraction(tmp_path):
    path = figures.cluster_size_vs_solid_fraction(_runs(), tmp_path / "fig5.png", size_px=(700, 500))
    _check_png(path, (700, 500))


def test_fig6_size_against_relaxation_distance_with_fit(tmp_path):
    runs = _runs()
    fit = fit_power_law_to_runs([r.relaxation_distance for r in runs], [r.sizes for r in runs])
    assert fit.exponent == pytest.approx(0.5, abs=3 * fit.exponent_error)
    path = figures.cluster_size_vs_relaxation_distance(runs, tmp_path / "fig6.png", fit, size_px=(700, 500))
    _check_png(path, (700, 500))
    # Without a fit (or with no clusters at all) the figure is still made.
    path = figures.cluster_size_vs_relaxation_distance(runs[:1], tmp_path / "one.png")
    assert path.is_file()


def test_slip_history_and_size_distribution(tmp_path):
    points = [SlipPoint(t, 0.3 - 0.1 * t, 0.6, min(0.1 * t, 0.8), 1 + 3 * t) for t in np.linspace(0, 5, 26)]
    path = figures.slip_history(slip_series(points), tmp_path / "slip.png", size_px=(1000, 400), title="run")
    _check_png(path, (1000, 400))
    sizes = np.exp(np.random.default_rng(0).normal(np.log(0.02), 0.3, 50))
    path = figures.cluster_size_distribution(sizes, tmp_path / "sizes.png", size_px=(600, 400))
    _check_png(path, (600, 400))
    assert figures.cluster_size_distribution(np.empty(0), tmp_path / "none.png").is_file()
