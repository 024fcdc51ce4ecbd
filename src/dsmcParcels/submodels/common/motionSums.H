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
    Over the parcels of this processor the mass, momentum and rotational
    energy of their physical particles, taken in the tracking pass (an
    accumulator of trackingPass) and corrected for each change of a
    parcel's velocity and spin after the pass (a collision) that is
    announced.  The cloud's log and the collision stage's diagnostics both
    need them: it is one accumulator of the pass that they share (New),
    so that it is taken once.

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

template<class ParcelType>
class motionSums
:
    public trackingPass<ParcelType>::template parcelAccumulator
    <
        motionSums<ParcelType>
    >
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


public:

    // Constructors

        //- Register with pass (the pass makes it: New)
        explicit motionSums(trackingPass<ParcelType>& pass)
        :
            trackingPass<ParcelType>::template parcelAccumulator
            <
                motionSums
            >(pass),
            parcels_{0, Zero, 0},
            changingU_(Zero),
            changingOmega_(Zero)
        {}

        //- The motion sums of pass, shared by every layer that asks
        static const motionSums& New(trackingPass<ParcelType>& pass)
        {
            return pass.template shared<motionSums>();
        }


    // Member Functions

        //- Over this processor's parcels
        const motion& parcels() const
        {
            return parcels_;
        }

        //- The velocity of the parcel being changed, before the change:
        //  every accumulator of the pass is told of it (changing) before
        //  any is told it was changed, so the others read it here
        const vector& changingU() const
        {
            return changingU_;
        }


        // The tracking pass

            virtual void reset(const label)
            {
                parcels_ = motion{0, Zero, 0};
            }

            //- Add parcel p, where it ended its step
            void addParcel(const ParcelType& p)
            {
                const scalar np = p.nParticle();
                const scalar m = p.mass();
                parcels_.mass += np*m;
                parcels_.momentum += np*m*p.U();
                parcels_.rotationalEnergy +=
                    0.5*np*p.momentOfInertia()*magSqr(p.omega());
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
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
