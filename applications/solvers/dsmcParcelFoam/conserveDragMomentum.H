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

// The gas took the implicit part of the drag with its new velocity,
//   -UCoeff (U_new - U_old)/(V dt)  per cell (cloud.SU, semi-implicit),
// while the parcels were moved with the old one.  Give the parcels of each
// cell the opposite momentum, shared by mass, so that the momentum the two
// phases exchange cancels to round-off (Eq. 17); the correction is of the
// order of dt/tau_p times the gas velocity change of the step.  The cloud
// gives it at the start of its next tracking pass (no pass of its own), or
// now when the parcels are written this step.
//
// The parcels' mass and momentum after the correction, for
// writeRiserStatistics.H: the cloud's sums of the step plus the momentum
// given.
scalar parcelMass = 0;
vector parcelMomentum(Zero);
{
    const parcelSums& sums = cloud.sums();
    parcelMass = sums.mass;
    parcelMomentum = sums.momentum;

    if (cloud.solution().coupled() && cloud.solution().semiImplicit("U"))
    {
        const vectorField dUc(Uc.primitiveField() - Uc.oldTime().primitiveField());
        const scalarField& UCoeff = cloud.UCoeff().field();
        const scalarField& cellMass = sums.cellMass;

        vectorField dUp(mesh.nCells(), Zero);

        // The parcels get all the momentum the gas took, UCoeff*dUc summed
        // over the cells.  A cell whose parcels all left it during the step
        // (UCoeff from their first sub-steps, no mass at the end) hands its
        // share to the parcels of its face neighbours, shared by mass, or
        // where they are empty too, to all parcels.  Dropping it lost
        // momentum in proportion to the empty cells: 1.6e-3 of the weight
        // in a step at 10 parcels per cell, several weights in stiff
        // coupling (issue 16).  An empty cell's dUp reaches no parcel.
        const labelListList& cellCells = mesh.cellCells();
        vector momentumGiven(Zero);
        vector unplaced(Zero);
        forAll(dUp, celli)
        {
            const vector momentum = UCoeff[celli]*dUc[celli];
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
        if (magSqr(unplaced) > 0 && parcelMass > 0)
        {
            dUp += unplaced/parcelMass;
        }
        parcelMomentum += returnReduce(momentumGiven, sumOp<vector>());

        cloud.correctVelocities(dUp);
    }

    if (runTime.writeTime())
    {
        cloud.applyVelocityCorrection();
    }
}
