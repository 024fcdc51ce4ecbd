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
    Foam::ParticleStressForce

Description
    Inter-particle (packing) stress for dense suspensions, not part of seed
    000: DSMC has no excluded volume, so without it clusters can pack a
    cell beyond random close packing (the 389-particle scene of Ma et al. 2009 at solid fraction
    0.245 does).  The particle-phase stress tau(alpha) of one of OpenFOAM's
    MPPIC particle stress models (exponential, HarrisCrighton, Lun) acts on
    every parcel as in Snider's MP-PIC (2001):
        F = -m grad(tau)/(rho_p alpha)
    internal to the solid phase (not coupled to the gas).  alpha, rho_p and
    the velocity variance are MPPIC's "dual" averages of the parcels at the
    start of the step (cell and point values, linear in each tet, synced
    across cyclic and processor boundaries), and grad(tau) is the gradient
    of that piecewise-linear field in the parcel's tet: a parcel in a dense
    cell is pushed away from its centre (a cell-centred gradient would
    vanish at a one-cell peak).  Components along empty directions are
    removed (the parcels' out-of-plane velocity is not pushed).  The tet
    gradient is not a discrete divergence, so these forces do not sum to
    zero over the cloud exactly: their mean acceleration (summed over all
    processors at the start of the step) is subtracted from every parcel,
    and each parcel keeps its start-of-step force over the step's
    sub-steps, so the stress is internal to the solid phase: the mixture's
    momentum balance holds.  (A parcel received from another processor
    during the step gets the force at its new position.)

    The force is explicit: it is stable while the particle-phase wave speed
    c = sqrt(dtau/dalpha/rho_p) crosses less than a cell per step.  The
    exponential model bounds dtau/dalpha (g0 expMax); HarrisCrighton does
    not near alphaPacked.  Each step the largest c dt/dx is computed and the
    run stops with a FatalError when it exceeds 1 (maxWaveCourant).

Usage
    particleForces
    {
        particleStress
        {
            particleStressModel
            {
                type        exponential;
                alphaPacked 0.64;
                preExp      50;
                expMax      20;
                g0          400;     // [Pa]
            }
            maxWaveCourant  1;       // optional
        }
    }

SourceFiles
    ParticleStressForce.C

\*---------------------------------------------------------------------------*/

#ifndef ParticleStressForce_H
#define ParticleStressForce_H

#include "ParticleForce.H"
#include "ParticleStressModel.H"
#include "AveragingMethod.H"
#include <cstdint>
#include <unordered_map>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class ParticleStressForce Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class ParticleStressForce
:
    public ParticleForce<CloudType>
{
    // Private data

        //- tau(alpha, rho, uSqr)
        autoPtr<ParticleStressModel> stressModel_;

        //- Largest c dt/dx accepted
        scalar maxWaveCourant_;

        //- Dual averages of the step: solid fraction and tau
        autoPtr<AveragingMethod<scalar>> alpha_;
        autoPtr<AveragingMethod<scalar>> tau_;

        //- Mean acceleration of the cloud by the stress, removed from
        //  every parcel so that the stress stays internal
        vector meanAcceleration_;

        //- Each parcel's stress force per unit mass at the start of the
        //  step, kept over the step's sub-steps, keyed by the parcel's
        //  (origProc, origId): the cloud may reorder its parcels in memory
        //  between this and the motion.  A key found twice is stored as
        //  NaN and those parcels get the force at their position
        std::unordered_map<std::int64_t, vector> startAcceleration_;


    // Private Member Functions

        //- The key of a parcel in startAcceleration_
        static std::int64_t parcelKey
        (
            const typename CloudType::parcelType& p
        )
        {
            return
                (static_cast<std::int64_t>(p.origProc()) << 32)
              ^ static_cast<std::int64_t>(static_cast<std::uint32_t>(p.origId()));
        }


        //- The stress force on a parcel before the mean is removed
        vector rawForce
        (
            const typename CloudType::parcelType& p,
            const scalar mass
        ) const;


public:

    //- Runtime type information
    TypeName("particleStress");


    // Constructors

        ParticleStressForce
        (
            CloudType& owner,
            const fvMesh& mesh,
            const dictionary& dict
        );

        ParticleStressForce(const ParticleStressForce<CloudType>& pf);

        virtual autoPtr<ParticleForce<CloudType>> clone() const
        {
            return autoPtr<ParticleForce<CloudType>>
            (
                new ParticleStressForce<CloudType>(*this)
            );
        }


    virtual ~ParticleStressForce() = default;


    // Member Functions

        //- Sum the cell values from the parcels (store) or free them
        virtual void cacheFields(const bool store);

        virtual forceSuSp calcNonCoupled
        (
            const typename CloudType::parcelType& p,
            const typename CloudType::parcelType::trackingData& td,
            const scalar dt,
            const scalar mass,
            const scalar Re,
            const scalar muc
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ParticleStressForce.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
