/*---------------------------------------------------------------------------*\
  dsmcParcelFoam: gas-solid flows with particle clusters (OpenFOAM v1912)
-------------------------------------------------------------------------------
License
    Copyright (C) 2026 the dsmcParcelFoam developers.

    This file is part of dsmcParcelFoam.  dsmcParcelFoam is free software:
    you can redistribute it and/or modify it under the terms of the GNU
    General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.
    It is distributed WITHOUT ANY WARRANTY; see the GNU General Public
    License in the LICENSE file.
-------------------------------------------------------------------------------
Class
    Foam::parcelSumsProvider

Description
    A cloud that takes the step's sums over its parcels once
    (StaticMeshTrackingCloud), as its submodels see it: they hold the
    kinematic cloud, not the layers above it, and ask for this interface
    (dynamic_cast, after the cloud is constructed) to read the sums instead
    of making a pass over the parcels of their own.

\*---------------------------------------------------------------------------*/

#ifndef parcelSumsProvider_H
#define parcelSumsProvider_H

#include "parcelSums.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class parcelSumsProvider Declaration
\*---------------------------------------------------------------------------*/

class parcelSumsProvider
{
public:

    //- Destructor
    virtual ~parcelSumsProvider() = default;


    // Member Functions

        //- The sums over the parcels as they are now (cloud totals global)
        virtual const parcelSums& sums() = 0;

        //- For a submodel whose pass over every parcel is the step's last
        //  change to them (the collision model): the sums, zeroed, to add
        //  each parcel to once in that pass, so that none is spent on the
        //  sums alone ...
        virtual parcelSums& beginSums() = 0;

        //- ... and the end of that pass: every parcel is checked to be
        //  added, the totals are made global and the sums serve until the
        //  parcels next move
        virtual void endSums() = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
