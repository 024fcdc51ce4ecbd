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

        //- For the collision model, whose changes to the parcels'
        //  velocities and spins are the step's last: the sums of the
        //  parcels as the motion left them, with the collision moments and
        //  the per-cell majorants, taken in the tracking pass (or in a pass
        //  now if it took none).  The model corrects them for each parcel
        //  it changes (parcelSums::changeMotion) ...
        virtual parcelSums& collisionSums() = 0;

        //- ... and ends its stage: every parcel is checked to be summed,
        //  the totals are made global and the sums serve until the
        //  parcels next move
        virtual void endSums() = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
