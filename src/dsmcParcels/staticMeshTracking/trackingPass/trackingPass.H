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
    Foam::trackingPass

Description
    What a cloud's tracking pass does for the layers above it, parcel by
    parcel, while each parcel is in cache: the one pass over the parcels in
    a step, so that none is spent on a sum or a change alone.

      - An accumulator takes sums over the parcels: each parcel is added
        where it ends its step.  A model that changes parcels after the
        pass (a collision stage) announces each change (changing, then
        changed) and every accumulator corrects its sums for it.
      - A start-of-step change is given to each parcel just before its
        first move of the step.

    The layers register an accumulator or a change by constructing it with
    the pass and leave by destroying it.  The pass of a cloud is an object
    of the cloud's own registry, made by whoever asks for it first (New):
    a submodel, constructed inside the kinematic cloud before the tracking
    layer, reaches it the same way as the layers above.  The tracking layer
    (StaticMeshTrackingCloud) runs it: in its move loop, or, on its general
    path, in passes of their own before and after Cloud::move.

    It knows nothing of what is summed or changed.

SourceFiles
    trackingPass.H

\*---------------------------------------------------------------------------*/

#ifndef trackingPass_H
#define trackingPass_H

#include "regIOobject.H"
#include "objectRegistry.H"
#include "DynamicList.H"
#include "PtrList.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class trackingPass Declaration
\*---------------------------------------------------------------------------*/

