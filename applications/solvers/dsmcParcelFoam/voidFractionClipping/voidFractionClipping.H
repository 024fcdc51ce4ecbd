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

// Where the parcels pack a cell beyond 1 - alphacMin the gas equations lose
// meaning and the void fraction is clipped.  The run says so: a warning the
// first time, then one summary per write time (steps clipped since the last
// write, most cells clipped at once, largest solid fraction); every step's
// count of clipped cells is a column of riser.dat.  A run that clips in
// every step (a dense scene without a packing model) is then told plainly
// without a warning per step.  (DSMC has no excluded volume: without the
// particleStress force nothing keeps the parcels of a dense scene apart.)
class voidFractionClipping
{
    Foam::scalar limit_;
    Foam::label nCells_ = 0;
    bool warned_ = false;
    Foam::label steps_ = 0;
    Foam::label clippedSteps_ = 0;
    Foam::label maxCells_ = 0;
    Foam::scalar maxTheta_ = 0;

public:

    explicit voidFractionClipping(const Foam::scalar alphacMin)
    :
        limit_(1 - alphacMin)
    {}

    //- Cells clipped in the last update (global)
    Foam::label nCells() const
    {
        return nCells_;
    }

    //- Count the cells above the limit (collective: call on every rank)
    void update(const Foam::scalarField& theta)
    {
        using namespace Foam;

        const scalar maxTheta = gMax(theta);
        nCells_ = 0;
        ++steps_;
        if (maxTheta > limit_)
        {
            forAll(theta, celli)
            {
                nCells_ += (theta[celli] > limit_);
            }
            reduce(nCells_, sumOp<label>());
            ++clippedSteps_;
            maxCells_ = max(maxCells_, nCells_);
            maxTheta_ = max(maxTheta_, maxTheta);

            if (!warned_)
            {
                Warning
                    << "Solid fraction " << maxTheta << " above 1 - alphacMin = "
                    << limit_ << " in " << nCells_ << " cells: void fraction"
                    << " clipped (the gas equations lose meaning at close"
                    << " packing).  Later clipping is summed up at each write"
                    << " time and counted per step in riser.dat" << endl;
                warned_ = true;
            }
        }
    }

    //- Forget the counts (the start-up evaluation is not a time step)
    void resetCounts()
    {
        steps_ = 0;
        clippedSteps_ = 0;
        maxCells_ = 0;
        maxTheta_ = 0;
    }

    //- The summary since the last call (at a write time)
    void report()
    {
        using namespace Foam;

        if (clippedSteps_)
        {
            // DSMC has no excluded volume: nothing stops the parcels from
            // filling a cell beyond its volume
            const char* beyondCell =
                maxTheta_ > 1
              ? ": more particle volume than cell volume (DSMC has no"
                " excluded volume; the particleStress force keeps dense"
                " clusters below packing)"
              : "";
            Warning
                << "Void fraction clipped at 1 - alphacMin = " << limit_
                << " in " << clippedSteps_ << " of the last " << steps_
                << " steps (at most " << maxCells_ << " cells at once,"
                << " largest solid fraction " << maxTheta_ << ")"
                << beyondCell << endl;
        }
        resetCounts();
    }
};
