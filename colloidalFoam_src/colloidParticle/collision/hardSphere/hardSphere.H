/*---------------------------------------------------------------------------*\
Class
    Foam::collisionModels::hardSphere

Description
    Elastic hard-sphere collisions with an isotropically random
    post-collision direction (physics.md, Particle collisions; the thesis's Eqs.
    4.63-4.73, after Bird's DSMC).  Two particles collide when their centres are
    closer than (d1 + d2)/2 and they approach, (u1 - u2).(x1 - x2) < 0
    (physics.md, Particle collisions).  The relative velocity keeps its
    magnitude and takes the direction cos(theta) = 2 r1 - 1, phi = 2 pi r2
    (4.63-4.64); the centre of mass velocity is kept (4.68-4.73), so momentum
    and kinetic energy are conserved to round-off.

    Overlapping pairs come from pairNeighbours (the grid search of
    collisionPairs, O(N), and in parallel the other processors' particles
    within reach: pairs straddling a processor boundary collide)
    and are collided in order of the global ids (origProc, origId) of the
    pair, each after re-testing the approach with the velocities left by
    the collisions before it.  Each collision draws its direction from its
    own generator, seeded by the pair's global ids, the time step and the
    case's seed (colloidCloud::pairRandom): a pair collides alike in a
    serial and a parallel run, and a cross pair alike on both processors,
    each keeping its own particle's new velocity.  Adsorbed particles are
    part of the wall and take no part.

    Limitations: a particle in several collisions in one step takes them in
    the order of the global ids; a processor sees the collisions of its own
    particles only, so when a particle of another processor also collides
    with a third particle out of this processor's sight (a chain across a
    boundary in one step) the two processors may continue from different
    velocities.  Particles injected during a run take their ids from the
    processor that injects them: their collisions depend on the
    decomposition.  Positions are not mapped across cyclic patches: no
    collisions across them.

    \verbatim
    collision
    {
        model       hardSphere;
        pairSearch  cells;      // cells (default, the grid search) | bruteForce
    }
    \endverbatim

SourceFiles
    hardSphere.C

\*---------------------------------------------------------------------------*/

#ifndef hardSphere_H
#define hardSphere_H

#include "collisionModel.H"
#include "pairNeighbours.H"

namespace Foam
{

namespace collisionModels
{

class hardSphere
:
    public collisionModel
{
    // Private Data

        //- Test every pair instead of the grid search
        const bool bruteForce_;

        //- The particles and pairs of a step (buffers kept between steps)
        mutable pairNeighbours neighbours_;


public:

    TypeName("hardSphere");

    hardSphere(const dictionary& dict, const polyMesh& mesh);


    // Member Functions

        label collide(colloidCloud& cloud) const override;

        pairNeighbours* movedNotes() const override { return &neighbours_; }

        //- Collide two particles of diameters d1, d2 (Eqs. 4.63-4.73): new
        //  velocities U1, U2 with the same centre-of-mass velocity and
        //  relative speed, the direction drawn from rnd
        static void collidePair
        (
            const scalar d1,
            const scalar d2,
            vector& U1,
            vector& U2,
            Random& rnd
        );
};

} // End namespace collisionModels
} // End namespace Foam

#endif
