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

#include "DSMCCollision.H"
#include "CompactListList.H"
#include "Pstream.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::DSMCCollision<CloudType>::DSMCCollision
(
    const dictionary& dict,
    CloudType& owner,
    const word& type
)
:
    StochasticCollisionModel<CloudType>(dict, owner, type),
    impulse_(this->coeffDict()),
    seed_(this->coeffDict().template get<label>("seed")),
    maxSubCycles_
    (
        this->coeffDict().template getOrDefault<label>("maxSubCycles", 100)
    ),
    log_(this->coeffDict().template getOrDefault<bool>("log", true)),
    writeFile_(this->coeffDict().template getOrDefault<bool>("writeFile", true)),
    rnd_(seed_, Pstream::myProcNo(), 0),
    filePtr_(nullptr),
    warnedSubCycle_(false),
    spheres_(),
    weights_()
{
    if (maxSubCycles_ < 1)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "Keyword 'maxSubCycles' in dictionary "
            << this->coeffDict().name() << " is " << maxSubCycles_
            << ", must be >= 1" << exit(FatalIOError);
    }

    // Continue the random sequences of a previous run if their states were
    // stored with the cloud at the start time (same seed, same number of
    // processors).  The cloud's output properties are a global dictionary
    // (the master's copy is read and broadcast), so the states of all
    // processors are stored in one list, each processor taking its own.
    List<string> states;
    label storedSeed = seed_ - 1;
    this->getModelProperty("rngStates", states);
    this->getModelProperty("seed", storedSeed);

    const label timeIndex = owner.db().time().timeIndex();

    if
    (
        states.size() == Pstream::nProcs()
     && storedSeed == seed_
     && returnReduce(rnd_.setState(states[Pstream::myProcNo()]), andOp<bool>())
    )
    {
        Info<< "    " << this->modelType()
            << ": continuing the stored random sequence" << endl;
    }
    else
    {
        // Fresh streams; the time index keeps a start from a later time
        // without stored states from replaying the sequence of time 0
        rnd_.reseed(seed_, Pstream::myProcNo(), timeIndex);
        Info<< "    " << this->modelType() << ": new random sequence, seed "
            << seed_;
        if (states.size() && states.size() != Pstream::nProcs())
        {
            Info<< " (states stored for " << states.size()
                << " processors, running on " << Pstream::nProcs() << ')';
        }
        Info<< endl;
    }

    Info<< "    " << this->modelType() << ": e = " << impulse_.e()
        << ", muF = " << impulse_.muF() << endl;
}


template<class CloudType>
Foam::DSMCCollision<CloudType>::DSMCCollision
(
    const DSMCCollision<CloudType>& cm
)
:
    StochasticCollisionModel<CloudType>(cm),
    impulse_(cm.impulse_),
    seed_(cm.seed_),
    maxSubCycles_(cm.maxSubCycles_),
    log_(cm.log_),
    writeFile_(cm.writeFile_),
    rnd_(cm.rnd_),
    filePtr_(nullptr),
    warnedSubCycle_(cm.warnedSubCycle_),
    spheres_(),
    weights_()
{}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

template<class CloudType>
void Foam::DSMCCollision<CloudType>::snapshot
(
    const UList<parcelType*>& parcels,
    scalar& gBound,
    scalar& cMax,
    scalar& sumC,
    scalar& dMax,
    scalar& wMax,
    scalar& wSum
)
{
    const label N = parcels.size();

    spheres_.setSize(N);
    weights_.setSize(N);

    vector Umean(Zero);
    vector Umin(vector::uniform(GREAT));
    vector Umax(vector::uniform(-GREAT));
    dMax = 0;
    wMax = 0;
    wSum = 0;

    forAll(parcels, k)
    {
        const parcelType& p = *parcels[k];
        spheres_[k] = makeSphere(p);
        weights_[k] = p.nParticle();

        Umean += p.U();
        Umin = min(Umin, p.U());
        Umax = max(Umax, p.U());
        dMax = max(dMax, p.d());
        wMax = max(wMax, weights_[k]);
        wSum += weights_[k];
    }
    Umean /= N;

    cMax = 0;
    sumC = 0;
    forAll(parcels, k)
    {
        const scalar c = mag(spheres_[k].U - Umean);
        cMax = max(cMax, c);
        sumC += c;
    }

    // |U_i - U_j| <= |U_i - Umean| + |U_j - Umean| <= 2 cMax, and
    // |U_i - U_j|^2 <= sum over components of the squared ranges
    gBound = min(2*cMax, mag(Umax - Umin));
}


template<class CloudType>
void Foam::DSMCCollision<CloudType>::collide
(
    typename CloudType::parcelType::trackingData& td,
    const scalar dt
)
{
    CloudType& cloud = this->owner();
    const fvMesh& mesh = cloud.mesh();
    const scalarField& V = mesh.V();

    // Parcels of each cell (same order as the cloud: deterministic)
    labelList occupancy(mesh.nCells(), Zero);
    for (const parcelType& p : cloud)
    {
        ++occupancy[p.cell()];
    }

    CompactListList<parcelType*> pInCell(occupancy);

    occupancy = 0;
    for (parcelType& p : cloud)
    {
        pInCell(p.cell(), occupancy[p.cell()]++) = &p;
    }

    stepStats stats;

    forAll(occupancy, celli)
    {
        if (occupancy[celli] >= 2)
        {
            const UList<parcelType*> cellParcels(pInCell[celli]);
            collideCell(cellParcels, V[celli], dt, stats);
        }
    }

    diagnostics(stats, dt);

    // Store the generator state with the cloud's output properties, which
    // KinematicCloud::postEvolve writes at this write time
    if (cloud.db().time().writeTime())
    {
        List<string> states(Pstream::nProcs());
        states[Pstream::myProcNo()] = rnd_.state();
        Pstream::gatherList(states);
        Pstream::scatterList(states);
        this->setModelProperty("seed", seed_);
        this->setModelProperty("rngStates", states);
    }
}


