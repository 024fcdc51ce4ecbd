/*---------------------------------------------------------------------------*\
  dsmcParcelFoam: gas-solid flows with particle clusters (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "SpinningCloud.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::SpinningCloud<CloudType>::setModels()
{
    torqueModel_.reset
    (
        ParticleTorqueModel<SpinningCloud<CloudType>>::New
        (
            this->subModelProperties(),
            *this
        ).ptr()
    );
}


template<class CloudType>
void Foam::SpinningCloud<CloudType>::checkParcels() const
{
    const dictionary& constDict =
        this->particleProperties().subDict("constantProperties");

    if (this->constProps().rho0() <= 0)
    {
        FatalIOErrorInFunction(constDict)
            << "rho0 must be positive, not " << this->constProps().rho0()
            << exit(FatalIOError);
    }

    // The parcel files the cloud was read from (per-parcel fields d, rho,
    // nParticle): a bad value stops the run with the file and field named
    const fileName cloudDir
    (
        this->time().path()/this->time().timeName()/cloud::prefix/this->name()
    );

    for (const parcelType& p : *this)
    {
        const scalar values[3] = {p.d(), p.rho(), p.nParticle()};
        const char* names[3] = {"d", "rho", "nParticle"};

        for (label i = 0; i < 3; ++i)
        {
            if (!(values[i] > 0))
            {
                FatalIOError
                (
                    FUNCTION_NAME,
                    __FILE__,
                    __LINE__,
                    cloudDir/names[i]
                )
                    << "Parcel " << p.origId() << " (origProcId "
                    << p.origProc() << ") of cloud " << this->name()
                    << " has " << names[i] << " = " << values[i]
                    << ": field " << names[i]
                    << " must be positive for every parcel"
                    << exit(FatalIOError);
            }
        }
    }
}


template<class CloudType>
void Foam::SpinningCloud<CloudType>::sumCells
(
    scalarField& volume,
    scalarField& mass
) const
{
    volume.setSize(this->mesh().nCells());
    mass.setSize(this->mesh().nCells());
    volume = Zero;
    mass = Zero;

    for (const parcelType& p : *this)
    {
        const label celli = p.cell();
        volume[celli] += p.nParticle()*p.volume();
        mass[celli] += p.nParticle()*p.mass();
    }
}


template<class CloudType>
void Foam::SpinningCloud<CloudType>::cloudReset(SpinningCloud<CloudType>& c)
{
    cellSumsValid_ = false;
    CloudType::cloudReset(c);
    torqueModel_.reset(c.torqueModel_.ptr());
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SpinningCloud<CloudType>::SpinningCloud
(
    const word& cloudName,
    const volScalarField& rho,
    const volVectorField& U,
    const volScalarField& mu,
    const dimensionedVector& g,
    bool readFields
)
:
    CloudType(cloudName, rho, U, mu, g, false),
    cloudCopyPtr_(nullptr),
    torqueModel_(nullptr),
    cacheTetGeometry_
    (
        this->solution().dict().template getOrDefault<bool>
        (
            "cacheTetGeometry",
            true
        )
    ),
    tetCache_(nullptr),
    reorderInterval_
    (
        this->solution().dict().template getOrDefault<label>
        (
            "reorderInterval",
            20
        )
    ),
    lastReorderIndex_(-1),
    reorderAfterWrite_(false),
    cellParcelVolume_(),
    cellParcelMass_(),
    cellSumsValid_(false)
{
    if (reorderInterval_ < 0)
    {
        FatalIOErrorInFunction(this->solution().dict())
            << "reorderInterval must be 0 (never) or a positive number of"
            << " time steps, not " << reorderInterval_
            << exit(FatalIOError);
    }

    if (this->solution().active())
    {
        setModels();

        if (readFields)
        {
            parcelType::readFields(*this);
            this->deleteLostParticles();
        }

        checkParcels();
    }
}


template<class CloudType>
Foam::SpinningCloud<CloudType>::SpinningCloud
(
    SpinningCloud<CloudType>& c,
    const word& name
)
:
    CloudType(c, name),
    cloudCopyPtr_(nullptr),
    torqueModel_(c.torqueModel_->clone()),
    cacheTetGeometry_(c.cacheTetGeometry_),
    tetCache_(nullptr),
    reorderInterval_(c.reorderInterval_),
    lastReorderIndex_(c.lastReorderIndex_),
    reorderAfterWrite_(c.reorderAfterWrite_),
    cellParcelVolume_(),
    cellParcelMass_(),
    cellSumsValid_(false)
{}


template<class CloudType>
Foam::SpinningCloud<CloudType>::SpinningCloud
(
    const fvMesh& mesh,
    const word& name,
    const SpinningCloud<CloudType>& c
)
:
    CloudType(mesh, name, c),
    cloudCopyPtr_(nullptr),
    torqueModel_(nullptr),
    cacheTetGeometry_(c.cacheTetGeometry_),
    tetCache_(nullptr),
    reorderInterval_(c.reorderInterval_),
    lastReorderIndex_(c.lastReorderIndex_),
    reorderAfterWrite_(c.reorderAfterWrite_),
    cellParcelVolume_(),
    cellParcelMass_(),
    cellSumsValid_(false)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
const Foam::tmp<Foam::volScalarField>
Foam::SpinningCloud<CloudType>::theta() const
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

    if (cellSumsValid_)
    {
        theta.primitiveFieldRef() = cellParcelVolume_;
    }
    else
    {
        scalarField mass;
        sumCells(theta.primitiveFieldRef(), mass);
    }

    theta.primitiveFieldRef() /= this->mesh().V();
    theta.correctBoundaryConditions();

    return ttheta;
}


template<class CloudType>
Foam::tmp<Foam::scalarField> Foam::SpinningCloud<CloudType>::cellMass() const
{
    if (cellSumsValid_)
    {
        return tmp<scalarField>::New(cellParcelMass_);
    }

    scalarField volume;
    tmp<scalarField> tmass(new scalarField);
    sumCells(volume, tmass.ref());
    return tmass;
}


template<class CloudType>
void Foam::SpinningCloud<CloudType>::storeState()
{
    cloudCopyPtr_.reset
    (
        static_cast<SpinningCloud<CloudType>*>
        (
            clone(this->name() + "Copy").ptr()
        )
    );
}


template<class CloudType>
void Foam::SpinningCloud<CloudType>::restoreState()
{
    cloudReset(cloudCopyPtr_());
    cloudCopyPtr_.clear();
}


template<class CloudType>
void Foam::SpinningCloud<CloudType>::evolve()
{
    if (this->solution().canEvolve())
    {
        typename parcelType::trackingData td(*this);
        this->solve(*this, td);
    }
}


template<class CloudType>
template<class TrackCloudType>
void Foam::SpinningCloud<CloudType>::motion
(
    TrackCloudType& cloud,
    typename parcelType::trackingData& td
)
{
    const polyMesh& mesh = this->mesh();

    if (!cacheTetGeometry_ || mesh.moving())
    {
        tetCache_.clear();
    }
    else if (!tetCache_.valid() || mesh.changing())
    {
        tetCache_.reset(new stationaryTetCache(mesh));

        Info<< "    " << this->name() << ": tracking inside tets with the"
            << " stored tet geometry (" << tetCache_->bytes()/1048576.0
            << " MiB; cacheTetGeometry false to use the general path only)"
            << endl;
    }

    // Parcels in cell order (static meshes): at the first motion of a
    // run, after each write of the cloud and every reorderInterval time
    // steps (absolute time indices), so that a restart from any written
    // time reorders exactly as the continuous run did
    const bool staticMesh = !mesh.moving() && !mesh.changing();
    const label timeIndex = this->db().time().timeIndex();
    if
    (
        reorderInterval_ > 0
     && staticMesh
     && (
            lastReorderIndex_ < 0
         || reorderAfterWrite_
         || timeIndex % reorderInterval_ == 0
        )
    )
    {
        reorderParcelsByCell(*this, mesh.nCells());
        this->updateCellOccupancy();
        lastReorderIndex_ = timeIndex;
        reorderAfterWrite_ = false;
    }

    cellSumsValid_ = false;

    torqueModel_->cacheFields(true);
    if (staticMesh)
    {
        // KinematicCloud::motion with moveParcels for Cloud::move
        td.part() = parcelType::trackingData::tpLinearTrack;
        moveParcels(cloud, td, this->solution().trackTime());
        this->updateCellOccupancy();
    }
    else
    {
        CloudType::motion(cloud, td);
    }
    torqueModel_->cacheFields(false);
}


template<class CloudType>
template<class TrackCloudType>
void Foam::SpinningCloud<CloudType>::moveParcels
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
            }

            const bool keepParticle = p.move(cloud, td, trackTime);

            if (keepParticle)
            {
                if (td.switchProcessor)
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
        // Cloud::move would have appended them
        while (received.size())
        {
            this->addParticle(received.removeHead());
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
}


template<class CloudType>
void Foam::SpinningCloud<CloudType>::writeFields() const
{
    CloudType::writeFields();
    reorderAfterWrite_ = true;
}


template<class CloudType>
void Foam::SpinningCloud<CloudType>::info()
{
    // KinematicCloud::info with its four sums over the parcels (and the
    // rotational energy) taken in one pass; each sum in the same order.
    // The same pass sums the volume and mass per cell (theta, cellMass).
    const label nCells = this->mesh().nCells();
    cellParcelVolume_.setSize(nCells);
    cellParcelMass_.setSize(nCells);
    cellParcelVolume_ = Zero;
    cellParcelMass_ = Zero;

    scalar massInSystem = 0;
    vector linearMomentum(Zero);
    scalar totalParticlePerParcel = 0;
    scalar linearKineticEnergy = 0;
    scalar rotationalKineticEnergy = 0;

    for (const parcelType& p : *this)
    {
        const scalar np = p.nParticle();
        const scalar m = p.mass();
        const label celli = p.cell();

        cellParcelVolume_[celli] += np*p.volume();
        cellParcelMass_[celli] += np*m;

        massInSystem += np*m;
        linearMomentum += np*m*p.U();
        totalParticlePerParcel += np;
        linearKineticEnergy += np*0.5*m*(p.U() & p.U());
        rotationalKineticEnergy +=
            0.5*np*p.momentOfInertia()*magSqr(p.omega());
    }

    cellSumsValid_ = true;

    reduce(massInSystem, sumOp<scalar>());
    reduce(linearMomentum, sumOp<vector>());
    reduce(totalParticlePerParcel, sumOp<scalar>());
    reduce(linearKineticEnergy, sumOp<scalar>());
    reduce(rotationalKineticEnergy, sumOp<scalar>());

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

    Info<< "    Rotational kinetic energy       = "
        << rotationalKineticEnergy << nl;
}


// ************************************************************************* //
