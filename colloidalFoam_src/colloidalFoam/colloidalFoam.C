/*---------------------------------------------------------------------------*\
Application
    colloidalFoam

Description
    Transient incompressible laminar flow (icoFoam's PISO algorithm,
    unchanged but for the particles' momentum source under two-way
    coupling) carrying a cloud of colloidal particles under drag, net
    gravity and DLVO wall forces, with wall collisions at surface contact,
    particle-particle collisions, injection and adsorption.  See SPEC
    sections 1-8 and docs/particleProperties.md.

    The fluid solve is skipped when it cannot change the flow: a fluid at
    rest with one-way coupling (`solveFluid auto`, the default), or on
    request (`solveFluid false`).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pisoControl.H"
#include "colloidCloud.H"
#include "moveCpu.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Incompressible laminar flow carrying colloidal particles"
        " (drag, gravity, DLVO wall forces, wall and particle collisions,"
        " two-way coupling, injection, adsorption)."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"

    pisoControl piso(mesh);

    #include "createFields.H"
    #include "initContinuityErrs.H"

    Info<< "\nStarting time loop\n" << endl;

    // The time index of the last time written: a run whose end time is not
    // on the write schedule (writeInterval not dividing endTime, or longer
    // than the run) writes it all the same, so that no run ends without its
    // final state
    label lastWritten = runTime.timeIndex();

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        // The flow's Courant number changes only when the flow is solved
        if (solveFluid || runTime.timeIndex() == runTime.startTimeIndex() + 1)
        {
            #include "CourantNo.H"
        }

        // Particles move through the flow of the previous step: injection,
        // tracking, collisions, deposition and accounting (SPEC 2-8)
        // (the flow changes only when it is solved); its CPU seconds, summed
        // over the ranks, are what `pycolloid bench` reads
        const scalar moveCpu = summedCpuSeconds
        (
            [&]() { cloud.move(U, g.value(), solveFluid); }
        );

        if (solveFluid)
        {
            #include "UEqn.H"
        }

        runTime.write();
        if (runTime.writeTime())
        {
            lastWritten = runTime.timeIndex();
        }
        else if (runTime.value() >= runTime.endTime().value() - 0.5*runTime.deltaTValue())
        {
            // The last step of the run, off the schedule
            runTime.writeNow();
            lastWritten = runTime.timeIndex();
            Info<< "Wrote the end time " << runTime.timeName()
                << " (not a write time of the schedule)" << nl;
        }

        cloud.report();
        printMoveCpu(moveCpu);
        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}
