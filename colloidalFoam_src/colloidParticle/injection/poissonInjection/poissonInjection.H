/*---------------------------------------------------------------------------*\
Class
    Foam::injectionModels::poisson

Description
    Poisson arrivals at a rate per second (physics.md, Injection): the count
    over a time step is Poisson(rate * the overlap of [t0, t0 + dt] with [start,
    end]), so the injection rate does not depend on dt.

    Keys: rate [1/s], and those of injectionModel.

SourceFiles
    poissonInjection.C

\*---------------------------------------------------------------------------*/

#ifndef poissonInjection_H
#define poissonInjection_H

#include "injectionModel.H"

namespace Foam
{
namespace injectionModels
{

class poisson
:
    public injectionModel
{
    // Private Data

        //- Particles per second
        const scalar rate_;

public:

    TypeName("poisson");

    explicit poisson(const dictionary& dict);

    label count(const scalar t0, const scalar dt, Random& rnd)
        const override;
};

} // End namespace injectionModels
} // End namespace Foam

#endif
