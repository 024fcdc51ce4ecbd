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

#include "CloudModelNames.H"
#include "volFields.H"
#include "interpolation.H"
#include "integrationScheme.H"
#include "FlatOutput.H"

#include "ParticleForce.H"
#include "CloudFunctionObject.H"
#include "InjectionModel.H"
#include "DispersionModel.H"
#include "PatchInteractionModel.H"
#include "StochasticCollisionModel.H"
#include "SurfaceFilmModel.H"
#include "ParticleTorqueModel.H"

// The forces and the torque model whose interpolated fields are checked
#include "PressureGradientForce.H"
#include "VirtualMassForce.H"
#include "SaffmanMeiLiftForce.H"
#include "TomiyamaLiftForce.H"
#include "ParamagneticForce.H"
#include "InterfaceForce.H"
#include "TotalPressureGradientForce.H"
#include "MagnusLiftForce.H"
#include "SaffmanLiftForce.H"
#include "ViscousTorque.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::string Foam::CloudModelNames<CloudType>::where
(
    const dictionary& dict,
    const word& keyword
) const
{
    // A sub-dictionary's name is the file's name followed by its scope
    // (/case/constant/cloudProperties.subModels.particleForces)
    const fileName& file = properties_.dictionary::name();
    const fileName& scoped = dict.name();

    string scope(keyword);
    if (scoped.size() > file.size() && scoped.starts_with(file))
    {
        scope = scoped.substr(file.size() + 1) + '.' + keyword;
    }

    return
        scope + " in "
      + fileName(properties_.instance()/properties_.IOobject::name());
}


template<class CloudType>
void Foam::CloudModelNames<CloudType>::unknown
(
    const dictionary& dict,
    const word& keyword,
    const word& name,
    const string& what,
    const wordList& valid,
    const string& detail
) const
{
    FatalIOError("CloudModelNames::check", __FILE__, __LINE__, dict)
        << "Unknown " << what.c_str() << ' ' << name
        << " (keyword " << where(dict, keyword).c_str() << ")"
        << detail.c_str() << nl << nl
        << "Valid " << what.c_str() << " names: " << flatOutput(valid) << nl
        << nl << "Checked before the cloud is built: nothing was written."
        << exit(FatalIOError);
}


template<class CloudType>
void Foam::CloudModelNames<CloudType>::missing
(
    const dictionary& dict,
    const word& keyword,
    const string& what,
    const wordList& valid,
    const string& detail
) const
{
    FatalIOError("CloudModelNames::check", __FILE__, __LINE__, dict)
        << "Missing keyword " << where(dict, keyword).c_str() << ": the "
        << what.c_str() << detail.c_str() << nl << nl
        << "Valid " << what.c_str() << " names: " << flatOutput(valid) << nl
        << nl << "Checked before the cloud is built: nothing was written."
        << exit(FatalIOError);
}


template<class CloudType>
template<class Table>
Foam::wordList Foam::CloudModelNames<CloudType>::names(const Table* table)
{
    return table ? table->sortedToc() : wordList();
}


template<class CloudType>
template<class Type>
Foam::wordList Foam::CloudModelNames<CloudType>::schemeNames()
{
    return names(interpolation<Type>::dictionaryConstructorTablePtr_);
}


template<class CloudType>
template<class Table>
void Foam::CloudModelNames<CloudType>::checkSelection
(
    const dictionary& dict,
    const word& keyword,
    const Table* table,
    const string& what
) const
{
    // The selectors read the name with get<word>, so a missing keyword
    // stops the cloud too: say so with the valid names
    if (!dict.found(keyword))
    {
        missing(dict, keyword, what, names(table), " the cloud selects");
    }

    const word name(dict.get<word>(keyword));

    if (!table || !table->found(name))
    {
        unknown(dict, keyword, name, what, names(table));
    }
}


template<class CloudType>
template<class Table>
void Foam::CloudModelNames<CloudType>::checkTypes
(
    const dictionary& dict,
    const Table* table,
    const string& what
) const
{
    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            // The lists take each entry as a dictionary (entry::dict),
            // which aborts on a plain entry
            FatalIOError("CloudModelNames::check", __FILE__, __LINE__, dict)
                << "Entry " << where(dict, e.keyword()).c_str()
                << " must be a dictionary with the " << what.c_str()
                << " as its type: " << e.keyword() << " { type <"
                << what.c_str() << ">; ... }" << nl << nl
                << "Valid " << what.c_str() << " names: "
                << flatOutput(names(table)) << exit(FatalIOError);
        }

        checkSelection(e.dict(), "type", table, what);
    }
}


