/*---------------------------------------------------------------------------*\
Class
    Foam::doubleLayerModels::LSA

Description
    Electric double-layer force in the linear superposition approximation
    (`doubleLayer LSA;`, physics.md, Electric double layer), gamma = tanh(y/4),
    x = kappa h:
        sphere-plate force   Eq. 4.37 -> 4.38
            F = 128 pi a gamma_p gamma_w (n kT/kappa) e^-x
        energy (its Derjaguin integral, F = -dV/dh)
            V = 128 pi a gamma_p gamma_w (n kT/kappa^2) e^-x
        sphere-sphere force  Eq. 4.38: a -> a1 a2/(a1 + a2), gamma_w -> gamma_p.

    Keys of the `colloidal` dictionary: see doubleLayerModel::electrolyte.

SourceFiles
    LSA.C

\*---------------------------------------------------------------------------*/

#ifndef doubleLayerModels_LSA_H
#define doubleLayerModels_LSA_H

#include "doubleLayerModel.H"

namespace Foam
{
namespace doubleLayerModels
{

class LSA
:
    public doubleLayerModel
{
    // Private Data

        //- Electrolyte and reduced surface potentials
        const electrolyte el_;

        //- n k_B T [J/m^3]
        const scalar nkT_;

        //- 64 gamma_p gamma_w and 64 gamma_p^2, gamma = tanh(y/4) (Eq.
        //  4.38): constant, computed once
        const scalar gammaWall_;
        const scalar gammaPair_;


public:

    //- Runtime type information
    TypeName("LSA");

    // Constructors

        //- Read the electrolyte from the colloidal dictionary
        explicit LSA(const dictionary& dict);


    // Member Functions

        //- The Debye length 1/kappa [m] (physics.md, Electric double layer)
        scalar decayLength() const override { return 1/el_.kappa; }

        //- Sphere-plate force [N], Eq. 4.38
        scalar force(const scalar h, const scalar a) const override;

        //- Sphere-plate energy [J]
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
