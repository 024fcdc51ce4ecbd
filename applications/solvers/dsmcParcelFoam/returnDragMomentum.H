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

// Eq. 17 closed to round-off: the cloud gives the parcels the drag
// momentum the gas took implicitly (SpinningCloud::returnDragMomentum), at
// its next tracking pass or now when the parcels are written this step.
// The parcels' mass and momentum after it, for writeRiserStatistics.H: the
// cloud's totals plus the momentum given.
const scalar parcelMass = cloud.parcelMass();
vector parcelMomentum = cloud.parcelMomentum();
parcelMomentum += cloud.returnDragMomentum(Uc);
