/*---------------------------------------------------------------------------*\
Class
    Foam::vanDerWaalsModel

Description
    Run-time selectable Van der Waals force between a colloidal sphere and a
    plane wall (physics.md, Van der Waals), and between two spheres (physics.md,
    Sphere-sphere forces).  Selected by the keyword `vanDerWaals` in the
    `colloidal` sub-dictionary of constant/particleProperties.  Forces are
    positive for repulsion, so attractive Van der Waals forces are negative.
    The interface is surfaceForceModel's; `none`: noSurfaceForce.

SourceFiles
    vanDerWaalsModel.C

\*---------------------------------------------------------------------------*/

#ifndef vanDerWaalsModel_H
#define vanDerWaalsModel_H

#include "surfaceForceModel.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class vanDerWaalsModel
:
    public surfaceForceModel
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

    //- The retardation wavelength [m] of the colloidal dictionary, default
    //  1e-7 m (physics.md, Van der Waals): one default for every model
    static scalar wavelength(const dictionary& dict)
    {
        return dict.getOrDefault<scalar>("wavelength", 1e-7);
    }


    // The force, energy and sphere-sphere force: surfaceForceModel
};

} // End namespace Foam

#endif
