/*---------------------------------------------------------------------------*\
  dsmcParcelFoam: gas-solid flows with particle clusters (OpenFOAM v1912)
-------------------------------------------------------------------------------
License
    Copyright (C) 2026 the dsmcParcelFoam developers.

    This file is part of dsmcParcelFoam.  dsmcParcelFoam is free software:
    you can redistribute it and/or modify it under the terms of the GNU
    General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.
    It is distributed WITHOUT ANY WARRANTY; see the GNU General Public
    License in the LICENSE file.
-------------------------------------------------------------------------------
Class
    Foam::motionSums

Description
    The base of the sums that a cloud of spinning parcels registers with
    its tracking pass (an accumulator of trackingPass): over the parcels of
    this processor the mass, momentum and rotational energy of the physical
    particles, and what a change of a parcel's velocity and spin after the
    pass (a collision) does to them.

    The sums Sums derived from it add their own in resetCells(nCells),
    addParcel(p, np, m) and changedParcel(p, np, m), with the parcel's
    nParticle np and mass m; changingU() is the parcel's velocity before
    the change.  They are called as
    Sums's own, not through a virtual call: the pass's call of add is a
    parcel's only one.

SourceFiles
    motionSums.H

\*---------------------------------------------------------------------------*/

#ifndef motionSums_H
#define motionSums_H

#include "trackingPass.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class motionSums Declaration
\*---------------------------------------------------------------------------*/

template<class ParcelType, class Sums>
class motionSums
:
    public trackingPass<ParcelType>::accumulator
{
public:

    //- Over this processor's parcels: the mass [kg], momentum [kg m/s] and
    //  rotational energy [J] of their physical particles
    struct motion
    {
        scalar mass;
        vector momentum;
        scalar rotationalEnergy;
    };


private:

    // Private Data

        //- Over this processor's parcels
        motion parcels_;

        //- Velocity and spin of the parcel being changed
        vector changingU_, changingOmega_;


    // Private Member Functions

        //- The derived sums
        Sums& sums()
        {
            return static_cast<Sums&>(*this);
        }


protected:

    // Protected Member Functions

        //- The velocity of the parcel being changed, before the change
        const vector& changingU() const
        {
            return changingU_;
        }


public:

    // Constructors

        //- Register with pass
        explicit motionSums(trackingPass<ParcelType>& pass)
        :
            trackingPass<ParcelType>::accumulator(pass),
            parcels_{0, Zero, 0},
            changingU_(Zero),
            changingOmega_(Zero)
        {}


    // Member Functions

        //- Over this processor's parcels
        const motion& parcels() const
        {
            return parcels_;
        }


        // The tracking pass

            virtual void reset(const label nCells)
            {
                parcels_ = motion{0, Zero, 0};
                sums().resetCells(nCells);
            }

            virtual void add(const ParcelType& p)
            {
                const scalar np = p.nParticle();
                const scalar m = p.mass();

                parcels_.mass += np*m;
                parcels_.momentum += np*m*p.U();
                parcels_.rotationalEnergy +=
                    0.5*np*p.momentOfInertia()*magSqr(p.omega());
                sums().addParcel(p, np, m);
            }

            virtual void changing(const ParcelType& p)
            {
                changingU_ = p.U();
                changingOmega_ = p.omega();
            }

            virtual void changed(const ParcelType& p)
            {
                const scalar np = p.nParticle();
                const scalar m = p.mass();
                const vector dU(p.U() - changingU_);

                parcels_.momentum += np*m*dU;
                parcels_.rotationalEnergy +=
                    0.5*np*p.momentOfInertia()
                   *(magSqr(p.omega()) - magSqr(changingOmega_));
                sums().changedParcel(p, np, m);
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
