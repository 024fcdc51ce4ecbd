/*---------------------------------------------------------------------------*\
  dsmcParcelFoam: gas-solid flows with particle clusters (OpenFOAM v1912)
-------------------------------------------------------------------------------
Description
    Particle forces for the spinning cloud: OpenFOAM's own and the forces of
    seed 000 (Eq. 3-7), and a packing stress for dense scenes.

\*---------------------------------------------------------------------------*/

#include "basicSpinningCloud.H"
#include "makeParcelForces.H"

#include "MorsiAlexanderDragForce.H"
#include "TotalPressureGradientForce.H"
#include "WeightForce.H"
#include "MagnusLiftForce.H"
#include "SaffmanLiftForce.H"
#include "ParticleStressForce.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeParcelForces(basicSpinningCloud);

makeParticleForceModelType(MorsiAlexanderDragForce, basicSpinningCloud);
makeParticleForceModelType(TotalPressureGradientForce, basicSpinningCloud);
makeParticleForceModelType(WeightForce, basicSpinningCloud);
makeParticleForceModelType(MagnusLiftForce, basicSpinningCloud);
makeParticleForceModelType(SaffmanLiftForce, basicSpinningCloud);
makeParticleForceModelType(ParticleStressForce, basicSpinningCloud);

// ************************************************************************* //
