#include "wallDistance.H"
#include "wallPolyPatch.H"
#include "DynamicList.H"
#include "ListListOps.H"
#include "ListOps.H"
#include "SubField.H"
#include "triPointRef.H"
#include <cmath>

namespace
{
    bool readBruteForce(const Foam::dictionary& dict)
    {
        const Foam::word search
        (
            dict.getOrDefault<Foam::word>("wallSearch", "cells")
        );
        if (search != "cells" && search != "bruteForce")
        {
            FatalIOErrorInFunction(dict)
                << "Unknown wallSearch " << search << " in " << dict.name()
                << "; valid: cells bruteForce" << Foam::exit(Foam::FatalIOError);
        }
        return search == "bruteForce";
    }

    //- Growth of a cell list's reach over the reach that asked for it, so
    //  that particles of other sizes and speeds reuse it
    constexpr Foam::scalar listGrowth = 1.5;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallDistance::wallDistance(const polyMesh& mesh)
:
    wallDistance(mesh, dictionary::null)
{}


Foam::wallDistance::wallDistance(const polyMesh& mesh, const dictionary& dict)
:
    mesh_(mesh),
    bruteForce_(readBruteForce(dict)),
    physicsReach_(0),
    allBuilt_(false),
    expectedReach_(0),
    nTreeQueries_(0),
    nListsBuilt_(0)
{
    // This processor's wall faces, their points renumbered compactly
    DynamicList<point> points;
    DynamicList<face> faces;
    DynamicList<vector> normals;
    DynamicList<label> patches;

    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (!isA<wallPolyPatch>(pp))
        {
            continue;
        }
        const label start = points.size();
        points.append(pp.localPoints());
        const vectorField areas(pp.faceAreas());
        forAll(pp, i)
        {
            face f(pp.localFaces()[i]);
            for (label& pointi : f)
            {
                pointi += start;
            }
            faces.append(f);
            normals.append(areas[i]/mag(areas[i]));
            patches.append(pp.index());
        }
    }

    // Gather every processor's on every processor
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    List<pointField> allPoints(nProcs);
    List<faceList> allFaces(nProcs);
    List<vectorField> allNormals(nProcs);
    List<labelList> allPatches(nProcs);
    allPoints[me] = points;
    allFaces[me] = faces;
    allNormals[me] = normals;
    allPatches[me] = patches;
    Pstream::gatherList(allPoints);
    Pstream::scatterList(allPoints);
    Pstream::gatherList(allFaces);
    Pstream::scatterList(allFaces);
    Pstream::gatherList(allNormals);
    Pstream::scatterList(allNormals);
    Pstream::gatherList(allPatches);
    Pstream::scatterList(allPatches);

    label offset = 0;
    forAll(allFaces, proci)
    {
        for (face& f : allFaces[proci])
        {
            for (label& pointi : f)
            {
                pointi += offset;
            }
        }
        offset += allPoints[proci].size();
    }

    points_ = ListListOps::combine<pointField>
    (
        allPoints, accessOp<pointField>()
    );
    wallFaces_ = ListListOps::combine<faceList>
    (
        allFaces, accessOp<faceList>()
    );
    wallNormals_ = ListListOps::combine<vectorField>
    (
        allNormals, accessOp<vectorField>()
    );
    wallPatches_ = ListListOps::combine<labelList>
    (
        allPatches, accessOp<labelList>()
    );

