/*---------------------------------------------------------------------------*\
  dsmcParcelFoam: gas-solid flows with particle clusters (OpenFOAM v1912)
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

        //- Put the parcels in cell order (list and memory) every this many
        //  time steps (solution dictionary keyword reorderInterval,
        //  default 20; 0: never), on static meshes.  See
        //  reorderParcelsByCell.H.
        label reorderInterval_;

        //- Time index of the last reordering (-1: none yet)
        label lastReorderIndex_;

        //- The cloud was written since the last reordering
        mutable bool reorderAfterWrite_;

        //- Per cell: volume and mass of the physical particles, summed in
        //  the pass over the parcels that info() takes after each
        //  evolution, so that theta() and cellMass() need no pass of their
        //  own
        scalarField cellParcelVolume_;
        scalarField cellParcelMass_;

        //- Whether those sums are of the parcels as they are now (reset
        //  when the parcels move)
        bool cellSumsValid_;


    // Private Member Functions

        SpinningCloud(const SpinningCloud&) = delete;

        //- Sum the physical particles' volume and mass per cell
        void sumCells(scalarField& volume, scalarField& mass) const;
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

            //- Eq. 16: solid volume fraction per cell, as
            //  KinematicCloud::theta (same sums in the same order), from
            //  the sums of the last info() if the parcels have not moved
            //  since
            virtual const tmp<volScalarField> theta() const;

            //- Mass of the physical particles in each cell [kg]
            tmp<scalarField> cellMass() const;

            //- Total rotational kinetic energy of the parcels on this
            //  processor (physical particles, nParticle weighted)
            inline scalar rotationalKineticEnergyOfSystem() const;


        // Cloud evolution functions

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
