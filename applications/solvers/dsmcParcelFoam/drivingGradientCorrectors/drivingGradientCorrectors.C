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
\*---------------------------------------------------------------------------*/

#include "drivingGradientCorrectors.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::drivingGradientCorrectors::drivingGradientCorrectors
(
    const scalar tolerance,
    const label maxExtraCorrectors,
    const scalar weightGradient
)
:
    tolerance_(tolerance),
    maxExtra_(maxExtraCorrectors),
    weightGradient_(weightGradient),
    correction_(GREAT),
    previousCorrection_(GREAT),
    extraCorrectors_(0)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::drivingGradientCorrectors::anotherCorrectorFollows
(
    const label extraLeft
) const
{
    return
        tolerance_ > 0
     && extraLeft > 0
     && correction_ > tolerance_*weightGradient_;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::drivingGradientCorrectors::corrected(const scalar dG)
{
    previousCorrection_ = correction_;
    correction_ = mag(dG);
}


bool Foam::drivingGradientCorrectors::finalPisoCorrector
(
    const pimpleControl& pimple
) const
{
    return
        pimple.corrPISO() == pimple.nCorrPISO()
     && !anotherCorrectorFollows(maxExtra_);
}


bool Foam::drivingGradientCorrectors::extraCorrectorNeeded
(
    const label extra
) const
{
    return
        extra < maxExtra_
     && tolerance_ > 0
     && max(correction_, previousCorrection_) > tolerance_*weightGradient_;
}


bool Foam::drivingGradientCorrectors::finalExtraCorrector
(
    const label extra
) const
{
    return !anotherCorrectorFollows(maxExtra_ - extra - 1);
}


void Foam::drivingGradientCorrectors::report() const
{
    if (extraCorrectors_)
    {
        Info<< "dsmcParcelFoam: " << extraCorrectors_ << " pressure correctors"
            << " beyond nCorrectors settled the driving gradient to "
            << "drivingGradientTolerance " << tolerance_ << nl;
    }
}


// ************************************************************************* //
