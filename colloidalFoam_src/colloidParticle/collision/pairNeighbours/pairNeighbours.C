#include "pairNeighbours.H"
#include "colloidCloud.H"
#include "PstreamBuffers.H"
#include <algorithm>

namespace Foam
{
    defineTypeNameAndDebug(pairNeighbours, 0);
}


Foam::pairNeighbours::pairNeighbours(const polyMesh& mesh)
:
    mesh_(mesh),
    search_(mesh),
    notedStep_(-1),
    nNoted_(0)
{}


void Foam::pairNeighbours::startNotes(const label stepi)
{
    notedStep_ = stepi;
    nNoted_ = 0;
    local_.clear();
    d_.clear();
    tets_.clear();
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::pairNeighbours::centres()
{
    const label n = tets_.size();
    x_.setSize(n);

    if (mesh_.moving())
    {
        forAll(x_, i)
        {
            x_[i] = local_[i]->position();
        }
        return;
    }

    // particle::position() on a static mesh: the barycentric coordinates in
    // the tet (cell centre, face base point, two face points), the tet's
    // mesh data fetched ahead (each particle's is a cache miss otherwise)
    const vectorField& ccs = mesh_.cellCentres();
    const pointField& pts = mesh_.points();
    const faceList& faces = mesh_.faces();
    const labelList& basePts = mesh_.tetBasePtIs();
    const labelList& owner = mesh_.faceOwner();

    auto tri = [&](const tet& t, label& a, label& b, label& c)
    {
        // As tetIndices::faceTriIs
        const face& f = faces[t.face];
        label basePt = basePts[t.face];
        if (basePt < 0)
        {
            basePt = 0;
        }
        label facePt = (t.pt + basePt) % f.size();
        label otherPt = f.fcIndex(facePt);
        if (owner[t.face] != t.cell)
        {
            Swap(facePt, otherPt);
        }
        a = f[basePt];
        b = f[facePt];
        c = f[otherPt];
    };

    constexpr label far = 16;
    constexpr label mid = 8;
    constexpr label near = 4;
    for (label i = 0; i < n; ++i)
    {
        if (i + far < n)
        {
            const tet& t = tets_[i + far];
            __builtin_prefetch(&faces[t.face]);
            __builtin_prefetch(&basePts[t.face]);
            __builtin_prefetch(&owner[t.face]);
            __builtin_prefetch(&ccs[t.cell]);
        }
        if (i + mid < n)
        {
            __builtin_prefetch(faces[tets_[i + mid].face].cdata());
        }
        if (i + near < n)
        {
            label a, b, c;
            tri(tets_[i + near], a, b, c);
            __builtin_prefetch(&pts[a]);
            __builtin_prefetch(&pts[b]);
            __builtin_prefetch(&pts[c]);
        }

        const tet& t = tets_[i];
        label a, b, c;
        tri(t, a, b, c);
        x_[i] =
            barycentricTensor(ccs[t.cell], pts[a], pts[b], pts[c])
          & t.coordinates;
    }
}


void Foam::pairNeighbours::exchange(const scalar reach)
{
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();

    if (boxes_.empty() || mesh_.moving())
    {
        boxes_.setSize(nProcs);
        boxes_[me] = boundBox(mesh_.points(), false);
        Pstream::gatherList(boxes_);
        Pstream::scatterList(boxes_);
    }

    // To each other processor: the local particles inside its box grown by
    // the reach (a local particle pairs with one of its particles only then)
    const label n = x_.size();
    PstreamBuffers bufs(Pstream::commsTypes::nonBlocking);
    DynamicList<label> sent;
    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci == me)
        {
            continue;
        }
        const boundBox& bb = boxes_[proci];
        const boundBox within
        (
            bb.min() - vector::uniform(reach),
            bb.max() + vector::uniform(reach)
        );
        sent.clear();
        for (label i = 0; i < n; ++i)
        {
            if (within.contains(x_[i]))
            {
                sent.append(i);
            }
        }
        List<vector> U(sent.size());
        labelList origProc(sent.size());
        labelList origId(sent.size());
        forAll(sent, k)
        {
            const colloidParticle& p = *local_[sent[k]];
            U[k] = p.U();
            origProc[k] = p.origProc();
            origId[k] = p.origId();
        }
        UOPstream os(proci, bufs);
        os  << UIndirectList<point>(x_, sent)
            << UIndirectList<scalar>(d_, sent)
            << U << origProc << origId;
    }
    bufs.finishedSends();

    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci == me)
        {
            continue;
        }
        UIPstream is(proci, bufs);
        List<point> x;
        List<scalar> d;
        List<vector> U;
        List<label> origProc, origId;
        is >> x >> d >> U >> origProc >> origId;
        x_.append(x);
        d_.append(d);
        remoteU_.append(U);
        remoteOrigProc_.append(origProc);
        remoteOrigId_.append(origId);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::pairNeighbours::gather
(
    colloidCloud& cloud,
    const bool mobileOnly,
    const scalar inflate,
    const bool bruteForce
)
{
    // Buffers kept between steps: no allocation per step once warm
    remoteU_.clear();
    remoteOrigProc_.clear();
    remoteOrigId_.clear();
    const bool noted =
        mobileOnly
     && notedStep_ == mesh_.time().timeIndex()
     && nNoted_ == cloud.size();
    notedStep_ = -1;
    if (!noted)
    {
        local_.clear();
        d_.clear();
        tets_.clear();
        for (const colloidParticle& p : cloud)
        {
            if (!mobileOnly || !p.adsorbed())
            {
                append(p);
            }
        }
    }
    centres();

    if (debug)
    {
        forAll(x_, i)
        {
            if (x_[i] != local_[i]->position())
            {
                FatalErrorInFunction
                    << "centre " << x_[i] << " of particle " << i
                    << " is not its position() " << local_[i]->position()
                    << abort(FatalError);
            }
        }
    }

    // Search diameters; the reach of a pair is at most the largest one
    // (round-off margin: the pair test is strict, the box test inclusive)
    scalar reach = 0;
    for (const scalar d : d_)
    {
        reach = max(reach, (1 + inflate)*d);
    }
    if (Pstream::parRun())
    {
        reduce(reach, maxOp<scalar>());
        exchange(reach*(1 + 1e-9));
    }

    searchD_.setSize(d_.size());
    forAll(d_, i)
    {
        searchD_[i] = (1 + inflate)*d_[i];
    }
    search_.overlapping(x_, searchD_, bruteForce, pairs_);

    // Pairs with a local particle, each ordered and all sorted by global id
    const label nLocal = local_.size();
    label kept = 0;
    for (const labelPair& ij : pairs_)
    {
        if (ij.first() < nLocal)
        {
            labelPair& out = pairs_[kept++];
            out = ij;
            if (id(out.second()) < id(out.first()))
            {
                out.flip();
            }
        }
    }
    pairs_.setSize(kept);
    std::sort
    (
        pairs_.begin(),
        pairs_.end(),
        [this](const labelPair& a, const labelPair& b)
        {
            const std::uint64_t a1 = id(a.first()), b1 = id(b.first());
            return a1 < b1 || (a1 == b1 && id(a.second()) < id(b.second()));
        }
    );
}
