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

// Stop before any output on a case that cannot run (bad input);
// the mesh's periodicity is checked before the fields (checkPeriodicMesh.H)
{
    // Mean solid fraction below random close packing
    const scalar meanSolidFraction =
        gSum(cloud.theta()().primitiveField()*mesh.V().field())
       /gSum(mesh.V().field());
    if (meanSolidFraction >= 0.64)
    {
        FatalErrorInFunction
            << "Mean solid fraction " << meanSolidFraction << " of cloud "
            << cloud.name() << " is at or above random close packing (0.64)"
            << exit(FatalError);
    }
    Info<< "Mean solid fraction " << meanSolidFraction << nl << endl;

    // Something must be written
    const scalar endTime = runTime.endTime().value();
    const scalar startTime = runTime.startTime().value();
    const dictionary& cd = runTime.controlDict();
    const word writeControl(cd.getOrDefault<word>("writeControl", "timeStep"));
    const scalar writeInterval(cd.get<scalar>("writeInterval"));
    if (endTime <= startTime)
    {
        FatalIOErrorInFunction(cd)
            << "endTime " << endTime << " is not after startTime "
            << startTime << ": nothing would be computed or written"
            << exit(FatalIOError);
    }
    if (writeInterval <= 0)
    {
        FatalIOErrorInFunction(cd)
            << "writeInterval must be positive, not " << writeInterval
            << exit(FatalIOError);
    }
    if
    (
        (writeControl == "runTime" || writeControl == "adjustable" || writeControl == "adjustableRunTime")
     && writeInterval > endTime - startTime + SMALL
    )
    {
        FatalIOErrorInFunction(cd)
            << "writeInterval " << writeInterval << " is longer than the run ("
            << endTime - startTime << " s): nothing would be written"
            << exit(FatalIOError);
    }
}
