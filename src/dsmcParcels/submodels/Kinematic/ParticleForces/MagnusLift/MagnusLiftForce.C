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

#include "MagnusLiftForce.H"
#include "fvcCurl.H"
#include "mathematicalConstants.H"
#include "particleForceCoeffs.H"

using Foam::constant::mathematical::pi;

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::MagnusLiftForce<CloudType>::MagnusLiftForce
(
    CloudType& owner,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    ParticleForce<CloudType>(owner, mesh, dict, typeName, false),
    curlUc_
    (
        "curlUc",
        particleForceCoeffs(dict, typeName, {"interpolation"})
            .template getOrDefault<word>("interpolation", "cell")
    )
{}


template<class CloudType>
Foam::MagnusLiftForce<CloudType>::MagnusLiftForce
(
    const MagnusLiftForce<CloudType>& pf
)
:
    ParticleForce<CloudType>(pf),
    curlUc_(pf.curlUc_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::MagnusLiftForce<CloudType>::cacheFields(const bool store)
{
    if (store)
    {
        const volVectorField& Uc = this->owner().U();
        curlUc_.acquire(this->mesh(), [&Uc](){ return fvc::curl(Uc); });
    }
    else
    {
        curlUc_.release(this->mesh());
    }
}


template<class CloudType>
inline Foam::forceSuSp Foam::MagnusLiftForce<CloudType>::calcCoupled
(
    const typename CloudType::parcelType& p,
    const typename CloudType::parcelType::trackingData& td,
    const scalar dt,
    const scalar mass,
    const scalar Re,
    const scalar muc
) const
{
    // Eq. 5
    const vector omegaR =
        p.omega()
      - 0.5*curlUc_.at(p);
    const scalar magOmegaR = mag(omegaR);

    const vector uR = td.Uc() - p.U();
    const scalar magUR = mag(uR);

    if (magOmegaR < VSMALL || magUR < VSMALL)
    {
        return forceSuSp(Zero, 0);
    }

    // Eq. 4 and 6: 1/2 rho |u_R| A C_L (u_R x omega_R)/|omega_R| with
    // C_L/|omega_R| = min(0.5/|omega_R|, 0.25 d/|u_R|)
    const scalar A = 0.25*pi*sqr(p.d());
    const scalar CLbyOmega = min(0.5/magOmegaR, 0.25*p.d()/magUR);

    return forceSuSp(0.5*td.rhoc()*magUR*A*CLbyOmega*(uR ^ omegaR), 0);
}


// ************************************************************************* //
