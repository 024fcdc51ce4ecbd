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

#include "MorsiAlexanderDragForce.H"

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::MorsiAlexanderDragForce<CloudType>::CdRe(const scalar Re)
{
    // Morsi & Alexander (1972), Table 1: upper Re of each range, a1, a2, a3
    static const scalar table[8][4] =
    {
        {0.1,    0,      24,        0},
        {1,      3.69,   22.73,     0.0903},
        {10,     1.222,  29.1667,  -3.8889},
        {100,    0.6167, 46.5,     -116.67},
        {1000,   0.3644, 98.33,    -2778},
        {5000,   0.357,  148.62,   -47500},
        {10000,  0.46,  -490.546,   578700},
        {GREAT,  0.5191,-1662.5,    5416700}
    };

    label i = 0;
    while (Re > table[i][0] && i < 7)
    {
        ++i;
    }

    const scalar* a = table[i];

    // C_D Re = a1 Re + a2 + a3/Re; a3 = 0 in the Stokes range keeps Re -> 0
    // finite
    return a[1]*Re + a[2] + (a[3] != 0 ? a[3]/Re : 0);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::MorsiAlexanderDragForce<CloudType>::MorsiAlexanderDragForce
(
    CloudType& owner,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    ParticleForce<CloudType>(owner, mesh, dict, typeName, false)
{}


template<class CloudType>
Foam::MorsiAlexanderDragForce<CloudType>::MorsiAlexanderDragForce
(
    const MorsiAlexanderDragForce<CloudType>& df
)
:
    ParticleForce<CloudType>(df)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::forceSuSp Foam::MorsiAlexanderDragForce<CloudType>::calcCoupled
(
    const typename CloudType::parcelType& p,
    const typename CloudType::parcelType::trackingData& td,
    const scalar dt,
    const scalar mass,
    const scalar Re,
    const scalar muc
) const
{
    // Eq. 4, drag: 1/2 rho |u_R| A C_D = (3/4) mu C_D Re m/(rho_p d^2)
    forceSuSp value(Zero);
    value.Sp() = mass*0.75*muc*CdRe(Re)/(p.rho()*sqr(p.d()));
    return value;
}


// ************************************************************************* //
