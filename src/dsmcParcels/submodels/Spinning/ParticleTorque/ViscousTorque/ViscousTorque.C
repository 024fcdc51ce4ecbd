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

#include "ViscousTorque.H"
#include "fvcCurl.H"
#include "mathematicalConstants.H"

using Foam::constant::mathematical::pi;

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::ViscousTorque<CloudType>::switchReynolds()
{
    // 16 pi/Re = 6.45/sqrt(Re) + 32.1/Re  <=>  sqrt(Re) = (16 pi - 32.1)/6.45
    return sqr((16*pi - 32.1)/6.45);
}


template<class CloudType>
Foam::scalar Foam::ViscousTorque<CloudType>::CTRe(const scalar Rer)
{
    static const scalar Rer0 = switchReynolds();

    if (Rer <= Rer0)
    {
        return 16*pi;                       // Takagi (1977), Stokes limit
    }

    return 6.45*sqrt(Rer) + 32.1;           // Dennis et al. (1980)
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::ViscousTorque<CloudType>::ViscousTorque
(
    const dictionary& dict,
    CloudType& owner
)
:
    ParticleTorqueModel<CloudType>(dict, owner, typeName),
    curlUc_
    (
        "curlUc",
        this->coeffDict().template getOrDefault<word>("interpolation", "cell")
    )
{}


template<class CloudType>
Foam::ViscousTorque<CloudType>::ViscousTorque
(
    const ViscousTorque<CloudType>& tm
)
:
    ParticleTorqueModel<CloudType>(tm),
    curlUc_(tm.curlUc_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::ViscousTorque<CloudType>::cacheFields(const bool store)
{
    if (store)
    {
        const volVectorField& Uc = this->owner().U();
        curlUc_.acquire(this->owner().mesh(), [&Uc](){ return fvc::curl(Uc); });
    }
    else
    {
        curlUc_.release(this->owner().mesh());
    }
}


template<class CloudType>
Foam::vector Foam::ViscousTorque<CloudType>::omegaNew
(
    const parcelType& p,
    const typename parcelType::trackingData& td,
    const scalar dt,
    const vector& omega0
) const
{
    // Eq. 5: spin relative to the fluid rotation
    const vector omegaFluid =
        0.5*curlUc_.at(p);
    const vector omegaR = omega0 - omegaFluid;

    const scalar d = p.d();
    const scalar muc = td.muc();
    const scalar nuc = muc/td.rhoc();

    // Eq. 8 written as d(omega_R)/dt = -beta omega_R with
    // beta = C_T (rho/2)(d/2)^5 |omega_R|/I = (C_T Re_r) mu d^3/(16 I)
    const scalar Rer = mag(omegaR)*sqr(d)/(4*nuc);
    const scalar beta = CTRe(Rer)*muc*pow3(d)/(16*p.momentOfInertia());

    return omegaFluid + omegaR*exp(-beta*dt);
}


// ************************************************************************* //
