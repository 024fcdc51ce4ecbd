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

#include "ParticleStressForce.H"
#include "meshTools.H"
#include "particleForceCoeffs.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * Helpers * * * * * * * * * * * * * * * //

namespace Foam
{
namespace particleStressForceDetail
{

//- The force's coefficients, checked: its own dictionary (not the bare
//  keyword), no unknown keyword, a particleStressModel sub-dictionary
inline const dictionary& stressCoeffs
(
    const dictionary& dict,
    const word& forceType
)
{
    const dictionary& coeffs = particleForceCoeffs
    (
        dict, forceType, {"particleStressModel", "maxWaveCourant"}
    );
    if (!coeffs.isDict("particleStressModel"))
    {
        FatalIOErrorInFunction(dict)
            << "The " << forceType << " particle force needs its own"
            << " dictionary with a sub-dictionary particleStressModel"
            << " (see ParticleStressForce.H)" << exit(FatalIOError);
    }
    return coeffs;
}


//- A dual average on the mesh
template<class Type>
autoPtr<AveragingMethod<Type>> dualAverage
(
    const fvMesh& mesh,
    const word& name
)
{
    dictionary dict;
    dict.add("averagingMethod", "dual");
    return AveragingMethod<Type>::New
    (
        IOobject(name, mesh.time().timeName(), mesh),
        dict,
        mesh
    );
}

} // End namespace particleStressForceDetail
} // End namespace Foam


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::ParticleStressForce<CloudType>::ParticleStressForce
(
    CloudType& owner,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    ParticleForce<CloudType>(owner, mesh, dict, typeName, false),
    stressModel_
    (
        ParticleStressModel::New
        (
            particleStressForceDetail::stressCoeffs(dict, typeName)
               .subDict("particleStressModel")
        )
    ),
    maxWaveCourant_(dict.template getOrDefault<scalar>("maxWaveCourant", 1)),
    alpha_(nullptr),
    tau_(nullptr),
    meanAcceleration_(Zero),
    startAcceleration_()
{
    if (!(maxWaveCourant_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "maxWaveCourant must be positive, not " << maxWaveCourant_
            << exit(FatalIOError);
    }
}


template<class CloudType>
Foam::ParticleStressForce<CloudType>::ParticleStressForce
(
    const ParticleStressForce<CloudType>& pf
)
:
    ParticleForce<CloudType>(pf),
    stressModel_(pf.stressModel_->clone()),
    maxWaveCourant_(pf.maxWaveCourant_),
    alpha_(nullptr),
    tau_(nullptr),
    meanAcceleration_(Zero),
    startAcceleration_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::ParticleStressForce<CloudType>::cacheFields(const bool store)
{
    if (!store)
    {
        alpha_.clear();
        tau_.clear();
        startAcceleration_.clear();
        return;
    }

    using namespace particleStressForceDetail;

    const fvMesh& mesh = this->mesh();
    const word& name = this->owner().name();

    // As MPPIC's tracking data: volume, mass, rho and U, then the variance
    alpha_ = dualAverage<scalar>(mesh, name + ":particleStressAlpha");
    auto mass = dualAverage<scalar>(mesh, name + ":particleStressMass");
    auto rho = dualAverage<scalar>(mesh, name + ":particleStressRho");
    auto uSqr = dualAverage<scalar>(mesh, name + ":particleStressUSqr");
    auto uMean = dualAverage<vector>(mesh, name + ":particleStressU");

    for (const typename CloudType::parcelType& p : this->owner())
    {
        const tetIndices tetIs(p.currentTetIndices());
        const scalar m = p.nParticle()*p.mass();
        alpha_->add(p.coordinates(), tetIs, p.nParticle()*p.volume());
        mass->add(p.coordinates(), tetIs, m);
        rho->add(p.coordinates(), tetIs, m*p.rho());
        uMean->add(p.coordinates(), tetIs, m*p.U());
    }
    alpha_->average();
    mass->average();
    rho->average(*mass);
    uMean->average(*mass);
    for (const typename CloudType::parcelType& p : this->owner())
    {
        const tetIndices tetIs(p.currentTetIndices());
        const vector u = uMean->interpolate(p.coordinates(), tetIs);
        uSqr->add
        (
            p.coordinates(), tetIs, p.nParticle()*p.mass()*magSqr(p.U() - u)
        );
    }
    uSqr->average(*mass);

    tau_ = dualAverage<scalar>(mesh, name + ":particleStressTau");
    tau_() = stressModel_->tau(*alpha_, *rho, *uSqr);

    // The cloud's net stress force, to be removed as a mean acceleration
    startAcceleration_.clear();
    startAcceleration_.reserve(this->owner().size());
    vector totalForce(Zero);
    scalar totalMass = 0;
    for (const typename CloudType::parcelType& p : this->owner())
    {
        const vector a = rawForce(p, 1);
        const auto inserted = startAcceleration_.emplace(parcelKey(p), a);
        if (!inserted.second)
        {
            inserted.first->second = vector::uniform(std::nan(""));
        }
        totalForce += p.nParticle()*p.mass()*a;
        totalMass += p.nParticle()*p.mass();
    }
    reduce(totalForce, sumOp<vector>());
    reduce(totalMass, sumOp<scalar>());
    meanAcceleration_ = totalMass > 0 ? totalForce/totalMass : Zero;

    // Stability of the explicit force: the particle-phase wave speed
    // sqrt(dtau/dalpha/rho_p) over a cell in one step (cell values)
    const scalarField& alphaCells = alpha_()[0];
    const scalarField& rhoCells = rho()[0];
    const scalarField c
    (
        sqrt
        (
            max
            (
                stressModel_->dTaudTheta(alphaCells, rhoCells, uSqr()[0]),
                scalar(0)
            )
           /max(rhoCells, VSMALL)
        )
    );
    const scalar dt = this->owner().db().time().deltaTValue();
    scalar courant = 0;
    forAll(c, celli)
    {
        if (alphaCells[celli] > 0)
        {
            courant = max(courant, c[celli]*dt/cbrt(mesh.V()[celli]));
        }
    }
    reduce(courant, maxOp<scalar>());
    if (courant > maxWaveCourant_)
    {
        FatalErrorInFunction
            << "Cloud " << this->owner().name() << ", particle force "
            << typeName << ": the particle-phase wave crosses " << courant
            << " cells in a step of " << dt << " s (maxWaveCourant "
            << maxWaveCourant_ << "): the explicit stress is unstable."
            << " Lower maxDeltaT or choose a stress model with a bounded"
            << " dtau/dalpha (exponential, expMax)" << exit(FatalError);
    }
}


template<class CloudType>
Foam::vector Foam::ParticleStressForce<CloudType>::rawForce
(
    const typename CloudType::parcelType& p,
    const scalar mass
) const
{
    const tetIndices tetIs(p.currentTetIndices());
    const scalar alpha = alpha_->interpolate(p.coordinates(), tetIs);

    if (alpha < VSMALL)
    {
        return Zero;
    }

    // Snider (2001): -grad(tau)/(rho_p alpha) per unit mass, in the
    // mesh's solution directions only
    vector F =
        -mass*tau_->interpolateGrad(p.coordinates(), tetIs)/(p.rho()*alpha);
    meshTools::constrainDirection(this->mesh(), this->mesh().solutionD(), F);
    return F;
}


template<class CloudType>
Foam::forceSuSp Foam::ParticleStressForce<CloudType>::calcNonCoupled
(
    const typename CloudType::parcelType& p,
    const typename CloudType::parcelType::trackingData& td,
    const scalar dt,
    const scalar mass,
    const scalar Re,
    const scalar muc
) const
{
    const auto start = startAcceleration_.find(parcelKey(p));
    const vector a =
        start != startAcceleration_.end() && !std::isnan(start->second.x())
      ? start->second
      : rawForce(p, 1);

    return forceSuSp(mass*(a - meanAcceleration_), 0);
}


// ************************************************************************* //
