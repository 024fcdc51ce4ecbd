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
    Foam::StaticMeshTrackingCloud

Description
    The tracking layer of a kinematic cloud: how its parcels are moved and
    summed, not what moves them.  On a static mesh it

      - moves the parcels with moveParcels, Cloud::move (v1912) with the same
        result in fewer passes over the parcels;
      - gives the parcels the stored tet geometry through a
        staticMeshTracker (solution dictionary keyword cacheTetGeometry,
        default true);
      - puts the parcels in cell order, list and memory
        (reorderParcelsByCell; keyword reorderInterval, default 100 time
        steps, 0: never);
      - takes the step's sums over the parcels (parcelSums) in the tracking
        pass, where each parcel is in cache after its move; a collision
        model corrects them for the parcels it changes after that
        (collisionSums/endSums).  Where the tracking pass took none
        (moving mesh) they are taken in one pass when first asked for.
        They serve the cloud, the solver and the submodels
        (parcelSumsProvider);
      - with a stochastic collision model, fills the cell occupancy
        (KinematicCloud::cellOccupancy, the parcels of each cell) in the
        tracking pass rather than in passes of its own;
      - holds per-cell velocity changes for the parcels and gives them in
        the next tracking pass rather than in a pass of their own.

    On a moving mesh, or with the keyword onePassMotion false, it is
    KinematicCloud::motion (the parcels still reordered), with the sums
    taken in one pass when first asked for.  The physics (forces, torque,
    collisions) is in the layers and submodels that use it.

SourceFiles
    StaticMeshTrackingCloudI.H
    StaticMeshTrackingCloud.C

\*---------------------------------------------------------------------------*/

#ifndef StaticMeshTrackingCloud_H
#define StaticMeshTrackingCloud_H

