#include "colloidCloud.H"
#include "selectModel.H"
#include <algorithm>
#include "fvMesh.H"
#include "PstreamCombineReduceOps.H"
#include "interpolationCellPoint.H"
#include <cstdint>

namespace
{
    //- The optional sub-dictionary name of dict, or an empty dictionary
    Foam::dictionary optionalDict
    (
        const Foam::dictionary& dict,
        const Foam::word& name
    )
    {
        return dict.subOrEmptyDict(name);
    }

    //- splitmix64 finaliser: decorrelates seeds that differ by little
    std::uint64_t mix(const std::uint64_t z)
    {
        return Foam::splitMixRandom::mix(z);
    }

    //- Purposes of the per-step random generators
    enum randomPurpose : Foam::label
    {
        injectionDraws = 1,
        collisionDraws = 2,
        brownianDraws = Foam::colloidCloud::brownianPurpose,
        copyBranches = 4,
        rouletteDraws = 5
    };
}


Foam::colloidCloud::colloidCloud
(
    const fvMesh& mesh,
    const scalar rho,
    const scalar nu,
    const word& cloudName,
    bool readFields
)
:
    Cloud<colloidParticle>(mesh, cloudName, false),
    mesh_(mesh),
    particleProperties_
    (
        IOobject
        (
            "particleProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    rhop_(particleProperties_.get<scalar>("rhop")),
    e_(particleProperties_.get<scalar>("e")),
    mu_(particleProperties_.get<scalar>("mu")),
    rho_(rho),
    nu_(nu),
    colloidalDict_(optionalDict(particleProperties_, "colloidal")),
    colloidal_(colloidalDict_),
    subStepping_(colloidalDict_.getOrDefault<bool>("subStepping", true)),
    subStepLength_(colloidalDict_.getOrDefault<scalar>("subStepLength", 0.1)),
    subStepEnergy_(colloidalDict_.getOrDefault<scalar>("subStepEnergy", 0.25)),
    maxSubSteps_(colloidalDict_.getOrDefault<label>("maxSubSteps", 1000)),
    forceScaleBound_
    (
        colloidalDict_.getOrDefault<word>("subStepScale", "decay") == "force"
    ),
    adsorption_
    (
        optionalDict(particleProperties_, "adsorption")
       .getOrDefault<bool>("active", false)
    ),
    H0_
    (
        optionalDict(particleProperties_, "adsorption")
       .getOrDefault<scalar>("H0", 0.002)
    ),
    walls_(mesh, particleProperties_),
    seed_(particleProperties_.getOrDefault<label>("seed", 1)),
    brownian_
    (
        optionalDict(particleProperties_, "brownian"),
        surfaceForceModel::temperature(colloidalDict_)
    ),
    hydrodynamics_
    (
        selectModel<wallHydrodynamicsModel>
        (
            optionalDict(particleProperties_, "wallHydrodynamics"),
            "model",
            "wallHydrodynamics model"
        )
    ),
    collision_
    (
        selectModel<collisionModel>
        (
            optionalDict(particleProperties_, "collision"),
            "model",
            "collision model",
            mesh
        )
    ),
    forceNeighbours_(mesh),
    movedNotes_(collision_->movedNotes()),
    injection_
    (
        selectModel<injectionModel>
        (
            optionalDict(particleProperties_, "injection"),
            "model",
            "injection model"
        )
    ),
    coupling_(mesh, optionalDict(particleProperties_, "coupling"), rho),
    selfInduced_
    (
        mesh,
        optionalDict(particleProperties_, "coupling"),
        coupling_.twoWay(),
        nu,
        rho
    ),
    flowHoldsSource_(true),
    splitting_(optionalDict(particleProperties_, "splitting")),
    accounting_(mesh, cloudName),
    deposition_(mesh, cloudName),
    stepCollisions_(0),
    warnedCourant_(false),
    stepCourant_(0),
    needsWalls_
    (
        colloidal_.active() || adsorption_ || hydrodynamics_->active()
    ),
    // The largest separation a wall matters at, per unit radius: the
    // colloidal cutoff (h < cutoff d), adsorption (h <= H0 a), the wall
    // hydrodynamics cutoff (h < cutoff a)
    reachPerRadius_
    (
        max
        (
            colloidal_.active() ? colloidal_.cutoffDiameters()*2 : 0,
            max
            (
                adsorption_ ? H0_ : 0,
                hydrodynamics_->active() ? hydrodynamics_->cutoff() : 0
            )
        )
    ),
    reachExpected_(false),
    sortInterval_(particleProperties_.getOrDefault<label>("sortInterval", 10)),
    sortMin_(particleProperties_.getOrDefault<label>("sortMin", 1000)),
    parkAdsorbed_(particleProperties_.getOrDefault("parkAdsorbed", true))
{
    if (rhop_ <= 0 || e_ < 0 || e_ > 1 || mu_ < 0 || mu_ > 1)
    {
        FatalIOErrorInFunction(particleProperties_)
            << "need rhop > 0, 0 <= e <= 1, 0 <= mu <= 1; got rhop "
            << rhop_ << ", e " << e_ << ", mu " << mu_
            << exit(FatalIOError);
    }

    {
        const word scale
        (
            colloidalDict_.getOrDefault<word>("subStepScale", "decay")
        );
        if (scale != "decay" && scale != "force")
        {
            FatalIOErrorInFunction(colloidalDict_)
                << "subStepScale " << scale << " in "
                << colloidalDict_.name() << ": valid are decay, force"
                << exit(FatalIOError);
        }
    }
    if (!(subStepLength_ > 0) || !(subStepEnergy_ > 0) || maxSubSteps_ < 1)
    {
        FatalIOErrorInFunction(colloidalDict_)
            << "need subStepLength > 0, subStepEnergy > 0 and maxSubSteps >= 1;"
            << " got " << subStepLength_ << ", " << subStepEnergy_ << ", "
            << maxSubSteps_ << exit(FatalIOError);
    }

    // Copies of one particle are alternative histories, not neighbours:
    // they must not meet, nor push the fluid with their joint weight
    if
    (
        splitting_.active()
     && (
            collision_->active() || colloidal_.particleParticle()
         || coupling_.twoWay() || !brownian_.active() || !needsWalls_
         || Pstream::parRun()
        )
    )
    {
        FatalIOErrorInFunction(particleProperties_)
            << "splitting needs Brownian motion and a wall force or "
            << "adsorption, and no collision model, particle-particle forces"
            << " or two-way coupling (copies of one particle would meet or "
            << "act together, or stay identical), in a serial run (copies "
            << "end their step on the processor they were made on)"
            << exit(FatalIOError);
    }

    if (splitting_.active())
    {
        Info<< "Importance splitting: " << splitting_.levels()
            << " levels, gap " << splitting_.outer() << " to "
            << splitting_.inner() << " m, factor " << splitting_.factor()
            << " (physics.md, Importance splitting)" << endl;
    }

    if (readFields)
    {
        colloidParticle::readFields(*this);
    }
    findAdsorbedPatches();

    // The deposition and accounting of the start time's particles
    deposition_.recount(*this);
    deposition_.update();
    accounting_.start(size(), deposition_.localAdsorbed());
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::Random Foam::colloidCloud::stepRandom
(
    const label purpose,
    const bool perProcessor
) const
{
    std::uint64_t h = mix(std::uint64_t(seed_));
    h = mix(h ^ std::uint64_t(mesh_.time().timeIndex()));
    h = mix(h ^ std::uint64_t(purpose));
    if (perProcessor)
    {
        h = mix(h ^ std::uint64_t(Pstream::myProcNo()));
    }
    return Random(label(h >> 33));
}


std::uint64_t Foam::colloidCloud::identityHash
(
    const label purpose,
    const label origProc,
    const label origId,
    const label branch
) const
{
    std::uint64_t h = mix(std::uint64_t(seed_));
    h = mix(h ^ std::uint64_t(mesh_.time().timeIndex()));
    h = mix(h ^ std::uint64_t(purpose));
    h = mix(h ^ std::uint64_t(origProc));
    h = mix(h ^ std::uint64_t(origId));
    // An original particle's hash is that of a run without splitting
    if (branch != 0)
    {
        h = mix(h ^ std::uint64_t(branch));
    }
    return h;
}


Foam::splitMixRandom Foam::colloidCloud::particleRandom
(
    const label origProc,
    const label origId,
    const label branch,
    const label subStep,
    const label purpose
) const
{
    const std::uint64_t h = identityHash(purpose, origProc, origId, branch);
    return splitMixRandom(mix(h ^ std::uint64_t(subStep)));
}


Foam::label Foam::colloidCloud::copyBranch
(
    const colloidParticle& p,
    const label subStep,
    const label copy
) const
{
    std::uint64_t h =
        identityHash(copyBranches, p.origProc(), p.origId(), p.branch());
    h = mix(mix(h ^ std::uint64_t(subStep)) ^ std::uint64_t(copy));
    // 31 bits, never 0 (0 marks an original particle)
    return label(h >> 33) | 1;
}


Foam::splitMixRandom Foam::colloidCloud::rouletteRandom
(
    const colloidParticle& p,
    const label subStep
) const
{
    return particleRandom
    (
        p.origProc(), p.origId(), p.branch(), subStep, rouletteDraws
    );
}


Foam::Random Foam::colloidCloud::pairRandom
(
    const std::uint64_t id1,
    const std::uint64_t id2
) const
{
    std::uint64_t h = mix(std::uint64_t(seed_));
    h = mix(h ^ std::uint64_t(mesh_.time().timeIndex()));
    h = mix(h ^ std::uint64_t(collisionDraws));
    h = mix(h ^ id1);
    h = mix(h ^ id2);
    return Random(label(h >> 33));
}


void Foam::colloidCloud::findAdsorbedPatches()
{
    for (colloidParticle& p : *this)
    {
        if (p.adsorbed() && p.adsorbedPatch() < 0)
        {
            p.adsorbedPatch() = walls_.nearest(p.position(), p.cell()).patch;
        }
    }
}


namespace
{
    //- The step totals' combination: the largest Courant number (first),
    //  sums of the rest
    struct stepTotalsOp
    {
        void operator()(Foam::scalarList& x, const Foam::scalarList& y) const
        {
            x[0] = Foam::max(x[0], y[0]);
            for (Foam::label k = 1; k < x.size(); ++k)
            {
                x[k] += y[k];
            }
        }
    };
}


void Foam::colloidCloud::reduceStepTotals(const label nCollisions)
{
    // Every total of the step in one reduction (on several ranks
    // each reduction waits for the slowest): the particle Courant number,
    // the collisions, the accounting's and the deposition's counts
    constexpr label nAccounting = particleAccounting::nSums;
    scalarList totals(2 + nAccounting + deposition_.nSums());
    totals[0] = stepCourant_;
    totals[1] = nCollisions;
    const FixedList<scalar, nAccounting> counts
    (
        accounting_.localSums
        (
            size() + parked_.size(), deposition_.localAdsorbed()
        )
    );
    forAll(counts, k)
    {
        totals[2 + k] = counts[k];
    }
    deposition_.localSums(&totals[2 + nAccounting]);

    combineReduce(totals, stepTotalsOp());

    stepCollisions_ = label(totals[1] + 0.5);
    accounting_.setSums(&totals[2]);
    deposition_.setSums(&totals[2 + nAccounting]);
    checkCourant(totals[0]);
}


void Foam::colloidCloud::checkCourant(const scalar Co)
{
    stepCourant_ = 0;
    if (warnedCourant_)
    {
        return;
    }
    if (Co > 1)
    {
        warnedCourant_ = true;
        WarningInFunction
            << "particle Courant number " << Co << " > 1 at time "
            << mesh_.time().timeName() << ": particles cross more than one"
            << " cell per time step.  They are tracked face by face with a"
            << " velocity update at every face (and near walls sub-stepped),"
            << " but the flow is sampled only where they stop; a smaller"
            << " deltaT resolves it.  (Warned once.)" << endl;
    }
}


void Foam::colloidCloud::pairForces()
{
    // physics.md, Sphere-sphere forces: the pairs within the cutoff, h <
    // cutoff*(d_i + d_j)/2, are those that overlap once every diameter is
    // inflated by 1 + cutoff
    pairNeighbours& nb = forceNeighbours_;
    nb.gather(*this, false, colloidal_.cutoffDiameters(), false);

    for (colloidParticle& p : *this)
    {
        p.Fp() = Zero;
    }

    for (const labelPair& ij : nb.pairs())
    {
        const label i = ij.first();
        const label j = ij.second();
        const vector r = nb.x(i) - nb.x(j);
        const scalar dist = mag(r);
        const scalar ai = 0.5*nb.d(i);
        const scalar aj = 0.5*nb.d(j);

        // Sphere-sphere forms, reduced radius ai aj/(ai + aj), clipped to the
        // force limit (physics.md, Sphere-sphere forces, Algorithm 4); positive
        // repulsive, on i along -e_ij = (x_i - x_j)/|x_i - x_j|, equal and
        // opposite on j.  A cross pair: each processor applies it to its own
        // particle.
        const scalar F = colloidal_.forceSphereSphere(dist - ai - aj, ai, aj);
        if (F == 0)
        {
            continue;
        }
        const vector Fi = (F/dist)*r;
        if (nb.isLocal(i) && !nb.local(i).adsorbed())
        {
            nb.local(i).Fp() += Fi;
        }
        if (nb.isLocal(j) && !nb.local(j).adsorbed())
        {
            nb.local(j).Fp() -= Fi;
        }
    }
}


void Foam::colloidCloud::sortByCell()
{
    // Nearly in order still: the copying would cost more than the order
    // gains.  Disorder is a particle whose cell comes well before its
    // predecessor's in the numbering; one that moved on into a nearby cell
    // (nearly all of them after a few steps: in micro1 a fifth cross a
    // cell face every ten steps) still reads mesh data next to its
    // neighbours', and re-sorting for it cost as much as a time step
    // every sortInterval steps
    constexpr label nearCells = 16;
    label jumpsBack = 0;
    label previous = -1;
    for (const colloidParticle& p : *this)
    {
        jumpsBack += p.cell() < previous - nearCells;
        previous = p.cell();
    }
    if (32*jumpsBack <= size())
    {
        return;
    }

    const label nCells = mesh_.nCells();
    sorted_.setSize(size());
    if (8*size() < nCells)
    {
        // Few particles on a large mesh: a comparison sort, O(N log N),
        // instead of a pass over every cell
        label k = 0;
        for (colloidParticle& p : *this)
        {
            sorted_[k++] = &p;
        }
        std::stable_sort
        (
            sorted_.begin(),
            sorted_.end(),
            [](const colloidParticle* a, const colloidParticle* b)
            {
                return a->cell() < b->cell();
            }
        );
    }
    else
    {
        // Counting sort by cell (stable: the same order)
        cellStart_.setSize(nCells + 1);
        cellStart_ = 0;
        for (const colloidParticle& p : *this)
        {
            ++cellStart_[p.cell() + 1];
        }
        for (label celli = 0; celli < nCells; ++celli)
        {
            cellStart_[celli + 1] += cellStart_[celli];
        }
        for (colloidParticle& p : *this)
        {
            sorted_[cellStart_[p.cell()]++] = &p;
        }
    }

    // Copies in that order, allocated one after the other (contiguous in
    // memory, read in order), then the old particles freed: reordering the
    // links alone would make each particle a cache miss instead
    DLListBase::clear();
    for (const colloidParticle* p : sorted_)
    {
        DLListBase::append(new colloidParticle(*p));
    }
    for (colloidParticle* p : sorted_)
    {
        delete p;
    }
    Info<< "Cloud: particles put in cell order" << endl;
}


void Foam::colloidCloud::move
(
    const volVectorField& U,
    const vector& g,
    const bool flowChanged
)
{
    const scalar dt = mesh_.time().deltaTValue();
    const scalar t0 = mesh_.time().value() - dt;

    // Consecutive particles in nearby cells read the same mesh
    // data (a mesh's cells are numbered along it): on a mesh larger than
    // the cache, tracking and wall search otherwise miss it per particle.
    // Nothing in the physics depends on the order (pairs and random draws
    // go by particle ids).
    if
    (
        sortInterval_ > 0
     && size() >= sortMin_
     && (mesh_.time().timeIndex() - 1) % sortInterval_ == 0
    )
    {
        sortByCell();
    }

    // The wall search's cell lists, built at the first query, for
    // the reach of these particles' queries (force range; contact: radius
    // plus a step's displacement), not widened one query at a time
    if (!reachExpected_ && size())
    {
        scalar reach = 0;
        for (const colloidParticle& p : *this)
        {
            const scalar a = p.radius();
            reach = max(reach, a + mag(p.U())*dt);
            if (needsWalls_)
            {
                reach = max(reach, wallReach(a));
            }
        }
        walls_.expectReach(reach);
        reachExpected_ = true;
    }

    // physics.md, Injection: new particles enter at the start of the step
    if (injection_->active())
    {
        Random rnd(stepRandom(injectionDraws, false));
        accounting_.countInjected(injection_->inject(*this, t0, dt, rnd));
    }

    // The particles' step (physics.md, Particle equation of motion)
if (coupling_.twoWay())
    {
        coupling_.reset();
    }

    // physics.md, Sphere-sphere forces: the other particles' colloidal forces,
    // held over the step
    if (colloidal_.particleParticle())
    {
        pairForces();
    }

    // The cell-to-point interpolation of the flow, O(cells): rebuilt only
    // when the flow changed (a frozen flow builds it once)
    if (flowChanged || !UInterp_ || &UInterp_->psi() != &U)
    {
        UInterp_.reset(new interpolationCellPoint<vector>(U));
    }
    flowHoldsSource_ = flowChanged;
    colloidParticle::trackingData td(*this, *UInterp_, g);
    if (movedNotes_)
    {
        movedNotes_->startNotes(mesh_.time().timeIndex());
    }
    Cloud<colloidParticle>::move(*this, td, dt);
    moveCopies(td, dt);

    // physics.md, Particle collisions
    label nCollisions = 0;
    if (collision_->active())
    {
        nCollisions = collision_->collide(*this);
        accounting_.countCollisions(nCollisions);
    }

    if (parksAdsorbed())
    {
        parkAdsorbed();
    }

    reduceStepTotals(nCollisions);
    accounting_.check("the end of the time step");
    deposition_.write(accounting_);
}


void Foam::colloidCloud::moveCopies
(
    colloidParticle::trackingData& td,
    const scalar dt
)
{
    // Serial only (refused in parallel): a copy ends its step here without
    // crossing to another processor
    while (pendingCopies_.size())
    {
        DynamicList<colloidParticle*> copies;
        copies.transfer(pendingCopies_);
        for (colloidParticle* c : copies)
        {
            addParticle(c);
            if (!c->move(*this, td, dt))
            {
                deleteParticle(*c);
            }
        }
    }
}


void Foam::colloidCloud::parkAdsorbed()
{
    // (Removing the iterator's own particle is safe: the list's iterator
    // keeps its neighbours, as Cloud::move's deleteParticle relies on)
    for (colloidParticle& p : *this)
    {
        if (p.adsorbed())
        {
            parked_.append(this->remove(&p));
        }
    }
}


void Foam::colloidCloud::unpark() const
{
    // The cloud's list is the cloud's state, not the const interface's: a
    // write (const) reads it whole
    // (Not removeHead: v1912's leaves the list's head on its last link)
    colloidCloud& self = const_cast<colloidCloud&>(*this);
    for (colloidParticle& p : parked_)
    {
        self.addParticle(parked_.remove(&p));
    }
}


void Foam::colloidCloud::report() const
{
    Info<< "Cloud: particles " << accounting_.inDomain()
        << " adsorbed " << accounting_.adsorbed()
        << " exited " << accounting_.exited()
        << " injected " << accounting_.injected()
        << nl;

    if (collision_->active())
    {
        Info<< "Collisions: " << stepCollisions_ << " this step, "
            << accounting_.collisions() << " in all" << nl;
    }
}


bool Foam::colloidCloud::writeObject
(
    IOstream::streamFormat fmt,
    IOstream::versionNumber ver,
    IOstream::compressionType cmp,
    const bool valid
) const
{
    accounting_.check("a write");
    accounting_.write();
    unpark();
    return Cloud<colloidParticle>::writeObject(fmt, ver, cmp, valid);
}
