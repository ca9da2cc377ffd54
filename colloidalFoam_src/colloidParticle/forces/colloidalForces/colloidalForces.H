/*---------------------------------------------------------------------------*\
Class
    Foam::colloidalForces

Description
    The DLVO particle-wall force of physics.md, Colloidal forces at a wall as
    the solver applies it: the run-time selected Van der Waals, double-layer and
    hydrophobic (physics.md, Hydrophobic force) models of the `colloidal`
    dictionary, summed, evaluated only for 0 < h < cutoff*d and clipped to |F|
    <= forceLimit (Algorithm 4 of the thesis).  Shared by
    colloidCloud and the colloidForceTable utility, so the tabulated force
    is the one the particles feel.

    Default force limit: without `forceLimit` the force is held
    at its value at the minimum separation hMin for 0 < h < hMin, so |F|
    never exceeds the models' force at hMin = 0.1 nm (key `minSeparation`),
    about an atomic radius.  Continuum DLVO is meaningless below it (the
    Hamaker contact separation of Israelachvili, Intermolecular and Surface
    Forces, 3rd ed., Sec. 13.6, is 0.165 nm; Born repulsion sets the primary
    minimum at 0.1-0.4 nm); the smallest of those values leaves the models
    untouched wherever they are used (h >= 0.1 nm).  With `forceLimit`
    given the clip alone applies (and the floor too if minSeparation is
    given).

    Particle-particle forces (physics.md, Sphere-sphere forces;
    `particleParticle true`, default false): the models' sphere-sphere forms,
    reduced radius a1 a2/(a1 + a2), with the same floor and clip, for 0 < h <
    cutoff*(d1 + d2)/2.  Czarnecki has no sphere-sphere form: refused at
    construction.

    Keys: vanDerWaals, doubleLayer, hydrophobic (default none), cutoff [diameters]
    (default 10), forceLimit [N] (default: see above), minSeparation [m],
    particleParticle (default false), and the models' keys.

SourceFiles
    colloidalForces.C

\*---------------------------------------------------------------------------*/

#ifndef colloidalForces_H
#define colloidalForces_H

#include "vanDerWaalsModel.H"
#include "doubleLayerModel.H"
#include "hydrophobicModel.H"
#include "UPtrList.H"

namespace Foam
{

class colloidalForces
{
    // Private Data

        autoPtr<vanDerWaalsModel> vanDerWaals_;
        autoPtr<doubleLayerModel> doubleLayer_;
        autoPtr<hydrophobicModel> hydrophobic_;

        //- The families that are not `none`, in the order above: the
        //  force is their sum
        UPtrList<const surfaceForceModel> models_;

        //- Force evaluated only for 0 < h < cutoff*d (physics.md, Cutoff and
        //  force limit)
        const scalar cutoffDiameters_;

        //- Clip of the colloidal force magnitude [N] (physics.md, Cutoff and
        //  force limit)
        const scalar forceLimit_;

        //- Below this separation [m] the force keeps its value at it
        //  (0: no floor)
        const scalar minSeparation_;

        //- Particle-particle forces on (physics.md, Sphere-sphere forces)
        const bool particleParticle_;

        //- Shortest decay length of the models [m]: the Debye length of
        //  the double layer, the hydrophobic decay lengths (GREAT when no
        //  model has one)
        scalar decayLength_;


    // Private Member Functions

        colloidalForces(const colloidalForces&) = delete;
        void operator=(const colloidalForces&) = delete;


public:

    //- Default minimum separation [m] (see Description)
    static constexpr scalar defaultMinSeparation = 1e-10;


    // Constructors

        //- Construct from the `colloidal` dictionary (may be empty: no force)
        explicit colloidalForces(const dictionary& dict);


    // Member Functions

        const vanDerWaalsModel& vanDerWaals() const { return *vanDerWaals_; }
        const doubleLayerModel& doubleLayer() const { return *doubleLayer_; }
        const hydrophobicModel& hydrophobic() const { return *hydrophobic_; }
        scalar cutoffDiameters() const { return cutoffDiameters_; }
        scalar forceLimit() const { return forceLimit_; }
        scalar minSeparation() const { return minSeparation_; }

        //- Shortest decay length of the active models [m] (Debye length
        //  1/kappa of the double layer); GREAT for scale-free models only
        scalar decayLength() const { return decayLength_; }

        //- False when every model is `none`
        bool active() const { return !models_.empty(); }

        //- Colloidal force magnitude (positive repulsive) on a sphere of
        //  radius a at separation h: VdW + EDL + hydrophobic, zero outside
        //  0 < h < cutoff*d,
        //  held at its hMin value below hMin, clipped to the force limit
        //  (physics.md, Cutoff and force limit, Algorithm 4)
        scalar force(const scalar h, const scalar a) const;

        //- Whether particles exert colloidal forces on each other
        bool particleParticle() const
        {
            return particleParticle_ && active();
        }

        //- Sphere-sphere force magnitude (positive repulsive) between
        //  spheres of radii a1, a2 at separation h: the models'
        //  sphere-sphere forms (reduced radius, physics.md, Sphere-sphere
        //  forces), zero outside 0 < h < cutoff*(a1 + a2), floored and clipped
        //  as force()
        scalar forceSphereSphere
        (
            const scalar h,
            const scalar a1,
            const scalar a2
        ) const;

        //- dF/dh [N/m] of force(), central difference over +-1e-4 h (the
        //  sub-step control and the implicit part of the update need only
        //  its size; zero where the force is floored or clipped)
        scalar slope(const scalar h, const scalar a) const;
};

} // End namespace Foam

#endif
