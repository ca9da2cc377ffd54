/*---------------------------------------------------------------------------*\
Class
    Foam::injectionModel

Description
    Run-time selectable injection of new particles (physics.md, Injection),
    chosen by the keyword `model` of the `injection` sub-dictionary of
    constant/particleProperties (`none` when absent).  A model decides how
    many particles enter over a time step (count()); this base class gives
    each one (in this order of random draws):

      - velocity     velocityMean + sqrt(velocityVariance)*N(0,1) per component
      - diameter     diameterMean + sqrt(diameterVariance)*N(0,1), redrawn
                     while <= 0 (a normal truncated at 0)
      - position     uniform in the box [boxMin, boxMax], redrawn while
                     outside the mesh; with `fluxWeighted true` (optional,
                     default false) its density is proportional to the
                     fluid speed |U| there, interpolated as the particles
                     see it (cellPoint): drawn uniformly and accepted with
                     probability |U|/Umax, Umax the largest cell or point
                     value of U in the cells that meet the box.  A box thin
                     along the flow is then a plane source of the flux a
                     uniform concentration carries, n |U| (a uniform box
                     gives n proportional to 1/|U| downstream)

    Supply layer (optional, poisson only): with `supplyLayer b` (> 0 [m])
    only positions whose surface lies within b of a wall (gap h <= b, the
    nearest wall face of any processor) are kept, and the rate is the
    scene's times `supplyFraction` f (0 < f <= 1), the share of the box's
    particles that fall in the layer (with fluxWeighted, its share of the
    flux; pycolloid computes it).  The particles injected are then those of
    the full box that land in the layer, at the same concentration: the
    particles beyond it, which cannot reach a wall before they leave, are
    not tracked.

    Every processor draws the same numbers (the generator is seeded without
    the processor number) and only the processor whose cell holds a point
    adds the particle, so a parallel run injects the particles of the
    serial run.  Particles are injected at the start of the step and move
    over the whole step.

SourceFiles
    injectionModel.C

\*---------------------------------------------------------------------------*/

#ifndef injectionModel_H
#define injectionModel_H

#include "dictionary.H"
#include "point.H"
#include "labelList.H"
#include "vector.H"
#include "Random.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "boundBox.H"
#include "interpolationCellPoint.H"
#include "scalarField.H"

namespace Foam
{

class colloidCloud;
class polyMesh;

class injectionModel
{
protected:

    // Protected Data

        //- Injection window [s]
        scalar start_;
        scalar end_;

        //- Opposite corners of the injection box [m]
        point boxMin_;
        point boxMax_;

        //- Velocity mean [m/s] and per-component variance [m^2/s^2]
        vector velocityMean_;
        scalar velocityVariance_;

        //- Diameter mean [m] and variance [m^2]
        scalar diameterMean_;
        scalar diameterVariance_;

        //- Position density proportional to the fluid speed (default false)
        bool fluxWeighted_;

        //- Supply layer: surfaces within supplyLayer_ of a wall (0: off),
        //  and the share of the box's particles in it
        scalar supplyLayer_;
        scalar supplyFraction_;

        //- Supply layer: the part of the box in each cell within reach of
        //  the layer (all processors, in processor order), the processor
        //  and local cell of each, and their cumulative measure (the
        //  product of the box's non-zero extents): positions are drawn in
        //  them, not in the whole box
        mutable List<boundBox> layerBoxes_;
        mutable labelList layerProcs_;
        mutable labelList layerCells_;
        mutable scalarField layerCumulative_;
        mutable bool layerFound_;

        //- Flux weighting: the flow as the particles see it and the bound
        //  of the acceptance, kept while the flow's cell values do not
        //  change (a frozen flow: built once, not every step)
        mutable autoPtr<interpolationCellPoint<vector>> speed_;
        mutable vectorField speedFlow_;
        mutable scalar speedMax_;

        //- The cells that meet the box (found at the first flux-weighted
        //  injection; the mesh does not change)
        mutable labelList boxCells_;
        mutable bool boxCellsFound_;


    // Protected Member Functions

        //- X rounded stochastically to a count: floor(X + u) with
        //  u uniform in [0, 1), so its mean is X's; clipped at 0
        static label roundedCount(const scalar X, Random& rnd);

        //- A Poisson(lambda) sample (Knuth's product of uniforms, in chunks
        //  of lambda <= 20; a sum of Poisson samples is Poisson)
        static label samplePoisson(const scalar lambda, Random& rnd);

        //- The cells of mesh whose bounding box meets the injection box
        const labelList& boxCells(const polyMesh& mesh) const;

        //- Read supplyLayer and supplyFraction (poisson only: a model
        //  calls it to accept them)
        void readSupplyLayer(const dictionary& dict);

        //- Find layerBoxes_ etc. (once)
        void findLayerRegion(const colloidCloud& cloud) const;

        //- A uniform point of the layer region: its index k in
        //  layerBoxes_ and the point
        label drawInLayer(Random& rnd, point& x) const;

        //- True when a sphere of diameter d at x in celli is in the supply
        //  layer (always without one)
        bool inSupplyLayer
        (
            const colloidCloud& cloud,
            const point& x,
            const label celli,
            const scalar d
        ) const;


public:

    //- Runtime type information
    TypeName("injectionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        injectionModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        //- Read the keys common to all models (none when readKeys is false)
        injectionModel(const dictionary& dict, const bool readKeys = true);

    virtual ~injectionModel() = default;


    // Member Functions

        //- False for `none`
        virtual bool active() const { return true; }

        //- Number of particles entering over [t0, t0 + dt] (the same on
        //  every processor)
        virtual label count
        (
            const scalar t0,
            const scalar dt,
            Random& rnd
        ) const = 0;

        //- Add this step's particles to the cloud; returns the number
        //  injected on all processors
        label inject
        (
            colloidCloud& cloud,
            const scalar t0,
            const scalar dt,
            Random& rnd
        ) const;
};

} // End namespace Foam

#endif
