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
    Foam::ViscousTorque

Description
    Viscous torque against the spin relative to the fluid (Eq. 8 of Tanaka et al.):

        I d(omega)/dt = -C_T (rho_f/2) (d/2)^5 |omega_R| omega_R
        omega_R = omega - 0.5 curl(U)                               (Eq. 5)

    with C_T a function of Re_r = |omega_R| d^2/(4 nu) (the seed's
    definition, i.e. |omega_R| a^2/nu for the radius a):
      - Takagi (1977), low Re_r:  C_T = 16 pi/Re_r, which is the Stokes
        torque pi mu d^3 omega_R and gives the spin relaxation time
        rho_p d^2/(60 mu);
      - Dennis, Singh & Ingham (1980) above it:
        C_T = 6.45/sqrt(Re_r) + 32.1/Re_r (their 12.9/sqrt(Re) + 128.4/Re
        written in the seed's Reynolds number).
    The switch is placed where the two curves cross (Re_r = 7.93), so C_T
    is continuous.

    The step is integrated exponentially with the coefficient frozen at the
    start of the step: exact in the Stokes range, bounded for any dt.

Usage
    subModels { torqueModel viscousTorque; viscousTorqueCoeffs { } }
    Optional: interpolation (default cell) for curl(U).

\*---------------------------------------------------------------------------*/

#ifndef ViscousTorque_H
#define ViscousTorque_H

#include "ParticleTorqueModel.H"
#include "cachedGasField.H"
#include "volFields.H"

namespace Foam
{

template<class CloudType>
class ViscousTorque
:
    public ParticleTorqueModel<CloudType>
{
    // Private data

        //- Gas vorticity curl(U) [1/s], shared with the Magnus lift
        cachedGasField<vector> curlUc_;


public:

    typedef typename CloudType::parcelType parcelType;

    //- Runtime type information
    TypeName("viscousTorque");

    //- Re_r where the Takagi and Dennis et al. curves cross
    static scalar switchReynolds();

    //- C_T Re_r as a function of Re_r (finite as Re_r -> 0)
    static scalar CTRe(const scalar Rer);


    // Constructors

        ViscousTorque(const dictionary& dict, CloudType& owner);

        ViscousTorque(const ViscousTorque<CloudType>& tm);

        virtual autoPtr<ParticleTorqueModel<CloudType>> clone() const
        {
            return autoPtr<ParticleTorqueModel<CloudType>>
            (
                new ViscousTorque<CloudType>(*this)
            );
        }

    virtual ~ViscousTorque() = default;


    // Member Functions

        virtual void cacheFields(const bool store);

        virtual vector omegaNew
        (
            const parcelType& p,
            const typename parcelType::trackingData& td,
            const scalar dt,
            const vector& omega0
        ) const;
};

} // End namespace Foam

#ifdef NoRepository
    #include "ViscousTorque.C"
#endif

#endif

// ************************************************************************* //
