"""Cluster detection on synthetic solid-fraction fields with known clusters
(Tanaka et al., §3.2-3.3): count, sizes and V / inverse-V labels exact, also across
both periodic boundaries; the Poisson normalisation of the variance."""

from __future__ import annotations

from collections import deque

import numpy as np
import pytest
from scipy import ndimage

from _synthetic import BACKGROUND, DENSE, NY, NZ, paint, planted_scene, v_cells, v_width
from dsmcparcel.clusters import (
    DEFAULT_THRESHOLD_FACTOR,
    ClusterOptions,
    analyse_snapshot,
    classify_shape,
    find_clusters,
    label_periodic,
    normalised_variance,
    parcel_weight_ratio,
    poisson_variance,
    summarise_run,
)

DY, DZ = 0.005, 0.004  # unequal, so a swapped axis shows


def _key(cells) -> frozenset:
    return frozenset((iz % NZ, iy % NY) for iz, iy in cells)


def test_planted_clusters_are_found_exactly():
    field, expected = planted_scene()
    clusters = find_clusters(field, DY, DZ)
    assert len(clusters) == len(expected)
    by_cells = {_key(zip(*c.cells)): c for c in clusters}
    for planted in expected:
        cluster = by_cells[_key(planted["cells"])]  # the very same cells, nothing more
        assert cluster.shape == planted["shape"]
        assert cluster.width == pytest.approx(planted["width"] * DY, rel=1e-12)
        assert cluster.height == pytest.approx(planted["height"] * DZ, rel=1e-12)
        assert (cluster.wraps_y, cluster.wraps_z) == planted["wraps"]
        assert cluster.spans_y == planted.get("spans_y", False)
        assert cluster.n_cells == len(_key(planted["cells"]))
    shapes = [c.shape for c in clusters]
    assert (shapes.count("V"), shapes.count("inverse-V"), shapes.count("other")) == (3, 2, 4)


def test_d_cl_is_the_width_of_v_clusters_only():
    field, expected = planted_scene()
    found = analyse_snapshot(field, DY, DZ)
    widths = sorted(e["width"] * DY for e in expected if e["shape"] == "V")
    assert np.allclose(sorted(found.d_cl), widths, rtol=1e-12)
    for cluster in found.clusters:
        assert np.isnan(cluster.d_cl) == (cluster.shape != "V")


def test_default_threshold_is_relative_to_the_mean():
    field, _ = planted_scene()
    found = analyse_snapshot(field, DY, DZ)
    assert found.threshold == pytest.approx(DEFAULT_THRESHOLD_FACTOR * field.mean())
    # Doubling every value doubles the threshold: nothing changes.
    assert len(find_clusters(2 * field, DY, DZ)) == len(find_clusters(field, DY, DZ))
    # An absolute threshold above the dense value finds nothing; a lower factor keeps them all.
    assert find_clusters(field, DY, DZ, options=ClusterOptions(threshold=DENSE * 1.01)) == []
    assert len(find_clusters(field, DY, DZ, options=ClusterOptions(threshold_factor=1.1))) == 9


def test_min_cells_drops_specks():
    field, expected = planted_scene()
    assert len(find_clusters(field, DY, DZ, options=ClusterOptions(min_cells=1))) == len(expected) + 1
    smallest_kept = min(len(_key(e["cells"])) for e in expected)
    kept = find_clusters(field, DY, DZ, options=ClusterOptions(min_cells=smallest_kept + 1))
    assert len(kept) == sum(len(_key(e["cells"])) > smallest_kept for e in expected)


def test_uniform_random_suspension_has_no_clusters():
    # 100 parcels per cell as in the seed: Poisson scatter 10 % of the mean.
    rng = np.random.default_rng(0)
    field = rng.poisson(100, (80, 80)) / 100 * 0.004
    assert find_clusters(field, DY, DZ) == []


@pytest.mark.parametrize("seed", range(4))
def test_noisy_smooth_clusters_keep_their_shape(seed):
    """V and inverse-V drawn smooth (blurred) and sampled with Poisson noise, as a real field."""
    rng = np.random.default_rng(seed)
    mask = paint((80, 80), [v_cells(30, 40, 14, thickness=2)], background=0.0, dense=1.0)
    mask += paint((80, 80), [v_cells(60, 15, 8, thickness=2, inverted=True)], background=0.0, dense=1.0)
    density = 0.002 + 0.03 * ndimage.gaussian_filter(mask, 1.0, mode="wrap")
    field = rng.poisson(density / density.mean() * 100) / 100 * 0.004
    clusters = find_clusters(field, DY, DZ)
    assert [c.shape for c in clusters] == ["V", "inverse-V"]
    # The blur widens each arm by about one cell on each side.
    assert abs(clusters[0].width / DY - v_width(14, 2)) <= 2
    assert abs(clusters[1].width / DY - v_width(8, 2)) <= 2


