#include "Gregory.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace vanDerWaalsModels
{
    defineTypeNameAndDebug(Gregory, 0);
    addToRunTimeSelectionTable(vanDerWaalsModel, Gregory, dictionary);
}
}

constexpr Foam::scalar Foam::vanDerWaalsModels::Gregory::b;


namespace
{
    //- 1 - ln(1 + u)/u without cancellation for small u (bracket of 4.19).
    //  Same evaluation as pycolloid.physics: for u < 0.1 the series
    //  sum_{k>=2} (-1)^k u^(k-1)/k, 20 terms (1e-17 at u = 0.1).
    Foam::scalar oneMinusLog1pRatio(const Foam::scalar u)
    {
        if (u < 0.1)
        {
            Foam::scalar acc = 0;
            for (int k = 21; k > 1; --k)
            {
                acc = acc*u + (k % 2 == 0 ? 1.0 : -1.0)/k;
            }
            return acc*u;
        }
        return 1 - std::log1p(u)/u;
    }
}


Foam::vanDerWaalsModels::Gregory::Gregory(const dictionary& dict)
:
    vanDerWaalsModel(dict),
    A_(dict.get<scalar>("hamaker")),
    lambda_(wavelength(dict))
{
    if (!(lambda_ > 0) || !std::isfinite(A_))
    {
        FatalIOErrorInFunction(dict)
            << "need a finite hamaker [J] and wavelength > 0 [m]; got "
            << A_ << ", " << lambda_ << exit(FatalIOError);
    }
}


Foam::scalar Foam::vanDerWaalsModels::Gregory::force
(
    const scalar h,
    const scalar a
) const
{
    return -A_*a/(6*(h*h))/(1 + b*h/lambda_);
}


Foam::scalar Foam::vanDerWaalsModels::Gregory::energy
(
    const scalar h,
    const scalar a
) const
{
    return -A_*a/(6*h)*oneMinusLog1pRatio(lambda_/(b*h));
}


Foam::scalar Foam::vanDerWaalsModels::Gregory::forceSphereSphere
(
    const scalar h,
    const scalar a1,
    const scalar a2
) const
{
    return force(h, a1*a2/(a1 + a2));
}
