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

// Eq. 17 of Tanaka et al. through the coupling filter.  The cloud's source
// (cloud.SU) is, per unit volume, the explicit part UTrans/(V dt) plus the
// implicit drag c (U_old - U_new) with c = UCoeff/(V dt).  Both go through
// the same filter K: the gas gets K[UTrans/(V dt)] + K[c] (U_old - U_new).
// Filtering cloud.SU's explicit source as it stands (it holds c U_old)
// would give K[c U_old] - K[c] U_new, which neither vanishes in a steady
// state nor keeps momentum.  returnDragMomentum.H gives the parcels the
// momentum K[c] (U_new - U_old) V dt that the gas took implicitly.
if (filterModel.active() && cloud.solution().coupled())
{
    const scalarField& V = mesh.V().field();
    const scalar dt = runTime.deltaTValue();

    vectorField explicitSource(cloud.UTrans().field()/(V*dt));
    filterModel.filter(explicitSource);

    scalarField coefficient(mesh.nCells(), Zero);
    if (cloud.solution().semiImplicit("U"))
    {
        coefficient = cloud.UCoeff().field()/(V*dt);
        filterModel.filter(coefficient);
    }
    filteredUCoeff = coefficient*V*dt;

    cloudVolSUSu.primitiveFieldRef() =
        explicitSource + coefficient*Uc.primitiveField();
    cloudVolSUSu.correctBoundaryConditions();
    cloudSU.diag() = -coefficient*V;
    cloudSU.source() = Zero;
}
