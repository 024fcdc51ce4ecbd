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
\*---------------------------------------------------------------------------*/

#include "DSMCRandomStreams.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"
#include "stringList.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::DSMCRandomStreams::DSMCRandomStreams(const label seed)
:
    seed_(seed),
    rnd_(seed, Pstream::myProcNo(), 0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::DSMCRandomStreams::restore
(
    const subModelBase& model,
    const label timeIndex
)
{
    // The cloud's output properties are a global dictionary (the master's
    // copy is read and broadcast), so the states of all processors are in
    // one list, each processor taking its own
    List<string> states;
    label storedSeed = seed_ - 1;
    model.getModelProperty("rngStates", states);
    model.getModelProperty("seed", storedSeed);

    if
    (
        states.size() == Pstream::nProcs()
     && storedSeed == seed_
     && returnReduce(rnd_.setState(states[Pstream::myProcNo()]), andOp<bool>())
    )
    {
        Info<< "    " << model.modelType()
            << ": continuing the stored random sequence" << endl;
        return;
    }

    rnd_.reseed(seed_, Pstream::myProcNo(), timeIndex);
    Info<< "    " << model.modelType() << ": new random sequence, seed "
        << seed_;
    if (states.size() && states.size() != Pstream::nProcs())
    {
        Info<< " (states stored for " << states.size()
            << " processors, running on " << Pstream::nProcs() << ')';
    }
    Info<< endl;
}


void Foam::DSMCRandomStreams::store(subModelBase& model) const
{
    List<string> states(Pstream::nProcs());
    states[Pstream::myProcNo()] = rnd_.state();
    Pstream::gatherList(states);
    Pstream::scatterList(states);
    model.setModelProperty("seed", seed_);
    model.setModelProperty("rngStates", states);
}


// ************************************************************************* //
