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
    Foam::TotalPressureGradientForce

Description
    Force of the gas pressure gradient on the particle volume, the first
    term of Eq. 3 of Tanaka et al.:

        F = -(pi/6) d^3 grad(p)

    with grad(p) the real (not kinematic) pressure gradient [Pa/m], read
    from a registered cell field (default name gradp) that the gas solver
    or the prescribed-gas runner provides, including the mean driving
    gradient of the periodic riser and the hydrostatic part, so that this
    force carries the buoyancy.  Coupled: its reaction goes to the gas
    with the drag and lift (dsmcParcelFoam writes Eq. 15's
    -eps grad(p) as -grad(p) plus this reaction), so the momentum the
    phases exchange through the pressure cancels exactly, cell by cell and
    at the same time level.

Usage
    particleForces { totalPressureGradient { gradp gradp; } }

\*---------------------------------------------------------------------------*/

#ifndef TotalPressureGradientForce_H
#define TotalPressureGradientForce_H

#include "ParticleForce.H"
#include "gasFieldAtParcel.H"
#include "volFields.H"

namespace Foam
{

template<class CloudType>
class TotalPressureGradientForce
:
    public ParticleForce<CloudType>
{
    // Private data

        //- The force's own dictionary (empty when given as a bare keyword)
        const dictionary coeffsDict_;

        //- Name of the pressure-gradient field [Pa/m]
        const word gradpName_;

        //- It at the parcels while cached
        gasFieldAtParcel<vector> gradpAtParcel_;

public:

    //- Runtime type information
    TypeName("totalPressureGradient");


    // Constructors

        TotalPressureGradientForce
        (
            CloudType& owner,
            const fvMesh& mesh,
            const dictionary& dict
        );

        TotalPressureGradientForce(const TotalPressureGradientForce<CloudType>& pf);

        virtual autoPtr<ParticleForce<CloudType>> clone() const
        {
            return autoPtr<ParticleForce<CloudType>>
            (
                new TotalPressureGradientForce<CloudType>(*this)
            );
        }

    virtual ~TotalPressureGradientForce() = default;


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
    #include "TotalPressureGradientForce.C"
#endif

#endif

// ************************************************************************* //