    prepare();
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::wallDistance::prepare()
{
    bounds_.setSize(wallFaces_.size());
    forAll(wallFaces_, i)
    {
        const face& f = wallFaces_[i];
        faceBound& b = bounds_[i];
        b.centre = f.centre(points_);
        b.normal = wallNormals_[i];
        b.lo = b.centre;
        b.hi = b.centre;
        b.tol = 0;
        for (const label pointi : f)
        {
            const point& x = points_[pointi];
            b.lo = min(b.lo, x);
            b.hi = max(b.hi, x);
            b.tol = max(b.tol, mag((x - b.centre) & b.normal));
        }
        // Round-off of coordinates of this size, with a wide safety factor
        b.slack = 1e-10*(mag(b.lo) + mag(b.hi)) + 1e-9*mag(b.hi - b.lo);
        b.planar = f.size() > 3 && b.tol <= 1e-12*mag(b.hi - b.lo);
        b.tol += b.slack;
    }

    cells_.setSize(mesh_.nCells());
    cellReach_.setSize(mesh_.nCells());
    cellReach_ = 0;

    if (bruteForce_ || wallFaces_.empty())
    {
        return;
    }

    patch_.reset(new facePatch(wallFaces_, points_));

    treeBoundBox bb(boundBox(points_, false));
    bb.inflate(1e-4);
    const vector grow(vector::uniform(1e-9*mag(bb.span()) + ROOTVSMALL));
    bb.min() -= grow;
    bb.max() += grow;

    tree_.reset
    (
        new faceTree
        (
            treeDataPrimitivePatch<facePatch>(true, *patch_, 1e-6),
            bb,
            10,     // levels
            10.0,   // faces per leaf
            3.0     // duplicity
        )
    );
}


inline bool Foam::wallDistance::footInside
(
    const face& f,
    const vector& n,
    const point& p,
    const scalar clearanceSqr
) const
{
    // Left of every edge seen along the normal (the points of an OpenFOAM
    // face turn anticlockwise about it): inside the face, or, for a
    // non-convex face, inside its kernel (then the fan is used).  The
    // distance to an edge's line is c/|edge|, c = ((v1 - v0) ^ (p - v0)).n
    const label nPoints = f.size();
    for (label k = 0; k < nPoints; ++k)
    {
        const point& v0 = points_[f[k]];
        const vector edge = points_[f[f.fcIndex(k)]] - v0;
        const scalar c = (edge ^ (p - v0)) & n;
        if (c < 0 || (clearanceSqr > 0 && c*c < clearanceSqr*magSqr(edge)))
        {
            return false;
        }
    }
    return true;
}


inline Foam::scalar Foam::wallDistance::faceDistance
(
    const label i,
    const point& p,
    point& nearest
) const
{
    // As face::nearestPointClassify, whose fan apex face::centre() is
    // computed once in bounds_
    const face& f = wallFaces_[i];

    if (f.size() == 3)
    {
        const pointHit hit =
            triPointRef
            (
                points_[f[0]], points_[f[1]], points_[f[2]]
            ).nearestPoint(p);
        nearest = hit.rawPoint();
        return hit.distance();
    }

    const faceBound& b = bounds_[i];
    if (b.planar && footInside(f, b.normal, p))
    {
        // The foot of p on the face's plane: one dot product instead of a
        // triangle fan (most queries of a flat wall end here)
        const scalar s = (p - b.centre) & b.normal;
        nearest = p - s*b.normal;
        return mag(s);
    }

    const point& ctr = b.centre;
    scalar distance = GREAT;
    nearest = p;

    const label nPoints = f.size();
    for (label pI = 0; pI < nPoints; ++pI)
    {
        const triPointRef tri(points_[f[pI]], points_[f[f.fcIndex(pI)]], ctr);
        const pointHit hit = tri.nearestPoint(p);
        if (Foam::mag(hit.distance()) < Foam::mag(distance))
        {
            distance = hit.distance();
            nearest = hit.rawPoint();
        }
    }
    return distance;
}


inline Foam::scalar Foam::wallDistance::lowerBoundSqr
(
    const label i,
    const point& p
) const
{
    const faceBound& b = bounds_[i];

    // Distance to the bounding box
    const scalar dx = max(max(b.lo.x() - p.x(), p.x() - b.hi.x()), scalar(0));
    const scalar dy = max(max(b.lo.y() - p.y(), p.y() - b.hi.y()), scalar(0));
    const scalar dz = max(max(b.lo.z() - p.z(), p.z() - b.hi.z()), scalar(0));
    const scalar box = dx*dx + dy*dy + dz*dz;

    // Distance to the slab that holds the triangle fan
    const scalar slab = mag((p - b.centre) & b.normal) - b.tol;

    return slab > 0 ? max(box, slab*slab) : box;
}


inline const Foam::wallDistance::cellList*
Foam::wallDistance::cellCandidates
(
    const label celli,
    const scalar reach
) const
{
    if (celli < 0 || celli >= cellReach_.size())
    {
        return nullptr;
    }
    const float r = cellReach_[celli];
    if (r >= reach)
    {
        return &cells_[celli];
    }
    if (-r >= reach)
    {
        return &emptyList_;
    }
    if (!allBuilt_)
    {
        buildAllCandidates(reach);
        return cellCandidates(celli, reach);
    }
    return buildCandidates(celli, reach);
}


void Foam::wallDistance::buildAllCandidates(const scalar reach) const
{
    // Every cell's list at the first query's reach, at once: built lazily,
    // a few particles sweeping a large mesh would build a list in nearly
    // every cell they enter, at many times the cost of their steps (the cost
    // per particle-step would grow with the mesh)
    allBuilt_ = true;
    for (label celli = 0; celli < mesh_.nCells(); ++celli)
    {
        if (cellReach_[celli] == 0)
        {
            buildCandidates(celli, reach);
        }
    }
}


inline bool Foam::wallDistance::excluded
(
    const cellList& list,
    const point& p,
    const scalar reach
)
{
    const scalar s = p & list.normal;
    return s - list.hi > reach || list.lo - s > reach;
}


const Foam::wallDistance::cellList* Foam::wallDistance::buildCandidates
(
    const label celli,
    const scalar reach
) const
{

    // Bounding box of the cell (its points and centre)
    const point& cc = mesh_.cellCentres()[celli];
    point lo = cc;
    point hi = cc;
    const pointField& meshPoints = mesh_.points();
    for (const label facei : mesh_.cells()[celli])
    {
        for (const label pointi : mesh_.faces()[facei])
        {
            lo = min(lo, meshPoints[pointi]);
            hi = max(hi, meshPoints[pointi]);
        }
    }
    const scalar diag = mag(hi - lo);

    // A displacement of several cells per step: not worth a list
    const scalar cap = max(2*diag, physicsReach_);
    if (reach > cap)
    {
        return nullptr;
    }
    const scalar r =
        max(reach, min(max(listGrowth*reach, expectedReach_), cap));

    // Every face within r of the box meets the box grown by r (the octree
    // tests bounding boxes, then the fan's triangles: cheaper and, for a
    // flat cell, tighter than a sphere around it)
    const point mid = 0.5*(lo + hi);
    const scalar slack = 1e-9*(diag + mag(mid)) + ROOTVSMALL;
    const point blo = lo - vector::uniform(r + slack);
    const point bhi = hi + vector::uniform(r + slack);
    const labelList inBox(tree_->findBox(treeBoundBox(blo, bhi)));

    // Keep the faces whose bounding box and slab come within r of the box
    DynamicList<label> keep(inBox.size());
    DynamicList<scalar> order(inBox.size());
    for (const label i : inBox)
    {
        const faceBound& b = bounds_[i];
        const scalar dx = max(max(b.lo.x() - bhi.x(), blo.x() - b.hi.x()), scalar(0));
        const scalar dy = max(max(b.lo.y() - bhi.y(), blo.y() - b.hi.y()), scalar(0));
        const scalar dz = max(max(b.lo.z() - bhi.z(), blo.z() - b.hi.z()), scalar(0));
        if (dx > 0 || dy > 0 || dz > 0)
        {
            continue;
        }

        // Range of (x - centre).normal over the cell box
        scalar sMin = (mid - b.centre) & b.normal;
        scalar sMax = sMin;
        const vector half = 0.5*(hi - lo);
        const scalar spread =
            half.x()*mag(b.normal.x())
          + half.y()*mag(b.normal.y())
          + half.z()*mag(b.normal.z());
        sMin -= spread;
        sMax += spread;
        if (sMin > b.tol + r + slack || sMax < -b.tol - r - slack)
        {
            continue;
        }

        keep.append(i);
        order.append(magSqr(b.centre - cc));
    }

    // Nearest to the cell centre first: the running best prunes the rest
    cellList& list = cells_[celli];
    list.faces.setSize(keep.size());
    list.normal = Zero;
    list.lo = 0;
    list.hi = 0;
    if (keep.size())
    {
        labelList perm(sortedOrder(order));
        forAll(perm, k)
        {
            list.faces[k] = keep[perm[k]];
        }

        // The slab along the first face's normal holding every fan (its
        // points and apex), widened by the round-off allowance
        list.normal = bounds_[list.faces[0]].normal;
        list.lo = GREAT;
        list.hi = -GREAT;
        list.oneNormal = true;
        bool planar = true;
        bool parallel = true;
        scalar slack = 0;
        for (const label i : list.faces)
        {
            const faceBound& b = bounds_[i];
            list.oneNormal = list.oneNormal && b.normal == list.normal;
            parallel = parallel && (b.normal & list.normal) >= 1 - 1e-9;
            planar = planar && b.planar;
            const scalar s = b.centre & list.normal;
            list.lo = min(list.lo, s);
            list.hi = max(list.hi, s);
            for (const label pointi : wallFaces_[i])
            {
                const scalar t = points_[pointi] & list.normal;
                list.lo = min(list.lo, t);
                list.hi = max(list.hi, t);
            }
            slack = max(slack, b.slack);
        }
        list.thickness = list.hi - list.lo;
        list.slack = slack;
        // Flat: planar faces of one plane (their points within round-off
        // of it, the normals alike to round-off -- not bit for bit: the
        // normals of a graded wall's faces differ in their last bits, and
        // nearestOnFlatWall needs the points' plane only)
        list.flat =
            parallel && planar && list.thickness <= 1e-9*diag;
        slack += 1e-10*mag(mid) + 1e-9*diag;
        list.lo -= slack;
        list.hi += slack;
    }
    list.reach = r;
    ++nListsBuilt_;

    // The compact copy, rounded down so that it never claims more
    float f = float(r);
    if (double(f) > r)
    {
        f = std::nextafter(f, 0.0f);
    }
    cellReach_[celli] = list.faces.empty() ? -f : f;

    return &list;
}


Foam::labelList Foam::wallDistance::treeCandidates
(
    const point& p,
    const scalar reach
) const
{
    const scalar radius = reach*(1 + 1e-9) + 1e-9*mag(p) + ROOTVSMALL;
    return tree_->findSphere(p, sqr(radius));
}


Foam::labelList Foam::wallDistance::sweptCandidates
(
    const point& p,
    const scalar a,
    const vector& displacement
) const
{
    // A sphere of radius a moving from p by the displacement stays inside
    // the box of the segment grown by a: only faces meeting that box can be
    // touched. For a long step (a bulk particle's large dt) the box is far
    // smaller than the sphere of radius |displacement| around p.
    const point q = p + displacement;
    const scalar grow =
        a*(1 + 1e-9) + 1e-9*(mag(p) + mag(displacement)) + ROOTVSMALL;
    return tree_->findBox
    (
        treeBoundBox
        (
            min(p, q) - vector::uniform(grow),
            max(p, q) + vector::uniform(grow)
        )
    );
}


void Foam::wallDistance::setDirection(nearestWall& result, const point& p)
{
    if (result.found && result.distance > VSMALL)
    {
        result.direction = (p - result.nearest)/result.distance;
    }
}


bool Foam::wallDistance::nearestOnFlatWall
(
    const cellList& list,
    const point& p,
    const scalar reach,
    nearestWall& result
) const
{
    // On a flat wall the face holding the foot of p decides alone:
    // no other face of the plane can be as near, and the other candidates
    // need not be looked at.  A face j of the plane does not overlap face
    // i, so its points are at least e (the foot's distance to the nearest
    // edge line of i) from the foot along the plane, and at least
    // h - thickness across it: further than h by more than the round-off
    // of either distance (2 slack) when
    // e^2 > (h + 2 slack)^2 - (h - thickness)^2, kept with a factor 2.
    // The cell's own wall faces come first in the list (nearest to its
    // centre): usually the first holds the foot; a cell whose wall side is
    // split into several faces is scanned to the one whose box holds it.
    const faceBound& first = bounds_[list.faces[0]];
    const point foot = p - ((p - first.centre) & first.normal)*first.normal;

    for (const label i : list.faces)
    {
        const faceBound& b = bounds_[i];
        if
        (
            foot.x() < b.lo.x() - b.slack || foot.x() > b.hi.x() + b.slack
         || foot.y() < b.lo.y() - b.slack || foot.y() > b.hi.y() + b.slack
         || foot.z() < b.lo.z() - b.slack || foot.z() > b.hi.z() + b.slack
        )
        {
            continue;
        }

        // As the planar branch of faceDistance (bit for bit)
        const vector& n = b.normal;
        const scalar s = (p - b.centre) & n;
        const scalar h = mag(s);

        const scalar across = max(h - list.thickness, scalar(0));
        const scalar margin = sqr(h + 2*list.slack) - sqr(across);
        if (!footInside(wallFaces_[i], n, p, 2*margin + ROOTVSMALL))
        {
            // Near an edge (or outside a face its box holds): the full test
            return false;
        }

        result = nearestWall();
        if (h <= reach)
        {
            result.found = true;
            result.distance = h;
            result.nearest = p - s*n;
            result.patch = wallPatches_[i];
            setDirection(result, p);
        }
        return true;
    }
    return false;
}


Foam::wallDistance::nearestWall Foam::wallDistance::nearestIn
(
    const labelUList& faces,
    const point& p,
    const scalar reach
) const
{
    // The minimum of (distance, face index) over the faces within reach:
    // the face brute force finds.  A face whose lower bound exceeds the
    // running best (or the reach) cannot be it.
    scalar best = GREAT;
    label bestI = -1;
    point bestPoint = Zero;

    for (const label i : faces)
    {
        const scalar cut = min(best, reach) + bounds_[i].slack;
        if (lowerBoundSqr(i, p) > cut*cut)
        {
            continue;
        }
        point q;
        const scalar d = faceDistance(i, p, q);
        if (d < best || (d == best && i < bestI))
        {
            best = d;
            bestI = i;
            bestPoint = q;
        }
    }

    nearestWall result;
    if (bestI >= 0 && best <= reach)
    {
        result.found = true;
        result.distance = best;
        result.nearest = bestPoint;
        result.patch = wallPatches_[bestI];
        setDirection(result, p);
    }
    return result;
}


bool Foam::wallDistance::contactIn
(
    const labelUList& faces,
    const point& p,
    const scalar a,
    const vector& displacement,
    const scalar reach,
    scalar& lambda,
    vector& nw
) const
{
    // The minimum of (lambda, face index): the face brute force picks
    bool touches = false;
    label bestI = -1;
    lambda = 1;

    for (const label i : faces)
    {
        const vector& n = bounds_[i].normal;
        const scalar approach = displacement & n;
        if (approach <= 0)
        {
            continue;
        }

        const scalar cut = reach + bounds_[i].slack;
        if (lowerBoundSqr(i, p) > cut*cut)
        {
            continue;
        }
        point q;
        if (faceDistance(i, p, q) > reach)
        {
            continue;
        }

        // Gap between the particle surface and the face plane
        const face& f = wallFaces_[i];
        const scalar gap = ((points_[f[0]] - p) & n) - a;
        const scalar lambdaFace = max(gap, scalar(0))/approach;

        if
        (
            lambdaFace <= 1
         && (!touches || lambdaFace < lambda || (lambdaFace == lambda && i < bestI))
        )
        {
            touches = true;
            lambda = lambdaFace;
            nw = n;
            bestI = i;
        }
    }

    return touches;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::wallDistance::expectReach(const scalar r)
{
    expectedReach_ = max(expectedReach_, listGrowth*r);
}


Foam::wallDistance::nearestWall Foam::wallDistance::nearest
(
    const point& p,
    const label celli,
    const scalar reach
) const
{
    if (bruteForce_)
    {
        nearestWall result = nearest(p, celli);
        return result.distance <= reach ? result : nearestWall();
    }
    if (!tree_)
    {
        return nearestWall();
    }

    physicsReach_ = max(physicsReach_, reach);

    const cellList* list = cellCandidates(celli, reach);
    if (list)
    {
        if (list->faces.empty() || excluded(*list, p, reach))
        {
            return nearestWall();
        }
        nearestWall result;
        if (list->flat && nearestOnFlatWall(*list, p, reach, result))
        {
            return result;
        }
        return nearestIn(list->faces, p, reach);
    }
    ++nTreeQueries_;
    return nearestIn(treeCandidates(p, reach), p, reach);
}


Foam::wallDistance::nearestWall Foam::wallDistance::nearest
(
    const point& p,
    const label
) const
{
    nearestWall result;

    if (bruteForce_)
    {
        // Every face, with the arithmetic of the cell search (faceDistance)
        forAll(wallFaces_, i)
        {
            point q;
            const scalar d = faceDistance(i, p, q);
            if (d < result.distance)
            {
                result.found = true;
                result.distance = d;
                result.nearest = q;
                result.patch = wallPatches_[i];
            }
        }
        setDirection(result, p);
        return result;
    }
    if (!tree_)
    {
        return result;
    }

    // Any nearest face gives the distance; the faces within it (and a
    // round-off margin) give brute force's tie-break
    scalar far = 0;
    if (points_.size())
    {
        far = 2*mag(p - points_[0]) + mag(tree_->bb().span());
    }
    const pointIndexHit hit = tree_->findNearest(p, sqr(far));
    if (!hit.hit())
    {
        return result;
    }
    const scalar d = mag(hit.hitPoint() - p);
    const scalar reach = d*(1 + 1e-6) + 1e-9*mag(p) + ROOTVSMALL;
    return nearestIn(treeCandidates(p, reach), p, GREAT);
}


bool Foam::wallDistance::contact
(
    const point& p,
    const label celli,
    const scalar a,
    const vector& displacement,
    scalar& lambda,
    vector& nw
) const
{
    // A face can be touched only if its nearest point is within reach
    const scalar reach = a + mag(displacement)*(1 + SMALL) + SMALL*a;

    if (bruteForce_)
    {
        bool touches = false;
        lambda = 1;

        forAll(wallFaces_, i)
        {
            const vector& n = wallNormals_[i];
            const scalar approach = displacement & n;
            if (approach <= 0)
            {
                continue;
            }

            const face& f = wallFaces_[i];
            point q;
            if (faceDistance(i, p, q) > reach)
            {
                continue;
            }

            // Gap between the particle surface and the face plane
            const scalar gap = ((points_[f[0]] - p) & n) - a;
            const scalar lambdaFace = max(gap, scalar(0))/approach;

            if (lambdaFace <= 1 && (!touches || lambdaFace < lambda))
            {
                touches = true;
                lambda = lambdaFace;
                nw = n;
            }
        }

        return touches;
    }

    lambda = 1;
    if (!tree_)
    {
        return false;
    }

    const cellList* list = cellCandidates(celli, reach);
    if (list)
    {
        if (list->faces.empty() || excluded(*list, p, reach))
        {
            return false;
        }
        return contactIn(list->faces, p, a, displacement, reach, lambda, nw);
    }
    ++nTreeQueries_;
    return contactIn
    (
        sweptCandidates(p, a, displacement), p, a, displacement, reach,
        lambda, nw
    );
}


Foam::wallDistance::nearestWall Foam::wallDistance::nearest
(
    const particle& prt,
    const scalar reach
) const
{
    if (bruteForce_)
    {
        return nearest(prt.position(), prt.cell(), reach);
    }
    if (!tree_)
    {
        return nearestWall();
    }

    physicsReach_ = max(physicsReach_, reach);

    const cellList* list = cellCandidates(prt.cell(), reach);
    if (list)
    {
        if (list->faces.empty())
        {
            return nearestWall();
        }
        const point p(prt.position());
        if (excluded(*list, p, reach))
        {
            return nearestWall();
        }
        nearestWall result;
        if (list->flat && nearestOnFlatWall(*list, p, reach, result))
        {
            return result;
        }
        return nearestIn(list->faces, p, reach);
    }
    ++nTreeQueries_;
    const point p(prt.position());
    return nearestIn(treeCandidates(p, reach), p, reach);
}


bool Foam::wallDistance::contact
(
    const particle& prt,
    const scalar a,
    const vector& displacement,
    scalar& lambda,
    vector& nw
) const
{
    lambda = 1;
    if (bruteForce_ || !tree_)
    {
        return contact(prt.position(), prt.cell(), a, displacement, lambda, nw);
    }

    const scalar reach = a + mag(displacement)*(1 + SMALL) + SMALL*a;
    const cellList* list = cellCandidates(prt.cell(), reach);
    if (list)
    {
        // No face within reach, or moving away from the cell's one wall
        // plane (contactIn would skip every face: approach <= 0)
        if
        (
            list->faces.empty()
         || (list->oneNormal && (displacement & list->normal) <= 0)
        )
        {
            return false;
        }
        const point p(prt.position());
        if (excluded(*list, p, reach))
        {
            return false;
        }
        return contactIn(list->faces, p, a, displacement, reach, lambda, nw);
    }
    ++nTreeQueries_;
    const point p(prt.position());
    return contactIn
    (
        sweptCandidates(p, a, displacement), p, a, displacement, reach,
        lambda, nw
    );
}
