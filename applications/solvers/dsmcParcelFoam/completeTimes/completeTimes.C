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

#include "completeTimes.H"
#include "IFstream.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "fileOperation.H"
#include "uncollatedFileOperation.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::completeTimes::markerName("writeComplete");
const Foam::word Foam::completeTimes::setAsideSuffix(".incomplete");


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::completeTimes::complete
(
    const fileName& dir,
    const instantList& times,
    const label i
)
{
    return i == 0 || isFile(dir/times[i].name()/"uniform"/markerName);
}


Foam::scalar Foam::completeTimes::latestCompleteOnAllRanks
(
    const fileName& dir,
    const instantList& times
)
{
    // Largest local complete time below the bound (-GREAT: none)
    auto latestBelow = [&](const scalar bound)
    {
        for (label i = times.size() - 1; i >= 0; --i)
        {
            if (times[i].value() <= bound && complete(dir, times, i))
            {
                return times[i].value();
            }
        }
        return -GREAT;
    };

    scalar candidate = returnReduce(latestBelow(GREAT), minOp<scalar>());
    while (candidate > -GREAT)
    {
        // Complete here too?  Times are compared by value: each rank writes
        // the same time names
        bool here = false;
        forAll(times, i)
        {
            if
            (
                mag(times[i].value() - candidate) <= SMALL*max(1, mag(candidate))
             && complete(dir, times, i)
            )
            {
                here = true;
            }
        }
        if (returnReduce(here, andOp<bool>()))
        {
            return candidate;
        }
        const scalar below =
            candidate - SMALL*max(1, mag(candidate)) - VSMALL;
        candidate = returnReduce(latestBelow(below), minOp<scalar>());
    }
    return candidate;
}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

void Foam::completeTimes::requireUncollated()
{
    if (fileHandler().type() != fileOperations::uncollatedFileOperation::typeName)
    {
        FatalErrorInFunction
            << "the '" << fileHandler().type() << "' file handler is not "
            << "supported: dsmcParcelFoam marks each write complete in every "
            << "processor directory (<time>/uniform/" << markerName
            << "), a layout the '" << fileHandler().type() << "' handler does "
            << "not have. Run with -fileHandler uncollated (the default), or "
            << "unset FOAM_FILEHANDLER / OptimisationSwitches fileHandler."
            << exit(FatalError);
    }
}


void Foam::completeTimes::setAsideIncomplete(const argList& args)
{
    // system/controlDict of the (global) case, read before Time exists
    const fileName controlDictPath
    (
        args.rootPath()/args.globalCaseName()/"system"/"controlDict"
    );
    word startFrom("latestTime");
    {
        IFstream is(controlDictPath);
        if (is.good())
        {
            const dictionary controlDict(is);
            controlDict.readIfPresent("startFrom", startFrom);
        }
    }
    if (startFrom != "latestTime")
    {
        return;
    }

    const fileName dir(args.path());
    const instantList times(TimePaths::findTimes(dir, "constant"));
    const scalar latest = latestCompleteOnAllRanks(dir, times);
    if (latest <= -GREAT)
    {
        return;
    }

    forAll(times, i)
    {
        if (times[i].value() <= latest + SMALL*max(1, mag(latest)))
        {
            continue;
        }
        const fileName timeDir(dir/times[i].name());
        fileName aside(timeDir + setAsideSuffix);
        for (label n = 2; exists(aside, false, false); ++n)
        {
            aside = timeDir + setAsideSuffix + "-" + Foam::name(n);
        }
        if (!mv(timeDir, aside))
        {
            FatalErrorInFunction
                << "cannot set the incomplete time directory " << timeDir
                << " aside as " << aside << exit(FatalError);
        }
        const word why
        (
            complete(dir, times, i)
          ? "complete here but not on every processor"
          : "cut off: no uniform/" + markerName
        );
        if (Pstream::master())
        {
            Info<< "dsmcParcelFoam: time " << times[i].name()
                << " is incomplete (" << why << "); set aside as "
                << aside.name() << ", restarting from the latest complete "
                << "time " << latest << endl;
        }
        else
        {
            Pout<< "dsmcParcelFoam: time " << times[i].name()
                << " is incomplete (" << why << "); set aside as "
                << aside.name() << endl;
        }
    }
}


void Foam::completeTimes::checkStartTime(const Time& runTime)
{
    const instantList times(runTime.times());
    bool ok = true;
    forAll(times, i)
    {
        if (times[i].name() == runTime.timeName())
        {
            ok = complete(runTime.path(), times, i);
        }
    }
    if (!returnReduce(ok, andOp<bool>()))
    {
        WarningInFunction
            << "the start time " << runTime.timeName() << " has no uniform/"
            << markerName << " on every processor: it was written by an "
            << "older dsmcParcelFoam or cut off while writing. With "
            << "startFrom latestTime the latest complete time is used."
            << nl << endl;
    }
}


void Foam::completeTimes::markComplete(const Time& runTime)
{
    const fileName dir(runTime.timePath()/"uniform");
    mkDir(dir);
    const fileName marker(dir/markerName);
    const fileName partial(marker + ".tmp");
    {
        OFstream os(partial);
        os  << "// Every object of time " << runTime.timeName()
            << " was written before this file (dsmcParcelFoam's complete writes)\n"
            << "time " << runTime.timeName() << ";\n"
            << "index " << runTime.timeIndex() << ";\n";
        if (!os.good())
        {
            FatalErrorInFunction
                << "cannot write " << partial << exit(FatalError);
        }
    }
    if (!mv(partial, marker))
    {
        FatalErrorInFunction
            << "cannot rename " << partial << " to " << marker
            << exit(FatalError);
    }
}


// ************************************************************************* //
