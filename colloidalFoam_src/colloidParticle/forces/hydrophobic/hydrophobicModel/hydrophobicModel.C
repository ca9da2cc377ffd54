#include "hydrophobicModel.H"

namespace Foam
{
    defineTypeNameAndDebug(hydrophobicModel, 0);
    defineRunTimeSelectionTable(hydrophobicModel, dictionary);
}



Foam::scalar Foam::hydrophobicModel::readFinite
(
    const dictionary& dict,
    const word& key
)
{
    const scalar value = dict.get<scalar>(key);
    if (!std::isfinite(value))
    {
        FatalIOErrorInFunction(dict)
            << "hydrophobic " << dict.get<word>("hydrophobic") << ": " << key
            << " must be finite; got " << value << exit(FatalIOError);
    }
    return value;
}


Foam::scalar Foam::hydrophobicModel::readLength
(
    const dictionary& dict,
    const word& key
)
{
    const scalar value = dict.get<scalar>(key);
    if (!(value > 0) || !std::isfinite(value))
    {
        FatalIOErrorInFunction(dict)
            << "hydrophobic " << dict.get<word>("hydrophobic") << ": " << key
            << " is a decay length, must be finite and > 0 [m]; got " << value
            << exit(FatalIOError);
    }
    return value;
}
