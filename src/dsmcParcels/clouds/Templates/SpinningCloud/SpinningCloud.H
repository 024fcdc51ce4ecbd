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
    Foam::SpinningCloud

Description
    Adds the fluid torque on the spin of SpinningParcels (seed 000, Eq. 8)
    to a kinematic cloud.  Everything else (forces, the DSMC collision stage
    as the stochastic collision model, injection, patch interaction) is the
    kinematic cloud's own run-time selection.

    subModels
    {
        torqueModel     viscousTorque;      // or none
        ...
    }

SourceFiles
    SpinningCloudI.H
    SpinningCloud.C

\*---------------------------------------------------------------------------*/

#ifndef SpinningCloud_H
#define SpinningCloud_H

#include "volFieldsFwd.H"
#include "ParticleTorqueModel.H"
#include "stationaryTetCache.H"
#include "reorderParcelsByCell.H"
#include "parcelSums.H"
#include "SeedForceList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class SpinningCloud Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SpinningCloud
:
    public CloudType
{
public:

    // Public typedefs

        //- Type of cloud this cloud was instantiated for
        typedef CloudType cloudType;

        //- Type of parcel the cloud was instantiated for
        typedef typename CloudType::particleType parcelType;

        //- Convenience typedef for this cloud type
        typedef SpinningCloud<CloudType> spinningCloudType;


private:

    // Private data

        //- Cloud copy pointer
        autoPtr<SpinningCloud<CloudType>> cloudCopyPtr_;

        //- Fluid torque model
        autoPtr<ParticleTorqueModel<SpinningCloud<CloudType>>> torqueModel_;

        //- Use the stored tet geometry for tracks inside a tet on static
        //  meshes (solution dictionary keyword cacheTetGeometry, default
        //  true; false gives the general particle::trackToFace everywhere)
        bool cacheTetGeometry_;

        //- Stored tet geometry (built at the first motion on a static mesh)
        autoPtr<stationaryTetCache> tetCache_;

        //- The particle forces without virtual dispatch, when all are
        //  seed forces (solution dictionary keyword fastForces, default
        //  true; false: ParticleForceList always).  See SeedForceList.H.
        autoPtr<SeedForceList<CloudType>> seedForces_;

        //- Put the parcels in cell order (list and memory) every this many
        //  time steps (solution dictionary keyword reorderInterval,
        //  default 100; 0: never), on static meshes.  See
        //  reorderParcelsByCell.H.
        label reorderInterval_;

        //- Time index of the last reordering (-1: none yet)
        label lastReorderIndex_;

        //- The cloud was written since the last reordering
        mutable bool reorderAfterWrite_;

        //- Sums over the parcels of the step (void fraction, cell mass,
        //  cloud totals): taken in the tracking pass when no collision
        //  model changes the parcels after it, else in the pass of info()
        parcelSums sums_;

        //- Whether sums_ are of the parcels as they are now (reset when
        //  the parcels move)
        bool sumsValid_;

        //- Per cell: a velocity change still to be given to the parcels
        //  of the cell (empty: none); given in the next tracking pass
        vectorField pendingUCorrection_;


    // Private Member Functions

        SpinningCloud(const SpinningCloud&) = delete;

        //- The step's sums over the parcels as they are now, in a pass of
        //  its own (cloud totals global)
        void sumParcels(parcelSums& sums) const;

        //- FatalError unless every parcel the cloud counts was summed, i.e.
        //  is linked in its list (sums of this processor's parcels)
        void checkParcelCount(const parcelSums& sums) const;

        void operator=(const SpinningCloud&) = delete;

        //- Set the cloud's own sub-models
        void setModels();

        //- Stop with a clear message on impossible parcel properties
        void checkParcels() const;


protected:

        //- Reset state of cloud
        void cloudReset(SpinningCloud<CloudType>& c);


public:

    // Constructors

        //- Construct given carrier gas fields
        SpinningCloud
        (
            const word& cloudName,
            const volScalarField& rho,
            const volVectorField& U,
            const volScalarField& mu,
            const dimensionedVector& g,
            bool readFields = true
        );

        //- Copy constructor with new name
        SpinningCloud(SpinningCloud<CloudType>& c, const word& name);

        //- Copy constructor with new name - creates bare cloud
        SpinningCloud
        (
            const fvMesh& mesh,
            const word& name,
            const SpinningCloud<CloudType>& c
        );

        virtual autoPtr<Cloud<parcelType>> clone(const word& name)
        {
            return autoPtr<Cloud<parcelType>>(new SpinningCloud(*this, name));
        }

        virtual autoPtr<Cloud<parcelType>> cloneBare(const word& name) const
        {
            return autoPtr<Cloud<parcelType>>
            (
                new SpinningCloud(this->mesh(), name, *this)
            );
        }


    //- Destructor
    virtual ~SpinningCloud() = default;


    // Member Functions

        // Access

            //- The fluid torque model
            inline const ParticleTorqueModel<SpinningCloud<CloudType>>&
                torque() const;

            //- Stored tet geometry for the tracking, nullptr when not used
            inline const stationaryTetCache* tetCache() const;

            //- The forces without virtual dispatch, nullptr when not used
            inline const SeedForceList<CloudType>* seedForces() const;

            //- Eq. 16: solid volume fraction per cell, as
            //  KinematicCloud::theta, from the sums of this step
            virtual const tmp<volScalarField> theta() const;

            //- The sums over the parcels as they are now (cloud totals
            //  global)
            const parcelSums& sums();



        // Cloud evolution functions

            //- Give the parcels of each cell the velocity change dUp[cell]
            //  at the start of the next tracking pass (no pass of its
            //  own), or now if applyVelocityCorrection() is called first
            void correctVelocities(const vectorField& dUp);

            //- Give the parcels a pending velocity correction now (before
            //  they are written or read outside the cloud)
            void applyVelocityCorrection();

            //- The velocity correction per cell still to be given to the
            //  parcels (empty: none)
            const vectorField& pendingVelocityCorrection() const
            {
                return pendingUCorrection_;
            }

            void storeState();

            void restoreState();

            //- Evolve the cloud
            void evolve();

            //- Particle motion, with the torque model's fields cached
            template<class TrackCloudType>
            void motion
            (
                TrackCloudType& cloud,
                typename parcelType::trackingData& td
            );

            //- Cloud::move on a static mesh with the same result: the
            //  step fractions are reset in the tracking pass rather than
            //  in a pass of their own, and after a processor transfer only
            //  the parcels received are tracked on, not the whole cloud
            //  again (each pass over the parcels is a trip through memory)
            template<class TrackCloudType>
            void moveParcels
            (
                TrackCloudType& cloud,
                typename parcelType::trackingData& td,
                const scalar trackTime
            );


        // I-O

            //- Write the parcel fields (and reorder at the next motion)
            virtual void writeFields() const;

            //- Print cloud information; the same pass over the parcels
            //  sums their volume and mass per cell
            void info();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "SpinningCloudI.H"

#ifdef NoRepository
    #include "SpinningCloud.C"
#endif

#endif

// ************************************************************************* //
