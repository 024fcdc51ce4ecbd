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

// Gas Courant number of the coming step at the present step size
const scalar Co =
    0.5*gMax(fvc::surfaceSum(mag(phic))().primitiveField()/mesh.V().field())
   *runTime.deltaTValue();

// A fixed step above the gas Courant limit of 1: PISO for the inviscid
// gas is neither bounded nor accurate there (a fixed step of 0.05 s at
// 50 m/s on 2.5 mm cells, Co = 1000, ended in a floating point exception
// in the stability map, studies/results/stability_map).  Stop with the numbers instead.
if (!adjustTimeStep && Co > 1)
{
    FatalIOErrorInFunction(runTime.controlDict())
        << "the fixed deltaT " << runTime.deltaTValue() << " s gives a gas "
        << "Courant number of " << Co << " at time " << runTime.timeName()
        << ", above 1: use adjustTimeStep yes (bounded by maxCo, here "
        << maxCo << ") or deltaT below " << runTime.deltaTValue()/Co << " s"
        << exit(FatalIOError);
}

// Adaptive time step: the smallest of the limits read in
// readTimeStepControls.H, growing by at most 20% a step
if (adjustTimeStep)
{
    const scalar dt0 = runTime.deltaTValue();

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
        const scalar nuMax = cloud.maxCollisionFrequency();
        if (nuMax > 0)
        {
            limit("maxCollisionProbability", maxCollisionProbability/nuMax);
        }
    }

    if (maxDeltaTByRelaxationTime > 0)
    {
        limit
        (
            "maxDeltaTByRelaxationTime",
            maxDeltaTByRelaxationTime*cloud.minRelaxationTime(muGas.value())
        );
    }

    runTime.setDeltaT(dt);
    deltaTLimit = binding;

    Info<< "deltaT = " << dt << " (limited by " << binding << ")" << endl;
}
