"""PNG figures equivalent to Figs. 2-6 of Tanaka et al. and to the slip history of
Ma et al. 2009.

matplotlib's object-oriented API with the Agg canvas: no display, no pyplot
state, and the image is exactly ``size_px`` pixels (figure inches x dpi, no
tight bounding box). Every function takes plain arrays, writes one PNG and
returns its path.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from .clusters import Cluster
from .powerlaw import PowerLawFit
from .slip import SlipSeries

__all__ = [
    "MapPanel",
    "RunPoint",
    "cluster_size_distribution",
    "cluster_size_vs_relaxation_distance",
    "cluster_size_vs_solid_fraction",
    "flow_field",
    "histogram",
    "new_figure",
    "particle_size_comparison",
    "save_figure",
    "slip_history",
    "solid_fraction_maps",
]

Extent = tuple[float, float, float, float]  # (y0, y1, z0, z1) in m
SOLID_COLOURS = "Greys"  # dense = dark, as in Tanaka et al.'s grey-scale maps
SHAPE_COLOURS = {"V": "tab:green", "inverse-V": "tab:orange", "other": "tab:gray"}
SHAPE_MARKS = {"V": "V", "inverse-V": "Λ", "other": ""}


@dataclass(frozen=True)
class MapPanel:
    """One solid-fraction map with its title, in its own box (m)."""

    title: str
    alphap: np.ndarray
    extent: Extent


@dataclass(frozen=True)
class RunPoint:
    """One run's cluster sizes for Figs. 5 and 6."""

    label: str
    mean_solid_fraction: float
    sizes: np.ndarray  # d_cl of its V-shaped clusters (m)
    relaxation_distance: float = math.nan  # l_R (m), Eq. 18-19
    particle_diameter: float = math.nan  # groups the runs by colour


def new_figure(size_px: tuple[int, int], dpi: int) -> Figure:
    """A figure of ``size_px`` pixels at ``dpi``, drawn without a display, laid out by matplotlib."""
    width, height = size_px
    figure = Figure(figsize=(width / dpi, height / dpi), dpi=dpi, layout="constrained")
    FigureCanvasAgg(figure)
    return figure


