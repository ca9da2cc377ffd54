/*---------------------------------------------------------------------------*\
Class
    Foam::collisionPairs

Description
    Candidate pairs of spheres: the overlapping pairs, centres closer than
    (d_i + d_j)/2 -- hard-sphere collisions (physics.md, Particle collisions) --
    or, with each diameter inflated by the cutoff, the pairs within the cutoff
    of the particle-particle forces (physics.md, Sphere-sphere forces).

    The grid search bins the centres in a uniform grid whose bins
    are at least the largest diameter wide, so an overlapping pair lies in
    the same or in adjacent bins.  The bin keys are radix-sorted (a row of
    bins along x is contiguous), and each particle is tested against its
    own bin and the 13 bins of the forward half of its neighbourhood,
    found by cursors that only move forward: O(N) per call, whatever the
    mesh.  Where there are fewer particles than rows of bins, two scans of
    key ranges holding those 14 bins (and a few extra particles, tested
    too) replace the five exact ones.  Brute force tests every pair.  Both
    return the same sorted list.  Buffers are kept between calls (no
    allocation per step once warm).

    It pairs the spheres it is given: pairNeighbours gives it this
    processor's particles and, in parallel, copies of the other
    processors' within reach, so pairs straddling a processor boundary are
    found.  Positions are not mapped across cyclic
    patches: two particles overlapping across a cyclic patch are not paired
    (they are once both are on the same side).

SourceFiles
    collisionPairs.C

\*---------------------------------------------------------------------------*/

#ifndef collisionPairs_H
#define collisionPairs_H

#include "polyMesh.H"
#include "labelPair.H"
#include "DynamicList.H"
#include <cstdint>
#include <vector>

namespace Foam
{

class collisionPairs
{
    // Private Data

        //- Sorted bin keys and the particle of each, with scratch space
        mutable std::vector<std::uint64_t> keys_, keysTmp_;
        mutable std::vector<label> order_, orderTmp_;
        mutable std::vector<label> counts_;

        //- Centres and diameters in key order (the scans read them in
        //  sequence, not one cache miss per neighbour)
        mutable std::vector<point> xSorted_;
        mutable std::vector<scalar> dSorted_;


    // Private Member Functions

        //- Sort keys_ (and order_ with them) by key, radix sort
        void sortKeys(const std::uint64_t maxKey) const;


public:

    // Constructors

        explicit collisionPairs(const polyMesh&) {}


    // Member Functions

        //- The pairs (i, j), i < j, of spheres with centres x and
        //  diameters d whose centres are closer than (d_i + d_j)/2, sorted.
        //  bruteForce tests all pairs; otherwise the grid search is used.
        void overlapping
        (
            const UList<point>& x,
            const scalarUList& d,
            const bool bruteForce,
            DynamicList<labelPair>& pairs
        ) const;
};

} // End namespace Foam

#endif
