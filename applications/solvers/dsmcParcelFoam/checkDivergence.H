// Stop on a diverging coupling (readCouplingLimits.H), before the write
{
    const scalar UcMax = gMax(mag(Uc.primitiveField())());
    const scalar G = drivingGradient.value();
    if
    (
        !(UcMax < maxGasVelocity)
     || !std::isfinite(G)
     || !std::isfinite(mag(parcelMomentum))
    )
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "the coupled solution diverged at time " << runTime.timeName()
            << " (deltaT " << runTime.deltaTValue() << " s, limited by "
            << deltaTLimit << "): the largest gas velocity is " << UcMax
            << " m/s, above maxGasVelocity " << maxGasVelocity
            << " m/s (system/controlDict; default 100 x superficialVelocity), "
            << "driving gradient " << G << ". Use adjustTimeStep yes, a "
            << "smaller deltaT or maxDeltaT, and the semiImplicit momentum "
            << "source (cloudProperties solution/sourceTerms/schemes/U)."
            << " Nothing was written at this time."
            << exit(FatalIOError);
    }
}
