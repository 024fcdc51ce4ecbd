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

// What the gas takes from the parcels after their step: the void fraction
// (Eq. 16 of Tanaka et al., updateVoidFraction.H) and the particles'
// reaction (Eq. 17: cloudSU, its explicit part as the field cloudVolSUSu),
// both through the coupling filter when one is selected
addProfiling(sourcesProf, "dsmcParcelFoam::voidFractionAndSources");

#include "updateVoidFraction.H"
alphacf = fvc::interpolate(alphac);
alphaPhic = alphacf*phic;

fvVectorMatrix cloudSU(cloud.SU(Uc));
volVectorField cloudVolSUSu
(
    IOobject("cloudVolSUSu", runTime.timeName(), mesh),
    mesh,
    dimensionedVector(cloudSU.dimensions()/dimVolume, Zero),
    zeroGradientFvPatchVectorField::typeName
);
cloudVolSUSu.primitiveFieldRef() = -cloudSU.source()/mesh.V();
cloudVolSUSu.correctBoundaryConditions();
cloudSU.source() = Zero;

#include "filterMomentumSource.H"

endProfiling(sourcesProf);
