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
    maxSubCycles_
    (
        this->coeffDict().template getOrDefault<label>("maxSubCycles", 100)
    ),
    log_(this->coeffDict().template getOrDefault<bool>("log", true)),
    writeFile_(this->coeffDict().template getOrDefault<bool>("writeFile", true)),
    streams_(this->coeffDict().template get<label>("seed")),
    filePtr_(nullptr),
    warnedSubCycle_(false),
    pass_(trackingPass<parcelType>::New(owner)),
    stepSums_(pass_)
{
    if (maxSubCycles_ < 1)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "Keyword 'maxSubCycles' in dictionary "
            << this->coeffDict().name() << " is " << maxSubCycles_
            << ", must be >= 1" << exit(FatalIOError);
    }

    streams_.restore(*this, owner.db().time().timeIndex());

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
    maxSubCycles_(cm.maxSubCycles_),
    log_(cm.log_),
    writeFile_(cm.writeFile_),
    streams_(cm.streams_),
    filePtr_(nullptr),
    warnedSubCycle_(cm.warnedSubCycle_),
    pass_(cm.pass_),
    stepSums_(cm.stepSums_)
{}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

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

    // Parcels of each cell: the cloud's occupancy, updated after the motion
    // (cloud order within a cell: deterministic)
    const List<DynamicList<parcelType*>>& pInCell = cloud.cellOccupancy();

    stepStats stats;

    forAll(pInCell, celli)
    {
        const DynamicList<parcelType*>& cellParcels = pInCell[celli];

        if (cellParcels.size() >= 2)
        {
            collideCell(cellParcels, celli, V[celli], dt, stats);
        }
    }

    diagnostics(stats, dt);

    // Store the generator states with the cloud's output properties, which
    // KinematicCloud::postEvolve writes at this write time
    if (cloud.db().time().writeTime())
    {
        streams_.store(*this);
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

    // Cloud moments after the collisions (global): mass-weighted mean
    // velocity and temperatures, momentum
    scalar nParcels = stepSums_.moments().nParcels;
    scalar M = stepSums_.parcels().mass;
    vector P = stepSums_.parcels().momentum;
    vector S2 = stepSums_.moments().massU2;
    scalar Pscale = stepSums_.moments().massSpeed;
    scalar Erot = stepSums_.parcels().rotationalEnergy;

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
                << " collision statistics per step; P_i of Eq. 1 of Tanaka et al.,"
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
