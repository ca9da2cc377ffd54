/*---------------------------------------------------------------------------*\
Class
    Foam::vanDerWaalsModels::SchenkelKitchener

Description
    Retarded Van der Waals interaction of Schenkel and Kitchener (1960)
    (`vanDerWaals SchenkelKitchener;`, physics.md, Van der Waals; Sphere-sphere
    forces), with p = c h/lambda:
        energy  V = -A a/(6 h) / (1 + p)
        force   F = -dV/dh = -A a/(6 h^2) (1 + 2 p)/(1 + p)^2
    Sphere-plate (Eq. 4.25, wall part): c = 14, radius a.
    Sphere-sphere (Eq. 4.23): c = 11.12, reduced radius a1 a2/(a1 + a2).
    A near-field model (h < lambda/pi, h << a).

    Keys of the `colloidal` dictionary: hamaker [J], wavelength [m]
    (default 1e-7).

SourceFiles
    SchenkelKitchener.C

\*---------------------------------------------------------------------------*/

#ifndef vanDerWaalsModels_SchenkelKitchener_H
#define vanDerWaalsModels_SchenkelKitchener_H

#include "vanDerWaalsModel.H"

namespace Foam
{
namespace vanDerWaalsModels
{

class SchenkelKitchener
:
    public vanDerWaalsModel
{
    // Private Data

        //- Hamaker constant A [J]
        const scalar A_;

        //- Retardation wavelength lambda [m]
        const scalar lambda_;


    // Private Member Functions

        //- The force for constant c and (effective) radius a
        scalar forceC(const scalar h, const scalar a, const scalar c) const;


public:

    //- Constant c of the sphere-plate form, Eq. 4.25
    static constexpr scalar cWall = 14.0;

    //- Constant c of the sphere-sphere form, Eq. 4.23
    static constexpr scalar cSphere = 11.12;

    //- Runtime type information
    TypeName("SchenkelKitchener");

    // Constructors

        //- Read hamaker and wavelength from the colloidal dictionary
        explicit SchenkelKitchener(const dictionary& dict);


    // Member Functions

        //- Sphere-plate force [N], Eq. 4.25
        scalar force(const scalar h, const scalar a) const override;

        //- Sphere-plate energy [J], Eq. 4.25
        scalar energy(const scalar h, const scalar a) const override;

        //- Sphere-sphere force [N], Eq. 4.23 (c = 11.12, reduced radius)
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
