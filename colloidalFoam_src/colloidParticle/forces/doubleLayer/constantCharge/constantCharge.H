/*---------------------------------------------------------------------------*\
Class
    Foam::doubleLayerModels::constantCharge

Description
    Electric double-layer force at constant surface charge, linear
    Poisson-Boltzmann (Gregory 1975) with Derjaguin's approximation
    (`doubleLayer constantCharge;`, physics.md, Electric double layer), x =
    kappa h:
        sphere-plate force   Eq. 4.28 -> 4.33
            F = 2 pi a (n kT/kappa) [(yp^2 + yw^2)(coth x - 1) + 2 yp yw/sinh x]
        sphere-sphere force  Eq. 4.32: a -> a1 a2/(a1 + a2), yw -> yp.
    The energy is the Derjaguin integral V = int_h^inf F dh'
    (Wiese-Healy 1970), so F = -dV/dh exactly:
        V = 2 pi a (n kT/kappa^2)
            [-(yp^2 + yw^2) ln(1 - e^-2x) + 2 yp yw ln((1 + e^-x)/(1 - e^-x))]
    Hyperbolic functions in exponential form (physics.md, Electric double
    layer): 1/sinh x = 2e^-x/(1 - e^-2x), coth x - 1 = 2e^-2x/(1 - e^-2x), so
    nothing overflows for kappa h of thousands.

    constantPotential (Eq. 4.36) differs only in the sign of the
    (yp^2 + yw^2) term and derives from this class.

    Keys of the `colloidal` dictionary: see doubleLayerModel::electrolyte.

SourceFiles
    constantCharge.C

\*---------------------------------------------------------------------------*/

#ifndef doubleLayerModels_constantCharge_H
#define doubleLayerModels_constantCharge_H

#include "doubleLayerModel.H"

namespace Foam
{
namespace doubleLayerModels
{

class constantCharge
:
    public doubleLayerModel
{
    // Private Data

        //- Electrolyte and reduced surface potentials
        const electrolyte el_;

        //- n k_B T [J/m^3]
        const scalar nkT_;

        //- +1 for constant charge, -1 for constant potential
        const scalar sign_;


    // Private Member Functions

        //- F/(2 pi a n kT/kappa) at x = kappa h for potentials y1, y2
        scalar forceBracket
        (
            const scalar x,
            const scalar y1,
            const scalar y2
        ) const;


protected:

    // Protected Constructors

        //- Construct with the sign of the (y1^2 + y2^2) term
        constantCharge(const dictionary& dict, const scalar sign);


public:

    //- Runtime type information
    TypeName("constantCharge");

    // Constructors

        //- Read the electrolyte from the colloidal dictionary
        explicit constantCharge(const dictionary& dict);


    // Member Functions

        //- The Debye length 1/kappa [m] (physics.md, Electric double layer)
        scalar decayLength() const override { return 1/el_.kappa; }

        //- Sphere-plate force [N]
        scalar force(const scalar h, const scalar a) const override;

        //- Sphere-plate energy [J], the Derjaguin integral of force()
        scalar energy(const scalar h, const scalar a) const override;

        //- Sphere-sphere force [N] of two particles (zetaParticle both)
        scalar forceSphereSphere
        (
            const scalar h,
            const scalar a1,
            const scalar a2
        ) const override;
};

} // End namespace doubleLayerModels
} // End namespace Foam

#endif
