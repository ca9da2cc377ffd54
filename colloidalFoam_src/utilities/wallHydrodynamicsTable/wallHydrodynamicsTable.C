/*---------------------------------------------------------------------------*\
Application
    wallHydrodynamicsTable

Description
    Tabulate the hydrodynamic wall corrections of a case's
    constant/particleProperties `wallHydrodynamics` dictionary
    against the gap ratio x = h/a, with the solver's own code
    (wallHydrodynamicsModel): lambdaPerp, lambdaPar, the shear-flow force
    factor f* and d lambdaPerp/dx, without the cutoff (the models
    themselves).  17 significant digits, so doubles survive the round trip.

    Output columns (header lines start with #):
        x lambda_perp lambda_par f_shear dlambda_perp

Usage
    wallHydrodynamicsTable [-case dir] -x '(x1 x2 ...)' [-output file]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "wallHydrodynamicsModel.H"
#include "selectModel.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Tabulate the hydrodynamic wall corrections of"
        " constant/particleProperties against h/a"
    );
    argList::noParallel();
    argList::addOption("x", "list", "Gap ratios h/a > 0, e.g. '(0.01 1 100)'");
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
    const autoPtr<wallHydrodynamicsModel> model
    (
        selectModel<wallHydrodynamicsModel>
        (
            particleProperties.subOrEmptyDict("wallHydrodynamics"),
            "model",
            "wallHydrodynamics model"
        )
    );

    const scalarList x(args.getList<scalar>("x"));
    fileName output
    (
        "postProcessing"/fileName("wallHydrodynamicsTable")/"table.dat"
    );
    args.readIfPresent("output", output);
    if (!output.isAbsolute())
    {
        output = runTime.path()/output;
    }

    for (const scalar xi : x)
    {
        if (!(xi > 0) || !std::isfinite(xi))
        {
            FatalErrorInFunction
                << "every gap ratio x = h/a must be finite and > 0; got "
                << xi << exit(FatalError);
        }
    }

    mkDir(output.path());
    OFstream os(output);
    os.precision(17);
    os  << "# wallHydrodynamicsTable: model " << model->type() << nl
        << "# x lambda_perp lambda_par f_shear dlambda_perp" << nl;
    for (const scalar xi : x)
    {
        os  << xi
            << ' ' << model->lambdaPerp(xi)
            << ' ' << model->lambdaPar(xi)
            << ' ' << model->shearFactor(xi)
            << ' ' << model->lambdaPerpDerivative(xi) << nl;
    }

    Info<< "Wrote " << x.size() << " gap ratios (model " << model->type()
        << ") to " << output << nl << "End" << nl << endl;

    return 0;
}
