"""``dsmcparcel case``: write a dsmcParcelFoam riser case from physical parameters."""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import shutil
import sys
from pathlib import Path

from .openfoam import FoamError, project_dir
from .riser import MAX_DIAMETER_PER_CELL, MESHERS, PRESET_DIRECTORIES, PRESETS, RiserParameters, write_riser_case

#: Fewer parcels per cell than this are warned about, with the Poisson error they leave
MIN_PARCELS_PER_CELL = 1.0

#: Resident memory of dsmcParcelFoam, measured on the riser: about 90 MiB with 100
#: cells and 1,000 parcels, 280 MiB with 1,600 cells and 640,000 parcels, 380 MiB with 25,600
#: cells and 640,000 parcels; so about 4.2 kB a cell and 0.3 kB a parcel, rounded up
BASE_BYTES = 100e6
BYTES_PER_CELL = 4.5e3
BYTES_PER_PARCEL = 0.35e3


def memory_estimate(params: RiserParameters) -> float:
    """Bytes the solver will hold for ``params`` (see BYTES_PER_CELL)."""
    return BASE_BYTES + BYTES_PER_CELL * params.box.n_cells + BYTES_PER_PARCEL * params.parcels


def machine_memory() -> float:
    """This machine's memory in bytes."""
    return float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))

#: Command-line options for the RiserParameters fields (name -> help)
_OPTIONS = {
    "diameter": "particle diameter d [m]",
    "particle_density": "particle density rho_p [kg/m3]",
    "gas_density": "gas density rho_f [kg/m3]",
    "gas_viscosity": "gas viscosity mu [Pa s]",
    "solid_fraction": "mean solid volume fraction",
    "width": "domain width W (horizontal, y) [m]",
    "height": "domain height L (vertical, z) [m]",
    "ny": "cells across the width",
    "nz": "cells along the height",
    "nx": "cells in the depth (x): 1 is the 2D box of Tanaka et al., more a triply periodic 3D box",
    "depth": "depth of the box (x) [m]: the 2D box's one cell layer or the 3D box's extent; fixed in metres, "
             "refining the grid keeps the particles a parcel stands for (default: cells as wide in x as across)",
    "parcels": "simulated particles",
    "superficial_velocity": "superficial gas velocity [m/s]",
    "restitution": "coefficient of restitution e",
    "friction": "coefficient of friction mu_F",
    "fluctuation_velocity": "standard deviation of the initial parcel velocity [m/s] (default 0.1 v_t)",
    "end_time": "end time [s]",
    "write_interval": "write interval [s]",
    "arrangement": "initial positions: random or regular (staggered rows, Fig. 1a of Ma et al. 2009)",
    "seed": "random seed for the initial parcels and the collisions",
    "collision_model": "stochastic collision model: modifiedNanbu, noTimeCounter or none",
    "torque_model": "torque model: viscousTorque or none",
    "filter_width": "coupling filter width [m]: the standard deviation of the diffusion filter's kernel along each "
                    "direction, applied to the solid fraction, the momentum source and the gas fields the parcels "
                    "see; at most half the box (default: no filter, Eq. 16-17 as written)",
}

#: The dictionary keyword each option writes, shown as the option's value in --help
#: (--restitution e); the box's extent and cells are blockMeshDict's vertices and blocks
_KEYWORDS = {
    "diameter": "diameter", "particle_density": "rho0", "gas_density": "rhoGas", "gas_viscosity": "muGas",
    "solid_fraction": "solidFraction", "parcels": "parcels", "superficial_velocity": "superficialVelocity",
    "restitution": "e", "friction": "muF", "fluctuation_velocity": "fluctuationVelocity", "end_time": "endTime",
    "write_interval": "writeInterval", "arrangement": "arrangement", "seed": "seed",
    "collision_model": "stochasticCollisionModel", "torque_model": "torqueModel",
    "filter_width": "couplingFilter/width",
}


def whole_number(text: str) -> int | float:
    """A whole-number option: an int; inf and nan are let through as floats, so that
    RiserParameters refuses them as it refuses every number's inf and nan."""
    try:
        return int(text)
    except ValueError:
        value = float(text)  # not a number at all: argparse's "invalid int value"
        if math.isfinite(value):
            raise
        return value


