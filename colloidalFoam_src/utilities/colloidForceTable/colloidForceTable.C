/*---------------------------------------------------------------------------*\
Application
    colloidForceTable

Description
    Tabulate the DLVO (and hydrophobic, physics.md, Hydrophobic force) forces
    and energies of a case's constant/particleProperties `colloidal` dictionary
    (physics.md, Colloidal forces at a wall) against surface separation h, with
    the solver's own code (colloidalForces): the models' sphere-plate forces and
    energies, the force the particles feel (cutoff and force limit applied) and,
    given a second diameter, the sphere-sphere forces (physics.md, Sphere-sphere
    forces).  Values are written with 17 significant digits, so a double
    survives the round trip exactly.

    Input, system/forceTableDict (or -dict <file>); options override it:
    \verbatim
        diameter    1e-6;                   // particle diameter d [m]
        h           (1e-10 1e-9 1e-8);      // separations [m], each > 0
        diameter2   2e-6;                   // optional: sphere-sphere columns
        output      "postProcessing/colloidForceTable/forceTable.dat";
    \endverbatim

    Output columns (whitespace separated, header lines start with #):
        h F_vdw F_edl F_total V_vdw V_edl V_total F_hyd V_hyd
        [Fss_vdw Fss_edl Fss_hyd]
    F_vdw, F_edl, F_hyd, V_*: the models at h (no cutoff, no limit; the
    hydrophobic ones 0 for `hydrophobic none`); V_total their sum; F_total: the
    force the cloud applies (0 unless 0 < h < cutoff*d, |F| <= forceLimit);
    Fss_*: sphere-sphere forces of diameters d and diameter2 (both with
    zetaParticle).  Forces [N] positive repulsive, energies [J].

Usage
    colloidForceTable [-case dir] [-dict file] [-diameter d] [-diameter2 d2]
        [-h '(h1 h2 ...)'] [-output file]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "colloidalForces.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Tabulate the colloidal (DLVO) forces and energies of"
        " constant/particleProperties against separation"
    );
    argList::noParallel();
    argList::addOption
    (
        "dict",
        "file",
        "Read this dictionary instead of system/forceTableDict"
    );
    argList::addOption("diameter", "d", "Particle diameter [m]");
    argList::addOption
    (
        "diameter2",
        "d",
        "Second sphere's diameter [m]: add sphere-sphere columns"
    );
    argList::addOption("h", "list", "Separations [m], e.g. '(1e-9 1e-8)'");
    argList::addOption("output", "file", "Output file (relative to case)");

    #include "setRootCase.H"
    #include "createTime.H"

    const IOdictionary particleProperties
    (
        IOobject
        (
            "particleProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    // As colloidCloud: an absent `colloidal` dictionary means no force
    const colloidalForces forces
    (
        particleProperties.subOrEmptyDict("colloidal")
    );

    const IOdictionary tableDict
    (
        IOobject::selectIO
        (
            IOobject
            (
                "forceTableDict",
                runTime.system(),
                runTime,
                args.found("dict")
              ? IOobject::MUST_READ
              : IOobject::READ_IF_PRESENT,
                IOobject::NO_WRITE
            ),
            args.get<fileName>("dict", "")
        )
    );

    scalar d = 0;
    if (!args.readIfPresent("diameter", d))
    {
        d = tableDict.get<scalar>("diameter");
    }
    scalar d2 = 0;
    const bool sphereSphere =
        args.readIfPresent("diameter2", d2)
     || tableDict.readIfPresent("diameter2", d2);
    scalarList h;
    if (!args.readListIfPresent("h", h))
    {
        h = tableDict.get<scalarList>("h");
    }
    fileName output
    (
        "postProcessing"/fileName("colloidForceTable")/"forceTable.dat"
    );
    if (!args.readIfPresent("output", output))
    {
        tableDict.readIfPresent("output", output);
    }
    if (!output.isAbsolute())
    {
        output = runTime.path()/output;
    }

    if (!(d > 0) || (sphereSphere && !(d2 > 0)))
    {
        FatalIOErrorInFunction(tableDict)
            << "diameter and diameter2 must be > 0 [m]; got " << d
            << ", " << d2 << exit(FatalIOError);
    }
    for (const scalar hi : h)
    {
        if (!(hi > 0) || !std::isfinite(hi))
        {
            FatalIOErrorInFunction(tableDict)
                << "every separation h must be finite and > 0 [m]; got "
                << hi << exit(FatalIOError);
        }
    }

    const scalar a = d/2;
    const scalar a2 = d2/2;
    const vanDerWaalsModel& vdw = forces.vanDerWaals();
    const doubleLayerModel& edl = forces.doubleLayer();
    const hydrophobicModel& hyd = forces.hydrophobic();

    mkDir(output.path());
    OFstream os(output);
    os.precision(17);

    os  << "# colloidForceTable: vanDerWaals " << vdw.type()
        << ", doubleLayer " << edl.type()
        << ", hydrophobic " << hyd.type() << nl
        << "# diameter " << d;
    if (sphereSphere)
    {
        os  << ", diameter2 " << d2;
    }
    os  << ", cutoff " << forces.cutoffDiameters()
        << " diameters, forceLimit " << forces.forceLimit() << " N" << nl
        << "# h F_vdw F_edl F_total V_vdw V_edl V_total F_hyd V_hyd";
    if (sphereSphere)
    {
        os  << " Fss_vdw Fss_edl Fss_hyd";
    }
    os  << nl;

    for (const scalar hi : h)
    {
        os  << hi
            << ' ' << vdw.force(hi, a)
            << ' ' << edl.force(hi, a)
            << ' ' << forces.force(hi, a)
            << ' ' << vdw.energy(hi, a)
            << ' ' << edl.energy(hi, a)
            << ' ' << vdw.energy(hi, a) + edl.energy(hi, a) + hyd.energy(hi, a)
            << ' ' << hyd.force(hi, a)
            << ' ' << hyd.energy(hi, a);
        if (sphereSphere)
        {
            os  << ' ' << vdw.forceSphereSphere(hi, a, a2)
                << ' ' << edl.forceSphereSphere(hi, a, a2)
                << ' ' << hyd.forceSphereSphere(hi, a, a2);
        }
        os  << nl;
    }

    Info<< "Wrote " << h.size() << " separations (vanDerWaals "
        << vdw.type() << ", doubleLayer " << edl.type() << ") to "
        << output << nl << "End" << nl << endl;

    return 0;
}
