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
    from the mesh centre plane (2D meshes), the fraction of its displacement
    that the Courant limit lets it track, and the track to the next face.

    On its fast path it answers them from the stored tet geometry of a
    static mesh (staticTetCache) and evaluates the Courant limit only where
    it can bind, to the last bit the answers of the general path, which are
    those of particle::position, deviationFromMeshCentre and trackToFace and
    of the limit in KinematicParcel::move.  A cell the stored geometry
    leaves alone, or a moving mesh, takes the general path.  The parcel does
    not see which.

    The cloud's tracking layer (StaticMeshTrackingCloud) owns one and sets
    its path.

SourceFiles
    staticMeshTracker.H

\*---------------------------------------------------------------------------*/

#ifndef staticMeshTracker_H
#define staticMeshTracker_H

#include "staticTetCache.H"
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
        autoPtr<staticTetCache> tetCache_;

        //- The general path is taken everywhere
        bool general_ = false;


public:

    // Member Functions

        //- Take the general path (general true) or the fast one: build the
        //  stored geometry for a static mesh when not built (or the mesh
        //  changed), drop it on a moving mesh or on the general path.
        //  Returns true when it was built now.
        bool update(const polyMesh& mesh, const bool general)
        {
            general_ = general;
            if (general || mesh.moving())
            {
                tetCache_.clear();
                return false;
            }
            if (!tetCache_.valid() || mesh.changing())
            {
                tetCache_.reset(new staticTetCache(mesh));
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

        //- The fraction f of the displacement s over the whole step that
        //  the Courant limit of KinematicParcel::move lets a parcel track,
        //  min(f, maxStep/max(SMALL*l, |s|)), maxStep = maxCo*l for the
        //  cell length scale l.  Where (maxStep)^2 exceeds (f|s|)^2 by more
        //  than round-off the limit does not bind and f stays, to the last
        //  bit: most parcels move a small part of their cell in a step, and
        //  this spares them the square root and the division.
        inline scalar courantLimit
        (
            const scalar f,
            const vector& s,
            const scalar maxStep,
            const scalar l
        ) const
        {
            if (general_ || sqr(maxStep) < (1 + 1e-10)*sqr(f)*magSqr(s))
            {
                return min(f, maxStep/max(SMALL*l, mag(s)));
            }
            return f;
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
