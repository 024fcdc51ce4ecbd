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

// Pressure correction for Eq. 14-15 (PISO in OpenFOAM's way, as DPMFoam).
// Each corrector sees the driving gradient the previous one left, so the
// last one leaves the momentum equation and the superficial velocity
// consistent (the final correction of G is small).
{
    #include "phicForces.H"

    volVectorField HbyA(constrainHbyA(rAUc*UcEqn.H(), Uc, p));

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA) + alphacf*rAUcf*fvc::ddtCorr(Uc, phic)
    );

    phiHbyA += phicForces;

    constrainPressure(p, Uc, phiHbyA, rAUcf);

    while (pimple.correctNonOrthogonal())
    {
        // Eq. 14: ddt(alphac) + div(alphac U) = 0
        fvScalarMatrix pEqn
        (
            fvm::laplacian(alphacf*rAUcf, p)
         ==
            fvc::ddt(alphac) + fvc::div(alphacf*phiHbyA)
        );

        pEqn.setReference(pRefCell, pRefValue);

        // pFinal only where this corrector may end the step (finalCorrector,
        // dsmcParcelFoam.C)
        pEqn.solve
        (
            mesh.solver
            (
                p.select(finalCorrector && pimple.finalNonOrthogonalIter())
            )
        );

        if (pimple.finalNonOrthogonalIter())
        {
            phic = phiHbyA - pEqn.flux()/alphacf;

            p.relax();

            Uc = HbyA
              + rAUc*reconstructFlux((phicForces - pEqn.flux()/alphacf)/rAUcf);
            Uc.correctBoundaryConditions();
        }
    }

    #include "drivingPressureGradient.H"

    alphaPhic = alphacf*phic;
}
