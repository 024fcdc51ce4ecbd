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

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::couplingFilter> Foam::couplingFilter::New
(
    const fvMesh& mesh,
    const dictionary& gasProperties
)
{
    // A couplingFilter entry that is not a dictionary stops here, named
    if
    (
        gasProperties.found(dictName)
     && !gasProperties.isDict(dictName)
    )
    {
        FatalIOErrorInFunction(gasProperties)
            << "Keyword " << dictName << " must be a sub-dictionary"
            << " (couplingFilter { type diffusion; width 0.005; }),"
            << " not a single entry" << exit(FatalIOError);
    }

    // Without the sub-dictionary: none.  With it, type is required: a
    // width without a type must not pass for none.
    const dictionary& dict = gasProperties.subOrEmptyDict(dictName);
    const word modelType
    (
        gasProperties.found(dictName) ? dict.get<word>("type") : word("none")
    );

    Info<< "Selecting coupling filter " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown couplingFilter type " << modelType
            << " (keyword type of " << dictName << " in "
            << gasProperties.name() << ")" << nl << nl
            << "Valid couplingFilter types :" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return autoPtr<couplingFilter>(cstrIter()(mesh, dict));
}


// ************************************************************************* //
