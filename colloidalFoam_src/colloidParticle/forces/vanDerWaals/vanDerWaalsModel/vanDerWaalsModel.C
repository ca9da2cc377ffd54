#include "vanDerWaalsModel.H"

namespace Foam
{
    defineTypeNameAndDebug(vanDerWaalsModel, 0);
    defineRunTimeSelectionTable(vanDerWaalsModel, dictionary);
}

