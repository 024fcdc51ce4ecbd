"""Argument types and option groups that several ``dsmcparcel`` subcommands share."""

from __future__ import annotations

import argparse

from .clusters import DEFAULT_MIN_CELLS, DEFAULT_THRESHOLD_FACTOR, ClusterOptions

__all__ = ["add_cluster_arguments", "cluster_options", "positive_float", "positive_int"]


def positive_float(text: str) -> float:
    value = float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"must be positive, got {text}")
    return value


def positive_int(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {text}")
    return value


def add_cluster_arguments(parser: argparse.ArgumentParser, title: str = "clusters") -> None:
    """How clusters are found (dsmcparcel.clusters.ClusterOptions), as report and export take it."""
    clusters = parser.add_argument_group(title)
    threshold = clusters.add_mutually_exclusive_group()
    threshold.add_argument("--threshold-factor", type=positive_float, default=DEFAULT_THRESHOLD_FACTOR,
                           help="cluster cells exceed this times the mean solid fraction (default %(default)s)")
    threshold.add_argument("--threshold", type=positive_float, default=None,
                           help="an absolute solid-fraction threshold instead")
    clusters.add_argument("--min-cells", type=positive_int, default=DEFAULT_MIN_CELLS,
                          help="smallest cluster, in cells (default %(default)s)")
    clusters.add_argument("--connectivity", type=int, choices=(4, 8), default=8,
                          help="cells joined through faces (4) or faces and corners (8, default)")


def cluster_options(args: argparse.Namespace) -> ClusterOptions:
    """The ClusterOptions of the arguments add_cluster_arguments added."""
    return ClusterOptions(threshold_factor=args.threshold_factor, threshold=args.threshold,
                          min_cells=args.min_cells, connectivity=args.connectivity)
