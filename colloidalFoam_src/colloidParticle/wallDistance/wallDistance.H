/*---------------------------------------------------------------------------*\
Class
    Foam::wallDistance

Description
    Nearest wall point and surface contact for colloidal particles.

    The separation h of physics.md, Nearest wall is the distance from the
    particle centre to the nearest point of any wall face, minus the radius.
    nearest() returns that point exactly (the triangle fan of
    face::nearestPoint); contact() returns the fraction of a displacement after
    which the particle surface touches a wall plane (physics.md, Wall
    collisions: collisions at the surface, not the centre).

    The wall faces of all processors are gathered on every processor at
    construction, so a particle near a processor boundary finds its nearest
    wall even where that wall belongs to the neighbour: h, the colloidal
    force and the adsorption patch do not depend on the decomposition.

    Search.  Every query carries a reach: the centre-to-wall
    distance beyond which the caller needs nothing (the colloidal cutoff,
    the adsorption threshold; for contact the radius plus the displacement).
    Each mesh cell holds the wall faces within some reach of its bounding
    box, found with an octree over the wall faces for every cell at the
    first query (x1.5 its reach) and widened when a query needs more; a particle queries only its cell's list, so a
    cell far from every wall has an empty list and its particles do no wall
    work.  On the list, a face is tested exactly only when a cheap lower
    bound of its distance (its bounding box, and the slab holding its
    triangle fan) does not exclude it; on a flat wall (the list's faces
    planar and coplanar to round-off) the face holding the foot of the centre
    clear of its edges decides alone (no other face of the plane can then
    be as near): the cell's own face, or on a wall side split into several
    faces the one of them whose box holds the foot.  Reaches beyond twice the cell's
    diagonal and the physics reach (a displacement of several cells per
    step) go to the octree for that query alone.  Ties are broken by the
    lowest face index, so every result is bit-identical to the brute-force
    search over all faces, kept as `wallSearch bruteForce;` in
    particleProperties (default `cells`) for tests.

SourceFiles
    wallDistance.C

\*---------------------------------------------------------------------------*/

#ifndef wallDistance_H
#define wallDistance_H

#include "polyMesh.H"
#include "particle.H"
#include "PrimitivePatch.H"
#include "indexedOctree.H"
#include "treeDataPrimitivePatch.H"

namespace Foam
{

class wallDistance
{
public:

    //- The gathered wall faces as a patch (for the octree)
    typedef PrimitivePatch<face, List, pointField, point> facePatch;

    typedef indexedOctree<treeDataPrimitivePatch<facePatch>> faceTree;

    //- Nearest wall point of a particle centre
    struct nearestWall
    {
        //- True when a wall is within the reach of the query
        bool found = false;
        //- Centre-to-wall distance [m] (GREAT when not found)
        scalar distance = GREAT;
        //- Nearest point on the wall
        point nearest = Zero;
        //- Unit vector from the nearest wall point to the centre (into the fluid)
        vector direction = Zero;
        //- Index of the wall patch holding the nearest point (-1 if none)
        label patch = -1;
    };


private:

    //- What the lower bounds of a face's distance need
    struct faceBound
    {
        //- Apex of the triangle fan (face::centre)
        point centre;
        //- Outward unit normal
        vector normal;
        //- Bounding box
        point lo, hi;
        //- Half-thickness of the slab |(x - centre).normal| <= tol that
        //  holds the fan (zero for a planar face, up to round-off)
        scalar tol;
        //- Round-off allowance of the bounds [m]
        scalar slack;
        //- Flat to round-off: where the foot of a point on its plane lies
        //  inside it, that foot is its nearest point
        bool planar;
    };


    //- The candidate faces of a cell
    struct cellList
    {
        //- Reach the list covers from anywhere in the cell (-1: not built)
        scalar reach = -1;
        //- A slab lo <= x.normal <= hi holding every candidate's fan (one
        //  plane when the cell's walls are coplanar): a single test
        //  excludes them all for a point further than the reach
        vector normal = Zero;
        scalar lo = 0;
        scalar hi = 0;
        //- True when every candidate's normal is exactly normal: a
        //  displacement with (d & normal) <= 0 approaches none of them
        bool oneNormal = false;
        //- True when the candidates are planar polygons of one plane (a
        //  flat wall; their normals alike to round-off): see
        //  nearestOnFlatWall
        bool flat = false;
        //- Spread of the candidates' points along normal (round-off for a
        //  flat wall) and the largest round-off allowance of their bounds
        scalar thickness = 0;
        scalar slack = 0;
        //- The faces, nearest to the cell centre first
        labelList faces;
    };


    // Private Data

        const polyMesh& mesh_;

        //- Test every wall face (for checking the cell search)
        const bool bruteForce_;

        //- Points of the wall faces (all processors)
        pointField points_;

        //- Wall faces (all processors), addressing points_
        faceList wallFaces_;

        //- Outward unit normals of those faces
        vectorField wallNormals_;

        //- Patch index of each of those faces (the non-processor patches
        //  are numbered alike on every processor)
        labelList wallPatches_;

        //- Bounds of each face
        List<faceBound> bounds_;

        //- The faces as a patch, and the octree over them
        autoPtr<facePatch> patch_;
        autoPtr<faceTree> tree_;

        //- Candidate faces of each cell (built for every cell at the first
        //  query, widened when a query needs more)
        mutable List<cellList> cells_;

        //- Compact copy of the reach of each cell's list (rounded down),
        //  negative for an empty list, 0 before the first use: most
        //  queries read only this
        mutable List<float> cellReach_;

