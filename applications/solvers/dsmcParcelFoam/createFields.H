/*---------------------------------------------------------------------------*\
  dsmcParcelFoam: gas-solid flows with particle clusters (OpenFOAM v1912)
-------------------------------------------------------------------------------
License
    Copyright (C) 2026 the dsmcParcelFoam developers.  Built on OpenFOAM
    (Copyright (C) 2011-2019 OpenFOAM Foundation, 2015-2019 OpenCFD Ltd.);
    where a file follows OpenFOAM's code, its Description says which.

    This file is part of dsmcParcelFoam.  dsmcParcelFoam is free software:
    you can redistribute it and/or modify it under the terms of the GNU
    General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.
    It is distributed WITHOUT ANY WARRANTY; see the GNU General Public
    License in the LICENSE file.
\*---------------------------------------------------------------------------*/

// Gas properties (Table 1 of Tanaka et al.) and the riser's driving conditions
#include "createGasProperties.H"

// Constant superficial gas velocity along -g (Sec. 3.1 of Tanaka et al.)
if (!gasProperties.found("superficialVelocity"))
{
    FatalIOErrorInFunction(gasProperties)
        << "Missing keyword superficialVelocity [m/s]: the mean of "
        << "alphac*U along the vertical that the driving pressure gradient "
        << "holds" << exit(FatalIOError);
}
const scalar superficialVelocity
(
    gasProperties.get<scalar>("superficialVelocity")
);
if (!(superficialVelocity > 0))
{
    FatalIOErrorInFunction(gasProperties)
        << "superficialVelocity must be positive, not " << superficialVelocity
        << exit(FatalIOError);
}

// Smallest void fraction the gas equations accept (random close packing
// of spheres is 0.64 solid fraction)
const scalar alphacMin(gasProperties.getOrDefault<scalar>("alphacMin", 0.36));
if (!(alphacMin > 0 && alphacMin < 1))
{
    FatalIOErrorInFunction(gasProperties)
        << "alphacMin must be in (0, 1), not " << alphacMin
        << exit(FatalIOError);
}
voidFractionClipping voidFraction(alphacMin);

// The coupling's filter (gasProperties couplingFilter; none: Eq. 16-17 of
// Tanaka et al. as written).  Read before any field, so that bad input
// stops the run before anything is written.
autoPtr<couplingFilter> couplingFilterPtr
(
    couplingFilter::New(mesh, gasProperties)
);
couplingFilter& filterModel = couplingFilterPtr();

const vector flowDirection(-g.value()/max(mag(g.value()), VSMALL));
if (mag(g.value()) < VSMALL)
{
    FatalErrorInFunction
        << "Gravity (constant/g) must be set: it defines the vertical"
        << exit(FatalError);
}

Info<< "Reading field p (kinematic, periodic part)\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField Uc
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

surfaceScalarField phic
(
    IOobject("phi", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    fvc::flux(Uc)
);

// Kinematic mean driving pressure gradient along the flow direction [m/s2]
uniformDimensionedScalarField drivingGradient
(
    IOobject
    (
        "drivingGradient",
        runTime.timeName(),
        "uniform",
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    dimensionedScalar("drivingGradient", dimVelocity/dimTime, -mag(g.value()))
);

// Real pressure gradient seen by the particles [Pa/m] (Eq. 3): periodic
// part plus the mean driving gradient
volVectorField gradp
(
    IOobject("gradp", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    rhoc*(fvc::grad(p) + drivingGradient*flowDirection)
);

// With a coupling filter the parcels see the filtered gas velocity, and
// the forces take what they interpolate from it (its curl for the lift and
// the torque, its gradient for the Saffman lift)
autoPtr<volVectorField> UFilteredPtr;
if (filterModel.active())
{
    UFilteredPtr.reset
    (
        new volVectorField
        (
            IOobject
            (
                "UFiltered",
                runTime.timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::AUTO_WRITE
            ),
            Uc
        )
    );
    filterModel.filter(UFilteredPtr());
}
const volVectorField& Uparcels = UFilteredPtr.valid() ? UFilteredPtr() : Uc;

// The coupling filter's implicit drag coefficient of the step [kg], from
// filterMomentumSource.H to returnDragMomentum.H
scalarField filteredUCoeff;

const word cloudName(args.getOrDefault<word>("cloud", "cloud"));

// A misspelt model name stops here, before the cloud is built
CloudModelNames<basicSpinningCloud>(cloudName, rhoc, Uc, muc).check();

Info<< "Constructing cloud " << cloudName << endl;
basicSpinningCloud cloud(cloudName, rhoc, Uparcels, muc, g);
if
(
    UFilteredPtr.valid()
 && !cloud.solution().interpolationSchemes().found(Uparcels.name())
)
{
    FatalIOErrorInFunction(cloud.solution().interpolationSchemes())
        << "With a coupling filter the parcels see the filtered gas velocity "
        << Uparcels.name() << ": give it an interpolation scheme, keyword "
        << Uparcels.name() << " (as U's, e.g. cell)" << exit(FatalIOError);
}

// Void fraction, Eq. 16
volScalarField alphac
(
    IOobject("alphac", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar(dimless, Zero),
    zeroGradientFvPatchScalarField::typeName
);

volScalarField alphap
(
    IOobject("alphap", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar(dimless, Zero),
    zeroGradientFvPatchScalarField::typeName
);

// With a coupling filter: the filtered solid fraction the gas sees
// (alphac = 1 - alphapFiltered, clipped at alphacMin); alphap stays the
// particles' own, unfiltered Eq. 16 distribution
autoPtr<volScalarField> alphapFilteredPtr;
if (filterModel.active())
{
    alphapFilteredPtr.reset
    (
        new volScalarField
        (
            IOobject
            (
                "alphapFiltered",
                runTime.timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::AUTO_WRITE
            ),
            mesh,
            dimensionedScalar(dimless, Zero),
            zeroGradientFvPatchScalarField::typeName
        )
    );
}

// Cell-averaged particle velocity (written for post-processing)
volVectorField Up
(
    IOobject("Up", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedVector(dimVelocity, Zero),
    zeroGradientFvPatchVectorField::typeName
);

#include "updateVoidFraction.H"
voidFraction.resetCounts();

// Register the old-time void fraction now: the first step changes alphac
// (after the cloud moves) before ddt(alphac) asks for its old value, which
// would otherwise be a copy of the new one (no ddt of alphac in the first
// step, and a restart that does not continue the run it restarts)
alphac.oldTime();

// fvc::reconstruct with the cells' face geometry computed once
const staticReconstruct reconstructFlux(mesh);

surfaceScalarField alphacf("alphacf", fvc::interpolate(alphac));
surfaceScalarField alphaPhic("alphaPhic", alphacf*phic);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());
