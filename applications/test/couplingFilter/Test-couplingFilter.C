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
-------------------------------------------------------------------------------
Application
    Test-couplingFilter

Description
    Filters a point source with the coupling filter that a case's
    constant/gasProperties selects (couplingFilter), through the library's
    own couplingFilter, for tests/test_coupling_filter.py.

    The source is 1/V in the cell that holds -point (default: the centre of
    the mesh's bounding box), 0 elsewhere: a unit integral.  Writes into
    the start time the source (phi), the filtered field (phiFiltered) and
    the cell centres (C), and prints the domain integrals before and after
    (17 significant digits).  Runs in parallel too.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "couplingFilter.H"
#include "zeroGradientFvPatchFields.H"
#include "IOdictionary.H"
#include "IOmanip.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Filter a point source with the case's coupling filter"
        " (constant/gasProperties couplingFilter)"
    );
    argList::addOption("point", "(x y z)", "where the source is");
    argList::addOption
    (
        "repeat",
        "N",
        "filter the source N times more and print the wall time per filter"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    IOdictionary gasProperties
    (
        IOobject
        (
            "gasProperties",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );

    autoPtr<couplingFilter> filterPtr(couplingFilter::New(mesh, gasProperties));

    const point source
    (
        args.getOrDefault<point>("point", mesh.bounds().centre())
    );
    const label sourceCell = mesh.findCell(source);
    if (returnReduce(label(sourceCell >= 0), sumOp<label>()) != 1)
    {
        FatalErrorInFunction
            << "point " << source << " is not in exactly one cell"
            << exit(FatalError);
    }

    volScalarField phi
    (
        IOobject
        (
            "phi",
            runTime.timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimless/dimVolume, Zero),
        zeroGradientFvPatchScalarField::typeName
    );
    if (sourceCell >= 0)
    {
        phi[sourceCell] = 1/mesh.V()[sourceCell];
    }
    phi.correctBoundaryConditions();

    volScalarField phiFiltered("phiFiltered", phi);
    filterPtr->filter(phiFiltered);
    filterPtr->report();

    const label repeat = args.getOrDefault<label>("repeat", 0);
    if (repeat > 0)
    {
        const scalar start = filterPtr->wallTime();
        for (label i = 0; i < repeat; ++i)
        {
            volScalarField again("again", phi);
            filterPtr->filter(again);
        }
        Info<< "wallTimePerFilter "
            << (filterPtr->wallTime() - start)/repeat << " s" << nl;
        filterPtr->report();
    }

    const scalar before = gSum(phi.primitiveField()*mesh.V().field());
    const scalar after = gSum(phiFiltered.primitiveField()*mesh.V().field());

    Info<< setprecision(17)
        << "sourceCellCentre " << returnReduce
           (
               sourceCell >= 0 ? mesh.C()[sourceCell] : vector::zero,
               sumOp<vector>()
           ) << nl
        << "integralBefore " << before << nl
        << "integralAfter " << after << nl
        << "minFiltered " << gMin(phiFiltered.primitiveField()) << nl;

    phi.write();
    phiFiltered.write();
    volVectorField C
    (
        IOobject
        (
            "C",
            runTime.timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector(dimLength, Zero),
        zeroGradientFvPatchVectorField::typeName
    );
    C.primitiveFieldRef() = mesh.C().primitiveField();
    C.correctBoundaryConditions();
    C.write();

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
