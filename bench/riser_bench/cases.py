"""The benchmark's cases: Tanaka et al.'s riser for dsmcParcelFoam at a fixed step,
and its MPPICFoam twin (same mesh, same parcels, matching dictionaries)."""

from __future__ import annotations

import argparse
import dataclasses
import shutil
from pathlib import Path

from dsmcparcel.foamdicts import write_dict, write_vol_field
from dsmcparcel.riser import RiserParameters

__all__ = ["DT", "PROFILING", "SAME_FORCES", "fix_time_step", "riser_params", "write_mppic_case"]

DT = 2e-4
SAME_FORCES = ("MorsiAlexanderDrag", "totalPressureGradient", "weight")
PROFILING = {"active": True, "cpuInfo": False, "memInfo": False, "sysInfo": False}


def riser_params(args: argparse.Namespace, **changes) -> RiserParameters:
    n_steps = args.warmup + args.steps + 1
    end = round(n_steps * DT, 10)
    base = dict(ny=args.ny, nz=args.nz, parcels=args.parcels, delta_t=DT, end_time=end,
                write_interval=end, forces=SAME_FORCES, torque_model="none",
                collision_model="none")
    base.update(changes)
    params = RiserParameters(**base)
    # Start at the steady slip (particles at the gas velocity minus v_t):
    # MPPICFoam's fixed jump carries the mixture weight but, unlike
    # dsmcParcelFoam, does not hold the superficial velocity, so a start
    # from rest would slow its gas to the momentum balance (0.25 m/s)
    gas = params.superficial_velocity / (1 - params.solid_fraction)
    return dataclasses.replace(params, mean_particle_velocity=gas - params.terminal_velocity)


def fix_time_step(case: Path, cloud_max_co: float | None = None) -> None:
    from foamlib import FoamFile

    with FoamFile(case / "system" / "controlDict") as cd:
        cd["startFrom"] = "startTime"  # every repeat from the start (the template resumes from latestTime)
        cd["adjustTimeStep"] = False
        cd["deltaT"] = DT
        cd["profiling"] = PROFILING
    if cloud_max_co is not None:
        with FoamFile(case / "constant" / "cloudProperties") as cp:
            cp["solution", "maxCo"] = cloud_max_co


