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
    Foam::NoTorque

Description
    No fluid torque: the spin changes only by collisions.  Inactive, so the
    parcel skips the torque step altogether.

\*---------------------------------------------------------------------------*/

#ifndef NoTorque_H
#define NoTorque_H

#include "ParticleTorqueModel.H"

namespace Foam
{

template<class CloudType>
class NoTorque
:
    public ParticleTorqueModel<CloudType>
{
public:

    typedef typename CloudType::parcelType parcelType;

    //- Runtime type information
    TypeName("none");

    NoTorque(const dictionary&, CloudType& owner)
    :
        ParticleTorqueModel<CloudType>(owner)
    {}

    NoTorque(const NoTorque<CloudType>& tm)
    :
        ParticleTorqueModel<CloudType>(tm)
    {}

    virtual autoPtr<ParticleTorqueModel<CloudType>> clone() const
    {
        return autoPtr<ParticleTorqueModel<CloudType>>
        (
            new NoTorque<CloudType>(*this)
        );
    }

    virtual ~NoTorque() = default;

    virtual bool active() const
    {
        return false;
    }

    virtual vector omegaNew
    (
        const parcelType&,
        const typename parcelType::trackingData&,
        const scalar,
        const vector& omega0
    ) const
    {
        return omega0;
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