def save_figure(figure: Figure, path: Path | str, dpi: int) -> Path:
    """``figure`` as a PNG at ``path`` (its folder made if need be); returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=dpi, format="png")
    return path


def _solid_limit(fields: Sequence[np.ndarray]) -> float:
    """Colour scale top shared by all panels: the 99.5th percentile, so one dense cell
    does not wash out the strands."""
    values = np.concatenate([np.ravel(f) for f in fields])
    top = float(np.nanpercentile(values, 99.5)) if values.size else 1.0
    return top if top > 0 else 1.0


def _map(ax, alphap: np.ndarray, extent: Extent, vmax: float):
    ax.set_xlabel("y (m)")
    ax.set_ylabel("z (m)")
    return ax.imshow(
        alphap, origin="lower", extent=extent, cmap=SOLID_COLOURS, vmin=0.0, vmax=vmax,
        interpolation="nearest", aspect="equal",
    )  # fmt: skip


def solid_fraction_maps(
    fields: Sequence[np.ndarray],
    times: Sequence[float],
    extent: Extent,
    path: Path | str,
    *,
    title: str = "",
    size_px: tuple[int, int] | None = None,
    dpi: int = 100,
) -> Path:
    """Fig. 2: the solid volume fraction at several times, one panel each.

    Without ``size_px`` the image is 1600 pixels wide and as tall as the
    panels' aspect ratio needs.
    """
    if len(fields) == 0 or len(fields) != len(times):
        raise ValueError("need one or more fields, one time each")
    if size_px is None:
        aspect = (extent[3] - extent[2]) / (extent[1] - extent[0])
        panel = (1600 - 180) / len(fields)
        size_px = (1600, int(np.clip(panel * aspect + 150, 320, 1400)))
    figure = new_figure(size_px, dpi)
    axes = figure.subplots(1, len(fields), squeeze=False)[0]
    vmax = _solid_limit(fields)
    for ax, alphap, time in zip(axes, fields, times, strict=True):
        image = _map(ax, alphap, extent, vmax)
        ax.set_title(f"t = {time:g} s")
        ax.locator_params(axis="x", nbins=3)
    for ax in axes[1:]:
        ax.set_ylabel("")
    figure.colorbar(image, ax=list(axes), label=r"solid volume fraction $\alpha_p$", shrink=0.8)
    if title:
        figure.suptitle(title)
    return save_figure(figure, path, dpi)


def _block_mean(values: np.ndarray, weights: np.ndarray, block: int) -> np.ndarray:
    """Weighted mean of (nz, ny, k) values over block x block cells (NaN-safe)."""
    nz, ny = weights.shape
    mz, my = nz // block, ny // block
    w = np.where(np.isfinite(values[..., 0]), weights, 0.0)[: mz * block, : my * block]
    v = np.nan_to_num(values[: mz * block, : my * block])
    w_blocks = w.reshape(mz, block, my, block).sum(axis=(1, 3))
    v_blocks = (v * w[..., None]).reshape(mz, block, my, block, -1).sum(axis=(1, 3))
    with np.errstate(invalid="ignore", divide="ignore"):
        return v_blocks / w_blocks[..., None]


def flow_field(
    alphap: np.ndarray,
    alphac: np.ndarray,
    u: np.ndarray,
    up: np.ndarray,
    extent: Extent,
    path: Path | str,
    *,
    clusters: Sequence[Cluster] = (),
    block_cells: int = 4,
    title: str = "",
    size_px: tuple[int, int] | None = None,
    dpi: int = 100,
) -> Path:
    """Fig. 3: solid fraction with locally averaged particle and gas velocity vectors.

    Vectors are averages over ``block_cells`` x ``block_cells`` cells (particles
    weighted by alphap, gas by alphac), both on one scale; V and inverse-V
    clusters are outlined and marked. Without ``size_px``: 900 pixels wide,
    as tall as the box's aspect ratio needs.
    """
    alphap = np.asarray(alphap, dtype=np.float64)
    nz, ny = alphap.shape
    block = max(1, min(block_cells, nz, ny))
    if size_px is None:
        aspect = (extent[3] - extent[2]) / (extent[1] - extent[0])
        size_px = (900, int(np.clip(700 * aspect + 160, 400, 1400)))
    figure = new_figure(size_px, dpi)
    ax = figure.subplots()
    image = _map(ax, alphap, extent, _solid_limit([alphap]))
    figure.colorbar(image, ax=ax, label=r"solid volume fraction $\alpha_p$", shrink=0.8)

    y0, y1, z0, z1 = extent
    dy, dz = (y1 - y0) / ny, (z1 - z0) / nz
    particle = _block_mean(np.asarray(up, dtype=np.float64), alphap, block)
    gas = _block_mean(np.asarray(u, dtype=np.float64), np.asarray(alphac, dtype=np.float64), block)
    mz, my = particle.shape[:2]
    yy, zz = np.meshgrid(y0 + (np.arange(my) + 0.5) * block * dy, z0 + (np.arange(mz) + 0.5) * block * dz)
    both = np.concatenate([particle, gas])
    speeds = np.hypot(both[..., 1], both[..., 2])
    reference = float(np.nanmax(speeds)) if np.isfinite(speeds).any() and np.nanmax(speeds) > 0 else 1.0
    # One arrow of the largest speed spans one and a half blocks.
    scale = reference / (1.5 * block * dy)
    common = dict(angles="xy", scale_units="xy", scale=scale, width=0.003)
    gas_arrows = ax.quiver(yy, zz, gas[..., 1], gas[..., 2], color="tab:blue", **common)
    ax.quiver(yy, zz, particle[..., 1], particle[..., 2], color="tab:red", **common)
    ax.quiverkey(gas_arrows, 0.80, 1.02, reference, f"{reference:.2g} m/s", labelpos="E", coordinates="axes")
    ax.plot([], [], color="tab:red", label="particles")
    ax.plot([], [], color="tab:blue", label="gas")

    for cluster in clusters:
        if cluster.shape == "other":
            continue
        mask = np.zeros_like(alphap)
        mask[cluster.cells] = 1.0
        ax.contour(
            y0 + (np.arange(ny) + 0.5) * dy, z0 + (np.arange(nz) + 0.5) * dz, mask, levels=[0.5],
            colors=SHAPE_COLOURS[cluster.shape], linewidths=1.2,
        )  # fmt: skip
        ax.text(
            y0 + cluster.centroid_y, z0 + cluster.centroid_z, SHAPE_MARKS[cluster.shape],
            color=SHAPE_COLOURS[cluster.shape], fontsize=12, fontweight="bold", ha="center", va="center",
        )  # fmt: skip
    for shape in ("V", "inverse-V"):
        if any(c.shape == shape for c in clusters):
            ax.plot([], [], color=SHAPE_COLOURS[shape], label=f"{shape} cluster")
    ax.legend(loc="upper left", fontsize=8, framealpha=0.8)
    ax.set_xlim(y0, y1)
    ax.set_ylim(z0, z1)
    if title:
        ax.set_title(title)
    return save_figure(figure, path, dpi)


def particle_size_comparison(
    panels: Sequence[MapPanel],
    path: Path | str,
    *,
    title: str = "",
    size_px: tuple[int, int] = (1600, 700),
    dpi: int = 100,
) -> Path:
    """Fig. 4: runs with different particle sizes side by side, all drawn at one scale
    (panel widths in proportion to the domain widths)."""
    if not panels:
        raise ValueError("need at least one panel")
    figure = new_figure(size_px, dpi)
    widths = [p.extent[1] - p.extent[0] for p in panels]
    axes = figure.subplots(1, len(panels), squeeze=False, gridspec_kw={"width_ratios": widths})[0]
    vmax = _solid_limit([p.alphap for p in panels])
    for ax, panel in zip(axes, panels, strict=True):
        image = _map(ax, panel.alphap, panel.extent, vmax)
        ax.set_anchor("S")
        ax.set_title(panel.title, fontsize=9)
    figure.colorbar(image, ax=list(axes), label=r"solid volume fraction $\alpha_p$", shrink=0.8)
    if title:
        figure.suptitle(title)
    return save_figure(figure, path, dpi)


def _colour_by_diameter(runs: Sequence[RunPoint]) -> dict[float, str]:
    palette = ["tab:blue", "tab:red", "tab:green", "tab:purple", "tab:brown", "tab:olive", "tab:cyan"]
    diameters = sorted({r.particle_diameter for r in runs if math.isfinite(r.particle_diameter)})
    return {d: palette[i % len(palette)] for i, d in enumerate(diameters)}


def _size_range(ax, x: float, sizes: np.ndarray, colour: str, label: str | None) -> None:
    """Tanaka et al.'s Figs. 5-6 give ranges: a bar from smallest to largest, median marked."""
    ax.vlines(x, sizes.min(), sizes.max(), color=colour, linewidth=2.5, alpha=0.7)
    ax.plot([x], [np.median(sizes)], "o", color=colour, label=label)


