/*---------------------------------------------------------------------------*\
Class
    Foam::injectionModels::perStep

Description
    The thesis's per-step injection (physics.md, Injection): every time step
    that starts in [start, end) injects N particles, N = max(0, floor(X + u))
    with X ~ normal(countMean, countVariance) and u uniform in [0, 1)
    (stochastic rounding: E[N] = countMean unless the clip at 0 bites, i.e.
    unless countMean < ~3 sqrt(countVariance)).  The rate per second is
    countMean/dt, so it depends on the time step.

    Keys: countMean, countVariance, and those of injectionModel.

SourceFiles
    perStepInjection.C

\*---------------------------------------------------------------------------*/

#ifndef perStepInjection_H
#define perStepInjection_H

#include "injectionModel.H"

namespace Foam
{
namespace injectionModels
{

class perStep
:
    public injectionModel
{
    // Private Data

        const scalar countMean_;
        const scalar countVariance_;

public:

    TypeName("perStep");

    explicit perStep(const dictionary& dict);

    label count(const scalar t0, const scalar dt, Random& rnd)
        const override;
};

} // End namespace injectionModels
} // End namespace Foam

#endif
