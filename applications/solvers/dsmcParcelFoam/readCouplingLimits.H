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

// Limits of the coupling.
//
// A coupling that diverges stops the run with a message, never
// NaN or runaway values in a written field.  The limit on the largest gas
// velocity in any cell, system/controlDict maxGasVelocity [m/s], defaults
// to 100 times the superficial velocity: clusters raise the local gas
// velocity a few times above it, a diverging explicit coupling or an
// oversize fixed step by orders of magnitude within a few steps.
const scalar maxGasVelocity
(
    runTime.controlDict().getOrDefault<scalar>
    (
        "maxGasVelocity",
        100*superficialVelocity
    )
);
if (!(maxGasVelocity > superficialVelocity))
{
    FatalIOErrorInFunction(runTime.controlDict())
        << "maxGasVelocity " << maxGasVelocity << " m/s must exceed the "
        << "superficial velocity " << superficialVelocity << " m/s"
        << exit(FatalIOError);
}

// The driving gradient that carries the mixture's weight, per unit gas
// density [m/s2]: the scale of drivingGradientTolerance
// (readTimeStepControls.H), so that the phases' momentum balances to that
// fraction of the weight whatever force accelerates them
const scalar weightGradient =
    mag(g.value())
   *(
        1
      + cloud.parcelMass()/(rhoGas.value()*gSum(mesh.V().field()))
      - gSum(alphap.primitiveField()*mesh.V().field())/gSum(mesh.V().field())
    );
