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
    Foam::SaffmanLiftForce

Description
    Saffman (1965) lift due to the gas velocity gradient, Eq. 7 of Tanaka et al.,
    horizontal component only:

        F_LGy = 1.62 u_Rz d^2 sqrt(rho_f mu) (du_Rz/dy)/sqrt(|du_Rz/dy|)

    z is the vertical (against gravity), y the horizontal direction of the
    flow plane.  Explicit (Su), coupled to the gas.

Usage
    particleForces
    {
        SaffmanLift
        {
            horizontal   (0 1 0);   // optional; vertical is -g/|g|
            interpolation cell;     // optional
        }
    }

\*---------------------------------------------------------------------------*/

#ifndef SaffmanLiftForce_H
#define SaffmanLiftForce_H

#include "ParticleForce.H"
#include "cachedGasField.H"
#include "volFields.H"

namespace Foam
{

template<class CloudType>
class SaffmanLiftForce
:
    public ParticleForce<CloudType>
{
    // Private data

        //- Unit horizontal direction (y)
        vector horizontal_;

        //- Unit vertical direction (z), against gravity
        vector vertical_;

        //- Gas velocity gradient
        mutable cachedGasField<tensor> gradUc_;

        //- While the gradient is cached and interpolated by cell: per cell
        //  du_Rz/dy and sqrt(|du_Rz/dy|), which every parcel of the cell
        //  would otherwise compute again
        scalarField shearRate_;
        scalarField rootShearRate_;


    // Private Member Functions

        //- du_Rz/dy, the horizontal derivative of the vertical gas velocity,
        //  of the gradient grad(U)_ij = d u_j/d x_i
        scalar shearRate(const tensor& gradU) const
        {
            return horizontal_ & gradU & vertical_;
        }

public:

    //- Runtime type information
    TypeName("SaffmanLift");


    // Constructors

        SaffmanLiftForce
        (
            CloudType& owner,
            const fvMesh& mesh,
            const dictionary& dict
        );

        SaffmanLiftForce(const SaffmanLiftForce<CloudType>& pf);

        virtual autoPtr<ParticleForce<CloudType>> clone() const
        {
            return autoPtr<ParticleForce<CloudType>>
            (
                new SaffmanLiftForce<CloudType>(*this)
            );
        }

    virtual ~SaffmanLiftForce() = default;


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
    #include "SaffmanLiftForce.C"
#endif

#endif

// ************************************************************************* //
