#include "poissonInjection.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace injectionModels
{
    defineTypeNameAndDebug(poisson, 0);
    addToRunTimeSelectionTable(injectionModel, poisson, dictionary);
}
}


Foam::injectionModels::poisson::poisson(const dictionary& dict)
:
    injectionModel(dict),
    rate_(dict.get<scalar>("rate"))
{
    if (rate_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "injection rate " << rate_ << " in " << dict.name()
            << ": need >= 0" << exit(FatalIOError);
    }
    readSupplyLayer(dict);
}


Foam::label Foam::injectionModels::poisson::count
(
    const scalar t0,
    const scalar dt,
    Random& rnd
) const
{
    const scalar overlap = min(t0 + dt, end_) - max(t0, start_);
    // Supply layer: the box's particles that land in the layer, a thinned
    // Poisson process of rate rate*supplyFraction
    return
        overlap > 0 ? samplePoisson(rate_*supplyFraction_*overlap, rnd) : 0;
}