def cluster_size_vs_solid_fraction(
    runs: Sequence[RunPoint], path: Path | str, *, size_px: tuple[int, int] = (800, 600), dpi: int = 100
) -> Path:
    """Fig. 5: the range of d_cl of each run against its mean solid volume fraction."""
    figure = new_figure(size_px, dpi)
    ax = figure.subplots()
    colours = _colour_by_diameter(runs)
    labelled: set[float] = set()
    for run in runs:
        sizes = np.asarray(run.sizes, dtype=np.float64)
        if sizes.size == 0:
            continue
        colour = colours.get(run.particle_diameter, "k")
        label = None
        if run.particle_diameter not in labelled:
            labelled.add(run.particle_diameter)
            label = (f"d = {run.particle_diameter * 1e6:.3g} µm"
                     if math.isfinite(run.particle_diameter) else run.label)  # fmt: skip
        _size_range(ax, run.mean_solid_fraction, sizes * 1e3, colour, label)
    ax.set_xlabel(r"mean solid volume fraction $\bar\alpha_p$")
    ax.set_ylabel(r"cluster size $d_{cl}$ (mm)")
    ax.set_yscale("log")
    if any(np.size(r.sizes) for r in runs):
        ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    return save_figure(figure, path, dpi)


def cluster_size_vs_relaxation_distance(
    runs: Sequence[RunPoint],
    path: Path | str,
    fit: PowerLawFit | None = None,
    *,
    size_px: tuple[int, int] = (800, 600),
    dpi: int = 100,
) -> Path:
    """Fig. 6: d_cl ranges against l_R = v_t^2/g (Eq. 18-19), log-log, with the fitted
    power law, its 1-sigma band and Tanaka et al.'s slope 0.5 for reference."""
    figure = new_figure(size_px, dpi)
    ax = figure.subplots()
    colours = _colour_by_diameter(runs)
    shown = [r for r in runs if np.size(r.sizes) and math.isfinite(r.relaxation_distance)]
    for run in shown:
        _size_range(ax, run.relaxation_distance, np.asarray(run.sizes) * 1.0,
                    colours.get(run.particle_diameter, "k"), run.label)  # fmt: skip
    if shown:
        l_r = np.array([r.relaxation_distance for r in shown])
        x = np.geomspace(l_r.min() / 1.5, l_r.max() * 1.5, 100)
        if fit is not None:
            low, high = fit.band(x)
            ax.fill_between(x, low, high, color="k", alpha=0.15, linewidth=0)
            exponent = rf"{fit.exponent:.2f} \pm {fit.exponent_error:.2f}"
            ax.plot(x, fit(x), "k-", label=rf"$d_{{cl}} = {fit.prefactor:.3g}\,l_R^{{{exponent}}}$")
        anchor = np.exp(np.mean([np.log(np.median(r.sizes)) for r in shown]))
        ax.plot(x, anchor * (x / np.exp(np.mean(np.log(l_r)))) ** 0.5, "k:", label="slope 0.5 (Tanaka et al.)")
        ax.legend(fontsize=8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"relaxation distance $l_R = v_t^2/g$ (m)")
    ax.set_ylabel(r"cluster size $d_{cl}$ (m)")
    ax.grid(True, which="both", alpha=0.3)
    return save_figure(figure, path, dpi)


