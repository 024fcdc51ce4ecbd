/*---------------------------------------------------------------------------*\
  dsmcParcelFoam: gas-solid flows with particle clusters (OpenFOAM v1912)
-------------------------------------------------------------------------------
Function
    Foam::reorderParcelsByCell

Description
    Puts the parcels of a cloud in cell order, both in the cloud's list and
    in memory: the parcel objects stay where they were allocated and their
    contents are permuted among them (copy construction in place), then the
    list is relinked in memory order.

    Why: a cloud is a linked list of separately allocated parcels.  Parcels
    read or created in random spatial order make every pass over the cloud
    (tracking, forces, void fraction, sources, collisions) jump between
    cells: each parcel step then waits for the tet geometry and the gas
    values of its cell to come from main memory.  In cell order the ~100
    parcels of a cell share them in cache and the parcels themselves are
    read in address order.  The physics does not depend on the order; only
    the summation order of the cell sums (sources, void fraction) changes,
    i.e. results change at round-off.

    Memory: one pointer and two labels per parcel while it runs; no second
    copy of the cloud (the contents move along the permutation's cycles
    with one temporary parcel).

    Valid for clouds of a single parcel type (Cloud<ParticleType> holds
    objects of exactly that type), which is what OpenFOAM's clouds are.

\*---------------------------------------------------------------------------*/

#ifndef reorderParcelsByCell_H
#define reorderParcelsByCell_H

#include "DLListBase.H"
#include <algorithm>
#include <functional>
#include <new>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Reorder the parcels of cloud (cell order in list and memory).  Parcels
//  already in their cell's block keep their relative (memory) order.
//  Returns the number of parcels whose contents moved.
template<class CloudType>
label reorderParcelsByCell(CloudType& cloud, const label nCells)
{
    typedef typename CloudType::particleType parcelType;

    const std::size_t n = cloud.size();
    if (n < 2)
    {
        return 0;
    }

    // The parcel objects in address order: the slots
    std::vector<parcelType*> slots;
    slots.reserve(n);
    for (parcelType& p : cloud)
    {
        slots.push_back(&p);
    }
    std::sort(slots.begin(), slots.end(), std::less<parcelType*>());

    // Counting sort by cell (stable in address order): dest[r] = slot the
    // contents of slot r go to
    std::vector<label> start(nCells + 1, 0);
    for (const parcelType* p : slots)
    {
        ++start[p->cell() + 1];
    }
    for (label celli = 0; celli < nCells; ++celli)
    {
        start[celli + 1] += start[celli];
    }

    std::vector<label> src(n);
    label nMoved = 0;
    for (std::size_t r = 0; r < n; ++r)
    {
        const label k = start[slots[r]->cell()]++;
        src[k] = r;
        nMoved += (label(r) != k);
    }

    // Follow the cycles of the permutation: slot k receives the contents
    // of slot src[k]; src[k] = -1 marks a slot done
    for (std::size_t s = 0; s < n; ++s)
    {
        if (src[s] < 0 || std::size_t(src[s]) == s)
        {
            continue;
        }

        const parcelType held(*slots[s]);

        std::size_t k = s;
        while (true)
        {
            const std::size_t from = src[k];
            src[k] = -1;

            slots[k]->~parcelType();
            if (from == s)
            {
                new (slots[k]) parcelType(held);
                break;
            }
            new (slots[k]) parcelType(*slots[from]);
            k = from;
        }
    }

    // Relink in slot order; the objects are not freed by this clear
    static_cast<DLListBase&>(cloud).clear();
    for (parcelType* p : slots)
    {
        cloud.addParticle(p);
    }

    return nMoved;
}


} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
