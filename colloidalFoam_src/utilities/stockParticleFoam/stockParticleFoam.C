/*---------------------------------------------------------------------------*\
Application
    stockParticleFoam

Description
    The yardstick of `pycolloid bench`: the particles of a
    colloidalFoam case tracked by OpenFOAM's stock solidParticleCloud
    (Debian's libsolidParticle: drag, net gravity, wall rebound with e and
    mu) through the frozen flow U of the start time.  No fluid solve, no
    colloidal physics.

    Reads the cloud `colloidCloud` (its d and U fields; the other fields
    are ignored), constant/particleProperties (rhop, e, mu: plain numbers
    are read as dimensionedScalars) and constant/transportProperties (rho,
    nu: the uniform volScalarFields solidParticleCloud looks up).  Prints
    per time step the wall-clock time of the cloud's move (maximum over the
    ranks), its CPU time summed over the ranks ("Cloud move CPU: s", as
    colloidalFoam) and the usual ExecutionTime line.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "solidParticleCloud.H"
#include "clockValue.H"
#include "moveCpu.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Track a colloidalFoam case's particles with OpenFOAM's stock"
        " solidParticleCloud in the frozen flow (benchmark yardstick)."
    );

    argList::addOption
    (
        "cloud",
        "name",
        "Cloud to read (default colloidCloud)"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    IOdictionary transportProperties
    (
        IOobject
        (
            "transportProperties",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );

    // The registered fields solidParticleCloud::move() looks up
    volScalarField rho
    (
        IOobject("rho", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar("rho", dimDensity, transportProperties)
    );
    volScalarField nu
    (
        IOobject("nu", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar("nu", dimViscosity, transportProperties)
    );

    Info<< "Reading field U\n" << endl;
    volVectorField U
    (
        IOobject
        (
            "U",
            runTime.timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        ),
        mesh
    );

    #include "readGravitationalAcceleration.H"

    const word cloudName(args.opt<word>("cloud", "colloidCloud"));
    Info<< "Constructing solidParticleCloud " << cloudName << endl;
    solidParticleCloud particles(mesh, cloudName);

    Info<< "\nStarting time loop\n" << endl;

    double moveSeconds = 0;

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        const clockValue start(true);
        const scalar moveCpu = summedCpuSeconds([&]() { particles.move(g); });
        double seconds = start.elapsed();
        reduce(seconds, maxOp<double>());
        moveSeconds += seconds;

        Info<< "Cloud: particles "
            << returnReduce(particles.size(), sumOp<label>())
            << " move " << seconds << " s (total " << moveSeconds << " s)"
            << nl;
        printMoveCpu(moveCpu);

        runTime.write();
        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}
