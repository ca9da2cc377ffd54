/*---------------------------------------------------------------------------*\
Class
    Foam::wallHydrodynamicsModels::Brenner

Description
    Closed forms of the exact sphere-wall solutions (`model Brenner;`), the
    twins of pycolloid.physics (wall_drag_normal, wall_drag_normal_derivative,
    wall_drag_parallel, wall_shear_force_factor; same constants, same order of
    operations), with x = h/a:
        lambdaPerp = 1/x + (1/5) ln(1 + 1/x)
                     + (C0 + c1 x + c2 x^2 + c3 x^3)/(1 + d1 x + d2 x^2 + c3 x^3)
    a fit to Brenner's (1961) series with the lubrication limit a/h
    - (1/5) ln(h/a) + 0.97128 (Cox & Brenner 1967) and 1 + (9/8) a/z far
    away: within 2.6e-5 of the series for 1e-3 <= h/a <= 1e3;
        lambdaPar = (8/15) ln(1 + 1/x)
                    + (0.9543 + e1 x + e2 x^2 + e3 x^3)/(1 + g1 x + g2 x^2 + e3 x^3)
    fitted to O'Neill's (1964) exact solution as tabulated by Goldman, Cox
    & Brenner (1967, Part I), Faxen's 1 + (9/16) a/z far away (2.8e-4);
        f* = 1 + (9/16) r + 0.3084 r^2 - 0.2565 r^3 + s4 r^4,  r = a/(h + a)
    the force on a sphere held in a wall shear flow (GCB 1967, Part II),
    1.7005 at contact.

SourceFiles
    Brenner.C

\*---------------------------------------------------------------------------*/

#ifndef wallHydrodynamicsModels_Brenner_H
#define wallHydrodynamicsModels_Brenner_H

#include "wallHydrodynamicsModel.H"

namespace Foam
{
namespace wallHydrodynamicsModels
{

class Brenner
:
    public wallHydrodynamicsModel
{
public:

    // Constants of the closed forms (pycolloid.physics _PERP_*, _PAR_*,
    // _SHEAR_*); the derived ones are computed as there

        static constexpr scalar perpC0 = 0.97128;
        static constexpr scalar perpC1 = 7.298;
        static constexpr scalar perpC2 = 4.440;
        static constexpr scalar perpC3 = 1.129;
        static constexpr scalar perpD1 = 7.369;
        //- d2 = c2 + (3/40) c3: lambdaPerp -> 1 + (9/8)/x for x -> inf
        static constexpr scalar perpD2 = perpC2 + 0.075*perpC3;

        static constexpr scalar parC0 = 0.9543;
        static constexpr scalar parE1 = 12.127;
        static constexpr scalar parE2 = 5.5086;
        static constexpr scalar parE3 = 11.613;
        static constexpr scalar parG1 = 12.020;
        //- g2 = e2 - (7/240) e3: lambdaPar -> 1 + (9/16)/x (Faxen)
        static constexpr scalar parG2 = parE2 - 7.0/240.0*parE3;

        static constexpr scalar shearS2 = 0.3084;
        static constexpr scalar shearS3 = -0.2565;
        //- s4 puts f*(contact) = 1.7005 exactly
        static constexpr scalar shearS4 =
            1.7005 - 1.0 - 9.0/16.0 - shearS2 - shearS3;


    TypeName("Brenner");

    explicit Brenner(const dictionary& dict)
    :
        wallHydrodynamicsModel(dict)
    {}

    scalar lambdaPerp(const scalar x) const override;
    scalar lambdaPerpDerivative(const scalar x) const override;
    scalar lambdaPar(const scalar x) const override;
    scalar shearFactor(const scalar x) const override;
};

} // End namespace wallHydrodynamicsModels
} // End namespace Foam

#endif
