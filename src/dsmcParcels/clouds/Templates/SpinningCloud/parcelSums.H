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
    cell the volume and mass of the physical particles (the void fraction,
    Eq. 16, and the drag-momentum correction), and over the cloud its mass,
    momentum, kinetic and rotational energies (the cloud's log and the
    riser statistics).  Taken in whichever pass over the parcels comes last
    after their state is final for the step, so that no pass is spent on
    them alone.

\*---------------------------------------------------------------------------*/

#ifndef parcelSums_H
#define parcelSums_H

#include "scalarField.H"
#include "vector.H"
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

        //- Parcels summed on this processor (not reduced)
        label nParcels = 0;

        //- The cloud totals are global (reduce() called)
        bool reduced = false;


    // Member Functions

        //- Zero everything for a mesh of nCells cells
        void reset(const label nCells)
        {
            cellVolume.setSize(nCells);
            cellMass.setSize(nCells);
            cellVolume = Zero;
            cellMass = Zero;
            mass = 0;
            momentum = Zero;
            nParticle = 0;
            kineticEnergy = 0;
            rotationalEnergy = 0;
            nParcels = 0;
            reduced = false;
        }

        //- Add a parcel (nParticle physical particles); the sums of
        //  KinematicCloud::info in the same form
        template<class ParcelType>
        inline void add(const ParcelType& p)
        {
            const scalar np = p.nParticle();
            const scalar m = p.mass();
            const label celli = p.cell();

            cellVolume[celli] += np*p.volume();
            cellMass[celli] += np*m;

            mass += np*m;
            momentum += np*m*p.U();
            nParticle += np;
            kineticEnergy += np*0.5*m*(p.U() & p.U());
            rotationalEnergy += 0.5*np*p.momentOfInertia()*magSqr(p.omega());
            ++nParcels;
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
                reduced = true;
            }
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
