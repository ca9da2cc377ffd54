#include "Czarnecki.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace vanDerWaalsModels
{
    defineTypeNameAndDebug(Czarnecki, 0);
    addToRunTimeSelectionTable(vanDerWaalsModel, Czarnecki, dictionary);
}
}


Foam::vanDerWaalsModels::Czarnecki::Czarnecki(const dictionary& dict)
:
    vanDerWaalsModel(dict),
    A_(dict.get<scalar>("hamaker")),
    c1_(0),
    c2_(0),
    c3_(0)
{
    using constant::mathematical::pi;

    const scalar lambda = wavelength(dict);
    if (!(lambda > 0) || !std::isfinite(A_))
    {
        FatalIOErrorInFunction(dict)
            << "need a finite hamaker [J] and wavelength > 0 [m]; got "
            << A_ << ", " << lambda << exit(FatalIOError);
    }

    c1_ = 2.45*lambda/(60*pi);
    c2_ = 2.17*std::pow(lambda, 2)/(720*std::pow(pi, 2));
    c3_ = 0.59*std::pow(lambda, 3)/(5040*std::pow(pi, 3));
}


Foam::scalar Foam::vanDerWaalsModels::Czarnecki::force
(
    const scalar h,
    const scalar a
) const
{
    // -dV/dh of Eq. 4.26, i.e. Eq. 4.27 over common denominators
    const scalar s = h + 2*a;
    const scalar a3 = std::pow(a, 3);
    const scalar g1 = 16*a3*(h + a)/(std::pow(h, 3)*std::pow(s, 3));
    const scalar g2 =
        16*a3*(5*(h*h) + 10*a*h + 6*(a*a))/(std::pow(h, 4)*std::pow(s, 4));
    const scalar g3 =
        48*a3*(h + a)*(5*(h*h) + 10*a*h + 8*(a*a))
       /(std::pow(h, 5)*std::pow(s, 5));

    return -A_*(c1_*g1 - c2_*g2 + c3_*g3);
}


Foam::scalar Foam::vanDerWaalsModels::Czarnecki::energy
(
    const scalar h,
    const scalar a
) const
{
    // Eq. 4.26 over common denominators
    const scalar s = h + 2*a;
    const scalar a3 = std::pow(a, 3);
    const scalar f1 = -4*a3/((h*h)*(s*s));
    const scalar f2 = -16*a3*(h + a)/(std::pow(h, 3)*std::pow(s, 3));
    const scalar f3 =
        -8*a3*(5*(h*h) + 10*a*h + 6*(a*a))/(std::pow(h, 4)*std::pow(s, 4));

    return A_*(c1_*f1 - c2_*f2 + c3_*f3);
}


Foam::scalar Foam::vanDerWaalsModels::Czarnecki::forceSphereSphere
(
    const scalar,
    const scalar,
    const scalar
) const
{
    FatalErrorInFunction
        << "vanDerWaals Czarnecki (Eq. 4.26) is a sphere-half-space form"
        << " with no sphere-sphere counterpart; for particle-particle"
        << " forces choose Gregory or SchenkelKitchener" << nl
        << exit(FatalError);

    return 0;
}
