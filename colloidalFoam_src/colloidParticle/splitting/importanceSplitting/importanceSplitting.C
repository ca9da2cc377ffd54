#include "importanceSplitting.H"

#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::importanceSplitting::importanceSplitting(const dictionary& dict)
:
    active_(dict.getOrDefault<bool>("active", false)),
    outer_(dict.getOrDefault<scalar>("outer", 5e-9)),
    inner_(dict.getOrDefault<scalar>("inner", 2e-9)),
    levels_(dict.getOrDefault<label>("levels", 4)),
    factor_(dict.getOrDefault<label>("factor", 4))
{
    if
    (
        active_
     && !(outer_ > 0 && inner_ > 0 && inner_ <= outer_ && levels_ >= 1
       && factor_ >= 2 && (levels_ > 1 || inner_ == outer_))
    )
    {
        FatalIOErrorInFunction(dict)
            << "need 0 < inner <= outer [m], levels >= 1 (inner = outer with"
            << " one level) and factor >= 2; got outer " << outer_
            << ", inner " << inner_ << ", levels " << levels_ << ", factor "
            << factor_ << exit(FatalIOError);
    }
    if (active_ && std::pow(scalar(factor_), scalar(levels_)) > 1e9)
    {
        FatalIOErrorInFunction(dict)
            << "factor^levels = " << factor_ << "^" << levels_
            << " copies of one particle: need at most 1e9"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::importanceSplitting::level(const scalar h) const
{
    // Level separations outer - i (outer - inner)/(levels - 1), i < levels
    if (!(h < outer_))
    {
        return 0;
    }
    if (levels_ == 1 || h < inner_)
    {
        return levels_;
    }
    const scalar spacing = (outer_ - inner_)/(levels_ - 1);
    return min(levels_, 1 + label(std::floor((outer_ - h)/spacing)));
}


Foam::scalar Foam::importanceSplitting::gain(const label m) const
{
    return std::pow(scalar(factor_), scalar(m));
}


// ************************************************************************* //
