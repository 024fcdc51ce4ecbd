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
\*---------------------------------------------------------------------------*/

#include "StaticMeshTrackingCloud.H"
#include "clockTime.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::readControls()
{
    const dictionary& dict = this->solution().dict();

    cacheTetGeometry_ =
        dict.template getOrDefault<bool>("cacheTetGeometry", true);
    reorderInterval_ =
        dict.template getOrDefault<label>("reorderInterval", 100);
    onePassMotion_ =
        dict.template getOrDefault<bool>("onePassMotion", true);

    if (onePassMotion_)
    {
        Info<< "    " << this->name() << ": on a static mesh the parcels are"
            << " moved and summed in one pass (onePassMotion false for"
            << " Cloud::move and a pass of its own for each sum)" << endl;
    }
    else
    {
        Info<< "    " << this->name() << ": the parcels are moved by"
            << " Cloud::move, each sum in a pass of its own (onePassMotion"
            << " false)" << endl;
    }

    if (reorderInterval_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "reorderInterval must be 0 (never) or a positive number of"
            << " time steps, not " << reorderInterval_
            << exit(FatalIOError);
    }
}


template<class CloudType>
bool Foam::StaticMeshTrackingCloud<CloudType>::collisionModelActive() const
{
    return this->stochasticCollision().active();
}


template<class CloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::checkParcelCount
(
    const parcelSums& sums
) const
{
    if (sums.nParcels != this->size())
    {
        FatalErrorInFunction
            << "Cloud " << this->name() << " on processor "
            << Pstream::myProcNo() << " counts " << this->size()
            << " parcels but " << sums.nParcels << " are linked in its"
            << " list: the parcel list is broken, stopping before the"
            << " parcels are written" << exit(FatalError);
    }
}


template<class CloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::addParcels(parcelSums& sums) const
{
    sums.reset(this->mesh().nCells(), collisionModelActive());
    for (const parcelType& p : *this)
    {
        sums.add(p);
    }
}


template<class CloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::sumParcels(parcelSums& sums) const
{
    addParcels(sums);
    checkParcelCount(sums);
    sums.reduce();
}


template<class CloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::reorderIfDue()
{
    const label timeIndex = this->db().time().timeIndex();
    if
    (
        reorderInterval_ > 0
     && (
            lastReorderIndex_ < 0
         || reorderAfterWrite_
         || timeIndex % reorderInterval_ == 0
        )
    )
    {
        const clockTime clock;
        const label nMoved = reorderParcelsByCell(*this, this->mesh().nCells());
        this->updateCellOccupancy();
        lastReorderIndex_ = timeIndex;
        reorderAfterWrite_ = false;

        Info<< "    " << this->name() << ": parcels put in cell order ("
            << returnReduce(nMoved, sumOp<label>()) << " moved, "
            << clock.elapsedTime() << " s)" << endl;
    }
}


