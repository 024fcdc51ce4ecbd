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

// Eq. 15, inviscid and void-fraction weighted, written so that the
// momentum the gas and the particles exchange cancels exactly:
//   alphac DU/Dt = -alphac grad(p_total)/rho + alphac g + F_p/rho
//                = -grad(p_total)/rho + alphap grad(p_total)/rho + alphac g + F_p/rho
// p_total = rho (p + G z): p is the periodic part of the kinematic
// pressure, G the mean driving gradient (drivingGradient).  The term
// alphap grad(p_total) is the reaction of the particles' pressure-gradient
// force (Eq. 3, the coupled totalPressureGradient force): it comes with
// the reaction of the drag and lift in cloudSU, accumulated where and when
// the force acted, so it cancels that force to round-off.  The implicit
// part of the drag stays in cloudSU, the explicit part is cloudVolSUSu.
// The convection term is in conservative form so that the domain sum of
// the equation is the rate of change of the gas momentum.
fvVectorMatrix UcEqn
(
    fvm::ddt(alphac, Uc) + fvm::div(alphaPhic, Uc)
 ==
    (1.0/rhoc)*cloudSU
);

UcEqn.relax();

volScalarField rAUc(1.0/UcEqn.A());
surfaceScalarField rAUcf("Dp", fvc::interpolate(rAUc));

// Fluxes of the forces other than the periodic pressure: particle reaction
// (drag, lift and pressure-gradient force), gravity on the gas and
// the mean driving gradient.  Each is interpolated to the faces before the
// face coefficient multiplies it, so that reconstructing phicForces/rAUcf
// returns forces whose domain sum is that of the cell forces: no momentum
// is made or lost where rAUc varies (dense cells).
// The parts that stay the same through the correctors are summed once
const surfaceScalarField phicForcesFixed
(
    "phicForcesFixed",
    rAUcf*fvc::flux(cloudVolSUSu/rhoc)
  + alphacf*rAUcf*(g & mesh.Sf())
);
surfaceScalarField phicForces("phicForces", phicForcesFixed);
#include "phicForces.H"

if (pimple.momentumPredictor())
{
    solve
    (
        UcEqn
     ==
        reconstructFlux
        (
            phicForces/rAUcf - fvc::snGrad(p)*mesh.magSf()
        )
    );
}
