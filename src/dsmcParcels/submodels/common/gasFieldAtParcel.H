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
    Foam::gasFieldAtParcel

Description
    A gas field's value at a parcel: its interpolation, or, when the
    interpolation is interpolationCell, the cell value read directly
    (the same value without the virtual call).  Set while the field is
    cached for a cloud step, cleared after.

\*---------------------------------------------------------------------------*/

#ifndef gasFieldAtParcel_H
#define gasFieldAtParcel_H

#include "interpolation.H"
#include "interpolationCell.H"
#include "GeometricField.H"
#include "volMesh.H"
#include "fvPatchField.H"

namespace Foam
{

//- The cell values of the field interp interpolates when it interpolates
//  by cell (interpolationCell: a parcel's value is its cell's), else null
template<class Type>
inline const Field<Type>* cellValuesIfCellInterpolated
(
    const interpolation<Type>& interp
)
{
    return
        isA<interpolationCell<Type>>(interp)
      ? &interp.psi().primitiveField()
      : nullptr;
}


template<class Type>
class gasFieldAtParcel
{
    //- Interpolation of the field while set
    autoPtr<interpolation<Type>> interpPtr_;

    //- The field's cell values while set, when the interpolation is
    //  interpolationCell
    const Field<Type>* cellValues_ = nullptr;


public:

    //- Use interp, the interpolation of a gas field
    void set(autoPtr<interpolation<Type>>&& interp)
    {
        interpPtr_ = std::move(interp);
        cellValues_ = cellValuesIfCellInterpolated(*interpPtr_);
    }

    //- Drop the interpolation and the cell values
    void clear()
    {
        interpPtr_.clear();
        cellValues_ = nullptr;
    }

    //- The interpolation (valid while set)
    const interpolation<Type>& interp() const
    {
        return *interpPtr_;
    }

    //- The field's cell values while set and interpolated by cell, else
    //  null
    const Field<Type>* cellValues() const
    {
        return cellValues_;
    }

    //- The field at a particle (valid while set)
    template<class ParticleType>
    inline Type at(const ParticleType& p) const
    {
        return
            cellValues_
          ? (*cellValues_)[p.cell()]
          : interpPtr_->interpolate(p.coordinates(), p.currentTetIndices());
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
