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
    The tracking layer of a kinematic cloud: how its parcels are moved, not
    what moves them.  Each step it

      - puts the parcels in cell order, list and memory
        (reorderParcelsByCell; solution keyword reorderInterval, default
        100 time steps, 0: never);
      - moves them in one pass (trackingPass): each parcel's step fraction
        is reset and the registered start-of-step changes are given to it
        just before its move, and it is added to the registered
        accumulators just after, while it is in cache;
      - fills the cell occupancy (KinematicCloud::cellOccupancy, the
        parcels of each cell) in that pass where a stochastic collision
        model, which reads it after the motion, is active;
      - tracks the parcels with a staticMeshTracker: the stored tet
        geometry on a static mesh.

    The layers above register their sums and changes with the pass; it
    knows nothing of them, nor of the physics that moves the parcels.

    The general path (solution keyword generalPaths true, and always on a
    moving mesh) is OpenFOAM's: KinematicCloud::motion, i.e. Cloud::move,
    with the start-of-step changes and the accumulators each in a pass of
    their own, and particle::trackToFace without stored geometry.  It is
    the reference that tests/test_performance_paths.py holds the fast path
    to, bitwise; the layers above read generalPaths() to take their own
    general paths with it.

    Usage, in the cloud's solution dictionary:
    \verbatim
    solution
    {
        ...
        generalPaths    false;  // optional: true for OpenFOAM's paths
        reorderInterval 100;    // optional: time steps, 0 never
    }
    \endverbatim

SourceFiles
    StaticMeshTrackingCloudI.H
    StaticMeshTrackingCloud.C

\*---------------------------------------------------------------------------*/

#ifndef StaticMeshTrackingCloud_H
#define StaticMeshTrackingCloud_H

#include "volFieldsFwd.H"
#include "staticMeshTracker.H"
#include "reorderParcelsByCell.H"
#include "trackingPass.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class StaticMeshTrackingCloud Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class StaticMeshTrackingCloud
:
    public CloudType
{
public:

    // Public typedefs

        //- Type of cloud this cloud was instantiated for
        typedef CloudType cloudType;

        //- Type of parcel the cloud was instantiated for
        typedef typename CloudType::particleType parcelType;


private:

    // Private data

        //- OpenFOAM's general paths everywhere (solution dictionary keyword
        //  generalPaths, default false)
        bool generalPaths_;

        //- Position and track to face for the parcels' move loop
        staticMeshTracker tracker_;

        //- Put the parcels in cell order every this many time steps
        //  (keyword reorderInterval, default 100; 0: never)
        label reorderInterval_;

        //- Time index of the last reordering (-1: none yet)
        label lastReorderIndex_;

        //- The cloud was written since the last reordering
        mutable bool reorderAfterWrite_;

        //- What the layers above register for the pass (an object of the
        //  cloud's registry)
        trackingPass<parcelType>& pass_;

        //- The number of parcels when the tracking pass last filled the
        //  cell occupancy (-1: it did not)
        label occupancySize_;


    // Private Member Functions

        StaticMeshTrackingCloud(const StaticMeshTrackingCloud&) = delete;

        void operator=(const StaticMeshTrackingCloud&) = delete;

        //- Read and check the solution dictionary's keywords
        void readControls();

        //- FatalError unless the pass added every parcel the cloud counts,
        //  i.e. every parcel is linked in its list
        void checkParcelCount() const;

        //- Cell order at the first motion, after each write and every
        //  reorderInterval time steps (absolute time indices, so that a
        //  restart from any written time reorders as the continuous run)
        void reorderIfDue();

        //- The fast path's motion: Cloud::move (v1912), operation for
        //  operation on each parcel, with the pass's changes, accumulators
        //  and the cell occupancy in its loop, and after a processor
        //  transfer only the parcels received tracked on, not the whole
        //  cloud again
        template<class TrackCloudType>
        void moveInOnePass
        (
            TrackCloudType& cloud,
            typename parcelType::trackingData& td,
            const scalar trackTime
        );

        //- The general path's motion: the changes, KinematicCloud::motion
        //  and the accumulators, each in a pass of its own
        template<class TrackCloudType>
        void moveByCloudMove
        (
            TrackCloudType& cloud,
            typename parcelType::trackingData& td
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

            //- OpenFOAM's general paths are taken (keyword generalPaths)
            inline bool generalPaths() const;

            //- Position and track to face for the parcels' move loop
            inline const staticMeshTracker& tracker() const;

            //- What the layers above register for the pass
            inline trackingPass<parcelType>& pass();


        // The pass outside the motion

            //- Every registered accumulator takes the parcels as they are
            //  now, in a pass of its own: where they are needed before the
            //  first motion, or after a change outside the pass
            void sumParcels();

            //- Give the pending start-of-step changes now, in a pass of
            //  their own, and retake the sums: where the parcels are needed
            //  as they will be before the next motion (written, or with
            //  parcels injected beside them that must not be given them)
            void giveChangesNow();


        // Cloud evolution functions

            //- KinematicCloud::preEvolve, without rebuilding the cell
            //  occupancy the tracking pass filled
            void preEvolve();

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
