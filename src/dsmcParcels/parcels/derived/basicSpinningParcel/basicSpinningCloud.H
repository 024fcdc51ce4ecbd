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
Typedef
    Foam::basicSpinningCloud

Description
    The kinematic cloud of spinning parcels used by dsmcParcelFoam: a
    KinematicCloud (as basicKinematicCloud), moved and summed by the
    tracking layer StaticMeshTrackingCloud, with the SpinningCloud layer for
    the fluid torque and the solver's parcel-level quantities.

\*---------------------------------------------------------------------------*/

#ifndef basicSpinningCloud_H
#define basicSpinningCloud_H

#include "Cloud.H"
#include "KinematicCloud.H"
#include "StaticMeshTrackingCloud.H"
#include "SpinningCloud.H"
#include "basicSpinningParcel.H"

namespace Foam
{
    typedef SpinningCloud
    <
        StaticMeshTrackingCloud<KinematicCloud<Cloud<basicSpinningParcel>>>
    >
        basicSpinningCloud;
}

#endif

// ************************************************************************* //
