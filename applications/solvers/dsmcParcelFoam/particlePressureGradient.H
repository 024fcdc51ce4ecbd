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

// The pressure gradient the parcels see in their step: that of the
// previous step's gas, with the driving gradient and the gas's weight.
// With a coupling filter the gradient of the filtered pressure: on a
// uniform periodic mesh the filter and the gradient commute, so the
// filtered gradient costs one filtered scalar
{
    addProfiling(gradpProf, "dsmcParcelFoam::gradp");

    if (!filterModel.active())
    {
        gradp = rhoc*(fvc::grad(p) + drivingGradient*flowDirection);
    }
    else
    {
        volScalarField pFiltered("pFiltered", p);
        filterModel.filter(pFiltered);
        gradp =
            rhoc*(fvc::grad(pFiltered) + drivingGradient*flowDirection);
    }
}
