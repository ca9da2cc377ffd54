/*---------------------------------------------------------------------------*\
Class
    Foam::colloidCloud

Description
    The cloud of colloidal particles: reads constant/particleProperties
    (docs/particleProperties.md), holds the run-time selected colloidal
    force, collision and injection models, Brownian motion, the wall
    hydrodynamics model, the wall search and the two-way coupling source.
    Each time step (move()): inject (physics.md, Injection), find the
    particle-particle colloidal forces when on (physics.md, Sphere-sphere
    forces, pairForces()), track with drag (hindered near walls), gravity, DLVO
    and Brownian forces, wall collisions and adsorption (physics.md),
    sub-stepped near walls, collide particle pairs (physics.md, Particle
    collisions), then count deposition and check the particle accounting.

    Particle-particle forces (`colloidal { particleParticle true; }`): the
    sphere-sphere DLVO (and hydrophobic) forces of every pair within the
    cutoff, h < cutoff*(d_i + d_j)/2, from the positions at the start of
    the step, held over the step as an explicit force of each mobile
    particle (as the thesis's wall force: dt must stay well below
    3 pi mu d/|dF/dh| at the pair's well).  Adsorbed
    particles exert them but do not move.  In parallel the pairs straddling
    processor boundaries are included (pairNeighbours).

    Random numbers: each step and purpose (injection) gets an OpenFOAM
    Random seeded from a hash of the case's `seed` and the time-step index,
    so a run is reproducible, a resumed run continues the sequence of an
    uninterrupted one, and injection draws the same numbers on every
    processor.  Brownian draws hash the particle's identity and sub-step,
    and a collision's the global ids of its pair, so they do not depend on
    the decomposition either.

SourceFiles
    colloidCloud.C

\*---------------------------------------------------------------------------*/

#ifndef colloidCloud_H
#define colloidCloud_H

#include "Cloud.H"
#include "colloidParticle.H"
#include "IOdictionary.H"
#include "volFields.H"
#include "wallDistance.H"
#include "colloidalForces.H"
#include "collisionModel.H"
#include "injectionModel.H"
#include "momentumCoupling.H"
#include "selfInducedVelocity.H"
#include "particleAccounting.H"
#include "depositionTable.H"
#include "brownianMotion.H"
#include "wallHydrodynamicsModel.H"
#include "pairNeighbours.H"
#include "importanceSplitting.H"

