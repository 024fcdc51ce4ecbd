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
    Foam::DSMCCollision

Description
    Common base of the DSMC particle-particle collision stage (Tanaka et al.,
    section 2.1.2, step 2): after the collision-free motion of a step,
    collisions between parcels in the same cell are sampled and velocities
    and spins are replaced (HardSphereImpulse, Eq. 9-13) without moving the
    parcels. Derived schemes implement collideCell():
      - modifiedNanbu (Illner & Neunzert 1987, Babovsky 1986), Eq. 1-2;
      - noTimeCounter (Bird 1994), the pair scheme.

    This class handles what both share:
      - the coefficients e, muF (HardSphereImpulse) and seed;
      - the random streams, one per processor, stored with the cloud at
        every write time and continued on a restart (DSMCRandomStreams);
      - the parcels of each cell: the cloud's cell occupancy
        (KinematicCloud::cellOccupancy, updated after each motion; cloud
        order within a cell);
      - the step's sums of the cloud (parcelSumsProvider): taken in the
        tracking pass with the cells' majorants of the collision stage
        (velocity range, largest diameter and nParticle), corrected here
        for each parcel a collision changes;
      - per-step diagnostics, reduced over processors, in the log and in
        postProcessing/<cloud>/<model>/<startTime>/collisions.dat; the
        cloud moments in them are those sums after the collisions.

    The parcel type must provide omega() and momentOfInertia()
    (SpinningParcel); the models are only instantiated (and so only
    selectable) for such clouds: selecting them for another cloud stops
    with the FatalIOError of the run-time selection, naming the
    stochasticCollisionModel keyword.

Usage
    \verbatim
    subModels
    {
        stochasticCollisionModel modifiedNanbu;   // or noTimeCounter

        modifiedNanbuCoeffs
        {
            e               0.9;    // restitution, [0, 1]
            muF             0;      // kinetic friction, >= 0
            seed            1234;   // random seed (required)
            maxSubCycles    100;    // optional: FatalError beyond this
            log             true;   // optional: one Info line per step
            writeFile       true;   // optional: collisions.dat
            skipDrawsAboveBound true; // optional (modifiedNanbu): false
                                    // tests every draw (the same results)
        }
    }
    \endverbatim

SourceFiles
    DSMCCollision.C

\*---------------------------------------------------------------------------*/

#ifndef DSMCCollision_H
#define DSMCCollision_H

#include "StochasticCollisionModel.H"
#include "HardSphereImpulse.H"
#include "DSMCRandomStreams.H"
#include "parcelSumsProvider.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class DSMCCollision Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class DSMCCollision
:
    public StochasticCollisionModel<CloudType>
{
public:

    typedef typename CloudType::parcelType parcelType;
    typedef HardSphereImpulse::sphere sphere;

    //- Collision statistics of one step (local to a processor)
    struct stepStats
    {
        //- Number of collisions (a pair scheme counts a pair once)
        scalar nColl = 0;

        //- Number of particle velocity replacements (collision events per
        //- particle: nColl for Nanbu, 2 nColl for a pair scheme)
        scalar nEvents = 0;

        //- Upper bound of the largest P_i (Eq. 1) for the full step
        scalar maxPi = 0;

        //- Largest N P_ij = n sigma g_ij dt over the pairs of a cell
        //  (exact where it could exceed 1, else an upper bound); the
        //  quantity that must stay <= 1 in the modified Nanbu scheme
        scalar maxPpair = 0;

        //- Largest number of sub-cycles used in a cell
        label nSubMax = 1;

        //- Number of cells that were sub-cycled
        label nSubCells = 0;

        //- Pair probabilities found above their majorant
        label nOverflow = 0;
    };


protected:

    // Protected Data

        //- Impulse of Eq. 9-13
        const HardSphereImpulse impulse_;

        //- Largest allowed number of collision sub-cycles per step
        const label maxSubCycles_;

        //- Report each step in the log
        const bool log_;

        //- Write postProcessing/.../collisions.dat
        const bool writeFile_;

        //- Random streams, one per processor
        DSMCRandomStreams streams_;

        //- Diagnostics file (master only)
        autoPtr<OFstream> filePtr_;

        //- Warned about sub-cycling
        bool warnedSubCycle_;


    // Protected Member Functions

        //- Sphere state of a parcel
        inline static sphere makeSphere(const parcelType& p)
        {
            return sphere{p.U(), p.omega(), p.mass(), p.d(), p.momentOfInertia()};
        }

        //- Store velocity and spin of a sphere state in a parcel, and
        //  correct the step's sums for the change
        inline static void storeSphere
        (
            const sphere& s,
            parcelType& p,
            parcelSums& sums
        )
        {
            sums.changeMotion(p, s.U, s.omega);
            p.U() = s.U;
            p.omega() = s.omega;
        }

        //- Collide the parcels of cell celli (N >= 2) of volume V over dt;
        //  sums are the step's sums of the parcels as the motion left them
        //  (with the cell's majorants), to be corrected through
        //  storeSphere for each parcel changed
        virtual void collideCell
        (
            const UList<parcelType*>& parcels,
            const label celli,
            const scalar V,
            const scalar dt,
            parcelSums& sums,
            stepStats& stats
        ) = 0;

        //- Main collision routine (StochasticCollisionModel)
        virtual void collide
        (
            typename CloudType::parcelType::trackingData& td,
            const scalar dt
        );

        //- Reduce, log and write the diagnostics of a step
        void diagnostics(const stepStats& stats, const scalar dt);

        //- The cloud as the provider of the step's sums (FatalError if the
        //  cloud takes none)
        parcelSumsProvider& sumsProvider();

        //- The cloud's step sums, with the collision moments
        const parcelSums& cloudSums();

        //- Events per collision: 1 (only particle i) or 2 (pair)
        virtual scalar eventsPerCollision() const = 0;


public:

    // Constructors

        //- Construct from dictionary
        DSMCCollision
        (
            const dictionary& dict,
            CloudType& owner,
            const word& type
        );

        //- Construct copy
        DSMCCollision(const DSMCCollision<CloudType>& cm);


    //- Destructor
    virtual ~DSMCCollision() = default;


    // Member Functions

        //- The impulse model
        const HardSphereImpulse& impulse() const
        {
            return impulse_;
        }

        //- This processor's random stream
        DSMCRandom& rnd()
        {
            return streams_.rnd();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "DSMCCollision.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
