/*---------------------------------------------------------------------------*\
Application
    colloidalFoam

Description
    Transient incompressible laminar flow (icoFoam's PISO algorithm,
    unchanged but for the particles' momentum source under two-way
    coupling) carrying a cloud of colloidal particles under drag, net
    gravity and DLVO wall forces, with wall collisions at surface contact,
    particle-particle collisions, injection and adsorption.  See docs/physics.md
    and docs/particleProperties.md.

    The fluid solve is skipped when it cannot change the flow: a fluid at
    rest with one-way coupling (`solveFluid auto`, the default), or on
    request (`solveFluid false`).  With `solveFluid auto` a moving fluid
    under boundary conditions that do not change in time is solved until it
    is steady and then frozen, and solved again only while a two-way
    momentum source is large enough to change it (steadyFlow.H).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pisoControl.H"
#include "colloidCloud.H"
#include "moveCpu.H"
#include "steadyFlow.H"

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

    // The flow the particles see changed in the previous step (the first
    // step builds its interpolation in any case)
    bool flowChanged = true;

    // While the flow is solved until steady its time step may be shorter
    // (steadyFlow deltaT); the run's step is controlDict's
    const scalar runDeltaT = runTime.controlDict().get<scalar>("deltaT");
    if (freezeWhenSteady && solveFluid)
    {
        const scalar solving = steady.solvingDeltaT(runDeltaT);
        if (solving < runDeltaT)
        {
            runTime.setDeltaT(solving, false);
            Info<< "Time step " << solving << " s while the fluid is solved,"
                << " then " << runDeltaT << " s" << nl << endl;
        }
    }

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        // The flow's Courant number changes only when the flow is solved
        if (solveFluid || runTime.timeIndex() == runTime.startTimeIndex() + 1)
        {
            #include "CourantNo.H"
        }

        // Particles move through the flow of the previous step: injection,
        // tracking, collisions, deposition and accounting (physics.md)
        // (the flow changes only when it is solved); its CPU seconds, summed
        // over the ranks, are what `pycolloid bench` reads
        const scalar moveCpu = summedCpuSeconds
        (
            [&]() { cloud.move(U, g.value(), flowChanged); }
        );
        flowChanged = solveFluid;

        if (solveFluid)
        {
            #include "UEqn.H"

            if
            (
                freezeWhenSteady
             && steady.steady(mesh, U)
             && !(
                    cloud.coupling().twoWay()
                 && steady.sourceChangesFlow(cloud.momentumSource(), p)
                 )
            )
            {
                steady.report(Info, runTime);
                solveFluid = false;
                runTime.setDeltaT(runDeltaT, false);
            }
        }
        else if
        (
            freezeWhenSteady
         && cloud.coupling().twoWay()
         && steady.sourceChangesFlow(cloud.momentumSource(), p)
        )
        {
            Info<< "Fluid solved again from the next step: the two-way"
                << " momentum source exceeds " << steady.coupling()
                << " of max|grad p|" << nl << endl;
            solveFluid = true;
            runTime.setDeltaT(steady.solvingDeltaT(runDeltaT), false);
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
        if (lastWritten == runTime.timeIndex() && freezeWhenSteady)
        {
            // Whether the flow was frozen, for a run resumed from this time
            steadyFlow::writeState(runTime, !solveFluid);
            if (cloud.coupling().twoWay())
            {
                steady.reportSource(Info, runTime);
            }
        }

        cloud.report();
        printMoveCpu(moveCpu);
        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}
