/*---------------------------------------------------------------------------*\
Class
    Foam::vanDerWaalsModel

Description
    Run-time selectable Van der Waals force between a colloidal sphere and a
    plane wall (physics.md, Van der Waals), and between two spheres (physics.md,
    Sphere-sphere forces).  Selected by the keyword `vanDerWaals` in the
    `colloidal` sub-dictionary of constant/particleProperties.  Forces are
    positive for repulsion, so attractive Van der Waals forces are negative.

SourceFiles
    vanDerWaalsModel.C

\*---------------------------------------------------------------------------*/

#ifndef vanDerWaalsModel_H
#define vanDerWaalsModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class vanDerWaalsModel
{
public:

    //- Runtime type information
    TypeName("vanDerWaalsModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        vanDerWaalsModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    // Constructors

        explicit vanDerWaalsModel(const dictionary&) {}

    virtual ~vanDerWaalsModel() = default;


    // Member Functions

        //- False for the `none` model, so the cloud can skip the wall search
        virtual bool active() const { return true; }

        //- Sphere-plate force [N] at surface separation h [m], radius a [m]
        virtual scalar force(const scalar h, const scalar a) const = 0;

        //- Sphere-plate interaction energy [J]
        virtual scalar energy(const scalar h, const scalar a) const = 0;

        //- False for a model with no sphere-sphere form (Czarnecki)
        virtual bool hasSphereSphere() const { return true; }

        //- Sphere-sphere force [N] for radii a1, a2 (physics.md, Sphere-sphere
        //  forces)
        virtual scalar forceSphereSphere
        (
            const scalar h,
            const scalar a1,
            const scalar a2
        ) const = 0;
};

} // End namespace Foam

#endif
