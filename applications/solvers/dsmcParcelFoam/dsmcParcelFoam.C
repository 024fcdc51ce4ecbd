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

    // Crash-safe restarts (issue 15): latestTime is the latest complete write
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

    word deltaTLimit("fixed");
    // |dG| of the last two correctors: the gradient has settled when both
    // are below the tolerance.  One alone can be small by chance where the
    // correction changes sign between correctors: at 50 m/s that stopped
    // the correctors early in 2 steps of 3159, and the phases' momentum
    // balanced only to 4e-3 of the weight in them (issue 16's map)
    scalar drivingCorrection = GREAT;
    scalar previousDrivingCorrection = GREAT;
    label extraCorrectors = 0;          // beyond nCorrectors, over the run

    // Whether the driving gradient's test will ask for a corrector after
    // the next one whatever that one gives: the test takes the last two
    // corrections, and the one before the next is already above the
    // tolerance (extraLeft: the further correctors still allowed then)
    const auto anotherCorrectorFollows = [&](const label extraLeft)
    {
        return
            drivingGradientTolerance > 0
         && extraLeft > 0
         && drivingCorrection > drivingGradientTolerance*weightGradient;
    };

    // The pressure solve of a corrector that may be the step's last takes
    // fvSolution's pFinal, the others p (pEqn.H).  pimpleControl alone
    // would give pFinal to the nCorrectors-th corrector even when further
    // correctors certainly follow, and p to those that end the step.
    bool finalCorrector = false;
    autoPtr<OFstream> riserFile;
    clockTime wallClock;
    scalar cloudTime = 0;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "limitTimeStep.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        // OpenFOAM profiling (controlDict profiling { active yes; }):
        // the solver's stages, beside cloud::solve and the linear solvers
        addProfiling(gradpProf, "dsmcParcelFoam::gradp");

        // Particles see the pressure gradient of the previous step; with a
        // coupling filter the gradient of the filtered pressure (on a
        // uniform periodic mesh the filter and the gradient commute: the
        // filtered gradient at the cost of one filtered scalar)
        if (!filterModel.active())
        {
            gradp = rhoc*(fvc::grad(p) + drivingGradient*flowDirection);
        }
        else
        {
            volScalarField pFiltered("pFiltered", p);
            filterModel.filter(pFiltered);
            gradp =
                rhoc*(fvc::grad(pFiltered) + drivingGradient*flowDirection);
        }
        endProfiling(gradpProf);

        const scalar cloudStart = wallClock.elapsedTime();
        cloud.evolve();
        cloudTime += wallClock.elapsedTime() - cloudStart;

        addProfiling(sourcesProf, "dsmcParcelFoam::voidFractionAndSources");
        #include "updateVoidFraction.H"
        alphacf = fvc::interpolate(alphac);
        alphaPhic = alphacf*phic;

        // Eq. 17: the particles' reaction on the gas
        fvVectorMatrix cloudSU(cloud.SU(Uc));
        volVectorField cloudVolSUSu
        (
            IOobject("cloudVolSUSu", runTime.timeName(), mesh),
            mesh,
            dimensionedVector(cloudSU.dimensions()/dimVolume, Zero),
            zeroGradientFvPatchVectorField::typeName
        );
        cloudVolSUSu.primitiveFieldRef() = -cloudSU.source()/mesh.V();
        cloudVolSUSu.correctBoundaryConditions();
        cloudSU.source() = Zero;
        #include "filterMomentumSource.H"
        endProfiling(sourcesProf);

        {
            addProfiling(gasProf, "dsmcParcelFoam::gas");
            while (pimple.loop())
            {
                #include "UcEqn.H"

                while (pimple.correct())
                {
                    finalCorrector =
                        pimple.corrPISO() == pimple.nCorrPISO()
                     && !anotherCorrectorFollows(maxExtraCorrectors);
                    #include "pEqn.H"
                }

                // Further correctors until the driving gradient settles
                // (readTimeStepControls.H: drivingGradientTolerance)
                for
                (
                    label extra = 0;
                    extra < maxExtraCorrectors
                 && drivingGradientTolerance > 0
                 && max(drivingCorrection, previousDrivingCorrection)
                  > drivingGradientTolerance*weightGradient;
                    ++extra
                )
                {
                    finalCorrector =
                        !anotherCorrectorFollows(maxExtraCorrectors - extra - 1);
                    #include "pEqn.H"
                    ++extraCorrectors;
                }
            }
        }

        addProfiling(parcelSumsProf, "dsmcParcelFoam::returnDragMomentum");
        #include "returnDragMomentum.H"
        endProfiling(parcelSumsProf);

        addProfiling(statsProf, "dsmcParcelFoam::riserStatistics");
        #include "writeRiserStatistics.H"
        endProfiling(statsProf);

        #include "checkDivergence.H"

        filterModel.report();

        if (runTime.writeTime())
        {
            cloud.meanParticleVelocity(Up);
            voidFraction.report();
        }

        if (runTime.write())
        {
            // Last, after every object of the time: the write is complete
            completeTimes::markComplete(runTime);
        }

        runTime.printExecutionTime(Info);

        // Wall-clock totals (finer than ClockTime), e.g. for bench/riser
        Info<< "WallClock = " << wallClock.elapsedTime() << " s  CloudWallClock = "
            << cloudTime << " s" << nl << endl;
    }

    if (extraCorrectors)
    {
        Info<< "dsmcParcelFoam: " << extraCorrectors << " pressure correctors"
            << " beyond nCorrectors settled the driving gradient to "
            << "drivingGradientTolerance " << drivingGradientTolerance << nl;
    }
    Info<< "dsmcParcelFoam: wall time " << wallClock.elapsedTime()
        << " s, of which cloud " << cloudTime << " s";
    if (filterModel.active())
    {
        Info<< ", coupling filter " << filterModel.wallTime() << " s";
    }
    Info<< nl
        << "End\n" << endl;

    return 0;
}


// ************************************************************************* //
