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
    Foam::ParcelForceList

Description
    The cloud's particle forces as the parcels call them: the interface of
    ParticleForceList (calcCoupled, calcNonCoupled, massEff).  Every force
    of this library (libraryParticleForces.H) is called directly, by its
    class name, instead of through ParticleForceList's virtual calls.

    Why: ParticleForceList::calcCoupled, calcNonCoupled and massEff each
    loop over all forces with a virtual call per force, and each call
    returns its (Su, Sp) pair through memory, where its reload stalls.  A
    direct call is inlined and its pair stays in registers.  A force is
    called only for the sums it contributes to (its class overrides
    calcCoupled, calcNonCoupled or massAdd; the base class's adds an exact
    zero), in the list's order; adding an exact zero to a sum that starts
    at +0 leaves it unchanged, so the sums are ParticleForceList's to the
    last bit (tests/test_performance_paths.py holds them to it).  A sum's
    loop holds code only for the forces that contribute to it, so that a
    sum none of the selected forces contributes to (massEff's, for those
    of Tanaka et al.) costs nothing but its test.

    ParticleForceList's calls are taken instead on the cloud's general
    paths, or where a selected force is not one of the library's (one of
    OpenFOAM's, or one of a library loaded at run time): reason() says
    why, for the cloud's log.

    Valid while the list's calcCoupled/calcNonCoupled flags are on, as they
    are for KinematicCloud-derived clouds that do not switch them (MPPIC and
    spray clouds do; the spinning cloud does not).

\*---------------------------------------------------------------------------*/

#ifndef ParcelForceList_H
#define ParcelForceList_H

