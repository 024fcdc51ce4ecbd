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
Application
    dsmcParcelFoam

Description
    Transient solver for the gas-solid riser of Tanaka et al.:
    a cloud of spinning parcels (basicSpinningCloud: forces Eq. 3-7, torque
    Eq. 8, DSMC collisions Eq. 1-2 and 9-13 as its stochastic collision
    model) two-way coupled with an inviscid, incompressible,
    void-fraction-weighted gas (Eq. 14-17) on a doubly periodic mesh.  A
    mean driving pressure gradient, adjusted every step, holds the
    superficial gas velocity at the value set in constant/gasProperties.

    A coupling filter (constant/gasProperties couplingFilter, default none:
    Eq. 16-17 as written) gives the coupling a physical length: the gas
    then sees the parcels' solid fraction and momentum source filtered
    (alphapFiltered), and the parcels see the filtered gas velocity
    (UFiltered) and pressure gradient.

    Pressure p is the periodic part of the kinematic pressure; the real
    pressure gradient (including the driving gradient and the hydrostatic
    weight of the gas, so that the mean gradient carries the weight of the
    whole mixture) is the field gradp [Pa/m] the particles see.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pimpleControl.H"
#include "basicSpinningCloud.H"
#include "CloudModelNames.H"
#include "uniformDimensionedFields.H"
#include "cyclicPolyPatch.H"
#include "processorCyclicPolyPatch.H"
#include "OFstream.H"
#include "clockTime.H"
#include "staticReconstruct.H"
#include "voidFractionClipping.H"
#include "completeTimes.H"
#include "drivingGradientCorrectors.H"
#include "couplingFilter.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Gas-solid riser with DSMC particle collisions on a doubly periodic"
        " mesh (Tanaka et al.): spinning parcels two-way coupled with an"
        " inviscid void-fraction-weighted gas at constant superficial"
        " velocity."
    );
    argList::addOption("cloud", "name", "cloud name (default: cloud)");

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"

    // Crash-safe restarts: latestTime is the latest complete write
    completeTimes::requireUncollated();
    completeTimes::setAsideIncomplete(args);

    #include "createTime.H"
    #include "stopIfFinished.H"
    completeTimes::checkStartTime(runTime);
    #include "createMesh.H"
    #include "checkPeriodicMesh.H"
    #include "createControl.H"
    #include "readGravitationalAcceleration.H"
    #include "readTimeStepControls.H"
    #include "createFields.H"
    #include "readCouplingLimits.H"
    #include "checkCase.H"
    #include "createRunControls.H"

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "limitTimeStep.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        #include "particlePressureGradient.H"

        const scalar cloudStart = wallClock.elapsedTime();
        cloud.evolve();
        cloudTime += wallClock.elapsedTime() - cloudStart;

        #include "couplingSources.H"

        // The gas, Eq. 14-15 of Tanaka et al., with the driving gradient
        // corrected by every pressure corrector
        {
            addProfiling(gasProf, "dsmcParcelFoam::gas");

            while (pimple.loop())
            {
                #include "UcEqn.H"

                while (pimple.correct())
                {
                    const bool finalCorrector =
                        drivingCorrectors.finalPisoCorrector(pimple);
                    #include "pEqn.H"
                }

                #include "settleDrivingGradient.H"
            }
        }

        #include "returnDragMomentum.H"
        #include "writeRiserStatistics.H"
        #include "checkDivergence.H"
        #include "write.H"

        runTime.printExecutionTime(Info);

        // Wall-clock totals (finer than ClockTime), e.g. for bench/riser
        Info<< "WallClock = " << wallClock.elapsedTime() << " s  CloudWallClock = "
            << cloudTime << " s" << nl << endl;
    }

    #include "reportRunTotals.H"

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
