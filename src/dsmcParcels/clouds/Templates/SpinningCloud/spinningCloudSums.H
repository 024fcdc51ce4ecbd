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
    Foam::spinningCloudSums

Description
    The sums over the spinning cloud's parcels that its step needs once,
    taken in the tracking pass (an accumulator of trackingPass):

      - per cell the volume (the solid fraction, Eq. 16), the mass (the
        drag-momentum return, Eq. 17), the number and the momentum per unit
        mass of the physical particles (the particle velocity field);
      - with the collision frequency's moments (a stochastic collision
        model selected) per cell the sums of n d^2 and n |U|^2;
      - over the parcels of this processor their kinetic energy and
        number (the cloud's log and the riser statistics) and the smallest
        rho d^2 (the relaxation-time bound of the time step); their mass,
        momentum and rotational energy are the pass's shared motionSums.

    A collision model that changes a parcel's velocity and spin after the
    pass announces it: the sums are corrected for the change.  The cloud
    totals are this processor's; the cloud reduces them where it reports
    them.  The sums of one parcel are KinematicCloud::info's, in the same
    form.

SourceFiles
    spinningCloudSums.H

\*---------------------------------------------------------------------------*/

#ifndef spinningCloudSums_H
#define spinningCloudSums_H

#include "motionSums.H"
#include "scalarField.H"
#include "vectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class spinningCloudSums Declaration
\*---------------------------------------------------------------------------*/

template<class ParcelType>
class spinningCloudSums
:
    public trackingPass<ParcelType>::template parcelAccumulator
    <
        spinningCloudSums<ParcelType>
    >
{
public:

    //- The sums per cell
    struct cellSums
    {
        //- Volume [m^3], mass [kg] and number of the physical particles,
        //  and the sum of nParticle U [m/s]
        scalarField volume, mass, particles;
        vectorField particlesU;

        //- (collision moments) The sums of nParticle d^2 [m^2] and of
        //  nParticle |U|^2 [m^2/s^2]
        scalarField particlesD2, particlesU2;
    };

    //- Over this processor's parcels (beside their motion)
    struct cloudTotals
    {
        //- The number of physical particles
        scalar nParticle;

        //- Their translational kinetic energy [J]
        scalar kineticEnergy;

        //- The smallest rho d^2 of a parcel [kg/m]
        scalar minRhoD2;
    };


private:

    // Private Data

        //- The pass's sums of the parcels' motion
        const motionSums<ParcelType>& motion_;

        //- Take the collision frequency's moments
        const bool collisionMoments_;

        //- The sums per cell
        cellSums cells_;

        //- Over this processor's parcels
        cloudTotals totals_;


public:

    // Constructors

        //- Register with pass, taking the collision frequency's moments or
        //  not
        spinningCloudSums
        (
            trackingPass<ParcelType>& pass,
            const bool collisionMoments
        )
        :
            trackingPass<ParcelType>::template parcelAccumulator
            <
                spinningCloudSums
            >(pass),
            motion_(motionSums<ParcelType>::New(pass)),
            collisionMoments_(collisionMoments)
        {
            reset(0);
        }


    // Member Functions

        //- The collision frequency's moments are taken
        bool collisionMoments() const
        {
            return collisionMoments_;
        }

        //- The sums per cell
        const cellSums& cells() const
        {
            return cells_;
        }

        //- Over this processor's parcels (their motion: parcels())
        const cloudTotals& totals() const
        {
            return totals_;
        }

        //- The motion of this processor's parcels
        const typename motionSums<ParcelType>::motion& parcels() const
        {
            return motion_.parcels();
        }


        // The tracking pass

            virtual void reset(const label nCells)
            {
                const label nMoments = collisionMoments_ ? nCells : 0;

                cells_.volume.setSize(nCells);
                cells_.mass.setSize(nCells);
                cells_.particles.setSize(nCells);
                cells_.particlesU.setSize(nCells);
                cells_.particlesD2.setSize(nMoments);
                cells_.particlesU2.setSize(nMoments);
                cells_.volume = Zero;
                cells_.mass = Zero;
                cells_.particles = Zero;
                cells_.particlesU = Zero;
                cells_.particlesD2 = Zero;
                cells_.particlesU2 = Zero;
                totals_ = cloudTotals{0, 0, GREAT};
            }

            //- Add parcel p, where it ended its step
            void addParcel(const ParcelType& p)
            {
                const scalar np = p.nParticle();
                const scalar m = p.mass();
                const label celli = p.cell();
                const vector& U = p.U();

                cells_.volume[celli] += np*p.volume();
                cells_.mass[celli] += np*m;
                cells_.particles[celli] += np;
                cells_.particlesU[celli] += np*U;
                totals_.nParticle += np;
                totals_.kineticEnergy += np*0.5*m*(U & U);
                totals_.minRhoD2 = min(totals_.minRhoD2, p.rho()*sqr(p.d()));

                if (collisionMoments_)
                {
                    cells_.particlesD2[celli] += np*sqr(p.d());
                    cells_.particlesU2[celli] += np*magSqr(U);
                }
            }

            virtual void changed(const ParcelType& p)
            {
                const scalar np = p.nParticle();
                const scalar m = p.mass();
                const label celli = p.cell();
                const vector& U0 = motion_.changingU();
                const vector& U = p.U();

                cells_.particlesU[celli] += np*(U - U0);
                totals_.kineticEnergy += np*0.5*m*((U & U) - (U0 & U0));

                if (collisionMoments_)
                {
                    cells_.particlesU2[celli] += np*(magSqr(U) - magSqr(U0));
                }
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