#include "ParticleForceList.H"
#include "libraryParticleForces.H"
#include <type_traits>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class ParcelForceList Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class ParcelForceList
{
    // Private types

        typedef typename CloudType::parcelType parcelType;
        typedef typename parcelType::trackingData trackingData;
        typedef ParticleForce<CloudType> forceType;

        //- The library's forces, one kind each
        enum class kind : unsigned char
        {
            #define libraryForceKind(Force, CloudType) Force,
            forAllLibraryParticleForces(libraryForceKind, CloudType)
            #undef libraryForceKind
        };

        //- A force of the list and its kind
        struct entry
        {
            kind k;
            const forceType* force;
        };

        //- The class of a force declares its own member: &Force::member
        //  is then not &ParticleForce::member (of another type)
        template<class ForceMember, class BaseMember>
        static constexpr bool declares()
        {
            return !std::is_same<ForceMember, BaseMember>::value;
        }

        //- Force declares calcCoupled (coupled) or calcNonCoupled
        template<bool coupled, class Force>
        static constexpr bool contributes()
        {
            return
                coupled
              ? declares
                <
                    decltype(&Force::calcCoupled),
                    decltype(&forceType::calcCoupled)
                >()
              : declares
                <
                    decltype(&Force::calcNonCoupled),
                    decltype(&forceType::calcNonCoupled)
                >();
        }

        //- Force declares massAdd
        template<class Force>
        static constexpr bool addsMass()
        {
            return
                declares
                <
                    decltype(&Force::massAdd),
                    decltype(&forceType::massAdd)
                >();
        }

        //- Add calcCoupled (coupled) or calcNonCoupled of force f, called
        //  directly by its class
        template<bool coupled, class Force>
        static inline void add
        (
            forceSuSp& value, const forceType& f, const parcelType& p,
            const trackingData& td, const scalar dt, const scalar mass,
            const scalar Re, const scalar muc, std::true_type
        )
        {
            const Force& force = static_cast<const Force&>(f);
            value +=
                coupled
              ? force.Force::calcCoupled(p, td, dt, mass, Re, muc)
              : force.Force::calcNonCoupled(p, td, dt, mass, Re, muc);
        }

        //- A force that does not declare the sum's member is not in its
        //  list: no code for it in the sum's loop
        template<bool coupled, class Force>
        static inline void add
        (
            forceSuSp&, const forceType&, const parcelType&,
            const trackingData&, const scalar, const scalar, const scalar,
            const scalar, std::false_type
        )
        {}

        //- Add massAdd of force f, called directly by its class
        template<class Force>
        static inline void addMass
        (
            scalar& massEff, const forceType& f, const parcelType& p,
            const trackingData& td, const scalar mass, std::true_type
        )
        {
            massEff += static_cast<const Force&>(f).Force::massAdd(p, td, mass);
        }

        //- A force that does not declare massAdd adds no mass
        template<class Force>
        static inline void addMass
        (
            scalar&, const forceType&, const parcelType&, const trackingData&,
            const scalar, std::false_type
        )
        {}


    // Private data

        //- The cloud's force list
        const ParticleForceList<CloudType>& forces_;

        //- Why ParticleForceList's calls are taken (empty: they are not)
        string reason_;

        //- The forces that contribute to each sum, in the list's order
        std::vector<entry> coupled_;
        std::vector<entry> nonCoupled_;
        std::vector<entry> massAdd_;


    // Private Member Functions

        //- Enter force f of class Force in the sums it contributes to
        template<class Force>
        void enter(const kind k, const forceType& f)
        {
            if (contributes<true, Force>())
            {
                coupled_.push_back({k, &f});
            }
            if (contributes<false, Force>())
            {
                nonCoupled_.push_back({k, &f});
            }
            if (addsMass<Force>())
            {
                massAdd_.push_back({k, &f});
            }
        }

        //- Enter force f if it is one of the library's; false if not
        bool enter(const forceType& f)
        {
            #define enterForce(Force, CloudType)                              \
                if (isType<Force<CloudType>>(f))                              \
                {                                                             \
                    enter<Force<CloudType>>(kind::Force, f);                  \
                    return true;                                              \
                }
            forAllLibraryParticleForces(enterForce, CloudType)
            #undef enterForce
            return false;
        }

        //- ParticleForceList::calcCoupled (coupled) or calcNonCoupled
        template<bool coupled>
        inline forceSuSp sum
        (
            const parcelType& p,
            const trackingData& td,
            const scalar dt,
            const scalar mass,
            const scalar Re,
            const scalar muc
        ) const
        {
            if (!direct())
            {
                return
                    coupled
                  ? forces_.calcCoupled(p, td, dt, mass, Re, muc)
                  : forces_.calcNonCoupled(p, td, dt, mass, Re, muc);
            }

            forceSuSp value(Zero);
            for (const entry& e : coupled ? coupled_ : nonCoupled_)
            {
                switch (e.k)
                {
                    #define addForce(Force, CloudType)                        \
                        case kind::Force:                                     \
                            add<coupled, Force<CloudType>>                    \
                            (                                                 \
                                value, *e.force, p, td, dt, mass, Re, muc,    \
                                std::integral_constant                        \
                                <                                             \
                                    bool,                                     \
                                    contributes<coupled, Force<CloudType>>()  \
                                >()                                           \
                            );                                                \
                            break;
                    forAllLibraryParticleForces(addForce, CloudType)
                    #undef addForce
                }
            }
            return value;
        }


public:

    // Constructors

        //- The cloud's forces, called directly unless general (the cloud's
        //  general paths) or a force is not one of the library's
        ParcelForceList
        (
            const ParticleForceList<CloudType>& forces,
            const bool general
        )
        :
            forces_(forces)
        {
            if (general)
            {
                reason_ = "the cloud's general paths (generalPaths true)";
                return;
            }
            forAll(forces_, i)
            {
                if (!enter(forces_[i]))
                {
                    reason_ =
                        string(forces_[i].type())
                      + " is not one of this library's forces, which alone"
                        " are called directly";
                    coupled_.clear();
                    nonCoupled_.clear();
                    massAdd_.clear();
                    return;
                }
            }
        }


    // Member Functions

        //- The forces are called directly
        bool direct() const
        {
            return reason_.empty();
        }

        //- Why they are not (empty where they are)
        const string& reason() const
        {
            return reason_;
        }

        //- ParticleForceList::calcCoupled
        inline forceSuSp calcCoupled
        (
            const parcelType& p, const trackingData& td, const scalar dt,
            const scalar mass, const scalar Re, const scalar muc
        ) const
        {
            return sum<true>(p, td, dt, mass, Re, muc);
        }

        //- ParticleForceList::calcNonCoupled
        inline forceSuSp calcNonCoupled
        (
            const parcelType& p, const trackingData& td, const scalar dt,
            const scalar mass, const scalar Re, const scalar muc
        ) const
        {
            return sum<false>(p, td, dt, mass, Re, muc);
        }

        //- ParticleForceList::massEff
        inline scalar massEff
        (
            const parcelType& p,
            const trackingData& td,
            const scalar mass
        ) const
        {
            if (!direct())
            {
                return forces_.massEff(p, td, mass);
            }

            scalar massEff = mass;
            for (const entry& e : massAdd_)
            {
                switch (e.k)
                {
                    #define addMass(Force, CloudType)                         \
                        case kind::Force:                                     \
                            addMass<Force<CloudType>>                         \
                            (                                                 \
                                massEff, *e.force, p, td, mass,               \
                                std::integral_constant                        \
                                <                                             \
                                    bool,                                     \
                                    addsMass<Force<CloudType>>()              \
                                >()                                           \
                            );                                                \
                            break;
                    forAllLibraryParticleForces(addMass, CloudType)
                    #undef addMass
                }
            }
            return massEff;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
