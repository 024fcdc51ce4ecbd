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

// One line per step in postProcessing/dsmcParcelFoam/<startTime>/riser.dat
{
    addProfiling(statsProf, "dsmcParcelFoam::riserStatistics");

    const scalarField& V = mesh.V().field();
    const scalar totalV = gSum(V);

    const scalar Us =
        gSum(alphac.primitiveField()*(Uc.primitiveField() & flowDirection)*V)/totalV;
    const scalar gasMeanU =
        gSum(alphac.primitiveField()*(Uc.primitiveField() & flowDirection)*V)
       /gSum(alphac.primitiveField()*V);

    // parcelMass, parcelMomentum: summed in returnDragMomentum.H
    const scalar particleMeanU =
        (parcelMomentum & flowDirection)/max(parcelMass, VSMALL);

    // Variance of the cell solid fraction normalised by its Poisson value
    // alphap_mean^2/Nmean (Nmean parcels per cell, each of equal volume)
    const scalar alphapMean = gSum(alphap.primitiveField()*V)/totalV;
    const scalar alphapVar =
        gSum(sqr(alphap.primitiveField() - alphapMean)*V)/totalV;
    // Global sums here, before the master-only output below
    const label nParcels = returnReduce(cloud.size(), sumOp<label>());
    const scalar parcelsPerCell =
        scalar(nParcels)/returnReduce(mesh.nCells(), sumOp<label>());
    const scalar poissonVar = sqr(alphapMean)/max(parcelsPerCell, SMALL);

    if (Pstream::master())
    {
        if (!riserFile.valid())
        {
            const fileName dir
            (
                runTime.globalPath()/"postProcessing"/"dsmcParcelFoam"
               /runTime.timeName(runTime.startTime().value())
            );
            mkDir(dir);
            riserFile.reset(new OFstream(dir/"riser.dat"));
            riserFile()
                << "# time deltaT superficialVelocity[m/s] dpdz[Pa/m] "
                << "gasMeanU[m/s] particleMeanU[m/s] slip[m/s] "
                << "solidFractionVariance/Poisson parcels deltaTLimit clippedCells" << nl;
            riserFile().precision(12);
        }

        riserFile()
            << runTime.value() << ' ' << runTime.deltaTValue() << ' '
            << Us << ' ' << rhoGas.value()*drivingGradient.value() << ' '
            << gasMeanU << ' ' << particleMeanU << ' '
            << particleMeanU - gasMeanU << ' '
            << alphapVar/max(poissonVar, VSMALL) << ' '
            << nParcels << ' '
            << deltaTLimit << ' '
            << voidFraction.nCells() << endl;
    }

    Info<< "Superficial velocity = " << Us << " m/s, dp/dz = "
        << rhoGas.value()*drivingGradient.value() << " Pa/m, slip = "
        << particleMeanU - gasMeanU << " m/s" << endl;
}
