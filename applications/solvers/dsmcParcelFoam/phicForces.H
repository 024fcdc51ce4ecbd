// Face fluxes of the forces other than the periodic pressure (see UcEqn.H),
// rebuilt whenever the driving gradient G changes: particle reaction and
// gas weight (phicForcesFixed) minus the driving gradient
phicForces =
    phicForcesFixed
  - rAUcf*drivingGradient*(flowDirection & mesh.Sf());
