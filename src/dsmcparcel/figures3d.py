"""The pictures only a 3D run has: the clusters as an isosurface
(pyvista, off screen) and the distribution of the cluster (region) sizes.
The 2D pictures of :mod:`dsmcparcel.figures` show a 3D run's y-z slices."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pyvista as pv

from .figures import histogram

__all__ = ["cluster_isosurface", "region_size_distribution"]


def cluster_isosurface(
    alphap: np.ndarray, spacing: tuple[float, float, float], threshold: float, path: Path | str, *,
    origin: tuple[float, float, float] = (0.0, 0.0, 0.0), title: str = "", size_px: tuple[int, int] = (900, 900),
) -> Path:
    """The surface alpha_p = ``threshold`` of the (nz, ny, nx) field in its
    box outline, z up, lit from the viewer; ``spacing`` is (dx, dy, dz)."""
    nz, ny, nx = alphap.shape
    grid = pv.ImageData(dimensions=(nx + 1, ny + 1, nz + 1), spacing=spacing, origin=origin)
    # ImageData's cells run x fastest, then y, then z: the (nz, ny, nx) array in C order
    grid.cell_data["alphap"] = np.ascontiguousarray(alphap, dtype=np.float64).ravel()
    surface = grid.cell_data_to_point_data().contour([threshold], scalars="alphap")
    plotter = pv.Plotter(off_screen=True, window_size=list(size_px))
    plotter.set_background("white")
    if surface.n_points:
        plotter.add_mesh(surface, color="dimgrey", smooth_shading=True)
    else:
        plotter.add_text(f"no surface: no cell reaches alpha_p = {threshold:.3g}", position="lower_edge",
                         color="black", font_size=11)
    plotter.add_mesh(grid.outline(), color="black", line_width=2)
    plotter.show_bounds(color="black", xtitle="x (m)", ytitle="y (m)", ztitle="z (m)", font_size=10, fmt="%.3g")
    plotter.add_text(title or f"alpha_p = {threshold:.3g}", position="upper_left", color="black", font_size=11)
    plotter.camera_position = "iso"
    plotter.camera.up = (0.0, 0.0, 1.0)
    plotter.reset_camera()
    path = Path(path)
    plotter.screenshot(str(path))
    plotter.close()
    return path


def region_size_distribution(
    volumes: Sequence[float], path: Path | str, *, bins: int = 12, title: str = "",
    size_px: tuple[int, int] = (800, 500), dpi: int = 100,
) -> Path:
    """Histogram of the clusters' equivalent diameters (6 V/pi)^(1/3), pooled over the written times."""
    diameters = np.cbrt(6 * np.asarray(volumes, dtype=np.float64) / np.pi)
    return histogram(diameters * 1e3, path, xlabel=r"cluster equivalent diameter $(6V/\pi)^{1/3}$ (mm)",
                     empty="no clusters", colour="tab:purple", bins=bins, title=title, size_px=size_px, dpi=dpi)
