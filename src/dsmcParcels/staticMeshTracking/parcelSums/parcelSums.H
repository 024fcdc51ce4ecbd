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
    Foam::parcelSums

Description
    The sums over a cloud's parcels that each time step needs once: per
    cell the volume, mass, number and momentum of the physical particles
    (the void fraction, Eq. 16, the drag-momentum return, the particle
    velocity field), and over the cloud its mass, momentum, kinetic and
    rotational energies (the cloud's log and the riser statistics) and the
    smallest rho d^2 (the relaxation-time bound of the time step).  With a
    collision model (collisionMoments) also the moments the collision
    frequency and the collision diagnostics need: per cell the sums of
    n d^2 and n |U|^2, over the cloud the mass-weighted squared velocity
    components and speed; and per cell the majorants of the collision
    stage: the range of the velocities, the largest diameter and the
    largest nParticle.  Taken in the tracking pass, where each parcel is in
    cache after its move, so that no pass is spent on them alone.  A
    collision model that changes a parcel's velocity and spin after that
    corrects them (changeMotion); the majorants stay those of the parcels
    as the motion left them, which is what the collision stage needs.

\*---------------------------------------------------------------------------*/

#ifndef parcelSums_H
#define parcelSums_H

#include "scalarField.H"
#include "vectorField.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class parcelSums
{
public:

    // Public data

        //- Per cell: volume of the physical particles [m^3]
        scalarField cellVolume;

        //- Per cell: mass of the physical particles [kg]
        scalarField cellMass;

        //- Per cell: number of physical particles
        scalarField cellParticles;

        //- Per cell: sum of nParticle U [m/s]
        vectorField cellParticlesU;

        //- Per cell (collisionMoments): sum of nParticle d^2 [m^2]
        scalarField cellParticlesD2;

        //- Per cell (collisionMoments): sum of nParticle |U|^2 [m^2/s^2]
        scalarField cellParticlesU2;

        //- Per cell (collisionMoments): the smallest and the largest of
        //  each velocity component of the parcels as added [m/s]; not
        //  corrected by changeMotion
        vectorField cellUMin;
        vectorField cellUMax;

        //- Per cell (collisionMoments): the largest parcel diameter [m]
        scalarField cellDMax;

        //- Per cell (collisionMoments): the largest nParticle
        scalarField cellWMax;

        //- Mass of the physical particles [kg]
        scalar mass = 0;

        //- Their momentum [kg m/s]
        vector momentum = Zero;

        //- Number of physical particles
        scalar nParticle = 0;

        //- Translational kinetic energy [J]
        scalar kineticEnergy = 0;

        //- Rotational kinetic energy [J]
        scalar rotationalEnergy = 0;

        //- Smallest rho d^2 of a parcel [kg/m]
        scalar minRhoD2 = GREAT;

        //- (collisionMoments) Sum of the mass times each squared velocity
        //  component [kg m^2/s^2]
        vector massU2 = Zero;

        //- (collisionMoments) Sum of the mass times the speed [kg m/s]
        scalar massSpeed = 0;

        //- The collision moments are taken
        bool collisionMoments = false;

        //- Parcels summed on this processor (not reduced)
        label nParcels = 0;

        //- The cloud totals are global (reduce() called)
        bool reduced = false;


    // Member Functions

        //- Zero everything for a mesh of nCells cells, with or without the
        //  collision moments
        void reset(const label nCells, const bool withCollisionMoments)
        {
            collisionMoments = withCollisionMoments;
            const label nMoments = collisionMoments ? nCells : 0;

            cellVolume.setSize(nCells);
            cellMass.setSize(nCells);
            cellParticles.setSize(nCells);
            cellParticlesU.setSize(nCells);
            cellParticlesD2.setSize(nMoments);
            cellParticlesU2.setSize(nMoments);
            cellUMin.setSize(nMoments);
            cellUMax.setSize(nMoments);
            cellDMax.setSize(nMoments);
            cellWMax.setSize(nMoments);
            cellVolume = Zero;
            cellMass = Zero;
            cellParticles = Zero;
            cellParticlesU = Zero;
            cellParticlesD2 = Zero;
            cellParticlesU2 = Zero;
            cellUMin = vector::uniform(GREAT);
            cellUMax = vector::uniform(-GREAT);
            cellDMax = Zero;
            cellWMax = Zero;
            mass = 0;
            momentum = Zero;
            nParticle = 0;
            kineticEnergy = 0;
            rotationalEnergy = 0;
            minRhoD2 = GREAT;
            massU2 = Zero;
            massSpeed = 0;
            nParcels = 0;
            reduced = false;
        }

        //- Add a parcel (nParticle physical particles); the sums of
        //  KinematicCloud::info in the same form
        template<class ParcelType>
        inline void add(const ParcelType& p)
        {
            const label celli = p.cell();
            running r(load(celli));
            r.add(p, collisionMoments);
            store(celli, r);
            ++nParcels;
        }

        //- Correct the sums for a change of parcel p's velocity and spin
        //  to U and omega: called before p is given them, before
        //  reduce().  The majorants are left as they are.
        template<class ParcelType>
        inline void changeMotion
        (
            const ParcelType& p,
            const vector& U,
            const vector& omega
        )
        {
            const label celli = p.cell();
            const scalar np = p.nParticle();
            const scalar m = p.mass();
            const vector& U0 = p.U();
            const vector dU(U - U0);

            cellParticlesU[celli] += np*dU;
            momentum += np*m*dU;
            kineticEnergy += np*0.5*m*((U & U) - (U0 & U0));
            rotationalEnergy +=
                0.5*np*p.momentOfInertia()
               *(magSqr(omega) - magSqr(p.omega()));

            if (collisionMoments)
            {
                const scalar wm = np*m;
                cellParticlesU2[celli] += np*(magSqr(U) - magSqr(U0));
                massU2 += wm*(cmptMultiply(U, U) - cmptMultiply(U0, U0));
                massSpeed += wm*(mag(U) - mag(U0));
            }
        }

        //- Sum the cloud totals over the processors (the cell sums stay
        //  local)
        void reduce()
        {
            if (!reduced)
            {
                Foam::reduce(mass, sumOp<scalar>());
                Foam::reduce(momentum, sumOp<vector>());
                Foam::reduce(nParticle, sumOp<scalar>());
                Foam::reduce(kineticEnergy, sumOp<scalar>());
                Foam::reduce(rotationalEnergy, sumOp<scalar>());
                Foam::reduce(minRhoD2, minOp<scalar>());
                if (collisionMoments)
                {
                    Foam::reduce(massU2, sumOp<vector>());
                    Foam::reduce(massSpeed, sumOp<scalar>());
                }
                reduced = true;
            }
        }

private:

    // Private types

        //- The sums one parcel adds to: its cell's and the cloud's
        struct running
        {
            scalar cellVolume, cellMass, cellParticles;
            vector cellParticlesU;
            scalar cellParticlesD2, cellParticlesU2;
            vector cellUMin, cellUMax;
            scalar cellDMax, cellWMax;
            scalar mass;
            vector momentum;
            scalar nParticle, kineticEnergy, rotationalEnergy, minRhoD2;
            vector massU2;
            scalar massSpeed;

            template<class ParcelType>
            inline void add(const ParcelType& p, const bool moments)
            {
                const scalar np = p.nParticle();
                const scalar m = p.mass();
                const vector& U = p.U();

                cellVolume += np*p.volume();
                cellMass += np*m;
                cellParticles += np;
                cellParticlesU += np*U;
                mass += np*m;
                momentum += np*m*U;
                nParticle += np;
                kineticEnergy += np*0.5*m*(U & U);
                rotationalEnergy +=
                    0.5*np*p.momentOfInertia()*magSqr(p.omega());
                minRhoD2 = min(minRhoD2, p.rho()*sqr(p.d()));

                if (moments)
                {
                    const scalar wm = np*m;
                    cellParticlesD2 += np*sqr(p.d());
                    cellParticlesU2 += np*magSqr(U);
                    massU2 += wm*cmptMultiply(U, U);
                    massSpeed += wm*mag(U);
                    cellUMin = min(cellUMin, U);
                    cellUMax = max(cellUMax, U);
                    cellDMax = max(cellDMax, p.d());
                    cellWMax = max(cellWMax, np);
                }
            }
        };


    // Private Member Functions

        //- The running sums of cell celli and the cloud
        running load(const label celli) const
        {
            return running
            {
                cellVolume[celli], cellMass[celli], cellParticles[celli],
                cellParticlesU[celli],
                collisionMoments ? cellParticlesD2[celli] : 0,
                collisionMoments ? cellParticlesU2[celli] : 0,
                collisionMoments ? cellUMin[celli] : Zero,
                collisionMoments ? cellUMax[celli] : Zero,
                collisionMoments ? cellDMax[celli] : 0,
                collisionMoments ? cellWMax[celli] : 0,
                mass, momentum, nParticle, kineticEnergy, rotationalEnergy,
                minRhoD2, massU2, massSpeed
            };
        }

        //- Store the running sums of cell celli and the cloud
        void store(const label celli, const running& r)
        {
            cellVolume[celli] = r.cellVolume;
            cellMass[celli] = r.cellMass;
            cellParticles[celli] = r.cellParticles;
            cellParticlesU[celli] = r.cellParticlesU;
            if (collisionMoments)
            {
                cellParticlesD2[celli] = r.cellParticlesD2;
                cellParticlesU2[celli] = r.cellParticlesU2;
                cellUMin[celli] = r.cellUMin;
                cellUMax[celli] = r.cellUMax;
                cellDMax[celli] = r.cellDMax;
                cellWMax[celli] = r.cellWMax;
            }
            mass = r.mass;
            momentum = r.momentum;
            nParticle = r.nParticle;
            kineticEnergy = r.kineticEnergy;
            rotationalEnergy = r.rotationalEnergy;
            minRhoD2 = r.minRhoD2;
            massU2 = r.massU2;
            massSpeed = r.massSpeed;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
