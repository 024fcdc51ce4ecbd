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

// Further pressure correctors until the driving gradient settles
// (drivingGradientCorrectors: drivingGradientTolerance, maxExtraCorrectors)
for (label extra = 0; drivingCorrectors.extraCorrectorNeeded(extra); ++extra)
{
    const bool finalCorrector = drivingCorrectors.finalExtraCorrector(extra);
    #include "pEqn.H"
    drivingCorrectors.countExtra();
}