        //- The list of the cells with no wall within reach
        const cellList emptyList_;

        //- Largest reach asked of nearest() so far (the physics' reach)
        mutable scalar physicsReach_;

        //- Whether the first query has built every cell's list
        mutable bool allBuilt_;

        //- Least reach of a list (expectReach)
        scalar expectedReach_;

        //- Statistics: queries answered by the octree, lists built
        mutable label nTreeQueries_;
        mutable label nListsBuilt_;


    // Private Member Functions

        //- Precompute the bounds and build the octree
        void prepare();

        //- Whether the foot of p on the plane of face f (unit normal n)
        //  lies inside it, and (clearanceSqr > 0) further than
        //  sqrt(clearanceSqr) from the line of every edge
        inline bool footInside
        (
            const face& f,
            const vector& n,
            const point& p,
            const scalar clearanceSqr = 0
        ) const;

        //- Exact distance and nearest point of face i: the foot on its
        //  plane when that is inside a planar face, else the arithmetic of
        //  face::nearestPoint with the fan apex precomputed
        inline scalar faceDistance
        (
            const label i,
            const point& p,
            point& nearest
        ) const;

        //- Square of a lower bound of the distance from p to face i
        inline scalar lowerBoundSqr(const label i, const point& p) const;

        //- The candidates of celli covering reach from any point of the
        //  cell, or nullptr when reach is too large for a cell list
        inline const cellList* cellCandidates
        (
            const label celli,
            const scalar reach
        ) const;

        //- Build the list of every cell not yet built, at reach
        void buildAllCandidates(const scalar reach) const;

        //- Build or widen the list of celli (see cellCandidates)
        const cellList* buildCandidates
        (
            const label celli,
            const scalar reach
        ) const;

        //- True when p is further than reach from all of the list's faces
        //  (by its slab)
        static inline bool excluded
        (
            const cellList& list,
            const point& p,
            const scalar reach
        );

        //- The faces whose bounding boxes meet the box around p (octree)
        labelList treeCandidates(const point& p, const scalar reach) const;

        //- The faces that a sphere of radius a moving from p by the
        //  displacement can touch: those meeting the segment's box grown by a
        labelList sweptCandidates
        (
            const point& p,
            const scalar a,
            const vector& displacement
        ) const;

        //- The nearest wall of a flat wall's list, decided by the face
        //  holding the foot of p alone (the first whose bounding box holds
        //  it): true (and result set) when the foot lies inside that face
        //  so far from its edges that every other coplanar face is further
        //  than round-off can hide; false when the whole list must be
        //  searched
        bool nearestOnFlatWall
        (
            const cellList& list,
            const point& p,
            const scalar reach,
            nearestWall& result
        ) const;

        //- Nearest wall within reach over a list of face indices
        nearestWall nearestIn
        (
            const labelUList& faces,
            const point& p,
            const scalar reach
        ) const;

        //- Contact over a list of face indices (see contact())
        bool contactIn
        (
            const labelUList& faces,
            const point& p,
            const scalar a,
            const vector& displacement,
            const scalar reach,
            scalar& lambda,
            vector& nw
        ) const;

        //- Fill in the direction of a found result
        static void setDirection(nearestWall& result, const point& p);


public:

    // Constructors

        //- Collect the faces of every wallPolyPatch of the mesh; search
        //  with cell lists
        explicit wallDistance(const polyMesh& mesh);

        //- As above; the search is chosen by the optional `wallSearch`
        //  keyword of dict (particleProperties): cells (default) or
        //  bruteForce
        wallDistance(const polyMesh& mesh, const dictionary& dict);


    // Member Functions

        //- Number of wall faces searched
        label nWallFaces() const { return wallFaces_.size(); }

        //- True when every face is tested (wallSearch bruteForce)
        bool bruteForce() const { return bruteForce_; }

        //- Queries answered by the octree instead of a cell list
        label nTreeQueries() const { return nTreeQueries_; }

        //- Cell lists built (or widened) so far
        label nListsBuilt() const { return nListsBuilt_; }

        //- Build the cell lists for queries of reach up to r (the caller's
        //  estimate, e.g. from its particles' sizes and speeds) at least:
        //  lists widened one query at a time cost a search each
        void expectReach(const scalar r);

        //- Nearest wall point to p within a centre distance reach (found is
        //  false, distance GREAT, when no wall is that close).  celli, the
        //  cell holding p, selects the candidates; -1 searches the octree.
        nearestWall nearest
        (
            const point& p,
            const label celli,
            const scalar reach
        ) const;

        //- Nearest wall point to p at any distance (octree; for start-up
        //  and output, not per particle step)
        nearestWall nearest(const point& p, const label celli) const;

        //- nearest(p.position(), p.cell(), reach); the position is not
        //  computed when no wall is within reach of the particle's cell
        nearestWall nearest(const particle& p, const scalar reach) const;

        //- Fraction lambda in [0, 1] of displacement after which a sphere of
        //  radius a at p (in cell celli) touches a wall while approaching
        //  it.  Returns false when it does not touch within the
        //  displacement; else sets lambda and the outward wall normal nw.
        bool contact
        (
            const point& p,
            const label celli,
            const scalar a,
            const vector& displacement,
            scalar& lambda,
            vector& nw
        ) const;

        //- contact(p.position(), p.cell(), ...); the position is not
        //  computed when no wall is within reach of the particle's cell
        bool contact
        (
            const particle& p,
            const scalar a,
            const vector& displacement,
            scalar& lambda,
            vector& nw
        ) const;
};

} // End namespace Foam

#endif