template<class CloudType>
template<class Type>
void Foam::CloudModelNames<CloudType>::checkScheme
(
    const dictionary& dict,
    const word& keyword,
    const string& neededBy,
    const bool mandatory
) const
{
    const string what("interpolation scheme");
    const string detail
    (
        " for the " + word(pTraits<Type>::typeName) + " field " + neededBy
    );

    if (!dict.found(keyword))
    {
        if (mandatory)
        {
            missing(dict, keyword, what, schemeNames<Type>(), detail);
        }
        return;
    }

    // As interpolation<Type>::New reads it: the entry's first word
    const word scheme(dict.lookup(keyword));

    if (!schemeNames<Type>().found(scheme))
    {
        unknown(dict, keyword, scheme, what, schemeNames<Type>(), detail);
    }
}


template<class CloudType>
void Foam::CloudModelNames<CloudType>::checkSourceTerms
(
    const dictionary& solution
) const
{
    // cloudSolution reads the schemes of a coupled cloud only; an absent
    // coupled or sourceTerms is the cloud's own error
    if (!solution.found("coupled") || !solution.get<bool>("coupled"))
    {
        return;
    }
    const dictionary* sourceTermsPtr = solution.findDict("sourceTerms");
    const dictionary* schemesPtr =
        sourceTermsPtr ? sourceTermsPtr->findDict("schemes") : nullptr;
    if (!schemesPtr)
    {
        return;
    }
    const dictionary& schemes = *schemesPtr;

    // The two cloudSolution accepts; an other one it reports without the
    // file
    const wordList valid({"explicit", "semiImplicit"});

    for (const entry& e : schemes)
    {
        const word scheme(schemes.lookup(e.keyword()));
        if (!valid.found(scheme))
        {
            unknown
            (
                schemes,
                e.keyword(),
                scheme,
                "source term scheme",
                valid,
                " for the coupling source of " + e.keyword()
            );
        }
    }

    // The coupled cloud asks cloudSolution for the scheme and relaxation
    // of "U" (semiImplicit, relaxCoeff), which abort when it has none
    if (!schemes.found("U"))
    {
        missing
        (
            schemes,
            "U",
            "source term scheme",
            valid,
            " of the momentum source, with its relaxation factor "
            "(U semiImplicit 1;)"
        );
    }
}


template<class CloudType>
void Foam::CloudModelNames<CloudType>::checkForces
(
    const dictionary& forces,
    const dictionary& interpolationSchemes
) const
{
    typedef kinematicCloudType kc;

    for (const entry& e : forces)
    {
        const word& force = e.keyword();

        // A force given as a bare keyword has no coefficients
        const dictionary& coeffs = e.isDict() ? e.dict() : dictionary::null;
        const string neededBy("that the " + force + " force interpolates");

        // The fields each force interpolates with the cloud's
        // interpolationSchemes (the forces' cacheFields)
        wordList fields;
        if
        (
            force == PressureGradientForce<kc>::typeName_()
         || force == VirtualMassForce<kc>::typeName_()
        )
        {
            fields.append("DUcDt");
        }
        else if
        (
            force == SaffmanMeiLiftForce<kc>::typeName_()
         || force == TomiyamaLiftForce<kc>::typeName_()
        )
        {
            fields.append("curlUcDt");
        }
        else if (force == InterfaceForce<kc>::typeName_())
        {
            fields.append("gradAlpha");
        }
        else if (force == ParamagneticForce<kc>::typeName_())
        {
            fields.append
            (
                coeffs.getOrDefault<word>("HdotGradH", "HdotGradH")
            );
        }
        else if (force == TotalPressureGradientForce<kc>::typeName_())
        {
            fields.append(coeffs.getOrDefault<word>("gradp", "gradp"));
        }

        for (const word& field : fields)
        {
            checkScheme<vector>
            (
                interpolationSchemes,
                field,
                field + ' ' + neededBy,
                true
            );
        }

        // The lifts interpolate the gas velocity's curl or gradient with the
        // scheme of their own keyword interpolation (default cell)
        if (force == MagnusLiftForce<kc>::typeName_())
        {
            checkScheme<vector>(coeffs, "interpolation", "curl(U) " + neededBy, false);
        }
        else if (force == SaffmanLiftForce<kc>::typeName_())
        {
            checkScheme<tensor>(coeffs, "interpolation", "grad(U) " + neededBy, false);
        }
    }
}