@pytest.mark.parametrize("seed", range(4))
def test_jagged_v_is_still_v(seed):
    """Arms three cells thick with random holes in the middle column and random bumps on
    the outside: the outline is ragged but the cluster is one V and one inverse V."""
    rng = np.random.default_rng(seed)

    def ragged(apex_z, apex_y, rows, inverted):
        cells = []
        for k in range(rows):
            z = apex_z - k if inverted else apex_z + k
            for side in (1, -1):
                for t in range(3):
                    if t != 1 or rng.random() > 0.4 or k == 0:
                        cells.append((z, apex_y + side * (k + t)))
                if rng.random() < 0.4:
                    cells.append((z, apex_y + side * (k + 3)))
        return cells

    field = paint((NZ, NY), [ragged(2, 12, 10, False), ragged(36, 36, 9, True)])
    shapes = sorted(c.shape for c in find_clusters(field, DY, DZ))
    assert shapes == ["V", "inverse-V"]


def test_four_connectivity_needs_face_contact():
    thin = paint((NZ, NY), [v_cells(5, 20, 6, thickness=1)])
    # Diagonal arms fall apart into single cells under 4-connectivity ...
    assert find_clusters(thin, DY, DZ, options=ClusterOptions(connectivity=4)) == []
    # ... while arms two cells thick stay whole.
    thick = paint((NZ, NY), [v_cells(5, 20, 6, thickness=2)])
    (cluster,) = find_clusters(thick, DY, DZ, options=ClusterOptions(connectivity=4))
    assert cluster.shape == "V" and cluster.width == pytest.approx(v_width(6, 2) * DY)


def test_mean_particle_velocity_per_cluster():
    field, expected = planted_scene()
    up_z = np.full(field.shape, 0.3)
    v = _key(expected[0]["cells"])
    inverse = _key(expected[1]["cells"])
    for iz, iy in v:
        up_z[iz, iy] = -0.1
    weights = []
    for k, (iz, iy) in enumerate(sorted(inverse)):
        up_z[iz, iy] = 1.0 + 0.1 * k
        field[iz, iy] = DENSE * (1 + k)  # unequal solids: the mean is solids-weighted
        weights.append((DENSE * (1 + k), 1.0 + 0.1 * k))
    clusters = {_key(zip(*c.cells)): c for c in find_clusters(field, DY, DZ, up_z)}
    assert clusters[v].mean_particle_velocity_z == pytest.approx(-0.1)
    w, u = np.array(weights).T
    assert clusters[inverse].mean_particle_velocity_z == pytest.approx(np.sum(w * u) / np.sum(w))
    assert np.isnan(find_clusters(field, DY, DZ)[0].mean_particle_velocity_z)


def test_clustering_degree_is_the_solids_share_in_clusters():
    field, expected = planted_scene()
    found = analyse_snapshot(field, DY, DZ)
    in_clusters = sum(len(_key(e["cells"])) for e in expected) * DENSE
    assert found.clustering_degree == pytest.approx(in_clusters / field.sum())


# ----- the periodic labelling against a plain breadth-first search ------------------


def _reference_labels(mask: np.ndarray, connectivity: int) -> list[frozenset]:
    nz, ny = mask.shape
    steps = [(a, b) for a in (-1, 0, 1) for b in (-1, 0, 1) if (a, b) != (0, 0)]
    if connectivity == 4:
        steps = [(a, b) for a, b in steps if a == 0 or b == 0]
    seen: set = set()
    components = []
    for start in zip(*np.nonzero(mask)):
        if start in seen:
            continue
        queue, component = deque([start]), {start}
        seen.add(start)
        while queue:
            iz, iy = queue.popleft()
            for a, b in steps:
                nxt = ((iz + a) % nz, (iy + b) % ny)
                if mask[nxt] and nxt not in seen:
                    seen.add(nxt)
                    component.add(nxt)
                    queue.append(nxt)
        components.append(frozenset(component))
    return components


