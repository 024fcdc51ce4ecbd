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

#include "ModifiedNanbu.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::ModifiedNanbu<CloudType>::ModifiedNanbu
(
    const dictionary& dict,
    CloudType& owner
)
:
    DSMCCollision<CloudType>(dict, owner, typeName),
    skipDrawsAboveBound_
    (
        this->coeffDict().template getOrDefault<bool>
        (
            "skipDrawsAboveBound",
            true
        )
    ),
    before_(),
    changedAt_()
{
    Info<< "    " << this->modelType() << ": "
        << (
               skipDrawsAboveBound_
             ? "draws above the cell's bound of N P_ij skip their partner"
             : "every draw computes its N P_ij"
           )
        << endl;
}


template<class CloudType>
Foam::ModifiedNanbu<CloudType>::ModifiedNanbu
(
    const ModifiedNanbu<CloudType>& cm
)
:
    DSMCCollision<CloudType>(cm),
    skipDrawsAboveBound_(cm.skipDrawsAboveBound_),
    before_(),
    changedAt_()
{}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

template<class CloudType>
void Foam::ModifiedNanbu<CloudType>::collideCell
(
    const UList<parcelType*>& parcels,
    const label celli,
    const scalar V,
    const scalar dt,
    stepStats& stats
)
{
    using constant::mathematical::pi;

    const label N = parcels.size();
    DSMCRandom& rnd = this->rnd();

    // The cell's majorants, taken in the tracking pass: no parcel of the
    // cell has changed since.  |U_i - U_j| <= |range of U| = gBound
    const typename DSMCStepSums<CloudType>::cellMajorants& cell =
        this->stepSums().cell(celli);
    const scalar gBound = mag(cell.UMax - cell.UMin);
    const scalar dMax = cell.dMax;
    const scalar wMax = cell.wMax;

    // Upper bound of N P_ij = N w_j sigma_ij g_ij dt/V (Eq. 2), which is
    // also one of P_i = sum_j P_ij (Eq. 1)
    const scalar coeffMax = wMax*pi*sqr(dMax)*dt/V;
    scalar qMax = N*coeffMax*gBound;
    stats.maxPi = max(stats.maxPi, qMax);

    if (qMax > 1)
    {
        // The bound may be pessimistic: exact largest pair probability
        qMax = 0;
        for (label i = 0; i < N; ++i)
        {
            const parcelType& pI = *parcels[i];
            for (label j = i + 1; j < N; ++j)
            {
                const parcelType& pJ = *parcels[j];
                const scalar sigmaG =
                    pi*sqr(0.5*(pI.d() + pJ.d()))*mag(pJ.U() - pI.U());
                qMax = max(qMax, max(pI.nParticle(), pJ.nParticle())*sigmaG);
            }
        }
        qMax *= N*dt/V;
    }
    stats.maxPpair = max(stats.maxPpair, qMax);

    label nSub = 1;
    if (qMax > 1)
    {
        nSub = label(ceil(qMax));
        if (nSub > this->maxSubCycles_)
        {
            FatalErrorInFunction
                << this->modelType() << ": the collision probability"
                << " N*P_ij = " << qMax << " would need " << nSub
                << " sub-cycles, more than maxSubCycles = "
                << this->maxSubCycles_ << " in dictionary "
                << this->coeffDict().name() << nl
                << "    The time step is far above the local mean free"
                << " time: reduce deltaT." << exit(FatalError);
        }
        stats.nSubMax = max(stats.nSubMax, nSub);
        ++stats.nSubCells;
    }

    const scalar dts = dt/nSub;
    const scalar rN = N;

    // No N P_ij of a sub-step exceeds qMax/nSub; with a margin far above
    // the round-off of either product, a draw at or above qSkip cannot
    // collide, so its partner need not be read (most draws: mean P_i is
    // small).  The results are those of testing every draw (bitwise:
    // tests/test_performance_paths.py)
    const scalar qSkip =
        skipDrawsAboveBound_ ? (qMax/nSub)*(1 + 1e-9) : GREAT;

    changedAt_.setSize(N);

    for (label sub = 0; sub < nSub; ++sub)
    {
        // Partners are taken with their state at the start of the
        // sub-step: a parcel's state is kept in before_ when it changes
        changedAt_ = -1;
        before_.clear();

        for (label i = 0; i < N; ++i)
        {
            // One random number picks the partner slot and decides
            const scalar R = rnd.sample01();
            label j = label(R*rN);
            if (j >= N) j = N - 1;
            if (j == i)
            {
                continue;   // P_ii = 0
            }

            const scalar u = R*rN - j;
            if (u >= qSkip)
            {
                continue;
            }

            // Parcel i has not changed yet in this sub-step (only i
            // changes, at its own turn)
            const sphere si(this->makeSphere(*parcels[i]));
            const sphere sj
            (
                changedAt_[j] < 0
              ? this->makeSphere(*parcels[j])
              : before_[changedAt_[j]]
            );

            const vector g(sj.U - si.U);
            const scalar magG = mag(g);

            // N P_ij for this sub-step (Eq. 2)
            const scalar q =
                rN*parcels[j]->nParticle()*pi*sqr(0.5*(si.d + sj.d))*magG*dts/V;

            if (q > 1 + SMALL)
            {
                ++stats.nOverflow;  // cannot happen with nSub above
            }

            if (u < q)
            {
                // Configuration of the collision: contact normal over the
                // collision cross-section
                const scalar r1 = rnd.sample01();
                const scalar r2 = rnd.sample01();
                const vector n(HardSphereImpulse::sampleNormal(g, r1, r2));

                const vector J(this->impulse_.impulse(si, sj, n));

                // Only particle i is replaced (Eq. 9-10)
                sphere snew(si);
                HardSphereImpulse::applyToFirst(snew, n, J);
                changedAt_[i] = before_.size();
                before_.append(si);
                this->storeSphere(snew, *parcels[i]);

                stats.nColl += 1;
                stats.nEvents += 1;
            }
        }
    }
}


// ************************************************************************* //