template<class CloudType>
void Foam::DSMCCollision<CloudType>::diagnostics
(
    const stepStats& stats,
    const scalar dt
)
{
    const CloudType& cloud = this->owner();
    const Time& runTime = cloud.db().time();

    // Cloud moments: mass-weighted mean velocity and temperatures, momentum
    scalar nParcels = cloud.size();
    scalar M = 0;
    vector P(Zero);
    vector S2(Zero);
    scalar Pscale = 0;
    scalar Erot = 0;

    for (const parcelType& p : cloud)
    {
        const scalar wm = p.nParticle()*p.mass();
        M += wm;
        P += wm*p.U();
        S2 += wm*cmptMultiply(p.U(), p.U());
        Pscale += wm*mag(p.U());
        Erot += 0.5*p.nParticle()*p.momentOfInertia()*magSqr(p.omega());
    }

    scalar nColl = stats.nColl;
    scalar nEvents = stats.nEvents;
    scalar maxPi = stats.maxPi;
    scalar maxPpair = stats.maxPpair;
    label nSubMax = stats.nSubMax;
    label nSubCells = stats.nSubCells;
    label nOverflow = stats.nOverflow;

    reduce(nParcels, sumOp<scalar>());
    reduce(M, sumOp<scalar>());
    reduce(P, sumOp<vector>());
    reduce(S2, sumOp<vector>());
    reduce(Pscale, sumOp<scalar>());
    reduce(Erot, sumOp<scalar>());
    reduce(nColl, sumOp<scalar>());
    reduce(nEvents, sumOp<scalar>());
    reduce(maxPi, maxOp<scalar>());
    reduce(maxPpair, maxOp<scalar>());
    reduce(nSubMax, maxOp<label>());
    reduce(nSubCells, sumOp<label>());
    reduce(nOverflow, sumOp<label>());

    const vector Umean(M > 0 ? P/M : vector::zero);
    const vector Tc
    (
        M > 0
      ? vector(S2/M - cmptMultiply(Umean, Umean))
      : vector::zero
    );
    const scalar T = (Tc.x() + Tc.y() + Tc.z())/3;
    const scalar Etrans = 0.5*(S2.x() + S2.y() + S2.z());

    const scalar meanP = (nParcels > 0 ? nEvents/nParcels : 0);
    const scalar collFreq = (dt > 0 ? meanP/dt : 0);

    if (log_)
    {
        Info<< "    " << this->modelType() << ": collisions = " << nColl
            << ", mean P = " << meanP
            << ", frequency = " << collFreq
            << " 1/s, max P_i <= " << maxPi
            << ", max N*P_ij = " << maxPpair;
        if (nSubMax > 1)
        {
            Info<< ", sub-cycled " << nSubCells << " cells (up to "
                << nSubMax << " sub-steps)";
        }
        if (nOverflow)
        {
            Info<< ", majorant raised " << nOverflow << " times";
        }
        Info<< ", T = " << T << endl;
    }

    if (nSubMax > 1 && !warnedSubCycle_)
    {
        WarningInFunction
            << this->modelType() << ": the collision probability N*P_ij = "
            << maxPpair << " exceeds 1 at time " << runTime.timeName()
            << " (time step not below the local mean free time):" << nl
            << "    the collision stage was sub-cycled in " << nSubCells
            << " cells with up to " << nSubMax << " sub-steps;"
            << " reduce deltaT to avoid it (reported once, then in the log"
            << " and in collisions.dat)" << endl;
        warnedSubCycle_ = true;
    }

    if (writeFile_ && Pstream::master())
    {
        if (!filePtr_.valid())
        {
            const fileName dir
            (
                runTime.globalPath()/"postProcessing"/cloud.name()
               /this->modelType()/runTime.timeName(runTime.startTime().value())
            );
            mkDir(dir);
            filePtr_.reset(new OFstream(dir/"collisions.dat"));
            OFstream& os = filePtr_();
            os  << "# " << this->modelType()
                << " collision statistics per step; P_i of seed 000 Eq. 1,"
                << " nEvents = particle velocity replacements" << nl
                << "# time dt nParcels nColl nEvents collFreq meanP maxPi"
                << " maxPpair nSubMax nSubCells nOverflow"
                << " T Txx Tyy Tzz Ux Uy Uz Px Py Pz Pscale M Etrans Erot"
                << endl;
        }

        OFstream& os = filePtr_();
        os.precision(17);
        os  << runTime.value() << ' ' << dt << ' ' << nParcels << ' '
            << nColl << ' ' << nEvents << ' ' << collFreq << ' '
            << meanP << ' ' << maxPi << ' ' << maxPpair << ' '
            << nSubMax << ' ' << nSubCells << ' ' << nOverflow << ' '
            << T << ' ' << Tc.x() << ' ' << Tc.y() << ' ' << Tc.z() << ' '
            << Umean.x() << ' ' << Umean.y() << ' ' << Umean.z() << ' '
            << P.x() << ' ' << P.y() << ' ' << P.z() << ' '
            << Pscale << ' ' << M << ' ' << Etrans << ' ' << Erot
            << endl;
    }
}


// ************************************************************************* //
