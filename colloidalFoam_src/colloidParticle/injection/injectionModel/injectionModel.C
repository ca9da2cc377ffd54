#include "injectionModel.H"
#include "colloidCloud.H"
#include "ListOps.H"
#include "volFields.H"
#include "interpolationCellPoint.H"
#include <algorithm>

namespace Foam
{
    defineTypeNameAndDebug(injectionModel, 0);
    defineRunTimeSelectionTable(injectionModel, dictionary);
}


namespace
{
    //- Draws of a position before the box is declared outside the mesh
    const Foam::label maxPositionRounds = 1000;

    //- cellPoint interpolation that shows its point values (the bound of
    //  the flux-weighted acceptance)
    class speedInterpolation
    :
        public Foam::interpolationCellPoint<Foam::vector>
    {
    public:
        using Foam::interpolationCellPoint<Foam::vector>::interpolationCellPoint;

        const Foam::pointVectorField& pointValues() const
        {
            return psip_;
        }
    };

    //- A particle of this radius centred at x is clear of every wall
    //  (surface separation h > 0, as the initial list requires): a draw that
    //  is not is drawn again.  The wall faces of all processors are known to
    //  every processor, so every processor decides alike
    bool clearOfWalls
    (
        const Foam::colloidCloud& cloud,
        const Foam::point& x,
        const Foam::label celli,
        const Foam::scalar radius
    )
    {
        const auto wall = cloud.walls().nearest(x, celli, radius);
        return !wall.found || wall.distance > radius;
    }

