/*---------------------------------------------------------------------------*\
Function
    Foam::selectModel

Description
    The one run-time selection of the library's model families (Van der
    Waals, double layer, hydrophobic, wall hydrodynamics, collision,
    injection): the model named by `keyword` in dict (default none), built
    by the constructor that Base's `dictionary` selection table holds for
    that name.  An unknown name is a FatalIOError

        Unknown <what> type <name>
        Valid <what> types : <the table's names>

    (what: the family as the user knows it, e.g. "vanDerWaals" or
    "collision model").

    Usage: selectModel<collisionModel>(dict, "model", "collision model", mesh)

\*---------------------------------------------------------------------------*/

#ifndef selectModel_H
#define selectModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "error.H"

namespace Foam
{

template<class Base, class... Args>
autoPtr<Base> selectModel
(
    const dictionary& dict,
    const word& keyword,
    const word& what,
    Args&&... args
)
{
    const word modelType(dict.getOrDefault<word>(keyword, "none"));

    auto cstrIter = Base::dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            what,
            modelType,
            *Base::dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<Base>(cstrIter()(dict, std::forward<Args>(args)...));
}

} // End namespace Foam

#endif
