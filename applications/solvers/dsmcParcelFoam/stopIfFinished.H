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

// A run restarted at or after its endTime is finished: say so and exit 0,
// before the checks of checkCase.H that would refuse an empty run
// (a script that resumes runs until they are done must not fail
// on the ones that are).  The criterion is Time::run()'s.
if
(
    runTime.value()
  > runTime.endTime().value() - 0.5*runTime.deltaTValue()
)
{
    Info<< "dsmcParcelFoam: time " << runTime.timeName()
        << " has reached endTime " << runTime.endTime().value()
        << ": the run is finished, nothing to do" << nl << nl
        << "End\n" << endl;
    return 0;
}