template<class CloudType>
template<class TrackCloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::moveParcels
(
    TrackCloudType& cloud,
    typename parcelType::trackingData& td,
    const scalar trackTime
)
{
    // As Cloud::move (v1912), operation for operation on each parcel
    const polyBoundaryMesh& pbm = this->pMesh().boundaryMesh();
    const globalMeshData& pData = this->pMesh().globalData();
    const labelList& procPatches = pData.processorPatches();
    const labelList& procPatchNeighbours = pData.processorPatchNeighbours();
    const labelList& neighbourProcs = pData[Pstream::myProcNo()];

    labelList neighbourProcIndices(Pstream::nProcs(), -1);
    forAll(neighbourProcs, i)
    {
        neighbourProcIndices[neighbourProcs[i]] = i;
    }

    List<IDLList<parcelType>> particleTransferLists(neighbourProcs.size());
    List<DynamicList<label>> patchIndexTransferLists(neighbourProcs.size());
    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);

    // Parcels received in the last exchange, still to be tracked
    IDLList<parcelType> received;
    bool firstPass = true;

    // The pending velocity correction is given in the first pass, before
    // each parcel moves out of its cell
    const vectorField pendingU(std::move(pendingUCorrection_));
    pendingUCorrection_.clear();

    // The step's sums are taken here, each parcel after its move.  Nothing
    // changes the parcels after the tracking but a collision model: with
    // one, the sums carry its moments and majorants, it reads the cell
    // occupancy filled here, and it corrects the sums for the parcels it
    // changes
    const bool collides = collisionModelActive();
    sums_.reset(this->mesh().nCells(), collides);

    // The cell occupancy (the collision model's parcels per cell) is
    // filled here, in the order buildCellOccupancy gives (the cloud's list
    // order: parcels kept in the first pass, then the received ones as
    // they are appended), instead of in a pass of its own after the motion
    List<DynamicList<parcelType*>>* occupancy = nullptr;
    if (collides)
    {
        occupancy = &this->cellOccupancy();
        for (DynamicList<parcelType*>& cellParcels : *occupancy)
        {
            cellParcels.clear();
        }
    }

    while (true)
    {
        particleTransferLists = IDLList<parcelType>();
        forAll(patchIndexTransferLists, i)
        {
            patchIndexTransferLists[i].clear();
        }

        // The first pass tracks the whole cloud, the later ones only the
        // parcels just received (Cloud::move loops over the whole cloud
        // again, where every parcel but those has finished its step)
        IDLList<parcelType>& tracked =
            firstPass ? static_cast<IDLList<parcelType>&>(*this) : received;

        for (parcelType& p : tracked)
        {
            if (firstPass)
            {
                p.stepFraction() = 0;
                if (pendingU.size())
                {
                    p.U() += pendingU[p.cell()];
                }
            }

            const bool keepParticle = p.move(cloud, td, trackTime);

            if (keepParticle)
            {
                if (!td.switchProcessor)
                {
                    sums_.add(p);
                    if (occupancy)
                    {
                        (*occupancy)[p.cell()].append(&p);
                    }
                }
                else
                {
                    const label patchi = p.patch();
                    const label n = neighbourProcIndices
                    [
                        refCast<const processorPolyPatch>
                        (
                            pbm[patchi]
                        ).neighbProcNo()
                    ];

                    p.prepareForParallelTransfer();

                    particleTransferLists[n].append(tracked.remove(&p));
                    patchIndexTransferLists[n].append
                    (
                        procPatchNeighbours[patchi]
                    );
                }
            }
            else
            {
                delete tracked.remove(&p);
            }
        }

        // Tracked parcels received join the cloud at its end, in the order
        // Cloud::move would have appended them.  Not removeHead(): in
        // v1912 it leaves first_/last_ on the removed parcel when it was
        // the only one (the last link points to itself), so the next
        // exchange would append to that stale link, i.e. splice the new
        // parcels into the cloud's own list and lose the parcels after it
        while (received.size())
        {
            this->addParticle(received.remove(received.first()));
        }
        firstPass = false;

        if (!Pstream::parRun())
        {
            break;
        }

        pBufs.clear();

        forAll(particleTransferLists, i)
        {
            if (particleTransferLists[i].size())
            {
                UOPstream particleStream(neighbourProcs[i], pBufs);

                particleStream
                    << patchIndexTransferLists[i]
                    << particleTransferLists[i];
            }
        }

        labelList allNTrans(Pstream::nProcs());
        pBufs.finishedSends(allNTrans);

        bool transferred = false;
        for (const label n : allNTrans)
        {
            if (n)
            {
                transferred = true;
                break;
            }
        }
        reduce(transferred, orOp<bool>());

        if (!transferred)
        {
            break;
        }

        for (const label neighbProci : neighbourProcs)
        {
            const label nRec = allNTrans[neighbProci];

            if (nRec)
            {
                UIPstream particleStream(neighbProci, pBufs);

                labelList receivePatchIndex(particleStream);

                IDLList<parcelType> newParticles
                (
                    particleStream,
                    typename parcelType::iNew(this->pMesh())
                );

                label pI = 0;
                for (parcelType& newp : newParticles)
                {
                    const label patchi = procPatches[receivePatchIndex[pI++]];

                    newp.correctAfterParallelTransfer(patchi, td);

                    received.append(newParticles.remove(&newp));
                }
            }
        }
    }

    if (collides)
    {
        sumsState_ = sumsState::ofMotion;
    }
    else
    {
        checkParcelCount(sums_);
        sums_.reduce();
        sumsState_ = sumsState::current;
    }

    occupancySize_ = occupancy ? this->size() : -1;
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

