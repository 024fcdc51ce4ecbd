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
Description
    Particle forces for the spinning cloud: OpenFOAM's own and the forces of
    Tanaka et al. (Eq. 3-7), and a packing stress for dense scenes.

\*---------------------------------------------------------------------------*/

#include "basicSpinningCloud.H"
#include "makeParcelForces.H"

#include "MorsiAlexanderDragForce.H"
#include "TotalPressureGradientForce.H"
#include "WeightForce.H"
#include "MagnusLiftForce.H"
#include "SaffmanLiftForce.H"
#include "ParticleStressForce.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeParcelForces(basicSpinningCloud);

makeParticleForceModelType(MorsiAlexanderDragForce, basicSpinningCloud);
makeParticleForceModelType(TotalPressureGradientForce, basicSpinningCloud);
makeParticleForceModelType(WeightForce, basicSpinningCloud);
makeParticleForceModelType(MagnusLiftForce, basicSpinningCloud);
makeParticleForceModelType(SaffmanLiftForce, basicSpinningCloud);
makeParticleForceModelType(ParticleStressForce, basicSpinningCloud);

// ************************************************************************* //
