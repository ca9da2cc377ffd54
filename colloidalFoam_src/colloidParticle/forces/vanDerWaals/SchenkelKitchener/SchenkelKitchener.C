#include "SchenkelKitchener.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace vanDerWaalsModels
{
    defineTypeNameAndDebug(SchenkelKitchener, 0);
    addToRunTimeSelectionTable
    (
        vanDerWaalsModel,
        SchenkelKitchener,
        dictionary
    );
}
}

constexpr Foam::scalar Foam::vanDerWaalsModels::SchenkelKitchener::cWall;
constexpr Foam::scalar Foam::vanDerWaalsModels::SchenkelKitchener::cSphere;


Foam::vanDerWaalsModels::SchenkelKitchener::SchenkelKitchener
(
    const dictionary& dict
)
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


Foam::scalar Foam::vanDerWaalsModels::SchenkelKitchener::forceC
(
    const scalar h,
    const scalar a,
    const scalar c
) const
{
    const scalar p = c*h/lambda_;
    return -A_*a/(6*(h*h))*(1 + 2*p)/((1 + p)*(1 + p));
}


Foam::scalar Foam::vanDerWaalsModels::SchenkelKitchener::force
(
    const scalar h,
    const scalar a
) const
{
    return forceC(h, a, cWall);
}


Foam::scalar Foam::vanDerWaalsModels::SchenkelKitchener::energy
(
    const scalar h,
    const scalar a
) const
{
    return -A_*a/(6*h)/(1 + cWall*h/lambda_);
}


Foam::scalar Foam::vanDerWaalsModels::SchenkelKitchener::forceSphereSphere
(
    const scalar h,
    const scalar a1,
    const scalar a2
) const
{
    return forceC(h, a1*a2/(a1 + a2), cSphere);
}