    void refuse
    (
        const Foam::dictionary& dict,
        const char* key,
        const Foam::scalar value,
        const char* need
    )
    {
        FatalIOErrorInFunction(dict)
            << "injection " << key << " " << value << " in " << dict.name()
            << ": need " << need << Foam::exit(Foam::FatalIOError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::injectionModel::injectionModel
(
    const dictionary& dict,
    const bool readKeys
)
:
    start_(0),
    end_(0),
    boxMin_(Zero),
    boxMax_(Zero),
    velocityMean_(Zero),
    velocityVariance_(0),
    diameterMean_(0),
    diameterVariance_(0),
    fluxWeighted_(false),
    supplyLayer_(0),
    supplyFraction_(1),
    layerBoxes_(),
    layerProcs_(),
    layerCells_(),
    layerCumulative_(),
    layerFound_(false),
    speed_(),
    speedFlow_(),
    speedMax_(0),
    boxCells_(),
    boxCellsFound_(false)
{
    if (!readKeys)
    {
        return;
    }

    start_ = dict.get<scalar>("start");
    end_ = dict.get<scalar>("end");
    boxMin_ = dict.get<point>("boxMin");
    boxMax_ = dict.get<point>("boxMax");
    velocityMean_ = dict.get<vector>("velocityMean");
    velocityVariance_ = dict.get<scalar>("velocityVariance");
    diameterMean_ = dict.get<scalar>("diameterMean");
    diameterVariance_ = dict.get<scalar>("diameterVariance");
    fluxWeighted_ = dict.getOrDefault<bool>("fluxWeighted", false);

    if (dict.found("supplyLayer") && dict.get<word>("model") != "poisson")
    {
        FatalIOErrorInFunction(dict)
            << "injection supplyLayer " << dict.get<scalar>("supplyLayer")
            << " in " << dict.name() << ": only with model poisson (model "
            << dict.get<word>("model") << ")" << exit(FatalIOError);
    }
    if (end_ < start_)
    {
        refuse(dict, "end", end_, "end >= start");
    }
    for (direction i = 0; i < vector::nComponents; ++i)
    {
        if (boxMax_[i] < boxMin_[i])
        {
            FatalIOErrorInFunction(dict)
                << "injection boxMax " << boxMax_ << " in " << dict.name()
                << ": need boxMax >= boxMin " << boxMin_
                << " in every component" << exit(FatalIOError);
        }
    }
    if (velocityVariance_ < 0)
    {
        refuse(dict, "velocityVariance", velocityVariance_, ">= 0");
    }
    if (diameterMean_ <= 0)
    {
        refuse(dict, "diameterMean", diameterMean_, "> 0");
    }
    if (diameterVariance_ < 0)
    {
        refuse(dict, "diameterVariance", diameterVariance_, ">= 0");
    }
}



// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::label Foam::injectionModel::roundedCount(const scalar X, Random& rnd)
{
    const scalar u = min(rnd.sample01<scalar>(), 1 - SMALL);
    const scalar n = std::floor(X + u);
    return n > 0 ? label(min(n, scalar(labelMax/2))) : 0;
}


Foam::label Foam::injectionModel::samplePoisson
(
    const scalar lambda,
    Random& rnd
)
{
    label n = 0;
    scalar rest = lambda;
    while (rest > 0)
    {
        const scalar chunk = min(rest, scalar(20));
        rest -= chunk;

        const scalar L = std::exp(-chunk);
        scalar p = rnd.sample01<scalar>();
        while (p > L)
        {
            ++n;
            p *= rnd.sample01<scalar>();
        }
    }
    return n;
}


const Foam::labelList& Foam::injectionModel::boxCells
(
    const polyMesh& mesh
) const
{
    if (!boxCellsFound_)
    {
        const pointField& points = mesh.points();
        const labelListList& cellPoints = mesh.cellPoints();
        DynamicList<label> found;
        forAll(cellPoints, celli)
        {
            point lo(point::uniform(GREAT));
            point hi(point::uniform(-GREAT));
            for (const label pointi : cellPoints[celli])
            {
                lo = min(lo, points[pointi]);
                hi = max(hi, points[pointi]);
            }
            bool meets = true;
            for (direction i = 0; i < vector::nComponents; ++i)
            {
                meets = meets && lo[i] <= boxMax_[i] && hi[i] >= boxMin_[i];
            }
            if (meets)
            {
                found.append(celli);
            }
        }
        boxCells_.transfer(found);
        boxCellsFound_ = true;
    }
    return boxCells_;
}


void Foam::injectionModel::readSupplyLayer(const dictionary& dict)
{
    supplyLayer_ = dict.getOrDefault<scalar>("supplyLayer", 0);
    if (!dict.found("supplyLayer"))
    {
        if (dict.found("supplyFraction"))
        {
            refuse
            (
                dict, "supplyFraction", dict.get<scalar>("supplyFraction"),
                "a supplyLayer too (or no supplyFraction)"
            );
        }
        return;
    }
    if (!(supplyLayer_ > 0))
    {
        refuse(dict, "supplyLayer", supplyLayer_, "> 0 [m]");
    }
    supplyFraction_ = dict.get<scalar>("supplyFraction");
    if (!(supplyFraction_ > 0 && supplyFraction_ <= 1))
    {
        refuse(dict, "supplyFraction", supplyFraction_, "0 < f <= 1");
    }
    Info<< "Injection: supply layer " << supplyLayer_ << " m from the walls,"
        << " " << supplyFraction_ << " of the box's particles";
    if (dict.found("supplyLeak"))
    {
        Info<< "; share of the deposition from beyond it "
            << dict.get<scalar>("supplyLeak");
    }
    Info<< endl;
}


void Foam::injectionModel::findLayerRegion(const colloidCloud& cloud) const
{
    if (layerFound_)
    {
        return;
    }
    const polyMesh& mesh = cloud.pMesh();
    const pointField& points = mesh.points();
    const labelListList& cellPoints = mesh.cellPoints();
    const boundBox box(boxMin_, boxMax_);
    // The largest radius drawn in practice (5 standard deviations)
    const scalar radius = 0.5*(diameterMean_ + 5*sqrt(diameterVariance_));

    DynamicList<boundBox> boxes;
    DynamicList<label> cells;
    for (const label celli : boxCells(mesh))
    {
        boundBox bb(points, cellPoints[celli], false);
        // A cell some of whose points may lie within the layer: its centre
        // within the layer plus the cell's half diagonal of a wall
        const scalar reach = supplyLayer_ + radius + 0.5*mag(bb.span());
        if (!cloud.walls().nearest(bb.centre(), celli, reach).found)
        {
            continue;
        }
        bb.min() = max(bb.min(), box.min());
        bb.max() = min(bb.max(), box.max());
        if (bb.valid())
        {
            boxes.append(bb);
            cells.append(celli);
        }
    }

    // The same list on every processor, in processor order
    List<List<boundBox>> allBoxes(Pstream::nProcs());
    List<labelList> allCells(Pstream::nProcs());
    allBoxes[Pstream::myProcNo()] = boxes;
    allCells[Pstream::myProcNo()] = cells;
    Pstream::gatherList(allBoxes);
    Pstream::scatterList(allBoxes);
    Pstream::gatherList(allCells);
    Pstream::scatterList(allCells);

    DynamicList<boundBox> gBoxes;
    DynamicList<label> gProcs, gCells;
    DynamicList<scalar> cumulative;
    scalar sum = 0;
    forAll(allBoxes, proci)
    {
        forAll(allBoxes[proci], k)
        {
            const boundBox& bb = allBoxes[proci][k];
            scalar measure = 1;
            for (direction i = 0; i < vector::nComponents; ++i)
            {
                if (boxMax_[i] > boxMin_[i])
                {
                    measure *= bb.max()[i] - bb.min()[i];
                }
            }
            sum += measure;
            gBoxes.append(bb);
            gProcs.append(proci);
            gCells.append(allCells[proci][k]);
            cumulative.append(sum);
        }
    }
    if (!(sum > 0))
    {
        FatalErrorInFunction
            << "injection box " << boxMin_ << " " << boxMax_
            << ": no part of it lies within supplyLayer " << supplyLayer_
            << " of a wall" << exit(FatalError);
    }
    layerBoxes_.transfer(gBoxes);
    layerProcs_.transfer(gProcs);
    layerCells_.transfer(gCells);
    layerCumulative_.transfer(cumulative);
    layerCumulative_ /= sum;
    layerFound_ = true;
}


Foam::label Foam::injectionModel::drawInLayer(Random& rnd, point& x) const
{
    const scalar u = rnd.sample01<scalar>();
    const label k = min
    (
        label
        (
            std::upper_bound
            (
                layerCumulative_.cbegin(), layerCumulative_.cend(), u
            )
          - layerCumulative_.cbegin()
        ),
        layerCumulative_.size() - 1
    );
    x = rnd.position<vector>(layerBoxes_[k].min(), layerBoxes_[k].max());
    return k;
}


bool Foam::injectionModel::inSupplyLayer
(
    const colloidCloud& cloud,
    const point& x,
    const label celli,
    const scalar d
) const
{
    if (supplyLayer_ <= 0)
    {
        return true;
    }
    // Centre within a radius plus the layer of a wall face
    return cloud.walls().nearest(x, celli, 0.5*d + supplyLayer_).found;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::injectionModel::inject
(
    colloidCloud& cloud,
    const scalar t0,
    const scalar dt,
    Random& rnd
) const
{
    const label n = count(t0, dt, rnd);
    if (n <= 0)
    {
        return 0;
    }

    const polyMesh& mesh = cloud.pMesh();
    const scalar sigmaU = sqrt(velocityVariance_);
    const scalar sigmaD = sqrt(diameterVariance_);

    vectorField U(n);
    scalarField d(n);
    forAll(U, i)
    {
        U[i] = velocityMean_ + sigmaU*rnd.GaussNormal<vector>();

        // physics.md, Injection: diameters are never <= 0
        label tries = 0;
        do
        {
            d[i] = diameterMean_ + sigmaD*rnd.GaussNormal<scalar>();
        } while (d[i] <= 0 && ++tries < 1000);

        if (d[i] <= 0)
        {
            FatalErrorInFunction
                << "cannot draw a positive diameter from diameterMean "
                << diameterMean_ << ", diameterVariance " << diameterVariance_
                << exit(FatalError);
        }
    }

    // Flux weighting: the fluid speed where the particles see it, and its
    // largest value in the cells that meet the box (the cellPoint
    // interpolant lies between a cell's centre and point values); found
    // again only when the flow changed
    if (supplyLayer_ > 0)
    {
        findLayerRegion(cloud);
    }
    if (fluxWeighted_)
    {
        const volVectorField& Uf = mesh.lookupObject<volVectorField>("U");
        const bool changed = returnReduce
        (
            !speed_.valid()
         || speedFlow_.size() != Uf.size()
         || speedFlow_ != Uf.primitiveField(),
            orOp<bool>()
        );
        if (changed)
        {
            speedInterpolation* speed = new speedInterpolation(Uf);
            speed_.reset(speed);
            speedFlow_ = Uf.primitiveField();
            const pointVectorField& Up = speed->pointValues();
            const labelListList& cellPoints = mesh.cellPoints();
            // With a supply layer the bound over its cells (all drawn)
            labelList localLayerCells;
            if (supplyLayer_ > 0)
            {
                DynamicList<label> mine;
                forAll(layerCells_, k)
                {
                    if (layerProcs_[k] == Pstream::myProcNo())
                    {
                        mine.append(layerCells_[k]);
                    }
                }
                localLayerCells.transfer(mine);
            }
            scalar largest = 0;
            for
            (
                const label celli
              : (supplyLayer_ > 0 ? localLayerCells : boxCells(mesh))
            )
            {
                largest = max(largest, mag(Uf[celli]));
                for (const label pointi : cellPoints[celli])
                {
                    largest = max(largest, mag(Up[pointi]));
                }
            }
            speedMax_ = returnReduce(largest, maxOp<scalar>());
        }
        if (!(speedMax_ > 0))
        {
            FatalErrorInFunction
                << "injection box " << boxMin_ << " " << boxMax_
                << ": fluxWeighted, but the fluid is at rest in the box"
                << " (|U| = 0 in every cell that meets it)"
                << exit(FatalError);
        }
    }
    const scalar speedMax = speedMax_;
    const interpolationCellPoint<vector>* speed = speed_.get();

    // Positions: every processor draws the same points (and, flux-weighted,
    // the same acceptance numbers); the processor whose cell holds a point
    // (and accepts it) adds it (the highest one if several do)
    pointField x(n);
    labelList cells(n, -1);
    labelList owner(n, -1);
    labelList todo(identity(n));

    for (label round = 0; todo.size(); ++round)
    {
        if (round == maxPositionRounds)
        {
            FatalErrorInFunction
                << "injection box " << boxMin_ << " " << boxMax_
                << ": " << todo.size() << " of " << n << " positions still"
                << " outside the mesh or within a particle radius of a wall"
                << (fluxWeighted_ ? " (or rejected by the flux weighting)" : "")
                << " after " << maxPositionRounds
                << " draws; does the box overlap the mesh"
                << (fluxWeighted_ ? ", does the fluid move there" : "")
                << " and leave room for the particles' radii at the walls"
                << " (diameterMean, diameterVariance)?"
                << exit(FatalError);
        }

        labelList found(todo.size(), -1);
        forAll(todo, k)
        {
            const label i = todo[k];
            label layerk = -1;
            if (supplyLayer_ > 0)
            {
                layerk = drawInLayer(rnd, x[i]);
            }
            else
            {
                x[i] = rnd.position<vector>(boxMin_, boxMax_);
            }
            const scalar accept =
                fluxWeighted_ ? rnd.sample01<scalar>()*speedMax : 0;
            if (layerk >= 0)
            {
                // Drawn in the part of the box in layer cell layerk: kept
                // by its processor when the point lies in that cell (a
                // point on a shared face counts for one cell only)
                const label celli = layerCells_[layerk];
                cells[i] =
                    layerProcs_[layerk] == Pstream::myProcNo()
                 && mesh.pointInCell(x[i], celli)
                  ? celli : -1;
            }
            else
            {
                cells[i] = mesh.findCell(x[i]);
            }
            if
            (
                cells[i] >= 0
             && clearOfWalls(cloud, x[i], cells[i], 0.5*d[i])
             && inSupplyLayer(cloud, x[i], cells[i], d[i])
             && (
                    !fluxWeighted_
                 || accept < mag(speed->interpolate(x[i], cells[i]))
                )
            )
            {
                found[k] = Pstream::myProcNo();
            }
        }
        Pstream::listCombineGather(found, maxEqOp<label>());
        Pstream::listCombineScatter(found);

        DynamicList<label> again;
        forAll(todo, k)
        {
            if (found[k] < 0)
            {
                again.append(todo[k]);
            }
            owner[todo[k]] = found[k];
        }
        todo.transfer(again);
    }

    forAll(x, i)
    {
        if (owner[i] == Pstream::myProcNo())
        {
            cloud.addParticle
            (
                new colloidParticle(mesh, x[i], cells[i], d[i], U[i])
            );
        }
    }

    return n;
}
