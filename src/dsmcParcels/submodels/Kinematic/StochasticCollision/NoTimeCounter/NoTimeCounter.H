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
    Foam::NoTimeCounter

Description
    Bird's no-time-counter (NTC) DSMC collision scheme (Bird 1994,
    section 11.1), the pair scheme kept for comparison with modifiedNanbu:
    both partners of a collision are updated with the same impulse
    (HardSphereImpulse, Eq. 9-13) so every collision conserves momentum to
    round-off (energy too for e = 1, muF = 0).

    Per cell of volume V with N >= 2 parcels of mean weight w (nParticle)
        N_sel = (1/2) N (N - 1) w (sigma g)_max dt/V
    pairs (i != j) are drawn uniformly; N_sel is rounded stochastically
    (floor(N_sel + R)), which is unbiased and needs no per-cell remainder,
    so a restart needs only the random state. A pair is accepted with
    probability sigma_ij g_ij/(sigma g)_max, where (sigma g)_max uses
    sigma_max = pi d_max^2 and the bound g_max = min(2 max|U - Umean|,
    |range of U|) of the cell at the start of the step, so the acceptance
    probability is at most one; if a collision during the step produces a
    pair above it, the majorant is raised (Bird's practice) and the event
    is counted (nOverflow in collisions.dat). The collision rate per
    particle is (N - 1) w sigma <g>/V, the same as modifiedNanbu's Eq. 2
    (and n sigma <g> on average for Poisson-distributed cell counts).

    The scheme has no P_i <= 1 limit (a parcel may collide several times
    per step); max N*P_ij is still reported. It assumes equal nParticle in
    a cell (momentum is conserved per collision only then).

SourceFiles
    NoTimeCounter.C

\*---------------------------------------------------------------------------*/

#ifndef NoTimeCounter_H
#define NoTimeCounter_H

#include "DSMCCollision.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class NoTimeCounter Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class NoTimeCounter
:
    public DSMCCollision<CloudType>
{
public:

    typedef typename DSMCCollision<CloudType>::parcelType parcelType;
    typedef typename DSMCCollision<CloudType>::sphere sphere;
    typedef typename DSMCCollision<CloudType>::stepStats stepStats;


protected:

    // Protected Member Functions

        //- The spread of the velocities of a cell's parcels about their
        //  mean, cMax = max |U_i - Umean| and sumC = sum |U_i - Umean|:
        //  2 cMax bounds |U_i - U_j| where it is tighter than the range
        //  of the tracking pass's majorants (fewer rejected selections)
        static void velocitySpread
        (
            const UList<parcelType*>& parcels,
            scalar& cMax,
            scalar& sumC
        );

        //- Collide the parcels of one cell
        virtual void collideCell
        (
            const UList<parcelType*>& parcels,
            const label celli,
            const scalar V,
            const scalar dt,
            stepStats& stats
        );

        //- Both partners change per collision
        virtual scalar eventsPerCollision() const
        {
            return 2;
        }


public:

    //- Runtime type information
    TypeName("noTimeCounter");


    // Constructors

        //- Construct from dictionary
        NoTimeCounter(const dictionary& dict, CloudType& owner);

        //- Construct copy
        NoTimeCounter(const NoTimeCounter<CloudType>& cm);

        //- Construct and return a clone
        virtual autoPtr<StochasticCollisionModel<CloudType>> clone() const
        {
            return autoPtr<StochasticCollisionModel<CloudType>>
            (
                new NoTimeCounter<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~NoTimeCounter() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "NoTimeCounter.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
