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
    Foam::staticReconstruct

Description
    fvc::reconstruct of face fluxes on a static mesh, with the face-geometry
    tensor inv(sum_f SfHat Sf) of each cell computed once instead of at
    every call (four calls a step: the momentum predictor and each pressure
    corrector).  The operations are fvc::reconstruct's (v1912), so the
    result is the same to the bit.

\*---------------------------------------------------------------------------*/

#ifndef staticReconstruct_H
#define staticReconstruct_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "fvcSurfaceIntegrate.H"
#include "extrapolatedCalculatedFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class staticReconstruct
{
    // Private data

        const fvMesh& mesh_;

        //- Unit face normals
        const surfaceVectorField SfHat_;

        //- Per cell inv(sum over its faces of SfHat Sf)
        const volTensorField invSfHatSf_;


public:

    // Constructors

        explicit staticReconstruct(const fvMesh& mesh)
        :
            mesh_(mesh),
            SfHat_(mesh.Sf()/mesh.magSf()),
            invSfHatSf_(inv(fvc::surfaceSum(SfHat_*mesh.Sf())))
        {
            if (mesh.moving() || mesh.changing())
            {
                FatalErrorInFunction
                    << "The stored face geometry needs a static mesh"
                    << exit(FatalError);
            }
        }


    // Member Operators

        //- As fvc::reconstruct(ssf)
        tmp<volVectorField> operator()(const surfaceScalarField& ssf) const
        {
            tmp<volVectorField> treconField
            (
                new volVectorField
                (
                    IOobject
                    (
                        "volIntegrate(" + ssf.name() + ')',
                        ssf.instance(),
                        mesh_,
                        IOobject::NO_READ,
                        IOobject::NO_WRITE
                    ),
                    invSfHatSf_ & fvc::surfaceSum(SfHat_*ssf),
                    extrapolatedCalculatedFvPatchField<vector>::typeName
                )
            );

            treconField.ref().correctBoundaryConditions();

            return treconField;
        }

        tmp<volVectorField> operator()
        (
            const tmp<surfaceScalarField>& tssf
        ) const
        {
            tmp<volVectorField> treconField(operator()(tssf()));
            tssf.clear();
            return treconField;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
