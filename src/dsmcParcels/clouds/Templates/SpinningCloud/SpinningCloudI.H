/*---------------------------------------------------------------------------*\
  dsmcParcelFoam: gas-solid flows with particle clusters (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

template<class CloudType>
inline const Foam::ParticleTorqueModel<Foam::SpinningCloud<CloudType>>&
Foam::SpinningCloud<CloudType>::torque() const
{
    return *torqueModel_;
}


template<class CloudType>
inline const Foam::stationaryTetCache*
Foam::SpinningCloud<CloudType>::tetCache() const
{
    return tetCache_.get();
}


template<class CloudType>
inline const Foam::SeedForceList<CloudType>*
Foam::SpinningCloud<CloudType>::seedForces() const
{
    return seedForces_.get();
}


// ************************************************************************* //
