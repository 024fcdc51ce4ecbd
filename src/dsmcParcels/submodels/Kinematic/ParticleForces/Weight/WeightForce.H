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
Class
    Foam::WeightForce

Description
    Weight of the particle, the last term of Eq. 3 of Tanaka et al.: F = m g.
    Unlike OpenFOAM's gravity force it has no buoyancy factor
    (1 - rho_f/rho_p): buoyancy comes from totalPressureGradient, which
    sees the hydrostatic part of the real pressure.

Usage
    particleForces { weight; }

\*---------------------------------------------------------------------------*/

#ifndef WeightForce_H
#define WeightForce_H

#include "ParticleForce.H"
#include "cachedGasField.H"
#include "volFields.H"

namespace Foam
{

template<class CloudType>
class WeightForce
:
    public ParticleForce<CloudType>
{


public:

    //- Runtime type information
    TypeName("weight");


    // Constructors

        WeightForce
        (
            CloudType& owner,
            const fvMesh& mesh,
            const dictionary& dict
        );

        WeightForce(const WeightForce<CloudType>& pf);

        virtual autoPtr<ParticleForce<CloudType>> clone() const
        {
            return autoPtr<ParticleForce<CloudType>>
            (
                new WeightForce<CloudType>(*this)
            );
        }

    virtual ~WeightForce() = default;


    // Member Functions

        virtual forceSuSp calcNonCoupled
        (
            const typename CloudType::parcelType& p,
            const typename CloudType::parcelType::trackingData& td,
            const scalar dt,
            const scalar mass,
            const scalar Re,
            const scalar muc
        ) const;
};

} // End namespace Foam

#ifdef NoRepository
    #include "WeightForce.C"
#endif

#endif

// ************************************************************************* //
