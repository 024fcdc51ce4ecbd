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

#include "SpinningCloud.H"
#include "mathematicalConstants.H"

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
void Foam::SpinningCloud<CloudType>::setParcelForces(const bool report)
{
    parcelForces_.reset
    (
        new parcelForceListType(this->forces(), this->generalPaths())
    );

    if (report)
    {
        Info<< "    " << this->name() << ": particle forces ";
        if (parcelForces_->direct())
        {
            Info<< "called directly" << endl;
        }
        else
        {
            Info<< "through ParticleForceList's virtual calls: "
                << parcelForces_->reason().c_str() << endl;
        }
    }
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
void Foam::SpinningCloud<CloudType>::cloudReset(SpinningCloud<CloudType>& c)
{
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
    parcelForces_(nullptr),
    // The collision frequency's moments where a collision model is selected
    sums_
    (
        this->pass(),
        this->solution().active() && this->stochasticCollision().active()
    ),
    dragReturn_(this->pass())
{
    if (this->solution().active())
    {
        setModels();
        setParcelForces(true);

        if (readFields)
        {
            parcelType::readFields(*this);
            this->deleteLostParticles();
        }

        checkParcels();
    }

    // The sums of the parcels as read, for what the solver asks before the
    // first motion
    this->sumParcels();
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
    parcelForces_(nullptr),
    sums_(this->pass(), c.sums_.collisionMoments()),
    dragReturn_(this->pass())
{
    setParcelForces(false);
    this->sumParcels();
}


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
    parcelForces_(nullptr),
    sums_(this->pass(), false),
    dragReturn_(this->pass())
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

    theta.primitiveFieldRef() = sums_.cells().volume;
    theta.primitiveFieldRef() /= this->mesh().V();
    theta.correctBoundaryConditions();

    return ttheta;
}


template<class CloudType>
Foam::scalar Foam::SpinningCloud<CloudType>::parcelMass() const
{
    return returnReduce(sums_.parcels().mass, sumOp<scalar>());
}


template<class CloudType>
Foam::vector Foam::SpinningCloud<CloudType>::parcelMomentum() const
{
    return returnReduce(sums_.parcels().momentum, sumOp<vector>());
}


template<class CloudType>
Foam::vector Foam::SpinningCloud<CloudType>::returnDragMomentum
(
    const volVectorField& Uc
)
{
    if (this->solution().coupled() && this->solution().semiImplicit("U"))
    {
        // The gas took -UCoeff (U_new - U_old)/(V dt) per cell (cloud.SU,
        // semi-implicit); the correction is of the order of dt/tau_p times
        // the gas velocity change of the step
        const vectorField dUc
        (
            Uc.primitiveField() - Uc.oldTime().primitiveField()
        );
        return returnCellDragMomentum
        (
            vectorField(this->UCoeff().field()*dUc)
        );
    }

    return returnCellDragMomentum(vectorField());
}


template<class CloudType>
Foam::vector Foam::SpinningCloud<CloudType>::returnCellDragMomentum
(
    const vectorField& cellMomentum
)
{
    vector momentumGiven(Zero);

    if (this->solution().coupled() && this->solution().semiImplicit("U"))
    {
        const fvMesh& mesh = this->mesh();
        const scalarField& UCoeff = this->UCoeff().field();
        const scalarField& cellMass = sums_.cells().mass;

        vectorField dUp(mesh.nCells(), Zero);

        // The parcels get all the momentum the gas took, UCoeff*dUc summed
        // over the cells.  A cell whose parcels all left it during the step
        // (UCoeff from their first sub-steps, no mass at the end) hands its
        // share to the parcels of its face neighbours, shared by mass, or
        // where they are empty too, to all parcels: dropping it would lose
        // momentum in proportion to the empty cells, which stiff coupling
        // makes many.  An empty cell's dUp reaches no parcel.
        const labelListList& cellCells = mesh.cellCells();
        vector unplaced(Zero);
        forAll(dUp, celli)
        {
            const vector& momentum = cellMomentum[celli];
            momentumGiven += momentum;
            if (cellMass[celli] > 0)
            {
                dUp[celli] += momentum/cellMass[celli];
                continue;
            }
            if (UCoeff[celli] <= 0)
            {
                continue;
            }
            scalar neighbourMass = 0;
            for (const label nbr : cellCells[celli])
            {
                neighbourMass += cellMass[nbr];
            }
            if (neighbourMass > 0)
            {
                for (const label nbr : cellCells[celli])
                {
                    dUp[nbr] += momentum/neighbourMass;
                }
            }
            else
            {
                unplaced += momentum;
            }
        }
        reduce(unplaced, sumOp<vector>());
        if (magSqr(unplaced) > 0)
        {
            const scalar mass = parcelMass();
            if (mass > 0)
            {
                dUp += unplaced/mass;
            }
        }
        reduce(momentumGiven, sumOp<vector>());

        dragReturn_.add(dUp);
    }

    // The parcels are written as they are now
    if (this->db().time().writeTime())
    {
        this->giveChangesNow();
    }

    return momentumGiven;
}


template<class CloudType>
Foam::scalar Foam::SpinningCloud<CloudType>::maxCollisionFrequency() const
{
    // Maxwellian estimate nu = n pi d^2 <g> = 4 n d^2 sqrt(pi theta), with
    // n the physical number density and theta the one-component velocity
    // variance of the particles in the cell; nu dt is the mean of Eq. 1's
    // P_i.  The pending velocity change dU of a cell (the drag-momentum
    // return) shifts the cell's sums exactly: sum n (U + dU) = nU + n dU,
    // sum n |U + dU|^2 = nU2 + 2 dU.nU + n |dU|^2.
    const scalarField& V = this->mesh().V();
    const vectorField& pendingU = dragReturn_.dU();

    if (!sums_.collisionMoments())
    {
        FatalErrorInFunction
            << "cloud " << this->name() << ": the collision frequency needs"
            << " a stochastic collision model" << exit(FatalError);
    }

    const typename spinningCloudSums<parcelType>::cellSums& cells =
        sums_.cells();
    scalar nuMax = 0;
    forAll(cells.particles, celli)
    {
        const scalar n = cells.particles[celli];
        if (n > 0)
        {
            vector nU = cells.particlesU[celli];
            scalar nU2 = cells.particlesU2[celli];
            if (pendingU.size())
            {
                const vector& dU = pendingU[celli];
                nU2 += 2*(dU & nU) + n*magSqr(dU);
                nU += n*dU;
            }
            const vector Umean = nU/n;
            const scalar theta = max(nU2/n - magSqr(Umean), 0)/3;
            const scalar d2 = cells.particlesD2[celli]/n;
            const scalar nDensity = n/V[celli];

            nuMax = max
            (
                nuMax,
                4*nDensity*d2*Foam::sqrt(constant::mathematical::pi*theta)
            );
        }
    }

    return returnReduce(nuMax, maxOp<scalar>());
}


template<class CloudType>
Foam::scalar Foam::SpinningCloud<CloudType>::minRelaxationTime
(
    const scalar mu
) const
{
    return returnReduce(sums_.totals().minRhoD2, minOp<scalar>())/(18*mu);
}


template<class CloudType>
void Foam::SpinningCloud<CloudType>::meanParticleVelocity
(
    volVectorField& Up
) const
{
    Up.primitiveFieldRef() =
        sums_.cells().particlesU/max(sums_.cells().particles, VSMALL);
    Up.correctBoundaryConditions();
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
        // Parcels injected this step must not receive the drag momentum of
        // the cell they are injected in: given now, before the injection
        bool injecting = this->surfaceFilm().active();
        forAll(this->injectors(), i)
        {
            injecting = injecting || this->injectors()[i].active();
        }
        if (injecting)
        {
            this->giveChangesNow();
        }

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
    torqueModel_->cacheFields(true);
    if (!this->generalPaths())
    {
        gasCells_.set(td);
    }
    disperse_ = this->dispersion().active();
    CloudType::motion(cloud, td);
    gasCells_.clear();
    torqueModel_->cacheFields(false);
}


template<class CloudType>
void Foam::SpinningCloud<CloudType>::info()
{
    // KinematicCloud::info, its sums over the parcels from the tracking pass
    const scalar massInSystem = parcelMass();
    const vector linearMomentum = parcelMomentum();
    const scalar totalParticlePerParcel =
        returnReduce(sums_.totals().nParticle, sumOp<scalar>());
    const scalar linearKineticEnergy =
        returnReduce(sums_.totals().kineticEnergy, sumOp<scalar>());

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
        << returnReduce(sums_.parcels().rotationalEnergy, sumOp<scalar>()) << nl;
}


// ************************************************************************* //
