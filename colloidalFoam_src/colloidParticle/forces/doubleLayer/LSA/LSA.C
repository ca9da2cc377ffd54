#include "LSA.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace doubleLayerModels
{
    defineTypeNameAndDebug(LSA, 0);
    addToRunTimeSelectionTable(doubleLayerModel, LSA, dictionary);
}
}


Foam::doubleLayerModels::LSA::LSA(const dictionary& dict)
:
    doubleLayerModel(dict),
    el_(dict),
    nkT_(el_.n*el_.kT),
    gammaWall_(64*std::tanh(el_.yParticle/4)*std::tanh(el_.yWall/4)),
    gammaPair_(64*std::tanh(el_.yParticle/4)*std::tanh(el_.yParticle/4))
{}


Foam::scalar Foam::doubleLayerModels::LSA::force
(
    const scalar h,
    const scalar a
) const
{
    using constant::mathematical::pi;
    const scalar bracket =
        gammaWall_*std::exp(-el_.kappa*h);
    return 2*pi*a*nkT_/el_.kappa*bracket;
}


Foam::scalar Foam::doubleLayerModels::LSA::energy
(
    const scalar h,
    const scalar a
) const
{
    using constant::mathematical::pi;
    const scalar bracket =
        gammaWall_*std::exp(-el_.kappa*h);
    return 2*pi*a*nkT_/(el_.kappa*el_.kappa)*bracket;
}


Foam::scalar Foam::doubleLayerModels::LSA::forceSphereSphere
(
    const scalar h,
    const scalar a1,
    const scalar a2
) const
{
    using constant::mathematical::pi;
    const scalar a = a1*a2/(a1 + a2);
    const scalar bracket =
        gammaPair_*std::exp(-el_.kappa*h);
    return 2*pi*a*nkT_/el_.kappa*bracket;
}