def slip_history(
    series: SlipSeries,
    path: Path | str,
    *,
    title: str = "",
    size_px: tuple[int, int] = (1200, 450),
    dpi: int = 100,
) -> Path:
    """Slip velocity and clustering degree against time, and slip against clustering
    degree, as Ma et al. 2009 follow them."""
    figure = new_figure(size_px, dpi)
    left, right = figure.subplots(1, 2)
    times = series.times
    left.plot(times, series.slip_velocity, "-o", color="tab:red", markersize=3)
    left.set_xlabel("t (s)")
    left.set_ylabel(r"slip $\bar v_{p,z} - \bar u_{g,z}$ (m/s)", color="tab:red")
    twin = left.twinx()
    twin.plot(times, series.clustering_degree, "-s", color="tab:blue", markersize=3)
    twin.set_ylabel("clustering degree (solids in clusters)", color="tab:blue")
    right.plot(series.clustering_degree, series.slip_velocity, "o", color="tab:purple", markersize=4)
    right.set_xlabel("clustering degree")
    right.set_ylabel("slip velocity (m/s)")
    right.grid(True, alpha=0.3)
    if title:
        figure.suptitle(title)
    return save_figure(figure, path, dpi)


def histogram(
    values: np.ndarray, path: Path | str, *, xlabel: str, empty: str, colour: str, bins: int = 12,
    title: str = "", size_px: tuple[int, int] = (800, 500), dpi: int = 100,
) -> Path:  # fmt: skip
    """A histogram of values pooled over the written times of a run; ``empty`` says why there are none."""
    figure = new_figure(size_px, dpi)
    ax = figure.subplots()
    values = np.asarray(values, dtype=np.float64)
    if values.size:
        ax.hist(values, bins=bins, color=colour, edgecolor="k")
    else:
        ax.text(0.5, 0.5, empty, transform=ax.transAxes, ha="center")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("clusters (all written times)")
    if title:
        ax.set_title(title)
    return save_figure(figure, path, dpi)


def cluster_size_distribution(
    sizes: np.ndarray, path: Path | str, *, bins: int = 12, title: str = "",
    size_px: tuple[int, int] = (800, 500), dpi: int = 100,
) -> Path:  # fmt: skip
    """Histogram of d_cl pooled over the written times of a run."""
    return histogram(np.asarray(sizes, dtype=np.float64) * 1e3, path, xlabel=r"cluster size $d_{cl}$ (mm)",
                     empty="no V-shaped clusters", colour="tab:green", bins=bins, title=title, size_px=size_px,
                     dpi=dpi)
