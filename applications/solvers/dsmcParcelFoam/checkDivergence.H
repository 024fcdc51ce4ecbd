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

// Stop on a diverging coupling (readCouplingLimits.H), before the write
{
    const scalar UcMax = gMax(mag(Uc.primitiveField())());
    const scalar G = drivingGradient.value();
    if
    (
        !(UcMax < maxGasVelocity)
     || !std::isfinite(G)
     || !std::isfinite(mag(parcelMomentum))
    )
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "the coupled solution diverged at time " << runTime.timeName()
            << " (deltaT " << runTime.deltaTValue() << " s, limited by "
            << deltaTLimit << "): the largest gas velocity is " << UcMax
            << " m/s, above maxGasVelocity " << maxGasVelocity
            << " m/s (system/controlDict; default 100 x superficialVelocity), "
            << "driving gradient " << G << ". Use adjustTimeStep yes, a "
            << "smaller deltaT or maxDeltaT, and the semiImplicit momentum "
            << "source (cloudProperties solution/sourceTerms/schemes/U)."
            << " Nothing was written at this time."
            << exit(FatalIOError);
    }
}