namespace Foam
{

class fvMesh;

class colloidCloud
:
    public Cloud<colloidParticle>
{
    // Private Data

        const fvMesh& mesh_;

        IOdictionary particleProperties_;

        //- Particle density [kg/m^3]
        const scalar rhop_;

        //- Wall restitution (normal) and tangential damping, physics.md, Wall
        //  collisions
        const scalar e_;
        const scalar mu_;

        //- Fluid density [kg/m^3] and kinematic viscosity [m^2/s], physics.md,
        //  Fluid
        const scalar rho_;
        const scalar nu_;

        //- Colloidal sub-dictionary (empty when absent)
        const dictionary colloidalDict_;

        //- DLVO models, cutoff and force limit (physics.md, Cutoff and force
        //  limit)
        const colloidalForces colloidal_;

        //- Near-wall sub-stepping and the implicit (linearised) colloidal
        //  force of the update; off: the thesis's explicit force
        const bool subStepping_;

        //- Normal displacement per sub-step <= subStepLength times
        //  min(h, decay length of the force), never below 0.1 nm (or minSeparation)
        const scalar subStepLength_;

        //- With Brownian motion: a kick changes the colloidal energy by at
        //  most subStepEnergy k_B T
        const scalar subStepEnergy_;

        //- At most this many sub-steps per particle and time step
        const label maxSubSteps_;

        //- The displacement bound's length: the models' decay length
        //  (`subStepScale decay`, the default) or the larger of it and the
        //  force's own |F/(dF/dh)| (`force`)
        const bool forceScaleBound_;

        //- Adsorption (physics.md, Adsorption and surface coverage)
        const bool adsorption_;
        const scalar H0_;

        wallDistance walls_;

        //- Seed of the random generators
        const label seed_;

        //- Brownian motion (physics.md, Brownian motion)
        const brownianMotion brownian_;

        //- Hydrodynamic wall corrections of drag and diffusion
        autoPtr<wallHydrodynamicsModel> hydrodynamics_;

        //- Particle-particle collisions (physics.md, Particle collisions)
        autoPtr<collisionModel> collision_;

        //- The pairs of the particle-particle forces (physics.md, Sphere-sphere
        //  forces)
        pairNeighbours forceNeighbours_;

        //- The collision model's pair search, noting the particles as they
        //  end their move (null: none)
        pairNeighbours* const movedNotes_;

        //- Injection (physics.md, Injection)
        autoPtr<injectionModel> injection_;

        //- Two-way momentum coupling (physics.md, Two-way coupling)
        momentumCoupling coupling_;

        //- The correction of the particles' own disturbance of the fluid
        //  velocity under two-way coupling
        selfInducedVelocity selfInduced_;

        //- The flow of this step was solved with the particles' momentum
        //  source of the previous one, so it holds their own disturbance
        //  (false once a steady flow is frozen: nothing to correct)
        bool flowHoldsSource_;

        //- Importance splitting near the walls (physics.md, Importance
        //  splitting)
        const importanceSplitting splitting_;
        //- The copies made in this step's particle loop, moved after it
        //  (OpenFOAM's loop would miss copies appended after its last
        //  particle)
        DynamicList<colloidParticle*> pendingCopies_;
        //- Particle accounting over the case's history
        particleAccounting accounting_;

        //- Per-patch deposition table (physics.md, Adsorption and surface
        //  coverage)
        depositionTable deposition_;

        //- Collisions in the last time step (all processors)
        label stepCollisions_;

        //- Whether the particle Courant number warning was given
        bool warnedCourant_;

        //- Largest particle Courant number noted in this step
        scalar stepCourant_;

        //- Whether any physics needs the wall separation (see
        //  needsWallDistance), and the separation it needs per unit radius
        //  (see wallReach): fixed at construction, asked per sub-step
        const bool needsWalls_;
        const scalar reachPerRadius_;

        //- Whether the wall search was told the particles' reach
        bool reachExpected_;

        //- Particles are put in the order of their cells every this many
        //  time steps (0: never), when there are at least sortMin_ on the
        //  processor (particleProperties sortInterval, sortMin)
        const label sortInterval_;
        const label sortMin_;

        //- Adsorbed particles are parked (parkAdsorbed; particleProperties
        //  parkAdsorbed, default true: false only to measure what it saves)
        const bool parkAdsorbed_;

        //- Buffers of sortByCell
        List<colloidParticle*> sorted_;

        //- The interpolation of the flow of the last move(): O(cells) to
        //  build, kept while the flow is frozen
        autoPtr<interpolationCellPoint<vector>> UInterp_;
        labelList cellStart_;

        //- Adsorbed particles taken out of the cloud's list (parkAdsorbed):
        //  they never move again, and while nothing reads them per step the
        //  step's loops need not visit them.  Put back for every write
        //  (writeObject: written, and read back, as any particle)
        mutable IDLList<colloidParticle> parked_;


    // Private Member Functions

        colloidCloud(const colloidCloud&) = delete;
        void operator=(const colloidCloud&) = delete;

        //- A generator for this time step and purpose (see Description)
        Random stepRandom(const label purpose, const bool perProcessor) const;

        //- The hash of seed, the time-step index, a purpose and a
        //  particle's identity and branch (0: left out), that its draws are
        //  seeded from
        std::uint64_t identityHash
        (
            const label purpose,
            const label origProc,
            const label origId,
            const label branch
        ) const;

        //- Patch of the nearest wall of adsorbed particles read without one
        void findAdsorbedPatches();

        //- Move the copies importance splitting made in this step to its
        //  end (copies of copies too)
        void moveCopies(colloidParticle::trackingData& td, const scalar dt);

        //- Set every particle's particle-particle colloidal force Fp
        //  (physics.md, Sphere-sphere forces) from the current positions
        void pairForces();

        //- Whether adsorbed particles can be parked: no particle-particle
        //  forces or collisions, the only physics that reads them after
        //  they adsorbed
        bool parksAdsorbed() const
        {
            return
                parkAdsorbed_
             && !collision_->active() && !colloidal_.particleParticle();
        }

        //- Move the adsorbed particles of the cloud's list to parked_ (at
        //  the end of a step: the next steps' loops run over the mobile
        //  ones alone; the random draws go by identity, so nothing else
        //  changes)
        void parkAdsorbed();

        //- Put the parked particles back at the end of the cloud's list
        void unpark() const;

        //- Relink the particles in the order of their cells (counting sort,
        //  or a comparison sort for few particles on a large mesh)
        void sortByCell();

        //- The step's totals over all processors in one reduction: the
        //  particle Courant number, collisions, accounting, deposition
        void reduceStepTotals(const label nCollisions);

        //- Warn (once) when a particle crossed more than a cell length in
        //  the step: particle Courant number |U| dt / V_cell^(1/3) > 1,
        //  Co the largest noted by noteCourant over all processors
        void checkCourant(const scalar Co);


public:

    //- The purpose hashed into the Brownian draws (colloidCloud.C's
    //  randomPurpose brownianDraws)
    static constexpr label brownianPurpose = 3;

    // Constructors

        //- Construct from the mesh and the fluid's constant properties
        colloidCloud
        (
            const fvMesh& mesh,
            const scalar rho,
            const scalar nu,
            const word& cloudName = "colloidCloud",
            bool readFields = true
        );


    // Member Functions

        // Access

            const fvMesh& mesh() const { return mesh_; }
            scalar rhop() const { return rhop_; }
            scalar e() const { return e_; }
            scalar mu() const { return mu_; }
            scalar rho() const { return rho_; }
            scalar nu() const { return nu_; }
            const wallDistance& walls() const { return walls_; }
            const colloidalForces& colloidal() const { return colloidal_; }
            const dictionary& particleProperties() const
            {
                return particleProperties_;
            }
            momentumCoupling& coupling() { return coupling_; }
            const momentumCoupling& coupling() const { return coupling_; }
            const selfInducedVelocity& selfInduced() const
            {
                return selfInduced_;
            }

            //- The particles' own disturbance is corrected in this step:
            //  two-way coupling with a correction, and a flow solved with
            //  their source (physics.md, Two-way coupling: self-induced
            //  velocity)
            bool correctsSelfInduced() const
            {
                return selfInduced_.active() && flowHoldsSource_;
            }
            const particleAccounting& accounting() const { return accounting_; }
            const depositionTable& deposition() const { return deposition_; }
            const brownianMotion& brownian() const { return brownian_; }
            const wallHydrodynamicsModel& hydrodynamics() const
            {
                return *hydrodynamics_;
            }

            //- The generator of a particle's Brownian draws in sub-step
            //  subStep of this time step (a splitMixRandom): seeded from a
            //  hash of seed, the time-step index, and the particle's
            //  (origProc, origId), branch (a copy's of importance splitting;
            //  0 leaves the hash of an original particle as it was) and
            //  sub-step (see brownianMotion)
            //  (purpose: another stream of draws per sub-step, the
            //  roulette's)
            splitMixRandom particleRandom
            (
                const label origProc,
                const label origId,
                const label branch,
                const label subStep,
                const label purpose = brownianPurpose
            ) const;
            //- The branch of copy number copy (>= 1) of a particle split
            //  after sub-step subStep of this time step: a hash of the step
            //  and the particle's identity and branch, never 0
            label copyBranch
            (
                const colloidParticle& p,
                const label subStep,
                const label copy
            ) const;
            //- The generator of a particle's Russian roulette after sub-step
            //  subStep of this time step
            splitMixRandom rouletteRandom
            (
                const colloidParticle& p,
                const label subStep
            ) const;
            const importanceSplitting& splitting() const { return splitting_; }

            //- The generator of the collision of the particles of global ids
            //  id1 < id2 (origProc in the high, origId in the low 32 bits)
            //  in this time step: seeded from a hash of seed, the time-step
            //  index and both ids, so it does not depend on the processor
            Random pairRandom
            (
                const std::uint64_t id1,
                const std::uint64_t id2
            ) const;

            //- Whether particles need their wall separation each sub-step
            bool needsWallDistance() const { return needsWalls_; }

            //- A particle ended its move this step on this processor
            void noteMoved(const colloidParticle& p)
            {
                if (movedNotes_)
                {
                    movedNotes_->noteMoved(p);
                }
            }

            //- Centre-to-wall distance within which a particle of radius a
            //  needs its nearest wall: the colloidal cutoff (h < cutoff*d)
            //  and the adsorption threshold (h <= H0*a).  Further away the
            //  wall search does no work and reports no wall.
            scalar wallReach(const scalar a) const
            {
                // Round-off margin: h = distance - a is compared with the
                // cutoff
                return (a + reachPerRadius_*a)*(1 + 1e-12);
            }

            //- Near-wall sub-steps and implicit colloidal force
            bool subStepping() const
            {
                return subStepping_ && colloidal_.active();
            }
            scalar subStepLength() const { return subStepLength_; }
            scalar subStepEnergy() const { return subStepEnergy_; }
            label maxSubSteps() const { return maxSubSteps_; }
            bool forceScaleBound() const { return forceScaleBound_; }

            //- Colloidal force magnitude (positive repulsive) on a sphere of
            //  radius a at separation h: VdW + EDL, zero outside the cutoff,
            //  clipped to the force limit (physics.md, Cutoff and force limit,
            //  Algorithm 4)
            scalar colloidalForce(const scalar h, const scalar a) const
            {
                return colloidal_.force(h, a);
            }

            //- True when a particle at separation h is adsorbed (physics.md,
            //  Adsorption and surface coverage)
            bool adsorbs(const scalar h, const scalar a) const
            {
                return adsorption_ && h <= H0_*a;
            }

            //- The separation below which a particle of radius a is
            //  adsorbed (-1 without adsorption)
            scalar adsorptionGap(const scalar a) const
            {
                return adsorption_ ? H0_*a : scalar(-1);
            }

        // Accounting

            void countExited() { accounting_.countExited(); }

            //- A copy made by importance splitting in this step: it joins
            //  the cloud and ends the step once the others have moved
            void addCopy(colloidParticle* copy)
            {
                pendingCopies_.append(copy);
                accounting_.countSplit(1, 0);
            }
            //- A particle removed by importance splitting's roulette
            void countCulled() { accounting_.countSplit(0, 1); }

            //- A particle crossed several cells in a step: its Courant
            //  number |U| dt / V_cell^(1/3) (noted only then, so that the
            //  check costs nothing per particle)
            void noteCourant(const scalar Co)
            {
                stepCourant_ = max(stepCourant_, Co);
            }

            //- A particle of radius a and weight w adsorbed on mesh patch
            //  patchi
            void countAdsorbed(const label patchi, const scalar a, scalar w)
            {
                deposition_.add(patchi, a, w);
            }

        // Evolution

            //- One time step of the cloud in the fluid velocity U: inject,
            //  track, collide, count deposition, check the accounting.
            //  flowChanged false: U is the field of the previous call,
            //  unchanged (a frozen flow), and its interpolation is reused;
            //  it then holds none of the particles' recent impulses, so
            //  their self-induced velocity is not corrected either.
            void move
            (
                const volVectorField& U,
                const vector& g,
                const bool flowChanged = true
            );

            //- Explicit momentum source of the particles for the fluid's
            //  momentum equation [m/s^2] (zero with one-way coupling)
            tmp<volVectorField::Internal> momentumSource() const
            {
                return coupling_.source();
            }

            //- Print particle counts (parsed by pycolloid's progress bar):
            //  "Cloud: particles N adsorbed N exited N injected N"
            void report() const;

        // I-O

            //- Write the particles, the accounting, and check it
            bool writeObject
            (
                IOstream::streamFormat fmt,
                IOstream::versionNumber ver,
                IOstream::compressionType cmp,
                const bool valid
            ) const override;
};

} // End namespace Foam

#endif
