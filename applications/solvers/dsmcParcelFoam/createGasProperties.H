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

// Gas properties of constant/gasProperties (Table 1 of Tanaka et al.: air at room
// conditions) and the uniform gas fields rhoc, muc, shared by dsmcParcelFoam
// and dsmcCloudFoam (which includes it from here, Make/options):
//   rhoGas  [kg/m3]    muGas  [Pa s]    both positive
IOdictionary gasProperties
(
    IOobject
    (
        "gasProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ_IF_MODIFIED,
        IOobject::NO_WRITE
    )
);

const dimensionedScalar rhoGas("rhoGas", dimDensity, gasProperties);
const dimensionedScalar muGas("muGas", dimDynamicViscosity, gasProperties);

if (rhoGas.value() <= 0)
{
    FatalIOErrorInFunction(gasProperties)
        << "rhoGas must be positive, not " << rhoGas.value()
        << exit(FatalIOError);
}
if (muGas.value() <= 0)
{
    FatalIOErrorInFunction(gasProperties)
        << "muGas must be positive, not " << muGas.value()
        << exit(FatalIOError);
}

// Uniform gas density and viscosity fields for the cloud (registered as
// rho and mu, the names in the cloud's interpolationSchemes)
volScalarField rhoc
(
    IOobject("rho", runTime.timeName(), mesh),
    mesh,
    rhoGas
);

volScalarField muc
(
    IOobject("mu", runTime.timeName(), mesh),
    mesh,
    muGas
);
