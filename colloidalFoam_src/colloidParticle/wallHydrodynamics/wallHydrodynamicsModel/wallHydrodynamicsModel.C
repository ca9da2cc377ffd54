#include "wallHydrodynamicsModel.H"

namespace Foam
{
    defineTypeNameAndDebug(wallHydrodynamicsModel, 0);
    defineRunTimeSelectionTable(wallHydrodynamicsModel, dictionary);
}


Foam::wallHydrodynamicsModel::wallHydrodynamicsModel(const dictionary& dict)
:
    cutoff_(dict.getOrDefault<scalar>("cutoff", 100)),
    minGap_(dict.getOrDefault<scalar>("minGap", 1e-10)),
    drift_(dict.getOrDefault<bool>("drift", true))
{
    if (!(cutoff_ > 0) || !(minGap_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "need cutoff > 0 [h/a] and minGap > 0 [m]; got cutoff "
            << cutoff_ << ", minGap " << minGap_ << exit(FatalIOError);
    }
}



Foam::wallHydrodynamicsModel::corrections
Foam::wallHydrodynamicsModel::at(const scalar h, const scalar a) const
{
    corrections c;
    const scalar x = max(h, minGap_)/a;
    if (active() && x < cutoff_)
    {
        c.perp = lambdaPerp(x);
        c.par = lambdaPar(x);
        c.shear = shearFactor(x);
        c.dPerp = lambdaPerpDerivative(x);
    }
    return c;
}
