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
    Foam::completeTimes

Description
    Crash-safe time directories.  A run killed while it writes
    leaves a time directory with part of its objects; started from it, the
    next run aborts (or, worse, continues from a half-written cloud).

    Every write is therefore finished by a marker, uniform/writeComplete,
    written under a temporary name and renamed into place after every
    object of the time (fields, cloud, uniform/ with the collision models'
    random state) has been written.  Each processor directory carries its
    own marker; a time is complete when every rank's marker is there.  The
    earliest time directory is the initial state (written by the case
    writer, not by a run) and counts as complete without one.

    With startFrom latestTime, the times after the latest complete one are
    set aside before Time is constructed: renamed <time>.incomplete (never
    deleted), each said in one line, so OpenFOAM's latestTime is the
    latest complete time.

    The markers are per processor directory, so only the uncollated file
    handler (OpenFOAM's default) is supported; the others are refused.

SourceFiles
    completeTimes.C

\*---------------------------------------------------------------------------*/

#ifndef completeTimes_H
#define completeTimes_H

#include "argList.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class completeTimes
{
    // Private Member Functions

        //- Whether time directory name of the times in dir is complete
        //  (the earliest time directory always is)
        static bool complete
        (
            const fileName& dir,
            const instantList& times,
            const label i
        );

        //- The latest time complete on every rank (-GREAT: none)
        static scalar latestCompleteOnAllRanks
        (
            const fileName& dir,
            const instantList& times
        );


public:

    //- The marker written last into <time>/uniform
    static const word markerName;

    //- Suffix of a time directory set aside
    static const word setAsideSuffix;


    // Static Member Functions

        //- Stop with a FatalError unless the file handler is uncollated
        static void requireUncollated();

        //- Before Time exists: with startFrom latestTime (the default),
        //  set aside every time directory after the latest complete one
        static void setAsideIncomplete(const argList& args);

        //- After Time exists: warn when the start time is not complete
        //  (startFrom startTime or firstTime naming a cut-off write)
        static void checkStartTime(const Time& runTime);

        //- After runTime.write(): mark this rank's time directory complete
        static void markComplete(const Time& runTime);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
