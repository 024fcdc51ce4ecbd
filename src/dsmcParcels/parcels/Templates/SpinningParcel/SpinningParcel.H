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
    Foam::SpinningParcel

Description
    Kinematic parcel with an angular velocity, moving in 3D inside a flow of
    reduced dimension (Tanaka et al., Sec. 2.1.1).

    - The velocity keeps all three components on a 2D (one cell thick,
      empty-patched) mesh, like a molecule of a 2D DSMC gas: the component
      normal to the flow plane decays only by the fluid forces and is
      changed by collisions, while the position is tracked in the plane.
      KinematicParcel::calcVelocity zeroes that component; this parcel
      does not.
    - The spin omega [rad/s] relaxes under the cloud's torque model (Eq. 8)
      and is changed by collisions (Eq. 10).

SourceFiles
    SpinningParcelI.H
    SpinningParcel.C
    SpinningParcelIO.C

\*---------------------------------------------------------------------------*/

#ifndef SpinningParcel_H
#define SpinningParcel_H

#include "particle.H"
#include "gasCellValues.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class ParcelType>
class SpinningParcel;

template<class ParcelType>
Ostream& operator<<(Ostream&, const SpinningParcel<ParcelType>&);

/*---------------------------------------------------------------------------*\
                       Class SpinningParcel Declaration
\*---------------------------------------------------------------------------*/

template<class ParcelType>
class SpinningParcel
:
    public ParcelType
{
public:

    //- Size in bytes of the fields
    static const std::size_t sizeofFields;

    //- Use base constant properties and tracking data
    typedef typename ParcelType::constantProperties constantProperties;
    typedef typename ParcelType::trackingData trackingData;


protected:

    // Protected data

        //- Angular velocity [rad/s]
        vector omega_;


    // Protected Member Functions

        //- As meshTools::constrainDirection(mesh, dirs, d), inline: zero
        //  the components of the directions that are not solved (-1)
        static inline void constrainToSolved
        (
            const Vector<label>& dirs,
            vector& d
        );

        //- Velocity after the fluid forces of one step (Eq. 3-7), with the
        //  out-of-plane component kept; the momentum given to the gas is
        //  constrained to the flow plane
        template<class TrackCloudType>
        vector calcVelocity
        (
            TrackCloudType& cloud,
            trackingData& td,
            const scalar dt,
            const scalar Re,
            const scalar mu,
            const scalar mass,
            vector& dUTrans,
            scalar& Spu
        ) const;


public:

    // Static data members

        //- Runtime type information
        TypeName("SpinningParcel");

        //- String representation of properties
        AddToPropertyList
        (
            ParcelType,
            " (omegax omegay omegaz)"
        );


    // Constructors

        //- Construct from mesh, coordinates and topology
        inline SpinningParcel
        (
            const polyMesh& mesh,
            const barycentric& coordinates,
            const label celli,
            const label tetFacei,
            const label tetPti
        );

        //- Construct from a position and a cell, searching for the rest of
        //  the topology
        inline SpinningParcel
        (
            const polyMesh& mesh,
            const vector& position,
            const label celli
        );

        //- Construct from Istream
        SpinningParcel
        (
            const polyMesh& mesh,
            Istream& is,
            bool readFields = true,
            bool newFormat = true
        );

        //- Construct as a copy
        SpinningParcel(const SpinningParcel& p);

        //- Construct as a copy
        SpinningParcel(const SpinningParcel& p, const polyMesh& mesh);

        //- Construct and return a (basic particle) clone
        virtual autoPtr<particle> clone() const
        {
            return autoPtr<particle>(new SpinningParcel(*this));
        }

        //- Construct and return a (basic particle) clone
        virtual autoPtr<particle> clone(const polyMesh& mesh) const
        {
            return autoPtr<particle>(new SpinningParcel(*this, mesh));
        }

        //- Factory class to read-construct particles for parallel transfer
        class iNew
        {
            const polyMesh& mesh_;

        public:

            iNew(const polyMesh& mesh)
            :
                mesh_(mesh)
            {}

            autoPtr<SpinningParcel<ParcelType>> operator()(Istream& is) const
            {
                return autoPtr<SpinningParcel<ParcelType>>
                (
                    new SpinningParcel<ParcelType>(mesh_, is, true)
                );
            }
        };


    // Member Functions

        // Access

            //- Angular velocity [rad/s]
            inline const vector& omega() const;

            //- Angular velocity [rad/s]
            inline vector& omega();

            //- Moment of inertia of a solid sphere, m d^2/10 [kg m^2]
            inline scalar momentOfInertia() const;


        // Tracking

            //- KinematicParcel::setCellValues, with the gas cell values
            //  read directly where the cloud interpolates them by cell
            template<class TrackCloudType>
            inline void setCellValues
            (
                TrackCloudType& cloud,
                trackingData& td
            );

            //- Move the parcel; the displacement is tracked in the flow plane
            template<class TrackCloudType>
            bool move
            (
                TrackCloudType& cloud,
                trackingData& td,
                const scalar trackTime
            );

            //- Update velocity, spin and the coupling sources over dt
            template<class TrackCloudType>
            void calc
            (
                TrackCloudType& cloud,
                trackingData& td,
                const scalar dt
            );

            //- Transform the physical properties (rotational periodicity):
            //  the spin turns with the velocity.  A translation changes
            //  nothing of the spin: the base class's overload serves.
            using ParcelType::transformProperties;
            virtual void transformProperties(const tensor& T);


        // I-O

            //- Read
            template<class CloudType>
            static void readFields(CloudType& c);

            //- Write
            //- Write the parcel fields (KinematicParcel's and omega), one
            //  field in memory at a time
            template<class CloudType>
            static void writeFields(const CloudType& c);

            //- Write one per-parcel field, get(p) its value for parcel p
            template<class CloudType, class Type, class Get>
            static void writeField
            (
                const CloudType& c,
                const word& fieldName,
                const Get& get
            );

            //- Write individual parcel properties to stream
            void writeProperties
            (
                Ostream& os,
                const wordRes& filters,
                const word& delim,
                const bool namesOnly
            ) const;

            //- Read particle fields as objects from the obr registry
            template<class CloudType>
            static void readObjects(CloudType& c, const objectRegistry& obr);

            //- Write particle fields as objects into the obr registry
            template<class CloudType>
            static void writeObjects(const CloudType& c, objectRegistry& obr);


    // Ostream Operator

        friend Ostream& operator<< <ParcelType>
        (
            Ostream&,
            const SpinningParcel<ParcelType>&
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "SpinningParcelI.H"

#ifdef NoRepository
    #include "SpinningParcel.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
