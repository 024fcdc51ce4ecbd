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

#include "TotalPressureGradientForce.H"
#include "mathematicalConstants.H"
#include "particleForceCoeffs.H"

using Foam::constant::mathematical::pi;

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::TotalPressureGradientForce<CloudType>::TotalPressureGradientForce
(
    CloudType& owner,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    ParticleForce<CloudType>(owner, mesh, dict, typeName, false),
    coeffsDict_(particleForceCoeffs(dict, typeName, {"gradp"})),
    gradpName_(coeffsDict_.template getOrDefault<word>("gradp", "gradp")),
    gradpAtParcel_()
{}


template<class CloudType>
Foam::TotalPressureGradientForce<CloudType>::TotalPressureGradientForce
(
    const TotalPressureGradientForce<CloudType>& pf
)
:
    ParticleForce<CloudType>(pf),
    coeffsDict_(pf.coeffsDict_),
    gradpName_(pf.gradpName_),
    gradpAtParcel_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::TotalPressureGradientForce<CloudType>::cacheFields(const bool store)
{
    if (store)
    {
        const volVectorField* gradpPtr =
            this->mesh().template findObject<volVectorField>(gradpName_);

        if (!gradpPtr)
        {
            FatalIOErrorInFunction(coeffsDict_)
                << "The " << typeName << " force needs the pressure-gradient "
                << "field '" << gradpName_ << "' (keyword gradp), which the "
                << "solver has not registered" << exit(FatalIOError);
        }

        gradpAtParcel_.set
        (
            interpolation<vector>::New
            (
                this->owner().solution().interpolationSchemes(),
                *gradpPtr
            )
        );
    }
    else
    {
        gradpAtParcel_.clear();
    }
}


template<class CloudType>
Foam::forceSuSp Foam::TotalPressureGradientForce<CloudType>::calcCoupled
(
    const typename CloudType::parcelType& p,
    const typename CloudType::parcelType::trackingData& td,
    const scalar dt,
    const scalar mass,
    const scalar Re,
    const scalar muc
) const
{
    // Eq. 3, first term
    const vector gradp = gradpAtParcel_.at(p);

    return forceSuSp(-(pi/6)*pow3(p.d())*gradp, 0);
}


// ************************************************************************* //
