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

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class ParcelType>
inline Foam::SpinningParcel<ParcelType>::SpinningParcel
(
    const polyMesh& mesh,
    const barycentric& coordinates,
    const label celli,
    const label tetFacei,
    const label tetPti
)
:
    ParcelType(mesh, coordinates, celli, tetFacei, tetPti),
    omega_(Zero)
{}


template<class ParcelType>
inline Foam::SpinningParcel<ParcelType>::SpinningParcel
(
    const polyMesh& mesh,
    const vector& position,
    const label celli
)
:
    ParcelType(mesh, position, celli),
    omega_(Zero)
{}


// * * * * * * * * * * * * *  Protected Member Functions * * * * * * * * * * * //

template<class ParcelType>
inline void Foam::SpinningParcel<ParcelType>::constrainToSolved
(
    const Vector<label>& dirs,
    vector& d
)
{
    for (direction cmpt = 0; cmpt < vector::nComponents; ++cmpt)
    {
        if (dirs[cmpt] == -1)
        {
            d[cmpt] = 0.0;
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class ParcelType>
inline const Foam::vector& Foam::SpinningParcel<ParcelType>::omega() const
{
    return omega_;
}


template<class ParcelType>
inline Foam::vector& Foam::SpinningParcel<ParcelType>::omega()
{
    return omega_;
}


template<class ParcelType>
inline Foam::scalar Foam::SpinningParcel<ParcelType>::momentOfInertia() const
{
    return 0.1*this->mass()*sqr(this->d());
}


template<class ParcelType>
template<class TrackCloudType>
inline void Foam::SpinningParcel<ParcelType>::setCellValues
(
    TrackCloudType& cloud,
    trackingData& td
)
{
    const gasCellValues& gas = cloud.gasCells();

    if (!gas.direct())
    {
        ParcelType::setCellValues(cloud, td);
        return;
    }

    // As KinematicParcel::setCellValues with interpolationCell
    const label celli = this->cell();

    td.rhoc() = gas.rho(celli);

    if (td.rhoc() < cloud.constProps().rhoMin())
    {
        if (ParcelType::debug)
        {
            WarningInFunction
                << "Limiting observed density in cell " << celli
                << " to " << cloud.constProps().rhoMin() <<  nl << endl;
        }

        td.rhoc() = cloud.constProps().rhoMin();
    }

    td.Uc() = gas.U(celli);

    td.muc() = gas.mu(celli);
}


// ************************************************************************* //
