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
    Foam::MorsiAlexanderDragForce

Description
    Drag on a single sphere with the standard drag curve of Morsi and
    Alexander (1972), the first term of Eq. 4 of Tanaka et al.:

        F_D = 1/2 rho_f |u_R| A C_D u_R,   C_D = a1 + a2/Re + a3/Re^2

    with the eight Reynolds-number ranges of the correlation (the last range
    is used above Re = 5e4).  Implicit (Sp) in the parcel velocity, so the
    analytical integration scheme relaxes to the terminal velocity without
    overshoot whatever the time step.

Usage
    particleForces { MorsiAlexanderDrag; }

\*---------------------------------------------------------------------------*/

#ifndef MorsiAlexanderDragForce_H
#define MorsiAlexanderDragForce_H

#include "ParticleForce.H"

namespace Foam
{

template<class CloudType>
class MorsiAlexanderDragForce
:
    public ParticleForce<CloudType>
{
public:

    //- Runtime type information
    TypeName("MorsiAlexanderDrag");

    //- C_D Re for a particle Reynolds number Re (finite as Re -> 0)
    static scalar CdRe(const scalar Re);


    // Constructors

        MorsiAlexanderDragForce
        (
            CloudType& owner,
            const fvMesh& mesh,
            const dictionary& dict
        );

        MorsiAlexanderDragForce(const MorsiAlexanderDragForce<CloudType>& df);

        virtual autoPtr<ParticleForce<CloudType>> clone() const
        {
            return autoPtr<ParticleForce<CloudType>>
            (
                new MorsiAlexanderDragForce<CloudType>(*this)
            );
        }

    virtual ~MorsiAlexanderDragForce() = default;


    // Member Functions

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
    #include "MorsiAlexanderDragForce.C"
#endif

#endif

// ************************************************************************* //
