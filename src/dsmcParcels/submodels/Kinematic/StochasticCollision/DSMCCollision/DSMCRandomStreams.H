/*---------------------------------------------------------------------------*\
  dsmcParcelFoam: gas-solid flows with particle clusters (OpenFOAM v1912)
-------------------------------------------------------------------------------
License
    Copyright (C) 2026 the dsmcParcelFoam developers.

    This file is part of dsmcParcelFoam.  dsmcParcelFoam is free software:
    you can redistribute it and/or modify it under the terms of the GNU
    General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.
    It is distributed WITHOUT ANY WARRANTY; see the GNU General Public
    License in the LICENSE file.
-------------------------------------------------------------------------------
Class
    Foam::DSMCRandomStreams

Description
    The DSMC collision models' random streams, one per processor
    (DSMCRandom), and their persistence: the states of all processors are
    stored in the model's properties (the cloud's output properties,
    <time>/uniform/lagrangian/<cloud>/<cloud>OutputProperties, entries
    collisionModel/<model>/rngStates and seed; the dictionary is global,
    read on the master) and read back on a restart with the same seed and
    number of processors, so that the restart continues the same
    sequences.  Otherwise new streams are drawn from (seed, processor
    number, time index at the start), so that a start from a later time
    does not replay the sequence of time 0.

SourceFiles
    DSMCRandomStreams.C

\*---------------------------------------------------------------------------*/

#ifndef DSMCRandomStreams_H
#define DSMCRandomStreams_H

#include "DSMCRandom.H"
#include "subModelBase.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class DSMCRandomStreams Declaration
\*---------------------------------------------------------------------------*/

class DSMCRandomStreams
{
    // Private Data

        //- Random seed
        label seed_;

        //- This processor's stream
        DSMCRandom rnd_;


public:

    // Constructors

        //- This processor's stream of the seed, from time index 0
        explicit DSMCRandomStreams(const label seed);


    // Member Functions

        //- The seed
        label seed() const
        {
            return seed_;
        }

        //- This processor's stream
        DSMCRandom& rnd()
        {
            return rnd_;
        }

        //- Continue the sequences stored in the model's properties, or
        //  start new ones from timeIndex; says which in the log
        void restore(const subModelBase& model, const label timeIndex);

        //- Store the states of all processors in the model's properties
        //  (written with the cloud at a write time)
        void store(subModelBase& model) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
