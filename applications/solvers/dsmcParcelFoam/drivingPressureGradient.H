// Hold the superficial gas velocity (the volume average of alphac U along
// the flow direction) at its set value by adjusting the mean driving
// gradient G.  A change dG changes U by -rAUc dG e_z, so the superficial
// velocity changes by -<alphac rAUc> dG: solved exactly.  Sums are global,
// so it is the same on every processor, however the mesh is cut.
{
    const scalarField& V = mesh.V().field();
    const scalar totalV = gSum(V);

    const scalar Us =
        gSum(alphac.primitiveField()*(Uc.primitiveField() & flowDirection)*V)/totalV;
    const scalar coeff =
        gSum(alphac.primitiveField()*rAUc.primitiveField()*V)/totalV;

    const dimensionedScalar dG
    (
        "dG",
        drivingGradient.dimensions(),
        (Us - superficialVelocity)/coeff
    );

    drivingGradient += dG;
    drivingCorrection = mag(dG.value());

    Uc -= (rAUc*dG)*flowDirection;
    Uc.correctBoundaryConditions();
    phic -= rAUcf*dG*(flowDirection & mesh.Sf());
}
