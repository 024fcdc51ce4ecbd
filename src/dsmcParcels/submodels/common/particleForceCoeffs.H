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
Function
    Foam::particleForceCoeffs

Description
    The coefficient dictionary of a particle force.

    ParticleForceList hands a force either its own sub-dictionary of
    particleForces (`MagnusLift { interpolation cell; }`) or, when the force
    is given as a bare keyword (`MagnusLift;`), the whole particleForces
    dictionary.  ParticleForce::coeffs() is empty unless the force is built
    with readCoeffs = true, which in turn refuses the bare keyword; the
    forces of this library accept both forms and read their optional
    keywords through this function instead.

    With a list of the keywords the force knows, any other keyword in its
    dictionary (a typo) stops with a FatalIOError naming the dictionary and
    the keyword, rather than being ignored silently.

\*---------------------------------------------------------------------------*/

#ifndef particleForceCoeffs_H
#define particleForceCoeffs_H

#include "dictionary.H"
#include "wordList.H"
#include <initializer_list>

namespace Foam
{

inline const dictionary& particleForceCoeffs
(
    const dictionary& dict,
    const word& forceType,
    std::initializer_list<word> known = {},
    const bool check = true
)
{
    if (dict.dictName() != forceType)
    {
        // Bare keyword: no coefficients, all defaults
        return dictionary::null;
    }

    if (check && known.size())
    {
        const wordList knownWords(known);

        for (const entry& e : dict)
        {
            if (!knownWords.found(e.keyword()))
            {
                FatalIOErrorInFunction(dict)
                    << "Unknown keyword " << e.keyword() << " for the "
                    << forceType << " particle force" << nl
                    << "Valid keywords: " << knownWords
                    << exit(FatalIOError);
            }
        }
    }

    return dict;
}

} // End namespace Foam

#endif

// ************************************************************************* //
