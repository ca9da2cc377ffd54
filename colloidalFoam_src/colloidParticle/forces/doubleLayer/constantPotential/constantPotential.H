/*---------------------------------------------------------------------------*\
Class
    Foam::doubleLayerModels::constantPotential

Description
    Electric double-layer force at constant surface potential, linear
    Poisson-Boltzmann (Gregory 1975) with Derjaguin's approximation
    (`doubleLayer constantPotential;`, physics.md, Electric double layer), x =
    kappa h:
        sphere-plate force   Eq. 4.35 -> 4.36
            F = 2 pi a (n kT/kappa) [(yp^2 + yw^2)(1 - coth x) + 2 yp yw/sinh x]
        sphere-sphere force  Eq. 4.34 with the "- 1" after coth restored
            (physics.md, Sphere-sphere forces): a -> a1 a2/(a1 + a2), yw -> yp.
    The energy is the Derjaguin integral V = int_h^inf F dh'
    (Hogg-Healy-Fuerstenau 1966), so F = -dV/dh exactly:
        V = 2 pi a (n kT/kappa^2)
            [(yp^2 + yw^2) ln(1 - e^-2x) + 2 yp yw ln((1 + e^-x)/(1 - e^-x))]
    Same exponential forms as constantCharge, of which it is the sign flip
    of the (yp^2 + yw^2) term.

SourceFiles
    constantPotential.C

\*---------------------------------------------------------------------------*/

#ifndef doubleLayerModels_constantPotential_H
#define doubleLayerModels_constantPotential_H

#include "constantCharge.H"

namespace Foam
{
namespace doubleLayerModels
{

class constantPotential
:
    public constantCharge
{
public:

    //- Runtime type information
    TypeName("constantPotential");

    // Constructors

        //- Read the electrolyte from the colloidal dictionary
        explicit constantPotential(const dictionary& dict);
};

} // End namespace doubleLayerModels
} // End namespace Foam

#endif
