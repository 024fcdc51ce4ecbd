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
    Stochastic (DSMC) collision models for the spinning cloud:
    none, modifiedNanbu (Eq. 1-2 of Tanaka et al.) and noTimeCounter (Bird), both
    with the hard-sphere impulse of Eq. 9-13.

\*---------------------------------------------------------------------------*/

#include "basicSpinningCloud.H"
#include "makeParcelStochasticCollisionModels.H"
#include "ModifiedNanbu.H"
#include "NoTimeCounter.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeParcelStochasticCollisionModels(basicSpinningCloud);
makeStochasticCollisionModelType(ModifiedNanbu, basicSpinningCloud);
makeStochasticCollisionModelType(NoTimeCounter, basicSpinningCloud);

// ************************************************************************* //
