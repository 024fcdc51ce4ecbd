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
    Foam::DSMCStepSums

Description
    What the DSMC collision stage needs of the parcels as the motion left
    them, taken in the tracking pass (an accumulator of trackingPass), so
    that the stage spends no pass of its own on it:

      - per cell the majorants of the collision probability: the range of
        each velocity component, the largest diameter and the largest
        nParticle, and the sum of nParticle.  Not corrected for the
        collisions: the stage samples each cell against the parcels as the
        motion left them;
      - over the parcels of this processor the moments of the collision
        diagnostics: their number, mass-weighted squared velocity
        components and speed, corrected for each change of a parcel's
        velocity the stage announces, so that they are the moments after
        the collisions.  Their mass, momentum and rotational energy are
        the pass's shared motionSums, corrected in the same way.

SourceFiles
    DSMCStepSums.H

\*---------------------------------------------------------------------------*/

#ifndef DSMCStepSums_H
#define DSMCStepSums_H

#include "motionSums.H"
#include "scalarField.H"
#include "vectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class DSMCStepSums Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class DSMCStepSums
:
    public trackingPass<typename CloudType::parcelType>::
        template parcelAccumulator<DSMCStepSums<CloudType>>
{
public:

    typedef typename CloudType::parcelType parcelType;

    //- The majorants of a cell, and its sum of nParticle
    struct cellMajorants
    {
        //- The smallest and the largest of each velocity component [m/s]
        vector UMin, UMax;

        //- The largest diameter [m] and nParticle
        scalar dMax, wMax;

        //- The sum of nParticle
        scalar particles;
    };

    //- Over this processor's parcels (beside their motion): their number,
    //  and the sums of the mass times each squared velocity component
    //  [kg m^2/s^2] and times the speed [kg m/s]
    struct diagnosticMoments
    {
        label nParcels;
        vector massU2;
        scalar massSpeed;
    };


private:

    // Private Data

        //- The pass's sums of the parcels' motion
        const motionSums<parcelType>& motion_;

        //- Per cell, side by side (the stage reads them together)
        List<cellMajorants> cells_;

        //- Over this processor's parcels, corrected for the collisions
        diagnosticMoments moments_;


public:

    // Constructors

        //- Register with pass
        explicit DSMCStepSums(trackingPass<parcelType>& pass)
        :
            trackingPass<parcelType>::template parcelAccumulator
            <
                DSMCStepSums
            >(pass),
            motion_(motionSums<parcelType>::New(pass))
        {
            reset(0);
        }


    // Member Functions

        //- The majorants of cell celli, of the parcels as the motion left
        //  them
        const cellMajorants& cell(const label celli) const
        {
            return cells_[celli];
        }

        //- Over this processor's parcels, after the collisions (their
        //  motion: parcels())
        const diagnosticMoments& moments() const
        {
            return moments_;
        }

        //- The motion of this processor's parcels, after the collisions
        const typename motionSums<parcelType>::motion& parcels() const
        {
            return motion_.parcels();
        }


        // The tracking pass

            virtual void reset(const label nCells)
            {
                cells_.setSize(nCells);
                cells_ =
                    cellMajorants
                    {
                        vector::uniform(GREAT), vector::uniform(-GREAT),
                        0, 0, 0
                    };
                moments_ = diagnosticMoments{0, Zero, 0};
            }

            //- Add parcel p, where it ended its step
            void addParcel(const parcelType& p)
            {
                const scalar np = p.nParticle();
                const scalar wm = np*p.mass();
                cellMajorants& cell = cells_[p.cell()];
                const vector& U = p.U();

                cell.UMin = min(cell.UMin, U);
                cell.UMax = max(cell.UMax, U);
                cell.dMax = max(cell.dMax, p.d());
                cell.wMax = max(cell.wMax, np);
                cell.particles += np;
                ++moments_.nParcels;
                moments_.massU2 += wm*cmptMultiply(U, U);
                moments_.massSpeed += wm*mag(U);
            }

            virtual void changed(const parcelType& p)
            {
                const vector& U0 = motion_.changingU();
                const vector& U = p.U();
                const scalar wm = p.nParticle()*p.mass();

                moments_.massU2 +=
                    wm*(cmptMultiply(U, U) - cmptMultiply(U0, U0));
                moments_.massSpeed += wm*(mag(U) - mag(U0));
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