whole_number.__name__ = "int"  # argparse names the type in "invalid int value: '2.5'"


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "case",
        help="write a dsmcParcelFoam riser case",
        description="Write a dsmcParcelFoam case for the doubly periodic riser of Tanaka et al.: the preset's "
        "committed case directory (" + ", ".join(f"{name} {path}" for name, path in PRESET_DIRECTORIES.items())
        + ") with the parameters given here applied to its dictionaries, its Allrun and Allclean, and "
        "(unless --dictionaries-only) the mesh and initial parcels, ready for the solver. An option's value "
        "is shown as the dictionary keyword it sets (--restitution e: e of constant/cloudProperties). "
        "The scripts come from the checkout that DSMCPARCEL_DIR names (set by its etc/bashrc).",
        epilog=f"Limits. Refused: a particle diameter above {MAX_DIAMETER_PER_CELL} of the cell size "
        "(the point-particle void fraction of Eq. 16 puts each particle into one cell); a parcel that stands "
        "for fewer than one particle; a case whose memory estimate (0.1 GB + 4.5 kB a cell + 0.35 kB a parcel, "
        "measured) exceeds this machine's, unless --force. Warned: fewer than "
        f"{MIN_PARCELS_PER_CELL:g} parcel per cell, with the Poisson error of a cell's solid fraction it leaves.",
    )
    parser.add_argument("preset", choices=sorted(PRESETS), help="starting parameters")
    parser.add_argument("case_dir", type=Path,
                        help="folder to write the case into: new or empty (see --force)")
    parser.add_argument("--force", action="store_true",
                        help="write into a folder that holds a case: the case's dictionaries, mesh and "
                        "initial time 0 are rewritten; other time folders, processor* and postProcessing "
                        "are left as they are and named. Also writes a case larger than this machine's memory")
    parser.add_argument("--dictionaries-only", action="store_true",
                        help="write the dictionaries, gas fields and scripts only, as the committed case "
                        "directories hold them; Allrun makes the mesh (blockMesh) and the parcels "
                        "(dsmcparcel init-cloud)")
    parser.add_argument("--mesher", choices=MESHERS, default="blockMesh",
                        help="what makes the mesh: blockMesh (default; Allrun runs it) or gmsh (a 3D box of "
                        "structured hexahedra, converted by gmshToFoam, its face pairs made cyclic by createPatch; "
                        "made here, so not with --dictionaries-only)")
    types = {f.name: f.type for f in dataclasses.fields(RiserParameters)}
    for name, text in _OPTIONS.items():
        kind = whole_number if "int" in str(types[name]) else (str if "str" in str(types[name]) else float)
        parser.add_argument("--" + name.replace("_", "-"), dest=name, type=kind, help=text,
                            metavar=_KEYWORDS.get(name))
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    changes = {name: getattr(args, name) for name in _OPTIONS if getattr(args, name) is not None}
    try:
        params = dataclasses.replace(PRESETS[args.preset], **changes)
    except ValueError as error:
        raise SystemExit(f"dsmcparcel case: {error}")
    need = memory_estimate(params)
    have = machine_memory()
    if need > have and not args.force:
        raise SystemExit(
            f"dsmcparcel case: the case would need about {need / 2**30:.3g} GiB ({params.box.n_cells} cells, "
            f"{params.parcels} parcels), more than this machine's {have / 2**30:.3g} GiB; use fewer cells "
            "or parcels, or --force")
    per_cell = params.parcels / params.box.n_cells
    if per_cell < MIN_PARCELS_PER_CELL:
        print(f"dsmcparcel case: warning: {per_cell:.3g} parcels per cell; a cell's solid fraction then carries "
              f"a Poisson error of about 1/sqrt({per_cell:.3g}) = {100 / math.sqrt(per_cell):.0f} % of its mean",
              file=sys.stderr)
    target: Path = args.case_dir
    if target.exists() and not target.is_dir():
        raise SystemExit(f"dsmcparcel case: {target} is a file, not a folder")
    held = sorted(p.name for p in target.iterdir()) if target.is_dir() else []
    case_files = [name for name in held if _is_case_entry(name)]
    if case_files and not args.force:
        raise SystemExit(f"dsmcparcel case: {target} is not empty: it holds a case or results "
                         f"({_listing(case_files)}); give a new folder, or --force to rewrite the case in it")
    kept = [name for name in held if name != "0" and (_is_time(name) or name.startswith("processor")
                                                       or name == "postProcessing")]
    if args.mesher == "gmsh" and (args.dictionaries_only or params.nx < 2):
        raise SystemExit("dsmcparcel case: --mesher gmsh makes the mesh of a 3D box here: give --nx 2 or more, "
                         "without --dictionaries-only")
    scripts = _scripts_source(args.preset)
    case = write_riser_case(target, params, generate=not args.dictionaries_only, mesher=args.mesher)
    _copy_scripts(scripts, case)
    if "0" in held:
        print(f"dsmcparcel case: rewrote the initial time {target / '0'} (--force)")
    if kept:
        restart = any(_is_time(name) or name.startswith("processor") for name in kept)
        print(f"dsmcparcel case: left as they were in {target}: {_listing(kept)} (from an earlier run"
              + ("; startFrom latestTime would continue from them: move them away to start from 0)"
                 if restart else ")"))
    print(
        f"dsmcparcel case: wrote {case} ({_cells(params)} cells, {params.parcels} parcels of "
        f"{params.diameter * 1e6:.1f} um, {params.particles_per_parcel:.4g} particles each, "
        f"v_t = {params.terminal_velocity:.4f} m/s)"
    )
    return 0


def _cells(params: RiserParameters) -> str:
    return f"{params.nx}x{params.ny}x{params.nz}" if params.nx > 1 else f"{params.ny}x{params.nz}"


def _is_case_entry(name: str) -> bool:
    """Part of a case or of its results (scripts such as a tutorial's Allrun are not)."""
    return (name in ("system", "constant", "postProcessing") or _is_time(name)
            or name.startswith("processor"))


def _scripts_source(preset: str) -> Path:
    """The preset's committed case directory in the checkout that DSMCPARCEL_DIR names."""
    try:
        return project_dir() / PRESET_DIRECTORIES[preset]
    except FoamError as error:
        raise SystemExit(f"dsmcparcel case: the preset's Allrun and Allclean are in the dsmcParcelFoam "
                         f"checkout, and {error}")


def _copy_scripts(source: Path, case: Path) -> None:
    """The preset's Allrun and Allclean, where the checkout has them and the case does not."""
    for name in ("Allrun", "Allclean"):
        script = source / name
        if script.is_file() and not (case / name).exists():
            shutil.copy2(script, case / name)


def _is_time(name: str) -> bool:
    try:
        float(name)
    except ValueError:
        return False
    return True


def _listing(names: list[str], shown: int = 5) -> str:
    more = len(names) - shown
    return ", ".join(names[:shown]) + (f" and {more} more" if more > 0 else "")
