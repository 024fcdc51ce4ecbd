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

    // The three switches that generalPaths replaces: a case that still
    // sets one would otherwise take the fast paths without a word
    for (const word key : {"cacheTetGeometry", "fastForces", "onePassMotion"})
    {
        if (dict.found(key))
        {
            FatalIOErrorInFunction(dict)
                << "keyword " << key << " is no longer read: generalPaths"
                << " true takes all of OpenFOAM's general paths, false"
                << " (default) all of the fast ones" << exit(FatalIOError);
        }
    }

    generalPaths_ = dict.template getOrDefault<bool>("generalPaths", false);
    reorderInterval_ =
        dict.template getOrDefault<label>("reorderInterval", 100);

    if (generalPaths_)
    {
        Info<< "    " << this->name() << ": OpenFOAM's general paths"
            << " (generalPaths true): the parcels are moved by Cloud::move,"
            << " each sum in a pass of its own" << endl;
    }
    else
    {
        Info<< "    " << this->name() << ": on a static mesh the parcels are"
            << " moved and summed in one pass (generalPaths true for"
            << " OpenFOAM's paths)" << endl;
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
void Foam::StaticMeshTrackingCloud<CloudType>::checkParcelCount() const
{
    if (pass_.nAdded() != this->size())
    {
        FatalErrorInFunction
            << "Cloud " << this->name() << " on processor "
            << Pstream::myProcNo() << " counts " << this->size()
            << " parcels but " << pass_.nAdded() << " are linked in its"
            << " list: the parcel list is broken, stopping before the"
            << " parcels are written" << exit(FatalError);
    }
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
void Foam::StaticMeshTrackingCloud<CloudType>::moveInOnePass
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

    pass_.begin(this->mesh().nCells());

    // The cell occupancy is filled in the order buildCellOccupancy gives
    // (the cloud's list order: parcels kept in the first pass, then the
    // received ones as they are appended)
    List<DynamicList<parcelType*>>* occupancy = nullptr;
    if (this->stochasticCollision().active())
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
                pass_.startStep(p);
            }

            const bool keepParticle = p.move(cloud, td, trackTime);

            if (keepParticle)
            {
                if (!td.switchProcessor)
                {
                    pass_.add(p);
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

    pass_.end();
    checkParcelCount();

    occupancySize_ = occupancy ? this->size() : -1;
}


template<class CloudType>
template<class TrackCloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::moveByCloudMove
(
    TrackCloudType& cloud,
    typename parcelType::trackingData& td
)
{
    occupancySize_ = -1;
    pass_.giveChanges(*this);
    CloudType::motion(cloud, td);
    sumParcels();
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

template<class CloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::cloudReset
(
    StaticMeshTrackingCloud<CloudType>& c
)
{
    occupancySize_ = -1;
    CloudType::cloudReset(c);
    sumParcels();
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
    generalPaths_(false),
    tracker_(),
    reorderInterval_(100),
    lastReorderIndex_(-1),
    reorderAfterWrite_(false),
    pass_(trackingPass<parcelType>::New(*this)),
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
    generalPaths_(c.generalPaths_),
    tracker_(),
    reorderInterval_(c.reorderInterval_),
    lastReorderIndex_(c.lastReorderIndex_),
    reorderAfterWrite_(c.reorderAfterWrite_),
    pass_(trackingPass<parcelType>::New(*this)),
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
    generalPaths_(c.generalPaths_),
    tracker_(),
    reorderInterval_(c.reorderInterval_),
    lastReorderIndex_(c.lastReorderIndex_),
    reorderAfterWrite_(c.reorderAfterWrite_),
    pass_(trackingPass<parcelType>::New(*this)),
    occupancySize_(-1)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::sumParcels()
{
    pass_.sum(*this, this->mesh().nCells());
    checkParcelCount();
}


template<class CloudType>
void Foam::StaticMeshTrackingCloud<CloudType>::giveChangesNow()
{
    if (pass_.giveChanges(*this))
    {
        sumParcels();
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

    if (tracker_.update(mesh, generalPaths_))
    {
        Info<< "    " << this->name() << ": tracking inside tets with the"
            << " stored tet geometry (" << tracker_.bytes()/1048576.0
            << " MiB)" << endl;
    }

    // In both paths, so that the general path leaves the list order, and
    // so the pairs a collision model draws, as they are
    reorderIfDue();

    if (!generalPaths_ && !mesh.moving() && !mesh.changing())
    {
        // KinematicCloud::motion with moveInOnePass for Cloud::move
        td.part() = parcelType::trackingData::tpLinearTrack;
        moveInOnePass(cloud, td, this->solution().trackTime());
        if (occupancySize_ < 0)
        {
            this->updateCellOccupancy();
        }
    }
    else
    {
        moveByCloudMove(cloud, td);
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


// ************************************************************************* //
