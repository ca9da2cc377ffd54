/*---------------------------------------------------------------------------*\
Class
    Foam::particleAccounting

Description
    Particle accounting of a cloud over the whole history of a case.  The
    identity

        initial + injected + split = inDomain + exited + culled

    holds at all times, where inDomain counts every particle of the cloud,
    adsorbed ones included (they stay in the domain, immobile), and initial
    is the cloud the case started with; split counts the copies importance
    splitting made and culled the ones its roulette removed (physics.md,
    Importance splitting; both 0 without it).  check() raises a FatalError when it
    fails; the cloud checks it every time step and every write.

    The totals are written with each time to
    <time>/uniform/lagrangian/<cloud>/particleAccounting and read back when
    a run resumes (startFrom latestTime), so they survive restarts.

SourceFiles
    particleAccounting.C

\*---------------------------------------------------------------------------*/

#ifndef particleAccounting_H
#define particleAccounting_H

#include "polyMesh.H"
#include "FixedList.H"

namespace Foam
{

class particleAccounting
{
    // Private Data

        const polyMesh& mesh_;

        const word cloudName_;

        //- Totals of the runs before this one (all processors)
        label initial_;
        label injectedBefore_;
        label exitedBefore_;
        label collisionsBefore_;
        label splitBefore_;
        label culledBefore_;

        //- This run: injected on all processors (the same on each)
        label injected_;

        //- This run, this processor
        label exitedLocal_;
        label collisionsLocal_;
        label splitLocal_;
        label culledLocal_;

        //- All processors, as of the last update()
        label inDomain_;
        label adsorbed_;
        label exited_;
        label collisions_;
        label split_;
        label culled_;


    // Private Member Functions

        //- The accounting file of a time
        IOobject io(const word& timeName, IOobject::readOption r) const;


public:

    // Constructors

        //- Construct with zero counts; start() reads them
        particleAccounting(const polyMesh& mesh, const word& cloudName);


    // Member Functions

        //- Once the start time's particles are read (nParticles, nAdsorbed
        //  of them on this processor): read the totals written with them,
        //  or, when there are none, start a case with these particles as
        //  its initial cloud
        void start(const label nParticles, const label nAdsorbed);

        // Counting

            //- nGlobal particles injected on all processors
            void countInjected(const label nGlobal) { injected_ += nGlobal; }

            //- One particle left through an open boundary of this processor
            void countExited() { ++exitedLocal_; }

            //- Collisions on this processor
            void countCollisions(const label n) { collisionsLocal_ += n; }

            //- Copies made and removed by importance splitting on this
            //  processor
            void countSplit(const label split, const label culled)
            {
                splitLocal_ += split;
                culledLocal_ += culled;
            }

            //- Gather the totals of all processors from this processor's
            //  particle and adsorbed-particle counts
            void update(const label nParticles, const label nAdsorbed);

            //- This processor's counts to be summed over the processors
            //  (update() in two halves, for one reduction with others)
            static constexpr label nSums = 6;
            FixedList<scalar, nSums> localSums
            (
                const label nParticles,
                const label nAdsorbed
            ) const;

            //- Take the totals from those sums over all processors
            void setSums(const scalar* sums);

        // Totals (all processors, as of the last update)

            label initial() const { return initial_; }
            label injected() const { return injectedBefore_ + injected_; }
            label inDomain() const { return inDomain_; }
            label exited() const { return exited_; }
            label adsorbed() const { return adsorbed_; }
            label collisions() const { return collisions_; }
            label split() const { return split_; }
            label culled() const { return culled_; }

        //- FatalError unless initial + injected + split
        //  = inDomain + exited + culled
        void check(const word& when) const;

        //- Write the totals for the current time
        void write() const;
};

} // End namespace Foam

#endif
