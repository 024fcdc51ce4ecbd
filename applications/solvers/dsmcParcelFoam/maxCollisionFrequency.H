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

// Largest hard-sphere collision frequency over the cells,
//   nu = n pi d^2 <g> = 4 n d^2 sqrt(pi theta)
// (Maxwellian estimate: n the physical number density, theta the
// one-component velocity variance of the parcels in the cell).  The step
// over the local mean free time is nu dt, the mean of Eq. 1's P_i.
// The parcel velocities include the cloud's pending drag correction
// (SpinningCloud::correctVelocities), added here on the fly rather than
// given to the parcels in a pass of its own.
template<class CloudType>
Foam::scalar maxCollisionFrequency(const CloudType& cloud)
{
    using namespace Foam;

    const fvMesh& mesh = cloud.mesh();
    const label nCells = mesh.nCells();

    scalarField n(nCells, Zero);
    scalarField nd2(nCells, Zero);
    vectorField nU(nCells, Zero);
    scalarField nU2(nCells, Zero);

    const vectorField& pendingU = cloud.pendingVelocityCorrection();

    for (const auto& parcel : cloud)
    {
        const label celli = parcel.cell();
        const scalar np = parcel.nParticle();
        const vector U
        (
            pendingU.size() ? parcel.U() + pendingU[celli] : parcel.U()
        );
        n[celli] += np;
        nd2[celli] += np*sqr(parcel.d());
        nU[celli] += np*U;
        nU2[celli] += np*magSqr(U);
    }

    scalar nuMax = 0;
    forAll(n, celli)
    {
        if (n[celli] > 0)
        {
            const vector Umean = nU[celli]/n[celli];
            const scalar theta =
                max(nU2[celli]/n[celli] - magSqr(Umean), 0)/3;
            const scalar d2 = nd2[celli]/n[celli];
            const scalar nDensity = n[celli]/mesh.V()[celli];

            nuMax = max
            (
                nuMax,
                4*nDensity*d2*Foam::sqrt(constant::mathematical::pi*theta)
            );
        }
    }

    return returnReduce(nuMax, maxOp<scalar>());
}
