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
    drivingCorrectors.corrected(dG.value());

    Uc -= (rAUc*dG)*flowDirection;
    Uc.correctBoundaryConditions();
    phic -= rAUcf*dG*(flowDirection & mesh.Sf());
}
