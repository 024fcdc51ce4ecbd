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
Description
    The stock kinematic submodels (injection, dispersion, patch interaction,
    surface film, cloud function objects) and the torque models for the
    spinning cloud.  Forces and stochastic collision models have units of
    their own so that each compiles on its own.

\*---------------------------------------------------------------------------*/

#include "basicSpinningCloud.H"

#include "makeParcelCloudFunctionObjects.H"
#include "makeParcelDispersionModels.H"
#include "makeParcelInjectionModels.H"
#include "makeParcelPatchInteractionModels.H"
#include "makeParcelSurfaceFilmModels.H"

#include "NoTorque.H"
#include "ViscousTorque.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeParcelCloudFunctionObjects(basicSpinningCloud);
makeParcelDispersionModels(basicSpinningCloud);
makeParcelInjectionModels(basicSpinningCloud);
makeParcelPatchInteractionModels(basicSpinningCloud);
makeParcelSurfaceFilmModels(basicSpinningCloud);

makeParticleTorqueModel(basicSpinningCloud);
makeParticleTorqueModelType(NoTorque, basicSpinningCloud);
makeParticleTorqueModelType(ViscousTorque, basicSpinningCloud);

// ************************************************************************* //
