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

// A doubly periodic box: a cyclic pair across every solution direction.
// Checked right after the mesh is read, before the fields whose cyclic
// boundary conditions would abort inside OpenFOAM on a mesh without them
// (tests/test_riser.py's bad input).
{
    const Vector<label>& solutionD = mesh.solutionD();
    Vector<label> periodicD(-1, -1, -1);
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (isA<cyclicPolyPatch>(pp) && returnReduce(pp.size(), sumOp<label>()) > 0)
        {
            const vector n =
                cmptMag(refCast<const cyclicPolyPatch>(pp).faceNormals()[0]);
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                if (n[d] > 0.99) periodicD[d] = 1;
            }
        }
        else if (isA<processorCyclicPolyPatch>(pp) && pp.size())
        {
            const vector n = cmptMag(pp.faceNormals()[0]);
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                if (n[d] > 0.99) periodicD[d] = 1;
            }
        }
    }
    reduce(periodicD, maxOp<Vector<label>>());

    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solutionD[d] == 1 && periodicD[d] != 1)
        {
            FatalErrorInFunction
                << "The mesh must be periodic in every solution direction: "
                << "no cyclic patch pair across direction " << label(d)
                << " (constant/polyMesh/boundary). dsmcParcelFoam solves "
                << "the doubly periodic riser of Tanaka et al. (Fig. 1)."
                << exit(FatalError);
        }
    }

}
