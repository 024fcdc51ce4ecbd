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

// Eq. 17 of Tanaka et al. closed to round-off: the cloud gives the parcels
// the drag momentum the gas took implicitly
// (SpinningCloud::returnDragMomentum), at its next tracking pass or now
// when the parcels are written this step.
// The parcels' mass and momentum after it, for writeRiserStatistics.H: the
// cloud's totals plus the momentum given.
addProfiling(returnDragProf, "dsmcParcelFoam::returnDragMomentum");

const scalar parcelMass = cloud.parcelMass();
vector parcelMomentum = cloud.parcelMomentum();
if (!UFilteredPtr.valid())
{
    parcelMomentum += cloud.returnDragMomentum(Uc);
}
else
{
    // The filtered gas velocity of the new step, which the parcels see
    // next; its change over the step is what the parcels' drag missed
    volVectorField& UFiltered = UFilteredPtr();
    const vectorField UFilteredOld(UFiltered.primitiveField());
    UFiltered.primitiveFieldRef() = Uc.primitiveField();
    filterModel.filter(UFiltered);

    vectorField cellMomentum;
    if (cloud.solution().coupled() && cloud.solution().semiImplicit("U"))
    {
        // The gas took K[c] (U_new - U_old) V dt (filterMomentumSource.H);
        // the parcels of cell j missed UCoeff_j (K U_new - K U_old)_j.
        // Both sums are equal for the exact filter (it is self-adjoint);
        // what the solve's tolerance leaves between them goes to the
        // parcels by UCoeff, so the exchange cancels to round-off
        const scalarField& UCoeff = cloud.UCoeff().field();
        cellMomentum = UCoeff*(UFiltered.primitiveField() - UFilteredOld);
        const vector gasTook = gSum
        (
            filteredUCoeff
           *(Uc.primitiveField() - Uc.oldTime().primitiveField())
        );
        const scalar sumUCoeff = gSum(UCoeff);
        if (sumUCoeff > 0)
        {
            cellMomentum +=
                (gasTook - gSum(cellMomentum))*(UCoeff/sumUCoeff);
        }
    }
    parcelMomentum += cloud.returnCellDragMomentum(cellMomentum);
}

endProfiling(returnDragProf);
