/*---------------------------------------------------------------------------*\
Class
    Foam::surfaceForceModel

Description
    The shape shared by the surface-force families of physics.md, Colloidal
    forces at a wall: Van der Waals (vanDerWaalsModel), the electric double
    layer (doubleLayerModel) and the hydrophobic force (hydrophobicModel).
    Each family keeps its own run-time selection table and keyword; the
    cloud holds them as a list of surfaceForceModel (colloidalForces) and
    sums them.  Forces are positive for repulsion.

\*---------------------------------------------------------------------------*/

#ifndef surfaceForceModel_H
#define surfaceForceModel_H

#include "scalar.H"
#include "word.H"
#include "dictionary.H"

namespace Foam
{

class surfaceForceModel
{
public:

    virtual ~surfaceForceModel() = default;

    //- The temperature [K] of the colloidal dictionary, default 298.15 K
    //  (physics.md, Conventions and constants): the one default of every
    //  reader (the double layer, Brownian motion)
    static scalar temperature(const dictionary& dict)
    {
        return dict.getOrDefault<scalar>("T", 298.15);
    }


    // Member Functions

        //- The model's name (its TypeName)
        virtual const word& type() const = 0;

        //- False for the `none` model, so the cloud can skip it and the
        //  wall search
        virtual bool active() const { return true; }

        //- Shortest decay length [m] (GREAT for a scale-free model)
        virtual scalar decayLength() const { return GREAT; }

        //- False for a model with no sphere-sphere form (Czarnecki)
        virtual bool hasSphereSphere() const { return true; }

        //- Sphere-plate force [N] at surface separation h [m], radius a [m]
        virtual scalar force(const scalar h, const scalar a) const = 0;

        //- Sphere-plate interaction energy [J], V = int_h^inf F dh'
        virtual scalar energy(const scalar h, const scalar a) const = 0;

        //- Sphere-sphere force [N] for radii a1, a2 (physics.md,
        //  Sphere-sphere forces)
        virtual scalar forceSphereSphere
        (
            const scalar h,
            const scalar a1,
            const scalar a2
        ) const = 0;
};

} // End namespace Foam

#endif
