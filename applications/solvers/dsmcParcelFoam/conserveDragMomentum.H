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
// given, sum over cells of cellMass*dUp.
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
        vector momentumGiven(Zero);
        forAll(dUp, celli)
        {
            if (cellMass[celli] > 0)
            {
                dUp[celli] = (UCoeff[celli]/cellMass[celli])*dUc[celli];
                momentumGiven += cellMass[celli]*dUp[celli];
            }
        }
        parcelMomentum += returnReduce(momentumGiven, sumOp<vector>());

        cloud.correctVelocities(dUp);
    }

    if (runTime.writeTime())
    {
        cloud.applyVelocityCorrection();
    }
}
