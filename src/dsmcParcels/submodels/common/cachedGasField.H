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
    Foam::cachedGasField

Description
    A derived gas field (e.g. curl(U) or grad(U)) stored in the mesh
    registry for the length of one cloud step, so that several submodels
    that need it (Magnus lift and viscous torque both need curl(U)) compute
    it once.  The first submodel that asks for it creates and owns it; the
    owner checks it out again when it releases it.

\*---------------------------------------------------------------------------*/

#ifndef cachedGasField_H
#define cachedGasField_H

#include "fvMesh.H"
#include "gasFieldAtParcel.H"

namespace Foam
{

template<class Type>
class cachedGasField
{
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;

    //- Registry name of the field
    word name_;

    //- Interpolation scheme name
    word scheme_;

    //- Whether this holder created the registered field
    bool owner_;

    //- The field at the parcels while cached
    gasFieldAtParcel<Type> atParcel_;


public:

    cachedGasField(const word& name, const word& scheme)
    :
        name_(name),
        scheme_(scheme),
        owner_(false),
        atParcel_()
    {}

    cachedGasField(const cachedGasField& f)
    :
        name_(f.name_),
        scheme_(f.scheme_),
        owner_(false),
        atParcel_()
    {}

    //- Register the field (computing it with make() unless another holder
    //  did already) and build its interpolation
    template<class MakeField>
    void acquire(const fvMesh& mesh, const MakeField& make)
    {
        if (!mesh.foundObject<fieldType>(name_))
        {
            fieldType* fPtr = new fieldType(name_, make());
            fPtr->store();
            owner_ = true;
        }

        const fieldType& field = mesh.lookupObject<fieldType>(name_);
        atParcel_.set(interpolation<Type>::New(scheme_, field));
    }

    //- Drop the interpolation; check the field out if this holder made it
    void release(const fvMesh& mesh)
    {
        atParcel_.clear();

        if (owner_ && mesh.foundObject<fieldType>(name_))
        {
            mesh.lookupObjectRef<fieldType>(name_).checkOut();
        }
        owner_ = false;
    }

    //- The interpolation (valid between acquire and release)
    const interpolation<Type>& interp() const
    {
        return atParcel_.interp();
    }

    //- The field's cell values when interpolated by cell, else null
    //  (valid between acquire and release)
    const Field<Type>* cellValues() const
    {
        return atParcel_.cellValues();
    }

    //- The field at a particle (valid between acquire and release)
    template<class ParticleType>
    inline Type at(const ParticleType& p) const
    {
        return atParcel_.at(p);
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
