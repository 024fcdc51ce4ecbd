// Adaptive time step: the smallest of the limits read in
// readTimeStepControls.H, growing by at most 20% a step
if (adjustTimeStep)
{
    const scalar dt0 = runTime.deltaTValue();

    const scalar Co =
        0.5*gMax(fvc::surfaceSum(mag(phic))().primitiveField()/mesh.V().field())
       *dt0;

    word binding("maxDeltaT");
    scalar dt = maxDeltaT;

    auto limit = [&](const word& name, const scalar value)
    {
        if (value < dt)
        {
            dt = value;
            binding = name;
        }
    };

    limit("growth", 1.2*dt0);
    limit("maxCo", maxCo/max(Co, SMALL)*dt0);

    if (cloud.stochasticCollision().active())
    {
        const scalar nuMax = maxCollisionFrequency(cloud);
        if (nuMax > 0)
        {
            limit("maxCollisionProbability", maxCollisionProbability/nuMax);
        }
    }

    if (maxDeltaTByRelaxationTime > 0)
    {
        scalar tauMin = GREAT;
        for (const basicSpinningParcel& parcel : cloud)
        {
            tauMin = min(tauMin, parcel.rho()*sqr(parcel.d())/(18*muGas.value()));
        }
        limit("maxDeltaTByRelaxationTime", maxDeltaTByRelaxationTime*returnReduce(tauMin, minOp<scalar>()));
    }

    runTime.setDeltaT(dt);
    deltaTLimit = binding;

    Info<< "deltaT = " << dt << " (limited by " << binding << ")" << endl;
}
