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

#include "SaffmanLiftForce.H"
#include "fvcGrad.H"
#include "particleForceCoeffs.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SaffmanLiftForce<CloudType>::SaffmanLiftForce
(
    CloudType& owner,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    ParticleForce<CloudType>(owner, mesh, dict, typeName, false),
    horizontal_
    (
        particleForceCoeffs(dict, typeName, {"horizontal", "interpolation"})
            .template getOrDefault<vector>("horizontal", vector(0, 1, 0))
    ),
    vertical_(-owner.g().value()),
    gradUc_
    (
        "gradUc",
        particleForceCoeffs(dict, typeName)
            .template getOrDefault<word>("interpolation", "cell")
    )
{
    if (mag(vertical_) < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "The " << typeName << " force needs gravity (constant/g, "
            << "keyword value) to define the vertical direction"
            << exit(FatalIOError);
    }
    vertical_ /= mag(vertical_);

    // Keep only the part of the horizontal direction normal to the vertical
    horizontal_ -= (horizontal_ & vertical_)*vertical_;
    if (mag(horizontal_) < SMALL)
    {
        FatalIOErrorInFunction(particleForceCoeffs(dict, typeName))
            << "Keyword horizontal must not be parallel to gravity "
            << owner.g().value()
            << exit(FatalIOError);
    }
    horizontal_ /= mag(horizontal_);
}


template<class CloudType>
Foam::SaffmanLiftForce<CloudType>::SaffmanLiftForce
(
    const SaffmanLiftForce<CloudType>& pf
)
:
    ParticleForce<CloudType>(pf),
    horizontal_(pf.horizontal_),
    vertical_(pf.vertical_),
    gradUc_(pf.gradUc_),
    shearRate_(),
    rootShearRate_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::SaffmanLiftForce<CloudType>::cacheFields(const bool store)
{
    if (store)
    {
        const volVectorField& Uc = this->owner().U();
        gradUc_.acquire(this->mesh(), [&Uc](){ return fvc::grad(Uc); });

        const tensorField* gradUCells = gradUc_.cellValues();
        if (gradUCells)
        {
            shearRate_.setSize(gradUCells->size());
            rootShearRate_.setSize(gradUCells->size());
            forAll(*gradUCells, celli)
            {
                shearRate_[celli] = shearRate((*gradUCells)[celli]);
                rootShearRate_[celli] = sqrt(mag(shearRate_[celli]));
            }
        }
    }
    else
    {
        gradUc_.release(this->mesh());
        shearRate_.clear();
        rootShearRate_.clear();
    }
}


template<class CloudType>
inline Foam::forceSuSp Foam::SaffmanLiftForce<CloudType>::calcCoupled
(
    const typename CloudType::parcelType& p,
    const typename CloudType::parcelType::trackingData& td,
    const scalar dt,
    const scalar mass,
    const scalar Re,
    const scalar muc
) const
{
    // du_Rz/dy and sqrt(|du_Rz/dy|): of the parcel's cell, or from the
    // gradient interpolated to the parcel
    scalar G, rootMagG;
    if (shearRate_.size())
    {
        G = shearRate_[p.cell()];
        rootMagG = rootShearRate_[p.cell()];
    }
    else
    {
        G = shearRate(gradUc_.at(p));
        rootMagG = sqrt(mag(G));
    }

    if (mag(G) < VSMALL)
    {
        return forceSuSp(Zero, 0);
    }

    const scalar uRz = (td.Uc() - p.U()) & vertical_;

    // Eq. 7
    const scalar FLGy =
        1.62*uRz*sqr(p.d())*sqrt(td.rhoc()*muc)*G/rootMagG;

    return forceSuSp(FLGy*horizontal_, 0);
}


// ************************************************************************* //
