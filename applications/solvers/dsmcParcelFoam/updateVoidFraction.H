// Eq. 16: void fraction from the parcels, alpha = nParticle
{
    const volScalarField theta(cloud.theta());

    voidFraction.update(theta.primitiveField());

    alphac = max(1.0 - theta, alphacMin);
    alphac.correctBoundaryConditions();
    alphap = 1.0 - alphac;
}
