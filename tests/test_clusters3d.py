"""The 3D cluster analysis on synthetic triply periodic fields with
planted clusters: exact region counts, wrapping through each periodic
direction, V and inverse V from the y-z sections, and the 2D analysis
recovered slice by slice."""

from __future__ import annotations

import numpy as np
import pytest

from _synthetic import BACKGROUND, DENSE, paint, v_cells, v_width
from dsmcparcel.clusters import analyse_snapshot, label_periodic
from dsmcparcel.clusters3d import analyse_snapshot_3d, find_regions, find_sections

NZ, NY, NX = 40, 36, 12
DX = DY = DZ = 0.01


def field(*blocks: tuple[slice | int, slice | int, slice | int]) -> np.ndarray:
    """Background with dense blocks (iz, iy, ix), indices wrapped round the box."""
    alphap = np.full((NZ, NY, NX), BACKGROUND)
    for block in blocks:
        index = np.ix_(*[np.arange(s.start, s.stop) % n if isinstance(s, slice) else [s % n]
                         for s, n in zip(block, (NZ, NY, NX))])
        alphap[index] = DENSE
    return alphap


def extruded(plane: np.ndarray, x0: int, depth: int) -> np.ndarray:
    """A 2D (nz, ny) field's dense cells extruded through x0 .. x0+depth-1 (wrapped)."""
    alphap = np.full((NZ, NY, NX), BACKGROUND)
    for ix in range(x0, x0 + depth):
        alphap[:, :, ix % NX] = plane
    return alphap


def test_labelling_wraps_through_each_periodic_direction():
    """Four blocks, three of them cut by the boundary of x, y or z: one label each."""
    alphap = field((slice(5, 9), slice(5, 9), slice(NX - 2, NX + 2)),   # through x
                   (slice(20, 24), slice(NY - 1, NY + 3), slice(3, 6)),  # through y
                   (slice(NZ - 2, NZ + 2), slice(20, 23), slice(4, 7)),  # through z
                   (slice(28, 31), slice(12, 15), slice(7, 10)))          # inside
    regions = find_regions(alphap, DX, DY, DZ)
    assert len(regions) == 4
    by_size = sorted((r.n_cells, r.wraps) for r in regions)
    assert by_size == sorted([(64, (True, False, False)), (48, (False, True, False)),
                              (36, (False, False, True)), (27, (False, False, False))])
    through_x = next(r for r in regions if r.wraps[0])
    assert through_x.extent == pytest.approx((4 * DX, 4 * DY, 4 * DZ))
    assert through_x.centroid[0] == pytest.approx(0.0, abs=1e-12) or through_x.centroid[0] == pytest.approx(NX * DX)
    total = alphap.sum()
    assert sum(r.solid_share for r in regions) == pytest.approx((64 + 48 + 36 + 27) * DENSE / total)


def test_corner_contact_joins_and_face_connectivity_splits():
    """Two cubes touching at one corner only, across the x, y and z boundaries at once."""
    alphap = field((slice(0, 2), slice(0, 2), slice(0, 2)), (slice(NZ - 2, NZ), slice(NY - 2, NY), slice(NX - 2, NX)))
    assert label_periodic(alphap > 2 * alphap.mean(), 8)[1] == 1
    assert label_periodic(alphap > 2 * alphap.mean(), 4)[1] == 2


def test_a_region_spanning_the_depth_closes_on_itself():
    alphap = field((slice(10, 14), slice(10, 14), slice(0, NX)))
    (region,) = find_regions(alphap, DX, DY, DZ)
    assert region.spans == (True, False, False) and region.extent[0] == pytest.approx(NX * DX)


def test_extruded_v_and_inverse_v_are_found_in_every_section():
    """A V and an inverse V of Tanaka et al.'s kind, each a sheet 5 cells deep,
    the V's sheet through the x boundary: every y-z section through a
    sheet is the 2D shape, with the 2D analysis's width and count."""
    v, inverse = v_cells(8, 10, 7, thickness=2), v_cells(34, 26, 6, thickness=2, inverted=True)
    plane_v, plane_inverse = paint((NZ, NY), [v]), paint((NZ, NY), [inverse])
    alphap = np.maximum(extruded(plane_v, NX - 2, 5), extruded(plane_inverse, 4, 5))
    found = analyse_snapshot_3d(alphap, DX, DY, DZ, parcels_per_cell=100)
    assert found.is_3d and len(found.regions) == 2
    assert sorted(r.shape for r in found.regions) == ["V", "inverse-V"]
    assert len(found.of_shape("V")) == 5 and len(found.of_shape("inverse-V")) == 5
    assert sorted({c.slice_x for c in found.of_shape("V")}) == [0, 1, 2, NX - 2, NX - 1]
    np.testing.assert_allclose(found.d_cl, v_width(7, 2) * DY)
    # each section is what the 2D analysis finds in that plane, at the 3D field's threshold
    threshold = 2 * alphap.mean()
    from dsmcparcel.clusters import ClusterOptions

    in_plane = analyse_snapshot(alphap[:, :, 0], DY, DZ, options=ClusterOptions(threshold=threshold))
    section = [c for c in found.clusters if c.slice_x == 0]
    assert [(c.shape, c.width, c.n_cells) for c in section] == [(c.shape, c.width, c.n_cells)
                                                                 for c in in_plane.clusters]
    # the clustering degree is the regions' share of the solids
    dense = 5 * (len(v) + len(inverse))
    assert found.clustering_degree == pytest.approx(dense * DENSE / alphap.sum())
    assert sum(c.solid_share for c in found.clusters) == pytest.approx(found.clustering_degree)


def test_region_shape_is_its_sections_majority():
    """A V sheet grown onto a larger blob: the blob's sections are "other"
    and hold most of the region's cells, so the region is "other"."""
    v = v_cells(8, 10, 5)
    alphap = extruded(paint((NZ, NY), [v]), 0, 3)
    alphap[6:14, 4:17, 3:9] = DENSE  # a block joined to the V's last section
    (region,) = find_regions(alphap, DX, DY, DZ)
    held_by_v = 3 * len(v)
    assert region.n_cells > 2 * held_by_v and region.shape == "other"
    sections = find_sections(alphap, DY, DZ)
    assert sum(1 for c in sections if c.shape == "V") == 3


def test_velocities_and_a_random_suspension():
    """A cluster's velocity is its solids-weighted mean.  Parcels dropped at
    random (50 a cell) make no clusters and a normalised variance of 1
    within its sampling error, sqrt(2/cells) = 1.1 %."""
    alphap = field((slice(10, 14), slice(10, 14), slice(2, 6)))
    up_z = np.where(alphap > BACKGROUND, -0.3, 0.5)
    found = analyse_snapshot_3d(alphap, DX, DY, DZ, up_z)
    assert found.regions[0].mean_particle_velocity_z == pytest.approx(-0.3)
    cells = NZ * NY * NX
    counts = np.random.default_rng(7).multinomial(50 * cells, np.full(cells, 1 / cells)).reshape(NZ, NY, NX)
    uniform = analyse_snapshot_3d(0.01 * counts / 50, DX, DY, DZ, parcels_per_cell=50)
    assert uniform.regions == () and uniform.clusters == () and uniform.clustering_degree == 0
    assert uniform.normalised_variance == pytest.approx(1, abs=4 * np.sqrt(2 / cells))
    with pytest.raises(ValueError, match="nz, ny, nx"):
        analyse_snapshot_3d(np.ones((4, 4)), DX, DY, DZ)
