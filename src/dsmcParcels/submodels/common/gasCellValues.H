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
    Foam::gasCellValues

Description
    The gas density, velocity and viscosity that a parcel's step sees, read
    from its cell's values directly while the cloud's interpolationSchemes
    interpolate all three by cell (interpolationCell, as the riser cases
    do): the same values as KinematicParcel::setCellValues without its
    three virtual interpolation calls a parcel segment.  Set by the cloud
    for its motion from the tracking data's interpolations, cleared after;
    while not set (or on the cloud's general paths) the parcel takes
    KinematicParcel's path.

\*---------------------------------------------------------------------------*/

#ifndef gasCellValues_H
#define gasCellValues_H

#include "gasFieldAtParcel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class gasCellValues
{
    // Private data

        //- Cell values of the density, velocity and viscosity (all or none)
        const scalarField* rho_ = nullptr;
        const vectorField* U_ = nullptr;
        const scalarField* mu_ = nullptr;


public:

    // Member Functions

        //- Read the cell values directly if all three interpolations of the
        //  tracking data td are by cell
        template<class TrackingData>
        void set(const TrackingData& td)
        {
            rho_ = cellValuesIfCellInterpolated(td.rhoInterp());
            U_ = cellValuesIfCellInterpolated(td.UInterp());
            mu_ = cellValuesIfCellInterpolated(td.muInterp());

            if (!rho_ || !U_ || !mu_)
            {
                clear();
            }
        }

        //- Back to the interpolations
        void clear()
        {
            rho_ = nullptr;
            U_ = nullptr;
            mu_ = nullptr;
        }

        //- The cell values are read directly
        bool direct() const
        {
            return rho_ != nullptr;
        }

        //- Density of cell celli (valid while direct)
        scalar rho(const label celli) const
        {
            return (*rho_)[celli];
        }

        //- Velocity of cell celli (valid while direct)
        const vector& U(const label celli) const
        {
            return (*U_)[celli];
        }

        //- Viscosity of cell celli (valid while direct)
        scalar mu(const label celli) const
        {
            return (*mu_)[celli];
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
