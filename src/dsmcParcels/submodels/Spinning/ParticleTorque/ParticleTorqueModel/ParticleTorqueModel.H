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
    Foam::ParticleTorqueModel

Description
    Run-time selectable fluid torque on a spinning parcel: advances the
    angular velocity over a step.  Selected by the keyword `torqueModel` in
    the cloud's subModels; `none` costs nothing per parcel.

SourceFiles
    ParticleTorqueModel.C
    ParticleTorqueModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef ParticleTorqueModel_H
#define ParticleTorqueModel_H

#include "IOdictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "CloudSubModelBase.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class ParticleTorqueModel Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class ParticleTorqueModel
:
    public CloudSubModelBase<CloudType>
{
public:

    typedef typename CloudType::parcelType parcelType;

    //- Runtime type information
    TypeName("torqueModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        ParticleTorqueModel,
        dictionary,
        (
            const dictionary& dict,
            CloudType& owner
        ),
        (dict, owner)
    );


    // Constructors

        //- Construct null from owner
        ParticleTorqueModel(CloudType& owner);

        //- Construct from components
        ParticleTorqueModel
        (
            const dictionary& dict,
            CloudType& owner,
            const word& type
        );

        //- Construct copy
        ParticleTorqueModel(const ParticleTorqueModel<CloudType>& tm);

        //- Construct and return a clone
        virtual autoPtr<ParticleTorqueModel<CloudType>> clone() const = 0;


    //- Destructor
    virtual ~ParticleTorqueModel() = default;


    //- Selector
    static autoPtr<ParticleTorqueModel<CloudType>> New
    (
        const dictionary& dict,
        CloudType& owner
    );


    // Member Functions

        //- Cache (store=true) or release (false) the gas fields it needs
        virtual void cacheFields(const bool store)
        {}

        //- Angular velocity at the end of a step of length dt that started
        //  with omega0, in the gas state held by td
        virtual vector omegaNew
        (
            const parcelType& p,
            const typename parcelType::trackingData& td,
            const scalar dt,
            const vector& omega0
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define makeParticleTorqueModel(CloudType)                                     \
                                                                               \
    typedef Foam::CloudType::spinningCloudType spinningCloudType;              \
    defineNamedTemplateTypeNameAndDebug                                        \
    (                                                                          \
        Foam::ParticleTorqueModel<spinningCloudType>,                          \
        0                                                                      \
    );                                                                         \
    namespace Foam                                                             \
    {                                                                          \
        defineTemplateRunTimeSelectionTable                                    \
        (                                                                      \
            ParticleTorqueModel<spinningCloudType>,                            \
            dictionary                                                         \
        );                                                                     \
    }


#define makeParticleTorqueModelType(SS, CloudType)                             \
                                                                               \
    typedef Foam::CloudType::spinningCloudType spinningCloudType;              \
    defineNamedTemplateTypeNameAndDebug(Foam::SS<spinningCloudType>, 0);       \
                                                                               \
    Foam::ParticleTorqueModel<spinningCloudType>::                             \
        adddictionaryConstructorToTable<Foam::SS<spinningCloudType>>           \
            add##SS##CloudType##spinningCloudType##ConstructorToTable_;


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ParticleTorqueModel.C"
#endif

#endif

// ************************************************************************* //
