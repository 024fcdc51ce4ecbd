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
    Foam::ModifiedNanbu

Description
    Modified Nanbu DSMC collision scheme (Illner & Neunzert 1987; Babovsky
    1986), Tanaka et al. section 2.1.2.

    For each of the N parcels i in a cell of volume V, the probability that
    (a physical particle of) parcel i collides with one of parcel j within
    dt is
        P_ij = (w_j/V) sigma_ij g_ij dt,                             (Eq. 2)
    w_j = nParticle of j, sigma_ij = pi ((d_i + d_j)/2)^2, g_ij = |U_j - U_i|;
    for equal parcels w_j/V = n/N with n = sum_k w_k/V the physical number
    density, which is Eq. 2 as printed. P_i = sum_j P_ij (Eq. 1), P_ii = 0.

    One random number R in [0,1) both picks the partner and decides
    (Babovsky's form of the scheme): [0,1) is split into N slots of width
    1/N; the partner is j = floor(R N) and i collides with j if
        R N - j < N P_ij.
    Given j, R N - j is uniform in [0,1), so the probability of colliding
    with j is (1/N) min(1, N P_ij) = P_ij, and of colliding at all
    sum_j P_ij = P_i, exactly, provided N P_ij = n sigma g_ij dt <= 1 for
    every pair (which implies P_i <= 1). Only parcel i is changed
    (Eq. 9-10); every parcel collides at most once per step, and all
    partners are taken with their velocities at the start of the step
    (the scheme is the explicit Euler step of the Boltzmann collision
    term), so the result does not depend on the order of the parcels.

    Time step limit: where the cheap bound N w_max sigma_max g_max dt/V
    (g_max = |range of U|, w_max, the range and d_max the cell's majorants
    in the step's sums, taken in the tracking pass) exceeds 1, the exact
    largest N P_ij of the cell is computed (O(N^2)) and, if it exceeds 1,
    the collision stage of that cell is sub-cycled with
    nSub = ceil(max N P_ij) sub-steps of dt/nSub (each parcel then collides
    at most once per sub-step). No collision is lost; the sub-cycling is
    reported in the log and in collisions.dat (FatalError beyond
    maxSubCycles).

    A draw with R N - j at or above the cell's bound of N P_ij cannot
    collide: its partner is not read (most draws when P_i is small;
    keyword skipDrawsAboveBound, default true, false tests every draw with
    the same results).

    Momentum and energy are conserved only on average (one partner
    changes).

SourceFiles
    ModifiedNanbu.C

\*---------------------------------------------------------------------------*/

#ifndef ModifiedNanbu_H
#define ModifiedNanbu_H

#include "DSMCCollision.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class ModifiedNanbu Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class ModifiedNanbu
:
    public DSMCCollision<CloudType>
{
public:

    typedef typename DSMCCollision<CloudType>::parcelType parcelType;
    typedef typename DSMCCollision<CloudType>::sphere sphere;
    typedef typename DSMCCollision<CloudType>::stepStats stepStats;


protected:

    // Protected Data

        //- A draw R N - j at or above the cell's bound of N P_ij skips its
        //  partner (coeffs keyword skipDrawsAboveBound, default true;
        //  false computes N P_ij for every draw, as the scheme is written)
        const bool skipDrawsAboveBound_;

        //- Work array: the states at the start of the sub-step of the
        //  parcels of a cell that have collided in it
        DynamicList<sphere> before_;

        //- Work array: for each parcel of a cell, its entry in before_
        //  (-1: unchanged in the sub-step)
        labelList changedAt_;


    // Protected Member Functions

        //- Collide the parcels of one cell
        virtual void collideCell
        (
            const UList<parcelType*>& parcels,
            const label celli,
            const scalar V,
            const scalar dt,
            parcelSums& sums,
            stepStats& stats
        );

        //- Only particle i changes per collision
        virtual scalar eventsPerCollision() const
        {
            return 1;
        }


public:

    //- Runtime type information
    TypeName("modifiedNanbu");


    // Constructors

        //- Construct from dictionary
        ModifiedNanbu(const dictionary& dict, CloudType& owner);

        //- Construct copy
        ModifiedNanbu(const ModifiedNanbu<CloudType>& cm);

        //- Construct and return a clone
        virtual autoPtr<StochasticCollisionModel<CloudType>> clone() const
        {
            return autoPtr<StochasticCollisionModel<CloudType>>
            (
                new ModifiedNanbu<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~ModifiedNanbu() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ModifiedNanbu.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
