// A run restarted at or after its endTime is finished: say so and exit 0,
// before the checks of checkCase.H that would refuse an empty run
// (issue 15: a script that resumes runs until they are done must not fail
// on the ones that are).  The criterion is Time::run()'s.
if
(
    runTime.value()
  > runTime.endTime().value() - 0.5*runTime.deltaTValue()
)
{
    Info<< "dsmcParcelFoam: time " << runTime.timeName()
        << " has reached endTime " << runTime.endTime().value()
        << ": the run is finished, nothing to do" << nl << nl
        << "End\n" << endl;
    return 0;
}
