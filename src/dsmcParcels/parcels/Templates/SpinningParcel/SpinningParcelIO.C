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
\*---------------------------------------------------------------------------*/

#include "SpinningParcel.H"
#include "IOstreams.H"
#include "IOField.H"
#include "KinematicParcel.H"
#include <type_traits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

template<class ParcelType>
Foam::string Foam::SpinningParcel<ParcelType>::propertyList_ =
    Foam::SpinningParcel<ParcelType>::propertyList();

template<class ParcelType>
const std::size_t Foam::SpinningParcel<ParcelType>::sizeofFields
(
    sizeof(vector)
);


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class ParcelType>
Foam::SpinningParcel<ParcelType>::SpinningParcel
(
    const polyMesh& mesh,
    Istream& is,
    bool readFields,
    bool newFormat
)
:
    ParcelType(mesh, is, readFields, newFormat),
    omega_(Zero)
{
    if (readFields)
    {
        if (is.format() == IOstream::ASCII)
        {
            is >> omega_;
        }
        else if (!is.checkLabelSize<>() || !is.checkScalarSize<>())
        {
            is.beginRawRead();
            readRawScalar(is, omega_.data(), vector::nComponents);
            is.endRawRead();
        }
        else
        {
            is.read(reinterpret_cast<char*>(&omega_), sizeofFields);
        }
    }

    is.check(FUNCTION_NAME);
}


template<class ParcelType>
template<class CloudType>
void Foam::SpinningParcel<ParcelType>::readFields(CloudType& c)
{
    const bool valid = c.size();

    ParcelType::readFields(c);

    // A cloud started from positions alone (or from a KinematicParcel
    // cloud) has no spin yet: it starts at rest.
    IOobject io(c.fieldIOobject("omega", IOobject::READ_IF_PRESENT));
    const bool haveOmega = io.typeHeaderOk<IOField<vector>>(true);
    IOField<vector> omega(io, valid && haveOmega);

    if (haveOmega)
    {
        c.checkFieldIOobject(c, omega);
    }

    label i = 0;
    for (SpinningParcel<ParcelType>& p : c)
    {
        p.omega_ = haveOmega ? omega[i] : Zero;
        ++i;
    }
}


template<class ParcelType>
template<class CloudType, class Type, class Get>
void Foam::SpinningParcel<ParcelType>::writeField
(
    const CloudType& c,
    const word& fieldName,
    const Get& get
)
{
    IOField<Type> field(c.fieldIOobject(fieldName, IOobject::NO_READ), c.size());

    label i = 0;
    for (const SpinningParcel<ParcelType>& p : c)
    {
        field[i++] = get(p);
    }

    field.write(c.size() != 0);
}


template<class ParcelType>
template<class CloudType>
void Foam::SpinningParcel<ParcelType>::writeFields(const CloudType& c)
{
    // The files of KinematicParcel::writeFields, written one field at a
    // time: KinematicParcel holds all ten fields of the cloud in memory at
    // once (65 MB for 640,000 parcels), which set the run's peak memory
    static_assert
    (
        std::is_same<ParcelType, KinematicParcel<particle>>::value,
        "SpinningParcel::writeFields writes the fields of"
        " KinematicParcel<particle>"
    );
    typedef SpinningParcel<ParcelType> P;

    particle::writeFields(c);

    writeField<CloudType, label>(c, "active", [](const P& p) { return label(p.active()); });
    writeField<CloudType, label>(c, "typeId", [](const P& p) { return p.typeId(); });
    writeField<CloudType, scalar>(c, "nParticle", [](const P& p) { return p.nParticle(); });
    writeField<CloudType, scalar>(c, "d", [](const P& p) { return p.d(); });
    writeField<CloudType, scalar>(c, "dTarget", [](const P& p) { return p.dTarget(); });
    writeField<CloudType, vector>(c, "U", [](const P& p) { return p.U(); });
    writeField<CloudType, scalar>(c, "rho", [](const P& p) { return p.rho(); });
    writeField<CloudType, scalar>(c, "age", [](const P& p) { return p.age(); });
    writeField<CloudType, scalar>(c, "tTurb", [](const P& p) { return p.tTurb(); });
    writeField<CloudType, vector>(c, "UTurb", [](const P& p) { return p.UTurb(); });

    writeField<CloudType, vector>(c, "omega", [](const P& p) { return p.omega(); });
}


template<class ParcelType>
void Foam::SpinningParcel<ParcelType>::writeProperties
(
    Ostream& os,
    const wordRes& filters,
    const word& delim,
    const bool namesOnly
) const
{
    ParcelType::writeProperties(os, filters, delim, namesOnly);

    #undef  writeProp
    #define writeProp(Name, Value)                                            \
        ParcelType::writeProperty(os, Name, Value, namesOnly, delim, filters)

    writeProp("omega", omega_);

    #undef writeProp
}


template<class ParcelType>
template<class CloudType>
void Foam::SpinningParcel<ParcelType>::readObjects
(
    CloudType& c,
    const objectRegistry& obr
)
{
    ParcelType::readObjects(c, obr);

    if (!c.size()) return;

    const auto& omega = cloud::lookupIOField<vector>("omega", obr);

    label i = 0;
    for (SpinningParcel<ParcelType>& p : c)
    {
        p.omega_ = omega[i];
        ++i;
    }
}


template<class ParcelType>
template<class CloudType>
void Foam::SpinningParcel<ParcelType>::writeObjects
(
    const CloudType& c,
    objectRegistry& obr
)
{
    ParcelType::writeObjects(c, obr);

    const label np = c.size();

    auto& omega = cloud::createIOField<vector>("omega", np, obr);

    label i = 0;
    for (const SpinningParcel<ParcelType>& p : c)
    {
        omega[i] = p.omega();
        ++i;
    }
}


// * * * * * * * * * * * * * * * IOstream Operators  * * * * * * * * * * * * //

template<class ParcelType>
Foam::Ostream& Foam::operator<<
(
    Ostream& os,
    const SpinningParcel<ParcelType>& p
)
{
    if (os.format() == IOstream::ASCII)
    {
        os  << static_cast<const ParcelType&>(p)
            << token::SPACE << p.omega_;
    }
    else
    {
        os  << static_cast<const ParcelType&>(p);
        os.write
        (
            reinterpret_cast<const char*>(&p.omega_),
            SpinningParcel<ParcelType>::sizeofFields
        );
    }

    os.check(FUNCTION_NAME);
    return os;
}


// ************************************************************************* //
