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

#include "HardSphereImpulse.H"
#include "mathematicalConstants.H"
#include "error.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::HardSphereImpulse::HardSphereImpulse(const scalar e, const scalar muF)
:
    e_(e),
    muF_(muF)
{
    if (!(e_ >= 0 && e_ <= 1))
    {
        FatalErrorInFunction
            << "Coefficient of restitution e = " << e_
            << " is outside [0, 1]" << exit(FatalError);
    }
    if (!(muF_ >= 0))
    {
        FatalErrorInFunction
            << "Coefficient of friction muF = " << muF_
            << " is negative" << exit(FatalError);
    }
}


Foam::HardSphereImpulse::HardSphereImpulse(const dictionary& dict)
:
    e_(dict.get<scalar>("e")),
    muF_(dict.get<scalar>("muF"))
{
    if (!(e_ >= 0 && e_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'e' (coefficient of restitution) in dictionary "
            << dict.name() << " is " << e_ << ", outside [0, 1]"
            << exit(FatalIOError);
    }
    if (!(muF_ >= 0))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'muF' (coefficient of kinetic friction) in dictionary "
            << dict.name() << " is " << muF_ << ", must be >= 0"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::HardSphereImpulse::impulse
(
    const sphere& s1,
    const sphere& s2,
    const vector& n,
    bool* sliding
) const
{
    if (sliding) *sliding = false;

    // Velocity of the partner relative to the particle
    const vector g(s2.U - s1.U);
    const scalar gn = (n & g);

    if (gn >= 0)
    {
        // Separating or grazing: no impulse
        return Zero;
    }

    const scalar r1 = 0.5*s1.d;
    const scalar r2 = 0.5*s2.d;
    const scalar mu = s1.m*s2.m/(s1.m + s2.m);

    // Eq. 12 (reduced-mass form; = 0.5 (1 + e) m (n & g) for m1 = m2)
    const scalar Jn = (1 + e_)*mu*gn;

    // Slip velocity of the partner's contact point relative to the
    // particle's: (U2 - r2 w2^n) - (U1 + r1 w1^n), tangential part
    const vector gF(g - gn*n - ((r1*s1.omega + r2*s2.omega) ^ n));
    const scalar magGF = mag(gF);

    vector J(Jn*n);                                               // Eq. 11

    if (magGF > VSMALL)
    {
        const vector t(gF/magGF);

        // Inverse tangential effective mass; 7/(2 mu) for solid spheres
        const scalar B =
            1/s1.m + 1/s2.m + sqr(r1)/s1.I + sqr(r2)/s2.I;

        // Eq. 13: Coulomb sliding or the impulse that stops the slip
        // (= m|gF|/7 for equal solid spheres)
        const scalar Jslide = -muF_*Jn;
        const scalar Jstick = magGF/B;
        const scalar Jt = min(Jslide, Jstick);

        if (sliding) *sliding = (Jslide < Jstick);

        J += Jt*t;
    }

    return J;
}


void Foam::HardSphereImpulse::applyToFirst
(
    sphere& s1,
    const vector& n,
    const vector& J
)
{
    s1.U += J/s1.m;                                               // Eq. 9
    s1.omega += (0.5*s1.d/s1.I)*(n ^ J);                          // Eq. 10
}


void Foam::HardSphereImpulse::applyToSecond
(
    sphere& s2,
    const vector& n,
    const vector& J
)
{
    // Impulse -J at the contact point -r2 n: torque (-r2 n)^(-J) = r2 n^J
    s2.U -= J/s2.m;
    s2.omega += (0.5*s2.d/s2.I)*(n ^ J);
}


Foam::vector Foam::HardSphereImpulse::sampleNormal
(
    const vector& g,
    const scalar r1,
    const scalar r2
)
{
    const vector gHat(g/mag(g));

    // Orthonormal pair perpendicular to gHat, built from the Cartesian axis
    // least aligned with it
    const vector a
    (
        mag(gHat.x()) < mag(gHat.y())
      ? (mag(gHat.x()) < mag(gHat.z()) ? vector(1, 0, 0) : vector(0, 0, 1))
      : (mag(gHat.y()) < mag(gHat.z()) ? vector(0, 1, 0) : vector(0, 0, 1))
    );
    vector e1(gHat ^ a);
    e1 /= mag(e1);
    const vector e2(gHat ^ e1);

    // Impact parameter uniform over the collision disc: (b/d12)^2 = r1
    const scalar sinTheta = sqrt(r1);
    const scalar cosTheta = sqrt(max(1 - r1, scalar(0)));
    const scalar phi = constant::mathematical::twoPi*r2;

    return -cosTheta*gHat + sinTheta*(cos(phi)*e1 + sin(phi)*e2);
}


Foam::scalar Foam::HardSphereImpulse::energy(const sphere& s)
{
    return 0.5*s.m*magSqr(s.U) + 0.5*s.I*magSqr(s.omega);
}


// ************************************************************************* //
