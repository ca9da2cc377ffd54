/*---------------------------------------------------------------------------*\
Class
    Foam::vanDerWaalsModels::Gregory

Description
    Retarded Van der Waals interaction of Gregory (1981), b = 5.32
    (`vanDerWaals Gregory;`, physics.md, Van der Waals):
        sphere-plate energy  Eq. 4.19 (a2 -> inf)
            V = -A a/(6 h) [1 - (b h/lambda) ln(1 + lambda/(b h))]
        sphere-plate force   Eq. 4.21
            F = -A a/(6 h^2) / (1 + b h/lambda)
        sphere-sphere force  Eq. 4.20: a -> a1 a2/(a1 + a2) (physics.md,
        Sphere-sphere forces).
    A near-field model (h < lambda/pi, h << a).

    Keys of the `colloidal` dictionary: hamaker [J], wavelength [m]
    (default 1e-7).

SourceFiles
    Gregory.C

\*---------------------------------------------------------------------------*/

#ifndef vanDerWaalsModels_Gregory_H
#define vanDerWaalsModels_Gregory_H

#include "vanDerWaalsModel.H"

namespace Foam
{
namespace vanDerWaalsModels
{

class Gregory
:
    public vanDerWaalsModel
{
    // Private Data

        //- Hamaker constant A [J]
        const scalar A_;

        //- Retardation wavelength lambda [m]
        const scalar lambda_;


public:

    //- Retardation constant b of Eqs. 4.19-4.21
    static constexpr scalar b = 5.32;

    //- Runtime type information
    TypeName("Gregory");

    // Constructors

        //- Read hamaker and wavelength from the colloidal dictionary
        explicit Gregory(const dictionary& dict);


    // Member Functions

        //- Sphere-plate force [N], Eq. 4.21
        scalar force(const scalar h, const scalar a) const override;

        //- Sphere-plate energy [J], Eq. 4.19
        scalar energy(const scalar h, const scalar a) const override;

        //- Sphere-sphere force [N], Eq. 4.20 (reduced radius)
        scalar forceSphereSphere
        (
            const scalar h,
            const scalar a1,
            const scalar a2
        ) const override;
};

} // End namespace vanDerWaalsModels
} // End namespace Foam

#endif
