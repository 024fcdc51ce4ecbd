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
    Foam::HardSphereImpulse

Description
    Impulsive equations of motion of a binary collision of rigid spheres
    with restitution and Coulomb friction (Tanaka et al., section 2.1.4,
    Tanaka & Tsuji 1991), shared by the DSMC collision schemes
    (modifiedNanbu, noTimeCounter).

    Particle 1 ("the particle") and particle 2 ("the partner"); n is the unit
    normal from the centre of 1 to the contact point (towards 2), g = U2 - U1
    the velocity of the partner relative to the particle.

        U1* = U1 + J/m1                                          (Eq. 9)
        w1* = w1 + (d1/(2 I1)) n ^ J                             (Eq. 10)
        J   = Jn n + Jt t                                        (Eq. 11)
        Jn  = (1 + e) mu (n & g)        [= (1/2)(1 + e) m (n & g),
                                          equal masses]         (Eq. 12)
        Jt  = min(-muF Jn, |gF|/B)      [= (1/7) m |gF| for equal
                                          solid spheres]         (Eq. 13)

    with mu = m1 m2/(m1 + m2) the reduced mass,
    gF = g - (n & g) n - (r1 w1 + r2 w2) ^ n the slip velocity of the
    partner's contact point relative to the particle's (r = d/2),
    t = gF/|gF| and B = 1/m1 + 1/m2 + r1^2/I1 + r2^2/I2 the inverse
    tangential effective mass: an impulse Jt along t changes the slip by
    -B Jt, so Jt = |gF|/B stops the slip exactly (assumption 4: no renewed
    slip). For solid spheres (I = m d^2/10, r^2/I = 5/(2 m)) B = 7/(2 mu),
    i.e. 2/7 of the reduced mass, which is the 1/7 m|gF| of Eq. 13 for
    equal spheres. The partner receives -J (its spin changes by
    (d2/(2 I2)) n ^ J, since its own outward normal is -n).

    The contact normal of a hard-sphere collision is sampled over the
    collision cross-section: the impact parameter b is uniform over the
    disc of radius d12 = (d1 + d2)/2, i.e. b = d12 sqrt(r1) and the azimuth
    phi = 2 pi r2, so that sin(theta) = b/d12 and
        n = -cos(theta) g/|g| + sin(theta) (cos(phi) e1 + sin(phi) e2)
    with (e1, e2) an orthonormal pair perpendicular to g (n & g < 0: the
    spheres approach).

    Energy: the normal part removes (1 - e^2)/(2) mu (n & g)^2 and the
    tangential part reduces |gF| without reversing it, so the kinetic
    energy (translation plus spin) of the pair never increases; with e = 1
    and muF = 0 it is conserved exactly.

SourceFiles
    HardSphereImpulse.C

\*---------------------------------------------------------------------------*/

#ifndef HardSphereImpulse_H
#define HardSphereImpulse_H

#include "vector.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class HardSphereImpulse Declaration
\*---------------------------------------------------------------------------*/

class HardSphereImpulse
{
public:

    //- State of one sphere entering the impulse equations
    struct sphere
    {
        vector U;       //!< velocity [m/s]
        vector omega;   //!< angular velocity [rad/s]
        scalar m;       //!< mass of one physical particle [kg]
        scalar d;       //!< diameter [m]
        scalar I;       //!< moment of inertia [kg m^2]
    };


private:

    // Private Data

        //- Coefficient of restitution e, in [0, 1]
        scalar e_;

        //- Coefficient of kinetic friction muF, >= 0
        scalar muF_;


public:

    // Constructors

        //- Construct from coefficients (checked)
        HardSphereImpulse(const scalar e, const scalar muF);

        //- Construct from dictionary: keywords e and muF (FatalIOError
        //- naming the dictionary and keyword when missing or out of range)
        explicit HardSphereImpulse(const dictionary& dict);


    // Member Functions

        scalar e() const { return e_; }
        scalar muF() const { return muF_; }

        //- Impulse J on sphere 1 (Eq. 11-13); n from 1 towards 2.
        //  Returns zero when the spheres do not approach (n & g >= 0).
        //  If sliding is set, it tells whether the sliding branch of
        //  Eq. 13 (-muF Jn < |gF|/B) was taken.
        vector impulse
        (
            const sphere& s1,
            const sphere& s2,
            const vector& n,
            bool* sliding = nullptr
        ) const;

        //- Apply impulse J to sphere 1 (Eq. 9-10)
        static void applyToFirst(sphere& s1, const vector& n, const vector& J);

        //- Apply the reaction -J to sphere 2 (its normal is -n)
        static void applyToSecond(sphere& s2, const vector& n, const vector& J);

        //- Sample the contact normal (from 1 towards 2) of a hard-sphere
        //  collision with relative velocity g = U2 - U1 from two uniform
        //  random numbers r1 (impact parameter) and r2 (azimuth) in [0,1).
        //  Requires mag(g) > 0.
        static vector sampleNormal
        (
            const vector& g,
            const scalar r1,
            const scalar r2
        );

        //- Translational plus rotational kinetic energy of one sphere
        static scalar energy(const sphere& s);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