template<class ParcelType>
class trackingPass
:
    public regIOobject
{
public:

    //- What registers with the pass, for as long as it lives: Kind is
    //  accumulator or startOfStep
    template<class Kind>
    class client
    {
        trackingPass& pass_;
        Kind* const self_;

    protected:

        //- Register self with pass
        client(trackingPass& pass, Kind* self)
        :
            pass_(pass),
            self_(self)
        {
            pass_.clients(self_).append(self_);
        }

        ~client()
        {
            leave(pass_.clients(self_), self_);
        }

    public:

        client(const client&) = delete;

        void operator=(const client&) = delete;

        //- The pass it is registered with
        trackingPass& pass() const
        {
            return pass_;
        }
    };


    //- Sums over the parcels, taken in the pass
    class accumulator
    :
        public client<accumulator>
    {
    public:

        //- Register with pass
        explicit accumulator(trackingPass& pass)
        :
            client<accumulator>(pass, this)
        {}

        //- A copy registers with the same pass
        accumulator(const accumulator& a)
        :
            client<accumulator>(a.pass(), this)
        {}

        virtual ~accumulator() = default;

        //- Zero the sums, for a mesh of nCells cells
        virtual void reset(const label nCells) = 0;

        //- Add the parcels of a batch, in order, each where it ended its
        //  step (parcelAccumulator: each by the accumulator's addParcel)
        virtual void add(const UList<const ParcelType*>& batch) = 0;

        //- Parcel p is about to be changed after the pass: keep what the
        //  sums hold of it ...
        virtual void changing(const ParcelType& p)
        {}

        //- ... and was changed: correct the sums for the change
        virtual void changed(const ParcelType& p)
        {}
    };


    //- An accumulator Acc that adds one parcel p by Acc::addParcel(p): the
    //  pass gives it the parcels a batch at a time, with one virtual call
    //  a batch, and the batch's loop calls addParcel directly
    template<class Acc>
    class parcelAccumulator
    :
        public accumulator
    {
    public:

        //- Register with pass
        explicit parcelAccumulator(trackingPass& pass)
        :
            accumulator(pass)
        {}

        virtual void add(const UList<const ParcelType*>& batch)
        {
            Acc& acc = static_cast<Acc&>(*this);
            for (const ParcelType* p : batch)
            {
                acc.Acc::addParcel(*p);
            }
        }
    };


    //- A change given to each parcel at the start of its step's move (one
    //  for each pass: it registers with one pass, and is not copied)
    class startOfStep
    :
        public client<startOfStep>
    {
    public:

        explicit startOfStep(trackingPass& pass)
        :
            client<startOfStep>(pass, this)
        {}

        startOfStep(const startOfStep&) = delete;

        virtual ~startOfStep() = default;

        //- A change is waiting for the next pass
        virtual bool pending() const = 0;

        //- Give it to parcel p (in its cell of the start of the step)
        virtual void apply(ParcelType& p) const = 0;

        //- Every parcel was given it
        virtual void given() = 0;
    };


private:

    // Private Data

        //- Registered accumulators
        DynamicList<accumulator*> accumulators_;

        //- Registered start-of-step changes
        DynamicList<startOfStep*> changes_;

        //- The changes pending when the current pass began
        DynamicList<startOfStep*> pending_;

        //- Parcels added since the accumulators were reset
        label nAdded_;

        //- The parcels that ended their step and are not yet added: a
        //  batch of the last ones moved, still in cache when it is added
        FixedList<const ParcelType*, 64> batch_;

        //- The batch's size
        label nBatch_;

        //- The shared accumulators, which the pass holds (after the lists
        //  above: they leave them when they are destroyed)
        PtrList<accumulator> shared_;


    // Private Member Functions

        //- The registered clients of a kind
        DynamicList<accumulator*>& clients(accumulator*)
        {
            return accumulators_;
        }

        DynamicList<startOfStep*>& clients(startOfStep*)
        {
            return changes_;
        }

        //- Take item out of list (it leaves the pass)
        template<class Type>
        static void leave(DynamicList<Type*>& list, Type* item)
        {
            label n = 0;
            forAll(list, i)
            {
                if (list[i] != item)
                {
                    list[n++] = list[i];
                }
            }
            list.resize(n);
        }

        //- Zero every accumulator's sums for a mesh of nCells cells
        void resetSums(const label nCells)
        {
            for (accumulator* a : accumulators_)
            {
                a->reset(nCells);
            }
            nAdded_ = 0;
            nBatch_ = 0;
        }

        //- Every accumulator adds the batch
        void addBatch()
        {
            if (!nBatch_)
            {
                return;
            }
            const UList<const ParcelType*> batch(batch_.begin(), nBatch_);
            for (accumulator* a : accumulators_)
            {
                a->add(batch);
            }
            nAdded_ += nBatch_;
            nBatch_ = 0;
        }

        //- The changes pending now are those of the pass
        void takeUpChanges()
        {
            pending_.clear();
            for (startOfStep* c : changes_)
            {
                if (c->pending())
                {
                    pending_.append(c);
                }
            }
        }


public:

    // Constructors

        //- Construct in the registry of a cloud
        explicit trackingPass(const objectRegistry& cloud)
        :
            regIOobject
            (
                IOobject
                (
                    "trackingPass",
                    cloud.time().timeName(),
                    cloud,
                    IOobject::NO_READ,
                    IOobject::NO_WRITE
                )
            ),
            nAdded_(0),
            nBatch_(0)
        {}

        //- The pass of a cloud (its registry), made at the first ask
        static trackingPass& New(const objectRegistry& cloud)
        {
            trackingPass* pass =
                cloud.getObjectPtr<trackingPass>("trackingPass");

            return pass ? *pass : regIOobject::store(new trackingPass(cloud));
        }


    // Member Functions

        // Running the pass (the tracking layer)

            //- Begin a pass: zero the sums and take up the pending changes
            void begin(const label nCells)
            {
                resetSums(nCells);
                takeUpChanges();
            }

            //- Parcel p starts its step's move: give it the pending changes
            inline void startStep(ParcelType& p) const
            {
                for (const startOfStep* c : pending_)
                {
                    c->apply(p);
                }
            }

            //- Parcel p ended its step: every accumulator adds it, with
            //  the batch it joins (by the end of the pass, the latest)
            inline void add(const ParcelType& p)
            {
                batch_[nBatch_++] = &p;
                if (nBatch_ == batch_.size())
                {
                    addBatch();
                }
            }

            //- End a pass: the parcels are added, the pending changes were
            //  given
            void end()
            {
                addBatch();
                for (startOfStep* c : pending_)
                {
                    c->given();
                }
                pending_.clear();
            }

            //- Parcels added since the sums were zeroed (by the end of the
            //  pass)
            label nAdded() const
            {
                return nAdded_;
            }

            //- The pass's one accumulator of type Acc, for every layer that
            //  asks: made (Acc(pass)) at the first ask, and held by the pass
            template<class Acc>
            Acc& shared()
            {
                forAll(shared_, i)
                {
                    Acc* acc = dynamic_cast<Acc*>(&shared_[i]);
                    if (acc)
                    {
                        return *acc;
                    }
                }
                Acc* acc = new Acc(*this);
                shared_.append(acc);
                return *acc;
            }

            //- The pending changes given now, in a pass of their own; false
            //  if none was pending
            template<class Parcels>
            bool giveChanges(Parcels& parcels)
            {
                takeUpChanges();
                const bool any = pending_.size();
                if (any)
                {
                    for (ParcelType& p : parcels)
                    {
                        startStep(p);
                    }
                }
                end();
                return any;
            }

            //- The accumulators take the parcels as they are, in a pass of
            //  their own (the pending changes stay pending)
            template<class Parcels>
            void sum(const Parcels& parcels, const label nCells)
            {
                resetSums(nCells);
                for (const ParcelType& p : parcels)
                {
                    add(p);
                }
                addBatch();
            }


        // Changes after the pass (a model that changes parcels)

            //- Parcel p is about to be changed
            inline void changing(const ParcelType& p)
            {
                for (accumulator* a : accumulators_)
                {
                    a->changing(p);
                }
            }

            //- Parcel p was changed
            inline void changed(const ParcelType& p)
            {
                for (accumulator* a : accumulators_)
                {
                    a->changed(p);
                }
            }


        // I-O

            //- Nothing to write: the pass holds no data of its own
            virtual bool writeData(Ostream&) const
            {
                return true;
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
