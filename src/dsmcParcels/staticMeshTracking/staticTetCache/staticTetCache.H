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
    Foam::staticTetCache

Description
    The geometry and the within-cell connectivity of every tracking tet of
    a static mesh, stored once, so that a parcel's track through the tets
    of its cell is done without re-deriving each tet from the mesh's faces,
    points and base points, and without the search over the cell's faces
    that particle::changeFace does at each tet change.

    For each tet (cell, tetFace, tetPt) it holds the transform A
    (centre, base, vertex1, vertex2) of particle::stationaryTetTransform, the
    reverse transform T and its determinant detA of
    particle::stationaryTetReverseTransform, computed with the same
    expressions, and, for each of its faces 1-3 (the faces inside the cell),
    the tet behind it with the permutation of the barycentric coordinates
    that particle::changeTet applies (found once by the same search).
    trackToFace() is particle::trackToFace (static mesh) operation for
    operation up to the cell face, so its result is the general path's to
    the last bit; what happens on the cell face (cell change, cyclic,
    processor and wall patches) is left to particle::hitFace as always.
    Cells with a tet of non-positive or degenerate volume are left to the
    general path entirely.

    Used only on static meshes (mesh.moving() false); valid on any such
    mesh (hexahedra, polyhedra, 2D, decomposed).  Memory: 25 scalars and
    9 labels per tet, e.g. 20 MB for the 80x80 riser.

\*---------------------------------------------------------------------------*/

#ifndef staticTetCache_H
#define staticTetCache_H

