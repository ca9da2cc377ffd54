/*---------------------------------------------------------------------------*\
Class
    Foam::depositionTable

Description
    Adsorbed particles per wall patch and surface coverage (physics.md,
    Adsorption and surface coverage), theta = sum of pi a^2 over the particles
    adsorbed on a patch / its area, with the particle accounting, one row per
    time step in

        postProcessing/<cloud>/<startTime>/deposition.dat

    (a resumed run starts a folder named by its start time, as OpenFOAM's
    function objects do).  Columns, named by a header line starting "#":

        time  <patch>_count <patch>_coverage (each wall patch, mesh order)
        initial injected inDomain exited adsorbed

    Adsorbed particles never move (nor change processor), so each processor
    counts its adsorptions as they happen (add()) after counting the
    adsorbed particles it read (recount()): correct on resume and in
    parallel without visiting every particle each step.

SourceFiles
    depositionTable.C

\*---------------------------------------------------------------------------*/

#ifndef depositionTable_H
#define depositionTable_H

#include "Cloud.H"
#include "colloidParticle.H"
#include "OFstream.H"
#include "particleAccounting.H"

namespace Foam
{

class depositionTable
{
    // Private Data

        const polyMesh& mesh_;

        const word cloudName_;

        //- Wall patch indices, in mesh order
        labelList wallPatches_;

        //- Column of each mesh patch in wallPatches_, -1 if not a wall
        labelList column_;

        //- Wall patch areas (all processors) [m^2]
        scalarField areas_;

        //- This processor: adsorbed particles per wall patch, their area
        //  pi a^2, and all adsorbed particles (with or without a patch)
        scalarField localCounts_;
        scalarField localAreas_;
        label localAdsorbed_;

        //- Adsorbed particles per wall patch (all processors), weighted
        //  (physics.md, Importance splitting; 1 each without)
        scalarField counts_;

        //- Surface coverage per wall patch
        scalarField coverage_;

        //- The table (master only, opened at the first row)
        autoPtr<OFstream> file_;


public:

    // Constructors

        depositionTable(const polyMesh& mesh, const word& cloudName);


    // Member Functions

        const labelList& wallPatches() const { return wallPatches_; }
        const scalarField& counts() const { return counts_; }
        const scalarField& coverage() const { return coverage_; }

        //- Count the adsorbed particles of the cloud afresh
        void recount(const Cloud<colloidParticle>& cloud);

        //- A particle of radius a and weight w adsorbed on mesh patch
        //  patchi
        void add(const label patchi, const scalar a, const scalar w);

        //- Adsorbed particles on this processor
        label localAdsorbed() const { return localAdsorbed_; }

        //- Gather the per-patch counts and coverage of all processors
        void update();

        //- This processor's per-patch counts then areas, to be summed over
        //  the processors (update() in two halves, for one reduction)
        label nSums() const { return 2*counts_.size(); }
        void localSums(scalar* sums) const;

        //- Take the counts and coverage from those sums over all processors
        void setSums(const scalar* sums);

        //- Append the row of the current time (master)
        void write(const particleAccounting& accounting);
};

} // End namespace Foam

#endif
