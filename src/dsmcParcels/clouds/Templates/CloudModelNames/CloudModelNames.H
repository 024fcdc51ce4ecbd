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
    Foam::CloudModelNames

Description
    Checks every name the cloud selects at run time from its properties
    (constant/<cloud>Properties) against the run-time selection table the
    cloud will look it up in, before the cloud is built.

    Several of OpenFOAM's selectors (ParticleForce, PatchInteractionModel,
    CloudFunctionObject, integrationScheme) abort on an unknown name, and
    cloudSolution aborts in the first step when the coupling sources have
    no scheme for U: the run ends with SIGABRT and a stack trace, as if it
    had crashed.  The interpolation schemes are only looked up in the first
    time step, and an unknown one is reported without the file.  Checked
    here first, a wrong name stops with a FatalIOError that names the file
    and dictionary, the keyword, the wrong name and the valid ones, with
    exit status 1 and before anything is written.

    Checked, in the order the cloud reads them:
      - solution.sourceTerms.schemes (when coupled): explicit or
        semiImplicit, and an entry for U
      - subModels.particleForces: each force
      - cloudFunctions, subModels.injectionModels: each type
      - subModels: dispersionModel, patchInteractionModel,
        stochasticCollisionModel, surfaceFilmModel, torqueModel
      - solution.integrationSchemes.U
      - solution.interpolationSchemes: the scheme of every field the parcels
        and the selected forces interpolate, present and known for the
        field's type; and the schemes the lift forces and the torque model
        take from their own coefficients (keyword interpolation).

    Names below a model's own coefficients (an injection model's size
    distribution, a local patch interaction's per-patch types) are left to
    the model.  With solution.active false the cloud selects no model and
    nothing is checked.

Usage
    Before the cloud is constructed, with the same fields:
    \verbatim
        CloudModelNames<basicSpinningCloud>(cloudName, rhoc, Uc, muc).check();
        basicSpinningCloud cloud(cloudName, rhoc, Uc, muc, g);
    \endverbatim

SourceFiles
    CloudModelNames.C

\*---------------------------------------------------------------------------*/

#ifndef CloudModelNames_H
#define CloudModelNames_H

#include "IOdictionary.H"
#include "volFieldsFwd.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class CloudModelNames Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class CloudModelNames
{
    // Private typedefs

        //- The cloud type the kinematic submodels and forces are made for
        typedef typename CloudType::kinematicCloudType kinematicCloudType;

        //- The cloud type the torque models are made for
        typedef typename CloudType::spinningCloudType spinningCloudType;


    // Private data

        //- The cloud's properties, read as the cloud will read them
        const IOdictionary properties_;

        //- Registry names of the gas density, velocity and viscosity: the
        //  interpolationSchemes entries every parcel looks up
        const word rhoName_;
        const word UName_;
        const word muName_;


    // Private Member Functions

        //- Where keyword is: its dictionary's scope below the file and the
        //  file relative to the case (subModels.dispersionModel in
        //  constant/cloudProperties)
        string where(const dictionary& dict, const word& keyword) const;

        //- Stop: dict's keyword holds name, a what not among the valid
        //  names (detail: what the name is for)
        void unknown
        (
            const dictionary& dict,
            const word& keyword,
            const word& name,
            const string& what,
            const wordList& valid,
            const string& detail = ""
        ) const;

        //- Stop: dict has no keyword, which must give a what among the
        //  valid names
        void missing
        (
            const dictionary& dict,
            const word& keyword,
            const string& what,
            const wordList& valid,
            const string& detail = ""
        ) const;

        //- The sorted names of a run-time selection table (none if no
        //  model registered one)
        template<class Table>
        static wordList names(const Table* table);

        //- The interpolation schemes for a field of Type
        template<class Type>
        static wordList schemeNames();

        //- The model name given by the mandatory keyword of dict is in the
        //  table
        template<class Table>
        void checkSelection
        (
            const dictionary& dict,
            const word& keyword,
            const Table* table,
            const string& what
        ) const;

        //- Each entry of dict is a dictionary whose type is in the table
        //  (injection models, cloud functions)
        template<class Table>
        void checkTypes
        (
            const dictionary& dict,
            const Table* table,
            const string& what
        ) const;

        //- The interpolation scheme of dict's keyword is one for a field of
        //  Type; with mandatory, the keyword must be there
        template<class Type>
        void checkScheme
        (
            const dictionary& dict,
            const word& keyword,
            const string& neededBy,
            const bool mandatory
        ) const;

        //- Each explicit/semiImplicit choice of the coupled sources
        void checkSourceTerms(const dictionary& solution) const;

        //- The forces, and the interpolation schemes they need
        void checkForces
        (
            const dictionary& forces,
            const dictionary& interpolationSchemes
        ) const;

        //- The torque model's own interpolation scheme
        void checkTorqueScheme(const dictionary& subModels) const;


public:

    // Constructors

        //- Read the cloud's properties; the fields are the ones the cloud
        //  will be built with
        CloudModelNames
        (
            const word& cloudName,
            const volScalarField& rho,
            const volVectorField& U,
            const volScalarField& mu
        );


    // Member Functions

        //- Stop with a FatalIOError at the first name the cloud would not
        //  find
        void check() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "CloudModelNames.C"
#endif

#endif

// ************************************************************************* //