#include "volFieldsFwd.H"
#include "staticMeshTracker.H"
#include "reorderParcelsByCell.H"
#include "parcelSums.H"
#include "parcelSumsProvider.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class StaticMeshTrackingCloud Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class StaticMeshTrackingCloud
:
    public CloudType,
    public parcelSumsProvider
{
public:

    // Public typedefs

        //- Type of cloud this cloud was instantiated for
        typedef CloudType cloudType;

        //- Type of parcel the cloud was instantiated for
        typedef typename CloudType::particleType parcelType;


private:

    // Private data

        //- Use the stored tet geometry on static meshes (solution
        //  dictionary keyword cacheTetGeometry, default true; false gives
        //  the general particle::trackToFace everywhere)
        bool cacheTetGeometry_;

        //- Position and track to face for the parcels' move loop
        staticMeshTracker tracker_;

        //- Put the parcels in cell order every this many time steps
        //  (keyword reorderInterval, default 100; 0: never)
        label reorderInterval_;

        //- Move the parcels with moveParcels and take the step's sums and
        //  the cell occupancy in its pass (keyword onePassMotion, default
        //  true; false: KinematicCloud::motion, i.e. Cloud::move, and a
        //  pass of its own for each, as on a moving mesh)
        bool onePassMotion_;

        //- Time index of the last reordering (-1: none yet)
        label lastReorderIndex_;

        //- The cloud was written since the last reordering
        mutable bool reorderAfterWrite_;

        //- Sums over the parcels of the step
        parcelSums sums_;

        //- What sums_ hold
        enum class sumsState
        {
            stale,      //!< not the parcels as they are now
            ofMotion,   //!< the parcels as the tracking pass left them,
                        //   not reduced: the collision model's to correct
            current     //!< the parcels as they are now, reduced
        };

        //- What sums_ hold (stale when the parcels move or change
        //  velocity)
        sumsState sumsState_;

        //- Per cell: a velocity change still to be given to the parcels
        //  of the cell (empty: none); given in the next tracking pass
        vectorField pendingUCorrection_;

        //- The number of parcels when the tracking pass last filled the
        //  cell occupancy (-1: it did not)
        label occupancySize_;


    // Private Member Functions

        StaticMeshTrackingCloud(const StaticMeshTrackingCloud&) = delete;

        void operator=(const StaticMeshTrackingCloud&) = delete;

        //- Read and check the solution dictionary's keywords
        void readControls();

        //- A stochastic collision model changes the parcels after the
        //  tracking (the sums then carry its moments and majorants)
        bool collisionModelActive() const;

        //- Zero sums and add every parcel to them, in a pass of its own
        //  (not reduced)
        void addParcels(parcelSums& sums) const;

        //- The step's sums over the parcels as they are now, in a pass of
        //  its own (cloud totals global)
        void sumParcels(parcelSums& sums) const;

        //- FatalError unless every parcel the cloud counts was summed, i.e.
        //  is linked in its list (sums of this processor's parcels)
        void checkParcelCount(const parcelSums& sums) const;

        //- Cell order at the first motion, after each write and every
        //  reorderInterval time steps (absolute time indices, so that a
        //  restart from any written time reorders as the continuous run)
        void reorderIfDue();

        //- Cloud::move on a static mesh with the same result: the step
        //  fractions are reset and the pending velocity change given in
        //  the tracking pass rather than in passes of their own, and after
        //  a processor transfer only the parcels received are tracked on,
        //  not the whole cloud again
        template<class TrackCloudType>
        void moveParcels
        (
            TrackCloudType& cloud,
            typename parcelType::trackingData& td,
            const scalar trackTime
        );


protected:

        //- Reset state of cloud
        void cloudReset(StaticMeshTrackingCloud<CloudType>& c);


public:

    // Constructors

        //- Construct given carrier gas fields
        StaticMeshTrackingCloud
        (
            const word& cloudName,
            const volScalarField& rho,
            const volVectorField& U,
            const volScalarField& mu,
            const dimensionedVector& g,
            bool readFields = true
        );

        //- Copy constructor with new name
        StaticMeshTrackingCloud
        (
            StaticMeshTrackingCloud<CloudType>& c,
            const word& name
        );

        //- Copy constructor with new name - creates bare cloud
        StaticMeshTrackingCloud
        (
            const fvMesh& mesh,
            const word& name,
            const StaticMeshTrackingCloud<CloudType>& c
        );


    //- Destructor
    virtual ~StaticMeshTrackingCloud() = default;


    // Member Functions

        // Access

            //- Position and track to face for the parcels' move loop
            inline const staticMeshTracker& tracker() const;

            //- The sums over the parcels as they are now (cloud totals
            //  global)
            virtual const parcelSums& sums();

            //- The sums of the parcels as the tracking pass left them, for
            //  the collision model to correct
            virtual parcelSums& collisionSums();

            //- The end of the collision stage (checked, reduced, valid)
            virtual void endSums();

            //- Eq. 16: solid volume fraction per cell, as
            //  KinematicCloud::theta, from the sums of this step
            virtual const tmp<volScalarField> theta() const;


        // Velocity changes per cell

            //- Give the parcels of each cell the velocity change dUp[cell]
            //  at the start of the next tracking pass (no pass of its
            //  own), or now if applyVelocityCorrection() is called first
            void correctVelocities(const vectorField& dUp);

            //- Give the parcels a pending velocity change now (before they
            //  are written, injected beside or read outside the cloud)
            void applyVelocityCorrection();

            //- The velocity change per cell still to be given to the
            //  parcels (empty: none)
            inline const vectorField& pendingVelocityCorrection() const;


        // Cloud evolution functions

            //- KinematicCloud::preEvolve, without rebuilding the cell
            //  occupancy the tracking pass filled
            void preEvolve();

            //- Give a pending velocity change now if parcels are to be
            //  injected this step: injected parcels must not receive the
            //  change of the cell they are injected in
            void applyVelocityCorrectionBeforeInjection();

            //- Particle motion
            template<class TrackCloudType>
            void motion
            (
                TrackCloudType& cloud,
                typename parcelType::trackingData& td
            );


        // I-O

            //- Write the parcel fields (and reorder at the next motion)
            virtual void writeFields() const;

            //- Print cloud information (KinematicCloud::info) from the
            //  sums of the step
            void info();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "StaticMeshTrackingCloudI.H"

#ifdef NoRepository
    #include "StaticMeshTrackingCloud.C"
#endif

#endif

// ************************************************************************* //
