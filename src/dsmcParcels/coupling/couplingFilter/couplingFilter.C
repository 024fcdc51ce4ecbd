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

#include "couplingFilter.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(couplingFilter, 0);
    defineRunTimeSelectionTable(couplingFilter, dictionary);
}

const Foam::word Foam::couplingFilter::dictName("couplingFilter");


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::couplingFilter::couplingFilter
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    mesh_(mesh),
    dict_(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::couplingFilter::filter(scalarField& field)
{
    if (active())
    {
        filterInPlace(field);
    }
}


void Foam::couplingFilter::filter(vectorField& field)
{
    if (!active())
    {
        return;
    }

    const Vector<label>& solutionD = mesh_.solutionD();
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solutionD[d] > 0)
        {
            scalarField component(field.component(d));
            filterInPlace(component);
            field.replace(d, component);
        }
    }
}


void Foam::couplingFilter::filter(volScalarField& field)
{
    if (active())
    {
        filter(field.primitiveFieldRef());
        field.correctBoundaryConditions();
    }
}


void Foam::couplingFilter::filter(volVectorField& field)
{
    if (active())
    {
        filter(field.primitiveFieldRef());
        field.correctBoundaryConditions();
    }
}


// ************************************************************************* //