template<class CloudType>
void Foam::CloudModelNames<CloudType>::checkTorqueScheme
(
    const dictionary& subModels
) const
{
    const word torqueModel(subModels.get<word>("torqueModel"));

    if (torqueModel == ViscousTorque<spinningCloudType>::typeName_())
    {
        // Its coefficients (CloudSubModelBase: <model>Coeffs) may set the
        // scheme of the gas velocity's curl (default cell)
        const dictionary* coeffsPtr = subModels.findDict(torqueModel + "Coeffs");
        if (coeffsPtr)
        {
            checkScheme<vector>
            (
                *coeffsPtr,
                "interpolation",
                "curl(U) that the " + torqueModel + " model interpolates",
                false
            );
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::CloudModelNames<CloudType>::CloudModelNames
(
    const word& cloudName,
    const volScalarField& rho,
    const volVectorField& U,
    const volScalarField& mu
)
:
    properties_
    (
        IOobject
        (
            cloudName + "Properties",
            rho.mesh().time().constant(),
            rho.mesh(),
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false               // the cloud registers its own copy
        )
    ),
    rhoName_(rho.name()),
    UName_(U.name()),
    muName_(mu.name())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::CloudModelNames<CloudType>::check() const
{
    typedef kinematicCloudType kc;

    // What is absent or inactive here the cloud reports (or skips) itself
    const dictionary* solutionPtr = properties_.findDict("solution");
    if
    (
        !solutionPtr
     || !solutionPtr->found("active")
     || !solutionPtr->get<bool>("active")
    )
    {
        return;
    }
    const dictionary& solution = *solutionPtr;

    checkSourceTerms(solution);

    const dictionary* subModelsPtr = properties_.findDict("subModels");
    if (!subModelsPtr)
    {
        return;
    }
    const dictionary& subModels = *subModelsPtr;

    const dictionary* forcesPtr = subModels.findDict("particleForces");
    if (forcesPtr)
    {
        const auto* table = ParticleForce<kc>::dictionaryConstructorTablePtr_;
        for (const entry& e : *forcesPtr)
        {
            if (!table || !table->found(e.keyword()))
            {
                unknown
                (
                    *forcesPtr,
                    e.keyword(),
                    e.keyword(),
                    "particle force",
                    names(table)
                );
            }
        }
    }

    if (const dictionary* functions = properties_.findDict("cloudFunctions"))
    {
        checkTypes
        (
            *functions,
            CloudFunctionObject<kc>::dictionaryConstructorTablePtr_,
            "cloud function"
        );
    }

    if (const dictionary* injectors = subModels.findDict("injectionModels"))
    {
        checkTypes
        (
            *injectors,
            InjectionModel<kc>::dictionaryConstructorTablePtr_,
            "injection model"
        );
    }

    checkSelection
    (
        subModels,
        "dispersionModel",
        DispersionModel<kc>::dictionaryConstructorTablePtr_,
        "dispersionModel"
    );
    checkSelection
    (
        subModels,
        "patchInteractionModel",
        PatchInteractionModel<kc>::dictionaryConstructorTablePtr_,
        "patchInteractionModel"
    );
    checkSelection
    (
        subModels,
        "stochasticCollisionModel",
        StochasticCollisionModel<kc>::dictionaryConstructorTablePtr_,
        "stochasticCollisionModel"
    );
    checkSelection
    (
        subModels,
        "surfaceFilmModel",
        SurfaceFilmModel<kc>::dictionaryConstructorTablePtr_,
        "surfaceFilmModel"
    );

    if (const dictionary* integration = solution.findDict("integrationSchemes"))
    {
        checkSelection
        (
            *integration,
            "U",
            integrationScheme::wordConstructorTablePtr_,
            "integration scheme"
        );
    }

    checkSelection
    (
        subModels,
        "torqueModel",
        ParticleTorqueModel<spinningCloudType>::dictionaryConstructorTablePtr_,
        "torqueModel"
    );

    // The parcels' interpolations are built in each cloud step, not by the
    // cloud's constructor: checked now, before the first step
    const dictionary* schemesPtr = solution.findDict("interpolationSchemes");
    if (!schemesPtr)
    {
        FatalIOError("CloudModelNames::check", __FILE__, __LINE__, solution)
            << "Missing sub-dictionary "
            << where(solution, "interpolationSchemes").c_str()
            << ": the scheme of each gas field the parcels interpolate ("
            << rhoName_ << ' ' << UName_ << ' ' << muName_ << " and the "
            << "forces' fields)" << nl << nl
            << "Valid names: " << flatOutput(schemeNames<vector>())
            << exit(FatalIOError);
    }
    const dictionary& schemes = *schemesPtr;

    // Every parcel interpolates the gas density, velocity and viscosity
    // (KinematicParcel::trackingData)
    const string ofParcels("that every parcel interpolates");
    checkScheme<scalar>(schemes, rhoName_, rhoName_ + ' ' + ofParcels, true);
    checkScheme<vector>(schemes, UName_, UName_ + ' ' + ofParcels, true);
    checkScheme<scalar>(schemes, muName_, muName_ + ' ' + ofParcels, true);

    if (forcesPtr)
    {
        checkForces(*forcesPtr, schemes);
    }

    checkTorqueScheme(subModels);
}


// ************************************************************************* //
