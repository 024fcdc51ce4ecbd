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

// Time-step limits (system/controlDict), each reported when it binds:
//   maxCo                       gas Courant number
//   maxCollisionProbability     largest mean collision probability of a
//                               parcel per step, nu dt, i.e. the step as a
//                               fraction of the local mean free time
//                               (Sec. 3.1 of Tanaka et al.); only with collisions
//   maxDeltaTByRelaxationTime   step over the smallest Stokes relaxation
//                               time; 0 (default) = off, since the
//                               analytical integration is exact for any
//                               step; set it for the Euler scheme
//   maxDeltaT                   upper bound
// and the pressure-velocity coupling's convergence:
//   drivingGradientTolerance    further PISO correctors (beyond
//                               fvSolution's nCorrectors, at most
//                               maxExtraCorrectors) until the driving
//                               gradient's last two corrections are below this
//                               fraction of the mixture's weight
//                               (readCouplingLimits.H): unsettled, the momentum the
//                               phases exchange and the driving force do not
//                               balance (0.12 of the weight at 50 m/s with 3
//                               correctors, 2.4e-3 with 1e-5 and 1.3e-4
//                               with 1e-6, the default: the stability map); 0 = off
const dictionary& controlDict = runTime.controlDict();
const bool adjustTimeStep = controlDict.getOrDefault("adjustTimeStep", false);
const scalar maxCo = controlDict.getOrDefault<scalar>("maxCo", 0.5);
const scalar maxCollisionProbability =
    controlDict.getOrDefault<scalar>("maxCollisionProbability", 0.2);
const scalar maxDeltaTByRelaxationTime =
    controlDict.getOrDefault<scalar>("maxDeltaTByRelaxationTime", 0);
const scalar maxDeltaT = controlDict.getOrDefault<scalar>("maxDeltaT", GREAT);

if (maxCo <= 0 || maxCollisionProbability <= 0 || maxCollisionProbability > 1)
{
    FatalIOErrorInFunction(controlDict)
        << "maxCo must be positive and maxCollisionProbability in (0, 1]"
        << exit(FatalIOError);
}

// A step that is not positive and finite would run time backwards or stand
// still (Time::operator++ stops on a floating point exception otherwise)
if (!(runTime.deltaTValue() > 0 && runTime.deltaTValue() < GREAT))
{
    FatalIOErrorInFunction(controlDict)
        << "deltaT must be positive, not " << runTime.deltaTValue()
        << exit(FatalIOError);
}
if (!(maxDeltaT > 0) || maxDeltaTByRelaxationTime < 0)
{
    FatalIOErrorInFunction(controlDict)
        << "maxDeltaT must be positive (not " << maxDeltaT << ") and "
        << "maxDeltaTByRelaxationTime non-negative (not "
        << maxDeltaTByRelaxationTime << ")" << exit(FatalIOError);
}

const scalar drivingGradientTolerance =
    controlDict.getOrDefault<scalar>("drivingGradientTolerance", 1e-6);
const label maxExtraCorrectors =
    controlDict.getOrDefault<label>("maxExtraCorrectors", 20);
if (drivingGradientTolerance < 0 || maxExtraCorrectors < 0)
{
    FatalIOErrorInFunction(controlDict)
        << "drivingGradientTolerance and maxExtraCorrectors must be "
        << "non-negative" << exit(FatalIOError);
}
