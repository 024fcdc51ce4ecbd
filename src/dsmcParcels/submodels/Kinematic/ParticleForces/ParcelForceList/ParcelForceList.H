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
    Foam::ParcelForceList

Description
    The cloud's particle forces as the parcels call them: the interface of
    ParticleForceList (calcCoupled, calcNonCoupled, massEff).  When every
    force selected in the cloud's particleForces is one of the forces of
    Tanaka et al. in this library (MorsiAlexanderDrag, totalPressureGradient,
    MagnusLift, SaffmanLift, weight; Eq. 3-7) and the cloud is on its fast
    paths (generalPaths false, the default), they are evaluated without
    virtual dispatch; otherwise each call is ParticleForceList's.

    ParticleForceList::calcCoupled, calcNonCoupled and massEff each loop
    over all forces with a virtual call per force; each call returns its
    (Su, Sp) pair through memory, and the reload of that pair stalls (the
    loops took a sixth of a parcel step on the riser).  Here each force is
    called by its class name (a direct, inlinable call) in the list's order,
    and the forces that contribute nothing to a sum (the base class's zero
    calcCoupled, calcNonCoupled or massAdd, which none of these forces
    overrides but one of the two) are not added.  Adding an exact zero to a
    sum that starts at +0 leaves it unchanged to the bit, so the results
    are those of ParticleForceList to the last bit (checked by
    tests/test_performance_paths.py against generalPaths true).

    Valid while the list's calcCoupled/calcNonCoupled flags are on, as they
    are for KinematicCloud-derived clouds that do not switch them (MPPIC and
    spray clouds do; the spinning cloud does not).  Any other force in the
    list: the calls are ParticleForceList's.

\*---------------------------------------------------------------------------*/

#ifndef ParcelForceList_H
#define ParcelForceList_H

#include "ParticleForceList.H"
#include "MorsiAlexanderDragForce.H"
#include "TotalPressureGradientForce.H"
#include "MagnusLiftForce.H"
#include "SaffmanLiftForce.H"
#include "WeightForce.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class ParcelForceList
{
    // Private types

        typedef typename CloudType::parcelType parcelType;
        typedef typename parcelType::trackingData trackingData;

        typedef MorsiAlexanderDragForce<CloudType> dragType;
        typedef TotalPressureGradientForce<CloudType> pressureGradientType;
        typedef MagnusLiftForce<CloudType> magnusType;
        typedef SaffmanLiftForce<CloudType> saffmanType;
        typedef WeightForce<CloudType> weightType;

        enum class kind : unsigned char
        {
            drag,
            pressureGradient,
            magnus,
            saffman
        };

        struct coupledForce
        {
            kind k;
            const ParticleForce<CloudType>* force;
        };


    // Private data

        //- The cloud's force list
        const ParticleForceList<CloudType>& forces_;

        //- The forces are called directly (all are Tanaka et al.'s)
        bool direct_;

        //- The forces with a coupled part, in the list's order
        std::vector<coupledForce> coupled_;

        //- The forces with a non-coupled part (weight), in the list's order
        std::vector<const weightType*> nonCoupled_;


    // Private Member Functions

        //- Fill the direct-call lists; false if a force is not one of them
        bool setDirect()
        {
            forAll(forces_, i)
            {
                const ParticleForce<CloudType>& f = forces_[i];

                if (isType<dragType>(f))
                {
                    coupled_.push_back({kind::drag, &f});
                }
                else if (isType<pressureGradientType>(f))
                {
                    coupled_.push_back({kind::pressureGradient, &f});
                }
                else if (isType<magnusType>(f))
                {
                    coupled_.push_back({kind::magnus, &f});
                }
                else if (isType<saffmanType>(f))
                {
                    coupled_.push_back({kind::saffman, &f});
                }
                else if (isType<weightType>(f))
                {
                    nonCoupled_.push_back(&static_cast<const weightType&>(f));
                }
                else
                {
                    coupled_.clear();
                    nonCoupled_.clear();
                    return false;
                }
            }
            return true;
        }


public:

    // Constructors

        //- The cloud's forces, called directly if asked and all are
        //  Tanaka et al.'s
        ParcelForceList
        (
            const ParticleForceList<CloudType>& forces,
            const bool direct
        )
        :
            forces_(forces),
            direct_(false)
        {
            direct_ = direct && setDirect();
        }


    // Member Functions

        //- The forces are called directly
        bool direct() const
        {
            return direct_;
        }

        //- ParticleForceList::calcCoupled
        inline forceSuSp calcCoupled
        (
            const parcelType& p,
            const trackingData& td,
            const scalar dt,
            const scalar mass,
            const scalar Re,
            const scalar muc
        ) const
        {
            if (!direct_)
            {
                return forces_.calcCoupled(p, td, dt, mass, Re, muc);
            }

            forceSuSp value(Zero);

            for (const coupledForce& cf : coupled_)
            {
                switch (cf.k)
                {
                    case kind::drag:
                        value +=
                            static_cast<const dragType&>(*cf.force)
                           .dragType::calcCoupled(p, td, dt, mass, Re, muc);
                        break;
                    case kind::pressureGradient:
                        value +=
                            static_cast<const pressureGradientType&>(*cf.force)
                           .pressureGradientType::calcCoupled
                            (
                                p, td, dt, mass, Re, muc
                            );
                        break;
                    case kind::magnus:
                        value +=
                            static_cast<const magnusType&>(*cf.force)
                           .magnusType::calcCoupled(p, td, dt, mass, Re, muc);
                        break;
                    case kind::saffman:
                        value +=
                            static_cast<const saffmanType&>(*cf.force)
                           .saffmanType::calcCoupled(p, td, dt, mass, Re, muc);
                        break;
                }
            }

            return value;
        }

        //- ParticleForceList::calcNonCoupled
        inline forceSuSp calcNonCoupled
        (
            const parcelType& p,
            const trackingData& td,
            const scalar dt,
            const scalar mass,
            const scalar Re,
            const scalar muc
        ) const
        {
            if (!direct_)
            {
                return forces_.calcNonCoupled(p, td, dt, mass, Re, muc);
            }

            forceSuSp value(Zero);

            for (const weightType* w : nonCoupled_)
            {
                value += w->weightType::calcNonCoupled(p, td, dt, mass, Re, muc);
            }

            return value;
        }

        //- ParticleForceList::massEff (none of these forces adds mass)
        inline scalar massEff
        (
            const parcelType& p,
            const trackingData& td,
            const scalar mass
        ) const
        {
            return direct_ ? mass : forces_.massEff(p, td, mass);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
