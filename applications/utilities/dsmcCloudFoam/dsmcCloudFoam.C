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
-------------------------------------------------------------------------------
Application
    dsmcCloudFoam

Description
    Evolves a spinning particle cloud (basicSpinningCloud, the same cloud
    that dsmcParcelFoam couples to its gas) in a prescribed, frozen gas:
    one-way coupled, no gas solver.  For verification of the particle
    forces, torque and DSMC collisions against exact results.

    Gas: constant/gasProperties { rhoGas <kg/m3>; muGas <Pa s>; }, the
    velocity field 0/U (still, uniform or any shear), gravity constant/g.
    The real pressure gradient seen by the totalPressureGradient force is
    0/gradp [Pa/m] when present, otherwise the hydrostatic rhoGas g of a
    still gas.

    At the end it prints the wall time it took.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "basicSpinningCloud.H"
#include "CloudModelNames.H"
#include "clockTime.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Evolve a spinning particle cloud in a prescribed (frozen) gas"
    );

    argList::addOption("cloud", "name", "cloud name (default: cloud)");

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "readGravitationalAcceleration.H"

    const word cloudName(args.getOrDefault<word>("cloud", "cloud"));

    #include "createGasProperties.H"

    Info<< "Reading field U\n" << endl;
    volVectorField U
    (
        IOobject
        (
            "U",
            runTime.timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE    // frozen, but written so a restart finds it
        ),
        mesh
    );

    IOobject gradpIO
    (
        "gradp",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    );

    // Still gas: the real pressure is hydrostatic, grad(p) = rho g
    volVectorField gradp
    (
        gradpIO,
        mesh,
        dimensionedVector("gradp", dimPressure/dimLength, rhoGas.value()*g.value())
    );
    if (gradpIO.typeHeaderOk<volVectorField>(true))
    {
        gradp = volVectorField(gradpIO, mesh);
    }

    // A misspelt model name stops here, before the cloud is built
    CloudModelNames<basicSpinningCloud>(cloudName, rhoc, U, muc).check();

    Info<< "Constructing cloud " << cloudName << endl;
    basicSpinningCloud cloud(cloudName, rhoc, U, muc, g);

    clockTime wallClock;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        cloud.evolve();

        runTime.write();

        Info<< "ExecutionTime = " << runTime.elapsedCpuTime() << " s"
            << "  ClockTime = " << runTime.elapsedClockTime() << " s"
            << nl << endl;
    }

    Info<< "dsmcCloudFoam: wall time " << wallClock.elapsedTime() << " s for "
        << cloud.nParcels() << " parcels on this processor" << nl
        << "End\n" << endl;

    return 0;
}


// ************************************************************************* //
