/*---------------------------------------------------------------------------*\
Class
    Foam::colloidParticle

Description
    A solid colloidal sphere tracked through an incompressible flow
    (after OpenFOAM's solidParticle).  Forces: Schiller-Naumann drag,
    net gravity (weight minus buoyancy), the colloidal (DLVO) force of
    the nearest wall (physics.md, Particle equation of motion; Colloidal forces
    at a wall) and, when on, of the other particles (physics.md, Sphere-sphere
    forces, set by the cloud each step), combined in the drag-implicit update of
    Eq. 4.7; with two-way coupling the drag momentum is returned to the fluid
    cell (physics.md, Two-way coupling).  Wall collisions happen when the
    particle surface reaches a wall (physics.md, Wall collisions, Eqs. 4.46 and
    4.48).  An adsorbed particle (physics.md, Adsorption and surface coverage)
    stays where it is and remembers the wall patch it adsorbed on.

SourceFiles
    colloidParticleI.H
    colloidParticle.C
    colloidParticleIO.C

\*---------------------------------------------------------------------------*/

#ifndef colloidParticle_H
#define colloidParticle_H

#include "particle.H"
#include "IOstream.H"
#include "autoPtr.H"
#include "interpolationCellPoint.H"
#include "contiguous.H"
#include "mathematicalConstants.H"
#include "wallHydrodynamicsModel.H"
#include "selfInducedVelocity.H"