#include "polyMesh.H"
#include "particle.H"
#include "barycentricTensor.H"
#include "tetIndices.H"
#include "meshTools.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class staticTetCache
{
    // Private data

        //- Per face: where its tets start, triangles, owner cell (one
        //  cache line for what the index of a tet needs)
        struct faceEntry
        {
            label start;
            label nTri;
            label owner;
        };

        //- Per tet, contiguous: the transform A (centre, base, vertex1,
        //  vertex2), the reverse transform T and its determinant
        struct tetEntry
        {
            barycentricTensor A;
            barycentricTensor T;
            scalar detA;
        };

        const polyMesh& mesh_;

        //- Owner-side tets of a face first, then the neighbour side
        std::vector<faceEntry> faces_;

        std::vector<tetEntry> tets_;

        //- Per tet: the tets behind its faces 1-3 (same cell) as
        //  particle::changeTet finds them: new tetFace, new tetPt and the
        //  source of the new coordinates b, c, d (a is the cell centre and
        //  stays)
        struct tetLink
        {
            label face[3];
            label tetPt[3];
            unsigned char perm[3][3];
        };

        std::vector<tetLink> links_;

        //- Per cell: every tet has a positive, normal determinant
        std::vector<bool> regularCell_;

        //- The empty directions (geometricD -1) and the mesh centre in
        //  them, as meshTools::constrainToMeshCentre takes them
        direction nEmpty_;
        direction emptyCmpt_[3];
        vector centre_;


    // Private Member Functions

        label tetIndex(const label celli, const label facei, const label tetPti)
        const
        {
            const faceEntry& fe = faces_[facei];
            return fe.start + (fe.owner == celli ? 0 : fe.nTri) + tetPti - 1;
        }

        const tetEntry& tet(const particle& p) const
        {
            return tets_[tetIndex(p.cell(), p.tetFace(), p.tetPt())];
        }

        //- The tet particle::changeTet(tetTriI) moves a particle in tet
        //  (celli, facei, tetPti) to, and the coordinate permutation
        //  (reflect, rotate) it applies, by the same steps on the mesh's
        //  topology.  Returns false if changeTet would fail.
        bool changeTet
        (
            const label celli,
            const label facei,
            const label tetPti,
            const label tetTriI,
            label& newFacei,
            label& newTetPti,
            unsigned char perm[3]
        ) const
        {
            // The coordinates b, c, d as indices into the old ones
            label b = 1, c = 2, d = 3;
            auto reflect = [&]() { std::swap(c, d); };
            auto rotate = [&](const bool reverse)
            {
                if (!reverse)
                {
                    const label t = b; b = c; c = d; d = t;
                }
                else
                {
                    const label t = d; d = c; c = b; b = t;
                }
            };
            auto done = [&]()
            {
                perm[0] = b; perm[1] = c; perm[2] = d;
                return true;
            };

            newFacei = facei;
            newTetPti = tetPti;

            // particle::changeTet: the next triangle of the same face ...
            const bool isOwner = mesh_.faceOwner()[facei] == celli;
            const label lastTetPti = mesh_.faces()[facei].size() - 2;

            if (tetTriI == 2 || tetTriI == 3)
            {
                const bool up = (tetTriI == 2) == isOwner;
                if (up && tetPti != lastTetPti)
                {
                    reflect();
                    newTetPti = tetPti + 1;
                    return done();
                }
                if (!up && tetPti != 1)
                {
                    reflect();
                    newTetPti = tetPti - 1;
                    return done();
                }
            }

            // ... or particle::changeFace: the face of the cell sharing the edge
            const triFace triOldIs
            (
                tetIndices(celli, facei, tetPti).faceTriIs(mesh_, false)
            );

            edge sharedEdge;
            if (tetTriI == 1)
            {
                sharedEdge = edge(triOldIs[1], triOldIs[2]);
            }
            else if (tetTriI == 2)
            {
                sharedEdge = edge(triOldIs[2], triOldIs[0]);
            }
            else
            {
                sharedEdge = edge(triOldIs[0], triOldIs[1]);
            }

            newTetPti = -1;
            for (const label cellFacei : mesh_.cells()[celli])
            {
                const face& newFace = mesh_.faces()[cellFacei];
                if (cellFacei == facei)
                {
                    continue;
                }

                const label edgeComp = mesh_.faceOwner()[cellFacei] == celli ? -1 : +1;
                label edgei = 0;
                for
                (
                    ;
                    edgei < newFace.size()
                 && edge::compare(sharedEdge, newFace.faceEdge(edgei)) != edgeComp;
                    ++edgei
                );

                if (edgei >= newFace.size())
                {
                    continue;
                }

                const label newBasei = max(0, mesh_.tetBasePtIs()[cellFacei]);
                edgei = (edgei - newBasei + newFace.size()) % newFace.size();
                edgei = min(max(1, edgei), newFace.size() - 2);

                newFacei = cellFacei;
                newTetPti = edgei;
                break;
            }

            if (newTetPti == -1)
            {
                return false;
            }

            if (sharedEdge.otherVertex(triOldIs[1]) == -1)
            {
                rotate(false);
            }
            else if (sharedEdge.otherVertex(triOldIs[2]) == -1)
            {
                rotate(true);
            }

            const triFace triNewIs
            (
                tetIndices(celli, newFacei, newTetPti).faceTriIs(mesh_, false)
            );

            reflect();

            if (sharedEdge.otherVertex(triNewIs[1]) == -1)
            {
                rotate(true);
            }
            else if (sharedEdge.otherVertex(triNewIs[2]) == -1)
            {
                rotate(false);
            }

            return done();
        }


public:

    explicit staticTetCache(const polyMesh& mesh)
    :
        mesh_(mesh),
        faces_(mesh.nFaces()),
        tets_(),
        nEmpty_(0),
        centre_(Zero)
    {
        for (direction cmpt = 0; cmpt < vector::nComponents; ++cmpt)
        {
            if (mesh.geometricD()[cmpt] == -1)
            {
                emptyCmpt_[nEmpty_++] = cmpt;
                centre_[cmpt] =
                    0.5*(mesh.bounds().min()[cmpt] + mesh.bounds().max()[cmpt]);
            }
        }

        const faceList& faces = mesh.faces();
        const labelList& own = mesh.faceOwner();
        const labelList& nei = mesh.faceNeighbour();

        label n = 0;
        forAll(faces, facei)
        {
            faceEntry& fe = faces_[facei];
            fe.start = n;
            fe.nTri = faces[facei].size() - 2;
            fe.owner = own[facei];
            n += fe.nTri*(mesh.isInternalFace(facei) ? 2 : 1);
        }

        tets_.resize(n);
        links_.resize(n);
        regularCell_.assign(mesh.nCells(), true);

        const vectorField& ccs = mesh.cellCentres();
        const pointField& pts = mesh.points();

        forAll(faces, facei)
        {
            const faceEntry& fe = faces_[facei];
            const label nSide = mesh.isInternalFace(facei) ? 2 : 1;

            for (label side = 0; side < nSide; ++side)
            {
                const label celli = side == 0 ? own[facei] : nei[facei];

                for (label tetPti = 1; tetPti <= fe.nTri; ++tetPti)
                {
                    tetEntry& te = tets_[fe.start + side*fe.nTri + tetPti - 1];

                    // As particle::stationaryTetGeometry/Transform
                    const triFace triIs
                    (
                        tetIndices(celli, facei, tetPti).faceTriIs(mesh, false)
                    );
                    te.A = barycentricTensor
                    (
                        ccs[celli], pts[triIs[0]], pts[triIs[1]], pts[triIs[2]]
                    );
                    const barycentricTensor& A = te.A;

                    // As particle::stationaryTetReverseTransform
                    const vector ab = A.b() - A.a();
                    const vector ac = A.c() - A.a();
                    const vector ad = A.d() - A.a();
                    const vector bc = A.c() - A.b();
                    const vector bd = A.d() - A.b();

                    te.detA = ab & (ac ^ ad);
                    te.T = barycentricTensor
                    (
                        bd ^ bc,
                        ac ^ ad,
                        ad ^ ab,
                        ab ^ ac
                    );

                    if (!(std::isnormal(te.detA) && te.detA > 0))
                    {
                        regularCell_[celli] = false;
                    }

                    tetLink& tl = links_[fe.start + side*fe.nTri + tetPti - 1];
                    for (label k = 0; k < 3; ++k)
                    {
                        if
                        (
                           !changeTet
                            (
                                celli, facei, tetPti, k + 1,
                                tl.face[k], tl.tetPt[k], tl.perm[k]
                            )
                        )
                        {
                            regularCell_[celli] = false;
                        }
                    }
                }
            }
        }
    }


    // Member Functions

        //- Storage in bytes
        std::size_t bytes() const
        {
            return
                faces_.size()*sizeof(faceEntry)
              + tets_.size()*(sizeof(tetEntry) + sizeof(tetLink))
              + regularCell_.size()/8;
        }

        //- As particle::position() on a static mesh
        vector position(const particle& p) const
        {
            return tet(p).A & p.coordinates();
        }

        //- As particle::deviationFromMeshCentre() on a static mesh, for a
        //  particle at pos = position(p)
        //  (pos - constrainToMeshCentre(pos): zero but in the empty
        //  directions; inline, the same to the last bit)
        vector deviationFromMeshCentre(const vector& pos) const
        {
            vector d(Zero);
            for (direction i = 0; i < nEmpty_; ++i)
            {
                const direction cmpt = emptyCmpt_[i];
                d[cmpt] = pos[cmpt] - centre_[cmpt];
            }
            return d;
        }

        //- particle::trackToFace(displacement, fraction) on a static mesh
        //  for a parcel in a regular cell: the track through the tets of
        //  the cell until it ends (face -1) or reaches a cell face (face
        //  set, coordinates on it), returns true.  In a cell with a
        //  degenerate tet nothing is changed and false is returned: the
        //  caller then calls particle::trackToFace.
        bool trackToFace
        (
            particle& p,
            const vector& displacement,
            const scalar fraction
        ) const
        {
            if (!regularCell_[p.cell()])
            {
                return false;
            }

            // As particle::trackToFace; the static-mesh tracking does not
            // read the incoming tet face index
            p.face() = -1;
            scalar f = 1;

            while (true)
            {
                label tetTriI = -1;
                f *= trackToTri(p, f*displacement, f*fraction, tetTriI);

                if (tetTriI == -1)
                {
                    return true;
                }
                else if (tetTriI == 0)
                {
                    p.face() = p.tetFace();
                    return true;
                }

                // As particle::changeTet, from the stored connectivity
                const tetLink& tl =
                    links_[tetIndex(p.cell(), p.tetFace(), p.tetPt())];
                const label k = tetTriI - 1;
                barycentric& y = coordinates(p);
                const barycentric y0 = y;
                y = barycentric
                (
                    y0.a(),
                    y0[tl.perm[k][0]],
                    y0[tl.perm[k][1]],
                    y0[tl.perm[k][2]]
                );
                p.tetFace() = tl.face[k];
                p.tetPt() = tl.tetPt[k];
            }
        }


private:

        //- particle has no setter for its coordinates; the object is not
        //  const, only the accessor is
        static barycentric& coordinates(particle& p)
        {
            return const_cast<barycentric&>(p.coordinates());
        }

        //- particle::trackToStationaryTri in a tet of positive volume,
        //  operation for operation
        scalar trackToTri
        (
            particle& p,
            const vector& displacement,
            const scalar fraction,
            label& tetTriI
        ) const
        {
            const tetEntry& te = tet(p);
            const scalar detA = te.detA;

            const barycentric y0 = p.coordinates();
            const barycentric Tx1(displacement & te.T);

            label iH = -1;
            scalar muH = 1/detA;
            for (label i = 0; i < 4; ++i)
            {
                if (std::isnormal(Tx1[i]) && Tx1[i] < 0)
                {
                    const scalar mu = -y0[i]/Tx1[i];
                    if (0 <= mu && mu < muH)
                    {
                        iH = i;
                        muH = mu;
                    }
                }
            }

            barycentric yH = y0 + muH*Tx1;
            for (label i = 0; i < 4; ++i)
            {
                yH.replace(i, i == iH ? 0 : max(0, yH[i]));
            }
            if (iH == -1)
            {
                yH /= cmptSum(yH);
            }

            coordinates(p) = yH;
            tetTriI = iH;
            p.stepFraction() += fraction*muH*detA;

            return iH != -1 ? 1 - muH*detA : 0;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
