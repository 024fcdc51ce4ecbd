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
    Foam::staticMeshTracker

Description
    What a parcel's move loop asks of the mesh: its position, its deviation
    from the mesh centre plane (2D meshes) and the track to the next face.
    On a static mesh with the stored tet geometry (stationaryTetCache) these
    come from it, to the last bit the same as the general particle
    functions; otherwise, or in a cell the stored geometry leaves to the
    general path, from particle::position, deviationFromMeshCentre and
    trackToFace.  The parcel does not see which.

    The cloud's tracking layer (StaticMeshTrackingCloud) owns one and builds
    or drops the stored geometry as the mesh and the solution dictionary's
    cacheTetGeometry ask.

SourceFiles
    staticMeshTracker.H

\*---------------------------------------------------------------------------*/

#ifndef staticMeshTracker_H
#define staticMeshTracker_H

#include "stationaryTetCache.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class staticMeshTracker Declaration
\*---------------------------------------------------------------------------*/

class staticMeshTracker
{
    // Private Data

        //- Stored tet geometry, null when not used
        autoPtr<stationaryTetCache> tetCache_;


public:

    // Member Functions

        //- Build the stored geometry for a static mesh when used and not
        //  built (or the mesh changed), drop it on a moving mesh or when
        //  not used.  Returns true when it was built now.
        bool update(const polyMesh& mesh, const bool use)
        {
            if (!use || mesh.moving())
            {
                tetCache_.clear();
                return false;
            }
            if (!tetCache_.valid() || mesh.changing())
            {
                tetCache_.reset(new stationaryTetCache(mesh));
                return true;
            }
            return false;
        }

        //- The stored geometry is used
        bool stored() const
        {
            return tetCache_.valid();
        }

        //- Storage of the stored geometry in bytes
        std::size_t bytes() const
        {
            return tetCache_.valid() ? tetCache_->bytes() : 0;
        }

        //- As particle::position()
        inline vector position(const particle& p) const
        {
            return tetCache_.valid() ? tetCache_->position(p) : p.position();
        }

        //- As particle::deviationFromMeshCentre(), for the particle at
        //  pos = position(p)
        inline vector deviationFromMeshCentre
        (
            const particle& p,
            const vector& pos
        ) const
        {
            return
                tetCache_.valid()
              ? tetCache_->deviationFromMeshCentre(pos)
              : p.deviationFromMeshCentre();
        }

        //- As particle::trackToFace(displacement, fraction)
        inline void trackToFace
        (
            particle& p,
            const vector& displacement,
            const scalar fraction
        ) const
        {
            if
            (
                !tetCache_.valid()
             || !tetCache_->trackToFace(p, displacement, fraction)
            )
            {
                p.trackToFace(displacement, fraction);
            }
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
