// Stop before any output on a case that cannot run (Bad input, issue 5);
// the mesh's periodicity is checked before the fields (checkPeriodicMesh.H)
{
    // Mean solid fraction below random close packing
    const scalar meanSolidFraction =
        gSum(cloud.theta()().primitiveField()*mesh.V().field())
       /gSum(mesh.V().field());
    if (meanSolidFraction >= 0.64)
    {
        FatalErrorInFunction
            << "Mean solid fraction " << meanSolidFraction << " of cloud "
            << cloud.name() << " is at or above random close packing (0.64)"
            << exit(FatalError);
    }
    Info<< "Mean solid fraction " << meanSolidFraction << nl << endl;

    // Something must be written
    const scalar endTime = runTime.endTime().value();
    const scalar startTime = runTime.startTime().value();
    const dictionary& cd = runTime.controlDict();
    const word writeControl(cd.getOrDefault<word>("writeControl", "timeStep"));
    const scalar writeInterval(cd.get<scalar>("writeInterval"));
    if (endTime <= startTime)
    {
        FatalIOErrorInFunction(cd)
            << "endTime " << endTime << " is not after startTime "
            << startTime << ": nothing would be computed or written"
            << exit(FatalIOError);
    }
    if (writeInterval <= 0)
    {
        FatalIOErrorInFunction(cd)
            << "writeInterval must be positive, not " << writeInterval
            << exit(FatalIOError);
    }
    if
    (
        (writeControl == "runTime" || writeControl == "adjustable" || writeControl == "adjustableRunTime")
     && writeInterval > endTime - startTime + SMALL
    )
    {
        FatalIOErrorInFunction(cd)
            << "writeInterval " << writeInterval << " is longer than the run ("
            << endTime - startTime << " s): nothing would be written"
            << exit(FatalIOError);
    }
}
