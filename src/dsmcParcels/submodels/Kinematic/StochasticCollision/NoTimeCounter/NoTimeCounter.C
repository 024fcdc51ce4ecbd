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

#include "NoTimeCounter.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::NoTimeCounter<CloudType>::NoTimeCounter
(
    const dictionary& dict,
    CloudType& owner
)
:
    DSMCCollision<CloudType>(dict, owner, typeName)
{}


template<class CloudType>
Foam::NoTimeCounter<CloudType>::NoTimeCounter
(
    const NoTimeCounter<CloudType>& cm
)
:
    DSMCCollision<CloudType>(cm)
{}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

template<class CloudType>
void Foam::NoTimeCounter<CloudType>::velocitySpread
(
    const UList<parcelType*>& parcels,
    scalar& cMax,
    scalar& sumC
)
{
    vector Umean(Zero);
    for (const parcelType* p : parcels)
    {
        Umean += p->U();
    }
    Umean /= parcels.size();

    // The cell's parcels are in cache from the loop above
    cMax = 0;
    sumC = 0;
    for (const parcelType* p : parcels)
    {
        const scalar c = mag(p->U() - Umean);
        cMax = max(cMax, c);
        sumC += c;
    }
}


template<class CloudType>
void Foam::NoTimeCounter<CloudType>::collideCell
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

    // The cell's velocity range, largest diameter and nParticle sum are in
    // the stage's sums of the tracking pass (no parcel of the cell has
    // changed since).  |U_i - U_j| <= |U_i - Umean| + |U_j - Umean|
    // <= 2 cMax, and <= |range of U|: the tighter of the two
    const typename DSMCStepSums<CloudType>::cellMajorants& cell =
        this->stepSums().cell(celli);
    scalar cMax, sumC;
    velocitySpread(parcels, cMax, sumC);
    const scalar gBound = min(2*cMax, mag(cell.UMax - cell.UMin));
    const scalar dMax = cell.dMax;

    const scalar wMean = cell.particles/N;
    scalar sigmaGMax = pi*sqr(dMax)*gBound;

    // Diagnostics with the same meaning as for modifiedNanbu
    const scalar coeff = wMean*pi*sqr(dMax)*dt/V;
    stats.maxPpair = max(stats.maxPpair, N*coeff*gBound);
    stats.maxPi = max(stats.maxPi, coeff*(N*cMax + sumC));

    if (sigmaGMax <= 0)
    {
        return;
    }

    // Number of pair selections, stochastically rounded
    const scalar nSelReal = 0.5*N*(N - 1)*wMean*sigmaGMax*dt/V;
    const label nSel = label(nSelReal + rnd.sample01());

    for (label k = 0; k < nSel; ++k)
    {
        const label i = rnd.sampleIndex(N);
        label j = rnd.sampleIndex(N - 1);
        if (j >= i) ++j;

        sphere si(this->makeSphere(*parcels[i]));
        sphere sj(this->makeSphere(*parcels[j]));

        const vector g(sj.U - si.U);
        const scalar magG = mag(g);
        const scalar sigmaG = pi*sqr(0.5*(si.d + sj.d))*magG;

        if (sigmaG > sigmaGMax)
        {
            ++stats.nOverflow;
            sigmaGMax = sigmaG;
        }

        if (rnd.sample01()*sigmaGMax < sigmaG)
        {
            const scalar r1 = rnd.sample01();
            const scalar r2 = rnd.sample01();
            const vector n(HardSphereImpulse::sampleNormal(g, r1, r2));

            const vector J(this->impulse_.impulse(si, sj, n));

            // Both partners (Eq. 9-10 for i, the reaction for j)
            HardSphereImpulse::applyToFirst(si, n, J);
            HardSphereImpulse::applyToSecond(sj, n, J);
            this->storeSphere(si, *parcels[i]);
            this->storeSphere(sj, *parcels[j]);

            stats.nColl += 1;
            stats.nEvents += 2;
        }
    }
}


// ************************************************************************* //
