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
    Foam::couplingFilter

Description
    Run-time selectable filter of the coupling between the parcels and the
    gas.  Eq. 16-17 of Tanaka et al. put each particle's volume and force
    into the one cell that holds its centre, so the length over which the
    phases see each other is the cell; a filter makes it a physical
    length.  The solver passes through the same filter the parcels' solid
    fraction, the momentum source they give the gas (its explicit part and
    its implicit coefficient) and the gas fields the parcels see.

    Selected by the sub-dictionary couplingFilter of constant/gasProperties
    (missing: none):

        couplingFilter
        {
            type            diffusion;  // or none (default)
            width           0.005;      // [m], diffusion only
        }

    A filter acts on cell fields per unit volume and keeps their volume
    integral over the domain to round-off.

SourceFiles
    couplingFilter.C
    couplingFilterNew.C

\*---------------------------------------------------------------------------*/

#ifndef couplingFilter_H
#define couplingFilter_H

#include "fvMesh.H"
#include "volFields.H"
#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class couplingFilter Declaration
\*---------------------------------------------------------------------------*/

class couplingFilter
{
protected:

    // Protected data

        //- The mesh the fields live on
        const fvMesh& mesh_;

        //- The couplingFilter dictionary (its file and name for messages)
        const dictionary dict_;


    // Protected Member Functions

        //- Filter a cell field per unit volume in place
        virtual void filterInPlace(scalarField& field) = 0;


public:

    //- Runtime type information
    TypeName("couplingFilter");

    //- The sub-dictionary of constant/gasProperties that selects it
    static const word dictName;

    declareRunTimeSelectionTable
    (
        autoPtr,
        couplingFilter,
        dictionary,
        (
            const fvMesh& mesh,
            const dictionary& dict
        ),
        (mesh, dict)
    );


    // Constructors

        //- Construct from the mesh and the couplingFilter dictionary
        couplingFilter(const fvMesh& mesh, const dictionary& dict);

        couplingFilter(const couplingFilter&) = delete;

        void operator=(const couplingFilter&) = delete;


    // Selectors

        //- The filter that the couplingFilter sub-dictionary of
        //  gasProperties selects (its keyword type; none without it)
        static autoPtr<couplingFilter> New
        (
            const fvMesh& mesh,
            const dictionary& gasProperties
        );


    //- Destructor
    virtual ~couplingFilter() = default;


    // Member Functions

        //- Whether it filters: none leaves Eq. 16-17 as they are
        virtual bool active() const = 0;

        //- One line about the filter's work since the last call (at most
        //  one per step; nothing for none)
        virtual void report()
        {}

        //- Wall-clock time spent filtering since the start [s]
        virtual scalar wallTime() const
        {
            return 0;
        }

        //- Filter a cell field per unit volume in place
        void filter(scalarField& field);

        //- Filter each component along a solution direction (2D: the
        //  out-of-plane component is left as it is, like OpenFOAM's
        //  segregated vector solves)
        void filter(vectorField& field);

        //- Filter the cell values, then update the boundary conditions
        void filter(volScalarField& field);

        //- Filter the cell values, then update the boundary conditions
        void filter(volVectorField& field);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
