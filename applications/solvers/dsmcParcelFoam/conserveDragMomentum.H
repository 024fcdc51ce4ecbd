// The gas took the implicit part of the drag with its new velocity,
//   -UCoeff (U_new - U_old)/(V dt)  per cell (cloud.SU, semi-implicit),
// while the parcels were moved with the old one.  Give the parcels of each
// cell the opposite momentum, shared by mass, so that the momentum the two
// phases exchange cancels to round-off (Eq. 17); the correction is of the
// order of dt/tau_p times the gas velocity change of the step.
//
// The same pass over the parcels sums their mass and momentum for
// writeRiserStatistics.H (one pass instead of two).
scalar parcelMass = 0;
vector parcelMomentum(Zero);
{
    const bool conserve =
        cloud.solution().coupled() && cloud.solution().semiImplicit("U");

    // Per cell: the parcels' velocity correction
    vectorField dUp;
    if (conserve)
    {
        const vectorField dUc(Uc.primitiveField() - Uc.oldTime().primitiveField());
        const scalarField& UCoeff = cloud.UCoeff().field();
        const tmp<scalarField> tcellMass(cloud.cellMass());
        const scalarField& cellMass = tcellMass();

        dUp.setSize(mesh.nCells(), Zero);
        forAll(dUp, celli)
        {
            if (cellMass[celli] > 0)
            {
                dUp[celli] = (UCoeff[celli]/cellMass[celli])*dUc[celli];
            }
        }
    }

    for (basicSpinningParcel& parcel : cloud)
    {
        if (conserve)
        {
            parcel.U() += dUp[parcel.cell()];
        }

        const scalar m = parcel.nParticle()*parcel.mass();
        parcelMass += m;
        parcelMomentum += m*parcel.U();
    }

    reduce(parcelMass, sumOp<scalar>());
    reduce(parcelMomentum, sumOp<vector>());
}
