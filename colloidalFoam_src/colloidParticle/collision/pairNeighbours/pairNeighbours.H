/*---------------------------------------------------------------------------*\
Class
    Foam::pairNeighbours

Description
    The particles a pair computation sees, and their pairs: hard-sphere
    collisions (physics.md, Particle collisions) and particle-particle colloidal
    forces (physics.md, Sphere-sphere forces).

    gather() takes this processor's particles (all, or the mobile ones
    only) with their centres, diameters, velocities and global ids
    (origProc, origId).  In a parallel run every processor
    then sends every other one copies of its particles inside that
    processor's mesh bounding box grown by the pair reach (the largest
    search diameter of any processor), so a pair straddling a processor
    boundary is seen by both processors.  The pairs are local x (local +
    received), found by collisionPairs on search diameters (1 + inflate) d
    (centres closer than (1 + inflate)(d_i + d_j)/2), each ordered by
    global id, id(i) < id(j), and sorted by (id(i), id(j)): the same order
    on every processor and in a serial run, whatever the particle order.

    For a cross pair both processors compute the same result from the same
    data and each applies it to its own particle only (see hardSphere and
    colloidCloud::pairForces).

    Limitations: positions are not mapped across cyclic patches (two
    particles near opposite sides of a cyclic pair are not paired); the
    bounding-box test sends more copies than needed for decompositions
    whose processor boxes overlap much (scotch), never fewer.

SourceFiles
    pairNeighbours.C

\*---------------------------------------------------------------------------*/

#ifndef pairNeighbours_H
#define pairNeighbours_H

#include "collisionPairs.H"
#include "barycentric.H"
#include "boundBox.H"
#include <cstdint>

namespace Foam
{

class colloidCloud;
class colloidParticle;

class pairNeighbours
{
    // Private Data

        const polyMesh& mesh_;

        const collisionPairs search_;

        //- This processor's particles taking part
        DynamicList<colloidParticle*> local_;

        //- Centres and diameters: the local particles first, then the
        //  copies received from other processors
        DynamicList<point> x_;
        DynamicList<scalar> d_;

        //- Velocities and global ids of the received copies (a local
        //  particle's are read from it: only pairs need them, and a copy
        //  of every particle's, written back after, cost two passes over
        //  the cloud per step)
        DynamicList<vector> remoteU_;
        DynamicList<label> remoteOrigProc_;
        DynamicList<label> remoteOrigId_;

        //- The pairs, ordered and sorted by global ids
        DynamicList<labelPair> pairs_;

        //- Every processor's mesh bounding box (static mesh: found once)
        List<boundBox> boxes_;

        //- Scratch: search diameters, a particle's place in its tet
        DynamicList<scalar> searchD_;
        struct tet
        {
            barycentric coordinates;
            label cell;
            label face;
            label pt;
        };
        DynamicList<tet> tets_;

        //- Time step whose moved particles are being noted (noteMoved),
        //  and how many (the mobile ones are in local_, d_, tets_)
        label notedStep_;
        label nNoted_;


    // Private Member Functions

        //- The centres of the particles of tets_ (particle::position())
        void centres();

        //- Take a local particle part (what the search reads of it)
        inline void append(const colloidParticle& p);

        //- Append the other processors' particles within reach of this
        //  processor's mesh bounding box
        void exchange(const scalar reach);


public:

    //- Debug switch: check the centres against particle::position()
    ClassName("pairNeighbours");


    // Constructors

        explicit pairNeighbours(const polyMesh& mesh);


    // Member Functions

        //- Gather the cloud's particles (mobileOnly: not the adsorbed
        //  ones), in parallel those of other processors within reach, and
        //  the pairs whose centres are closer than (1 + inflate)(d_i+d_j)/2
        //  (bruteForce: test every pair instead of the grid search)
        void gather
        (
            colloidCloud& cloud,
            const bool mobileOnly,
            const scalar inflate,
            const bool bruteForce
        );

        //- Start noting the particles as they end their move in time step
        //  stepi: a gather (mobileOnly) right after the cloud's move then
        //  takes what it reads of them from the notes, written while each
        //  particle was in the cache, instead of a pass over the cloud
        void startNotes(const label stepi);

        //- Note a particle that ended its move on this processor
        inline void noteMoved(const colloidParticle& p);

        //- The pairs (i, j): at least one local, id(i) < id(j), sorted
        const DynamicList<labelPair>& pairs() const { return pairs_; }

        //- Number of local particles: indices below it are this
        //  processor's, local(i)
        label nLocal() const { return local_.size(); }
        bool isLocal(const label i) const { return i < local_.size(); }
        colloidParticle& local(const label i) const { return *local_[i]; }

        const point& x(const label i) const { return x_[i]; }
        scalar d(const label i) const { return d_[i]; }

        //- Velocity: the local particle's own (a change is the particle's),
        //  or the received copy's
        inline vector& U(const label i);

        //- Global id: origProc in the high, origId in the low 32 bits
        inline std::uint64_t id(const label i) const;
};

} // End namespace Foam

#include "colloidParticle.H"

inline void Foam::pairNeighbours::append(const colloidParticle& p)
{
    local_.append(const_cast<colloidParticle*>(&p));
    d_.append(p.d());
    tets_.append(tet{p.coordinates(), p.cell(), p.tetFace(), p.tetPt()});
}


inline void Foam::pairNeighbours::noteMoved(const colloidParticle& p)
{
    ++nNoted_;
    if (!p.adsorbed())
    {
        append(p);
    }
}


inline Foam::vector& Foam::pairNeighbours::U(const label i)
{
    const label n = local_.size();
    return i < n ? local_[i]->U() : remoteU_[i - n];
}


inline std::uint64_t Foam::pairNeighbours::id(const label i) const
{
    const label n = local_.size();
    const label proc = i < n ? local_[i]->origProc() : remoteOrigProc_[i - n];
    const label id = i < n ? local_[i]->origId() : remoteOrigId_[i - n];
    return
        (std::uint64_t(std::uint32_t(proc)) << 32)
      | std::uint64_t(std::uint32_t(id));
}

#endif
