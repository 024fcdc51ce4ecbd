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
Function
    Foam::reorderParcelsByCell

Description
    Puts the parcels of a cloud in cell order, both in the cloud's list and
    in memory: the parcel objects stay where they were allocated and their
    contents are permuted among them (copy construction in place), then the
    list is relinked in address order.

    Why: a cloud is a linked list of separately allocated parcels.  Parcels
    read or created in random spatial order make every pass over the cloud
    (tracking, forces, void fraction, sources, collisions) jump between
    cells: each parcel step then waits for the tet geometry and the gas
    values of its cell to come from main memory.  In cell order the ~100
    parcels of a cell share them in cache and the parcels themselves are
    read in address order.  The physics does not depend on the order; only
    the summation order of the cell sums (sources, void fraction) changes,
    i.e. results change at round-off.  The order within a cell follows the
    list order (stable sort), so it does not depend on where the parcels
    happen to be in memory: a restart, which reads the parcels in list
    order, reorders them exactly as the continuous run.

    Memory while it runs: one pointer and one label per parcel (two more
    labels per parcel when the list is not in address order, e.g. after
    processor transfers); no second copy of the cloud (the contents move
    along the permutation's cycles with one temporary parcel).

    Valid for clouds of a single parcel type (Cloud<ParticleType> holds
    objects of exactly that type), which is what OpenFOAM's clouds are.

\*---------------------------------------------------------------------------*/

#ifndef reorderParcelsByCell_H
#define reorderParcelsByCell_H

#include "DLListBase.H"
#include <algorithm>
#include <functional>
#include <new>
#include <numeric>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Reorder the parcels of cloud (cell order in list and memory, stable in
//  list order).  Returns the number of parcels whose contents moved.
template<class CloudType>
label reorderParcelsByCell(CloudType& cloud, const label nCells)
{
    typedef typename CloudType::particleType parcelType;

    const label n = cloud.size();
    if (n < 2)
    {
        return 0;
    }

    // The parcels in list order
    std::vector<parcelType*> parcels;
    parcels.reserve(n);
    bool addressOrder = true;
    for (parcelType& p : cloud)
    {
        addressOrder = addressOrder && (parcels.empty() || parcels.back() < &p);
        parcels.push_back(&p);
    }

    // Target position of each parcel: counting sort by cell, stable in
    // list order
    std::vector<label> target(n);
    {
        std::vector<label> start(nCells + 1, 0);
        for (const parcelType* p : parcels)
        {
            ++start[p->cell() + 1];
        }
        for (label celli = 0; celli < nCells; ++celli)
        {
            start[celli + 1] += start[celli];
        }
        for (label i = 0; i < n; ++i)
        {
            target[i] = start[parcels[i]->cell()]++;
        }
    }

    // The slots (parcel objects in address order) and, for the parcel at
    // list position i, its slot
    if (!addressOrder)
    {
        std::vector<label> byAddress(n);
        std::iota(byAddress.begin(), byAddress.end(), 0);
        std::sort
        (
            byAddress.begin(),
            byAddress.end(),
            [&](const label a, const label b)
            {
                return std::less<parcelType*>()(parcels[a], parcels[b]);
            }
        );

        // Reindex target by slot and the parcels by address
        std::vector<label> slotTarget(n);
        std::vector<parcelType*> slots(n);
        for (label r = 0; r < n; ++r)
        {
            slotTarget[r] = target[byAddress[r]];
            slots[r] = parcels[byAddress[r]];
        }
        target.swap(slotTarget);
        parcels.swap(slots);
    }

    // Now parcels[r] is the r-th slot and target[r] where its contents go.
    // Follow the cycles of the permutation, carrying the contents in two
    // alternating temporaries; target[r] = -1 marks a slot done.
    alignas(parcelType) unsigned char buffer[2][sizeof(parcelType)];
    parcelType* temp[2] =
    {
        reinterpret_cast<parcelType*>(buffer[0]),
        reinterpret_cast<parcelType*>(buffer[1])
    };

    label nMoved = 0;
    for (label s = 0; s < n; ++s)
    {
        if (target[s] < 0 || target[s] == s)
        {
            continue;
        }

        label cur = 0;
        new (temp[cur]) parcelType(*parcels[s]);
        label k = target[s];
        target[s] = -1;

        while (true)
        {
            ++nMoved;
            parcelType& slot = *parcels[k];

            if (k != s)
            {
                // Keep what is displaced for its own target
                new (temp[1 - cur]) parcelType(slot);
            }

            slot.~parcelType();
            new (&slot) parcelType(*temp[cur]);
            temp[cur]->~parcelType();

            if (k == s)
            {
                break;
            }

            cur = 1 - cur;
            const label next = target[k];
            target[k] = -1;
            k = next;
        }
    }

    // Relink in slot order; the objects are not freed by this clear
    static_cast<DLListBase&>(cloud).clear();
    for (parcelType* p : parcels)
    {
        cloud.addParticle(p);
    }

    return nMoved;
}


} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