template<class CloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::cloudReset(StaticMeshTrackingCloud<CloudType>& c)
{
    sumsState_ = sumsState::stale;
    pendingUCorrection_.clear();
    occupancySize_ = -1;
    CloudType::cloudReset(c);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::StaticMeshTrackingCloud<CloudType>::StaticMeshTrackingCloud
(
    const word& cloudName,
    const volScalarField& rho,
    const volVectorField& U,
    const volScalarField& mu,
    const dimensionedVector& g,
    bool readFields
)
:
    CloudType(cloudName, rho, U, mu, g, readFields),
    cacheTetGeometry_(true),
    tracker_(),
    reorderInterval_(100),
    onePassMotion_(true),
    lastReorderIndex_(-1),
    reorderAfterWrite_(false),
    sums_(),
    sumsState_(sumsState::stale),
    pendingUCorrection_(),
    occupancySize_(-1)
{
    readControls();
}


template<class CloudType>
Foam::StaticMeshTrackingCloud<CloudType>::StaticMeshTrackingCloud
(
    StaticMeshTrackingCloud<CloudType>& c,
    const word& name
)
:
    CloudType(c, name),
    cacheTetGeometry_(c.cacheTetGeometry_),
    tracker_(),
    reorderInterval_(c.reorderInterval_),
    onePassMotion_(c.onePassMotion_),
    lastReorderIndex_(c.lastReorderIndex_),
    reorderAfterWrite_(c.reorderAfterWrite_),
    sums_(),
    sumsState_(sumsState::stale),
    pendingUCorrection_(),
    occupancySize_(-1)
{}


template<class CloudType>
Foam::StaticMeshTrackingCloud<CloudType>::StaticMeshTrackingCloud
(
    const fvMesh& mesh,
    const word& name,
    const StaticMeshTrackingCloud<CloudType>& c
)
:
    CloudType(mesh, name, c),
    cacheTetGeometry_(c.cacheTetGeometry_),
    tracker_(),
    reorderInterval_(c.reorderInterval_),
    onePassMotion_(c.onePassMotion_),
    lastReorderIndex_(c.lastReorderIndex_),
    reorderAfterWrite_(c.reorderAfterWrite_),
    sums_(),
    sumsState_(sumsState::stale),
    pendingUCorrection_(),
    occupancySize_(-1)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
const Foam::parcelSums& Foam::StaticMeshTrackingCloud<CloudType>::sums()
{
    if (sumsState_ != sumsState::current)
    {
        sumParcels(sums_);
        sumsState_ = sumsState::current;
    }
    return sums_;
}


template<class CloudType>
Foam::parcelSums& Foam::StaticMeshTrackingCloud<CloudType>::collisionSums()
{
    if (sumsState_ != sumsState::ofMotion)
    {
        // Not taken in the tracking pass (moving mesh, onePassMotion
        // false), or read and reduced since: taken here, as it takes them
        addParcels(sums_);
    }
    sumsState_ = sumsState::stale;
    return sums_;
}


template<class CloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::endSums()
{
    checkParcelCount(sums_);
    sums_.reduce();
    sumsState_ = sumsState::current;
}


template<class CloudType>
const Foam::tmp<Foam::volScalarField>
Foam::StaticMeshTrackingCloud<CloudType>::theta() const
{
    tmp<volScalarField> ttheta
    (
        new volScalarField
        (
            IOobject
            (
                this->name() + ":theta",
                this->db().time().timeName(),
                this->db(),
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            this->mesh(),
            dimensionedScalar(dimless, Zero),
            extrapolatedCalculatedFvPatchScalarField::typeName
        )
    );
    volScalarField& theta = ttheta.ref();

    if (sumsState_ == sumsState::current)
    {
        theta.primitiveFieldRef() = sums_.cellVolume;
    }
    else
    {
        parcelSums sums;
        sumParcels(sums);
        theta.primitiveFieldRef() = sums.cellVolume;
    }

    theta.primitiveFieldRef() /= this->mesh().V();
    theta.correctBoundaryConditions();

    return ttheta;
}


template<class CloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::correctVelocities(const vectorField& dUp)
{
    if (pendingUCorrection_.empty())
    {
        pendingUCorrection_ = dUp;
    }
    else
    {
        pendingUCorrection_ += dUp;
    }
}


template<class CloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::applyVelocityCorrection()
{
    if (pendingUCorrection_.size())
    {
        for (parcelType& p : *this)
        {
            p.U() += pendingUCorrection_[p.cell()];
        }
        pendingUCorrection_.clear();
        sumsState_ = sumsState::stale;
    }
}


template<class CloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::applyVelocityCorrectionBeforeInjection()
{
    bool injecting = this->surfaceFilm().active();
    forAll(this->injectors(), i)
    {
        injecting = injecting || this->injectors()[i].active();
    }
    if (injecting)
    {
        applyVelocityCorrection();
    }
}


template<class CloudType>
template<class TrackCloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::motion
(
    TrackCloudType& cloud,
    typename parcelType::trackingData& td
)
{
    const polyMesh& mesh = this->mesh();

    if (tracker_.update(mesh, cacheTetGeometry_))
    {
        Info<< "    " << this->name() << ": tracking inside tets with the"
            << " stored tet geometry (" << tracker_.bytes()/1048576.0
            << " MiB; cacheTetGeometry false to use the general path only)"
            << endl;
    }

    sumsState_ = sumsState::stale;

    // In both paths, so that switching onePassMotion leaves the list
    // order, and so the pairs a collision model draws, as they are
    reorderIfDue();

    if (onePassMotion_ && !mesh.moving() && !mesh.changing())
    {
        // KinematicCloud::motion with moveParcels for Cloud::move
        td.part() = parcelType::trackingData::tpLinearTrack;
        moveParcels(cloud, td, this->solution().trackTime());
        if (occupancySize_ < 0)
        {
            this->updateCellOccupancy();
        }
    }
    else
    {
        occupancySize_ = -1;
        applyVelocityCorrection();
        CloudType::motion(cloud, td);
    }
}


template<class CloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::preEvolve()
{
    // The occupancy the tracking pass filled holds until the next motion
    // unless parcels were added or removed since: KinematicCloud::preEvolve
    // (v1912) without its rebuild, a pass over the parcels
    if (occupancySize_ < 0 || occupancySize_ != this->size())
    {
        CloudType::preEvolve();
        return;
    }

    const label nGeometricD = this->mesh().nGeometricD();

    Info<< "\nSolving " << nGeometricD << "-D cloud " << this->name() << endl;

    this->dispersion().cacheFields(true);
    this->forces().cacheFields(true);

    this->pAmbient() = this->constProps().dict().template
        lookupOrDefault<scalar>("pAmbient", this->pAmbient());

    this->functions().preEvolve();
}


template<class CloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::writeFields() const
{
    CloudType::writeFields();
    reorderAfterWrite_ = true;
}


template<class CloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::info()
{
    // KinematicCloud::info with its sums over the parcels taken in the
    // tracking pass or in one pass here
    const parcelSums& sums = this->sums();
    const scalar massInSystem = sums.mass;
    const vector& linearMomentum = sums.momentum;
    const scalar totalParticlePerParcel = sums.nParticle;
    const scalar linearKineticEnergy = sums.kineticEnergy;

    const label nTotParcel = returnReduce(this->size(), sumOp<label>());
    const scalar particlePerParcel =
        nTotParcel ? totalParticlePerParcel/nTotParcel : 0;

    Info<< "Cloud: " << this->name() << nl
        << "    Current number of parcels       = " << nTotParcel << nl
        << "    Current mass in system          = " << massInSystem << nl
        << "    Linear momentum                 = " << linearMomentum << nl
        << "   |Linear momentum|                = " << mag(linearMomentum) << nl
        << "    Linear kinetic energy           = " << linearKineticEnergy << nl
        << "    Average particle per parcel     = " << particlePerParcel << nl;

    this->injectors().info(Info);
    this->surfaceFilm().info(Info);
    this->patchInteraction().info(Info);
}


// ************************************************************************* //
