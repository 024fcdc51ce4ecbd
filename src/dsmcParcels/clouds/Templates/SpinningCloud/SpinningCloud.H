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
    The cloud of Tanaka et al.'s riser: the fluid torque on the spin of
    SpinningParcels (Eq. 8), the parcels' forces through one list
    (ParcelForceList), and the parcel-level quantities the coupled solver
    needs each step, from the cloud's sums (spinningCloudSums), which it
    registers with the tracking pass of the layer below it:

      - theta: the solid volume fraction per cell (Eq. 16);
      - returnDragMomentum: Eq. 17's momentum exchange closed to round-off
        (the drag momentum the gas took implicitly, given to the parcels at
        the start of their next move, a start-of-step change of the pass);
      - maxCollisionFrequency: the largest hard-sphere collision frequency
        of a cell, the mean of Eq. 1's P_i per unit time, for the step;
      - minRelaxationTime: the smallest Stokes relaxation time, for the
        step;
      - meanParticleVelocity: the cell mean of the particle velocity;
      - parcelMass, parcelMomentum: the cloud's totals.

    Everything else (forces, the DSMC collision stage as the stochastic
    collision model, injection, patch interaction) is the kinematic cloud's
    own run-time selection.  On the cloud's general paths (generalPaths)
    the forces are ParticleForceList's virtual calls and the gas values
    KinematicParcel's interpolations.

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
#include "ParcelForceList.H"
#include "gasCellValues.H"
#include "spinningCloudSums.H"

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

        //- The parcels' force list
        typedef ParcelForceList<typename CloudType::kinematicCloudType>
            parcelForceListType;


private:

    // Private data

        //- Cloud copy pointer
        autoPtr<SpinningCloud<CloudType>> cloudCopyPtr_;

        //- Fluid torque model
        autoPtr<ParticleTorqueModel<SpinningCloud<CloudType>>> torqueModel_;

        //- The particle forces as the parcels call them
        autoPtr<parcelForceListType> parcelForces_;

        //- The gas values of the parcels' cells during the motion
        gasCellValues gasCells_;

        //- The dispersion model changes the gas velocity a parcel sees
        //  (not NoDispersion), as of the start of the motion
        bool disperse_ = true;

        //- The sums over the parcels, taken in the tracking pass
        spinningCloudSums<parcelType> sums_;

        //- Eq. 17's drag momentum still to be given to the parcels: a
        //  velocity change per cell, given at the start of their next move
        //  (a start-of-step change of the tracking pass) rather than in a
        //  pass of its own
        class dragReturn
        :
            public trackingPass<parcelType>::startOfStep
        {
            //- Per cell: the change still to be given (empty: none)
            vectorField dU_;

        public:

            explicit dragReturn(trackingPass<parcelType>& pass)
            :
                trackingPass<parcelType>::startOfStep(pass)
            {}

            //- The change per cell still to be given (empty: none)
            const vectorField& dU() const
            {
                return dU_;
            }

            //- Add dU per cell to the change
            void add(const vectorField& dU)
            {
                if (dU_.empty())
                {
                    dU_ = dU;
                }
                else
                {
                    dU_ += dU;
                }
            }

            virtual bool pending() const
            {
                return dU_.size();
            }

            virtual void apply(parcelType& p) const
            {
                p.U() += dU_[p.cell()];
            }

            virtual void given()
            {
                dU_.clear();
            }
        };

        dragReturn dragReturn_;


    // Private Member Functions

        SpinningCloud(const SpinningCloud&) = delete;

        void operator=(const SpinningCloud&) = delete;

        //- Set the cloud's own sub-models
        void setModels();

        //- The parcels' force list: direct calls unless on the general
        //  paths, or a force is not one of the library's
        void setParcelForces(const bool report);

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

            //- The particle forces as the parcels call them
            inline const parcelForceListType& parcelForces() const;

            //- The gas values of the parcels' cells, read directly during
            //  the motion where they are interpolated by cell
            inline const gasCellValues& gasCells() const;

            //- The parcels call the dispersion model (it is not none)
            inline bool disperse() const;


        // What the coupled solver asks of the parcels (from the sums)

            //- Eq. 16: solid volume fraction per cell, as
            //  KinematicCloud::theta
            const tmp<volScalarField> theta() const;

            //- Mass of the physical particles [kg] (global)
            scalar parcelMass() const;

            //- Their momentum [kg m/s] (global)
            vector parcelMomentum() const;

            //- Eq. 17: the gas took the implicit part of the drag with its
            //  new velocity Uc while the parcels moved with the old one;
            //  give the parcels of each cell the opposite momentum, shared
            //  by mass, at the next tracking pass (now if the cloud is
            //  written this step).  Returns the momentum given (global).
            vector returnDragMomentum(const volVectorField& Uc);

            //- The same with the momentum the parcels of each cell are
            //  given (the gas took cellMomentum[celli] from them
            //  implicitly): how a coupling filter returns its share
            //  (dsmcParcelFoam's returnDragMomentum.H)
            vector returnCellDragMomentum(const vectorField& cellMomentum);

            //- Largest hard-sphere collision frequency of a cell [1/s],
            //  nu = 4 n d^2 sqrt(pi theta), the parcels' pending velocity
            //  change included
            scalar maxCollisionFrequency() const;

            //- Smallest Stokes relaxation time rho d^2/(18 mu) [s] (global)
            scalar minRelaxationTime(const scalar mu) const;

            //- Cell mean of the physical particles' velocity
            void meanParticleVelocity(volVectorField& Up) const;


        // Cloud evolution functions

            void storeState();

            void restoreState();

            //- Evolve the cloud
            void evolve();

            //- Particle motion, with the torque model's fields cached and
            //  the gas cell values read directly where they can be
            template<class TrackCloudType>
            void motion
            (
                TrackCloudType& cloud,
                typename parcelType::trackingData& td
            );


        // I-O

            //- Print cloud information (KinematicCloud::info) from the sums,
            //  with the rotational energy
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
