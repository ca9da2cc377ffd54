/*---------------------------------------------------------------------------*\
Class
    Foam::importanceSplitting

Description
    Multilevel splitting with Russian roulette near a wall (physics.md,
    Importance splitting): rare captures across an energy barrier made
    frequent without changing the mean of any weighted count.  The
    `splitting` dictionary of constant/particleProperties:

    \verbatim
        splitting
        {
            active  true;
            outer   6e-9;   // separation of the first level [m]
            inner   2e-9;   // separation of the last level [m]
            levels  4;      // levels evenly spaced in h from outer to inner
            factor  4;      // copies per level gained
        }
    \endverbatim

    A mobile particle's level is the number of level separations its
    surface-to-wall gap h is below, taken at the end of each of its
    sub-steps (colloidParticle::split), between two Brownian kicks.
    A particle that rose by m levels is split into factor^m copies, each
    with weight w/factor^m; one that fell by m levels survives with
    probability factor^-m and weight w factor^m, and is removed otherwise.
    Every rule keeps the expected weight of each copy's future, so weighted
    deposition counts are unbiased; copies of one injected particle share
    its (origProc, origId), their ancestor, and their counts are correlated
    (the error of a weighted count sums the squared weights per ancestor).
    Copies join the cloud after its particle loop and then continue the
    time step from where they were made (colloidCloud::moveCopies).  Serial
    runs only: a copy would otherwise have to follow its parent to another
    processor in the middle of the step.
    Each copy draws its own random numbers: a branch number, mixed into the
    Brownian seeds, tells it from its siblings (0: an original particle,
    whose draws are those of a run without splitting).

SourceFiles
    importanceSplitting.C

\*---------------------------------------------------------------------------*/

#ifndef importanceSplitting_H
#define importanceSplitting_H

#include "dictionary.H"
#include "scalar.H"
#include "label.H"

namespace Foam
{

class importanceSplitting
{
    // Private Data

        const bool active_;

        //- Separations of the first and the last level [m]
        const scalar outer_;
        const scalar inner_;

        //- Number of levels
        const label levels_;

        //- Copies per level gained
        const label factor_;


public:

    // Constructors

        //- Construct from the `splitting` dictionary (empty: off)
        explicit importanceSplitting(const dictionary& dict);


    // Member Functions

        bool active() const { return active_; }
        scalar outer() const { return outer_; }
        scalar inner() const { return inner_; }
        label levels() const { return levels_; }
        label factor() const { return factor_; }

        //- The level of a gap h: how many level separations it is below
        label level(const scalar h) const;

        //- factor^m
        scalar gain(const label m) const;
};

} // End namespace Foam

#endif
