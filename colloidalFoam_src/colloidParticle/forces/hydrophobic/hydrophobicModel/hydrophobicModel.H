/*---------------------------------------------------------------------------*\
Class
    Foam::hydrophobicModel

Description
    Run-time selectable hydrophobic force between a colloidal sphere and a
    plane wall (physics.md, Hydrophobic force, thesis Eqs. 4.39-4.41), and
    between two spheres (Derjaguin: the reduced radius a1 a2/(a1 + a2)).
    Selected by the keyword `hydrophobic` in the `colloidal` sub-dictionary of
    constant/particleProperties (none | exponential | powerLaw |
    doubleExponential), the third force family of colloidalForces beside
    Van der Waals and the double layer.  Surface-force-apparatus forms F/R
    with R the sphere radius; positive for repulsion (so C0, C1, C2 < 0 and
    K > 0 attract).  The twin of pycolloid.physics.hydrophobic_force.  The
    interface is surfaceForceModel's; `none`: noSurfaceForce.

SourceFiles
    hydrophobicModel.C

\*---------------------------------------------------------------------------*/

#ifndef hydrophobicModel_H
#define hydrophobicModel_H

#include "surfaceForceModel.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class hydrophobicModel
:
    public surfaceForceModel
{
protected:

    //- A finite constant of the dictionary
    static scalar readFinite(const dictionary& dict, const word& key);

    //- A decay length of the dictionary, > 0 [m]
    static scalar readLength(const dictionary& dict, const word& key);


public:

    //- Runtime type information
    TypeName("hydrophobicModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        hydrophobicModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    // Constructors

        explicit hydrophobicModel(const dictionary&) {}

    virtual ~hydrophobicModel() = default;


    // Member Functions (the others: surfaceForceModel)

        //- Sphere-sphere force [N] for radii a1, a2 (reduced radius)
        scalar forceSphereSphere
        (
            const scalar h,
            const scalar a1,
            const scalar a2
        ) const override
        {
            return force(h, a1*a2/(a1 + a2));
        }
};

} // End namespace Foam

#endif
