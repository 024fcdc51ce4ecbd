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
#include "meshTools.H"
#include "integrationScheme.H"
#include "cloudSolution.H"
#include "staticMeshTracker.H"

// * * * * * * * * * * * *  Protected Member Functions * * * * * * * * * * * //

template<class ParcelType>
template<class TrackCloudType>
Foam::vector Foam::SpinningParcel<ParcelType>::calcVelocity
(
    TrackCloudType& cloud,
    trackingData& td,
    const scalar dt,
    const scalar Re,
    const scalar mu,
    const scalar mass,
    vector& dUTrans,
    scalar& Spu
) const
{
    const typename TrackCloudType::parcelType& p =
        static_cast<const typename TrackCloudType::parcelType&>(*this);
    typename TrackCloudType::parcelType::trackingData& ttd =
        static_cast<typename TrackCloudType::parcelType::trackingData&>(td);

    const auto& forces = cloud.parcelForces();

    // Eq. 3-7: the implicit (Sp) parts are the drag, the explicit (Su) parts
    // the pressure gradient, lift and weight
    const forceSuSp Fcp = forces.calcCoupled(p, ttd, dt, mass, Re, mu);
    const scalar massEff = forces.massEff(p, ttd, mass);
    const forceSuSp Fncp = forces.calcNonCoupled(p, ttd, dt, mass, Re, mu);

    const vector ancp = Fncp.Su()/massEff;

    // Velocity change over dt with the implicit (drag) coefficient Sp, as
    // integrationScheme::delta, keeping its effective time step dtEff of
    // the last Sp for the gas's coefficient below (one exp, not two)
    scalar dtEffSp = dt;
    auto velocityChange = [&](const scalar Sp) -> vector
    {
        const vector acp = (Sp*td.Uc() + Fcp.Su())/massEff;
        dtEffSp = cloud.UIntegrator().dtEff(dt, Sp/massEff);
        return integrationScheme::explicitDelta
        (
            this->U_, dtEffSp, acp + ancp, Sp/massEff
        );
    };

    // With the analytical scheme the step is exact for frozen coefficients
    scalar Sp = Fcp.Sp();
    vector deltaU = velocityChange(Sp);

    // Stiff step (dt above the relaxation time): the drag coefficient of
    // the start of the step, e.g. the Stokes one of a parcel at rest, would
    // carry the parcel past its terminal velocity (by 7% for 61.3 um, 97%
    // for 200 um at dt = 100 tau) and oscillate back.  Take instead the
    // coefficient of the end-of-step slip, Sp = Sp(Re(U + deltaU)), found
    // by regula falsi (Illinois) between the start value and the value it
    // implies; the step then lands on the terminal velocity from either
    // side without passing it.  Not done in non-stiff steps (no cost).
    if (dt*Sp/massEff > 1)
    {
        auto SpEnd = [&](const vector& dU) -> scalar
        {
            const scalar ReEnd =
                this->Re(td.rhoc(), this->U_ + dU, td.Uc(), this->d_, mu);
            return forces.calcCoupled(p, ttd, dt, mass, ReEnd, mu).Sp();
        };

        scalar a = Sp;
        scalar b = SpEnd(deltaU);
        scalar ga = b - a;

        if (mag(ga) > 1e-12*mag(a))
        {
            scalar gb = SpEnd(velocityChange(b)) - b;

            if (ga*gb < 0)
            {
                for (label iter = 0; iter < 50; ++iter)
                {
                    const scalar c = (a*gb - b*ga)/(gb - ga);
                    const scalar gc = SpEnd(velocityChange(c)) - c;

                    if (gc*gb < 0)
                    {
                        a = b;
                        ga = gb;
                    }
                    else
                    {
                        ga *= 0.5;
                    }
                    b = c;
                    gb = gc;

                    if (mag(gb) <= 1e-12*mag(b) || mag(b - a) <= 1e-12*mag(b))
                    {
                        break;
                    }
                }
                Sp = b;
            }
            else if (gb == 0)
            {
                Sp = b;
            }
            // else: no sign change (slip reversing within the step): keep
            // the start-of-step coefficient

            deltaU = velocityChange(Sp);
        }
    }

    const vector deltaUncp = ancp*dt;
    const vector deltaUcp = deltaU - deltaUncp;

    dUTrans -= massEff*deltaUcp;

    // The implicit coefficient the gas takes (cloud.SU): the parcel's
    // momentum response to a change of the gas velocity over the step,
    // massEff*d(deltaU)/d(Uc) = Sp*dtEff, from the same integration scheme
    // (analytical: (1 - exp(-dt/tau))/(1/tau)).  OpenFOAM's dt*Sp is its
    // limit for dt << tau; in stiff steps it grows as dt/tau without bound,
    // and the drag-momentum correction of the parcels (dUp = UCoeff/m dUc,
    // SpinningCloud::returnDragMomentum) would carry them dt/tau times past
    // the gas change and back, and dp/dz would flip sign from step to step
    // for small heavy particles at high mass loading.  Sp*dtEff is at most
    // massEff.
    // (dtEffSp: of the last velocityChange, which every path above calls
    // with the final Sp)
    Spu = Sp*dtEffSp;

    // The gas has no out-of-plane motion: only the in-plane reaction is
    // given to it.  The parcel keeps all three components (Sec. 2.1.1).
    constrainToSolved(cloud.pMesh().solutionD(), dUTrans);

    return this->U_ + deltaU;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class ParcelType>
Foam::SpinningParcel<ParcelType>::SpinningParcel(const SpinningParcel& p)
:
    ParcelType(p),
    omega_(p.omega_)
{}


template<class ParcelType>
Foam::SpinningParcel<ParcelType>::SpinningParcel
(
    const SpinningParcel& p,
    const polyMesh& mesh
)
:
    ParcelType(p, mesh),
    omega_(p.omega_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class ParcelType>
template<class TrackCloudType>
void Foam::SpinningParcel<ParcelType>::calc
(
    TrackCloudType& cloud,
    trackingData& td,
    const scalar dt
)
{
    const scalar np0 = this->nParticle_;
    const scalar mass0 = this->mass();
    const scalar Re = this->Re(td);

    vector dUTrans = Zero;
    scalar Spu = 0;

    // The torque model sees the spin of the start of the step, as the lift
    // forces do (explicit coupling between translation and rotation)
    const vector omega0 = omega_;

    this->U_ = calcVelocity(cloud, td, dt, Re, td.muc(), mass0, dUTrans, Spu);

    if (cloud.torque().active())
    {
        const typename TrackCloudType::parcelType& p =
            static_cast<const typename TrackCloudType::parcelType&>(*this);

        omega_ = cloud.torque().omegaNew(p, td, dt, omega0);
    }

    if (cloud.solution().coupled())
    {
        // Eq. 17: reaction of the fluid forces, per physical particle
        cloud.UTrans()[this->cell()] += np0*dUTrans;
        cloud.UCoeff()[this->cell()] += np0*Spu;
    }
}


template<class ParcelType>
template<class TrackCloudType>
bool Foam::SpinningParcel<ParcelType>::move
(
    TrackCloudType& cloud,
    trackingData& td,
    const scalar trackTime
)
{
    // As KinematicParcel::move, except that the displacement is constrained
    // to the solution directions: the out-of-plane velocity is kept but the
    // parcel stays on the mid-plane of a 2D mesh.
    typename TrackCloudType::parcelType& p =
        static_cast<typename TrackCloudType::parcelType&>(*this);
    typename TrackCloudType::parcelType::trackingData& ttd =
        static_cast<typename TrackCloudType::parcelType::trackingData&>(td);

    ttd.switchProcessor = false;
    ttd.keepParticle = true;

    const cloudSolution& solution = cloud.solution();
    const scalarField& cellLengthScale = cloud.cellLengthScale();
    const scalar maxCo = solution.maxCo();
    const polyMesh& mesh = cloud.pMesh();
    const Vector<label>& solutionD = mesh.solutionD();

    // Positions, the Courant limit and the tracks from the cloud's tracking
    // layer (its fast or general path: the same results)
    const staticMeshTracker& tracker = cloud.tracker();

    while (ttd.keepParticle && !ttd.switchProcessor && p.stepFraction() < 1)
    {
        // The start position (for the cloud functions) and, from it, the
        // deviation from the mesh centre plane: one position evaluation
        const point start = tracker.position(p);
        const scalar sfrac = p.stepFraction();

        // In-plane displacement over the whole step
        vector s = trackTime*this->U_;
        constrainToSolved(solutionD, s);

        const scalar l = cellLengthScale[p.cell()];
        const vector d = tracker.deviationFromMeshCentre(p, start);

        // Fraction of the displacement to track in this loop: at most
        // maxCo of the step's time and of the cell length scale
        scalar f = 1 - p.stepFraction();
        f = min(f, maxCo);
        f = tracker.courantLimit(f, s, maxCo*l, l);

        if (p.active())
        {
            tracker.trackToFace(p, f*s - d, f);
        }
        else
        {
            p.stepFraction() += f;
        }

        const scalar dt = (p.stepFraction() - sfrac)*trackTime;

        if (dt > ROOTVSMALL)
        {
            p.setCellValues(cloud, ttd);

            // NoDispersion leaves the gas velocity as it is: no call
            if (cloud.disperse())
            {
                p.calcDispersion(cloud, ttd, dt);
            }

            if (solution.cellValueSourceCorrection())
            {
                p.cellValueSourceCorrection(cloud, ttd, dt);
            }

            p.calc(cloud, ttd, dt);
        }

        p.age() += dt;

        if (p.active() && p.onFace())
        {
            cloud.functions().postFace(p, ttd.keepParticle);
        }

        cloud.functions().postMove(p, dt, start, ttd.keepParticle);

        if (p.active() && p.onFace() && ttd.keepParticle)
        {
            p.hitFace(s, cloud, ttd);
        }
    }

    return ttd.keepParticle;
}


template<class ParcelType>
void Foam::SpinningParcel<ParcelType>::transformProperties(const tensor& T)
{
    ParcelType::transformProperties(T);
    omega_ = transform(T, omega_);
}


// * * * * * * * * * * * * * * * * IOStream operators  * * * * * * * * * * * //

#include "SpinningParcelIO.C"

// ************************************************************************* //
