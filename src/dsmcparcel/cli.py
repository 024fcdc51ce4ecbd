"""The ``dsmcparcel`` command line: one subcommand per module.

Each entry of ``COMMANDS`` adds one subcommand's parser to the subparsers and
sets ``run`` on it; ``run(args)`` returns the exit code. Bad case input
(:class:`dsmcparcel.io.CaseError`) prints one line,
``dsmcparcel: error: <path>: <what is wrong>``, on stderr and exits with 1.
"""

from __future__ import annotations

import argparse
import sys
from typing import Callable, Sequence

from . import case_command, export, solverrun
from .cliargs import add_cluster_arguments, cluster_options, positive_float, positive_int


# ----- dsmcparcel report ----------------------------------------------------------


def add_report_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "report",
        help="cluster analysis, figures and tables into each case's postProcessing/report/",
        description="Read the written times of one or more cases, find the clusters (Tanaka et al., Sec. 3), "
        "the slip velocity (as Ma et al. 2009 follow it), and write PNGs, report.md and report.json into each case's "
        "postProcessing/report/. Several cases are also compared (Figs. 4-6, d_cl = C l_R^k).",
    )
    parser.add_argument("cases", nargs="+", metavar="CASE", help="case directories")
    add_cluster_arguments(parser)
    parser.add_argument("--with-zero", action="store_true", help="include the initial time 0")
    parser.add_argument("--maps", type=positive_int, default=6, help="panels of Fig. 2 (default %(default)s)")
    parser.add_argument("--terminal-velocity", type=positive_float, nargs="+", default=[], metavar="V_T",
                        help="v_t in m/s for l_R = v_t^2/g, one for all cases or one per case "
                             "(default: Morsi-Alexander from the case's dictionaries)")
    parser.add_argument("--label", nargs="+", default=[], metavar="LABEL", help="one label per case")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.set_defaults(run=run_report, parser=parser)  # fmt: skip


def run_report(args: argparse.Namespace) -> int:
    from .report import ReportOptions, make_report

    if args.terminal_velocity and len(args.terminal_velocity) not in (1, len(args.cases)):
        args.parser.error("--terminal-velocity takes one value for all cases or one per case")
    if args.label and len(args.label) != len(args.cases):
        args.parser.error("--label takes one label per case")
    options = ReportOptions(
        clusters=cluster_options(args),
        with_zero=args.with_zero,
        n_maps=args.maps,
        terminal_velocities=tuple(args.terminal_velocity),
        labels=tuple(args.label),
        progress=False if args.no_progress else None,
    )  # fmt: skip
    for folder in make_report(args.cases, options):
        print(folder)
    return 0


# ----- dsmcparcel summary ---------------------------------------------------------


def add_summary_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "summary",
        help="what a reported run found, in a few lines (the top of its report.md)",
        description="Print the summary of each case's written report (postProcessing/report/report.json): "
        "the simulated span and the solver's wall time, the clusters per time (V and inverse V), the median "
        "d_cl, the slip, and the solid-fraction variance over its random value; then the paths of report.md "
        "and of Fig. 2. Each case's Allrun prints it at its end.",
    )
    parser.add_argument("cases", nargs="+", metavar="CASE", help="case directories, reported")
    parser.set_defaults(run=run_summary)


def run_summary(args: argparse.Namespace) -> int:
    from .report import read_summary

    texts = [read_summary(case) for case in args.cases]  # every report read before anything is printed
    for lines in texts:
        print("\n".join(lines))
    return 0


# ----- dsmcparcel init-cloud ------------------------------------------------------


def add_init_cloud_parser(subparsers: argparse._SubParsersAction) -> None:
    from .initcloud import DICTIONARY

    parser = subparsers.add_parser(
        "init-cloud",
        help="write the initial parcels of a case from its constant/initialCloudProperties",
        description=f"Write the initial parcels into CASE/0/lagrangian/cloud from CASE/{DICTIONARY} "
        "(solidFraction, parcels, diameter, arrangement, meanVelocity, fluctuationVelocity, seed), the box "
        "of system/blockMeshDict and the density of constant/cloudProperties. The same dictionary gives "
        "the same parcels. A missing or impossible entry is named, and nothing is written.",
    )
    parser.add_argument("case", help="the case folder (blockMeshDict and cloudProperties written)")
    parser.set_defaults(run=run_init_cloud)


def run_init_cloud(args: argparse.Namespace) -> int:
    from pathlib import Path

    from .initcloud import InitialCloudError, read_initial_cloud, write_initial_cloud

    try:
        cloud = write_initial_cloud(Path(args.case))
        spec = read_initial_cloud(Path(args.case))
    except InitialCloudError as error:
        print(f"dsmcparcel init-cloud: {error}", file=sys.stderr)
        return 1
    print(f"dsmcparcel init-cloud: wrote {spec.parcels} parcels ({spec.arrangement}, seed {spec.seed}) into {cloud}")
    return 0


#: Each entry adds its subcommand's parser (and sets ``run`` on it)
COMMANDS: list[Callable[[argparse._SubParsersAction], None]] = [
    case_command.add_parser, add_report_parser, add_init_cloud_parser, export.add_parser,
    solverrun.add_parser, add_summary_parser,
]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="dsmcparcel", description=__doc__.splitlines()[0])
    subparsers = parser.add_subparsers(dest="command", required=True)
    for add in COMMANDS:
        add(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    from .io import CaseError

    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except CaseError as error:
        print(f"dsmcparcel: error: {error}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
