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
Class
    Foam::couplingFilters::none

Description
    No coupling filter: Eq. 16-17 of Tanaka et al. as they are written,
    each particle's volume and force in the cell that holds its centre.
    The solver then takes exactly the path it takes without a filter.

        couplingFilter { type none; }

SourceFiles
    noneCouplingFilter.C

\*---------------------------------------------------------------------------*/

#ifndef noneCouplingFilter_H
#define noneCouplingFilter_H

#include "couplingFilter.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace couplingFilters
{

/*---------------------------------------------------------------------------*\
                            Class none Declaration
\*---------------------------------------------------------------------------*/

class none
:
    public couplingFilter
{
protected:

    // Protected Member Functions

        //- Leaves the field as it is
        virtual void filterInPlace(scalarField&)
        {}


public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from the mesh and the couplingFilter dictionary
        none(const fvMesh& mesh, const dictionary& dict);


    //- Destructor
    virtual ~none() = default;


    // Member Functions

        virtual bool active() const
        {
            return false;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace couplingFilters
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