@pytest.mark.parametrize("connectivity", [4, 8])
@pytest.mark.parametrize("seed", range(6))
def test_label_periodic_matches_a_torus_search(seed, connectivity):
    rng = np.random.default_rng(seed)
    mask = rng.random((17, 23)) < 0.35
    labels, n = label_periodic(mask, connectivity)
    found = {frozenset(zip(*np.nonzero(labels == k))) for k in range(1, n + 1)}
    assert found == set(_reference_labels(mask, connectivity))
    assert set(np.unique(labels[mask])) == set(range(1, n + 1)) and np.all(labels[~mask] == 0)


def test_four_corners_are_one_cluster():
    mask = np.zeros((10, 12), dtype=bool)
    mask[0, 0] = mask[0, -1] = mask[-1, 0] = mask[-1, -1] = True
    assert label_periodic(mask, 4)[1] == 1
    diagonal = np.zeros((10, 12), dtype=bool)
    diagonal[0, 0] = diagonal[-1, -1] = True  # touching only through the corner
    assert label_periodic(diagonal, 8)[1] == 1
    assert label_periodic(diagonal, 4)[1] == 2


# ----- the shape criterion itself ------------------------------------------------------


def test_classify_shape():
    rows = np.arange(6)
    assert classify_shape(rows, 1 + 2 * rows)[0] == "V"
    assert classify_shape(rows, 11 - 2 * rows)[0] == "inverse-V"
    assert classify_shape(rows, np.full(6, 4))[0] == "other"  # straight strand
    assert classify_shape(rows, np.array([3, 5, 7, 7, 5, 3]))[0] == "other"  # blob
    assert classify_shape(rows, np.array([10, 10, 11, 11, 12, 12]))[0] == "other"  # slightly flared
    assert classify_shape(rows[:2], np.array([1, 3]))[0] == "other"  # too short to tell


# ----- variance against a random arrangement -----------------------------------------


def test_normalised_variance_is_one_for_random_parcels():
    rng = np.random.default_rng(1)
    n_cells, per_cell = 80 * 80, 100
    counts = np.bincount(rng.integers(0, n_cells, n_cells * per_cell), minlength=n_cells)
    alphap = (counts * 6.25e-5).reshape(80, 80)  # equal parcels: alphap proportional to count
    assert normalised_variance(alphap, per_cell) == pytest.approx(1.0, abs=0.06)
    # Unequal parcels: the Poisson value carries <w^2>/<w>^2.
    weights = rng.choice([1.0, 3.0], n_cells * per_cell)
    cells = rng.integers(0, n_cells, len(weights))
    alphap = np.bincount(cells, weights=weights, minlength=n_cells).reshape(80, 80)
    ratio = parcel_weight_ratio(weights)
    assert ratio == pytest.approx(1.25, rel=0.02)
    assert normalised_variance(alphap, per_cell, ratio) == pytest.approx(1.0, abs=0.06)


def test_poisson_variance_formula():
    # Binomial counts: Var = N p (1 - p) in units of one parcel's solid fraction.
    mean, per_cell, cells = 0.004, 25.0, 1600
    w = mean / per_cell
    expected = (per_cell * cells) * (1 / cells) * (1 - 1 / cells) * w**2
    assert poisson_variance(mean, per_cell, cells) == pytest.approx(expected, rel=1e-12)


def test_clustered_field_has_large_normalised_variance():
    field, _ = planted_scene()
    assert analyse_snapshot(field, DY, DZ, parcels_per_cell=100).normalised_variance > 10


def test_run_statistics_pool_the_times():
    field, expected = planted_scene()
    empty = np.full((NZ, NY), BACKGROUND)
    snapshots = [
        analyse_snapshot(field, DY, DZ, time=0.2, parcels_per_cell=100),
        analyse_snapshot(empty, DY, DZ, time=0.1, parcels_per_cell=100),
        analyse_snapshot(field, DY, DZ, time=0.3, parcels_per_cell=100),
    ]
    run = summarise_run(snapshots)
    assert list(run.times) == [0.1, 0.2, 0.3]
    assert list(run.counts()) == [0, 9, 9]
    assert list(run.counts("V")) == [0, 3, 3] and list(run.counts("inverse-V")) == [0, 2, 2]
    assert len(run.d_cl) == 6
    counts, edges = run.size_histogram(bins=4)
    assert counts.sum() == 6 and len(edges) == 5
    summary = run.summary()
    assert summary["n_V_total"] == 6 and summary["mean_n_clusters"] == pytest.approx(6.0)
    assert summary["d_cl_max"] == pytest.approx(v_width(6) * DY)
    assert run.normalised_variance[0] == pytest.approx(0.0)
