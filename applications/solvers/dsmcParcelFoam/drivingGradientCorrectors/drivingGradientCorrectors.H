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
    Foam::drivingGradientCorrectors

Description
    How many pressure correctors a step takes, and which of them solves
    with fvSolution's pFinal.

    Every corrector corrects the driving pressure gradient that holds the
    superficial velocity (drivingPressureGradient.H).  After fvSolution's
    nCorrectors, further correctors follow, at most maxExtraCorrectors,
    until the corrections of the last two are both below
    drivingGradientTolerance times the mixture's weight gradient
    (controlDict; readTimeStepControls.H).  One small correction alone
    can be small by chance where the correction changes sign between
    correctors: at 50 m/s that stopped the correctors early in 2 steps of
    3159, and the phases' momentum then balanced only to 4e-3 of the
    weight in them (studies/results/stability_map).

    The pressure solve of a corrector that may be the step's last takes
    pFinal, the others p.  pimpleControl alone would give pFinal to the
    nCorrectors-th corrector even when further correctors certainly
    follow, and p to those that end the step.

SourceFiles
    drivingGradientCorrectors.C

\*---------------------------------------------------------------------------*/

#ifndef drivingGradientCorrectors_H
#define drivingGradientCorrectors_H

#include "pimpleControl.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                  Class drivingGradientCorrectors Declaration
\*---------------------------------------------------------------------------*/

class drivingGradientCorrectors
{
    // Private data

        //- drivingGradientTolerance: the fraction of the weight gradient
        //  (0: no further correctors)
        const scalar tolerance_;

        //- maxExtraCorrectors
        const label maxExtra_;

        //- The mixture's weight gradient [m/s2] (readCouplingLimits.H)
        const scalar weightGradient_;

        //- |dG| of the last corrector and of the one before it
        scalar correction_;
        scalar previousCorrection_;

        //- Correctors beyond nCorrectors, over the run
        label extraCorrectors_;


    // Private Member Functions

        //- Whether the test will ask for a corrector after the next one,
        //  whatever that one gives: the test takes the last two
        //  corrections, and the one before the next is already above the
        //  tolerance (extraLeft: the further correctors still allowed)
        bool anotherCorrectorFollows(const label extraLeft) const;


public:

    // Constructors

        drivingGradientCorrectors
        (
            const scalar tolerance,
            const label maxExtraCorrectors,
            const scalar weightGradient
        );


    // Member Functions

        //- The correction |dG| a corrector made
        void corrected(const scalar dG);

        //- Whether this PISO corrector of pimpleControl solves with pFinal
        bool finalPisoCorrector(const pimpleControl& pimple) const;

        //- Whether the driving gradient asks for the extra corrector
        //  extra (0, 1, ...) after the PISO correctors
        bool extraCorrectorNeeded(const label extra) const;

        //- Whether the extra corrector extra solves with pFinal
        bool finalExtraCorrector(const label extra) const;

        //- Count an extra corrector taken
        void countExtra()
        {
            ++extraCorrectors_;
        }

        //- The run's extra correctors, to Info (when there were any)
        void report() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
