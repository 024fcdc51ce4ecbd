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

// Eq. 16 of Tanaka et al.: void fraction from the parcels, alpha = nParticle
if (!alphapFilteredPtr.valid())
{
    const volScalarField theta(cloud.theta());

    voidFraction.update(theta.primitiveField());

    alphac = max(1.0 - theta, alphacMin);
    alphac.correctBoundaryConditions();
    alphap = 1.0 - alphac;
}
else
{
    // The gas sees the filtered solid fraction; the clipping (and its
    // count) is of what the gas sees
    const volScalarField theta(cloud.theta());
    volScalarField& alphapFiltered = alphapFilteredPtr();

    alphapFiltered.primitiveFieldRef() = theta.primitiveField();
    filterModel.filter(alphapFiltered);

    voidFraction.update(alphapFiltered.primitiveField());

    alphac = max(1.0 - alphapFiltered, alphacMin);
    alphac.correctBoundaryConditions();
    alphap = 1.0 - max(1.0 - theta, alphacMin);
}
