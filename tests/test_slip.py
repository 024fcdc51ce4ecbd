"""Slip velocity (mean particle minus mean gas vertical velocity) and the
clustering degree, for the analysis of Ma et al. 2009."""

from __future__ import annotations

import math

import numpy as np
import pytest

from _synthetic import DENSE, paint, v_cells
from dsmcparcel.clusters import analyse_snapshot
from dsmcparcel.slip import SlipPoint, mean_gas_velocity_z, mean_particle_velocity_z, slip_point, slip_series


def _vectors(z_component: np.ndarray) -> np.ndarray:
    out = np.zeros((*z_component.shape, 3))
    out[..., 2] = z_component
    out[..., 1] = 7.0  # horizontal components must not enter
    return out


def test_means_are_volume_weighted():
    alphap = np.array([[0.01, 0.03], [0.0, 0.06]])
    up_z = np.array([[1.0, 2.0], [np.nan, -1.0]])  # the empty cell has no particle velocity
    assert mean_particle_velocity_z(alphap, _vectors(up_z)) == pytest.approx((0.01 + 0.06 - 0.06) / 0.10)
    alphac = 1.0 - alphap
    u_z = np.array([[1.0, 2.0], [3.0, 4.0]])
    expected = np.sum(alphac * u_z) / np.sum(alphac)
    assert mean_gas_velocity_z(alphac, _vectors(u_z)) == pytest.approx(expected)


def test_uniform_suspension_slips_by_the_terminal_velocity():
    # Every particle falls at v_t through gas rising at 0.6 m/s: slip = -v_t.
    v_t = 0.1881
    alphap = np.full((8, 8), 0.004)
    point = slip_point(0.5, alphap, 1 - alphap, _vectors(np.full((8, 8), 0.6)),
                       _vectors(np.full((8, 8), 0.6 - v_t)))  # fmt: skip
    assert point.slip_velocity == pytest.approx(-v_t)
    assert math.isnan(point.clustering_degree)


def test_clustering_degree_comes_from_the_clusters():
    field = paint((40, 48), [v_cells(4, 10, 6), v_cells(30, 30, 5, inverted=True)])
    found = analyse_snapshot(field, 0.005, 0.004, parcels_per_cell=50)
    point = slip_point(1.0, field, 1 - field, _vectors(np.ones_like(field)), _vectors(np.zeros_like(field)), found)
    dense_cells = len(v_cells(4, 10, 6)) + len(v_cells(30, 30, 5, inverted=True))
    assert point.clustering_degree == pytest.approx(dense_cells * DENSE / field.sum())
    assert point.normalised_variance == pytest.approx(found.normalised_variance)
    assert point.slip_velocity == pytest.approx(-1.0)


def test_series_is_time_ordered_and_correlates_slip_with_clustering():
    degrees = np.array([0.0, 0.1, 0.3, 0.5, 0.6])
    points = [
        SlipPoint(time=t, particle_velocity_z=0.4 - 0.2 - 0.5 * c, gas_velocity_z=0.4,
                  clustering_degree=c, normalised_variance=1 + 10 * c)
        for t, c in zip([0.4, 0.1, 0.3, 0.2, 0.5], degrees)
    ]  # fmt: skip
    series = slip_series(points)
    assert list(series.times) == [0.1, 0.2, 0.3, 0.4, 0.5]
    assert series.slip_velocity == pytest.approx(-0.2 - 0.5 * series.clustering_degree)
    assert series.gas_velocity_z == pytest.approx(np.full(5, 0.4))
    correlation = series.correlation()
    assert correlation["pearson_r"] == pytest.approx(-1.0)
    assert correlation["slope"] == pytest.approx(-0.5)
    assert correlation["intercept"] == pytest.approx(-0.2)
    assert math.isnan(slip_series(points[:2]).correlation()["pearson_r"])
