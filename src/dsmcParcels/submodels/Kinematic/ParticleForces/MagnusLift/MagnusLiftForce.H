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
    Foam::MagnusLiftForce

Description
    Magnus lift on a spinning particle, the second term of Eq. 4 of Tanaka et al.
    with Eq. 5-6:

        F_M = 1/2 rho_f |u_R| A C_L (u_R x omega_R)/|omega_R|
        omega_R = omega - 1/2 curl(u)
        C_L = min(0.5, 0.25 d |omega_R|/|u_R|)

    Explicit (Su), coupled to the gas (part of F_f in Eq. 17).

Usage
    particleForces { MagnusLift { interpolation cell; } }

\*---------------------------------------------------------------------------*/

#ifndef MagnusLiftForce_H
#define MagnusLiftForce_H

#include "ParticleForce.H"
#include "cachedGasField.H"
#include "volFields.H"

namespace Foam
{

template<class CloudType>
class MagnusLiftForce
:
    public ParticleForce<CloudType>
{
    // Private data

        //- Gas vorticity curl(U), shared with the viscous torque
        mutable cachedGasField<vector> curlUc_;

public:

    //- Runtime type information
    TypeName("MagnusLift");


    // Constructors

        MagnusLiftForce
        (
            CloudType& owner,
            const fvMesh& mesh,
            const dictionary& dict
        );

        MagnusLiftForce(const MagnusLiftForce<CloudType>& pf);

        virtual autoPtr<ParticleForce<CloudType>> clone() const
        {
            return autoPtr<ParticleForce<CloudType>>
            (
                new MagnusLiftForce<CloudType>(*this)
            );
        }

    virtual ~MagnusLiftForce() = default;


    // Member Functions

        virtual void cacheFields(const bool store);

        virtual forceSuSp calcCoupled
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
    #include "MagnusLiftForce.C"
#endif

#endif

// ************************************************************************* //
