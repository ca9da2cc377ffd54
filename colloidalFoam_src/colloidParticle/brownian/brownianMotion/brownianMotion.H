/*---------------------------------------------------------------------------*\
Class
    Foam::brownianMotion

Description
    Brownian motion of the colloidal spheres (physics.md, Brownian motion), the
    `brownian` dictionary of constant/particleProperties:
    \verbatim
        brownian { active true; T 298.15; }
    \endverbatim

    The random force of fluctuation-dissipation for the update's drag,
        F_B = sqrt(2 k_B T zeta/tau) xi,  xi ~ N(0, I),  zeta = m Dc,
    per direction zeta lambda near a wall (wallHydrodynamics), is drawn at
    the start of each sub-step (length tau) and given to the velocity as
    the kick tau F_B/(m (1 + tau Dc)) it produces with implicit drag
    (colloidParticle::brownianKick), spent over all of the sub-step across
    face crossings and processor transfers, then relaxed by the drag over
    the sub-step.  A kick moves the sphere by F_B tau/zeta in all, so
    <dx^2> = 2 (k_B T/zeta) tau = 2 D tau per axis for any tau, however the
    step is cut: D is the Stokes-Einstein k_B T/(3 pi mu d) in the
    overdamped limit (dt >> tau_p, every kick spent within its sub-step)
    and in the inertial one (dt << tau_p, where the velocity relaxes over
    many steps to <u^2> = k_B T/m, the Ornstein-Uhlenbeck process the
    scheme converges to).

    Random numbers: one splitMixRandom per particle and sub-step, seeded
    from a hash of `seed`, the time-step index, the particle's
    (origProc, origId) and its sub-step in the step (colloidCloud): a run
    is reproducible, independent of the decomposition and of the particle
    order, and a resumed run draws what the uninterrupted one would.

SourceFiles
    brownianMotion.C

\*---------------------------------------------------------------------------*/

#ifndef brownianMotion_H
#define brownianMotion_H

#include "dictionary.H"
#include "splitMixRandom.H"
#include "vector.H"

namespace Foam
{

class brownianMotion
{
    // Private Data

        //- Brownian motion on
        const bool active_;

        //- Thermal energy k_B T [J]
        const scalar kT_;

        //- Brownian-bridge capture at an absorbing wall (`bridge`,
        //  default false; colloidParticle::bridgeCaptures)
        const bool bridge_;


public:

    //- Boltzmann constant [J/K] (CODATA 2018, exact)
    static constexpr scalar kBoltzmann = 1.380649e-23;


    // Constructors

        //- Construct from the `brownian` dictionary (empty: off); T
        //  defaults to Tdefault (the `colloidal` T)
        brownianMotion(const dictionary& dict, const scalar Tdefault);


    // Member Functions

        bool active() const { return active_; }

        //- Thermal energy k_B T [J]
        scalar kT() const { return kT_; }

        //- Test each near-wall sub-step for a wall contact between its
        //  ends (the Brownian bridge)
        bool bridge() const { return active_ && bridge_; }

        //- Random force [N] over a sub-step dt for drag zeta [kg/s]: normal
        //  to the wall (unit n, zero vector if none) zeta lambdaPerp,
        //  tangential zeta lambdaPar
        vector force
        (
            splitMixRandom& rnd,
            const scalar zeta,
            const scalar dt,
            const vector& n,
            const scalar lambdaPerp,
            const scalar lambdaPar
        ) const;
};

} // End namespace Foam

#endif
