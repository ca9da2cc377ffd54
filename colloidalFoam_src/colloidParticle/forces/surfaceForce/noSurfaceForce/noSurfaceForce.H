/*---------------------------------------------------------------------------*\
Class
    Foam::noSurfaceForce

Description
    The `none` model of a surface-force family (`vanDerWaals none;`,
    `doubleLayer none;`, `hydrophobic none;`, the default of each): no force.
    Family is vanDerWaalsModel, doubleLayerModel or hydrophobicModel; the
    instances are vanDerWaalsModels::none, doubleLayerModels::none and
    hydrophobicModels::none (noSurfaceForce.C).

SourceFiles
    noSurfaceForce.C

\*---------------------------------------------------------------------------*/

#ifndef noSurfaceForce_H
#define noSurfaceForce_H

#include "dictionary.H"
#include "typeInfo.H"

namespace Foam
{

template<class Family>
class noSurfaceForce
:
    public Family
{
public:

    TypeName("none");

    explicit noSurfaceForce(const dictionary& dict) : Family(dict) {}

    bool active() const override { return false; }

    scalar force(const scalar, const scalar) const override { return 0; }

    scalar energy(const scalar, const scalar) const override { return 0; }

    scalar forceSphereSphere(const scalar, const scalar, const scalar)
        const override
    {
        return 0;
    }
};

} // End namespace Foam

#endif