def write_mppic_case(source: Path, case: Path, params: RiserParameters, max_co: float = 0.3) -> None:
    """The MPPICFoam twin of a dsmcParcelFoam riser case: same mesh, same
    parcels (the lagrangian files with their header class changed, an
    UCorrect field added and the spin dropped), matching dictionaries."""
    if case.exists():
        shutil.rmtree(case)
    (case / "constant").mkdir(parents=True)
    shutil.copytree(source / "constant" / "polyMesh", case / "constant" / "polyMesh")
    shutil.copytree(source / "system", case / "system")
    cloud = case / "0" / "lagrangian" / "kinematicCloud"
    shutil.copytree(source / "0" / "lagrangian" / "cloud", cloud)
    for name in ("omega", "positions"):
        (cloud / name).unlink(missing_ok=True)
    # coordinates: foamFormatConvert wrote it as Cloud<passiveParticle>,
    # which any cloud reads (the base particle's data only)
    (cloud / "UCorrect").write_text(
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class vectorField;\n"
        '    location "0/lagrangian/kinematicCloud";\n    object UCorrect;\n}\n\n'
        f"{params.parcels}{{(0 0 0)}}\n"
    )
    uniform = case / "0" / "uniform" / "lagrangian" / "kinematicCloud"
    uniform.mkdir(parents=True)
    text = (source / "0" / "uniform" / "lagrangian" / "cloud" / "cloudProperties").read_text()
    (uniform / "cloudProperties").write_text(text.replace("lagrangian/cloud", "lagrangian/kinematicCloud"))
    shutil.copy(source / "constant" / "g", case / "constant" / "g")

    n_steps = round(params.end_time / DT)
    write_dict(case / "system" / "controlDict", {
        "application": "MPPICFoam", "startFrom": "startTime", "startTime": 0, "stopAt": "endTime",
        "endTime": params.end_time, "deltaT": DT, "writeControl": "timeStep", "writeInterval": n_steps,
        "purgeWrite": 0, "writeFormat": "binary", "writePrecision": 12, "writeCompression": False,
        "timeFormat": "general", "timePrecision": 8, "runTimeModifiable": False,
        "adjustTimeStep": False, "maxCo": 1, "profiling": PROFILING,
    })
    write_dict(case / "system" / "fvSchemes", {
        "ddtSchemes": {"default": "Euler"},
        "gradSchemes": {"default": ("Gauss", "linear")},
        "divSchemes": {
            "default": "none",
            "div(alphaPhi.air,U.air)": ("Gauss", "limitedLinearV", 1),
            "div(((alpha.air*nuEff.air)*dev2(T(grad(U.air)))))": ("Gauss", "linear"),
        },
        "laplacianSchemes": {"default": ("Gauss", "linear", "corrected")},
        "interpolationSchemes": {"default": "linear"},
        "snGradSchemes": {"default": "corrected"},
    })
    smooth = {"solver": "smoothSolver", "smoother": "symGaussSeidel", "tolerance": 1e-9, "relTol": 0}
    write_dict(case / "system" / "fvSolution", {
        "solvers": {  # names with a dot written out in full (no $U.air)
            "p": {"solver": "GAMG", "smoother": "DIC", "tolerance": 1e-9, "relTol": 0.01},
            "pFinal": {"solver": "GAMG", "smoother": "DIC", "tolerance": 1e-7, "relTol": 0},  # as the template
            "U.air": smooth, "U.airFinal": smooth,
        },
        "PIMPLE": {"nOuterCorrectors": 1, "nCorrectors": 2, "nNonOrthogonalCorrectors": 0,
                   "momentumPredictor": True, "pRefCell": 0, "pRefValue": 0},
        "relaxationFactors": {},
    })
    write_dict(case / "constant" / "transportProperties", {
        "continuousPhase": "air", "rho.air": params.gas_density, "transportModel": "Newtonian",
        "nu": params.gas_viscosity / params.gas_density,
    })
    write_dict(case / "constant" / "turbulenceProperties.air", {"simulationType": "laminar"})
    write_dict(case / "constant" / "kinematicCloudProperties", {
        "solution": {
            "active": True, "coupled": True, "transient": True, "cellValueSourceCorrection": False,
            "maxCo": max_co, "averagingMethod": "basic",
            "interpolationSchemes": {"rho.air": "cell", "U.air": "cell", "mu.air": "cell", "DUcDt": "cell"},
            "integrationSchemes": {"U": "analytical"},
            "sourceTerms": {"schemes": {"U": ("semiImplicit", 1)}},
        },
        "constantProperties": {"parcelTypeId": 0, "rhoMin": 1e-15, "minParcelMass": 1e-30,
                               "rho0": params.particle_density, "alphaMax": 0.64},
        "subModels": {
            "particleForces": {"sphereDrag": None, "pressureGradient": {"U": "U.air"}, "gravity": None},
            "injectionModels": {}, "dispersionModel": "none", "patchInteractionModel": "none",
            "heatTransferModel": "none", "surfaceFilmModel": "none", "packingModel": "none",
            "dampingModel": "none", "isotropyModel": "none", "stochasticCollisionModel": "none",
            "radiation": False,
        },
        "cloudFunctions": {},
    })

    # Kinematic pressure jump across the z cyclic carrying the weight of the
    # mixture (the owner patch "bottom" sees p[top] - jump below it)
    alpha = params.solid_fraction
    dpdz = -9.81 * (1 + alpha * params.particle_density / params.gas_density)
    cyclic = {"type": "cyclic"}
    p_bc = {"left": cyclic, "right": cyclic, "frontAndBack": {"type": "empty"},
            "bottom": {"type": "fixedJump", "patchType": "cyclic", "jump": ("uniform", dpdz * params.height),
                       "value": 0},
            "top": {"type": "fixedJump", "patchType": "cyclic", "value": 0}}
    u_bc = {name: cyclic for name in ("left", "right", "bottom", "top")} | {"frontAndBack": {"type": "empty"}}
    u0 = params.superficial_velocity / (1 - alpha)
    write_vol_field(case / "0" / "p", 0, (0, 2, -2, 0, 0, 0, 0), p_bc)
    write_vol_field(case / "0" / "U.air", [0, 0, u0], (0, 1, -1, 0, 0, 0, 0), u_bc)
