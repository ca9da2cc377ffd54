/*---------------------------------------------------------------------------*\
Class
    Foam::vanDerWaalsModels::Czarnecki

Description
    Retarded Van der Waals interaction of a sphere and a half-space after
    Czarnecki (`vanDerWaals Czarnecki;`, physics.md, Van der Waals): energy Eq.
    4.26 and force -dV/dh Eq. 4.27, with the coefficients
    c1 = 2.45 lambda/(60 pi), c2 = 2.17 lambda^2/(720 pi^2),
    c3 = 0.59 lambda^3/(5040 pi^3).  Each bracket of 4.26/4.27 is a
    difference of near-equal terms for h >> a; it is evaluated over a common
    denominator, e.g. (h - a)/h^2 - (h + 3a)/(h + 2a)^2 = -4a^3/(h^2 (h+2a)^2),
    exactly as pycolloid.physics does.  Valid for h > lambda/(4 pi).

    Eq. 4.26 is a sphere-half-space result with no sphere-sphere
    counterpart: forceSphereSphere() is a fatal error (as in
    pycolloid.physics).

    Keys of the `colloidal` dictionary: hamaker [J], wavelength [m]
    (default 1e-7).

SourceFiles
    Czarnecki.C

\*---------------------------------------------------------------------------*/

#ifndef vanDerWaalsModels_Czarnecki_H
#define vanDerWaalsModels_Czarnecki_H

#include "vanDerWaalsModel.H"

namespace Foam
{
namespace vanDerWaalsModels
{

class Czarnecki
:
    public vanDerWaalsModel
{
    // Private Data

        //- Hamaker constant A [J]
        const scalar A_;

        //- Coefficients c1, c2, c3 of Eq. 4.26 [m, m^2, m^3]
        scalar c1_;
        scalar c2_;
        scalar c3_;


public:

    //- Runtime type information
    TypeName("Czarnecki");

    // Constructors

        //- Read hamaker and wavelength from the colloidal dictionary
        explicit Czarnecki(const dictionary& dict);


    // Member Functions

        //- Sphere-half-space force [N], Eq. 4.27
        scalar force(const scalar h, const scalar a) const override;

        //- Sphere-half-space energy [J], Eq. 4.26
        scalar energy(const scalar h, const scalar a) const override;

        bool hasSphereSphere() const override { return false; }

        //- No sphere-sphere form: FatalError naming the usable models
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
