/*---------------------------------------------------------------------------*\
Class
    Foam::wallHydrodynamicsModel

Description
    Run-time selectable hydrodynamic wall corrections of the drag,
    the `wallHydrodynamics` dictionary of constant/particleProperties:
    \verbatim
        wallHydrodynamics
        {
            model   Brenner;    // none | Brenner
            cutoff  100;        // corrections for h/a < cutoff (default 100)
            minGap  1e-10;      // [m] the gap is taken >= minGap (default 0.1 nm)
            drift   true;       // Brownian drift dD_perp/dz (default true)
        }
    \endverbatim
    lambda = F/(6 pi mu a U) of a sphere at gap h over a plane wall, as a
    function of x = h/a: lambdaPerp for motion normal to the wall,
    lambdaPar parallel to it, and the force factor fShear of a sphere held
    in a wall shear flow (F = 6 pi mu a f* U_f).  The particle update uses
    them as a drag tensor in the frame of the nearest wall (colloidParticle):
    normal Dc lambdaPerp (u_f,n - u_n), tangential Dc (f* u_f,t - lambdaPar
    u_t), and the Brownian diffusivities D_inf/lambda with the drift
    dD_perp/dz.  Outside the cutoff every factor is 1.

SourceFiles
    wallHydrodynamicsModel.C

\*---------------------------------------------------------------------------*/

#ifndef wallHydrodynamicsModel_H
#define wallHydrodynamicsModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class wallHydrodynamicsModel
{
    // Private Data

        //- Corrections apply for h/a < cutoff
        const scalar cutoff_;

        //- Smallest gap used [m] (lambdaPerp ~ a/h diverges at contact)
        const scalar minGap_;

        //- Brownian drift term on (off only to show that it is needed)
        const bool drift_;


public:

    //- The corrections at one gap
    struct corrections
    {
        //- Normal drag factor lambdaPerp
        scalar perp = 1;
        //- Tangential drag factor lambdaPar
        scalar par = 1;
        //- Shear-flow force factor f*
        scalar shear = 1;
        //- d lambdaPerp/d(h/a)
        scalar dPerp = 0;
    };


    //- Runtime type information
    TypeName("wallHydrodynamicsModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        wallHydrodynamicsModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    // Constructors

        explicit wallHydrodynamicsModel(const dictionary& dict);

    virtual ~wallHydrodynamicsModel() = default;


    // Member Functions

        //- False for `none`
        virtual bool active() const { return true; }

        scalar cutoff() const { return cutoff_; }
        scalar minGap() const { return minGap_; }
        bool drift() const { return drift_; }

        //- lambdaPerp(x), x = h/a > 0
        virtual scalar lambdaPerp(const scalar x) const = 0;

        //- d lambdaPerp/dx
        virtual scalar lambdaPerpDerivative(const scalar x) const = 0;

        //- lambdaPar(x)
        virtual scalar lambdaPar(const scalar x) const = 0;

        //- f*(x), x >= 0
        virtual scalar shearFactor(const scalar x) const = 0;

        //- The corrections a sphere of radius a feels at gap h [m]: the
        //  model's for h/a < cutoff (h taken >= minGap), else none
        corrections at(const scalar h, const scalar a) const;
};

} // End namespace Foam

#endif
