/*---------------------------------------------------------------------------*\
  dsmcParcelFoam: gas-solid flows with particle clusters (OpenFOAM v1912)
-------------------------------------------------------------------------------
License
    Copyright (C) 2026 the dsmcParcelFoam developers.

    This file is part of dsmcParcelFoam.  dsmcParcelFoam is free software:
    you can redistribute it and/or modify it under the terms of the GNU
    General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.
    It is distributed WITHOUT ANY WARRANTY; see the GNU General Public
    License in the LICENSE file.
-------------------------------------------------------------------------------
Description
    The particle forces of this library, listed once.  The same list makes
    them run-time selectable for a cloud (makeLibraryParticleForces) and
    gives each its direct call in ParcelForceList, so a force added to the
    library is added here, and is then both.

      - MorsiAlexanderDrag, totalPressureGradient, MagnusLift, SaffmanLift
        and weight: the forces of Tanaka et al. (Eq. 3-7);
      - particleStress: a packing stress for dense scenes.

    forAllLibraryParticleForces(op, CloudType) expands to op(Force,
    CloudType) for each force class template Force.

\*---------------------------------------------------------------------------*/

#ifndef libraryParticleForces_H
#define libraryParticleForces_H

#include "MorsiAlexanderDragForce.H"
#include "TotalPressureGradientForce.H"
#include "MagnusLiftForce.H"
#include "SaffmanLiftForce.H"
#include "WeightForce.H"
#include "ParticleStressForce.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define forAllLibraryParticleForces(op, CloudType)                            \
    op(MorsiAlexanderDragForce, CloudType)                                    \
    op(TotalPressureGradientForce, CloudType)                                 \
    op(MagnusLiftForce, CloudType)                                            \
    op(SaffmanLiftForce, CloudType)                                           \
    op(WeightForce, CloudType)                                                \
    op(ParticleStressForce, CloudType)


//- Make every force of the library selectable for CloudType (at namespace
//  scope, as makeParticleForceModelType)
#define makeLibraryParticleForces(CloudType)                                  \
    forAllLibraryParticleForces(makeParticleForceModelType, CloudType)


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