namespace Foam
{

class colloidCloud;
class colloidParticle;
Ostream& operator<<(Ostream&, const colloidParticle&);

class colloidParticle
:
    public particle
{
    // Private Types

        //- The nearest wall as the forces see it at the particle's position
        struct wallState
        {
            //- Patch of the nearest wall (-1 when none within reach)
            label patch = -1;
            //- Unit vector from the wall to the centre (zero when none)
            vector n = Zero;
            //- Colloidal force along n [N] (positive repulsive) and dF/dh
            scalar F = 0;
            scalar dFdh = 0;
            //- Hydrodynamic wall corrections
            wallHydrodynamicsModel::corrections lambda;
        };


    // Private Data (kept contiguous, written raw for parallel transfer)

        //- Diameter [m]
        scalar d_;

        //- 1 once adsorbed (physics.md, Adsorption and surface coverage), else
        //  0 (beside d_: the pair search reads the two alone from every
        //  particle)
        label adsorbed_;

        //- Index of the wall patch the particle adsorbed on, else -1
        label adsorbedPatch_;

        //- Velocity [m/s]
        vector U_;

        //- Surface-to-wall separation at the end of the last step [m]
        scalar h_;

        //- Colloidal force at the end of the last step [N]
        vector Fc_;

        //- Colloidal force of the other particles [N] (physics.md,
        //  Sphere-sphere forces), from the positions at the start of the step,
        //  held over the step
        vector Fp_;

        //- Brownian kick being spent over its sub-step [m/s], what remains
        //  of it after that sub-step, and the step fraction where the
        //  sub-step ends (0: none).  Kept across face crossings and
        //  processor transfers within a step; empty between steps (not
        //  written).
        vector Ub_;
        vector UbAfter_;
        scalar kickEnd_;

        //- Sub-steps taken in the current time step (seeds the Brownian
        //  draws; travels with the particle, is not written)
        label subStep_;

        //- The nearest wall the last probe found (its patch, -1 when none
        //  within reach; notProbed when the particle has been created,
        //  transferred or transformed since): a step starts where the last
        //  one ended, so its first probe would repeat the last one.  Not the
        //  hydrodynamic corrections: they follow from h_.
        vector wallNormal_;
        scalar wallForce_;
        scalar wallSlope_;
        label wallPatch_;

        static constexpr label notProbed = -2;

        //- With a self-induced velocity correction (two-way coupling): the
        //  amplitudes of the particle's own impulse history per decay rate
        //  (selfInducedVelocity), and the impulse it gave the fluid in this
        //  time step, not yet seen by the fluid.  They travel with the
        //  particle; not written (a resumed run starts a new history).
        selfInducedVelocity::modes selfModes_;
        vector selfImpulse_;

        //- Importance splitting (physics.md, Importance splitting): the
        //  statistical weight (1 without splitting), the level of the gap
        //  at the end of the last step, and the branch of random draws
        //  that tells a copy from its siblings (0: an original particle)
        scalar weight_;
        label level_;
        label branch_;


    // Private Member Functions

        //- The fluid velocity the drag sees: interpolated, less the
        //  particle's own disturbance when corrected (selfInducedVelocity),
        //  that of its source in cell sourceCell
        vector fluidVelocity
        (
            const colloidCloud& cloud,
            const interpolationCellPoint<vector>& UInterp,
            const label sourceCell
        ) const;

        //- Velocity change of a wall collision, Eqs. 4.46 and 4.48
        void collideWithWall(const vector& nw, const colloidCloud& cloud);


        //- What a velocity update found at the particle's new position
        struct updateResult
        {
            //- The nearest wall there
            wallState wall;
            //- Longest next sub-step as a fraction of the time step
            scalar maxFraction = 1;
        };

        //- Search the nearest wall (when the physics needs it): sets h_ and
        //  Fc_, returns the state the forces and the sub-steps use, and
        //  keeps it (lastWall)
        wallState probeWall(colloidCloud& cloud);

        //- What probeWall returned last, at this same position
        wallState lastWall(const colloidCloud& cloud) const;

        //- The nearest wall's state at the particle's position (probeWall
        //  without keeping it)
        wallState searchWall(colloidCloud& cloud);

        //- Stokes drag coefficient per unit mass Dc(Re -> 0) [1/s]
        scalar stokesDc(const colloidCloud& cloud) const;

        //- Drag-implicit velocity update over dt, Eq. 4.7, of a time step
        //  trackTime long.  With sub-stepping the colloidal force is
        //  linearised in the normal direction where dF/dh < 0 (its implicit
        //  part goes to the denominator, as drag's).  Near a wall the drag
        //  is a tensor.  With two-way coupling the drag momentum
        //  goes to the cloud (physics.md, Two-way coupling), into sourceCell.
        updateResult updateVelocity
        (
            colloidCloud& cloud,
            const label sourceCell,
            const vector& Uc,
            const vector& g,
            const scalar dt,
            const scalar trackTime
        );

        //- Draw the Brownian velocity kick of a sub-step tau long (physics.md,
        //  Brownian motion) at its start into Ub_: tau F_B/(m (1 + tau Dc
        //  lambda)) per wall direction, F_B with variance 2 k_B T m Dc
        //  lambda/tau, plus the drift of position-dependent diffusion;
        //  UbAfter_: Ub_ relaxed by the drag over tau
        void brownianKick
        (
            colloidCloud& cloud,
            const wallState& wall,
            const scalar tau,
            const scalar trackTime
        );

        //- End the kick's sub-step: U_ keeps what remains of the kick
        inline void endKick();

        //- physics.md, Importance splitting: split or roulette by the level
        //  of the gap now (between two kicks); false: removed by the roulette
        bool split(colloidCloud& cloud);

        //- Brownian bridge at an absorbing wall: a path that diffused from
        //  gap h0 to h1 over dt crossed the adsorption gap hA between its
        //  ends with probability exp(-(h0 - hA)(h1 - hA)/(D_perp dt))
        //  (the first passage of a Brownian bridge, e.g. Gobet 2000); true
        //  when a draw says it did
        bool bridgeCaptures
        (
            const colloidCloud& cloud,
            const wallState& wall,
            const scalar h0,
            const scalar dt
        ) const;

        //- Longest sub-step [fraction of trackTime] from the wall state,
        //  normal speed |un| and normal drag coefficient Dn [1/s]: the normal
        //  displacement at most subStepLength*min(h, decay length) (>= 0.1 nm
        //  or minSeparation); where dF/dh > 0 (treated explicitly) the
        //  stability bound dt^2 dF/dh/m <= (4 + 2 dt Dn)/4; with Brownian
        //  motion, kicks sigma = sqrt(2 D_perp dt) that change the colloidal
        //  energy by at most subStepEnergy k_B T, |F| sigma + |dF/dh| sigma^2/2
        //  <= subStepEnergy k_B T; at least 1/maxSubSteps
        scalar subStepFraction
        (
            const colloidCloud& cloud,
            const wallState& wall,
            const scalar un,
            const scalar Dn,
            const scalar trackTime
        ) const;


public:

    friend class Cloud<colloidParticle>;
    friend class importanceSplitting;

    //- Data passed to the tracking functions
    class trackingData
    :
        public particle::trackingData
    {
        //- Fluid velocity interpolated to the particle
        const interpolationCellPoint<vector>& UInterp_;

        //- Gravitational acceleration
        const vector g_;

    public:

        inline trackingData
        (
            const colloidCloud& cloud,
            const interpolationCellPoint<vector>& UInterp,
            const vector& g
        );

        inline const interpolationCellPoint<vector>& UInterp() const;

        inline const vector& g() const;
    };


    // Static Data Members

        //- Size in bytes of the fields
        static const std::size_t sizeofFields;


    // Constructors

        //- Construct from a position, diameter and velocity; the cell is
        //  searched for when celli is -1
        inline colloidParticle
        (
            const polyMesh& mesh,
            const vector& position,
            const label celli,
            const scalar d,
            const vector& U
        );

        //- Construct from Istream
        colloidParticle
        (
            const polyMesh& mesh,
            Istream& is,
            bool readFields = true,
            bool newFormat = true
        );

        virtual autoPtr<particle> clone() const
        {
            return autoPtr<particle>(new colloidParticle(*this));
        }

        //- Factory class to read-construct particles (parallel transfer)
        class iNew
        {
            const polyMesh& mesh_;

        public:

            iNew(const polyMesh& mesh) : mesh_(mesh) {}

            autoPtr<colloidParticle> operator()(Istream& is) const
            {
                return autoPtr<colloidParticle>::New(mesh_, is, true);
            }
        };


    // Member Functions

        // Access

            inline scalar d() const;
            inline scalar radius() const;
            inline const vector& U() const;
            inline vector& U();
            inline scalar h() const;
            inline const vector& Fc() const;
            inline const vector& Fp() const;
            inline vector& Fp();
            inline bool adsorbed() const;
            inline label adsorbedPatch() const;
            inline label& adsorbedPatch();
            //- Statistical weight (importance splitting; 1 without)
            inline scalar weight() const;
            //- Branch of the random draws (0: an original particle)
            inline label branch() const;

            //- Mass [kg] for particle density rhop
            inline scalar mass(const scalar rhop) const;

        // Tracking

            //- Move over trackTime; false if the particle left the domain
            bool move(colloidCloud&, trackingData&, const scalar trackTime);

        // Patch interactions

            //- Count particles that leave through open boundaries
            bool hitPatch(colloidCloud& cloud, trackingData& td);

            void hitProcessorPatch(colloidCloud& cloud, trackingData& td);

            //- A centre reaching a wall face (only if the surface test
            //  missed it) collides as at surface contact
            void hitWallPatch(colloidCloud& cloud, trackingData& td);

            virtual void transformProperties(const tensor& T);

            virtual void transformProperties(const vector& separation);

    // I-O

        static void readFields(Cloud<colloidParticle>& c);

        static void writeFields(const Cloud<colloidParticle>& c);

        friend Ostream& operator<<(Ostream&, const colloidParticle&);
};

template<> struct is_contiguous<colloidParticle> : std::true_type {};

} // End namespace Foam

#include "colloidParticleI.H"

#endif
